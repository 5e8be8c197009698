//! An importer's side of the FMI 2.0 entry points of the `fmi2` crate (which each FMU's
//! exported C functions call one to one): an instance of a model, each call returning its
//! `fmi2Status`, and the messages of a real C logger (the `fmi` crate's, which formats
//! with vsnprintf) collected per thread.
#![allow(dead_code)]

use std::cell::RefCell;
use std::ffi::{CString, c_char, c_uint, c_void};
use std::marker::PhantomData;
use std::path::Path;

use fmi2::Model;
use fmi2::entry;
use fmi2::types::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2FMUstate};

/// fmi2OK.
pub const OK: i32 = 0;
/// fmi2Warning.
pub const WARNING: i32 = 1;
/// fmi2Discard.
pub const DISCARD: i32 = 2;
/// fmi2Error.
pub const ERROR: i32 = 3;

thread_local! {
    static LOG: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

struct Collect;

impl log::Log for Collect {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        LOG.with(|l| l.borrow_mut().push(record.args().to_string()));
    }
    fn flush(&self) {}
}

static COLLECT: Collect = Collect;
static LOGGER_SET: std::sync::Once = std::sync::Once::new();

/// The `fmi` crate's C logger, which hands each message to the `log` facade (collected
/// per thread, see [`take_log`]).
pub fn c_logger() -> fmi2CallbackLogger {
    type CrateLogger =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_uint, *const c_char, *const c_char, ...);
    LOGGER_SET.call_once(|| {
        log::set_logger(&COLLECT).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
    let handler = fmi::fmi2::binding::logger::callback_logger_handler as CrateLogger;
    // SAFETY: the same C signature; fmi2Status is a C enum (c_uint in bindgen).
    unsafe { std::mem::transmute::<CrateLogger, fmi2CallbackLogger>(handler) }
}

/// The messages logged on this thread since the last call.
pub fn take_log() -> Vec<String> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

/// The callbacks every instance gets: the C logger, nothing else.
pub static FUNCTIONS: std::sync::LazyLock<CallbackFunctions> = std::sync::LazyLock::new(|| {
    CallbackFunctions(fmi2CallbackFunctions {
        logger: Some(c_logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
});

/// [`fmi2CallbackFunctions`] shared between threads (it holds only function pointers).
pub struct CallbackFunctions(pub fmi2CallbackFunctions);
// SAFETY: function pointers and a NULL environment.
unsafe impl Sync for CallbackFunctions {}
unsafe impl Send for CallbackFunctions {}

/// One instance of model `M`, freed on drop.
pub struct Fmu<M: Model> {
    c: fmi2Component,
    model: PhantomData<M>,
}

// Every call passes valid pointers that outlive it, as an importer does.
impl<M: Model> Fmu<M> {
    /// fmi2Instantiate (Co-Simulation, with the model's GUID), resources at `resources`.
    pub fn new(resources: Option<&Path>) -> Self {
        let guid = CString::new(M::description().guid()).unwrap();
        let uri = resources.map(|p| CString::new(format!("file://{}", p.display())).unwrap());
        let c = unsafe {
            entry::fmi2Instantiate::<M>(
                c"test".as_ptr(),
                1,
                guid.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &FUNCTIONS.0,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate: {:?}", take_log());
        Fmu {
            c,
            model: PhantomData,
        }
    }

    /// The component pointer.
    pub fn component(&self) -> fmi2Component {
        self.c
    }

    /// fmi2SetupExperiment.
    pub fn setup(&self, start: f64, stop: Option<f64>) -> i32 {
        unsafe {
            entry::fmi2SetupExperiment::<M>(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    /// fmi2EnterInitializationMode.
    pub fn enter(&self) -> i32 {
        unsafe { entry::fmi2EnterInitializationMode::<M>(self.c) }
    }

    /// fmi2ExitInitializationMode.
    pub fn exit(&self) -> i32 {
        unsafe { entry::fmi2ExitInitializationMode::<M>(self.c) }
    }

    /// Setup at `start`, initialization with `reals` set in it, exit: asserts OK.
    pub fn initialized(resources: Option<&Path>, start: f64, reals: &[(u32, f64)]) -> Self {
        let fmu = Self::new(resources);
        assert_eq!(fmu.setup(start, None), OK);
        assert_eq!(fmu.enter(), OK);
        for (vr, x) in reals {
            assert!(fmu.set_real(&[*vr], &[*x]) <= WARNING, "{:?}", take_log());
        }
        assert!(fmu.exit() <= WARNING, "{:?}", take_log());
        fmu
    }

    /// fmi2Terminate.
    pub fn terminate(&self) -> i32 {
        unsafe { entry::fmi2Terminate::<M>(self.c) }
    }

    /// fmi2Reset.
    pub fn reset(&self) -> i32 {
        unsafe { entry::fmi2Reset::<M>(self.c) }
    }

    /// fmi2SetReal.
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        unsafe { entry::fmi2SetReal::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// fmi2SetInteger.
    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> i32 {
        unsafe { entry::fmi2SetInteger::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&self, vrs: &[u32], values: &[i32]) -> i32 {
        unsafe { entry::fmi2SetBoolean::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// fmi2SetString.
    pub fn set_string(&self, vrs: &[u32], values: &[&str]) -> i32 {
        let owned: Vec<CString> = values.iter().map(|s| CString::new(*s).unwrap()).collect();
        let pointers: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        unsafe { entry::fmi2SetString::<M>(self.c, vrs.as_ptr(), vrs.len(), pointers.as_ptr()) }
    }

    /// fmi2GetReal: (status, values).
    pub fn get_real(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let status =
            unsafe { entry::fmi2GetReal::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }

    /// fmi2GetInteger: (status, values).
    pub fn get_integer(&self, vrs: &[u32]) -> (i32, Vec<i32>) {
        let mut out = vec![0; vrs.len()];
        let status = unsafe {
            entry::fmi2GetInteger::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (status, out)
    }

    /// fmi2GetBoolean: (status, values).
    pub fn get_boolean(&self, vrs: &[u32]) -> (i32, Vec<i32>) {
        let mut out = vec![0; vrs.len()];
        let status = unsafe {
            entry::fmi2GetBoolean::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (status, out)
    }

    /// fmi2GetString: the status (the strings are not read).
    pub fn get_string(&self, vrs: &[u32]) -> i32 {
        let mut out = vec![std::ptr::null(); vrs.len()];
        unsafe { entry::fmi2GetString::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    /// fmi2SetRealInputDerivatives.
    pub fn set_derivatives(&self, vrs: &[u32], orders: &[i32], values: &[f64]) -> i32 {
        unsafe {
            entry::fmi2SetRealInputDerivatives::<M>(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        }
    }

    /// fmi2DoStep from `t` over `h`.
    pub fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { entry::fmi2DoStep::<M>(self.c, t, h, 1) }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): (status, time).
    pub fn last_successful_time(&self) -> (i32, f64) {
        let mut t = f64::NAN;
        let status = unsafe { entry::fmi2GetRealStatus::<M>(self.c, 2, &mut t) };
        (status, t)
    }

    /// fmi2GetFMUstate into `state` (NULL: a new one).
    pub fn get_state(&self, state: &mut fmi2FMUstate) -> i32 {
        unsafe { entry::fmi2GetFMUstate::<M>(self.c, state) }
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, state: fmi2FMUstate) -> i32 {
        unsafe { entry::fmi2SetFMUstate::<M>(self.c, state) }
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&self, state: &mut fmi2FMUstate) -> i32 {
        unsafe { entry::fmi2FreeFMUstate::<M>(self.c, state) }
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate: (status, bytes).
    pub fn serialize(&self, state: fmi2FMUstate) -> (i32, Vec<u8>) {
        let mut size = 0;
        let status = unsafe { entry::fmi2SerializedFMUstateSize::<M>(self.c, state, &mut size) };
        if status != OK {
            return (status, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        let status = unsafe {
            entry::fmi2SerializeFMUstate::<M>(self.c, state, bytes.as_mut_ptr().cast(), size)
        };
        (status, bytes)
    }

    /// fmi2DeSerializeFMUstate: (status, the new state or NULL).
    pub fn deserialize(&self, bytes: &[u8]) -> (i32, fmi2FMUstate) {
        let mut state = std::ptr::null_mut();
        let status = unsafe {
            entry::fmi2DeSerializeFMUstate::<M>(
                self.c,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut state,
            )
        };
        (status, state)
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        unsafe { entry::fmi2FreeInstance::<M>(self.c) }
    }
}
