//! PNG figures of a run: hook load versus time, and the final state along the string.

use std::path::Path;

use dynamic_torque_drag::{Outputs, Profile};
use plotters::prelude::*;

type PlotResult = Result<(), Box<dyn std::error::Error>>;

fn range(values: impl Iterator<Item = f64> + Clone) -> std::ops::Range<f64> {
    let lo = values.clone().fold(f64::INFINITY, f64::min);
    let hi = values.fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.05).max(1e-9 + hi.abs() * 1e-3);
    (lo - pad)..(hi + pad)
}

/// Hook load [kN] versus time [s].
pub fn hook_load(path: &Path, title: &str, series: &[Outputs]) -> PlotResult {
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let t_max = series.last().map_or(1.0, |o| o.time);
    let loads = series.iter().map(|o| o.hook_load / 1e3);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_max, range(loads.clone()))?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("hook load [kN]")
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            series.iter().map(|o| (o.time, o.hook_load / 1e3)),
            &BLUE,
        ))?
        .label("hook load")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()?;
    root.present()?;
    Ok(())
}

/// Effective force [kN] and friction state along the string at the end of the run.
pub fn profile(path: &Path, title: &str, p: &Profile) -> PlotResult {
    let root = BitMapBackend::new(path, (1000, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(480);
    let md_max = p.md.last().copied().unwrap_or(1.0);
    let forces = p.effective_force.iter().map(|f| f / 1e3);
    let mut chart = ChartBuilder::on(&top)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..md_max, range(forces.clone()))?;
    chart
        .configure_mesh()
        .x_desc("measured depth [m]")
        .y_desc("effective axial force [kN]")
        .draw()?;
    chart
        .draw_series(LineSeries::new(p.md.iter().copied().zip(forces), &BLUE))?
        .label("effective force (+ tension)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()?;

    let mut states = ChartBuilder::on(&bottom)
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..md_max, -1.5..1.5)?;
    states
        .configure_mesh()
        .x_desc("measured depth [m]")
        .y_desc("friction state")
        .y_labels(3)
        .y_label_formatter(&|y: &f64| match y.round() as i32 {
            -1 => "slide up".into(),
            0 => "stick".into(),
            1 => "slide down".into(),
            _ => String::new(),
        })
        .draw()?;
    let colour = |code: i8| match code {
        0 => RED,
        -1 => BLUE,
        _ => GREEN,
    };
    states.draw_series(
        p.md.iter()
            .zip(&p.friction)
            .map(|(&md, f)| Circle::new((md, f.code() as f64), 3, colour(f.code()).filled())),
    )?;
    root.present()?;
    Ok(())
}
