//! Why an export failed.

use std::path::PathBuf;

/// A declaration the FMI 2.0 standard forbids, or a failure to write the FMU.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The model's declaration breaks a rule of the standard (spec section in the message).
    #[error("invalid model declaration: {0}")]
    Declaration(String),
    /// A variable names a unit that is not in `fmu_model::units::UNITS`.
    #[error("variable {variable}: unit \"{unit}\" is not in fmu_model::units::UNITS")]
    UnknownUnit { variable: String, unit: String },
    #[error("serializing modelDescription.xml: {0}")]
    Xml(String),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("writing the .fmu archive: {0}")]
    Zip(#[from] zip::result::ZipError),
}

impl ExportError {
    pub(crate) fn declaration(message: impl Into<String>) -> Self {
        ExportError::Declaration(message.into())
    }

    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        ExportError::Io {
            path: path.into(),
            source,
        }
    }
}
