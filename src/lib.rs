//! Our own FMI 2.0 C bindings: bindgen's output for `include/fmi2.h` (see `build.rs`).
//!
//! Only types, constants and function-pointer types: the exporter side (`fmi-export`) defines
//! the `fmi2*` functions with these signatures, the importer side (`cosim-master`) loads them.
#![allow(
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    dead_code
)]

include!(concat!(env!("OUT_DIR"), "/fmi2_bindings.rs"));

/// Where the bindings in use came from: `"bindgen"` (generated now from the header) or
/// `"committed"` (libclang was missing, `src/fmi2_bindings.rs` was used).
pub const BINDINGS_ORIGIN: &str = env!("FMI2_BINDINGS_ORIGIN");

/// The committed bindings, for the freshness test.
pub const COMMITTED_BINDINGS: &str = include_str!("fmi2_bindings.rs");

/// The generated (or copied) bindings in use, for the freshness test.
pub const BINDINGS_IN_USE: &str = include_str!(concat!(env!("OUT_DIR"), "/fmi2_bindings.rs"));
