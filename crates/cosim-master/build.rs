//! Compiles `csrc/logger.c`: the variadic fmi2CallbackLogger (FMI 2.0 spec 2.1.5), which
//! stable Rust can not define, and the memory callbacks.

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    println!("cargo:rerun-if-changed=../../include/fmi2.h");
    cc::Build::new()
        .file("csrc/logger.c")
        .include("../../include")
        .warnings(true)
        .extra_warnings(true)
        .compile("cosim_master_logger");
}
