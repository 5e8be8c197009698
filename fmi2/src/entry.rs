//! The bodies of the FMI 2.0 Co-Simulation entry points, generic over the [`Model`]:
//! [`crate::export_fmi2`] exports each as `fmi2X` for one model type.
//!
//! Each function turns pointers into safe values, calls [`Slave`] inside [`guarded`] (no
//! panic crosses the C boundary, and a panic is logged, not printed) and maps the result
//! to an `fmi2Status`; every refusal is logged as `"fmi2X: ..."` through the importer's
//! logger. Nothing global but the panic hook (installed once, silent only inside our
//! calls) and the registry of the FMU states handed out ([`STATES`]): an instance is a heap object owned by the importer, usable from any thread, and
//! the memory-management callbacks are never called.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::cell::Cell;
use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, PanicHookInfo, catch_unwind};
use std::sync::{Mutex, MutexGuard, Once, PoisonError};

use crate::model::Model;
use crate::resources::resource_folder;
use crate::slave::{Call, LogSink, Refusal, Slave, Snapshot, Status};
use crate::types::*;

const FMI2_COSIMULATION: fmi2Type = 1;
const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
const ERROR: fmi2Status = Status::Error as fmi2Status;

static TYPES_PLATFORM: &CStr = c"default";
static VERSION: &CStr = c"2.0";

/// The C string `s` (lossy UTF-8), or None for NULL.
pub unsafe fn c_str(s: fmi2String) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: the importer passes a NUL-terminated string.
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

/// `text` as a C string, its NUL bytes (which C cannot carry) dropped.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "")).unwrap_or_default()
}

/// Logger built from the importer's callbacks; the message goes through "%s".
fn log_sink(functions: *const fmi2CallbackFunctions, name: &str) -> LogSink {
    // SAFETY: the importer keeps the callback struct alive for the instance's lifetime
    // (FMI 2.0 §2.1.5); a NULL struct or logger means no logging.
    let (logger, env) = match unsafe { functions.as_ref() } {
        Some(f) => (f.logger, f.componentEnvironment as usize),
        None => (None, 0),
    };
    let name = c_string(name);
    Box::new(move |status, category, message| {
        if let Some(logger) = logger {
            let (category, message) = (c_string(category), c_string(message));
            // SAFETY: a valid logger function from the importer.
            unsafe {
                logger(
                    env as *mut c_void,
                    name.as_ptr(),
                    status as fmi2Status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    })
}

thread_local! {
    /// Where the panic hook writes the description of a panic on this thread while one of
    /// our entry points runs; NULL outside them. A raw pointer, so that the thread-local
    /// has no destructor: importers (fmpy) unload the library while their threads live on,
    /// and a destructor registered by an unloaded library crashes at thread exit.
    static PANIC_SLOT: Cell<*mut Option<String>> = const { Cell::new(std::ptr::null_mut()) };
}

static PANIC_HOOK: Once = Once::new();

/// "panicked at file:line:column: message", on one line.
fn describe(info: &PanicHookInfo) -> String {
    let message = info.payload_as_str().unwrap_or("(no message)");
    let location = info
        .location()
        .map(|l| format!(" at {}:{}:{}", l.file(), l.line(), l.column()))
        .unwrap_or_default();
    format!("panicked{location}: {message}")
        .lines()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Runs `f`, catching a panic and returning its one-line description instead of letting
/// it print: a co-simulation master's stderr is not ours to write to. The panic hook
/// (installed once; this library has its own copy of std, so it is our hook alone)
/// captures panics of this thread while `f` runs and hands every other panic to the
/// hook it replaced.
pub fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    PANIC_HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let slot = PANIC_SLOT.with(Cell::get);
            if slot.is_null() {
                previous(info);
            } else {
                // SAFETY: a live `Option<String>` on the stack of `guarded` on this thread,
                // which clears the slot before that variable goes out of scope.
                unsafe { *slot = Some(describe(info)) };
            }
        }));
    });
    let mut panic: Option<String> = None;
    let outer = PANIC_SLOT.with(|slot| slot.replace(&raw mut panic));
    let result = catch_unwind(AssertUnwindSafe(|| {
        #[cfg(test)]
        tests::injected_panic();
        f()
    }));
    PANIC_SLOT.with(|slot| slot.set(outer));
    result.map_err(|_| panic.unwrap_or_else(|| "panicked".into()))
}

/// What lies behind the C pointer of an instance, for the entry points of any FMI
/// version: the [`Slave`] (state machine, logger, model), with whatever that version adds.
pub trait Instance {
    /// The model.
    type Model: Model;
    /// The state machine and the model.
    fn slave(&self) -> &Slave<Self::Model>;
    /// The same, to change.
    fn slave_mut(&mut self) -> &mut Slave<Self::Model>;
}

impl<M: Model> Instance for Slave<M> {
    type Model = M;
    fn slave(&self) -> &Slave<M> {
        self
    }
    fn slave_mut(&mut self) -> &mut Slave<M> {
        self
    }
}

/// Runs `f` on the instance behind `c`, catching panics and logging refusals as
/// `fmiNX: ...` (`func`).
pub fn with_instance<I: Instance>(
    c: fmi2Component,
    func: &str,
    f: impl FnOnce(&mut I) -> Result<Status, Refusal>,
) -> fmi2Status {
    // SAFETY: `c` is NULL or a pointer returned by fmi2Instantiate (fmi3Instantiate*) of
    // an `I`, and not yet freed.
    let Some(instance) = (unsafe { (c as *mut I).as_mut() }) else {
        return ERROR;
    };
    match guarded(|| f(instance)) {
        Ok(Ok(status)) => status as fmi2Status,
        Ok(Err((status, message))) => {
            let category = if status == Status::Warning {
                "logStatusWarning"
            } else {
                "logStatusError"
            };
            instance
                .slave()
                .log(status, category, &format!("{func}: {message}"));
            status as fmi2Status
        }
        Err(panic) => {
            instance.slave_mut().fail();
            let _ = guarded(|| {
                instance.slave().log(
                    Status::Error,
                    "logStatusError",
                    &format!(
                        "{func}: internal error ({panic}); the instance is unusable, free or reset it"
                    ),
                )
            });
            ERROR
        }
    }
}

/// The refusal of a NULL pointer `what`.
pub fn null_refusal(what: &str) -> Refusal {
    (Status::Error, format!("{what} is NULL"))
}

/// Slice from a C array; NULL is allowed only for an empty array.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], Refusal> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(null_refusal(what))
    } else {
        // SAFETY: the importer passes `n` valid elements.
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// Mutable slice from a C array; NULL is allowed only for an empty array.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Refusal> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(null_refusal(what))
    } else {
        // SAFETY: the importer passes room for `n` elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// The body of `fmi2GetTypesPlatform`.
pub fn fmi2GetTypesPlatform<M>() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

/// The body of `fmi2GetVersion`.
pub fn fmi2GetVersion<M>() -> *const c_char {
    VERSION.as_ptr()
}

/// The body of `fmi2Instantiate`.
pub unsafe fn fmi2Instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = guarded(|| {
        // SAFETY: NUL-terminated strings from the importer, or NULL.
        let (name, guid, location) = unsafe {
            (
                c_str(instanceName),
                c_str(fmuGUID),
                c_str(fmuResourceLocation),
            )
        };
        let name = name.unwrap_or_default();
        let log = log_sink(functions, &name);
        let refuse = |message: String| {
            log(
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if fmuType != FMI2_COSIMULATION {
            return refuse(format!(
                "fmuType {fmuType}: this FMU supports Co-Simulation (1) only"
            ));
        }
        let expected = M::description().guid();
        if guid.as_deref() != Some(expected.as_str()) {
            return refuse(format!(
                "GUID {guid:?} does not match this FMU's {expected}: the modelDescription.xml belongs to another build"
            ));
        }
        let resources = location.as_deref().and_then(resource_folder);
        Box::into_raw(Box::new(Slave::<M>::new(resources, log, loggingOn != 0))) as fmi2Component
    });
    instantiated(result, "fmi2Instantiate", || log_sink(functions, ""))
}

/// The new instance of an instantiation `func` that ran guarded, or NULL after a panic,
/// which is logged through `log()`.
pub fn instantiated(
    result: Result<*mut c_void, String>,
    func: &str,
    log: impl Fn() -> LogSink,
) -> *mut c_void {
    result.unwrap_or_else(|panic| {
        let _ = guarded(|| {
            log()(
                Status::Error,
                "logStatusError",
                &format!("{func}: internal error ({panic})"),
            )
        });
        std::ptr::null_mut()
    })
}

/// The body of `fmi2FreeInstance`.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    unsafe { free_instance::<Slave<M>>(c) }
}

/// Frees the instance `c` (an `I` made by `Box::into_raw`, or NULL) and the FMU states it
/// took (fmi2FreeInstance, fmi3FreeInstance).
pub unsafe fn free_instance<I: Instance>(c: fmi2Component) {
    if !c.is_null() {
        // SAFETY: created by Box::into_raw at instantiation, freed once.
        // A panic while dropping cannot be logged: the logger went with the instance.
        let _ = guarded(|| {
            free_states_of::<I::Model>(c);
            drop(unsafe { Box::from_raw(c as *mut I) })
        });
    }
}

/// The body of `fmi2SetDebugLogging`.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    _nCategories: usize,
    _categories: *const fmi2String,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetDebugLogging", |i| {
        i.logging_on = loggingOn != 0;
        Ok(Status::Ok)
    })
}

/// The body of `fmi2SetupExperiment`.
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetupExperiment", |i| {
        let stop = (stopTimeDefined != 0).then_some(stopTime);
        i.setup_experiment(startTime, stop).map(|_| Status::Ok)
    })
}

/// The body of `fmi2EnterInitializationMode`.
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode().map(|_| Status::Ok)
    })
}

/// The body of `fmi2ExitInitializationMode`.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// The body of `fmi2Terminate`.
pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2Terminate", |i| i.terminate().map(|_| Status::Ok))
}

/// The body of `fmi2Reset`.
pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2Reset", |i| i.reset().map(|_| Status::Ok))
}

/// The body of `fmi2GetReal`.
pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2GetReal", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(value, n, "value")?) };
        i.get_real(vr, out)
    })
}

/// The body of `fmi2GetInteger`.
pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2GetInteger", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(value, n, "value")?) };
        i.get_integer(vr, out)
    })
}

/// The body of `fmi2GetBoolean`.
pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2GetBoolean", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(value, n, "value")?) };
        let mut values = vec![false; n];
        let status = i.get_boolean(vr, &mut values)?;
        for (o, v) in out.iter_mut().zip(values) {
            *o = v as fmi2Boolean;
        }
        Ok(status)
    })
}

/// Reads the String variables `vrs` into `out`: C strings that live in the instance's
/// buffer until the next call (fmi2GetString, fmi3GetString).
pub fn hand_out_strings<M: Model>(
    slave: &mut Slave<M>,
    vrs: &[u32],
    out: &mut [*const c_char],
) -> Result<Status, Refusal> {
    let mut values = vec![String::new(); vrs.len()];
    let status = slave.get_string(vrs, &mut values)?;
    let buffer = slave.string_buffer();
    buffer.clear();
    buffer.extend(values.into_iter().map(|s| c_string(&s)));
    for (o, s) in out.iter_mut().zip(buffer.iter()) {
        *o = s.as_ptr();
    }
    Ok(status)
}

/// Sets the String variables `vrs` to the C strings `values` (fmi2SetString,
/// fmi3SetString); a NULL string is refused.
pub fn set_c_strings<M: Model>(
    slave: &mut Slave<M>,
    vrs: &[u32],
    values: &[*const c_char],
) -> Result<Status, Refusal> {
    let mut strings = Vec::with_capacity(values.len());
    for s in values {
        // SAFETY: NUL-terminated strings from the importer, or NULL.
        strings.push(unsafe { c_str(*s) }.ok_or_else(|| null_refusal("a string value"))?);
    }
    slave.set_string(vrs, &strings)
}

/// Strings handed out by fmi2GetString live in the instance's buffer until the next call.
pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2GetString", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(value, n, "value")?) };
        hand_out_strings(i, vr, out)
    })
}

/// The body of `fmi2SetReal`.
pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetReal", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, values) = unsafe { (slice(vr, n, "vr")?, slice(value, n, "value")?) };
        i.set_real(vr, values)
    })
}

/// The body of `fmi2SetInteger`.
pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetInteger", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, values) = unsafe { (slice(vr, n, "vr")?, slice(value, n, "value")?) };
        i.set_integer(vr, values)
    })
}

/// The body of `fmi2SetBoolean`.
pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetBoolean", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, values) = unsafe { (slice(vr, n, "vr")?, slice(value, n, "value")?) };
        let values: Vec<bool> = values.iter().map(|v| *v != 0).collect();
        i.set_boolean(vr, &values)
    })
}

/// The body of `fmi2SetString`.
pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetString", |i| {
        // SAFETY: arrays of `n` elements from the importer, each a C string.
        let (vr, values) = unsafe { (slice(vr, n, "vr")?, slice(value, n, "value")?) };
        set_c_strings(i, vr, values)
    })
}

/// The FMU states this library handed out and has not freed: address → (identifier of
/// the model whose [`Snapshot`] it is, the instance that took it). A state is read only when
/// it is here under the calling instance's model, so a pointer of another FMU (a mistake
/// FMI 2.0 leaves undefined), a freed state or garbage is refused, never dereferenced.
static STATES: Mutex<BTreeMap<usize, (&'static str, usize)>> = Mutex::new(BTreeMap::new());

fn states() -> MutexGuard<'static, BTreeMap<usize, (&'static str, usize)>> {
    STATES.lock().unwrap_or_else(PoisonError::into_inner)
}

/// The snapshot behind `state` when it is one of model `M`'s.
pub unsafe fn our_state<'a, M: Model>(
    state: fmi2FMUstate,
) -> Result<&'a mut Snapshot<M::Snapshot>, Refusal> {
    if state.is_null() {
        return Err(null_refusal("FMUstate"));
    }
    match states().get(&(state as usize)) {
        // SAFETY: registered by `register::<M>` as a live Box of this type.
        Some((model, _)) if *model == M::description().model_identifier => {
            Ok(unsafe { &mut *(state as *mut Snapshot<M::Snapshot>) })
        }
        Some((model, _)) => Err((
            Status::Error,
            format!(
                "an FMUstate of another FMU, `{model}`, not of this FMU `{}`",
                M::description().model_identifier,
            ),
        )),
        None => Err((
            Status::Error,
            "not an FMUstate of this FMU: never returned by fmi2GetFMUstate or fmi2DeSerializeFMUstate, or already freed".into(),
        )),
    }
}

/// A new FMU state of instance `c`, registered.
pub fn register<M: Model>(c: fmi2Component, snapshot: Snapshot<M::Snapshot>) -> fmi2FMUstate {
    let state = Box::into_raw(Box::new(snapshot));
    states().insert(
        state as usize,
        (M::description().model_identifier, c as usize),
    );
    state as fmi2FMUstate
}

/// Frees the registered state `state` of model `M`.
pub unsafe fn unregister<M: Model>(state: fmi2FMUstate) {
    states().remove(&(state as usize));
    // SAFETY: a Box made by `register::<M>`, now out of the registry: freed once.
    drop(unsafe { Box::from_raw(state as *mut Snapshot<M::Snapshot>) });
}

/// Frees the states instance `c` took that its importer did not free (fmi2FreeInstance
/// frees all memory the instance allocated, FMI 2.0 §2.1.5).
pub fn free_states_of<M: Model>(c: fmi2Component) {
    let model = M::description().model_identifier;
    let owned: Vec<usize> = states()
        .iter()
        .filter(|(_, (m, owner))| *m == model && *owner == c as usize)
        .map(|(state, _)| *state)
        .collect();
    for state in owned {
        // SAFETY: registered under this model's identifier.
        unsafe { unregister::<M>(state as fmi2FMUstate) };
    }
}

/// The body of `fmi2GetFMUstate` (`func`), for any [`Instance`].
pub unsafe fn get_fmu_state<I: Instance>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    func: &str,
) -> fmi2Status {
    with_instance::<I>(c, func, |i| {
        // SAFETY: a slot the importer owns, holding NULL or a state of ours that may be
        // overwritten in place (FMI 2.0 §2.1.8, FMI 3.0 §2.2.11).
        let slot = unsafe { state.as_mut() }.ok_or_else(|| null_refusal("FMUstate"))?;
        let snapshot = i.slave().snapshot()?;
        if slot.is_null() {
            *slot = register::<I::Model>(c, snapshot);
        } else {
            // SAFETY: checked against the registry.
            *unsafe { our_state::<I::Model>(*slot) }? = snapshot;
        }
        Ok(Status::Ok)
    })
}

/// The body of `fmi2GetFMUstate`.
pub unsafe fn fmi2GetFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { get_fmu_state::<Slave<M>>(c, state, "fmi2GetFMUstate") }
}

/// The body of `fmi2SetFMUstate` (`func`), for any [`Instance`].
pub unsafe fn set_fmu_state<I: Instance>(
    c: fmi2Component,
    state: fmi2FMUstate,
    func: &str,
) -> fmi2Status {
    with_instance::<I>(c, func, |i| {
        // SAFETY: checked against the registry.
        let snapshot = unsafe { our_state::<I::Model>(state) }?;
        i.slave_mut().restore(snapshot).map(|_| Status::Ok)
    })
}

/// The body of `fmi2SetFMUstate`.
pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { set_fmu_state::<Slave<M>>(c, state, "fmi2SetFMUstate") }
}

/// The body of `fmi2FreeFMUstate` (`func`), for any [`Instance`].
pub unsafe fn free_fmu_state<I: Instance>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    func: &str,
) -> fmi2Status {
    with_instance::<I>(c, func, |_| {
        // SAFETY: a slot the importer owns (or NULL); cleared after freeing.
        if let Some(slot) = unsafe { state.as_mut() }
            && !slot.is_null()
        {
            // SAFETY: checked against the registry, then freed once.
            unsafe {
                our_state::<I::Model>(*slot)?;
                unregister::<I::Model>(*slot);
            }
            *slot = std::ptr::null_mut();
        }
        Ok(Status::Ok)
    })
}

/// The body of `fmi2FreeFMUstate`.
pub unsafe fn fmi2FreeFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { free_fmu_state::<Slave<M>>(c, state, "fmi2FreeFMUstate") }
}

/// The body of `fmi2SerializedFMUstateSize` (`func`), for any [`Instance`].
pub unsafe fn serialized_fmu_state_size<I: Instance>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
    func: &str,
) -> fmi2Status {
    with_instance::<I>(c, func, |_| {
        // SAFETY: checked against the registry; a slot for the size.
        let snapshot = unsafe { our_state::<I::Model>(state) }?;
        let size = unsafe { size.as_mut() }.ok_or_else(|| null_refusal("size"))?;
        *size = snapshot.to_bytes().map_err(|e| (Status::Error, e))?.len();
        Ok(Status::Ok)
    })
}

/// The body of `fmi2SerializedFMUstateSize`.
pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe { serialized_fmu_state_size::<Slave<M>>(c, state, size, "fmi2SerializedFMUstateSize") }
}

/// The body of `fmi2SerializeFMUstate` (`func`), for any [`Instance`].
pub unsafe fn serialize_fmu_state<I: Instance>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut u8,
    size: usize,
    func: &str,
) -> fmi2Status {
    with_instance::<I>(c, func, |_| {
        // SAFETY: checked against the registry; a buffer of `size` bytes.
        let snapshot = unsafe { our_state::<I::Model>(state) }?;
        let data = snapshot.to_bytes().map_err(|e| (Status::Error, e))?;
        if data.len() > size {
            return Err((
                Status::Error,
                format!("buffer of {size} bytes is too small: {} needed", data.len()),
            ));
        }
        let out = unsafe { slice_mut(bytes, data.len(), "serializedState")? };
        out.copy_from_slice(&data);
        Ok(Status::Ok)
    })
}

/// The body of `fmi2SerializeFMUstate`.
pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        serialize_fmu_state::<Slave<M>>(c, state, bytes as *mut u8, size, "fmi2SerializeFMUstate")
    }
}

/// The body of `fmi2DeSerializeFMUstate` (`func`), for any [`Instance`]: a state of this
/// FMU (its tag) with values in range ([`Model::validate`]), else an error.
pub unsafe fn deserialize_fmu_state<I: Instance>(
    c: fmi2Component,
    bytes: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
    func: &str,
) -> fmi2Status {
    with_instance::<I>(c, func, |i| {
        // SAFETY: `size` bytes from the importer, and a slot for the new state.
        let data = unsafe { slice(bytes, size, "serializedState")? };
        let slot = unsafe { state.as_mut() }.ok_or_else(|| null_refusal("FMUstate"))?;
        let snapshot = Snapshot::<<I::Model as Model>::Snapshot>::from_bytes::<I::Model>(
            data,
            i.slave().guid(),
        )
        .map_err(|e| (Status::Error, e))?;
        *slot = register::<I::Model>(c, snapshot);
        Ok(Status::Ok)
    })
}

/// The body of `fmi2DeSerializeFMUstate`.
pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        deserialize_fmu_state::<Slave<M>>(
            c,
            bytes as *const u8,
            size,
            state,
            "fmi2DeSerializeFMUstate",
        )
    }
}

/// The body of `fmi2GetDirectionalDerivative`.
pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _vUnknown: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2GetDirectionalDerivative", |_| {
        Err((
            Status::Error,
            "not supported (providesDirectionalDerivative=false)".into(),
        ))
    })
}

/// The body of `fmi2SetRealInputDerivatives`.
pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2SetRealInputDerivatives", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, order, value) = unsafe {
            (
                slice(vr, n, "vr")?,
                slice(order, n, "order")?,
                slice(value, n, "value")?,
            )
        };
        i.set_input_derivatives(vr, order, value)
    })
}

/// The body of `fmi2GetRealOutputDerivatives`.
pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2GetRealOutputDerivatives", |i| {
        // SAFETY: arrays of `n` elements from the importer.
        let (vr, order, out) = unsafe {
            (
                slice(vr, n, "vr")?,
                slice(order, n, "order")?,
                slice_mut(value, n, "value")?,
            )
        };
        i.get_output_derivatives(vr, order, out)
    })
}

/// The body of `fmi2DoStep`.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2DoStep", |i| {
        i.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

/// The body of `fmi2CancelStep`.
pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<Slave<M>>(c, "fmi2CancelStep", |_| {
        Err((
            Status::Error,
            "no step is pending: fmi2DoStep always completes synchronously".into(),
        ))
    })
}

/// Shared body of the status queries this FMU cannot answer (it never runs asynchronously).
fn no_status<M: Model>(c: fmi2Component, func: &str) -> fmi2Status {
    with_instance::<Slave<M>>(c, func, |i| {
        i.check(Call::GetStatus)?;
        Err((
            Status::Discard,
            "this status is not provided (steps never run asynchronously)".into(),
        ))
    })
}

/// The body of `fmi2GetStatus`.
pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    no_status::<M>(c, "fmi2GetStatus")
}

/// The body of `fmi2GetRealStatus`.
pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    if s != FMI2_LAST_SUCCESSFUL_TIME {
        return no_status::<M>(c, "fmi2GetRealStatus");
    }
    with_instance::<Slave<M>>(c, "fmi2GetRealStatus", |i| {
        // SAFETY: a slot for one value.
        let slot = unsafe { value.as_mut() }.ok_or_else(|| null_refusal("value"))?;
        *slot = i.last_successful_time()?;
        Ok(Status::Ok)
    })
}

/// The body of `fmi2GetIntegerStatus`.
pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    no_status::<M>(c, "fmi2GetIntegerStatus")
}

/// The body of `fmi2GetBooleanStatus`.
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Boolean,
) -> fmi2Status {
    no_status::<M>(c, "fmi2GetBooleanStatus")
}

/// The body of `fmi2GetStringStatus`.
pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    no_status::<M>(c, "fmi2GetStringStatus")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::StepError;
    use crate::model_description::Description;
    use std::sync::Mutex;

    /// The smallest model: no variables, a step that always completes.
    struct Probe(());

    static PROBE: Description<()> = Description {
        model_identifier: "Probe",
        ..crate::model_description::tests::EMPTY
    };

    impl Model for Probe {
        type Values = ();
        type Snapshot = ();
        fn description() -> &'static Description<()> {
            &PROBE
        }
        fn new(_: Option<std::path::PathBuf>) -> Self {
            Probe(())
        }
        fn values(&self) -> &() {
            &self.0
        }
        fn values_mut(&mut self) -> &mut () {
            &mut self.0
        }
        fn update_initial_outputs(&mut self) -> Result<(), String> {
            Ok(())
        }
        fn initialize(&mut self) -> Result<(), String> {
            Ok(())
        }
        fn do_step(&mut self, _: f64) -> Result<(), StepError> {
            Ok(())
        }
        fn snapshot(&self) {}
        fn validate(_: &()) -> Result<(), String> {
            Ok(())
        }
        fn restore(&mut self, _: &()) -> Result<(), String> {
            Ok(())
        }
    }

    thread_local! {
        static INJECT_PANIC: Cell<bool> = const { Cell::new(false) };
    }

    /// Panics if the test asked for it, once, in the next guarded call of this thread.
    pub(super) fn injected_panic() {
        if INJECT_PANIC.with(|p| p.replace(false)) {
            panic!("panic injected by a test\nwith a second line");
        }
    }

    /// What the C logger of the `fmi` crate (a real C-variadic function that formats the
    /// message with vsnprintf) hands to the `log` facade.
    struct Collect(Mutex<Vec<String>>);

    impl log::Log for Collect {
        fn enabled(&self, _: &log::Metadata) -> bool {
            true
        }
        fn log(&self, record: &log::Record) {
            self.0.lock().unwrap().push(record.args().to_string());
        }
        fn flush(&self) {}
    }

    static LOGGED: Collect = Collect(Mutex::new(Vec::new()));

    fn last_logged() -> String {
        LOGGED.0.lock().unwrap().last().cloned().unwrap_or_default()
    }

    #[test]
    fn panics_in_entry_points_reach_the_logger_and_not_stderr() {
        // The child runs the entry points with injected panics and a real C logger; its
        // stderr is the process's own (--nocapture), as a host's would be.
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--ignored",
                "--exact",
                "entry::tests::panic_routing_child",
                "--nocapture",
                "--test-threads=1",
            ])
            .env("RUST_BACKTRACE", "1")
            .output()
            .unwrap();
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert!(out.status.success(), "{stdout}\n{stderr}");
        assert!(stdout.contains("1 passed"), "the child ran: {stdout}");
        assert!(
            !stderr.contains("panic injected"),
            "nothing printed: {stderr}"
        );
        assert!(
            stderr.contains("a panic outside any FMU call"),
            "other panics still go to the previous hook: {stderr}"
        );
    }

    #[test]
    #[ignore = "run in a child process by panics_in_entry_points_reach_the_logger_and_not_stderr"]
    fn panic_routing_child() {
        log::set_logger(&LOGGED).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
        type CrateLogger = unsafe extern "C" fn(
            *mut c_void,
            *const c_char,
            std::ffi::c_uint,
            *const c_char,
            *const c_char,
            ...
        );
        let handler = fmi::fmi2::binding::logger::callback_logger_handler as CrateLogger;
        let functions = fmi2CallbackFunctions {
            // SAFETY: the same C signature; fmi2Status is a C enum (c_uint in bindgen).
            logger: Some(unsafe {
                std::mem::transmute::<CrateLogger, fmi2CallbackLogger>(handler)
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let guid = CString::new(PROBE.guid()).unwrap();
        let instantiate = || unsafe {
            fmi2Instantiate::<Probe>(
                c"child".as_ptr(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &functions,
                0,
                0,
            )
        };
        let location = format!("panicked at {}:", file!());
        let injected = "panic injected by a test with a second line";

        INJECT_PANIC.with(|p| p.set(true));
        assert!(instantiate().is_null());
        let logged = last_logged();
        assert!(
            logged.starts_with("fmi2Instantiate: internal error (")
                && logged.contains(&location)
                && logged.contains(injected),
            "{logged}"
        );

        let c = instantiate();
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi2SetupExperiment::<Probe>(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi2EnterInitializationMode::<Probe>(c), 0);
            assert_eq!(fmi2ExitInitializationMode::<Probe>(c), 0);
            INJECT_PANIC.with(|p| p.set(true));
            assert_eq!(fmi2DoStep::<Probe>(c, 0.0, 0.01, 1), ERROR);
            let logged = last_logged();
            assert!(
                logged.starts_with("fmi2DoStep: internal error (")
                    && logged.contains(&location)
                    && logged.contains(injected)
                    && logged.ends_with("the instance is unusable, free or reset it")
                    && !logged.contains('\n'),
                "one line with message and location: {logged}"
            );
            assert_eq!(fmi2DoStep::<Probe>(c, 0.0, 0.01, 1), ERROR, "unusable");
            assert!(last_logged().contains("Illegal call sequence"));
            assert_eq!(fmi2Reset::<Probe>(c), 0);
            assert_eq!(fmi2SetupExperiment::<Probe>(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi2EnterInitializationMode::<Probe>(c), 0);
            assert_eq!(fmi2ExitInitializationMode::<Probe>(c), 0);
            assert_eq!(
                fmi2DoStep::<Probe>(c, 0.0, 0.01, 1),
                0,
                "usable again after a reset"
            );
            fmi2FreeInstance::<Probe>(c);
        }
        // Outside our calls the hook hands panics on: this one must reach stderr.
        assert!(catch_unwind(|| panic!("a panic outside any FMU call")).is_err());
    }
}
