//! PNG plots of recorded signals against time (plotters, with a TrueType font found on
//! the system: Debian's fonts-dejavu-core).

use std::path::Path;
use std::sync::OnceLock;

use plotters::prelude::*;

use crate::error::CosimError;
use crate::scenario::Plot;

/// Fonts looked for, in order.
const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

static FONT: OnceLock<Result<(), String>> = OnceLock::new();

/// Registers a system font once; `Err` says why plots cannot have text.
pub(crate) fn font() -> Result<(), String> {
    FONT.get_or_init(|| {
        let bytes = FONT_PATHS
            .iter()
            .find_map(|p| std::fs::read(p).ok())
            .ok_or_else(|| {
                format!(
                    "no TrueType font found (looked in {}); install fonts-dejavu-core",
                    FONT_PATHS.join(", ")
                )
            })?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| "the font could not be registered".to_string())
    })
    .clone()
}

/// The series colours, in order.
pub(crate) const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// The file name of a plot: its `file`, or its title in lower case with `_` for the rest.
pub fn file_name(plot: &Plot) -> String {
    plot.file.clone().unwrap_or_else(|| {
        let mut slug = String::new();
        for c in plot.title.chars() {
            if c.is_ascii_alphanumeric() {
                slug.push(c.to_ascii_lowercase());
            } else if !slug.ends_with('_') {
                slug.push('_');
            }
        }
        format!("{}.png", slug.trim_matches('_'))
    })
}

/// `values` with the samples where `valid` is 0 replaced by NaN (drawn as gaps).
pub fn masked(values: &[f64], valid: Option<&[f64]>) -> Vec<f64> {
    match valid {
        Some(ok) => values
            .iter()
            .zip(ok)
            .map(|(v, ok)| if *ok != 0.0 { *v } else { f64::NAN })
            .collect(),
        None => values.to_vec(),
    }
}

/// The runs of consecutive finite points: a line is drawn through each, never across a gap.
fn segments(times: &[f64], values: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (t, v) in times.iter().zip(values) {
        if v.is_finite() {
            if let Some(last) = out.last_mut() {
                last.push((*t, *v));
            }
        } else if out.last().is_some_and(|s| !s.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

fn draw_err(path: &Path, e: impl std::fmt::Display) -> CosimError {
    CosimError::Output(format!("{}: {e}", path.display()))
}

/// Draws `series` (name, values) against `times` into `path`.
pub fn draw(
    path: &Path,
    plot: &Plot,
    times: &[f64],
    series: &[(&str, &[f64])],
) -> Result<(), CosimError> {
    font().map_err(|e| draw_err(path, e))?;
    let (t0, t1) = match (times.first(), times.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        (Some(&a), _) => (a, a + 1.0),
        _ => (0.0, 1.0),
    };
    let finite = series
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let (lo, hi) = if lo > hi {
        (-1.0, 1.0)
    } else if hi - lo < 1e-12 * (1.0 + hi.abs()) {
        (lo - 1.0, hi + 1.0)
    } else {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    };
    let root = BitMapBackend::new(path, (1000, 450)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_err(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&plot.title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(|e| draw_err(path, e))?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc(plot.y_label.clone().unwrap_or_default())
        .y_label_formatter(&tick_label)
        .draw()
        .map_err(|e| draw_err(path, e))?;
    for (k, (name, values)) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        for (n, points) in segments(times, values).into_iter().enumerate() {
            let drawn = chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(|e| draw_err(path, e))?;
            if n == 0 {
                drawn.label(*name).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| draw_err(path, e))?;
    root.present().map_err(|e| draw_err(path, e))
}

/// A y tick label: up to six decimals without trailing zeros (tick values carry rounding
/// noise such as 0.30000000000000004), and "0" rather than "-0" for a tick at zero.
pub(crate) fn tick_label(v: &f64) -> String {
    let shown = format!("{v:.6}");
    let shown = shown.trim_end_matches('0').trim_end_matches('.').to_owned();
    if shown == "-0" { "0".to_owned() } else { shown }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_samples_become_gaps_and_no_line_crosses_a_gap() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        let ok = [1.0, 0.0, 0.0, 1.0, 1.0];
        let m = masked(&v, Some(&ok));
        assert_eq!(m[0], 1.0);
        assert!(m[1].is_nan() && m[2].is_nan());
        assert_eq!(masked(&v, None), v.to_vec());
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        assert_eq!(
            segments(&t, &m),
            vec![vec![(0.0, 1.0)], vec![(3.0, 4.0), (4.0, 5.0)]]
        );
    }
}
