//! Messages to the master's logger callback, by category. Nothing is ever printed.
//!
//! The logger is a C variadic function: it is always called with the format `"%s"` and the
//! message as its argument, so a `%` in a message can never be read as a conversion.

use super::ffi::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use super::ffi3::fmi3LogMessageCallback;
use crate::models::variables::LOG_CATEGORIES;
use crate::models::Log;
use std::ffi::CString;

const FORMAT: &[u8] = b"%s\0";

/// The master's callback: FMI 2.0's variadic logger or FMI 3.0's `logMessage`.
#[derive(Clone, Copy)]
enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

impl Callback {
    fn is_some(&self) -> bool {
        match self {
            Callback::Fmi2(c) => c.is_some(),
            Callback::Fmi3(c) => c.is_some(),
        }
    }
}

/// The runtime words its messages with FMI 2.0's names; through an FMI 3.0 callback they name
/// the FMI 3.0 functions, types and states instead (longest names first).
const FMI3_NAMES: [(&str, &str); 14] = [
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("FMUstate", "FMUState"),
    (" Real variable", " Float64 variable"),
    (" Integer variable", " Int32 variable"),
    ("step complete state", "step mode"),
    ("GUID", "instantiation token"),
    ("fmi2", "fmi3"),
];

/// `message` in FMI 3.0's names (see [`FMI3_NAMES`]).
pub fn fmi3_wording(message: &str) -> String {
    let mut m = message.to_string();
    for (a, b) in FMI3_NAMES {
        if m.contains(a) {
            m = m.replace(a, b);
        }
    }
    m
}

pub struct Logger {
    callback: Callback,
    env: fmi2ComponentEnvironment,
    name: CString,
    /// Debug-logging switch per category of [`LOG_CATEGORIES`].
    enabled: [bool; LOG_CATEGORIES.len()],
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            env,
            name: c_string(name),
            enabled: [logging_on; LOG_CATEGORIES.len()],
        }
    }

    /// A logger that calls an FMI 3.0 `logMessage` callback (the instance name is not passed
    /// to it: FMI 3.0's callback has none).
    pub fn new3(
        callback: fmi3LogMessageCallback,
        env: fmi2ComponentEnvironment,
        name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            env,
            name: c_string(name),
            enabled: [logging_on; LOG_CATEGORIES.len()],
        }
    }

    fn index(category: &str) -> Option<usize> {
        LOG_CATEGORIES.iter().position(|c| c.name == category)
    }

    /// `fmi2SetDebugLogging` (FMI 2.0): on with no categories enables every category; on with
    /// categories enables exactly those; off disables debug logging. `Err(name)` for a category
    /// the model does not declare (then nothing changes).
    pub fn set_debug(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut chosen = [categories.is_empty(); LOG_CATEGORIES.len()];
        for c in categories {
            chosen[Self::index(c).ok_or_else(|| c.to_string())?] = true;
        }
        self.enabled = if on {
            chosen
        } else {
            [false; LOG_CATEGORIES.len()]
        };
        Ok(())
    }

    pub fn is_enabled(&self, category: &str) -> bool {
        Self::index(category).is_some_and(|i| self.enabled[i])
    }

    /// Send one message. Messages with a status of warning or worse always go out; `logEvents`
    /// and `logCalls` only when enabled.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.callback.is_some() {
            return;
        }
        if status == fmi2Status::fmi2OK && !self.is_enabled(category) {
            return;
        }
        let cat = c_string(category);
        match self.callback {
            Callback::Fmi2(Some(cb)) => {
                let msg = c_string(message);
                // SAFETY: the master gave us this callback for exactly this use; every string is
                // a valid NUL-terminated C string that outlives the call.
                unsafe {
                    cb(
                        self.env,
                        self.name.as_ptr(),
                        status,
                        cat.as_ptr(),
                        FORMAT.as_ptr().cast(),
                        msg.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(cb)) => {
                let msg = c_string(&fmi3_wording(message));
                // SAFETY: as above; fmi3Status has fmi2Status's values (no fmi2Pending is ever
                // logged).
                unsafe { cb(self.env, status as libc::c_int, cat.as_ptr(), msg.as_ptr()) }
            }
            _ => {}
        }
    }

    pub fn error(&self, message: &str) {
        self.log(fmi2Status::fmi2Error, "logStatusError", message);
    }

    pub fn warning(&self, message: &str) {
        self.log(fmi2Status::fmi2Warning, "logStatusWarning", message);
    }

    pub fn discard(&self, message: &str) {
        self.log(fmi2Status::fmi2Discard, "logStatusDiscard", message);
    }

    pub fn fatal(&self, message: &str) {
        self.log(fmi2Status::fmi2Fatal, "logStatusFatal", message);
    }

    pub fn calls_enabled(&self) -> bool {
        self.callback.is_some() && self.is_enabled("logCalls")
    }

    pub fn call(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, "logCalls", message);
    }
}

/// The models' view of the logger.
pub struct ModelLog<'a>(pub &'a Logger);

impl Log for ModelLog<'_> {
    fn warning(&mut self, message: &str) {
        self.0.warning(message);
    }

    fn event(&mut self, message: &str) {
        self.0.log(fmi2Status::fmi2OK, "logEvents", message);
    }

    fn events_enabled(&self) -> bool {
        self.0.callback.is_some() && self.0.is_enabled("logEvents")
    }
}
