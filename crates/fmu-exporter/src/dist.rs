//! `fmu-dist`: builds every FMU crate of the workspace in one cargo invocation and runs each
//! crate's package binary to write `dist/<modelIdentifier>.fmu`; with
//! `--update-descriptions` it also rewrites `modelDescription/<modelIdentifier>.xml`.
//!
//! An FMU crate is a folder `fmu-src/<modelIdentifier>/` whose `src/bin/package.rs` calls
//! [`crate::cli::main`], declared in its Cargo.toml as the binary `<package>-package`.

use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Where FMU crates live, from the workspace root.
pub const FMU_SOURCES: &str = "fmu-src";
/// Where the .fmu archives go.
pub const DIST: &str = "dist";
/// Where the committed modelDescription.xml copies live.
pub const DESCRIPTIONS: &str = "modelDescription";

/// One FMU crate.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FmuCrate {
    /// The cargo package name, e.g. `first-order-fmu`.
    pub package: String,
    pub dir: PathBuf,
}

impl FmuCrate {
    /// The package binary's name, `<package>-package` (the crates' binaries need distinct
    /// names in one target directory).
    pub fn package_bin(&self) -> String {
        format!("{}-package", self.package)
    }

    /// The cdylib's file name on Linux, `lib<crate_name>.so`.
    pub fn library_file(&self) -> String {
        format!("lib{}.so", self.package.replace('-', "_"))
    }
}

/// The workspace root this binary was built from.
pub fn workspace_root() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    root.canonicalize().unwrap_or(root)
}

/// The cargo target directory: `CARGO_TARGET_DIR` (relative to the current directory, as
/// cargo reads it) or the workspace's `target/`.
pub fn target_dir(root: &Path) -> PathBuf {
    match env::var_os("CARGO_TARGET_DIR") {
        Some(dir) if !dir.is_empty() => {
            let dir = PathBuf::from(dir);
            if dir.is_absolute() {
                dir
            } else {
                env::current_dir().map(|cwd| cwd.join(&dir)).unwrap_or(dir)
            }
        }
        _ => root.join("target"),
    }
}

/// The package name in a Cargo.toml's `[package]` section.
pub fn package_name(manifest: &str) -> Option<String> {
    let mut in_package = false;
    for line in manifest.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_package = line == "[package]";
            continue;
        }
        if !in_package {
            continue;
        }
        if let Some((key, value)) = line.split_once('=')
            && key.trim() == "name"
        {
            return Some(value.trim().trim_matches('"').to_string());
        }
    }
    None
}

/// The FMU crates under `<root>/fmu-src/`, sorted by folder name. Folders without
/// `src/bin/package.rs` are not FMUs yet: they are returned in the second list.
pub fn find_fmu_crates(root: &Path) -> Result<(Vec<FmuCrate>, Vec<PathBuf>), String> {
    let sources = root.join(FMU_SOURCES);
    let mut dirs: Vec<PathBuf> = fs::read_dir(&sources)
        .map_err(|e| format!("{}: {e}", sources.display()))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|dir| dir.join("Cargo.toml").is_file())
        .collect();
    dirs.sort();
    let (mut crates, mut not_yet) = (Vec::new(), Vec::new());
    for dir in dirs {
        if !dir.join("src/bin/package.rs").is_file() {
            not_yet.push(dir);
            continue;
        }
        let manifest_path = dir.join("Cargo.toml");
        let manifest = fs::read_to_string(&manifest_path)
            .map_err(|e| format!("{}: {e}", manifest_path.display()))?;
        let package = package_name(&manifest)
            .ok_or_else(|| format!("{}: no [package] name", manifest_path.display()))?;
        crates.push(FmuCrate { package, dir });
    }
    Ok((crates, not_yet))
}

fn run(command: &mut Command) -> Result<String, String> {
    let shown = format!("{command:?}");
    let output = command
        .output()
        .map_err(|e| format!("could not run {shown}: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "{shown} failed ({}):\n{}",
            output.status,
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    String::from_utf8(output.stdout).map_err(|e| format!("{shown}: output is not UTF-8: {e}"))
}

/// Removes the `.fmu` files of an earlier run, so that `dist/` holds exactly the FMUs of
/// the crates there are now.
fn remove_old_archives(dist: &Path) -> Result<(), String> {
    let Ok(entries) = fs::read_dir(dist) else {
        return Ok(()); // no dist/ yet
    };
    for entry in entries.filter_map(Result::ok) {
        let path = entry.path();
        if path.extension().is_some_and(|e| e == "fmu") {
            fs::remove_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// Builds, packages and (optionally) rewrites the committed descriptions.
pub fn dist(root: &Path, update_descriptions: bool) -> Result<Vec<PathBuf>, String> {
    let (crates, not_yet) = find_fmu_crates(root)?;
    for dir in &not_yet {
        eprintln!(
            "fmu-dist: skipping {} (no src/bin/package.rs: not an FMU crate yet)",
            dir.display()
        );
    }
    if crates.is_empty() {
        return Err(format!(
            "no FMU crate under {}",
            root.join(FMU_SOURCES).display()
        ));
    }

    // One cargo invocation for all of them: the libraries and their package binaries.
    let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut build = Command::new(&cargo);
    build.current_dir(root).args(["build", "--release"]);
    for fmu in &crates {
        build.args(["-p", &fmu.package]);
    }
    eprintln!("fmu-dist: {build:?}");
    let status = build
        .status()
        .map_err(|e| format!("could not run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }

    let release = target_dir(root).join("release");
    let dist = root.join(DIST);
    remove_old_archives(&dist)?;
    let mut written = Vec::new();
    for fmu in &crates {
        let bin = release.join(fmu.package_bin());
        if !bin.is_file() {
            return Err(format!(
                "{} not built: {}/Cargo.toml needs [[bin]] name = \"{}\", path = \
                 \"src/bin/package.rs\"",
                bin.display(),
                fmu.dir.display(),
                fmu.package_bin()
            ));
        }
        let id = run(Command::new(&bin).arg("identifier"))?;
        let id = id.trim();
        let folder = fmu
            .dir
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        if id != folder {
            return Err(format!(
                "{}: modelIdentifier is \"{id}\"; the folder under {FMU_SOURCES}/ must be named \
                 after it",
                fmu.dir.display()
            ));
        }
        let library = release.join(fmu.library_file());
        let out = run(Command::new(&bin)
            .arg("package")
            .arg("--library")
            .arg(&library)
            .arg("--out")
            .arg(&dist))?;
        let path = PathBuf::from(out.trim());
        eprintln!("fmu-dist: wrote {}", path.display());
        written.push(path);

        if update_descriptions {
            let xml = run(Command::new(&bin).arg("describe"))?;
            let dir = root.join(DESCRIPTIONS);
            fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            let path = dir.join(format!("{id}.xml"));
            fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
            eprintln!("fmu-dist: wrote {}", path.display());
        }
    }
    Ok(written)
}

/// The binary's body: the process exit code.
pub fn main() -> i32 {
    let args: Vec<String> = env::args().skip(1).collect();
    let update_descriptions = match args.as_slice() {
        [] => false,
        [flag] if flag == "--update-descriptions" => true,
        _ => {
            eprintln!("usage: fmu-dist [--update-descriptions]");
            return 2;
        }
    };
    match dist(&workspace_root(), update_descriptions) {
        Ok(_) => 0,
        Err(message) => {
            eprintln!("fmu-dist: {message}");
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_package_name_not_a_dependency_name() {
        let manifest = "[lib]\nname = \"other\"\n\n[package]\nname = \"first-order-fmu\"\n\
                        version = \"0.1.0\"\n\n[dependencies]\nname = \"x\"\n";
        assert_eq!(package_name(manifest).as_deref(), Some("first-order-fmu"));
        assert_eq!(package_name("[dependencies]\nname = \"x\"\n"), None);
    }

    #[test]
    fn file_names_follow_cargo() {
        let fmu = FmuCrate {
            package: "ciscrea-auv-fmu".into(),
            dir: PathBuf::from("fmu-src/CiscreaAuv"),
        };
        assert_eq!(fmu.library_file(), "libciscrea_auv_fmu.so");
        assert_eq!(fmu.package_bin(), "ciscrea-auv-fmu-package");
    }
}
