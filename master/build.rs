//! Compiles the C logger shim: FMI 2.0's logger callback is variadic, which stable Rust
//! cannot define, so a few lines of C format the message and hand it to Rust.

fn main() {
    println!("cargo:rerun-if-changed=src/fmu/logger_shim.c");
    cc::Build::new()
        .file("src/fmu/logger_shim.c")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .compile("cosim_logger_shim");
}
