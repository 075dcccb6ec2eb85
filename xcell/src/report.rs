//! The trim and linearization of a flight condition as one serializable report (what the
//! `heli-trim` command prints as JSON or as a table).

use nalgebra::DMatrix;
use serde::Serialize;

use crate::dynamics::Helicopter;
use crate::linearize::{Derivative, INPUTS, NX, STATES, linearize_full, linearize_reduced};
use crate::modes::{Mode, modes};
use crate::params::Params;
use crate::state::{Faults, N_PLANT, STATE_NAMES};
use crate::trim::{TrimError, TrimPoint, solve_trim};
use crate::yaw_gyro::YawGyro;

/// Magnitudes that make eigenvector entries comparable across states (m/s, rad, rad/s).
pub const MODE_SCALES: [f64; NX] = [1.0, 1.0, 1.0, 0.1, 0.1, 1.0, 0.5, 0.5, 0.5, 0.02, 0.02];

/// The same for the full plant: servo positions count in hundredths of a radian (a servo
/// mode moves its own states most), rates of servos and positions hardly at all.
pub const FULL_MODE_SCALES: [f64; N_PLANT] = [
    1.0, 1.0, 1.0, 0.5, 0.5, 0.5, 0.1, 0.1, 1.0, 100.0, 100.0, 100.0, 0.05, 0.05, 10.0, 0.1, 0.1,
    0.01, 0.3, 3e-4, 0.01, 0.3, 3e-4, 0.01, 0.3, 3e-4, 0.01, 0.3, 3e-4,
];

/// Trim, reference derivatives, state-space matrices and natural modes at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct TrimReport {
    /// The trim point.
    pub trim: TrimPoint,
    /// The physical limit the trim exceeds, if any (the FMU refuses such a trim).
    pub limit_violation: Option<String>,
    /// Named derivatives of the reduced model.
    pub derivatives: Vec<Derivative>,
    /// State names of A and B.
    pub states: Vec<&'static str>,
    /// Input names of B.
    pub inputs: Vec<&'static str>,
    /// A (row-major, 11×11).
    pub a: Vec<Vec<f64>>,
    /// B (row-major, 11×5).
    pub b: Vec<Vec<f64>>,
    /// Natural modes of the reduced model (rotor speed, servos, gyro, governor held), fastest first.
    pub modes: Vec<Mode>,
    /// Natural modes of the full 29-state plant with servos, heading-lock gyro, governor and
    /// rotor speed in the loop (what the FMU flies with no input), fastest first.
    pub full_modes: Vec<Mode>,
}

/// Trims at `speed` (m/s) with default gyro and no faults and linearizes there.
pub fn trim_report(params: &Params, speed: f64) -> Result<TrimReport, TrimError> {
    let faults = Faults::default();
    let trim = solve_trim(params, speed, &faults)?;
    let heli = Helicopter {
        params: params.clone(),
        gyro: YawGyro::default(),
        trim: trim.actuators,
    };
    let lin = linearize_reduced(&heli, &trim, &faults);
    let a = DMatrix::from_fn(NX, NX, |i, j| lin.a[(i, j)]);
    let (a_full, _) = linearize_full(&heli, &trim.plant_state(params, 30.0), &faults);
    Ok(TrimReport {
        limit_violation: trim.limit_violation(),
        derivatives: lin.derivatives(heli.gyro.kp),
        states: STATES.to_vec(),
        inputs: INPUTS.to_vec(),
        a: (0..NX)
            .map(|i| (0..NX).map(|j| lin.a[(i, j)]).collect())
            .collect(),
        b: (0..NX)
            .map(|i| (0..INPUTS.len()).map(|j| lin.b[(i, j)]).collect())
            .collect(),
        modes: modes(&a, &STATES, &MODE_SCALES),
        full_modes: modes(&a_full, &STATE_NAMES, &FULL_MODE_SCALES),
        trim,
    })
}

impl TrimReport {
    /// A readable table: trim, derivatives and modes (thesis 3.2.3 columns).
    pub fn table(&self) -> String {
        let t = &self.trim;
        let a = &t.actuators;
        let mut s = format!("Trim at {} m/s (level flight, heading north)\n", t.speed);
        if let Some(v) = &self.limit_violation {
            s += &format!("  WARNING: not a physical trim: {v}\n");
        }
        let rows: [(&str, f64, &str); 13] = [
            ("phi", t.phi.to_degrees(), "deg"),
            ("theta", t.theta.to_degrees(), "deg"),
            ("u", t.velocity[0], "m/s"),
            ("v", t.velocity[1], "m/s"),
            ("w", t.velocity[2], "m/s"),
            ("a1", t.flapping[0], "rad"),
            ("b1", t.flapping[1], "rad"),
            ("delta_lon", a.lon, "rad"),
            ("delta_lat", a.lat, "rad"),
            ("delta_col", a.col, "rad"),
            ("tail pitch", a.tail, "rad"),
            ("throttle", a.throttle, "1"),
            ("thrust", t.airframe.thrust, "N"),
        ];
        for (name, v, unit) in rows {
            s += &format!("  {name:<12} {v:>12.5} {unit}\n");
        }
        s += &format!(
            "  {:<12} {:>12.1} W\n  {:<12} {:>12.2e} (largest rate left)\n",
            "power", t.airframe.engine_power, "residual", t.residual
        );
        s += "\nReference derivatives (reduced 11-state model, thesis 4.5.6)\n";
        for d in &self.derivatives {
            s += &format!("  {:<10} {:>12.5} {}\n", d.name, d.value, d.unit);
        }
        s += "\nNatural modes of the reduced model (rotor speed, servos, gyro, governor held)\n";
        s += &mode_table(&self.modes);
        s +=
            "\nNatural modes of the full plant (servos, gyro, governor, rotor speed in the loop)\n";
        s += &mode_table(&self.full_modes);
        s
    }
}

/// The thesis 3.2.3 columns for a list of modes.
fn mode_table(modes: &[Mode]) -> String {
    let mut s = String::from(
        "  eigenvalue                      wn [rad/s]   zeta     period [s]  t_half/double [s]  dominant states\n",
    );
    for m in modes {
        let ev = if m.imag > 0.0 {
            format!("{:9.4} ± {:8.4}i", m.real, m.imag)
        } else {
            format!("{:9.4}            ", m.real)
        };
        let period = m
            .period
            .map(|p| format!("{p:10.3}"))
            .unwrap_or_else(|| format!("{:>10}", "-"));
        let half = m
            .time_to_half_or_double
            .map(|t| format!("{t:10.3} {}", if m.unstable { "double" } else { "half" }))
            .unwrap_or_else(|| format!("{:>10}", "-"));
        s += &format!(
            "  {ev:<30} {:10.4} {:8.4} {period} {half:>18}  {}\n",
            m.natural_frequency,
            m.damping,
            m.dominant_states.join(", ")
        );
    }
    s
}
