//! The bodies of the FMI 3.0 entry points, generic over the [`Model`]:
//! [`crate::export_fmi3`] exports each as `fmi3X` for one model type.
//!
//! Each turns pointers into safe values and calls [`Slave3`] through
//! [`fmi2::entry::with_instance`] (no panic crosses the C boundary; every refusal is
//! logged as `"fmi3X: ..."` through the importer's logger); the FMU-state functions are
//! `fmi2::entry`'s, on the same registry. An instance is a heap object owned by the
//! importer, usable from any thread.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
// (The C signatures of FMI 3.0 set the number of arguments.)

use std::ffi::{CStr, c_char, c_void};

use fmi2::entry::{self as core, c_str, c_string, guarded, slice, slice_mut, with_instance};
use fmi2::resources::resource_folder;
use fmi2::slave::{LogSink, Refusal, Status};

use crate::model::Model;
use crate::model_description::instantiation_token;
use crate::slave::Slave3;
use crate::types::*;

static VERSION: &CStr = c"3.0";

/// Logger built from the importer's callback; NULL means no logging.
fn log_sink(logger: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment) -> LogSink {
    let environment = environment as usize;
    Box::new(move |status, category, message| {
        if let Some(logger) = logger {
            let (category, message) = (c_string(category), c_string(message));
            // SAFETY: a valid logger function from the importer.
            unsafe {
                logger(
                    environment as *mut c_void,
                    status as fmi3Status,
                    category.as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    })
}

/// Runs `f` on the FMI 3.0 instance behind `instance`.
fn with<M: Model>(
    instance: fmi3Instance,
    func: &str,
    f: impl FnOnce(&mut Slave3<M>) -> Result<Status, Refusal>,
) -> fmi3Status {
    with_instance::<Slave3<M>>(instance, func, f)
}

/// The body of the functions this FMU does not support (`why`): always fmi3Error.
pub fn unsupported<M: Model>(instance: fmi3Instance, func: &str, why: &str) -> fmi3Status {
    with::<M>(instance, func, |_| {
        Err((Status::Error, format!("not supported ({why})")))
    })
}

/// The body of the getters and setters of a type (`kind`) this FMU has no variables of:
/// an empty call is fine, any value reference unknown.
pub unsafe fn no_variables<M: Model>(
    instance: fmi3Instance,
    func: &str,
    vrs: *const fmi3ValueReference,
    n: usize,
    kind: &str,
) -> fmi3Status {
    with::<M>(instance, func, |_| {
        // SAFETY: an array of `n` value references from the importer.
        match unsafe { slice(vrs, n, "valueReferences")? }.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err((
                Status::Error,
                format!("unknown value reference {vr}: this FMU has no {kind} variables"),
            )),
        }
    })
}

/// The body of `fmi3GetVersion`.
pub fn fmi3GetVersion<M>() -> *const c_char {
    VERSION.as_ptr()
}

/// The body of `fmi3SetDebugLogging`.
pub unsafe fn fmi3SetDebugLogging<M: Model>(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    _nCategories: usize,
    _categories: *const fmi3String,
) -> fmi3Status {
    with::<M>(instance, "fmi3SetDebugLogging", |i| {
        core::Instance::slave_mut(i).logging_on = loggingOn;
        Ok(Status::Ok)
    })
}

/// Refuses an instantiation of another interface type than Co-Simulation.
fn refuse_interface(
    func: &str,
    logger: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
) -> fmi3Instance {
    let _ = guarded(|| {
        log_sink(logger, environment)(
            Status::Error,
            "logStatusError",
            &format!("{func}: this FMU supports Co-Simulation only"),
        )
    });
    std::ptr::null_mut()
}

/// The body of `fmi3InstantiateModelExchange`: refused (Co-Simulation only).
pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateModelExchange",
        logMessage,
        instanceEnvironment,
    )
}

/// The body of `fmi3InstantiateScheduledExecution`: refused (Co-Simulation only).
pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        logMessage,
        instanceEnvironment,
    )
}

/// The body of `fmi3InstantiateCoSimulation`: the token must be this FMU's; event mode,
/// early return and intermediate variables are not offered.
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    _instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let result = guarded(|| {
        // SAFETY: NUL-terminated strings from the importer, or NULL.
        let (token, path) = unsafe { (c_str(instantiationToken), c_str(resourcePath)) };
        let log = log_sink(logMessage, instanceEnvironment);
        let refuse = |message: String| {
            log(
                Status::Error,
                "logStatusError",
                &format!("fmi3InstantiateCoSimulation: {message}"),
            );
            std::ptr::null_mut()
        };
        if eventModeUsed {
            return refuse(
                "eventModeUsed: this FMU has no Event Mode (hasEventMode=\"false\")".into(),
            );
        }
        if nRequiredIntermediateVariables > 0 {
            return refuse(
                "requiredIntermediateVariables: this FMU provides no intermediate update".into(),
            );
        }
        let expected = instantiation_token::<M>();
        if token.as_deref() != Some(expected.as_str()) {
            return refuse(format!(
                "instantiationToken {token:?} does not match this FMU's {expected}: the modelDescription.xml belongs to another build"
            ));
        }
        // A native path (FMI 3.0), or a file URI as FMI 2.0 importers pass it.
        let resources = path.as_deref().and_then(resource_folder);
        let slave = Slave3::<M>::new(resources, log, loggingOn, expected);
        Box::into_raw(Box::new(slave)) as fmi3Instance
    });
    core::instantiated(result, "fmi3InstantiateCoSimulation", || {
        log_sink(logMessage, instanceEnvironment)
    })
}

/// The body of `fmi3FreeInstance`.
pub unsafe fn fmi3FreeInstance<M: Model>(instance: fmi3Instance) {
    unsafe { core::free_instance::<Slave3<M>>(instance) }
}

/// The body of `fmi3EnterInitializationMode` (the tolerance is not used).
pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    instance: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    with::<M>(instance, "fmi3EnterInitializationMode", |i| {
        i.enter_initialization_mode(startTime, stopTimeDefined.then_some(stopTime))
    })
}

/// The body of `fmi3ExitInitializationMode`.
pub unsafe fn fmi3ExitInitializationMode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// The body of `fmi3EnterConfigurationMode`.
pub unsafe fn fmi3EnterConfigurationMode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3EnterConfigurationMode", |i| {
        core::Instance::slave_mut(i)
            .enter_configuration_mode()
            .map(|_| Status::Ok)
    })
}

/// The body of `fmi3ExitConfigurationMode`.
pub unsafe fn fmi3ExitConfigurationMode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3ExitConfigurationMode", |i| {
        core::Instance::slave_mut(i)
            .exit_configuration_mode()
            .map(|_| Status::Ok)
    })
}

/// The body of `fmi3Terminate`.
pub unsafe fn fmi3Terminate<M: Model>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3Terminate", |i| {
        core::Instance::slave_mut(i).terminate().map(|_| Status::Ok)
    })
}

/// The body of `fmi3Reset`.
pub unsafe fn fmi3Reset<M: Model>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3Reset", |i| i.reset().map(|_| Status::Ok))
}

/// The bodies of the getters `get fmi3GetX` and setters `set fmi3SetX` of the types this
/// FMU has variables of: the value references and (room for) `nValues` values, handed to
/// `access` (a [`Slave3`] method); `as` reads the values as another element type.
macro_rules! accessors {
    ($($dir:ident $name:ident: $t:ty $(as $elem:ty)? => $access:expr, $what:literal;)*) => {$(
        #[doc = concat!("The body of `", stringify!($name), "`: ", $what, ".")]
        pub unsafe fn $name<M: Model>(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: accessors!(@pointer $dir $t),
            nValues: usize,
        ) -> fmi3Status {
            with::<M>(instance, stringify!($name), |i| {
                // SAFETY: arrays of `nValueReferences` and `nValues` elements from the importer.
                let (vr, values) = unsafe {
                    (
                        slice(valueReferences, nValueReferences, "valueReferences")?,
                        accessors!(@slice $dir values $(.cast::<$elem>())?, nValues),
                    )
                };
                $access(i, vr, values)
            })
        }
    )*};
    (@pointer get $t:ty) => { *mut $t };
    (@pointer set $t:ty) => { *const $t };
    (@slice get $($values:tt)*) => { slice_mut($($values)*, "values")? };
    (@slice set $($values:tt)*) => { slice($($values)*, "values")? };
}

accessors! {
    get fmi3GetFloat64: fmi3Float64 => Slave3::<M>::get_float64, "Real variables, `time`, and arrays of `node_count` values";
    get fmi3GetInt32: fmi3Int32 => Slave3::<M>::get_int32, "Integer variables and arrays of `node_count` values";
    get fmi3GetInt64: fmi3Int64 => Slave3::<M>::get_int64, "Enumeration variables";
    get fmi3GetUInt64: fmi3UInt64 => Slave3::<M>::get_uint64, "the structural parameter `node_count`";
    get fmi3GetBoolean: fmi3Boolean => read_booleans::<M>, "Boolean variables";
    get fmi3GetString: fmi3String => read_strings::<M>, "String variables, alive in the instance's buffer until the next call";
    set fmi3SetFloat64: fmi3Float64 => Slave3::<M>::set_float64, "Real inputs and parameters";
    set fmi3SetInt32: fmi3Int32 => Slave3::<M>::set_int32, "Integer inputs and parameters";
    set fmi3SetInt64: fmi3Int64 => Slave3::<M>::set_int64, "Enumeration parameters";
    set fmi3SetUInt64: fmi3UInt64 => Slave3::<M>::set_uint64, "the structural parameter `node_count`";
    set fmi3SetString: fmi3String => write_strings::<M>, "String parameters";
    // Read as bytes: a C `bool` that is neither 0 nor 1 is no Rust `bool`.
    set fmi3SetBoolean: fmi3Boolean as u8 => write_booleans::<M>, "Boolean inputs and parameters";
}

/// The getter of Boolean variables (one value each).
fn read_booleans<M: Model>(
    i: &mut Slave3<M>,
    vrs: &[u32],
    out: &mut [bool],
) -> Result<Status, Refusal> {
    scalars(vrs, out.len())?;
    core::Instance::slave_mut(i).get_boolean(vrs, out)
}

/// The getter of String variables (one value each): the strings stay in the instance's
/// buffer until the next call.
fn read_strings<M: Model>(
    i: &mut Slave3<M>,
    vrs: &[u32],
    out: &mut [fmi3String],
) -> Result<Status, Refusal> {
    scalars(vrs, out.len())?;
    core::hand_out_strings(core::Instance::slave_mut(i), vrs, out)
}

/// The setter of String variables (one value each), from C strings.
fn write_strings<M: Model>(
    i: &mut Slave3<M>,
    vrs: &[u32],
    values: &[fmi3String],
) -> Result<Status, Refusal> {
    scalars(vrs, values.len())?;
    core::set_c_strings(core::Instance::slave_mut(i), vrs, values)
}

/// Refuses `n` values for the value references `vrs` of scalars unless one each.
fn scalars(vrs: &[u32], n: usize) -> Result<(), Refusal> {
    if vrs.len() == n {
        Ok(())
    } else {
        Err((
            Status::Error,
            format!(
                "nValues = {n}, but the {} value references are scalars",
                vrs.len()
            ),
        ))
    }
}

/// The setter of Boolean variables, from the bytes of C `bool`s (any non-zero is true).
fn write_booleans<M: Model>(
    i: &mut Slave3<M>,
    vrs: &[u32],
    bytes: &[u8],
) -> Result<Status, Refusal> {
    scalars(vrs, bytes.len())?;
    let values: Vec<bool> = bytes.iter().map(|b| *b != 0).collect();
    core::Instance::slave_mut(i).set_boolean(vrs, &values)
}

/// The bodies of the FMU-state functions: those of `fmi2::entry`, on the same registry,
/// for an FMI 3.0 instance.
macro_rules! states {
    ($($name:ident($($arg:ident: $t:ty),*) => $core:ident;)*) => {$(
        #[doc = concat!("The body of `", stringify!($name), "`.")]
        pub unsafe fn $name<M: Model>($($arg: $t),*) -> fmi3Status {
            unsafe { core::$core::<Slave3<M>>($($arg,)* stringify!($name)) }
        }
    )*};
}

states! {
    fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) => get_fmu_state;
    fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) => set_fmu_state;
    fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) => free_fmu_state;
    fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) => serialized_fmu_state_size;
    fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) => serialize_fmu_state;
    fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) => deserialize_fmu_state;
}

/// The body of `fmi3GetOutputDerivatives` (what the model's
/// [`fmi2::Model::get_output_derivatives`] offers; none with maxOutputDerivativeOrder=0).
pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    with::<M>(instance, "fmi3GetOutputDerivatives", |i| {
        // SAFETY: arrays of `nValueReferences` and `nValues` elements from the importer.
        let (vr, order, out) = unsafe {
            (
                slice(valueReferences, nValueReferences, "valueReferences")?,
                slice(orders, nValueReferences, "orders")?,
                slice_mut(values, nValues, "values")?,
            )
        };
        scalars(vr, out.len())?;
        core::Instance::slave_mut(i).get_output_derivatives(vr, order, out)
    })
}

/// The body of `fmi3DoStep`: no event, no early return; `lastSuccessfulTime` is the
/// FMU's time after the call (that of the step's start when it was refused).
pub unsafe fn fmi3DoStep<M: Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    with::<M>(instance, "fmi3DoStep", |i| {
        // SAFETY: slots the importer owns for one value each (NULL: not wanted).
        let slots = unsafe {
            (
                eventHandlingNeeded.as_mut(),
                terminateSimulation.as_mut(),
                earlyReturn.as_mut(),
                lastSuccessfulTime.as_mut(),
            )
        };
        let (result, time) = i.do_step(currentCommunicationPoint, communicationStepSize);
        let (event, terminate, early, last) = slots;
        for flag in [event, terminate, early].into_iter().flatten() {
            *flag = false;
        }
        if let Some(last) = last {
            *last = time;
        }
        result
    })
}
