//! The packager: builds the cdylib, writes modelDescription.xml, the C header
//! and the generated documentation, zips `target/fmu/<Model>.fmu`, then runs
//! the step-response demo and prints its summary.
//!
//! `cargo run --release -p fmu` — package every model and run the demo.
//! `cargo run --release -p fmu -- --write-xml` — also refresh modelDescription/*.xml.
//! `cargo run --release -p fmu -- --no-demo` — package only.
//! `cargo run --release -p fmu -- --bench-logging` — recording on/off cost.

mod bench;
mod cargo_env;
mod compat;
mod demo;
mod docs;
mod package;

use std::path::PathBuf;
use std::process::ExitCode;

/// The workspace root (this crate lives in `<root>/fmu`).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let write_xml = args.iter().any(|a| a == "--write-xml");
    let run_demo = !args.iter().any(|a| a == "--no-demo");
    if args.iter().any(|a| a == "--bench-logging") {
        bench::logging_ratio();
        return ExitCode::SUCCESS;
    }
    if args.iter().any(|a| a == "--coefficients") {
        for m in hydroservo::registry::models() {
            println!("{}", (m.doc_generated)());
        }
        return ExitCode::SUCCESS;
    }
    match package::package_all(write_xml) {
        Ok(paths) => {
            for p in &paths {
                println!("packaged {}", p.display());
            }
            let out_dir = paths.first().and_then(|p| p.parent());
            match out_dir.map(compat::write_all) {
                Some(Ok(dirs)) => {
                    for d in dirs {
                        println!("reference result {}", d.display());
                    }
                }
                Some(Err(e)) => {
                    eprintln!("fmu: reference results failed: {e}");
                    return ExitCode::FAILURE;
                }
                None => {}
            }
        }
        Err(e) => {
            eprintln!("fmu: packaging failed: {e}");
            return ExitCode::FAILURE;
        }
    }
    if run_demo {
        if let Err(e) = demo::step_response_summary().and_then(|_| demo::guide_load_step_summary())
        {
            eprintln!("fmu: demo failed: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}
