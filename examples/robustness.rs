//! The wrong-model check (docs/smrc.md, "Robustness"): strategy (1b) at the speed its
//! bisection chose on the nominal plant, and SMRC at speed_nominal, each flown on plants
//! the controller does not know (damping and added mass +-30 %, thrust -20 %, a current of
//! 0.2 m/s from four directions, and all at once); prints one table per path.
//!
//! `cargo run --release --example robustness -- [--path benchmark ...] [--e-max 0.25]`
//! (needs dist/: scripts/dist).

use std::error::Error;
use std::path::PathBuf;

use clap::Parser;
use mission::Fmus;
use mission::evaluation::Settings;
use mission::robustness::{check, table};

#[derive(Parser)]
#[command(name = "robustness")]
struct Args {
    /// A path, named or inline (repeatable) [default: benchmark and lawnmower].
    #[arg(long = "path")]
    paths: Vec<String>,
    /// The tracking error bound e_max, m.
    #[arg(long, value_name = "M", default_value_t = smrc_control::params::DEFAULT_E_MAX_M)]
    e_max: f64,
    #[arg(long, default_value_os_t = mission::flight::dist_dir())]
    dist: PathBuf,
}

fn main() -> Result<(), Box<dyn Error>> {
    let args = Args::parse();
    let paths = if args.paths.is_empty() {
        vec!["benchmark".to_string(), "lawnmower".to_string()]
    } else {
        args.paths
    };
    let fmus = Fmus::load(&args.dist)?;
    for path in &paths {
        let result = check(&fmus, path, args.e_max, &Settings::default())?;
        println!("{}", table(&result));
    }
    Ok(())
}
