//! Builds and packages every FMU of the workspace into `dist/` (see `docs/exporter.md`).
//!
//! `cargo run --release -p fmu-exporter --bin fmu-dist [-- --update-descriptions]`
fn main() {
    std::process::exit(fmu_exporter::dist::main())
}
