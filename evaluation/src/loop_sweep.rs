//! The broken-loop frequency sweep through the co-simulation: a sine injected at the
//! cyclic's loop break (`excitation_lat` or `excitation_lon`, added to the controller's
//! output after its law), the controller's own part `c = δ − x` and the total `u = δ` fitted
//! at the injected frequency, and the loop transfer at the break `L(jω) = −C/U`; then the
//! gain-crossover frequency, phase margin and gain margin read off the measured points, to
//! set beside the linearization's.

use std::f64::consts::PI;
use std::fmt::Write;

use crate::EvalError;
use crate::cosim::Table;
use crate::loop_metrics::Axis;

/// Frequencies of the broken-loop sweep (rad/s): log-spaced over the crossovers, and 1-2
/// rad/s apart from 12.5 to 25 rad/s, where the rotor-fuselage modes hold the loop's phase
/// within a few degrees of -180 deg and it may cross there more than once (with the
/// shipped roll loop at 30 rad/s of adaptive bandwidth the linear analysis crosses at 14.4
/// rad/s, 9.2 dB, and again at 24 rad/s, 12.7 dB; a grid of 12.5, 16, 20, 25 rad/s saw
/// only the second).
pub const FREQUENCIES: [f64; 23] = [
    0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0, 10.0, 12.5, 14.0, 15.0, 16.0, 17.0, 18.0, 20.0,
    22.0, 24.0, 25.0, 28.0, 32.0, 40.0,
];

/// Amplitude of the injected sine (rad of cyclic): small enough to stay linear.
pub const AMPLITUDE: f64 = 0.002;

/// A complex number (re, im), enough for phasors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phasor {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Phasor {
    /// |z|.
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }

    /// arg z (deg, in (−180, 180]).
    pub fn phase_deg(self) -> f64 {
        self.im.atan2(self.re).to_degrees()
    }

    fn div(self, o: Phasor) -> Phasor {
        let d = o.re * o.re + o.im * o.im;
        Phasor {
            re: (self.re * o.re + self.im * o.im) / d,
            im: (self.im * o.re - self.re * o.im) / d,
        }
    }
}

/// Seconds simulated at `omega` (rad/s): 4 periods to settle and 6 to fit, at least 12 s,
/// rounded up to whole 0.02 s steps (cosim refuses a stop time the step does not reach).
pub fn duration(omega: f64) -> f64 {
    let step = 0.02;
    ((10.0 * 2.0 * PI / omega).max(12.0) / step).ceil() * step
}

/// The scenario of one sweep point: no commands, a sine of [`AMPLITUDE`] at `omega` on the
/// loop break of `axis`, the controller on a priori derivatives without adaptation (the
/// linear controller the linearization describes).
pub fn scenario(speed: f64, axis: Axis, omega: f64) -> String {
    let linear = [("use_estimates", "false"), ("adaptation", "false")];
    scenario_with(speed, axis, omega, &linear)
}

/// The scenario of one sweep point with the controller's `parameters` (`nnrfc.<name>`
/// values) set; none: the controller as shipped, estimates and adaptation on, the estimator
/// running.
pub fn scenario_with(speed: f64, axis: Axis, omega: f64, parameters: &[(&str, &str)]) -> String {
    let named: Vec<(String, String)> = parameters
        .iter()
        .map(|(k, v)| (format!("nnrfc.{k}"), (*v).to_owned()))
        .collect();
    scenario_in(speed, axis, omega, &named)
}

/// The scenario input at the loop break of `axis`: added to the controller's cyclic after
/// its law.
pub fn break_input(axis: Axis) -> &'static str {
    match axis {
        Axis::Roll => "excitation_lat",
        Axis::Pitch => "excitation_lon",
    }
}

/// The scenario's `[[signal]]` of one sweep point: a sine of [`AMPLITUDE`] at `omega` on the
/// loop break of `axis` from `start` (s) for [`duration`].
pub fn sine_signal(axis: Axis, omega: f64, start: f64) -> String {
    format!(
        "[[signal]]\ntarget = \"{}\"\nkind = \"sine_sweep\"\nstart = {start:?}\n\
         amplitude = {AMPLITUDE:?}\nduration = {:?}\nf0 = {f:?}\nf1 = {f:?}\n",
        break_input(axis),
        duration(omega),
        f = omega / (2.0 * PI),
    )
}

/// The scenario of one sweep point with any component's `parameters` (full
/// `component.variable` names: a plant fault, turbulence and noise, controller settings).
pub fn scenario_in(speed: f64, axis: Axis, omega: f64, parameters: &[(String, String)]) -> String {
    let target = break_input(axis);
    let mut s = String::new();
    let _ = write!(
        s,
        "description = \"loop-break sweep, {} at {omega} rad/s, {speed} m/s\"\n\
         [experiment]\nstart = 0.0\nstop = {stop:?}\nstep = 0.02\nalgorithm = \"jacobi\"\n\
         [parameters]\n\"heli.trim_speed\" = {speed:?}\n\"nnrfc.trim_speed\" = {speed:?}\n{controller}\
         {sine}[record]\nsignals = [\"{target}\", \"nnrfc.delta_lon\", \"nnrfc.delta_lat\"]\n",
        axis.name(),
        controller = parameters
            .iter()
            .map(|(k, v)| format!("\"{k}\" = {v}\n"))
            .collect::<String>(),
        stop = duration(omega),
        sine = sine_signal(axis, omega, 0.0),
    );
    s
}

/// The phasor at `omega` of `values` over rows from `from` (s): least squares of
/// a sin ωt + b cos ωt + c + d t, returned as b − j a (so that x(t) = Re{P e^{jωt}}).
pub fn fit(times: &[f64], values: &[f64], omega: f64, from: f64) -> Phasor {
    // Normal equations of the 4-parameter fit, solved by Gaussian elimination.
    let mut m = [[0.0; 5]; 4];
    for (&t, &y) in times.iter().zip(values) {
        if t < from {
            continue;
        }
        let row = [(omega * t).sin(), (omega * t).cos(), 1.0, t];
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] += row[i] * row[j];
            }
            m[i][4] += row[i] * y;
        }
    }
    for col in 0..4 {
        let pivot = (col..4)
            .max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))
            .unwrap_or(col);
        m.swap(col, pivot);
        let p = m[col][col];
        if p.abs() < 1e-300 {
            return Phasor {
                re: f64::NAN,
                im: f64::NAN,
            };
        }
        for v in m[col].iter_mut().skip(col) {
            *v /= p;
        }
        let pivot_row = m[col];
        for (r, row) in m.iter_mut().enumerate() {
            if r != col {
                let f = row[col];
                for (v, pv) in row.iter_mut().zip(pivot_row.iter()).skip(col) {
                    *v -= f * pv;
                }
            }
        }
    }
    Phasor {
        re: m[1][4],
        im: -m[0][4],
    }
}

/// The controller's part C and the total cyclic U at `omega`, fitted from a sweep run's
/// table (`axis`'s injected signal and cyclic) over the last 60% of the sine that began at
/// `onset` (s) and lasted [`duration`].
pub fn loop_phasors(
    table: &Table,
    axis: Axis,
    omega: f64,
    onset: f64,
) -> Result<(Phasor, Phasor), EvalError> {
    let delta = match axis {
        Axis::Roll => "nnrfc.delta_lat",
        Axis::Pitch => "nnrfc.delta_lon",
    };
    let (x, u) = (table.column(break_input(axis))?, table.column(delta)?);
    let c: Vec<f64> = u.iter().zip(&x).map(|(u, x)| u - x).collect();
    let from = onset + 0.4 * duration(omega);
    Ok((
        fit(&table.times, &c, omega, from),
        fit(&table.times, &u, omega, from),
    ))
}

/// L(jω) = −C/U from a sweep run's table (`axis`'s injected signal and cyclic).
pub fn loop_transfer(table: &Table, axis: Axis, omega: f64) -> Result<Phasor, EvalError> {
    let (c, u) = loop_phasors(table, axis, omega, 0.0)?;
    Ok(ensemble_transfer(&[(c, u)]))
}

/// L(jω) = −ΣC/ΣU over runs of the same injection (same start, same phase) in independent
/// disturbances, such as turbulence seeds: the disturbance, uncorrelated with the injection,
/// averages out of both sums, where one record in turbulence moves the phase margin by
/// ±4° and the gain margin by ±1 dB from seed to seed.
pub fn ensemble_transfer(runs: &[(Phasor, Phasor)]) -> Phasor {
    let sum = |pick: fn(&(Phasor, Phasor)) -> Phasor| {
        runs.iter()
            .map(pick)
            .fold(Phasor { re: 0.0, im: 0.0 }, |a, p| Phasor {
                re: a.re + p.re,
                im: a.im + p.im,
            })
    };
    let l = sum(|r| r.0).div(sum(|r| r.1));
    Phasor {
        re: -l.re,
        im: -l.im,
    }
}

/// Margins read off measured points.
///
/// A −180° crossing where |L| < 1 bounds how far the loop gain may rise (the upper gain
/// margin); one where |L| > 1, as the attitude loop's double integration gives at low
/// frequency, bounds how far it may fall (the lower gain margin). The ±6 dB requirement
/// (MIL-F-9490D 3.1.3.6) asks for both; python-control's `stability_margins` reports only the
/// one closer to 0 dB.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepMargins {
    /// Where |L| crosses 1 (rad/s), log-log interpolated.
    pub crossover: Option<f64>,
    /// 180° + ∠L there (deg).
    pub phase_margin: Option<f64>,
    /// The upper gain margin: the smallest −20 log10 |L| (dB, > 0) over the −180° (mod 360°)
    /// crossings where |L| < 1, interpolated; None: no such crossing.
    pub gain_margin_db: Option<f64>,
    /// Where that crossing is (rad/s).
    pub phase_crossover: Option<f64>,
    /// The lower gain margin: the −20 log10 |L| closest to 0 (dB, < 0) over the crossings
    /// where |L| > 1; None: no such crossing.
    pub lower_gain_margin_db: Option<f64>,
    /// Where that crossing is (rad/s).
    pub lower_phase_crossover: Option<f64>,
}

/// The loop specifications (thesis 5.3, gain margin both ways) on one loop's margins: upper
/// GM ≥ 6 dB (None: no such crossing), lower GM ≤ −6 dB (None: no such crossing), PM ≥ 45°
/// and crossover ≤ 10 rad/s (both required).
pub fn meets_loop_specs(
    gain_margin_db: Option<f64>,
    lower_gain_margin_db: Option<f64>,
    phase_margin_deg: Option<f64>,
    crossover_rad_s: Option<f64>,
) -> bool {
    gain_margin_db.is_none_or(|g| g >= 6.0)
        && lower_gain_margin_db.is_none_or(|g| g <= -6.0)
        && phase_margin_deg.is_some_and(|p| p >= 45.0)
        && crossover_rad_s.is_some_and(|w| w <= 10.0)
}

impl SweepMargins {
    /// The loop specifications ([`meets_loop_specs`]) on the measured margins.
    pub fn meets_specs(&self) -> bool {
        meets_loop_specs(
            self.gain_margin_db,
            self.lower_gain_margin_db,
            self.phase_margin,
            self.crossover,
        )
    }
}

/// The margins of `points` (ω rad/s, L), sorted by ω.
pub fn margins(points: &[(f64, Phasor)]) -> SweepMargins {
    // Unwrapped phase, starting from the first point's.
    let mut phases = Vec::with_capacity(points.len());
    for (i, (_, l)) in points.iter().enumerate() {
        let mut p = l.phase_deg();
        if i > 0 {
            let prev: f64 = phases[i - 1];
            while p - prev > 180.0 {
                p -= 360.0;
            }
            while p - prev < -180.0 {
                p += 360.0;
            }
        }
        phases.push(p);
    }
    let mut out = SweepMargins {
        crossover: None,
        phase_margin: None,
        gain_margin_db: None,
        phase_crossover: None,
        lower_gain_margin_db: None,
        lower_phase_crossover: None,
    };
    for i in 1..points.len() {
        let (w0, l0) = points[i - 1];
        let (w1, l1) = points[i];
        let (m0, m1) = (l0.abs().log10(), l1.abs().log10());
        let at = |f: f64| 10f64.powf(w0.log10() + f * (w1.log10() - w0.log10()));
        if out.crossover.is_none() && m0 >= 0.0 && m1 < 0.0 {
            let f = m0 / (m0 - m1);
            out.crossover = Some(at(f));
            out.phase_margin = Some(180.0 + phases[i - 1] + f * (phases[i] - phases[i - 1]));
        }
        // Every crossing of −180° (mod 360°), sorted into upper and lower margins.
        let (lo, hi) = (phases[i - 1].min(phases[i]), phases[i - 1].max(phases[i]));
        let mut k = ((hi + 180.0) / 360.0).floor();
        while -180.0 + 360.0 * k >= lo {
            let target = -180.0 + 360.0 * k;
            if target <= hi && (phases[i] - phases[i - 1]).abs() > 0.0 {
                let f = (target - phases[i - 1]) / (phases[i] - phases[i - 1]);
                let gm = -20.0 * (m0 + f * (m1 - m0));
                if gm >= 0.0 {
                    if out.gain_margin_db.is_none_or(|g| gm < g) {
                        out.gain_margin_db = Some(gm);
                        out.phase_crossover = Some(at(f));
                    }
                } else if out.lower_gain_margin_db.is_none_or(|g| gm > g) {
                    out.lower_gain_margin_db = Some(gm);
                    out.lower_phase_crossover = Some(at(f));
                }
            }
            k -= 1.0;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_recovers_a_phasor_under_drift() {
        let omega = 3.0;
        let times: Vec<f64> = (0..1000).map(|k| k as f64 * 0.02).collect();
        let values: Vec<f64> = times
            .iter()
            .map(|t| 0.7 * (omega * t + 0.4).cos() + 0.1 + 0.01 * t)
            .collect();
        let p = fit(&times, &values, omega, 0.0);
        assert!((p.abs() - 0.7).abs() < 1e-9);
        assert!((p.phase_deg() - 0.4f64.to_degrees()).abs() < 1e-7);
    }

    #[test]
    fn margins_of_an_integrator_with_delay() {
        // L = k e^{−sT}/s: crossover k, PM 90° − kT, phase crossover π/(2T).
        let (k, t) = (2.0, 0.1);
        let points: Vec<(f64, Phasor)> = (0..200)
            .map(|i| {
                let w = 0.5 * 1.03f64.powi(i);
                let mag = k / w;
                let ph = -PI / 2.0 - w * t;
                (
                    w,
                    Phasor {
                        re: mag * ph.cos(),
                        im: mag * ph.sin(),
                    },
                )
            })
            .collect();
        let m = margins(&points);
        assert!((m.crossover.expect("crossover") - k).abs() < 0.01);
        assert!((m.phase_margin.expect("pm") - (90.0 - (k * t).to_degrees())).abs() < 0.2);
        let wpc = PI / (2.0 * t);
        assert!((m.phase_crossover.expect("wpc") - wpc).abs() < 0.05 * wpc);
        let gm = -20.0 * (k / wpc).log10();
        assert!((m.gain_margin_db.expect("gm") - gm).abs() < 0.3);
    }

    #[test]
    fn a_crossing_above_unit_gain_is_a_lower_margin_and_the_upper_one_stays() {
        // L = k (s + 1)² e^{−sT} / s³, conditionally stable: ∠L rises through −180° near
        // 1 rad/s with |L| ≈ 2k (a gain reduction margin) and falls back through it at high
        // frequency, past the crossover, through the delay (a gain increase margin).
        let (k, t) = (5.0, 0.05);
        let phase = |w: f64| -1.5 * PI + 2.0 * w.atan() - w * t;
        let mag = |w: f64| k * (1.0 + w * w) / (w * w * w);
        let points: Vec<(f64, Phasor)> = (0..400)
            .map(|i| {
                let w = 0.05 * 1.02f64.powi(i);
                let (m, p) = (mag(w), phase(w));
                (
                    w,
                    Phasor {
                        re: m * p.cos(),
                        im: m * p.sin(),
                    },
                )
            })
            .collect();
        // The two −180° crossings, by bisection on the exact phase.
        let crossing = |mut lo: f64, mut hi: f64| {
            let rising = phase(hi) > phase(lo);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if (phase(mid) > -PI) == rising {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            0.5 * (lo + hi)
        };
        let (w_low, w_high) = (crossing(0.1, 3.0), crossing(10.0, 60.0));
        let m = margins(&points);
        let lower = m.lower_gain_margin_db.expect("lower margin");
        let upper = m.gain_margin_db.expect("upper margin");
        assert!((lower + 20.0 * mag(w_low).log10()).abs() < 0.1, "{m:?}");
        assert!((upper + 20.0 * mag(w_high).log10()).abs() < 0.1, "{m:?}");
        // About −20 dB and +16 dB, PM 53° at 5 rad/s: every specification met.
        assert!(m.meets_specs(), "{m:?}");
    }
}
