//! The committed copy of each FMU's modelDescription.xml (`modelDescription/<id>.xml`), so
//! that a reviewer sees in the diff what an interface change does. Each FMU crate's
//! `tests/model_description.rs` calls [`check`]; `fmu-dist --update-descriptions` rewrites
//! the copies.

use std::fs;
use std::path::{Path, PathBuf};

use fmu_model::FmuModel;

/// The folder of the committed copies, from an FMU crate's manifest directory
/// (`fmu-src/<Name>`, two levels below the workspace root).
pub fn descriptions_dir(fmu_manifest_dir: &Path) -> PathBuf {
    fmu_manifest_dir.join("../../modelDescription")
}

/// The command that regenerates the committed copies.
pub const REGENERATE: &str =
    "cargo run --release -p fmu-exporter --bin fmu-dist -- --update-descriptions";

/// `Ok` when `<dir>/<modelIdentifier>.xml` is what the code generates now; otherwise a
/// message that says what differs and how to regenerate.
pub fn check<M: FmuModel>(dir: &Path) -> Result<(), String> {
    let info = M::info();
    let generated = crate::model_description_xml::<M>()
        .map_err(|e| format!("{}: {e}", info.model_identifier))?;
    let path = dir.join(format!("{}.xml", info.model_identifier));
    let committed = fs::read_to_string(&path)
        .map_err(|e| format!("{}: {e}; generate it with `{REGENERATE}`", path.display()))?;
    if committed == generated {
        return Ok(());
    }
    let first_difference = committed
        .lines()
        .zip(generated.lines())
        .enumerate()
        .find(|(_, (a, b))| a != b)
        .map_or_else(
            || "one file is longer than the other".to_string(),
            |(i, (a, b))| format!("line {}:\n  committed: {a}\n  generated: {b}", i + 1),
        );
    Err(format!(
        "{} is out of date with the code ({first_difference})\nregenerate it with `{REGENERATE}` \
         and commit the result",
        path.display()
    ))
}

/// The body of an FMU crate's `tests/model_description.rs`: panics with [`check`]'s message
/// when `modelDescription/<id>.xml` is stale. `fmu_manifest_dir` is the crate's
/// `env!("CARGO_MANIFEST_DIR")`.
pub fn assert_current<M: FmuModel>(fmu_manifest_dir: &str) {
    if let Err(message) = check::<M>(&descriptions_dir(Path::new(fmu_manifest_dir))) {
        panic!("{message}");
    }
}
