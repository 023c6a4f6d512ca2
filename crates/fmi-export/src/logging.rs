//! Messages to the importer's logger callback (spec 2.1.5) and their filtering by
//! fmi2SetDebugLogging (spec 2.1.5, LogCategories of 2.2.4).
//!
//! Policy:
//! - A message with a status other than fmi2OK (why a call returned fmi2Warning, fmi2Discard,
//!   fmi2Error or fmi2Fatal) always reaches the logger, whatever loggingOn and the enabled
//!   categories say: the importer needs it to explain the status it got.
//! - fmi2OK messages (categories `logEvents`, `logCalls` and the model's own) reach the
//!   logger only while logging is on and their category is enabled; the layer checks that
//!   before it formats them.
//!
//! The logger is C-variadic: it is always called with the format `"%s"` and the message as
//! its one argument, so that a `%` in a message is never read as a conversion. Interior NULs
//! of messages are replaced by U+FFFD.

use std::ffi::{CStr, CString, c_char};

use fmi2::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK,
    fmi2Status, fmi2Warning,
};
use fmu_model::{ModelInfo, STANDARD_LOG_CATEGORIES};

/// The categories the layer itself writes to (from `fmu_model::STANDARD_LOG_CATEGORIES`).
pub const LOG_EVENTS: &str = "logEvents";
pub const LOG_STATUS_WARNING: &str = "logStatusWarning";
pub const LOG_STATUS_ERROR: &str = "logStatusError";
pub const LOG_STATUS_FATAL: &str = "logStatusFatal";
pub const LOG_CALLS: &str = "logCalls";

/// The replacement for a NUL inside a message or a string value.
const NUL_REPLACEMENT: &str = "\u{FFFD}";

/// `text` as a C string, interior NULs replaced.
pub fn to_c_string(text: &str) -> CString {
    match CString::new(text) {
        Ok(c) => c,
        Err(_) => CString::new(text.replace('\0', NUL_REPLACEMENT))
            .expect("no NUL left after replacing them"),
    }
}

/// The log categories of a model (spec 2.2.4, LogCategories): the standard ones first, then
/// the model's own, each name also as a C string for the logger.
#[derive(Debug, Default)]
pub struct Categories {
    pub names: Vec<String>,
    pub c_names: Vec<CString>,
}

impl Categories {
    /// [`STANDARD_LOG_CATEGORIES`] followed by `info.log_categories`, duplicates dropped.
    pub fn new(info: &ModelInfo) -> Self {
        let mut names: Vec<String> = Vec::new();
        let own = info.log_categories.iter().map(|(name, _)| name.as_ref());
        for name in STANDARD_LOG_CATEGORIES.iter().map(|&(name, _)| name).chain(own) {
            if !names.iter().any(|n| n == name) {
                names.push(name.to_string());
            }
        }
        let c_names = names.iter().map(|n| to_c_string(n)).collect();
        Categories { names, c_names }
    }

    /// No categories (a logger for messages of a failed fmi2Instantiate); allocates nothing.
    pub fn none() -> Self {
        Categories::default()
    }

    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
}

/// fmi2SetDebugLogging named a category the model does not declare.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown log category {name:?}; the categories are: {known}")]
pub struct UnknownCategory {
    pub name: String,
    pub known: String,
}

/// A message as the logger received it, for Rust callers of the layer (see
/// [`Logger::recording`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Record {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Where a [`Logger::recording`] keeps the messages.
pub type Recorder = std::sync::Arc<std::sync::Mutex<Vec<Record>>>;

/// The importer's logger and what fmi2SetDebugLogging enabled.
pub struct Logger {
    callback: fmi2CallbackLogger,
    /// An FMI 3.0 instance's `logMessage` (then `callback` is None): messages go there, worded
    /// for FMI 3.0 ([`crate::fmi3_api::wording`]).
    fmi3_callback: fmi3::fmi3LogMessageCallback,
    /// Also (or, without a callback, only) keeps every delivered message here.
    recorder: Option<Recorder>,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    /// Per category of `categories`, whether fmi2OK messages of it are delivered.
    enabled: Vec<bool>,
    categories: Categories,
}

impl Logger {
    /// A logger for an instance; all categories enabled, logging as `logging_on` says.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: Categories,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            fmi3_callback: None,
            recorder: None,
            environment,
            instance_name: to_c_string(instance_name),
            logging_on,
            enabled: vec![true; categories.len()],
            categories,
        }
    }

    /// Whether this logger delivers to an FMI 3.0 `logMessage` ([`Logger::new_fmi3`]).
    pub fn is_fmi3(&self) -> bool {
        self.fmi3_callback.is_some()
    }

    /// A logger for an FMI 3.0 instance: `logMessage` of fmi3Instantiate*.
    pub fn new_fmi3(
        callback: fmi3::fmi3LogMessageCallback,
        environment: fmi3::fmi3InstanceEnvironment,
        instance_name: &str,
        categories: Categories,
        logging_on: bool,
    ) -> Self {
        let mut logger = Logger::new(None, environment, instance_name, categories, logging_on);
        logger.fmi3_callback = callback;
        logger
    }

    /// The same logger, also keeping every delivered message in `recorder`.
    pub fn recording(mut self, recorder: Recorder) -> Self {
        self.recorder = Some(recorder);
        self
    }

    /// Whether an fmi2OK message of `category` would be delivered: check before formatting.
    #[inline]
    pub fn wants(&self, category: &str) -> bool {
        self.logging_on
            && match self.categories.index(category) {
                Some(i) => self.enabled[i],
                // A category the model did not declare: follows loggingOn alone.
                None => true,
            }
    }

    /// Delivers `message` with `status` in `category` (no filtering).
    fn deliver(&self, status: fmi2Status, category: &str, message: &str) {
        if let Some(recorder) = &self.recorder
            && let Ok(mut records) = recorder.lock()
        {
            records.push(Record {
                status,
                category: category.to_string(),
                message: message.to_string(),
            });
        }
        if let Some(callback) = self.fmi3_callback {
            let category_c = to_c_string(category);
            let message_c = to_c_string(&crate::fmi3_api::wording(message));
            // SAFETY: the importer gave this callback in fmi3Instantiate* for the lifetime of
            // the instance (FMI 3.0 spec 2.2.4); both strings live across the call. FMI 3.0's
            // statuses 0..4 are FMI 2.0's.
            #[allow(unsafe_code)]
            unsafe {
                callback(self.environment, status, category_c.as_ptr(), message_c.as_ptr());
            }
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let owned;
        let category_c: &CStr = match self.categories.index(category) {
            Some(i) => &self.categories.c_names[i],
            None => {
                owned = to_c_string(category);
                &owned
            }
        };
        let message_c = to_c_string(message);
        let format: &CStr = c"%s";
        // SAFETY: the importer gave this callback in fmi2Instantiate for the lifetime of the
        // instance (spec 2.1.5). Every pointer passed is a NUL-terminated string that lives
        // across the call, and the format "%s" consumes exactly the one variadic argument,
        // a `const char*`.
        #[allow(unsafe_code)]
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category_c.as_ptr(),
                format.as_ptr(),
                message_c.as_ptr() as *const c_char,
            );
        }
    }

    /// An fmi2OK message, delivered only when [`Logger::wants`] says so.
    pub fn info(&self, category: &str, message: &str) {
        if self.wants(category) {
            self.deliver(fmi2OK, category, message);
        }
    }

    /// An fmi2OK message whose text is made only when it will be delivered.
    #[inline]
    pub fn info_with(&self, category: &str, message: impl FnOnce() -> String) {
        if self.wants(category) {
            self.deliver(fmi2OK, category, &message());
        }
    }

    /// Why a call returns fmi2Warning (always delivered).
    pub fn warning(&self, message: &str) {
        self.deliver(fmi2Warning, LOG_STATUS_WARNING, message);
    }

    /// A model's own warning, in its category (always delivered).
    pub fn model_warning(&self, category: &str, message: &str) {
        self.deliver(fmi2Warning, category, message);
    }

    /// Why a call returns fmi2Discard (always delivered).
    pub fn discard(&self, message: &str) {
        self.deliver(fmi2Discard, LOG_STATUS_WARNING, message);
    }

    /// Why a call returns fmi2Error (always delivered).
    pub fn error(&self, message: &str) {
        self.deliver(fmi2Error, LOG_STATUS_ERROR, message);
    }

    /// Why a call returns fmi2Fatal (always delivered).
    pub fn fatal(&self, message: &str) {
        self.deliver(fmi2Fatal, LOG_STATUS_FATAL, message);
    }

    /// fmi2SetDebugLogging (spec 2.1.5): `logging_on` switches fmi2OK messages on or off;
    /// with no categories, all categories are enabled; with categories and logging on,
    /// exactly those; with categories and logging off, those are disabled. An unknown name
    /// changes nothing and is an `Err` naming it.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        names: &[&str],
    ) -> Result<(), UnknownCategory> {
        let mut indices = Vec::with_capacity(names.len());
        for name in names {
            match self.categories.index(name) {
                Some(i) => indices.push(i),
                None => {
                    return Err(UnknownCategory {
                        name: name.to_string(),
                        known: self.categories.names.join(", "),
                    });
                }
            }
        }
        self.logging_on = logging_on;
        if indices.is_empty() {
            self.enabled.fill(true);
        } else if logging_on {
            self.enabled.fill(false);
            for i in indices {
                self.enabled[i] = true;
            }
        } else {
            for i in indices {
                self.enabled[i] = false;
            }
        }
        Ok(())
    }

    /// The instance name given to fmi2Instantiate.
    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }
}

/// What the model writes to during a call ([`fmu_model::Log`]).
pub struct ModelLog<'a> {
    logger: &'a Logger,
}

impl<'a> ModelLog<'a> {
    pub fn new(logger: &'a Logger) -> Self {
        ModelLog { logger }
    }
}

impl fmu_model::Log for ModelLog<'_> {
    fn info(&mut self, category: &str, message: &str) {
        self.logger.info(category, message);
    }

    fn warning(&mut self, category: &str, message: &str) {
        self.logger.model_warning(category, message);
    }

    fn enabled(&self, category: &str) -> bool {
        self.logger.wants(category)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_standard_first_then_model() {
        // "logEvents" again: declared once only.
        let info =
            crate::table::test_info(&[("logModel", "the model's own"), ("logEvents", "again")]);
        let categories = Categories::new(&info);
        assert_eq!(categories.names[0], STANDARD_LOG_CATEGORIES[0].0);
        assert_eq!(categories.index("logModel"), Some(STANDARD_LOG_CATEGORIES.len()));
        assert_eq!(categories.len(), STANDARD_LOG_CATEGORIES.len() + 1);
        assert_eq!(categories.c_names[0].to_str().unwrap(), categories.names[0]);
        assert_eq!(categories.index("nope"), None);
        assert!(Categories::none().is_empty());
    }

    #[test]
    fn nul_is_replaced() {
        assert_eq!(to_c_string("a\0b").to_str().unwrap(), format!("a{NUL_REPLACEMENT}b"));
        assert_eq!(to_c_string("plain").to_str().unwrap(), "plain");
    }
}
