//! The SSD reader: any prefixes or a default namespace, other component
//! names, parameter sets in `.ssv` files — the same system every time.

use super::*;
use std::io::Write;

const SSD: &str = include_str!("../../fmu/ssp/SystemStructure.ssd");
const FMUS: [&str; 3] = ["ServoValve", "FeedAxis", "HydrostaticGuide"];

/// An SSP archive of `ssd` plus `extra` files; the FMUs are placeholders
/// (the reader only extracts them).
fn ssp(tag: &str, ssd: &str, extra: &[(&str, &str)]) -> (PathBuf, PathBuf) {
    let base =
        std::env::temp_dir().join(format!("hydroservo-ssp-test-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(base.join("x")).unwrap();
    let path = base.join("t.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    zip.start_file("SystemStructure.ssd", o).unwrap();
    zip.write_all(ssd.as_bytes()).unwrap();
    for m in FMUS {
        zip.start_file(format!("resources/{m}.fmu"), o).unwrap();
        zip.write_all(m.as_bytes()).unwrap();
    }
    for (n, text) in extra {
        zip.start_file(*n, o).unwrap();
        zip.write_all(text.as_bytes()).unwrap();
    }
    zip.finish().unwrap();
    (path, base)
}

/// Everything the engines take from the system, as text.
fn summary(sys: &System) -> String {
    let mut s = format!("{} {} {:?}\n", sys.start, sys.stop, sys.step);
    for c in &sys.components {
        s += &format!("{} {} {:?} {:?}\n", c.name, c.model, c.params, c.connectors);
    }
    for k in &sys.connections {
        let n = |i: usize| &sys.components[i].name;
        s += &format!("{}.{} -> {}.{}\n", n(k.from.0), k.from.1, n(k.to.0), k.to.1);
    }
    s
}

fn read(tag: &str, ssd: &str, extra: &[(&str, &str)]) -> Result<String, String> {
    let (path, base) = ssp(tag, ssd, extra);
    let r = load(&path, &base.join("x")).map(|s| summary(&s));
    let _ = std::fs::remove_dir_all(&base);
    r
}

/// `ssd` with the prefix `from` renamed `to` ("" = default namespace).
fn reprefix(ssd: &str, from: &str, to: &str) -> String {
    let (tag, decl) = if to.is_empty() {
        (String::new(), "xmlns=".to_string())
    } else {
        (format!("{to}:"), format!("xmlns:{to}="))
    };
    ssd.replace(&format!("<{from}:"), &format!("<{tag}"))
        .replace(&format!("</{from}:"), &format!("</{tag}"))
        .replace(&format!("xmlns:{from}="), &decl)
}

#[test]
fn prefixes_and_default_namespaces_read_the_same() {
    let ours = read("ours", SSD, &[]).unwrap();
    assert!(ours.contains("valve.Q_A -> axis.Q_A"), "{ours}");
    assert!(ours.contains("Some(0.001)"), "the OSP step: {ours}");
    let mut other = SSD.to_string();
    for (from, to) in [("ssd", "d"), ("ssc", "common"), ("ssv", "pv"), ("osp", "o")] {
        other = reprefix(&other, from, to);
    }
    assert_eq!(read("other", &other, &[]).unwrap(), ours);
    let default_ns = reprefix(SSD, "ssd", "");
    assert_eq!(read("default", &default_ns, &[]).unwrap(), ours);
    // a prefix bound to another namespace is not the SSP's element
    let wrong = SSD.replace(
        "http://ssp-standard.org/SSP1/SystemStructureDescription",
        "urn:not-ssp",
    );
    let e = read("wrong", &wrong, &[]).unwrap_err();
    assert!(e.contains("not an ssd:SystemStructureDescription"), "{e}");
}

#[test]
fn other_component_names_are_followed_through_the_connections() {
    let renamed = SSD
        .replace("name=\"valve\"", "name=\"sv1\"")
        .replace("Element=\"valve\"", "Element=\"sv1\"");
    let sys = read("renamed", &renamed, &[]).unwrap();
    assert!(
        sys.contains("sv1.Q_A -> axis.Q_A") && !sys.contains("valve."),
        "{sys}"
    );
}

#[test]
fn parameter_sets_in_ssv_files_bind_like_inline_ones() {
    let ours = read("inline", SSD, &[]).unwrap();
    // move the valve's inline parameter set into resources/valve.ssv
    let (a, b) = (
        SSD.find("<ssd:ParameterValues>").unwrap(),
        SSD.find("</ssd:ParameterValues>").unwrap(),
    );
    let set = SSD[a + "<ssd:ParameterValues>".len()..b].trim().replacen(
        "<ssv:ParameterSet ",
        "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" ",
        1,
    );
    let ssd = format!(
        "{}{}",
        SSD[..a].replacen(
            "<ssd:ParameterBinding>",
            "<ssd:ParameterBinding source=\"resources/valve.ssv\">",
            1
        ),
        &SSD[b + "</ssd:ParameterValues>".len()..]
    );
    let file = format!("<?xml version=\"1.0\"?>\n{set}");
    assert_eq!(
        read("ssv", &ssd, &[("resources/valve.ssv", &file)]).unwrap(),
        ours
    );
    let e = read("nossv", &ssd, &[]).unwrap_err();
    assert!(e.contains("resources/valve.ssv"), "{e}");
}
