//! The command line of each FMU crate's `package` binary (`src/bin/package.rs` is
//! `fn main() { fmu_exporter::cli::main::<TheModel>() }`).
//!
//! One binary per FMU because two FMU libraries linked into one program would clash on the
//! exported `fmi2*` symbols.

use std::path::PathBuf;

use fmu_model::FmuModel;

const USAGE: &str = "usage:
  <bin> describe                              print modelDescription.xml
  <bin> identifier                            print the modelIdentifier
  <bin> package --library <lib.so> --out <dir>  write <dir>/<modelIdentifier>.fmu";

/// What the command line asks for.
#[derive(Debug, PartialEq, Eq)]
pub enum Command {
    Describe,
    Identifier,
    Package { library: PathBuf, out: PathBuf },
}

/// Parses the arguments after the program name.
pub fn parse(args: &[String]) -> Result<Command, String> {
    match args {
        [cmd] if cmd == "describe" => Ok(Command::Describe),
        [cmd] if cmd == "identifier" => Ok(Command::Identifier),
        [cmd, rest @ ..] if cmd == "package" => {
            let (mut library, mut out) = (None, None);
            let mut options = rest.iter();
            while let Some(option) = options.next() {
                let slot = match option.as_str() {
                    "--library" => &mut library,
                    "--out" => &mut out,
                    other => return Err(format!("unknown option {other}")),
                };
                let value = options
                    .next()
                    .ok_or_else(|| format!("{option} needs a value"))?;
                *slot = Some(PathBuf::from(value));
            }
            match (library, out) {
                (Some(library), Some(out)) => Ok(Command::Package { library, out }),
                _ => Err("package needs --library and --out".into()),
            }
        }
        _ => Err("expected describe, identifier or package".into()),
    }
}

/// Runs a command for model `M`: what it prints on success, or the error.
pub fn run<M: FmuModel>(command: &Command) -> Result<String, String> {
    match command {
        Command::Describe => crate::model_description_xml::<M>().map_err(|e| e.to_string()),
        Command::Identifier => Ok(format!("{}\n", M::info().model_identifier)),
        Command::Package { library, out } => crate::package::<M>(library, out)
            .map(|path| format!("{}\n", path.display()))
            .map_err(|e| e.to_string()),
    }
}

/// The body of an FMU crate's package binary: exits with 2 on a usage error, 1 on a failed
/// export.
pub fn main<M: FmuModel>() {
    std::process::exit(match exit_code::<M>() {
        ExitCode::Success => 0,
        ExitCode::Failure => 1,
        ExitCode::Usage => 2,
    })
}

enum ExitCode {
    Success,
    Failure,
    Usage,
}

fn exit_code<M: FmuModel>() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let command = match parse(&args) {
        Ok(command) => command,
        Err(message) => {
            eprintln!("{message}\n{USAGE}");
            return ExitCode::Usage;
        }
    };
    match run::<M>(&command) {
        Ok(text) => {
            print!("{text}");
            ExitCode::Success
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::Failure
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(text: &str) -> Vec<String> {
        text.split_whitespace().map(str::to_string).collect()
    }

    #[test]
    fn parses_the_three_commands() {
        assert_eq!(parse(&args("describe")), Ok(Command::Describe));
        assert_eq!(parse(&args("identifier")), Ok(Command::Identifier));
        assert_eq!(
            parse(&args("package --out d --library l.so")),
            Ok(Command::Package {
                library: "l.so".into(),
                out: "d".into()
            })
        );
    }

    #[test]
    fn refuses_incomplete_commands() {
        assert!(parse(&args("")).is_err());
        assert!(parse(&args("package --library l.so")).is_err());
        assert!(parse(&args("package --library")).is_err());
        assert!(parse(&args("package --lib l.so --out d")).is_err());
        assert!(parse(&args("describe extra")).is_err());
    }
}
