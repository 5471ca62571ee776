//! Compiles the host's variadic fmi2 logger (src/fmi2/logger.c): stable Rust
//! cannot define a C variadic function. Needs only the system C compiler.

fn main() {
    println!("cargo:rerun-if-changed=src/fmi2/logger.c");
    cc::Build::new()
        .file("src/fmi2/logger.c")
        .warnings(true)
        .compile("hydroservo_host_logger");
}
