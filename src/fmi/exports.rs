//! The `fmi2*` C functions of `fmi2Functions.h`, common, Co-Simulation and Model Exchange,
//! written once for every model (an instance is of one interface for its life; a function of the
//! other interface is refused by its state machine table).
//!
//! Built with the feature `fmi3`, the library is an FMI 3.0 one: these functions are then not
//! exported (no `#[no_mangle]`; [`super::exports3`] has the `fmi3*` entry points, over the same
//! instances, handles and helpers).
//!
//! Each entry point checks its pointers, finds the instance, and runs inside a panic fence: no
//! panic ever crosses the C ABI (it becomes fmi2Fatal with a log line, and the instance enters
//! the fatal state). A panic hook installed once keeps the default hook quiet for panics inside
//! these functions, so nothing is printed to stderr.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::ffi::*;
use super::handles;
use super::instance::{Buf, Call, Data, Interface, Phase, Slave};
use super::logger::Logger;
use super::registry;
use crate::models::variables::{VarType, LOG_CATEGORIES};
use libc::{c_char, size_t};
use std::cell::{Cell, RefCell};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;
use std::sync::Once;

use fmi2Status::{fmi2Discard as DISCARD, fmi2Error as ERROR, fmi2Fatal as FATAL, fmi2OK as OK};

/// A master that passes more than this many times the number of variables of a type in one
/// get or set call has lied about `nvr`: the call is refused before the arrays are touched.
pub const MAX_NVR_FACTOR: usize = 16;

pub(super) struct Component {
    pub(super) slave: Box<dyn Slave>,
}

/// An FMU state: the serialized bytes. Owned by the instance that made it (see [`handles`]).
pub(super) struct FmuState {
    pub(super) bytes: Vec<u8>,
}

thread_local! {
    static IN_FMU: Cell<bool> = const { Cell::new(false) };
    static PANIC_MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_FMU.with(|f| f.get()) {
                let text = info.to_string();
                PANIC_MESSAGE.with(|m| *m.borrow_mut() = Some(text));
            } else {
                previous(info);
            }
        }));
    });
}

/// Run `f` inside the panic fence; `Err` carries the panic message.
pub(super) fn fenced<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    install_panic_hook();
    let was = IN_FMU.with(|x| x.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_FMU.with(|x| x.set(was));
    r.map_err(|_| {
        PANIC_MESSAGE
            .with(|m| m.borrow_mut().take())
            .unwrap_or_else(|| "unknown panic".into())
    })
}

/// The instance behind `c`, if `c` is a live component (never dereferenced otherwise).
pub(super) unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Component> {
    if handles::is_component(c as usize) {
        (c as *mut Component).as_mut()
    } else {
        None
    }
}

/// Run an operation on the instance behind `c`.
pub(super) unsafe fn with(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut dyn Slave) -> fmi2Status,
) -> fmi2Status {
    let Some(comp) = component(c) else {
        return ERROR;
    };
    let slave = &mut *comp.slave;
    if slave.phase() == Phase::Fatal {
        slave.logger().fatal(&format!("{function} cannot be called: the instance is in the fatal state (only fmi2FreeInstance is allowed)."));
        return FATAL;
    }
    if slave.logger().calls_enabled() {
        slave.logger().call(function);
    }
    match fenced(|| f(&mut *slave)) {
        Ok(s) => s,
        Err(msg) => {
            slave.logger().fatal(&format!(
                "{function} failed internally ({msg}); the instance is unusable, free it."
            ));
            slave.set_fatal();
            FATAL
        }
    }
}

/// A C array as a slice; `None` for a NULL pointer with a nonzero length.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: size_t) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

pub(super) unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

pub(super) fn null_argument(s: &mut dyn Slave, function: &str, what: &str) -> fmi2Status {
    s.fail(&format!("{function}: the argument {what} is NULL."))
}

/// Refuse an `nvr` more than [`MAX_NVR_FACTOR`] times the number of variables of the type
/// (`None`: String, of which these models have none), before any array is touched.
fn plausible_count(
    s: &mut dyn Slave,
    function: &str,
    nvr: size_t,
    ty: Option<VarType>,
) -> Result<(), fmi2Status> {
    let have = ty.map_or(0, |t| s.variable_count(t));
    let limit = MAX_NVR_FACTOR * have.max(1);
    if nvr > limit {
        return Err(s.fail(&format!(
            "{function}: nvr = {nvr} is impossible: the model has {have} variables of this type (at most {limit} value references are accepted in one call)."
        )));
    }
    Ok(())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

pub(super) unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: libc::c_int,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    fenced(|| {
        let (callback, env) = match functions.as_ref() {
            Some(f) => (f.logger, f.componentEnvironment),
            None => (None, ptr::null_mut()),
        };
        let name = c_str(instanceName);
        let logger = Logger::new(callback, env, name.unwrap_or("?"), loggingOn != fmi2False);
        if name.is_none() {
            logger.error("fmi2Instantiate: instanceName is NULL or not UTF-8.");
            return ptr::null_mut();
        }
        let interface = match fmuType {
            t if t == fmi2CoSimulation => Interface::CoSimulation,
            t if t == fmi2ModelExchange => Interface::ModelExchange,
            _ => {
                logger.error(&format!("fmi2Instantiate: fmuType {fmuType} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)."));
                return ptr::null_mut();
            }
        };
        let Some(guid) = c_str(fmuGUID) else {
            logger.error("fmi2Instantiate: fmuGUID is NULL or not UTF-8.");
            return ptr::null_mut();
        };
        match registry::create(guid, interface, logger) {
            Ok(slave) => {
                let c = Box::into_raw(Box::new(Component { slave }));
                handles::add_component(c as usize);
                c as fmi2Component
            }
            Err((logger, why)) => {
                logger.error(&why);
                ptr::null_mut()
            }
        }
    })
    .unwrap_or(ptr::null_mut())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = fenced(|| {
        if component(c).is_some() {
            // The states the instance still owns go with it (FMI 2.0, 2.1.6); the master's
            // pointers to them are dead from here on (see `handles`).
            for s in handles::remove_component(c as usize) {
                drop(Box::from_raw(s as *mut FmuState));
            }
            drop(Box::from_raw(c as *mut Component));
        }
    });
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    with(c, "fmi2SetDebugLogging", |s| {
        let limit = MAX_NVR_FACTOR * LOG_CATEGORIES.len();
        if nCategories > limit {
            return s.fail(&format!("fmi2SetDebugLogging: nCategories = {nCategories} is impossible: the model declares {} log categories (at most {limit} names are accepted in one call).", LOG_CATEGORIES.len()));
        }
        let Some(cats) = slice(categories, nCategories) else {
            return null_argument(s, "fmi2SetDebugLogging", "categories");
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match c_str(p) {
                Some(n) => names.push(n),
                None => {
                    return s.fail("fmi2SetDebugLogging: a category name is NULL or not UTF-8.")
                }
            }
        }
        // Test builds only (`--features panic-probe`, never packaged into an FMU): a way to
        // show on every platform that a panic inside the library is fenced.
        #[cfg(feature = "panic-probe")]
        if names.contains(&"panic-probe") {
            panic!("panic-probe: a deliberate panic inside fmi2SetDebugLogging");
        }
        s.set_debug_logging(loggingOn != fmi2False, &names)
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetupExperiment", |s| {
        s.setup_experiment(
            startTime,
            (stopTimeDefined != fmi2False).then_some(stopTime),
            (toleranceDefined != fmi2False).then_some(tolerance),
        )
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterInitializationMode", |s| {
        s.enter_initialization()
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2ExitInitializationMode", |s| s.exit_initialization())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Terminate", |s| s.terminate())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Reset", |s| s.reset())
}

macro_rules! getter {
    ($name:ident, $t:ty, $variant:ident) => {
        #[cfg_attr(not(feature = "fmi3"), no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: size_t,
            value: *mut $t,
        ) -> fmi2Status {
            const NAME: &str = stringify!($name);
            with(c, NAME, |s| {
                if let Err(st) = plausible_count(s, NAME, nvr, Some(VarType::$variant)) {
                    return st;
                }
                let Some(vrs) = slice(vr, nvr) else {
                    return null_argument(s, NAME, "vr");
                };
                let Some(out) = slice_mut(value, nvr) else {
                    return null_argument(s, NAME, "value");
                };
                s.get(NAME, vrs, Buf::$variant(out))
            })
        }
    };
}

macro_rules! setter {
    ($name:ident, $t:ty, $variant:ident) => {
        #[cfg_attr(not(feature = "fmi3"), no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: size_t,
            value: *const $t,
        ) -> fmi2Status {
            const NAME: &str = stringify!($name);
            with(c, NAME, |s| {
                if let Err(st) = plausible_count(s, NAME, nvr, Some(VarType::$variant)) {
                    return st;
                }
                let Some(vrs) = slice(vr, nvr) else {
                    return null_argument(s, NAME, "vr");
                };
                let Some(data) = slice(value, nvr) else {
                    return null_argument(s, NAME, "value");
                };
                s.set(NAME, vrs, Data::$variant(data))
            })
        }
    };
}

getter!(fmi2GetReal, fmi2Real, Real);
getter!(fmi2GetInteger, fmi2Integer, Integer);
getter!(fmi2GetBoolean, fmi2Boolean, Boolean);
setter!(fmi2SetReal, fmi2Real, Real);
setter!(fmi2SetInteger, fmi2Integer, Integer);
setter!(fmi2SetBoolean, fmi2Boolean, Boolean);

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    _value: *mut fmi2String,
) -> fmi2Status {
    with(c, "fmi2GetString", |s| {
        if let Err(st) = plausible_count(s, "fmi2GetString", nvr, None) {
            return st;
        }
        match slice(vr, nvr) {
            Some(vrs) => s.string_access("fmi2GetString", vrs),
            None => null_argument(s, "fmi2GetString", "vr"),
        }
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    _value: *const fmi2String,
) -> fmi2Status {
    with(c, "fmi2SetString", |s| {
        if let Err(st) = plausible_count(s, "fmi2SetString", nvr, None) {
            return st;
        }
        match slice(vr, nvr) {
            Some(vrs) => s.string_access("fmi2SetString", vrs),
            None => null_argument(s, "fmi2SetString", "vr"),
        }
    })
}

/// Put `bytes` into the state `*state` points to when it is a live state (FMI 2.0: an existing
/// state is overwritten), or into a new one owned by the instance `c`. A non-NULL `*state` that
/// is not a live state (stale, or garbage from an uninitialised variable) is not read: a new
/// state replaces it.
pub(super) unsafe fn store_state(c: fmi2Component, state: *mut fmi2FMUstate, bytes: Vec<u8>) {
    match state_box(*state) {
        Some(existing) => existing.bytes = bytes,
        None => {
            let p = Box::into_raw(Box::new(FmuState { bytes }));
            handles::add_state(p as usize, c as usize);
            *state = p as fmi2FMUstate;
        }
    }
}

/// The state behind `p`, if `p` is a live FMU state (never dereferenced otherwise).
pub(super) unsafe fn state_box<'a>(p: fmi2FMUstate) -> Option<&'a mut FmuState> {
    if handles::is_state(p as usize) {
        (p as *mut FmuState).as_mut()
    } else {
        None
    }
}

pub(super) const NOT_A_STATE: &str = "is NULL, or not a live FMU state of these FMUs (never made by fmi2GetFMUstate or fmi2DeSerializeFMUstate, already freed, or freed with its instance)";

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with(c, "fmi2GetFMUstate", |s| {
        if state.is_null() {
            return null_argument(s, "fmi2GetFMUstate", "FMUstate");
        }
        let bytes = match s.save_state("fmi2GetFMUstate") {
            Ok(b) => b,
            Err(st) => return st,
        };
        store_state(c, state, bytes);
        OK
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with(c, "fmi2SetFMUstate", |s| match state_box(state) {
        Some(st) => s.restore_state("fmi2SetFMUstate", &st.bytes),
        None => s.fail(&format!("fmi2SetFMUstate: the FMUstate {NOT_A_STATE}.")),
    })
}

/// FMI 2.0 (2.1.8): "If a null pointer is provided, the call is ignored": both a NULL `state`
/// and a pointer to a NULL state return fmi2OK and change nothing. A live state is freed (by
/// whichever instance of these FMUs it belongs to) and `*state` set to NULL.
#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, "fmi2FreeFMUstate", |s| {
        if state.is_null() || (*state).is_null() {
            return OK;
        }
        if handles::remove_state(*state as usize) {
            drop(Box::from_raw(*state as *mut FmuState));
            *state = ptr::null_mut();
            OK
        } else {
            s.fail(&format!("fmi2FreeFMUstate: the FMUstate {NOT_A_STATE}."))
        }
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    with(c, "fmi2SerializedFMUstateSize", |s| {
        match (state_box(state), size.is_null()) {
            (Some(st), false) => {
                *size = st.bytes.len();
                OK
            }
            (None, _) => s.fail(&format!(
                "fmi2SerializedFMUstateSize: the FMUstate {NOT_A_STATE}."
            )),
            (_, true) => null_argument(s, "fmi2SerializedFMUstateSize", "size"),
        }
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    with(c, "fmi2SerializeFMUstate", |s| {
        let Some(st) = state_box(state) else {
            return s.fail(&format!(
                "fmi2SerializeFMUstate: the FMUstate {NOT_A_STATE}."
            ));
        };
        if size < st.bytes.len() {
            let msg = format!(
                "fmi2SerializeFMUstate: the buffer holds {size} bytes, the state needs {}.",
                st.bytes.len()
            );
            return s.fail(&msg);
        }
        let Some(out) = slice_mut(bytes as *mut u8, st.bytes.len()) else {
            return null_argument(s, "fmi2SerializeFMUstate", "serializedState");
        };
        out.copy_from_slice(&st.bytes);
        OK
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, "fmi2DeSerializeFMUstate", |s| {
        // A size far beyond any state of this model is a lie about the buffer: refuse it before
        // reading (the state's own length fields are checked against `size` in decoding).
        let limit = MAX_NVR_FACTOR * s.serialized_size();
        if size > limit {
            return s.fail(&format!("fmi2DeSerializeFMUstate: size = {size} bytes is impossible for a state of this model (its states take about {} bytes; at most {limit} are accepted).", s.serialized_size()));
        }
        let Some(data) = slice(bytes as *const u8, size) else {
            return null_argument(s, "fmi2DeSerializeFMUstate", "serializedState");
        };
        if state.is_null() {
            return null_argument(s, "fmi2DeSerializeFMUstate", "FMUstate");
        }
        if let Err(why) = s.check_state(data) {
            return s.fail(&format!(
                "fmi2DeSerializeFMUstate: the bytes were rejected: {why}."
            ));
        }
        store_state(c, state, data.to_vec());
        OK
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: size_t,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: size_t,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    with(c, F, |s| {
        if let Err(st) = plausible_count(s, F, nUnknown, Some(VarType::Real))
            .and_then(|()| plausible_count(s, F, nKnown, Some(VarType::Real)))
        {
            return st;
        }
        let Some(unknowns) = slice(vUnknown_ref, nUnknown) else {
            return null_argument(s, F, "vUnknown_ref");
        };
        let Some(knowns) = slice(vKnown_ref, nKnown) else {
            return null_argument(s, F, "vKnown_ref");
        };
        let Some(seed) = slice(dvKnown, nKnown) else {
            return null_argument(s, F, "dvKnown");
        };
        let Some(out) = slice_mut(dvUnknown, nUnknown) else {
            return null_argument(s, F, "dvUnknown");
        };
        s.directional_derivative(F, false, unknowns, knowns, seed, out)
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetRealInputDerivatives", |s| {
        s.fail("fmi2SetRealInputDerivatives is not supported: this FMU holds inputs constant over a step (canInterpolateInputs = false).")
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetRealOutputDerivatives", |s| {
        s.fail("fmi2GetRealOutputDerivatives is not supported: this FMU provides no output derivatives (maxOutputDerivativeOrder = 0).")
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with(c, "fmi2DoStep", |s| {
        s.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2CancelStep", |s| {
        s.fail("fmi2CancelStep: no step is in progress (this FMU never returns fmi2Pending).")
    })
}

/// The status functions other than Real and Boolean: nothing to report, which FMI 2.0 answers
/// with fmi2Discard.
unsafe fn no_status(c: fmi2Component, function: &str, out_is_null: bool) -> fmi2Status {
    with(c, function, |s| match s.status_allowed(function) {
        OK if out_is_null => null_argument(s, function, "value"),
        OK => DISCARD,
        st => st,
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    no_status(c, "fmi2GetStatus", value.is_null())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    no_status(c, "fmi2GetIntegerStatus", value.is_null())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    no_status(c, "fmi2GetStringStatus", value.is_null())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetRealStatus", |s| {
        if value.is_null() {
            return null_argument(s, "fmi2GetRealStatus", "value");
        }
        let (st, v) = s.real_status(kind);
        if st == OK {
            *value = v;
        }
        st
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with(c, "fmi2GetBooleanStatus", |s| {
        if value.is_null() {
            return null_argument(s, "fmi2GetBooleanStatus", "value");
        }
        let (st, v) = s.boolean_status(kind);
        if st == OK {
            *value = v as fmi2Boolean;
        }
        st
    })
}

// ---------------------------------------------------------------------------------------------
// Model Exchange

/// Run a Model Exchange function that fills or reads an array of the `n` continuous states
/// (`expected`: how many the model has; 0 for event indicators): the state machine first, then
/// the count and the pointer.
unsafe fn with_states<T>(
    c: fmi2Component,
    function: &str,
    call: Call,
    n: size_t,
    expected: fn(&dyn Slave) -> usize,
    p: *mut T,
    f: impl FnOnce(&mut dyn Slave, &mut [T]) -> fmi2Status,
) -> fmi2Status {
    with(c, function, |s| {
        if s.allowed(function, call) != OK {
            return ERROR;
        }
        let have = expected(s);
        if n != have {
            let msg = format!("{function}: the array has {n} elements, the model has {have}.");
            return s.fail(&msg);
        }
        match slice_mut(p, n) {
            Some(x) => f(s, x),
            None => null_argument(s, function, "the array"),
        }
    })
}

fn states_of(s: &dyn Slave) -> usize {
    s.state_count()
}

fn no_indicators(_: &dyn Slave) -> usize {
    0
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterEventMode", |s| s.enter_event_mode())
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    with(c, "fmi2NewDiscreteStates", |s| {
        if s.allowed("fmi2NewDiscreteStates", Call::NewDiscreteStates) != OK {
            return ERROR;
        }
        if eventInfo.is_null() {
            return null_argument(s, "fmi2NewDiscreteStates", "fmi2eventInfo");
        }
        let (st, info) = s.new_discrete_states();
        if matches!(st, OK | DISCARD) {
            let b = |x: bool| x as fmi2Boolean;
            *eventInfo = fmi2EventInfo {
                newDiscreteStatesNeeded: b(info.new_discrete_states_needed),
                terminateSimulation: b(info.terminate_simulation),
                nominalsOfContinuousStatesChanged: b(info.nominals_changed),
                valuesOfContinuousStatesChanged: b(info.values_changed),
                nextEventTimeDefined: b(info.next_event_time.is_some()),
                nextEventTime: info.next_event_time.unwrap_or(0.0),
            };
        }
        st
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterContinuousTimeMode", |s| {
        s.enter_continuous_time_mode()
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    const NAME: &str = "fmi2CompletedIntegratorStep";
    with(c, NAME, |s| {
        if s.allowed(NAME, Call::CompletedIntegratorStep) != OK {
            return ERROR;
        }
        if enterEventMode.is_null() {
            return null_argument(s, NAME, "enterEventMode");
        }
        if terminateSimulation.is_null() {
            return null_argument(s, NAME, "terminateSimulation");
        }
        let (st, event, terminate) = s.completed_integrator_step();
        if st == OK {
            *enterEventMode = event as fmi2Boolean;
            *terminateSimulation = terminate as fmi2Boolean;
        }
        st
    })
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    with(c, "fmi2SetTime", |s| s.set_time(time))
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: size_t,
) -> fmi2Status {
    let call = Call::SetContinuousStates;
    with_states(
        c,
        "fmi2SetContinuousStates",
        call,
        nx,
        states_of,
        x as *mut fmi2Real,
        |s, x| s.set_continuous_states(x),
    )
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    let call = Call::GetDerivatives;
    with_states(
        c,
        "fmi2GetDerivatives",
        call,
        nx,
        states_of,
        derivatives,
        |s, dx| s.get_derivatives(dx),
    )
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: size_t,
) -> fmi2Status {
    let call = Call::GetContinuousStates;
    with_states(
        c,
        "fmi2GetEventIndicators",
        call,
        ni,
        no_indicators,
        eventIndicators,
        |s, z| s.get_event_indicators(z),
    )
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    let call = Call::GetContinuousStates;
    with_states(
        c,
        "fmi2GetContinuousStates",
        call,
        nx,
        states_of,
        x,
        |s, x| s.get_continuous_states(x),
    )
}

#[cfg_attr(not(feature = "fmi3"), no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    let call = Call::GetNominalsOfContinuousStates;
    let name = "fmi2GetNominalsOfContinuousStates";
    with_states(c, name, call, nx, states_of, x_nominal, |s, x| {
        s.get_nominals(x)
    })
}
