//! Builds the hand-written C test FMU `fixtures/lag_fmu.c` into a `.fmu` archive: compiled
//! with the system's C compiler against our header, zipped with its modelDescription.xml.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

pub const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures");
pub const HEADER_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../include");
pub const LAG_XML: &str = include_str!("../fixtures/lag_model_description.xml");

/// A folder for this test binary's files, under the target dir.
pub fn work_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cosim-master-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Compiles the fixtures `sources` into the shared library `name`-<pid>.so in the work dir.
pub fn compile(name: &str, sources: &[&str]) -> PathBuf {
    let out = work_dir().join(format!("{name}-{}.so", std::process::id()));
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let status = Command::new(&compiler)
        .args(["-shared", "-fPIC", "-O1", "-Wall", "-Werror", "-I", HEADER_DIR, "-o"])
        .arg(&out)
        .args(sources.iter().map(|s| Path::new(FIXTURES).join(s)))
        .arg("-lm")
        .status()
        .unwrap_or_else(|e| panic!("cannot run the C compiler {compiler}: {e}"));
    assert!(status.success(), "compiling {sources:?} failed");
    out
}

/// The compiled `lag.so` (once per test binary).
pub fn lag_library() -> &'static Path {
    static LIBRARY: OnceLock<PathBuf> = OnceLock::new();
    LIBRARY.get_or_init(|| compile("lag", &["lag_fmu.c"]))
}

/// The entries of a zip archive made in a test: files (stored or deflated), folders and
/// symbolic links, in order.
#[derive(Default)]
pub struct Archive {
    zip: Option<zip::ZipWriter<std::io::Cursor<Vec<u8>>>>,
}

impl Archive {
    pub fn new() -> Self {
        Archive { zip: Some(zip::ZipWriter::new(std::io::Cursor::new(Vec::new()))) }
    }

    fn zip(&mut self) -> &mut zip::ZipWriter<std::io::Cursor<Vec<u8>>> {
        self.zip.as_mut().unwrap()
    }

    pub fn file(mut self, name: &str, bytes: &[u8]) -> Self {
        let options =
            zip::write::SimpleFileOptions::default().large_file(bytes.len() > u32::MAX as usize);
        self.zip().start_file(name, options).unwrap();
        self.zip().write_all(bytes).unwrap();
        self
    }

    /// A file of `size` zero bytes, deflated (a zip bomb: 1 GiB of zeros is about 1 MB).
    pub fn zeros(mut self, name: &str, size: u64) -> Self {
        let options = zip::write::SimpleFileOptions::default().large_file(size > u32::MAX as u64);
        self.zip().start_file(name, options).unwrap();
        let chunk = vec![0u8; 1 << 20];
        let mut left = size;
        while left > 0 {
            let n = left.min(chunk.len() as u64) as usize;
            self.zip().write_all(&chunk[..n]).unwrap();
            left -= n as u64;
        }
        self
    }

    /// A folder entry with this Unix mode (e.g. 0o555, read-only).
    pub fn folder(mut self, name: &str, mode: u32) -> Self {
        let options = zip::write::SimpleFileOptions::default().unix_permissions(mode);
        self.zip().add_directory(name, options).unwrap();
        self
    }

    pub fn symlink(mut self, name: &str, target: &str) -> Self {
        let options = zip::write::SimpleFileOptions::default();
        self.zip().add_symlink(name, target, options).unwrap();
        self
    }

    /// The lag FMU's entries: this modelDescription.xml, `library` as
    /// binaries/linux64/`binary_name`.so, a resource file.
    pub fn fmu(self, model_description: &str, binary_name: &str, library: &Path) -> Self {
        self.file("modelDescription.xml", model_description.as_bytes())
            .file(&format!("binaries/linux64/{binary_name}.so"), &std::fs::read(library).unwrap())
            .file("resources/readme.txt", b"the lag test FMU")
    }

    pub fn write(mut self, file_name: &str) -> PathBuf {
        let path = work_dir().join(file_name);
        let bytes = self.zip.take().unwrap().finish().unwrap().into_inner();
        std::fs::write(&path, bytes).unwrap();
        path
    }
}

/// The lag fixture's XML with `from` replaced by `to` (once, and it must be there).
pub fn lag_xml_with(from: &str, to: &str) -> String {
    assert!(LAG_XML.contains(from), "the lag fixture has no {from:?}");
    LAG_XML.replacen(from, to, 1)
}

/// A `.fmu` with this modelDescription.xml and the lag binary as `binary_name`.so.
pub fn lag_fmu_with(file_name: &str, model_description: &str, binary_name: &str) -> PathBuf {
    let path = work_dir().join(file_name);
    let file = std::fs::File::create(&path).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(model_description.as_bytes()).unwrap();
    zip.start_file(format!("binaries/linux64/{binary_name}.so"), options).unwrap();
    zip.write_all(&std::fs::read(lag_library()).unwrap()).unwrap();
    zip.start_file("resources/readme.txt", options).unwrap();
    zip.write_all(b"the lag test FMU").unwrap();
    zip.finish().unwrap();
    path
}

/// The lag FMU as described by its fixture.
pub fn lag_fmu() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| lag_fmu_with("lag.fmu", LAG_XML, "lag")).clone()
}

/// The start of the CLI tests' `cosim run`: the lag FMU `lag` as plant and controller, the
/// controller's output into the plant's input, and the controller's input u = 1 (a unit step).
pub fn lag_loop_args(lag: &str) -> Vec<&str> {
    vec![
        "run",
        "--plant",
        lag,
        "--controller",
        lag,
        "--connect",
        "controller.y -> plant.u",
        "--param",
        "controller.u=1",
    ]
}
