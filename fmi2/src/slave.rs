//! One FMU instance: the FMI 2.0 Co-Simulation state machine (an allowed-state table, as
//! data), the communication time, logging, and the get/set dispatch through the model's
//! variables table. Safe code only; the C entry points in [`crate::entry`] turn pointers
//! into calls on this.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::model::{Model, StepError};
use crate::range::Bounded;
use crate::variables::{self, Causality, Variable};

/// fmi2Status values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// fmi2OK.
    Ok = 0,
    /// fmi2Warning.
    Warning = 1,
    /// fmi2Discard.
    Discard = 2,
    /// fmi2Error.
    Error = 3,
    /// fmi2Fatal.
    Fatal = 4,
}

/// States of the FMI 2.0 Co-Simulation state machine, as bits for the allowed-state table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated = 1,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 2,
    /// Ready for fmi2DoStep.
    StepComplete = 4,
    /// After fmi2Terminate.
    Terminated = 8,
    /// After an error the instance cannot recover from (a non-finite solution, a panic).
    Error = 16,
}

/// The calls whose allowed states differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// fmi2SetupExperiment.
    SetupExperiment,
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2Get{Real,Integer,Boolean,String}, fmi2GetRealOutputDerivatives.
    Get,
    /// fmi2Set* of a parameter.
    SetParameter,
    /// fmi2Set* of an input, fmi2SetRealInputDerivatives.
    SetInput,
    /// fmi2GetFMUstate, fmi2SetFMUstate.
    FmuState,
    /// fmi2DoStep.
    DoStep,
    /// fmi2Get*Status.
    GetStatus,
}

const I: u8 = Phase::Instantiated as u8;
const INIT: u8 = Phase::InitializationMode as u8;
const STEP: u8 = Phase::StepComplete as u8;
const TERM: u8 = Phase::Terminated as u8;
const ERR: u8 = Phase::Error as u8;

/// Allowed states per call (FMI 2.0 standard, §4.2.4 state machine of a slave).
const ALLOWED: &[(Call, u8)] = &[
    (Call::SetupExperiment, I),
    (Call::EnterInitializationMode, I),
    (Call::ExitInitializationMode, INIT),
    (Call::Terminate, STEP),
    (Call::Reset, I | INIT | STEP | TERM | ERR),
    (Call::Get, INIT | STEP | TERM | ERR),
    (Call::SetParameter, I | INIT),
    (Call::SetInput, I | INIT | STEP),
    (Call::FmuState, STEP | TERM),
    (Call::DoStep, STEP),
    (Call::GetStatus, STEP | TERM),
];

/// What an instance can store and restore (fmi2GetFMUstate, serialization): the time and
/// the model's own snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot<S> {
    time: f64,
    #[serde(flatten)]
    model: S,
}

/// Receives log messages: (status, category, message).
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

/// A refusal: the status to return and the message to log.
pub type Refusal = (Status, String);

fn refuse<T>(message: impl Into<String>) -> Result<T, Refusal> {
    Err((Status::Error, message.into()))
}

/// One FMU instance of model `M`.
pub struct Slave<M: Model> {
    phase: Phase,
    log: LogSink,
    /// Whether fmi2SetDebugLogging asked for info messages.
    pub logging_on: bool,
    resources: Option<PathBuf>,
    model: M,
    time: f64,
    strings: Vec<std::ffi::CString>,
}

impl<M: Model> Slave<M> {
    /// A new instance in state Instantiated with the model's start values.
    pub fn new(resources: Option<PathBuf>, log: LogSink, logging_on: bool) -> Self {
        Slave {
            phase: Phase::Instantiated,
            log,
            logging_on,
            model: M::new(resources.clone()),
            resources,
            time: 0.0,
            strings: Vec::new(),
        }
    }

    /// Buffer that keeps strings handed out by fmi2GetString alive until the next call.
    pub fn string_buffer(&mut self) -> &mut Vec<std::ffi::CString> {
        &mut self.strings
    }

    /// Logs through the importer's callback (info only when logging is on).
    pub fn log(&self, status: Status, category: &str, message: &str) {
        if status != Status::Ok || self.logging_on {
            (self.log)(status, category, message);
        }
    }

    /// Moves to the error state (after a panic or a non-finite solution).
    pub fn fail(&mut self) {
        self.phase = Phase::Error;
    }

    /// Refuses `call` unless the allowed-state table permits it in the current state.
    pub fn check(&self, call: Call) -> Result<(), Refusal> {
        let mask = ALLOWED
            .iter()
            .find(|(c, _)| *c == call)
            .map_or(0, |(_, m)| *m);
        if mask & self.phase as u8 != 0 {
            Ok(())
        } else {
            refuse(format!(
                "Illegal call sequence (the instance is in state {:?}).",
                self.phase
            ))
        }
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), Refusal> {
        self.check(Call::SetupExperiment)?;
        if !start_time.is_finite() {
            return refuse(format!("startTime = {start_time}: must be finite"));
        }
        self.time = start_time;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Refusal> {
        self.check(Call::EnterInitializationMode)?;
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode: the model builds itself from its parameters.
    pub fn exit_initialization_mode(&mut self) -> Result<Status, Refusal> {
        self.check(Call::ExitInitializationMode)?;
        self.model
            .initialize()
            .map_err(|e| (Status::Error, format!("invalid parameters: {e}")))?;
        self.phase = Phase::StepComplete;
        Ok(self.log_model_warnings())
    }

    /// Logs the model's warnings of the call that just completed: fmi2Warning if any.
    fn log_model_warnings(&mut self) -> Status {
        let warnings = self.model.take_warnings();
        for w in &warnings {
            self.log(Status::Warning, "logStatusWarning", w);
        }
        if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), Refusal> {
        self.check(Call::Terminate)?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to Instantiated with the start values.
    pub fn reset(&mut self) -> Result<(), Refusal> {
        self.check(Call::Reset)?;
        self.model = M::new(self.resources.clone());
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        Ok(())
    }

    /// In initialization mode the outputs are those of the initial state with the
    /// parameters set so far (libcosim reads every variable there).
    fn refresh_initial_outputs(&mut self) -> Status {
        if self.phase != Phase::InitializationMode {
            return Status::Ok;
        }
        match self.model.update_initial_outputs() {
            Ok(()) => Status::Ok,
            Err(e) => {
                self.log(
                    Status::Warning,
                    "logStatusWarning",
                    &format!("outputs not yet computable: {e}"),
                );
                Status::Warning
            }
        }
    }

    fn get<T: Clone>(
        &mut self,
        table: &'static [Variable<T, M::Values>],
        vrs: &[u32],
        out: &mut [T],
    ) -> Result<Status, Refusal> {
        self.check(Call::Get)?;
        let status = if table.iter().any(|v| v.causality == Causality::Output) {
            self.refresh_initial_outputs()
        } else {
            Status::Ok
        };
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let var = variables::find(table, *vr)
                .ok_or_else(|| (Status::Error, format!("unknown value reference {vr}")))?;
            self.model.calculate_value(var.name);
            *slot = (var.get)(self.model.values());
        }
        Ok(status)
    }

    fn set<T: Bounded>(
        &mut self,
        table: &'static [Variable<T, M::Values>],
        vrs: &[u32],
        values: &[T],
    ) -> Result<Status, Refusal> {
        // Check everything first, so that a refused call changes nothing.
        let mut staged = self.model.values().clone();
        let mut warnings = Vec::new();
        for (vr, value) in vrs.iter().zip(values) {
            let var = variables::find(table, *vr)
                .ok_or_else(|| (Status::Error, format!("unknown value reference {vr}")))?;
            let call = if var.causality == Causality::Input {
                Call::SetInput
            } else {
                Call::SetParameter
            };
            if var.set.is_some() {
                self.check(call)
                    .map_err(|(s, m)| (s, format!("`{}`: {m}", var.name)))?;
            }
            warnings.extend(
                var.write(&mut staged, value.clone())
                    .map_err(|m| (Status::Error, m))?,
            );
        }
        *self.model.values_mut() = staged;
        for w in &warnings {
            self.log(Status::Warning, "logStatusWarning", w);
        }
        Ok(if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        })
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, Refusal> {
        self.get(M::description().reals, vrs, out)
    }
    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, Refusal> {
        self.get(M::description().integers, vrs, out)
    }
    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<Status, Refusal> {
        self.get(M::description().booleans, vrs, out)
    }
    /// fmi2GetString.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [String]) -> Result<Status, Refusal> {
        self.get(M::description().strings, vrs, out)
    }
    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, Refusal> {
        self.set(M::description().reals, vrs, values)
    }
    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, Refusal> {
        self.set(M::description().integers, vrs, values)
    }
    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<Status, Refusal> {
        self.set(M::description().booleans, vrs, values)
    }
    /// fmi2SetString.
    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<Status, Refusal> {
        self.set(M::description().strings, vrs, values)
    }

    /// fmi2SetRealInputDerivatives.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Status, Refusal> {
        self.check(Call::SetInput)?;
        self.model
            .set_input_derivatives(vrs, orders, values)
            .map_err(|m| (Status::Error, m))?;
        Ok(Status::Ok)
    }

    /// fmi2GetRealOutputDerivatives.
    pub fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Status, Refusal> {
        self.check(Call::Get)?;
        self.model
            .get_output_derivatives(vrs, orders, out)
            .map_err(|m| (Status::Error, m))?;
        Ok(Status::Ok)
    }

    /// fmi2DoStep from `current` over `h`.
    pub fn do_step(&mut self, current: f64, h: f64) -> Result<Status, Refusal> {
        self.check(Call::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return refuse(format!(
                "communicationStepSize = {}: must be finite and > 0",
                h.show()
            ));
        }
        // Masters that accumulate t += h drift off the grid by rounding: accept that.
        let tolerance = 1e-9 * self.time.abs().max(1.0) + 1e-6 * h;
        if !current.is_finite() || (current - self.time).abs() > tolerance {
            return refuse(format!(
                "currentCommunicationPoint = {} differs from the FMU's time {} (rollbacks go through fmi2SetFMUstate)",
                current.show(),
                self.time.show()
            ));
        }
        match self.model.do_step(h) {
            Ok(()) => {
                self.time = current + h;
                Ok(self.log_model_warnings())
            }
            Err(StepError::Refused(message)) => refuse(message),
            Err(StepError::Failed(message)) => {
                self.phase = Phase::Error;
                refuse(message)
            }
        }
    }

    /// Time of the last completed step (fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> Result<f64, Refusal> {
        self.check(Call::GetStatus)?;
        Ok(self.time)
    }

    /// fmi2GetFMUstate.
    pub fn snapshot(&self) -> Result<Snapshot<M::Snapshot>, Refusal> {
        self.check(Call::FmuState)?;
        Ok(Snapshot {
            time: self.time,
            model: self.model.snapshot(),
        })
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, snapshot: &Snapshot<M::Snapshot>) -> Result<(), Refusal> {
        self.check(Call::FmuState)?;
        self.model
            .restore(&snapshot.model)
            .map_err(|e| (Status::Error, e))?;
        self.time = snapshot.time;
        Ok(())
    }
}
