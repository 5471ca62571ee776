//! hydroservo viewer — the visual debugger.
//!
//! `cargo run --release -p viewer -- <scenario> [--out DIR] [--no-open]`
//! drives the built FMUs (target/fmu/*.fmu) through the FMI ABI with its
//! own `dlopen` host ([`fmi2`]), writes `<scenario>.rrd` and opens it in the `rerun`
//! viewer when one is available (and a display is), otherwise prints the
//! command. `list` shows the scenarios.

// `unsafe` lives in the FMI host (`fmi2/`) alone
#![deny(unsafe_code)]

#[path = "../../fmu/src/cargo_env.rs"]
mod cargo_env;
mod debug;
mod demo;
mod fmi2;
mod host;
mod master;
mod measure;
mod model_description;
mod out;
mod report;
mod scenarios;
mod ssp;

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(name) = args.first().cloned() else {
        eprintln!(
            "usage: viewer <scenario> [--out DIR] [--no-open]; viewer demo [SYSTEM.ssp] [--no-fmu-recording]; `viewer list` shows the scenarios"
        );
        return ExitCode::FAILURE;
    };
    if name == "debug" {
        return debug::main(&args[1..]);
    }
    if name == "report" {
        return report::main(&args[1..]);
    }
    if name == "list" {
        for (n, d) in scenarios::NAMES {
            println!("{n:18} {d}");
        }
        return ExitCode::SUCCESS;
    }
    let dir = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."));
    let no_open = args.iter().any(|a| a == "--no-open");
    // `demo [SYSTEM.ssp]`: any SSP 1.0 archive (default target/fmu/NCAxis.ssp)
    let ssp = args
        .iter()
        .skip(1)
        .find(|a| a.ends_with(".ssp"))
        .map(PathBuf::from);
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("viewer: cannot create {}: {e}", dir.display());
        return ExitCode::FAILURE;
    }
    let mut out = out::Output::new(&name, &dir);
    out.fmu_recording = !args.iter().any(|a| a == "--no-fmu-recording");
    let summary = match scenarios::run(&name, &mut out, ssp.as_deref()) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("viewer: {name}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let file = match out.finish() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("viewer: writing {}: {e}", out.final_path().display());
            return ExitCode::FAILURE;
        }
    };
    println!("{name}: {summary}");
    println!("wrote {}", file.display());
    let display =
        std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some();
    match out::rerun_cli() {
        Some(cli) if display && !no_open => {
            let _ = std::process::Command::new(cli).arg(&file).spawn();
        }
        Some(cli) => println!("open it with: {} {}", cli.display(), file.display()),
        None => println!(
            "open it with: rerun {} (pip install rerun-sdk==0.36.3)",
            file.display()
        ),
    }
    ExitCode::SUCCESS
}
