//! The log sink: [`logger`], the callback this importer gives every instance, stores each
//! message in the [`LogSink`] passed as `componentEnvironment`.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::Mutex;

use crate::{CallbackFunctions, calloc, free};

/// One message received by the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// The `componentEnvironment` pointer the FMU passed back (as an address).
    pub environment: usize,
    /// The `instanceName` pointer as received (an FMU must pass its own copy).
    pub instance_name_ptr: usize,
    /// `instanceName` as received.
    pub instance_name: String,
    /// `status` as received.
    pub status: c_int,
    /// `category` (`<NULL>` if NULL).
    pub category: String,
    /// `message` (`<NULL>` if NULL).
    pub message: String,
}

/// Where [`logger`] stores messages: pass a `&LogSink` as `componentEnvironment`.
#[derive(Debug, Default)]
pub struct LogSink {
    records: Mutex<Vec<LogRecord>>,
    /// Print each message to stderr as it arrives.
    pub echo: bool,
}

impl LogSink {
    /// A sink that also prints each message to stderr when `echo`.
    pub fn new(echo: bool) -> LogSink {
        LogSink {
            records: Mutex::new(Vec::new()),
            echo,
        }
    }

    /// Every message received so far.
    pub fn records(&self) -> Vec<LogRecord> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// The message texts received so far.
    pub fn messages(&self) -> Vec<String> {
        self.records().into_iter().map(|r| r.message).collect()
    }

    /// The last message received.
    pub fn last(&self) -> Option<LogRecord> {
        self.records.lock().ok().and_then(|r| r.last().cloned())
    }

    /// Did any message contain `needle`?
    pub fn contains(&self, needle: &str) -> bool {
        self.messages().iter().any(|m| m.contains(needle))
    }

    /// Forget the messages received so far.
    pub fn clear(&self) {
        if let Ok(mut r) = self.records.lock() {
            r.clear();
        }
    }

    /// The address passed as `componentEnvironment`.
    pub fn env_ptr(&self) -> *mut c_void {
        std::ptr::from_ref(self).cast_mut().cast()
    }

    /// Callbacks with [`logger`], calloc/free and this sink as `componentEnvironment`. The sink
    /// must outlive every instance created with them.
    pub fn callbacks(&self) -> CallbackFunctions {
        CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(calloc),
            free_memory: Some(free),
            step_finished: None,
            component_environment: self.env_ptr(),
        }
    }
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_string()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the duration of the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger callback: stores each message in the [`LogSink`] that `env` points to (or prints
/// it to stderr if `env` is NULL).
///
/// # Safety
/// `env` must be NULL or point to a live [`LogSink`]; the strings NULL or NUL-terminated.
pub unsafe extern "C" fn logger(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let record = LogRecord {
        environment: env as usize,
        instance_name_ptr: instance_name as usize,
        instance_name: lossy(instance_name),
        status,
        category: lossy(category),
        message: lossy(message),
    };
    if env.is_null() {
        eprintln!("[FMU log, NULL environment] {record:?}");
        return;
    }
    // SAFETY: per the contract `env` points to a live LogSink.
    let sink = unsafe { &*env.cast::<LogSink>() };
    if sink.echo {
        eprintln!(
            "[{}] {} {}: {}",
            record.instance_name, record.status, record.category, record.message
        );
    }
    if let Ok(mut records) = sink.records.lock() {
        records.push(record);
    }
}

/// The FMI 3.0 `logMessage` callback (no instance name): stores each message in the
/// [`LogSink`] that `env` (the `instanceEnvironment`) points to.
///
/// # Safety
/// As [`logger`].
pub unsafe extern "C" fn logger3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: forwarded contract; the empty instance name is a valid C string.
    unsafe { logger(env, c"".as_ptr(), status, category, message) }
}
