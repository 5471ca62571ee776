//! The host's logger: printf-style messages arrive formatted, of any length.

use super::*;

/// Log through the C logger exactly as an FMU would (a variadic call).
fn sink_after(f: impl FnOnce(*mut c_void)) -> Vec<LogMessage> {
    let sink = LogSink::new("test", false);
    f(&sink as *const LogSink as *mut c_void);
    sink.take()
}

#[test]
fn printf_arguments_are_formatted() {
    let got = sink_after(|env| {
        // SAFETY: valid strings; the arguments match the format
        unsafe {
            hydroservo_host_logger(
                env,
                c"inst".as_ptr(),
                FMI2_ERROR,
                c"logStatusError".as_ptr(),
                c"%s = %d (%.3f) 100%%".as_ptr(),
                c"vr".as_ptr(),
                7 as c_int,
                1.5f64,
            )
        }
    });
    assert_eq!(got.len(), 1);
    assert_eq!(got[0].text, "vr = 7 (1.500) 100%");
    assert_eq!(
        (got[0].status, got[0].category.as_str()),
        (FMI2_ERROR, "logStatusError")
    );
}

#[test]
fn long_messages_are_not_cut() {
    let long = "x".repeat(5000);
    let c = std::ffi::CString::new(long.clone()).unwrap();
    let got = sink_after(|env| {
        // SAFETY: valid strings; "%s" takes one string
        unsafe {
            hydroservo_host_logger(
                env,
                c"inst".as_ptr(),
                FMI2_OK,
                c"logEvents".as_ptr(),
                c"<%s>".as_ptr(),
                c.as_ptr(),
            )
        }
    });
    assert_eq!(got[0].text, format!("<{long}>"));
}

#[test]
fn a_null_environment_or_message_does_not_crash() {
    // SAFETY: NULL environment and message are what a careless FMU may pass
    unsafe {
        hydroservo_host_logger(
            std::ptr::null_mut(),
            c"inst".as_ptr(),
            FMI2_OK,
            c"c".as_ptr(),
            c"%d".as_ptr(),
            1 as c_int,
        )
    };
    let got = sink_after(|env| {
        // SAFETY: a NULL message is read as ""
        unsafe {
            hydroservo_host_logger(
                env,
                std::ptr::null(),
                FMI2_WARNING,
                std::ptr::null(),
                std::ptr::null(),
            )
        }
    });
    assert_eq!((got[0].text.as_str(), got[0].category.as_str()), ("", ""));
}

#[test]
fn the_kept_messages_are_bounded() {
    let sink = LogSink::new("test", false);
    for i in 0..1000 {
        sink.push(LogMessage {
            status: FMI2_OK,
            category: "c".into(),
            text: i.to_string(),
        });
    }
    let kept = sink.take();
    assert_eq!(kept.len(), 256);
    assert_eq!(kept.last().map(|m| m.text.as_str()), Some("999"));
    assert!(sink.take().is_empty());
}
