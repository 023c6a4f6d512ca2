//! The committed bindings (`src/fmi2_bindings.rs`) are bindgen's current output for
//! `include/fmi2.h`, so a machine without libclang builds the same bindings (see build.rs).

#[test]
fn committed_bindings_are_fresh() {
    assert!(
        fmi2::BINDINGS_IN_USE == fmi2::COMMITTED_BINDINGS,
        "src/fmi2_bindings.rs differs from bindgen's output for include/fmi2.h: run `cargo build` \
         with libclang installed and commit src/fmi2_bindings.rs"
    );
}

/// In CI libclang is installed, so the comparison above must be against a fresh bindgen run,
/// not the committed file against itself.
#[test]
fn ci_generates_the_bindings() {
    if std::env::var_os("CI").is_some() {
        assert_eq!(
            fmi2::BINDINGS_ORIGIN,
            "bindgen",
            "CI must have libclang (libclang1-14, libclang-common-14-dev) so that build.rs runs \
             bindgen and the freshness check is real"
        );
    }
}
