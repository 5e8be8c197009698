//! Friction laws: Karnopp's stick/slip model (Eq. 7, SPEC §2) and the constant-direction
//! law of the comparison models.
//!
//! Sign convention: u and v are positive **down**; a friction force is positive when it
//! acts down on the string (it opposes upward motion, as in a pick-up).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_non_negative, require_positive};

/// Which of the paper's four models runs (SPEC §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FrictionModel {
    /// Static soft string (Johancsik 1984): quasi-static, friction opposing the hook motion.
    Static,
    /// Rigid dynamic (Miska 2015): the whole string moves with the hook.
    Rigid,
    /// Elastic string, friction μ = −sign(trip) μ_d everywhere.
    ElasticConstant,
    /// Elastic string with Karnopp friction (the paper's model).
    #[default]
    ElasticKarnopp,
}

/// Friction state of the string at rest before the first step (SPEC §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum InitialFriction {
    /// μ = 0 everywhere.
    None,
    /// Full sliding friction opposing upward motion (as after picking up).
    #[default]
    PickUp,
    /// Full sliding friction opposing downward motion (as after slacking off).
    SlackOff,
}

impl InitialFriction {
    /// Friction direction: +1 friction acts down (pick-up), −1 up (slack-off), 0 none.
    pub fn direction(self) -> f64 {
        match self {
            InitialFriction::None => 0.0,
            InitialFriction::PickUp => 1.0,
            InitialFriction::SlackOff => -1.0,
        }
    }
}

/// Friction parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FrictionConfig {
    /// Model choice.
    pub model: FrictionModel,
    /// Maximum sticking friction factor μ_s.
    pub mu_static: f64,
    /// Sliding friction factor μ_d.
    pub mu_dynamic: f64,
    /// Karnopp velocity band δ [m/s].
    pub karnopp_velocity: f64,
    /// Friction state at rest before the first step.
    pub initial: InitialFriction,
}

impl Default for FrictionConfig {
    /// μ_s = 0.25, μ_d = 0.2 (typical cased/open-hole values; the paper gives none) and
    /// δ = 1e-4 m/s: a hundredth of the slowest real motion (ROP 36 m/h = 0.01 m/s), so no
    /// sliding node is taken for sticking, and with the reversal test of
    /// [`karnopp_friction`] no chatter even though μ_d g Δt ≈ 4e-4 m/s exceeds it.
    fn default() -> Self {
        FrictionConfig {
            model: FrictionModel::ElasticKarnopp,
            mu_static: 0.25,
            mu_dynamic: 0.2,
            karnopp_velocity: 1e-4,
            initial: InitialFriction::PickUp,
        }
    }
}

impl FrictionConfig {
    /// Checks the numbers.
    pub fn validate(&self) -> Result<()> {
        require_non_negative("mu_dynamic", self.mu_dynamic)?;
        require_non_negative("mu_static", self.mu_static)?;
        if self.mu_static < self.mu_dynamic {
            return Err(Error::param(
                "mu_static",
                self.mu_static,
                &format!("must be >= mu_dynamic = {}", self.mu_dynamic),
            ));
        }
        require_positive("karnopp_velocity", self.karnopp_velocity)
    }
}

/// Friction state of one node after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[repr(i8)]
pub enum NodeFriction {
    /// Sticking: friction balances the other forces, the node is held.
    #[default]
    Stick = 0,
    /// Sliding upward (friction acts down).
    SlideUp = -1,
    /// Sliding downward (friction acts up).
    SlideDown = 1,
}

impl NodeFriction {
    /// Numeric code for CSV output: 0 stick, −1 sliding up, +1 sliding down.
    pub fn code(self) -> i8 {
        self as i8
    }
}

/// Result of the Karnopp law for one node and one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KarnoppOutcome {
    /// Friction force on the node [N] (positive down).
    pub force: f64,
    /// New state; `Stick` means the node is stopped dead this step.
    pub state: NodeFriction,
}

/// Karnopp friction (Eq. 7, SPEC §2) for a node of velocity `v` [m/s] loaded by the net
/// non-friction force `r` [N] with contact force `n` [N].
///
/// `dt_over_mass` [s/kg] lets the law see the velocity the step would produce: a sliding
/// node whose velocity the sliding friction would reverse within the step is tested for
/// stick (SPEC §2 detail (i)). A sticking node is **stopped dead** (v = 0), it does not
/// creep inside the band (detail (ii)).
#[inline]
pub fn karnopp_friction(
    v: f64,
    r: f64,
    n: f64,
    dt_over_mass: f64,
    mu_static: f64,
    mu_dynamic: f64,
    band: f64,
) -> KarnoppOutcome {
    let breakaway = mu_static * n;
    let slide_against = |direction: f64| KarnoppOutcome {
        force: -direction * mu_dynamic * n,
        state: if direction < 0.0 {
            NodeFriction::SlideUp
        } else {
            NodeFriction::SlideDown
        },
    };
    let stick_or_break = || {
        if r.abs() <= breakaway {
            KarnoppOutcome {
                force: -r,
                state: NodeFriction::Stick,
            }
        } else {
            slide_against(r.signum())
        }
    };
    if v.abs() < band {
        return stick_or_break();
    }
    let sliding = slide_against(v.signum());
    let v_next = v + (r + sliding.force) * dt_over_mass;
    if v_next * v < 0.0 {
        stick_or_break()
    } else {
        sliding
    }
}
