//! Logging through the importer's `fmi2CallbackLogger` (fmi2-rules §3.10).
//!
//! Messages are fully formatted here, `%` doubled (the message is a printf format for the
//! importer) and `#` doubled (`#<type><vr>#` is the variable-reference syntax), no trailing
//! newline, and handed to a [`MessageSink`]. The one sink of the FMU calls the C callback; it
//! lives in `abi` (the only module with `unsafe`), this module is safe code.
//!
//! Policy: messages of `fmi2Error`/`fmi2Fatal` are always delivered (every non-OK status is
//! preceded by a log call, L4); `logStatusWarning`/`logStatusDiscard` are on by default and can
//! be switched off with `fmi2SetDebugLogging`; the debug categories `logFmiCalls`,
//! `logTension` and `logConditions` follow `loggingOn` of `fmi2Instantiate` and `fmi2SetDebugLogging`
//! (`nCategories = 0` applies to every category, `logAll` to every category too).

use std::ffi::{CStr, CString};

use super::status::Status;

/// Where formatted messages go (the importer's logger callback in the FMU).
pub trait MessageSink {
    /// Deliver one escaped message of `instance_name` with its status and category.
    fn deliver(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr);
}

/// Log categories, in the order of `LogCategories` in the XML.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    StatusWarning = 0,
    StatusDiscard = 1,
    StatusError = 2,
    StatusFatal = 3,
    All = 4,
    FmiCalls = 5,
    Tension = 6,
    Conditions = 7,
}

/// Number of categories.
pub const CATEGORY_COUNT: usize = 8;

const CATEGORY_NAMES: [&CStr; CATEGORY_COUNT] = [
    c"logStatusWarning",
    c"logStatusDiscard",
    c"logStatusError",
    c"logStatusFatal",
    c"logAll",
    c"logFmiCalls",
    c"logTension",
    c"logConditions",
];

impl Category {
    /// The category for a status message.
    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
            Status::Ok | Status::Pending => Category::FmiCalls,
        }
    }
    /// The XML name.
    pub fn c_name(self) -> &'static CStr {
        CATEGORY_NAMES[self as usize]
    }
    /// Look up a category by its XML name.
    pub fn from_name(name: &[u8]) -> Option<usize> {
        CATEGORY_NAMES.iter().position(|c| c.to_bytes() == name)
    }
}

/// Escape a message for the printf-format `message` argument: `%` → `%%`, `#` → `##`, NUL →
/// `\0`, trailing newlines removed.
pub fn escape_message(message: &str) -> String {
    let trimmed = message.trim_end_matches(['\n', '\r']);
    let mut out = String::with_capacity(trimmed.len() + 8);
    for ch in trimmed.chars() {
        match ch {
            '%' => out.push_str("%%"),
            '#' => out.push_str("##"),
            '\0' => out.push_str("\\0"),
            c => out.push(c),
        }
    }
    out
}

/// The logger of one instance: the sink, a copy of the instance name and the enabled
/// categories.
pub struct Logger {
    sink: Box<dyn MessageSink>,
    instance_name: CString,
    enabled: [bool; CATEGORY_COUNT],
    /// Double `%` (FMI 2.0: the message is a printf format); FMI 3.0 messages are plain text.
    escape_percent: bool,
}

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger")
            .field("instance_name", &self.instance_name)
            .field("enabled", &self.enabled)
            .finish()
    }
}

impl Logger {
    /// A logger with the default categories for `logging_on`.
    pub fn new(sink: Box<dyn MessageSink>, instance_name: CString, logging_on: bool) -> Self {
        let mut logger = Self {
            sink,
            instance_name,
            enabled: [true; CATEGORY_COUNT],
            escape_percent: true,
        };
        logger.set_defaults(logging_on);
        logger
    }

    /// An FMI 3.0 logger: messages are not printf formats, only `#` is escaped (`##`).
    pub fn plain_percent(mut self) -> Self {
        self.escape_percent = false;
        self
    }

    /// The copied instance name.
    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// `nCategories = 0`: status warnings/discards and debug categories follow `on`.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; CATEGORY_COUNT];
        self.enabled[Category::StatusError as usize] = true;
        self.enabled[Category::StatusFatal as usize] = true;
    }

    /// Initial defaults at instantiation: status categories on, debug ones per `logging_on`.
    pub fn set_defaults(&mut self, logging_on: bool) {
        self.set_all(logging_on);
        self.enabled[Category::StatusWarning as usize] = true;
        self.enabled[Category::StatusDiscard as usize] = true;
    }

    /// Enable/disable the categories with these indices (`logAll` = all of them).
    pub fn set_categories(&mut self, indices: &[usize], on: bool) {
        for &i in indices {
            if i == Category::All as usize {
                self.set_all(on);
            } else if let Some(slot) = self.enabled.get_mut(i) {
                *slot = on;
            }
        }
        self.enabled[Category::StatusError as usize] = true;
        self.enabled[Category::StatusFatal as usize] = true;
    }

    /// Is the category enabled?
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    /// Deliver a message (if its category is enabled).
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let text = if self.escape_percent {
            escape_message(message)
        } else {
            escape_message(message).replace("%%", "%")
        };
        let c_text = CString::new(text).unwrap_or_default();
        self.sink
            .deliver(&self.instance_name, status, category.c_name(), &c_text);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use std::cell::RefCell;
    use std::rc::Rc;

    /// One delivered message: (instance name, status, category, message).
    type Delivered = (String, Status, String, String);

    /// Records what reaches the sink.
    struct Recorder(Rc<RefCell<Vec<Delivered>>>);

    impl MessageSink for Recorder {
        fn deliver(&self, name: &CStr, status: Status, category: &CStr, message: &CStr) {
            self.0.borrow_mut().push((
                name.to_string_lossy().into_owned(),
                status,
                category.to_string_lossy().into_owned(),
                message.to_string_lossy().into_owned(),
            ));
        }
    }

    #[test]
    fn the_sink_gets_escaped_messages_of_enabled_categories_and_always_errors() {
        let seen = Rc::new(RefCell::new(Vec::new()));
        let mut logger = Logger::new(
            Box::new(Recorder(Rc::clone(&seen))),
            c"inst".to_owned(),
            false,
        );
        logger.log(Status::Ok, Category::FmiCalls, "traced");
        assert!(
            seen.borrow().is_empty(),
            "debug categories follow loggingOn = false"
        );
        logger.set_all(false);
        logger.log(Status::Error, Category::StatusError, "50% failed\n");
        logger.log(Status::Warning, Category::StatusWarning, "switched off");
        logger.set_categories(&[Category::FmiCalls as usize], true);
        logger.log(Status::Ok, Category::FmiCalls, "fmi2DoStep");
        let seen = seen.borrow();
        assert_eq!(
            *seen,
            [
                (
                    "inst".to_string(),
                    Status::Error,
                    "logStatusError".to_string(),
                    "50%% failed".to_string()
                ),
                (
                    "inst".to_string(),
                    Status::Ok,
                    "logFmiCalls".to_string(),
                    "fmi2DoStep".to_string()
                ),
            ]
        );
    }

    #[test]
    fn escaping_doubles_percent_and_hash_and_drops_trailing_newline() {
        assert_eq!(escape_message("50% of #r1# done\n"), "50%% of ##r1## done");
        assert_eq!(escape_message("a\0b"), "a\\0b");
    }
}
