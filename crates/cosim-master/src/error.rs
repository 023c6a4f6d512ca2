//! The master's errors: every one says which FMU, instance or variable it is about.

use std::path::PathBuf;

use crate::logging::LogMessage;
use crate::text::{escape, quoted};

/// An FMI status other than fmi2OK and fmi2Warning (spec 2.1.3), as returned by a call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FailureStatus {
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the standard's enumeration.
    Unknown(u32),
}

impl std::fmt::Display for FailureStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FailureStatus::Discard => f.write_str("fmi2Discard"),
            FailureStatus::Error => f.write_str("fmi2Error"),
            FailureStatus::Fatal => f.write_str("fmi2Fatal"),
            FailureStatus::Pending => f.write_str("fmi2Pending"),
            FailureStatus::Unknown(code) => write!(f, "unknown status {code}"),
        }
    }
}

/// The messages an FMU logged before a failure, one per line, for error texts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LogExcerpt(pub Vec<LogMessage>);

impl std::fmt::Display for LogExcerpt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.0.is_empty() {
            return f.write_str(" (the FMU logged nothing)");
        }
        f.write_str("; the FMU logged:")?;
        for message in &self.0 {
            write!(f, "\n    {message}")?;
        }
        Ok(())
    }
}

/// Why an FMU could not be opened: the archive, its modelDescription.xml, its binary.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("cannot read FMU archive {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path} is not a valid FMU (zip) archive: {source}")]
    Zip {
        path: PathBuf,
        #[source]
        source: zip::result::ZipError,
    },
    #[error(
        "{path}: the archive has {entries} entries, more than the limit of {limit} \
         (ArchiveLimits::max_entries, --max-entries)"
    )]
    TooManyEntries { path: PathBuf, entries: usize, limit: usize },
    #[error(
        "{path}: unpacking stopped at entry {entry}: the archive unpacks to more than the \
         limit of {limit} bytes (ArchiveLimits::max_unpacked_bytes, --max-unpacked-size)",
        entry = escape(entry)
    )]
    TooLarge { path: PathBuf, entry: String, limit: u64 },
    #[error("{path}: refused: the archive entry {entry} {reason}", entry = escape(entry))]
    UnsafeEntry { path: PathBuf, entry: String, reason: &'static str },
    #[error("{path}: cannot unpack {entry}: {source}", entry = escape(entry))]
    Unpack {
        path: PathBuf,
        entry: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: interrupted while unpacking")]
    Interrupted { path: PathBuf },
    #[error("{path}: modelDescription.xml is missing from the archive")]
    NoModelDescription { path: PathBuf },
    #[error("{path}: modelDescription.xml: {source}")]
    ModelDescription {
        path: PathBuf,
        #[source]
        source: ModelDescriptionError,
    },
    #[error("{path}: no binary for this platform: expected {expected} (FMI 2.0 spec 2.3)")]
    NoBinary { path: PathBuf, expected: PathBuf },
    #[error(
        "no binaries/ folder is known for this machine ({arch} {os}); docs/platforms.md lists \
         the platforms"
    )]
    UnknownPlatform { arch: &'static str, os: &'static str },
    #[error(
        "{path}: refused: the binary {library} resolves to {resolved}, outside the unpacked \
         archive"
    )]
    OutsideArchive { path: PathBuf, library: PathBuf, resolved: PathBuf },
    #[error(
        "{path}: cannot load {library}: undefined symbol {symbol}. This looks like an FMU made \
         with pythonfmu: its binary expects the Python runtime (libpython3) to be loaded in \
         the importing process already, as a Python-based importer (fmpy) has it. cosim does \
         not embed Python: preload the shared library of a Python that has pythonfmu \
         installed (its sysconfig LIBDIR/LDLIBRARY), with that Python's site-packages in \
         PYTHONPATH if pythonfmu is in a virtual environment, e.g. \
         LD_PRELOAD=/usr/lib/x86_64-linux-gnu/libpython3.11.so.1.0 cosim ... \
         (docs/master.md, \"FMUs made with pythonfmu\")",
        symbol = escape(symbol)
    )]
    NeedsPython { path: PathBuf, library: PathBuf, symbol: String },
    /// `reason` is the loader's message with the unpacked folder's path replaced by the
    /// binary's path in the archive.
    #[error("{path}: cannot load {library}: {}", escape(reason))]
    Library { path: PathBuf, library: PathBuf, reason: String },
    #[error("cannot create a temporary folder in {folder}: {source}")]
    TempFolder {
        folder: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: the binary {library} does not export {symbol} (FMI 2.0 spec 2.1.1)")]
    MissingFunction { path: PathBuf, library: PathBuf, symbol: String },
}

/// What is wrong with a modelDescription.xml (FMI 2.0 spec 2.2), for this master.
#[derive(Debug, thiserror::Error)]
pub enum ModelDescriptionError {
    /// Escaped: the XML reader's message may quote the FMU's text.
    #[error("{}", escape(&.0.to_string()))]
    Read(#[from] fmi_schema::fmi2::ReadError),
    #[error("no <CoSimulation> element: this is not a Co-Simulation FMU")]
    NotCoSimulation,
    #[error("two variables are named {}", quoted(.0))]
    DuplicateName(String),
    #[error("it is not UTF-8 (FMI 2.0 spec 2.2: the file is UTF-8): invalid byte at offset {0}")]
    NotUtf8(usize),
    #[error(
        "modelIdentifier {} is not a C identifier (FMI 2.0 spec 2.2.1: letters, digits and \
         '_', not starting with a digit): it names the binary and its functions",
        quoted(.0)
    )]
    BadModelIdentifier(String),
    #[error(
        "variable {} has value reference 4294967295, fmi2UndefinedValueReference (spec 2.2.7), \
         which no variable may have",
        quoted(.0)
    )]
    UndefinedValueReference(String),
    /// Escaped: the XML reader's message may quote the FMU's text.
    #[error("{}", escape(&.0.to_string()))]
    ReadFmi3(#[from] fmi_schema::fmi3::ReadError),
    #[error(
        "variable {} has a dimension set by a structural parameter, which this master does \
         not support",
        quoted(.0)
    )]
    StructuralDimension(String),
    #[error("the arrays declare more than {0} elements in all, this master's limit")]
    TooManyElements(u64),
    #[error(
        "variable {} has {values} start values for {elements} elements (FMI 3.0: one per \
         element)",
        quoted(name)
    )]
    StartCount { name: String, values: usize, elements: usize },
}

/// A failure of an FMU call or of the master's own bookkeeping around an instance.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    #[error("{instance}: {function} returned {status}{log}")]
    Status { instance: String, function: &'static str, status: FailureStatus, log: LogExcerpt },
    #[error("{instance}: fmi2Instantiate returned NULL{log}")]
    Instantiate { instance: String, log: LogExcerpt },
    #[error("{instance}: the FMU has no variable named \"{name}\"")]
    UnknownVariable { instance: String, name: String },
    #[error("{instance}.{name}: is a {actual} variable, not {expected}")]
    WrongType { instance: String, name: String, expected: &'static str, actual: &'static str },
    #[error("{instance}.{name}: cannot read \"{value}\" as a {expected} value")]
    BadValue { instance: String, name: String, value: String, expected: &'static str },
    #[error("{instance}: a string passed to the FMU contains a NUL byte")]
    NulInString { instance: String },
    #[error("{instance}: {function}: a value reference that the FMU's description does not have")]
    UnknownValueReference { instance: String, function: &'static str },
    #[error(
        "{instance}: {} was neither given nor set before and has no start value: FMI 3.0 sets \
         an array's elements all at once (FMI 3.0 passes an array variable's values together)",
        quoted(name)
    )]
    UnsetArrayElement { instance: String, name: String },
    #[error("{instance}: {function}: value and value-reference slices differ in length")]
    LengthMismatch { instance: String, function: &'static str },
    #[error(
        "{instance}: refused: model {} declares canBeInstantiatedOnlyOncePerProcess=\"true\" \
         and an instance of it exists already in this process (FMI 2.0 spec 4.3.1: run the \
         other instance in another process)",
        quoted(model)
    )]
    OncePerProcess { instance: String, model: String },
    #[error("{instance}: the FMU does not support {capability} (modelDescription.xml)")]
    Unsupported { instance: String, capability: &'static str },
}

impl FmuError {
    /// The instance the error is about.
    pub fn instance(&self) -> Option<&str> {
        Some(match self {
            FmuError::Status { instance, .. }
            | FmuError::Instantiate { instance, .. }
            | FmuError::UnknownVariable { instance, .. }
            | FmuError::WrongType { instance, .. }
            | FmuError::BadValue { instance, .. }
            | FmuError::NulInString { instance }
            | FmuError::UnknownValueReference { instance, .. }
            | FmuError::UnsetArrayElement { instance, .. }
            | FmuError::LengthMismatch { instance, .. }
            | FmuError::OncePerProcess { instance, .. }
            | FmuError::Unsupported { instance, .. } => instance,
        })
    }
}

/// A failure in setting up or running a co-simulation.
#[derive(Debug, thiserror::Error)]
pub enum CoSimError {
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error("no instance named \"{0}\" in the co-simulation")]
    UnknownInstance(String),
    #[error("an instance named \"{0}\" exists already")]
    DuplicateInstance(String),
    #[error("\"{0}\" is not of the form instance.variable")]
    BadVariablePath(String),
    #[error("\"{0}\" is not of the form instance.variable=value")]
    BadAssignment(String),
    #[error("\"{0}\" is not a connection of the form a.out -> b.in")]
    BadConnection(String),
    #[error("cannot connect {from} to {to}: {reason}")]
    Connection { from: String, to: String, reason: String },
    #[error("input {0} has two sources")]
    DoubleSource(String),
    #[error("the communication step must be finite and > 0 s, got {0}")]
    BadStep(f64),
    #[error(
        "the step of {instance} ({step_s} s) must be a whole multiple of the communication \
         step ({base_s} s)"
    )]
    BadMemberStep { instance: String, step_s: f64, base_s: f64 },
    #[error("the stop time {stop} s is not finite and after the start time {start} s")]
    BadStopTime { start: f64, stop: f64 },
    #[error(
        "{duration_s:?} s at a communication step of {step_s:?} s ({step_origin}) is \
         {steps:.3e} steps, more than the limit of {limit} (RunLimits::max_steps, --max-steps)"
    )]
    TooManySteps { steps: f64, limit: u64, step_s: f64, step_origin: String, duration_s: f64 },
    #[error(
        "keeping every row of this run in memory needs {rows} rows of {columns} values, more \
         than the limit of {limit_bytes} bytes (RunLimits::max_kept_bytes): hand the rows to \
         an observer (Session::run_observed), as `cosim run --out` streams them to its file"
    )]
    TooManyKeptRows { rows: u64, columns: usize, limit_bytes: u64 },
    #[error(
        "{instance} cannot handle a variable communication step size \
         (canHandleVariableCommunicationStepSize=\"false\"), and {start_s} s to {stop_s} s is \
         not a whole number of steps of {step_s} s, so the last step would be shorter: give a \
         stop time of {shorter_s} s or {longer_s} s"
    )]
    FixedStepOnly {
        instance: String,
        step_s: f64,
        start_s: f64,
        stop_s: f64,
        shorter_s: f64,
        longer_s: f64,
    },
    #[error("at t = {time_s} s (the step to {next_s} s){}: {source}", fmu_suffix(.fmu))]
    AtTime {
        time_s: f64,
        next_s: f64,
        /// The FMU file of the failing instance, when the error names one.
        fmu: Option<PathBuf>,
        #[source]
        source: Box<CoSimError>,
    },
    #[error("the stop condition {0} is not a Boolean variable")]
    BadStopCondition(String),
    #[error(transparent)]
    Pacing(#[from] crate::pacing::PacingError),
    #[error("the instance order must name every instance exactly once")]
    BadOrder,
    #[error("cannot write {path}: {source}")]
    Csv {
        path: PathBuf,
        #[source]
        source: csv::Error,
    },
}

fn fmu_suffix(fmu: &Option<PathBuf>) -> String {
    fmu.as_ref().map(|p| format!(", FMU {}", p.display())).unwrap_or_default()
}
