//! Turns a model's declaration ([`fmu_model::FmuModel::info`] and
//! [`fmu_model::FmuModel::variables`]) into an FMI 2.0 Co-Simulation FMU: modelDescription.xml
//! (spec 2.2), its documentation, and the `.fmu` archive (spec 2.3).
//!
//! Each FMU crate calls [`cli::main`] from its `src/bin/package.rs`; the `fmu-dist` binary
//! builds every FMU crate and runs those. See `docs/exporter.md`.
#![deny(unsafe_code)]

pub mod cli;
pub mod committed;
pub mod describe;
pub mod dist;
pub mod documentation;
pub mod error;
pub mod naming;
pub mod package;
pub mod rules;
pub mod schema;
pub mod validate;

use std::path::{Path, PathBuf};

use fmu_model::FmuModel;

pub use error::ExportError;

/// modelDescription.xml of model `M`, or why the standard forbids its declaration.
pub fn model_description_xml<M: FmuModel>() -> Result<String, ExportError> {
    describe::model_description(&M::info(), &M::variables())
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` with `library` (the model's cdylib) as its
/// linux64 binary; returns the path written.
pub fn package<M: FmuModel>(library: &Path, out_dir: &Path) -> Result<PathBuf, ExportError> {
    package::write_fmu(&M::info(), &M::variables(), library, out_dir)
}
