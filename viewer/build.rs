//! Compiles the host's variadic fmi2 logger (src/fmi2/logger.c): stable Rust
//! cannot define a C variadic function. Needs only the system C compiler.

fn main() {
    println!("cargo:rerun-if-changed=src/fmi2/logger.c");
    if let Err(e) = cc::Build::new()
        .file("src/fmi2/logger.c")
        .warnings(true)
        .try_compile("hydroservo_host_logger")
    {
        eprintln!(
            "viewer/build.rs: compiling viewer/src/fmi2/logger.c needs a C compiler: {e}\n\
             install one (Debian/Ubuntu: apt-get install gcc libc6-dev) or point CC at it"
        );
        std::process::exit(1);
    }
}
