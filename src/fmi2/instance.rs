//! One FMU instance: the FMI 2.0 Co-Simulation state machine (an allowed-state table, as
//! data), the variable values, and the simulation it drives. Safe code only; the C entry
//! points in [`super`] turn pointers into calls on this.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::variables::{self, BOOLEANS, Causality, INTEGERS, REALS, STRINGS, Values, Variable};
use crate::error::Error;
use crate::friction::NodeFriction;
use crate::solver::{Simulation, State, StepInput};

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
    /// fmi2Get{Real,Integer,Boolean,String}.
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

/// What an instance can store and restore (fmi2GetFMUstate, serialization).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    time: f64,
    hook_offset: f64,
    hook_displacement: f64,
    wob: f64,
    state: State,
}

/// Receives log messages: (status, category, message).
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

/// One FMU instance.
pub struct Instance {
    phase: Phase,
    log: LogSink,
    /// Whether fmi2SetDebugLogging asked for info messages.
    pub logging_on: bool,
    resources: Option<PathBuf>,
    values: Values,
    sim: Option<Simulation>,
    time: f64,
    hook_offset: f64,
    hook_rate: Option<f64>,
    hook_acceleration: Option<f64>,
    wob_rate: f64,
    strings: Vec<std::ffi::CString>,
}

/// A refusal: the status to return and the message to log.
pub type Refusal = (Status, String);

fn refuse<T>(message: impl Into<String>) -> Result<T, Refusal> {
    Err((Status::Error, message.into()))
}

impl Instance {
    /// A new instance in state Instantiated with the default (paper) parameters.
    pub fn new(resources: Option<PathBuf>, log: LogSink, logging_on: bool) -> Self {
        Instance {
            phase: Phase::Instantiated,
            log,
            logging_on,
            resources,
            values: Values::default(),
            sim: None,
            time: 0.0,
            hook_offset: 0.0,
            hook_rate: None,
            hook_acceleration: None,
            wob_rate: 0.0,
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

    /// fmi2ExitInitializationMode: builds the model at static equilibrium.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Refusal> {
        self.check(Call::ExitInitializationMode)?;
        self.build()
            .map_err(|e| (Status::Error, format!("invalid parameters: {e}")))?;
        self.hook_offset = self.values.hook_displacement;
        self.phase = Phase::StepComplete;
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), Refusal> {
        self.check(Call::Terminate)?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to Instantiated with the default values.
    pub fn reset(&mut self) -> Result<(), Refusal> {
        self.check(Call::Reset)?;
        *self = Instance::new(
            self.resources.take(),
            std::mem::replace(&mut self.log, Box::new(|_, _, _| {})),
            self.logging_on,
        );
        Ok(())
    }

    fn build(&mut self) -> Result<(), Error> {
        let base = self.resources.clone().unwrap_or_else(|| PathBuf::from("."));
        self.sim = Some(self.values.config.build(&base, self.values.wob)?);
        self.publish();
        Ok(())
    }

    /// Copies the simulation's outputs into the values importers read.
    fn publish(&mut self) {
        let sim = self.sim.as_ref().expect("published after a build");
        self.values.outputs = *sim.outputs();
        self.values.friction_states = sim
            .state()
            .node_friction
            .iter()
            .map(|f| match f {
                NodeFriction::Stick => 'S',
                NodeFriction::SlideUp => 'U',
                NodeFriction::SlideDown => 'D',
            })
            .collect();
    }

    /// In initialization mode the outputs are those of the initial equilibrium with the
    /// parameters set so far (libcosim reads every variable there).
    fn refresh_initial_outputs(&mut self) -> Status {
        if self.phase != Phase::InitializationMode {
            return Status::Ok;
        }
        match self.build() {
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
        table: &'static [Variable<T>],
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
            *slot = (var.get)(&self.values);
        }
        Ok(status)
    }

    fn set<T: Clone>(
        &mut self,
        table: &'static [Variable<T>],
        vrs: &[u32],
        values: &[T],
    ) -> Result<Status, Refusal> {
        // Check everything first, so that a refused call changes nothing.
        let mut staged = self.values.clone();
        for (vr, value) in vrs.iter().zip(values) {
            let var = variables::find(table, *vr)
                .ok_or_else(|| (Status::Error, format!("unknown value reference {vr}")))?;
            let setter = var.set.ok_or_else(|| {
                (
                    Status::Error,
                    format!("`{}` is an output and cannot be set", var.name),
                )
            })?;
            let call = if var.causality == Causality::Input {
                Call::SetInput
            } else {
                Call::SetParameter
            };
            self.check(call)
                .map_err(|(s, m)| (s, format!("`{}`: {m}", var.name)))?;
            setter(&mut staged, value.clone()).map_err(|m| (Status::Error, m))?;
        }
        self.values = staged;
        Ok(Status::Ok)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, Refusal> {
        self.get(REALS, vrs, out)
    }
    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, Refusal> {
        self.get(INTEGERS, vrs, out)
    }
    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<Status, Refusal> {
        self.get(BOOLEANS, vrs, out)
    }
    /// fmi2GetString.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [String]) -> Result<Status, Refusal> {
        self.get(STRINGS, vrs, out)
    }
    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, Refusal> {
        self.set(REALS, vrs, values)
    }
    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, Refusal> {
        self.set(INTEGERS, vrs, values)
    }
    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<Status, Refusal> {
        self.set(BOOLEANS, vrs, values)
    }
    /// fmi2SetString.
    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<Status, Refusal> {
        self.set(STRINGS, vrs, values)
    }

    /// fmi2SetRealInputDerivatives: slope (order 1) or curvature (order 2) of an input
    /// over the next step.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Status, Refusal> {
        self.check(Call::SetInput)?;
        let mut staged = (self.hook_rate, self.hook_acceleration, self.wob_rate);
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            if !value.is_finite() {
                return refuse(format!(
                    "derivative {value} of value reference {vr}: must be finite"
                ));
            }
            match (*vr, *order) {
                (1, 1) => staged.0 = Some(*value),
                (1, 2) => staged.1 = Some(*value),
                (2, 1) => staged.2 = *value,
                (2, 2) => {}
                (1 | 2, o) => {
                    return refuse(format!("derivative order {o}: only 1 and 2 are supported"));
                }
                (vr, _) => {
                    return refuse(format!(
                        "value reference {vr} is not a continuous input (1, 2)"
                    ));
                }
            }
        }
        (self.hook_rate, self.hook_acceleration, self.wob_rate) = staged;
        Ok(Status::Ok)
    }

    /// fmi2DoStep from `current` over `h`.
    pub fn do_step(&mut self, current: f64, h: f64) -> Result<Status, Refusal> {
        self.check(Call::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return refuse(format!(
                "communicationStepSize = {h}: must be finite and > 0"
            ));
        }
        // Masters that accumulate t += h drift off the grid by rounding: accept that.
        let tolerance = 1e-9 * self.time.abs().max(1.0) + 1e-6 * h;
        if !current.is_finite() || (current - self.time).abs() > tolerance {
            return refuse(format!(
                "currentCommunicationPoint = {current} differs from the FMU's time {} (rollbacks go through fmi2SetFMUstate)",
                self.time
            ));
        }
        let input = StepInput {
            hook_displacement: self.values.hook_displacement - self.hook_offset,
            hook_velocity: self.hook_rate,
            hook_acceleration: self.hook_acceleration,
            wob: self.values.wob,
            wob_rate: self.wob_rate,
        };
        let sim = self.sim.as_mut().expect("built in StepComplete");
        if let Err(e) = sim.advance(h, &input) {
            if matches!(e, Error::NonFinite { .. }) {
                self.phase = Phase::Error;
            }
            return refuse(e.to_string());
        }
        self.publish();
        self.time = current + h;
        // Input derivatives hold for one step only.
        (self.hook_rate, self.hook_acceleration, self.wob_rate) = (None, None, 0.0);
        Ok(Status::Ok)
    }

    /// Time of the last completed step (fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> Result<f64, Refusal> {
        self.check(Call::GetStatus)?;
        Ok(self.time)
    }

    /// fmi2GetFMUstate.
    pub fn snapshot(&self) -> Result<Snapshot, Refusal> {
        self.check(Call::FmuState)?;
        let sim = self.sim.as_ref().expect("built in StepComplete");
        Ok(Snapshot {
            time: self.time,
            hook_offset: self.hook_offset,
            hook_displacement: self.values.hook_displacement,
            wob: self.values.wob,
            state: sim.state().clone(),
        })
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), Refusal> {
        self.check(Call::FmuState)?;
        let sim = self.sim.as_mut().expect("built in StepComplete");
        sim.set_state(snapshot.state.clone())
            .map_err(|e| (Status::Error, e.to_string()))?;
        self.publish();
        self.time = snapshot.time;
        self.hook_offset = snapshot.hook_offset;
        self.values.hook_displacement = snapshot.hook_displacement;
        self.values.wob = snapshot.wob;
        (self.hook_rate, self.hook_acceleration, self.wob_rate) = (None, None, 0.0);
        Ok(())
    }
}
