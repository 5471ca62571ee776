//! Where a recording goes: parsed from the `rerun_recording` parameter or the
//! `HYDROSERVO_RERUN` environment variable.

use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::time::Duration;

/// The environment variable that switches recording on for unmodified hosts.
pub const ENV_VAR: &str = "HYDROSERVO_RERUN";

/// A recording destination.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// Write an `.rrd` file.
    File(String),
    /// Stream to a running viewer's gRPC proxy (`rerun+http://host:port/proxy`).
    Grpc(String),
    /// Both: `path.rrd;rerun+http://…` — the file always, the viewer while
    /// it listens (a live view that leaves a recording behind).
    Both { file: String, url: String },
}

/// A file named by `HYDROSERVO_RERUN` serves every instance of every
/// process that sees the variable: each recording an instance opens is a
/// file of its own beside it, `<stem>.<model>.<instance>.<process id>.<n>.rrd`
/// (n counts the recordings of the process, so a reset instance that records
/// again keeps its earlier run; several writers of one file would corrupt
/// it). A file given by the `rerun_recording` parameter is the host's choice
/// and is kept as it is.
pub fn per_instance(t: Target, model: &str, instance: &str) -> Target {
    static SEQ: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = SEQ.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
    let own = |path: &str| {
        let p = std::path::Path::new(path);
        let stem = p
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("recording");
        let safe: String = instance
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || "-_".contains(c) {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let name = format!("{stem}.{model}.{safe}.{}.{n}.rrd", std::process::id());
        p.with_file_name(name).to_string_lossy().into_owned()
    };
    match t {
        Target::File(f) => Target::File(own(&f)),
        Target::Both { file, url } => Target::Both {
            file: own(&file),
            url,
        },
        t => t,
    }
}

/// A `Both` target whose viewer does not answer becomes its file alone,
/// with the warning to give; other targets are returned as they are.
pub fn reachable(t: Target) -> (Target, Option<String>) {
    match t {
        Target::Both { file, url } => match probe(&url, Duration::from_millis(300)) {
            Ok(()) => (Target::Both { file, url }, None),
            Err(e) => (
                Target::File(file.clone()),
                Some(format!("{e}: recording to {file} only")),
            ),
        },
        t => (t, None),
    }
}

/// Parse the parameter (falling back to the environment when it is empty).
/// `Ok(None)` = recording off.
pub fn resolve(parameter: &str, env: Option<String>) -> Result<Option<Target>, String> {
    let value = if parameter.trim().is_empty() {
        env.unwrap_or_default()
    } else {
        parameter.to_string()
    };
    let v = value.trim();
    if v.is_empty() {
        return Ok(None);
    }
    if let Some((a, b)) = v.split_once(';') {
        let (a, b) = (a.trim(), b.trim());
        let url = |u: &str| u.starts_with("rerun+http://") || u.starts_with("rerun+https://");
        return match (a, b) {
            (f, u) | (u, f) if f.ends_with(".rrd") && url(u) => Ok(Some(Target::Both {
                file: f.to_string(),
                url: u.to_string(),
            })),
            _ => Err(format!(
                "rerun_recording = '{v}': two targets are a path ending in .rrd and a rerun+http:// URL, joined by ';'"
            )),
        };
    }
    if v.starts_with("rerun+http://") || v.starts_with("rerun+https://") {
        return Ok(Some(Target::Grpc(v.to_string())));
    }
    if v.ends_with(".rrd") {
        return Ok(Some(Target::File(v.to_string())));
    }
    Err(format!(
        "rerun_recording = '{v}': expected a path ending in .rrd or a rerun+http://host:port/proxy URL"
    ))
}

/// Host and port of a `rerun+http://host:port/...` URL.
fn host_port(url: &str) -> Option<String> {
    let rest = url.split("://").nth(1)?;
    let hp = rest.split('/').next()?;
    Some(if hp.contains(':') {
        hp.to_string()
    } else {
        format!("{hp}:80")
    })
}

/// Is a viewer listening? A short TCP connect, so a missing viewer never blocks the host.
pub fn probe(url: &str, timeout: Duration) -> Result<(), String> {
    let hp = host_port(url).ok_or_else(|| format!("cannot read host:port from '{url}'"))?;
    let addrs: Vec<SocketAddr> = hp
        .to_socket_addrs()
        .map_err(|e| format!("cannot resolve {hp}: {e}"))?
        .collect();
    for a in &addrs {
        if TcpStream::connect_timeout(a, timeout).is_ok() {
            return Ok(());
        }
    }
    Err(format!("no viewer listening at {hp}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameter_wins_over_environment_and_empty_is_off() {
        assert_eq!(resolve("", None), Ok(None));
        assert_eq!(resolve("  ", Some(String::new())), Ok(None));
        assert_eq!(
            resolve("", Some("a.rrd".into())),
            Ok(Some(Target::File("a.rrd".into())))
        );
        assert_eq!(
            resolve("b.rrd", Some("a.rrd".into())),
            Ok(Some(Target::File("b.rrd".into())))
        );
        assert_eq!(
            resolve("rerun+http://127.0.0.1:9876/proxy", None),
            Ok(Some(Target::Grpc(
                "rerun+http://127.0.0.1:9876/proxy".into()
            )))
        );
        assert!(resolve("recording.txt", None).is_err());
        let both = Ok(Some(Target::Both {
            file: "a.rrd".into(),
            url: "rerun+http://127.0.0.1:9876/proxy".into(),
        }));
        assert_eq!(
            resolve("a.rrd;rerun+http://127.0.0.1:9876/proxy", None),
            both
        );
        assert_eq!(
            resolve(" rerun+http://127.0.0.1:9876/proxy ; a.rrd", None),
            both
        );
        assert!(resolve("a.rrd;b.rrd", None)
            .unwrap_err()
            .contains("joined by ';'"));
    }

    #[test]
    fn the_environment_file_becomes_one_per_instance() {
        let name = |t: Target| match t {
            Target::File(f) => f,
            t => panic!("{t:?}"),
        };
        let shared = || Target::File("/tmp/runs/shared.rrd".into());
        let a = name(per_instance(shared(), "FeedAxis", "axis 1/x"));
        let b = name(per_instance(shared(), "FeedAxis", "axis 1/x"));
        // the model, the instance (made a safe name), the process, a number
        let start = format!("/tmp/runs/shared.FeedAxis.axis_1_x.{}.", std::process::id());
        assert!(a.starts_with(&start) && a.ends_with(".rrd"), "{a}");
        assert!(
            b.starts_with(&start) && a != b,
            "a reset instance records anew: {a} {b}"
        );
        let url = "rerun+http://127.0.0.1:9876/proxy".to_string();
        assert_eq!(
            per_instance(Target::Grpc(url.clone()), "M", "i"),
            Target::Grpc(url)
        );
    }

    #[test]
    fn both_without_a_viewer_is_the_file_with_a_warning() {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
            .unwrap_or(1);
        let t = Target::Both {
            file: "a.rrd".into(),
            url: format!("rerun+http://127.0.0.1:{port}/proxy"),
        };
        let (t, w) = reachable(t);
        assert_eq!(t, Target::File("a.rrd".into()));
        assert!(w.is_some_and(|w| w.contains("recording to a.rrd only")));
    }

    #[test]
    fn probe_fails_fast_on_a_closed_port() {
        // bind then drop: the port is (almost certainly) closed now
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
            .unwrap_or(1);
        let t = std::time::Instant::now();
        let r = probe(
            &format!("rerun+http://127.0.0.1:{port}/proxy"),
            Duration::from_millis(200),
        );
        assert!(r.is_err());
        assert!(t.elapsed() < Duration::from_secs(2));
        let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
        let port = l.local_addr().expect("addr").port();
        assert!(probe(
            &format!("rerun+http://127.0.0.1:{port}/proxy"),
            Duration::from_millis(200)
        )
        .is_ok());
    }
}
