//! The `.fmu` archive (FMI 2.0 spec 2.3): a zip file unpacked into a temporary folder that
//! lives as long as the loaded FMU and is removed when it is dropped.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{SystemTime, UNIX_EPOCH};

use crate::error::LoadError;

/// A folder under the system's temporary directory, removed with its contents on drop.
#[derive(Debug)]
pub struct TempDir {
    path: PathBuf,
}

/// Makes folder names unique among the FMUs one process unpacks.
static NEXT_DIR: AtomicU64 = AtomicU64::new(0);

impl TempDir {
    /// A new empty folder named after `label` (e.g. the FMU's file stem), the process id and
    /// a counter.
    pub fn new(label: &str) -> std::io::Result<Self> {
        let nanos = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        let clean: String = label
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        let path = std::env::temp_dir().join(format!(
            "cosim-{clean}-{}-{}-{nanos}",
            std::process::id(),
            NEXT_DIR.fetch_add(1, Ordering::Relaxed)
        ));
        fs::create_dir(&path)?;
        Ok(TempDir { path })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        // Nothing useful can be done about a failure here; the folder is in the temp dir.
        let _ = fs::remove_dir_all(&self.path);
    }
}

/// Unpacks the archive at `fmu` into a new [`TempDir`]. Entries whose names would leave the
/// folder (absolute, `..`) are refused by the zip crate's `enclosed_name`.
pub fn unpack(fmu: &Path) -> Result<TempDir, LoadError> {
    let io = |source| LoadError::Io {
        path: fmu.to_path_buf(),
        source,
    };
    let zip_error = |source| LoadError::Zip {
        path: fmu.to_path_buf(),
        source,
    };
    let file = fs::File::open(fmu).map_err(io)?;
    let mut archive = zip::ZipArchive::new(file).map_err(zip_error)?;
    let stem = fmu
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let dir = TempDir::new(&stem).map_err(io)?;
    archive.extract(dir.path()).map_err(zip_error)?;
    if !dir.path().join("modelDescription.xml").is_file() {
        return Err(LoadError::NoModelDescription {
            path: fmu.to_path_buf(),
        });
    }
    Ok(dir)
}
