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

/// One labelled curve with axes, caption and legend, drawn on `area`.
fn line_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    (x_desc, y_desc, label): (&str, &str, &str),
    points: Vec<(f64, f64)>,
) -> PlotResult
where
    DB::ErrorType: 'static,
{
    let x_max = points.last().map_or(1.0, |p| p.0);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..x_max, range(points.iter().map(|p| p.1)))?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()?;
    chart
        .draw_series(LineSeries::new(points, &BLUE))?
        .label(label)
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()?;
    Ok(())
}

/// Hook load [kN] versus time [s].
pub fn hook_load(path: &Path, title: &str, series: &[Outputs]) -> PlotResult {
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let points = series.iter().map(|o| (o.time, o.hook_load / 1e3)).collect();
    line_panel(
        &root,
        title,
        ("time [s]", "hook load [kN]", "hook load"),
        points,
    )?;
    root.present()?;
    Ok(())
}

/// Effective force [kN] and friction state along the string at the end of the run.
pub fn profile(path: &Path, title: &str, p: &Profile) -> PlotResult {
    let root = BitMapBackend::new(path, (1000, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(480);
    let md_max = p.md.last().copied().unwrap_or(1.0);
    let points =
        p.md.iter()
            .zip(&p.effective_force)
            .map(|(&md, f)| (md, f / 1e3))
            .collect();
    let labels = (
        "measured depth [m]",
        "effective axial force [kN]",
        "effective force (+ tension)",
    );
    line_panel(&top, title, labels, points)?;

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
