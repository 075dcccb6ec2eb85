//! Logging to the importer: message filtering by `loggingOn` and categories, in safe Rust.
//!
//! The importer's C callback is wrapped by the FFI module in a [`LogSink`]; models and the
//! instance only see [`Logger`]. Messages with status Warning, Discard, Error or Fatal always
//! reach the importer (they explain a refused call); OK-status messages are debug messages,
//! sent only when logging is on and their category is enabled.

use crate::status::Status;

/// Receives formatted messages: the importer's logger callback, or a closure in tests.
pub trait LogSink {
    /// Deliver one message with its status and category.
    fn deliver(&mut self, instance_name: &str, status: Status, category: &str, message: &str);
}

impl<F: FnMut(&str, Status, &str, &str)> LogSink for F {
    fn deliver(&mut self, instance_name: &str, status: Status, category: &str, message: &str) {
        self(instance_name, status, category, message)
    }
}

/// The category of messages about the status of a call (FMI convention).
pub fn status_category(status: Status) -> &'static str {
    match status {
        Status::Ok | Status::Pending => "logEvents",
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Error => "logStatusError",
        Status::Fatal => "logStatusFatal",
    }
}

/// The categories every FMU of this layer declares in `LogCategories`, before its own.
pub const STANDARD_CATEGORIES: &[&str] = &[
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

/// A filtered logger bound to one instance.
pub struct Logger {
    instance_name: String,
    sink: Option<Box<dyn LogSink>>,
    debug_on: bool,
    enabled: Vec<String>,
    known: &'static [&'static str],
}

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger")
            .field("instance_name", &self.instance_name)
            .field("has_sink", &self.sink.is_some())
            .field("debug_on", &self.debug_on)
            .field("enabled", &self.enabled)
            .finish()
    }
}

impl Logger {
    /// A logger for `instance_name`; `known` are the model's own categories.
    pub fn new(
        instance_name: &str,
        sink: Option<Box<dyn LogSink>>,
        debug_on: bool,
        known: &'static [&'static str],
    ) -> Self {
        Self {
            instance_name: instance_name.to_owned(),
            sink,
            debug_on,
            enabled: Vec::new(),
            known,
        }
    }

    /// A logger that drops everything (used where the importer gave no callback).
    pub fn silent(instance_name: &str) -> Self {
        Self::new(instance_name, None, false, &[])
    }

    /// The instance name messages are sent with.
    pub fn instance_name(&self) -> &str {
        &self.instance_name
    }

    /// Apply `fmi2SetDebugLogging`: an empty list switches all categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        for c in categories {
            if !self.is_known(c) {
                return Err(format!("unknown log category \"{c}\""));
            }
        }
        self.debug_on = on;
        self.enabled = if categories.is_empty() {
            Vec::new()
        } else {
            categories.to_vec()
        };
        Ok(())
    }

    fn is_known(&self, category: &str) -> bool {
        STANDARD_CATEGORIES.contains(&category) || self.known.contains(&category)
    }

    /// Whether a debug (OK-status) message of this category would be delivered.
    pub fn wants(&self, category: &str) -> bool {
        self.sink.is_some()
            && self.debug_on
            && (self.enabled.is_empty()
                || self.enabled.iter().any(|c| c == category || c == "logAll"))
    }

    /// Send a message; OK-status messages only when their category is enabled.
    pub fn log(&mut self, status: Status, category: &str, message: &str) {
        let always = status >= Status::Warning && status != Status::Pending;
        if !always && !self.wants(category) {
            return;
        }
        if let Some(sink) = self.sink.as_mut() {
            sink.deliver(&self.instance_name, status, category, message);
        }
    }

    /// Send an error message in the category of its status.
    pub fn error(&mut self, message: &str) {
        self.log(Status::Error, status_category(Status::Error), message);
    }

    /// Send a warning in the category of its status (always delivered).
    pub fn warning(&mut self, message: &str) {
        self.log(Status::Warning, status_category(Status::Warning), message);
    }

    /// Send a debug message in `category`, formatting it only if it will be delivered.
    pub fn debug(&mut self, category: &str, message: impl FnOnce() -> String) {
        if self.wants(category) {
            let text = message();
            self.log(Status::Ok, category, &text);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    type Seen = Arc<Mutex<Vec<(Status, String, String)>>>;

    fn capture() -> (Logger, Seen) {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let s = seen.clone();
        let sink = move |_: &str, st: Status, cat: &str, msg: &str| {
            s.lock()
                .expect("lock")
                .push((st, cat.to_owned(), msg.to_owned()));
        };
        (
            Logger::new("heli", Some(Box::new(sink)), false, &["logTrim"]),
            seen,
        )
    }

    #[test]
    fn errors_always_reach_the_importer_debug_only_when_enabled() {
        let (mut log, seen) = capture();
        log.error("bad");
        log.debug("logTrim", || "quiet".into());
        assert_eq!(seen.lock().expect("lock").len(), 1);
        log.set_debug_logging(true, &["logTrim".into()])
            .expect("known category");
        log.debug("logTrim", || "loud".into());
        log.debug("logEvents", || "filtered".into());
        let seen = seen.lock().expect("lock");
        assert_eq!(seen.len(), 2);
        assert_eq!(seen[1].2, "loud");
    }

    #[test]
    fn unknown_categories_are_refused() {
        let (mut log, _) = capture();
        assert!(
            log.set_debug_logging(true, &["logNonsense".into()])
                .is_err()
        );
    }
}
