//! The report's charts: a histogram of a metric over the campaign, and box plots of it per
//! setting of an axis (median, quartiles, whiskers at the 5th and 95th percentiles).

use std::path::Path;

use plotters::prelude::*;

use super::CampaignError;
use crate::plot::{COLOURS, font, tick_label};

fn failed(path: &Path, e: impl std::fmt::Display) -> CampaignError {
    CampaignError::Output(format!("{}: {e}", path.display()))
}

/// The `q` quantile (0..=1) of sorted `values`, linearly interpolated.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let x = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let (i, f) = (x.floor() as usize, x.fract());
    let next = sorted[(i + 1).min(sorted.len() - 1)];
    sorted[i] + f * (next - sorted[i])
}

/// A range around `lo..hi` with 5% on each side (and some width when they are equal).
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    if hi - lo < 1e-12 * (1.0 + hi.abs()) {
        (lo - 0.5 - 0.05 * lo.abs(), hi + 0.5 + 0.05 * hi.abs())
    } else {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    }
}

/// Draws a histogram of the finite `values` (about √n bins, at most 40) into `path`.
pub fn histogram(path: &Path, title: &str, values: &[f64]) -> Result<(), CampaignError> {
    font().map_err(|e| failed(path, e))?;
    let v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let (lo, hi) = v
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let (lo, hi) = if v.is_empty() {
        (0.0, 1.0)
    } else {
        padded(lo, hi)
    };
    let bins = ((v.len() as f64).sqrt().ceil() as usize).clamp(1, 40);
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0u32; bins];
    for x in &v {
        let k = (((x - lo) / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let top = f64::from(counts.iter().copied().max().unwrap_or(1).max(1)) * 1.1;
    let root = BitMapBackend::new(path, (800, 360)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(50)
        .build_cartesian_2d(lo..hi, 0.0..top)
        .map_err(|e| failed(path, e))?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick_label)
        .y_desc("runs")
        .draw()
        .map_err(|e| failed(path, e))?;
    chart
        .draw_series(counts.iter().enumerate().map(|(k, &c)| {
            let x0 = lo + k as f64 * width;
            Rectangle::new([(x0, 0.0), (x0 + width, f64::from(c))], COLOURS[0].filled())
        }))
        .map_err(|e| failed(path, e))?;
    root.present().map_err(|e| failed(path, e))
}

/// Draws one box per group (label, finite values) into `path`.
pub fn boxes(path: &Path, title: &str, groups: &[(String, Vec<f64>)]) -> Result<(), CampaignError> {
    font().map_err(|e| failed(path, e))?;
    let all = groups.iter().flat_map(|(_, v)| v.iter().copied());
    let (lo, hi) = all.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    let (lo, hi) = if lo > hi { (0.0, 1.0) } else { padded(lo, hi) };
    let n = groups.len().max(1);
    let root = BitMapBackend::new(path, (800, 360)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let labels: Vec<String> = groups.iter().map(|(l, _)| l.clone()).collect();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), lo..hi)
        .map_err(|e| failed(path, e))?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(n)
        .x_label_formatter(&|x| {
            let k = x.round();
            if (x - k).abs() < 1e-9 && k >= 0.0 {
                labels.get(k as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .y_label_formatter(&tick_label)
        .draw()
        .map_err(|e| failed(path, e))?;
    for (k, (_, values)) in groups.iter().enumerate() {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            continue;
        }
        v.sort_by(f64::total_cmp);
        let x = k as f64;
        let q = |p| quantile(&v, p);
        let colour = COLOURS[k % COLOURS.len()];
        let elements: Vec<DynElement<'static, BitMapBackend, (f64, f64)>> = vec![
            Rectangle::new(
                [(x - 0.3, q(0.25)), (x + 0.3, q(0.75))],
                colour.mix(0.4).filled(),
            )
            .into_dyn(),
            Rectangle::new(
                [(x - 0.3, q(0.25)), (x + 0.3, q(0.75))],
                colour.stroke_width(1),
            )
            .into_dyn(),
            PathElement::new(
                vec![(x - 0.3, q(0.5)), (x + 0.3, q(0.5))],
                BLACK.stroke_width(2),
            )
            .into_dyn(),
            PathElement::new(vec![(x, q(0.05)), (x, q(0.25))], colour.stroke_width(1)).into_dyn(),
            PathElement::new(vec![(x, q(0.75)), (x, q(0.95))], colour.stroke_width(1)).into_dyn(),
        ];
        chart.draw_series(elements).map_err(|e| failed(path, e))?;
    }
    root.present().map_err(|e| failed(path, e))
}
