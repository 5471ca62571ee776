//! The host against the packaged FMUs (`cargo run --release -p fmu` first;
//! `./scripts/test.sh` packages before it tests) and against broken archives.

use super::*;
use std::io::Write;

fn valve() -> Fmu {
    Fmu::load("ServoValve").unwrap_or_else(|e| {
        panic!("{e} (the host tests load the packaged FMUs: run `cargo run --release -p fmu -- --no-demo`)")
    })
}

fn outputs(i: &mut Instance) -> [u64; 3] {
    ["x_flapper", "y_spool", "Q_A"].map(|n| i.get(n).unwrap().to_bits())
}

#[test]
fn a_restored_checkpoint_continues_bit_for_bit() {
    let fmu = valve();
    // dither keeps the valve moving, so the states at two times differ
    let p = [("dither_amplitude", Param::Real(3e-3))];
    let mut inst = fmu.start("cp", &p, 1.0).unwrap();
    inst.set("i_diff", 10e-3).unwrap();
    for _ in 0..20 {
        inst.step(1e-3).unwrap();
    }
    let cp = inst.save().unwrap();
    let at_cp = outputs(&mut inst);
    let mut first = Vec::new();
    for _ in 0..15 {
        inst.step(1e-3).unwrap();
        first.push(outputs(&mut inst));
    }
    assert_ne!(first.last(), Some(&at_cp), "the valve should have moved");
    inst.restore(&cp).unwrap();
    assert!(
        (inst.t() - 0.020).abs() < 1e-15,
        "t after restore: {}",
        inst.t()
    );
    assert_eq!(outputs(&mut inst), at_cp);
    let again: Vec<_> = (0..15)
        .map(|_| {
            inst.step(1e-3).unwrap();
            outputs(&mut inst)
        })
        .collect();
    assert_eq!(first, again);
    // a second instance of the same FMU starts from the checkpoint too
    let mut other = fmu.start("other", &p, 1.0).unwrap();
    other.restore(&cp).unwrap();
    other.step(1e-3).unwrap();
    assert_eq!(outputs(&mut other), first[0]);
}

#[test]
fn a_refused_call_says_why_and_changes_nothing() {
    let fmu = valve();
    let mut inst = fmu.start("bad", &[], 1.0).unwrap();
    inst.set("i_diff", 5e-3).unwrap();
    let e = inst.set("i_diff", f64::NAN).unwrap_err();
    // the host's words and the FMU's own, through the logger
    assert!(e.contains("fmi2SetReal") && e.contains("fmi2Error"), "{e}");
    assert!(
        e.contains("i_diff"),
        "the FMU's message should name the variable: {e}"
    );
    assert_eq!(inst.get("i_diff").unwrap(), 5e-3);
    inst.step(1e-3).unwrap();
    let e = inst.set("no_such_variable", 1.0).unwrap_err();
    assert!(e.contains("no variable no_such_variable"), "{e}");
    // a wrong type is caught by the host before any call
    let e = fmu
        .start("typed", &[("dither_amplitude", Param::Bool(true))], 1.0)
        .err()
        .unwrap();
    assert!(e.contains("dither_amplitude is Real"), "{e}");
}

#[test]
fn the_unpacked_archive_goes_with_the_fmu() {
    let fmu = valve();
    let dir = fmu.dir.clone();
    assert!(dir.join("modelDescription.xml").exists());
    assert!(fmu.resource_uri.starts_with("file:///") && fmu.resource_uri.ends_with("/resources"));
    assert_eq!(fmu.md.model_identifier, "ServoValve");
    drop(fmu);
    assert!(!dir.exists(), "{} left behind", dir.display());
}

/// An archive of `files` in a fresh temporary directory.
fn archive(name: &str, files: &[(&str, &[u8])]) -> PathBuf {
    let path = unpack_dir(name).with_extension("fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    for (n, data) in files {
        zip.start_file(*n, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(data).unwrap();
    }
    zip.finish().unwrap();
    path
}

const MD: &[u8] = br#"<fmiModelDescription fmiVersion="2.0" modelName="X" guid="{x}">
<CoSimulation modelIdentifier="X"/><ModelVariables/></fmiModelDescription>"#;

/// Archive entries: (name, contents).
type Entries<'a> = Vec<(&'a str, &'a [u8])>;

#[test]
fn broken_archives_are_refused_by_name() {
    let cases: [(&str, Entries, &str); 4] = [
        (
            "nobin",
            vec![("modelDescription.xml", MD)],
            "no binaries/linux64/X.so",
        ),
        (
            "garbage",
            vec![
                ("modelDescription.xml", MD),
                ("binaries/linux64/X.so", b"not ELF"),
            ],
            "cannot load",
        ),
        (
            "nomd",
            vec![("binaries/linux64/X.so", b"")],
            "no readable modelDescription.xml",
        ),
        (
            "escape",
            vec![("../../evil", b"")],
            "points outside the archive",
        ),
    ];
    for (name, files, want) in cases {
        let path = archive(name, &files);
        let e = Fmu::load_path(&path, "X").err().unwrap();
        assert!(
            e.contains(want) && e.contains(&*path.to_string_lossy()),
            "{name}: {e}"
        );
        let _ = std::fs::remove_file(&path);
    }
    let text = unpack_dir("notzip").with_extension("fmu");
    std::fs::write(&text, "hello").unwrap();
    let e = Fmu::load_path(&text, "X").err().unwrap();
    assert!(e.contains("not a zip archive"), "{e}");
    let _ = std::fs::remove_file(&text);
}

#[test]
fn resource_uris_are_percent_encoded() {
    assert_eq!(
        file_uri(Path::new("/tmp/a b/ü%")),
        "file:///tmp/a%20b/%C3%BC%25"
    );
}
