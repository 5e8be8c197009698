//! Connections (SPEC §11): a stand broken out of (or made up into) the top of the string
//! while it sits in the slips. The string is re-meshed keeping every node below the
//! connection ([`top_segments_after`]) and its state is carried over by
//! [`Simulation::connect`] (how: `solver/connect.rs`).

use std::path::Path;

use crate::config::ModelConfig;
use crate::error::{Error, Result};
use crate::solver::Simulation;
use crate::well::Well;

/// Valid stand lengths [m]: a single range-1 joint (about 5.5 m) to three range-3 joints
/// (about 45 m), with margin.
pub const STAND_LENGTH_RANGE_M: (f64, f64) = (1.0, 50.0);
/// Largest number of stands taken off or added [1]: 50 km of 50 m stands, beyond any well
/// (the string and the well bound it first).
pub const MAX_STANDS: i32 = 1000;

/// The top section's segments (lengths top down) after `change` m of pipe is taken off
/// the top (negative: added) of a top section cut into `top`. Taking off: the nodes below
/// the new top are kept, the first of them dropped if the pipe left above it would be
/// shorter than the segment it ended (so the new top segment is one to two segments long
/// and the time step the mesh allows stays). Adding: the new pipe in the fewest equal
/// segments of at least `segment_length` (one if shorter) above the old ones (28 m on 9 m:
/// three of 9.33 m). Never shorter segments above longer ones: four of 7 m on the 9 m mesh
/// made a grid mode above the 9 m mesh's highest frequency, held in the top stand and
/// undamped, which a co-simulation master's coupling at the hook pumped until the hook load
/// turned negative (docs/rig.md §11). `None` when
/// the change leaves no segment.
pub fn top_segments_after(top: &[f64], change: f64, segment_length: f64) -> Option<Vec<f64>> {
    if change < 0.0 {
        let count = (-change / segment_length + 1e-9).floor().max(1.0) as usize;
        let mut segments = vec![-change / count as f64; count];
        segments.extend_from_slice(top);
        return Some(segments);
    }
    let mut depth = 0.0;
    for (j, &d) in top.iter().enumerate() {
        depth += d;
        if depth - change >= d {
            let mut segments = vec![depth - change];
            segments.extend_from_slice(&top[j + 1..]);
            return Some(segments);
        }
    }
    None
}

/// Sets the stands taken off the top of `sim` (built from `config`, relative files in
/// `base`) since the start to `stands` of `stand_length` m each (negative: added): the
/// string in the slips loses or gains the difference at its top, its state carried over.
/// Refused, with nothing changed, outside the slips, for a stand length outside
/// [`STAND_LENGTH_RANGE_M`], and for a count that would leave less than one segment of the
/// top section or put the bit below the well's total depth.
pub fn set_stands_removed(
    config: &ModelConfig,
    base: &Path,
    sim: &mut Simulation,
    stands: i32,
    stand_length: f64,
) -> Result<()> {
    let (lo, hi) = STAND_LENGTH_RANGE_M;
    if !(lo..=hi).contains(&stand_length) {
        return Err(Error::param(
            "stand_length",
            stand_length,
            &format!("must be within [{lo}, {hi}] m"),
        ));
    }
    if stands.unsigned_abs() > MAX_STANDS as u32 {
        return Err(Error::param(
            "stands_removed",
            stands,
            &format!("must be within [-{MAX_STANDS}, {MAX_STANDS}]"),
        ));
    }
    let removed = f64::from(stands) * stand_length;
    let change = removed - sim.top_removed();
    if change == 0.0 {
        return Ok(());
    }
    if !sim.in_slips() {
        return Err(Error::param(
            "stands_removed",
            stands,
            "may change only while the string is in the slips (in_slips = true): a stand is broken out or made up only there",
        ));
    }
    let well = Well::from_config(&config.well, base)?;
    let start_depth = config.string.bit_depth_in(&well)?;
    let total = well.total_depth();
    if start_depth - removed > total + 1e-9 {
        return Err(Error::param(
            "stands_removed",
            stands,
            &format!(
                "adds {} m of pipe to the {start_depth} m string: the bit would reach {} m MD, beyond the well's total depth {total} m",
                -removed,
                start_depth - removed
            ),
        ));
    }
    let ds = config.numerics.segment_length;
    let top: f64 = sim.top_segments().iter().sum();
    let segments = top_segments_after(sim.top_segments(), change, ds)
        .filter(|_| top - change >= ds)
        .ok_or_else(|| {
            Error::param(
                "stands_removed",
                stands,
                &format!(
                    "takes {removed} m off the top of the {start_depth} m string: {:.3} m of its top section (the drill pipe) would be left, less than one segment_length ({ds} m)",
                    (top - change).max(0.0)
                ),
            )
        })?;
    let mesh = config
        .mesh_with_top(base, removed, Some(&segments))
        .map_err(|e| {
            Error::param(
                "stands_removed",
                stands,
                &format!("leaves a string the model refuses: {e}"),
            )
        })?;
    sim.connect(mesh, change)
}
