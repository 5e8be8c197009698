//! A trip stand by stand, as a driller runs it (SPEC §11): per stand out of the hole, pick
//! up off the slips (the load comes on as the line stretches), accelerate, pull the stand,
//! decelerate, stop, set the slips and slack off, unlatch, break out and rack back, lower
//! the empty block to the string's new top and latch it; into the hole the same backwards
//! (hoist the empty block, make up the stand, latch, pick up, lower, set the slips).
//!
//! The driller ([`TripDriller`]) acts on what the rig shows: lift-off (the block rising
//! while the elevator is latched on the string in the slips) pulls the slips, and the
//! string (or the empty block) is brought to its mark on a speed profile that decelerates
//! at a constant rate to `creep_speed` and stops on the mark. The marks are where things
//! are in the hole, not where the block is: out, the next tool joint (the pipe a stand
//! below the top, stretched as it hangs) at the rotary table; in, the new top at the table;
//! the empty block at the string's top (or the stand's), moved back to it at creep speed
//! if the drive or the brake let it run past ([`Phase::Spot`]). Every discrete action is
//! logged with its time ([`Event`]), so that a co-simulation master can replay the same
//! sequence.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::{DrillerInputs, Rig};
use dynamic_torque_drag::config::ModelConfig;
use dynamic_torque_drag::error::{Error, Result};

/// Which way the string goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TripDirection {
    /// Out of the hole: stands broken out.
    Out,
    /// Into the hole: stands made up.
    In,
}

/// A trip's pace (a `[trip]` table in a rig scenario); the stand length is the string's
/// `stand_length`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Trip {
    /// Out of or into the hole.
    pub direction: TripDirection,
    /// Stands to trip [1].
    pub stands: u32,
    /// Hook speed while the string moves [m/s].
    pub trip_speed: f64,
    /// Time the lever takes from creep to trip speed, and back [s].
    pub acceleration_time: f64,
    /// Hook speed picking up, slacking off and on the last centimetres to a mark [m/s].
    pub creep_speed: f64,
    /// Creeping on after lift-off before accelerating [s].
    pub pick_up_time: f64,
    /// Slacking off into the slips: lowering at creep speed while the slips take the load [s].
    pub slack_off_time: f64,
    /// In the slips between unlatching and moving the block: break out and rack back, or
    /// pick up and make up a stand [s].
    pub connection_time: f64,
    /// Speed of the empty block [m/s].
    pub block_speed: f64,
    /// Brake set after a stop, before the next action [s].
    pub settle_time: f64,
}

impl Default for Trip {
    /// Ten stands out at 0.6 m/s, a connection of 40 s: about 30 stands an hour.
    fn default() -> Self {
        Trip {
            direction: TripDirection::Out,
            stands: 10,
            trip_speed: 0.6,
            acceleration_time: 3.0,
            creep_speed: 0.05,
            pick_up_time: 1.0,
            slack_off_time: 1.5,
            connection_time: 40.0,
            block_speed: 1.2,
            settle_time: 1.0,
        }
    }
}

impl Trip {
    /// Checks the pace: speeds within the drawworks lever's range, times positive.
    pub fn validate(&self) -> Result<()> {
        let max = drawworks::model::HOOK_SPEED_COMMAND_RANGE_M_S.max;
        for (name, v) in [
            ("trip_speed", self.trip_speed),
            ("creep_speed", self.creep_speed),
            ("block_speed", self.block_speed),
        ] {
            if !(v > 0.0 && v <= max) {
                return Err(Error::param(
                    &format!("trip.{name}"),
                    v,
                    &format!("must be within (0, {max}] m/s"),
                ));
            }
        }
        for (name, v) in [
            ("trip_speed", self.trip_speed),
            ("block_speed", self.block_speed),
        ] {
            if v < self.creep_speed {
                return Err(Error::param(
                    &format!("trip.{name}"),
                    v,
                    &format!("must be at least creep_speed ({} m/s)", self.creep_speed),
                ));
            }
        }
        for (name, v) in [
            ("acceleration_time", self.acceleration_time),
            ("pick_up_time", self.pick_up_time),
            ("slack_off_time", self.slack_off_time),
            ("connection_time", self.connection_time),
            ("settle_time", self.settle_time),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= 3600.0) {
                return Err(Error::param(
                    &format!("trip.{name}"),
                    v,
                    "must be within (0, 3600] s",
                ));
            }
        }
        if self.stands == 0 || self.stands > dynamic_torque_drag::connection::MAX_STANDS as u32 {
            return Err(Error::param(
                "trip.stands",
                self.stands,
                &format!(
                    "must be within [1, {}]",
                    dynamic_torque_drag::connection::MAX_STANDS
                ),
            ));
        }
        Ok(())
    }
}

/// How far the empty block may stop from its mark, the string's (or the stand's) top,
/// before the driller moves it back [m]: the elevator is latched at the tool joint, not
/// wherever the block ran to.
pub const SPOT_TOLERANCE_M: f64 = 0.01;

/// One step of the driller's sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Brake set, the elevator latched on the string in the slips.
    Latch,
    /// Hoisting at creep speed until the lines lift the string off the slips, then on.
    PickUp,
    /// The string travels a stand to its mark.
    Travel,
    /// Brake set at the mark.
    Stop,
    /// Slips set; slacking off at creep speed while they take the load.
    SetSlips,
    /// Elevator unlatched, brake set.
    Unlatch,
    /// In the slips: break out and rack back, or pick up and make up a stand.
    Connection,
    /// The empty block travels to the string's top (tripping in: to the stand's).
    MoveBlock,
    /// Brake set where the empty block stopped. Off its mark by more than
    /// [`SPOT_TOLERANCE_M`] (the drive or the brake let it run past), it moves back to it
    /// at creep speed ([`Phase::MoveBlock`] again) before the elevator is latched.
    Spot,
    /// The trip is over.
    Done,
}

/// A discrete action of the driller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Event {
    /// Time [s].
    pub time: f64,
    /// The phase that starts.
    pub phase: Phase,
    /// Brake set after the action: 1, released: 0.
    pub brake_engaged: u8,
    /// The string in the slips (the string model's `in_slips`): 1, on the hook: 0.
    pub in_slips: u8,
    /// The elevator latched on the string in the slips (the drawworks'
    /// `string_in_slips`): 1, not: 0.
    pub string_in_slips: u8,
    /// Stands taken off the top since the start.
    pub stands_removed: i32,
}

/// One line of the trip sheet.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct StandRecord {
    /// Stand number from 1.
    pub stand: u32,
    /// Bit depth after the connection [m MD].
    pub bit_depth: f64,
    /// Mud the stand displaces with its end closed (float valve): outer area × length [m³].
    pub closed_end_displacement: f64,
    /// Mud the stand displaces with its end open: its steel, linear mass over steel
    /// density × length (SPEC §9) [m³].
    pub open_end_displacement: f64,
    /// Mud the trip tank has given the hole since the start to keep it full: each stand's
    /// closed-end displacement with a float valve (the pipe pulled wet, run in empty), its
    /// open-end one without (pulled dry, filling as it goes in) [m³; negative: the hole
    /// returned it, tripping in].
    pub trip_tank_fill: f64,
    /// Largest hook load of the string while the stand travelled [N].
    pub peak_hook_load: f64,
    /// Mean hook load of the string while the stand travelled [N].
    pub mean_hook_load: f64,
    /// Largest weight-indicator reading while the stand travelled [N].
    pub peak_measured_hook_load: f64,
    /// Mean weight-indicator reading while the stand travelled [N].
    pub mean_measured_hook_load: f64,
    /// When the string lifted off the slips [s].
    pub lift_off_time: f64,
    /// When the brake stopped the stand at its mark [s].
    pub stop_time: f64,
}

/// The driller of a trip: the phase, the marks, the records.
#[derive(Debug, Clone)]
pub struct TripDriller {
    trip: Trip,
    stand_length: f64,
    phase: Phase,
    since: f64,
    stand: u32,
    /// The string's top in the slips at the start, in the block's frame [m]: the rotary table.
    table: f64,
    /// Where the moving thing must stop [m, block frame]: travelling, the table for the next
    /// tool joint (out) or the new top (in); the block, the string's or the stand's top.
    mark: f64,
    lifted: Option<f64>,
    /// Direction the block travels to its mark [+1 down, −1 up].
    way: f64,
    record: StandRecord,
    samples: usize,
    /// The trip sheet so far.
    pub sheet: Vec<StandRecord>,
    /// Every action with its time.
    pub events: Vec<Event>,
    /// Open- and closed-end displacement of one stand [m³].
    displacement: (f64, f64),
}

impl TripDriller {
    /// The driller at time 0 of `rig`, whose string (of `model`) starts in the slips:
    /// latched tripping out, the empty block at the table tripping in.
    pub fn new(trip: &Trip, model: &ModelConfig, rig: &mut Rig) -> Result<Self> {
        trip.validate()?;
        rig.lift_off_pulls_slips = false;
        rig.set_string_slips(true);
        rig.in_slips = trip.direction == TripDirection::Out;
        let section = model.string.sections.last().ok_or_else(|| {
            Error::param(
                "model.string.sections",
                "none",
                "a trip needs the string's sections",
            )
        })?;
        let length = model.string.stand_length;
        let open = section.linear_mass / model.string.steel_density * length;
        let closed = std::f64::consts::FRAC_PI_4 * section.od * section.od * length;
        let phase = match trip.direction {
            TripDirection::Out => Phase::Latch,
            TripDirection::In => Phase::MoveBlock,
        };
        let mut driller = TripDriller {
            trip: trip.clone(),
            stand_length: length,
            phase,
            since: 0.0,
            stand: 1,
            table: rig.string_top(),
            mark: 0.0,
            lifted: None,
            way: 1.0,
            record: StandRecord::default(),
            samples: 0,
            sheet: Vec::new(),
            events: Vec::new(),
            displacement: (open, closed),
        };
        driller.enter(phase, 0.0, rig);
        Ok(driller)
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    fn enter(&mut self, phase: Phase, t: f64, rig: &Rig) {
        self.phase = phase;
        self.since = t;
        let out = self.trip.direction == TripDirection::Out;
        self.mark = match phase {
            Phase::Travel => self.table,
            Phase::MoveBlock if out => rig.string_top(),
            Phase::MoveBlock => rig.string_top() - self.stand_length,
            _ => self.mark,
        };
        let block = rig.drawworks.outputs().hook_displacement;
        self.way = if self.mark >= block { 1.0 } else { -1.0 };
        self.log(t, rig);
    }

    /// Logs the rig's discrete inputs now.
    fn log(&mut self, t: f64, rig: &Rig) {
        let phase = self.phase;
        self.events.push(Event {
            time: t,
            phase,
            brake_engaged: brake(phase).into(),
            in_slips: rig.string.in_slips().into(),
            string_in_slips: rig.in_slips.into(),
            stands_removed: rig.stands_removed,
        });
    }

    /// Lever speed magnitude at `elapsed` s into a travel with `remaining` m to the mark:
    /// up from creep at the acceleration, down at the same rate so that it reaches creep
    /// speed half a second of creep before the mark.
    fn travel_speed(&self, top: f64, elapsed: f64, remaining: f64) -> f64 {
        let (creep, ta) = (self.trip.creep_speed, self.trip.acceleration_time);
        let rate = (top - creep) / ta;
        let accelerating = creep + rate * elapsed;
        let braking = (creep * creep + 2.0 * rate * (remaining - 0.5 * creep).max(0.0)).sqrt();
        accelerating.min(braking).min(top).max(creep)
    }

    /// Acts at time `t` on what `rig` shows (and on the string's configuration `model`,
    /// files relative to `base`, at a connection); returns the driller's inputs for the
    /// step that starts now.
    pub fn act(
        &mut self,
        t: f64,
        rig: &mut Rig,
        model: &ModelConfig,
        base: &Path,
    ) -> Result<DrillerInputs> {
        let trip = self.trip.clone();
        let out = trip.direction == TripDirection::Out;
        let elapsed = t - self.since;
        // + down: tripping out the string goes up.
        let string_way = if out { -1.0 } else { 1.0 };
        let mut hook_speed = 0.0;
        match self.phase {
            Phase::Latch => {
                if elapsed >= trip.settle_time {
                    self.enter(Phase::PickUp, t, rig);
                    self.lifted = None;
                    hook_speed = -trip.creep_speed;
                }
            }
            Phase::PickUp => {
                hook_speed = -trip.creep_speed;
                if rig.string.in_slips() && rig.drawworks.outputs().hook_velocity < 0.0 {
                    // Lift-off: the lines carry the string; unlatch the hold, pull the slips.
                    rig.in_slips = false;
                    rig.set_string_slips(false);
                    self.log(t, rig);
                }
                if !rig.string.in_slips() && self.lifted.is_none() {
                    self.lifted = Some(t);
                    self.record = StandRecord {
                        stand: self.stand,
                        lift_off_time: t,
                        peak_hook_load: f64::NEG_INFINITY,
                        peak_measured_hook_load: f64::NEG_INFINITY,
                        ..StandRecord::default()
                    };
                    self.samples = 0;
                }
                if self.lifted.is_some_and(|l| t - l >= trip.pick_up_time) {
                    self.enter(Phase::Travel, t, rig);
                }
            }
            Phase::Travel => {
                // Out: the next tool joint, a stand below the top, comes to the table (the
                // stand above it as long as it hangs stretched); in: the new top.
                let at = if out {
                    rig.string.position_below_top(self.stand_length)
                } else {
                    rig.string_top()
                };
                let remaining = (self.mark - at) * string_way;
                if remaining <= 0.0 {
                    self.record.stop_time = t;
                    self.enter(Phase::Stop, t, rig);
                } else {
                    hook_speed =
                        string_way * self.travel_speed(trip.trip_speed, elapsed, remaining);
                }
            }
            Phase::Stop => {
                if elapsed >= trip.settle_time {
                    rig.set_string_slips(true);
                    rig.in_slips = true;
                    self.enter(Phase::SetSlips, t, rig);
                    hook_speed = trip.creep_speed;
                }
            }
            Phase::SetSlips => {
                hook_speed = trip.creep_speed;
                if elapsed >= trip.slack_off_time {
                    rig.in_slips = false;
                    hook_speed = 0.0;
                    self.enter(Phase::Unlatch, t, rig);
                }
            }
            Phase::Unlatch => {
                if elapsed >= trip.settle_time {
                    if out {
                        rig.set_stands_removed(model, base, self.stand as i32)?;
                    }
                    self.finish_stand(rig);
                    if self.stand > trip.stands {
                        self.enter(Phase::Done, t, rig);
                    } else if out {
                        self.enter(Phase::Connection, t, rig);
                    } else {
                        self.enter(Phase::MoveBlock, t, rig);
                    }
                }
            }
            Phase::Connection => {
                if elapsed >= trip.connection_time {
                    if out {
                        self.enter(Phase::MoveBlock, t, rig);
                    } else {
                        rig.set_stands_removed(model, base, -(self.stand as i32))?;
                        rig.in_slips = true;
                        self.enter(Phase::Latch, t, rig);
                    }
                }
            }
            Phase::MoveBlock => {
                let block = rig.drawworks.outputs().hook_displacement;
                let way = self.way;
                let remaining = (self.mark - block) * way;
                if remaining <= 0.0 {
                    self.enter(Phase::Spot, t, rig);
                } else {
                    hook_speed = way * self.travel_speed(trip.block_speed, elapsed, remaining);
                }
            }
            Phase::Spot => {
                if elapsed >= trip.settle_time {
                    let block = rig.drawworks.outputs().hook_displacement;
                    if (block - self.mark).abs() > SPOT_TOLERANCE_M {
                        self.enter(Phase::MoveBlock, t, rig);
                    } else if out {
                        rig.in_slips = true;
                        self.enter(Phase::Latch, t, rig);
                    } else {
                        self.enter(Phase::Connection, t, rig);
                    }
                }
            }
            Phase::Done => {}
        }
        if self.phase == Phase::Travel || (self.phase == Phase::PickUp && self.lifted.is_some()) {
            self.sample(rig);
        }
        Ok(DrillerInputs {
            hook_speed,
            brake_engaged: brake(self.phase),
            ..DrillerInputs::default()
        })
    }

    /// Adds the rig's loads now to the stand's record.
    fn sample(&mut self, rig: &Rig) {
        let r = &mut self.record;
        let hook = rig.string.outputs_without_on_demand().hook_load;
        let measured = rig.drawworks.outputs().measured_hook_load;
        r.peak_hook_load = r.peak_hook_load.max(hook);
        r.peak_measured_hook_load = r.peak_measured_hook_load.max(measured);
        r.mean_hook_load += hook;
        r.mean_measured_hook_load += measured;
        self.samples += 1;
    }

    /// Closes the stand's record once it is in the slips and unlatched (after its break-out
    /// tripping out).
    fn finish_stand(&mut self, rig: &Rig) {
        let n = self.samples.max(1) as f64;
        let r = &mut self.record;
        r.mean_hook_load /= n;
        r.mean_measured_hook_load /= n;
        r.bit_depth = rig.string.outputs_without_on_demand().bit_depth;
        let (open, closed) = self.displacement;
        r.open_end_displacement = open;
        r.closed_end_displacement = closed;
        let way = if self.trip.direction == TripDirection::Out {
            1.0
        } else {
            -1.0
        };
        let per_stand = if rig.string.mesh().fluid().float_valve {
            closed
        } else {
            open
        };
        r.trip_tank_fill = way * per_stand * f64::from(self.stand);
        self.sheet.push(*r);
        self.stand += 1;
    }

    /// Whether the trip is over.
    pub fn done(&self) -> bool {
        self.phase == Phase::Done
    }
}

/// Whether the brake is set in `phase`.
fn brake(phase: Phase) -> bool {
    !matches!(
        phase,
        Phase::PickUp | Phase::Travel | Phase::SetSlips | Phase::MoveBlock
    )
}
