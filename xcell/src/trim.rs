//! Trim of the full nonlinear model in level, straight flight (thesis 3.1), by a
//! Levenberg-Marquardt solve of all airframe rates to zero, not by simulation.
//!
//! Unknowns: φ, θ, a1, b1 and the five actuator positions (cyclics, collective, tail rotor
//! pitch, throttle). Equations: u̇ = v̇ = ẇ = ṗ = q̇ = ṙ = ȧ1 = ḃ1 = Ω̇ = 0 at Ω = Ω_nom, with
//! the flight path horizontal at `speed` along the heading (ψ = 0, north). Speeds above
//! hover are reached by continuation in steps of at most [`CONTINUATION_STEP`].

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::dynamics::{Airframe, BodyState, airframe};
use crate::frames::{apply, earth_to_body};
use crate::linearize::central_jacobian;
use crate::params::Params;
use crate::servo::{S9402, S9450, SERVO_STATES};
use crate::state::*;

/// Largest speed increment of the continuation from hover (m/s).
pub const CONTINUATION_STEP: f64 = 2.5;
/// Convergence threshold on the largest airframe rate (SI units).
pub const RESIDUAL_TOLERANCE: f64 = 1e-10;

const N: usize = 9;
type Vector = SVector<f64, N>;
type Matrix = SMatrix<f64, N, N>;

/// Names of the trim unknowns, in solver order.
pub const UNKNOWNS: [&str; N] = [
    "phi", "theta", "a1", "b1", "lon", "lat", "col", "tail", "throttle",
];

/// Why no trim was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrimError {
    /// The parameters are not a physical helicopter.
    #[error("the parameters are not physical: {0}")]
    BadParameters(String),
    /// The requested speed is outside what the model covers.
    #[error("trim speed {0} m/s is outside 0 to 40 m/s")]
    SpeedOutOfRange(f64),
    /// The solver did not bring the rates to zero.
    #[error(
        "no trim at {speed} m/s: the solver stopped with residual {residual:.3e} after {iterations} iterations ({hint})"
    )]
    NotConverged {
        /// Speed (m/s).
        speed: f64,
        /// Largest remaining rate.
        residual: f64,
        /// Iterations used at the last continuation step.
        iterations: usize,
        /// What is likely at fault.
        hint: String,
    },
    /// A solution exists mathematically but violates a physical limit.
    #[error("no physical trim at {speed} m/s: {reason}")]
    Infeasible {
        /// Speed (m/s).
        speed: f64,
        /// The limit that is exceeded.
        reason: String,
    },
}

/// A trimmed flight condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrimPoint {
    /// Flight speed along the horizontal flight path (m/s).
    pub speed: f64,
    /// Roll angle φ (rad).
    pub phi: f64,
    /// Pitch angle θ (rad).
    pub theta: f64,
    /// Body velocities [u, v, w] (m/s).
    pub velocity: [f64; 3],
    /// Flapping [a1, b1] (rad).
    pub flapping: [f64; 2],
    /// Actuator positions at trim.
    pub actuators: Actuators,
    /// Largest airframe rate left at the solution (SI).
    pub residual: f64,
    /// Solver iterations (all continuation steps).
    pub iterations: usize,
    /// Forces, moments and rotor data at trim.
    pub airframe: Airframe,
}

fn body_state(p: &Params, speed: f64, z: &Vector) -> BodyState {
    let l_bi = earth_to_body(z[0], z[1], 0.0);
    BodyState {
        velocity: apply(&l_bi, [speed, 0.0, 0.0]),
        rates: [0.0; 3],
        phi: z[0],
        theta: z[1],
        flapping: [z[2], z[3]],
        omega: p.Omega_nom,
    }
}

fn actuators(z: &Vector) -> Actuators {
    Actuators::from_array([z[4], z[5], z[6], z[7], z[8]])
}

fn residual(p: &Params, speed: f64, faults: &Faults, z: &Vector) -> (Vector, Airframe) {
    let af = airframe(
        p,
        &body_state(p, speed, z),
        &actuators(z),
        faults,
        &Wind::default(),
    );
    let r = Vector::from_column_slice(&[
        af.velocity_rates[0],
        af.velocity_rates[1],
        af.velocity_rates[2],
        af.rate_rates[0],
        af.rate_rates[1],
        af.rate_rates[2],
        af.flap_rates[0],
        af.flap_rates[1],
        af.omega_rate,
    ]);
    (r, af)
}

fn jacobian(p: &Params, speed: f64, faults: &Faults, z: &Vector) -> Matrix {
    let z0: [f64; N] = (*z).into();
    let j = central_jacobian(
        |z: &[f64; N]| residual(p, speed, faults, &Vector::from(*z)).0.into(),
        &z0,
        |_, x| 1e-7 * x.abs().max(1.0),
    );
    Matrix::from_fn(|r, c| j[(r, c)])
}

/// Levenberg-Marquardt from `z`; returns the solution, its residual and the iterations.
fn solve_at(p: &Params, speed: f64, faults: &Faults, mut z: Vector) -> (Vector, f64, usize) {
    let mut r = residual(p, speed, faults, &z).0;
    let mut cost = r.norm_squared();
    let mut damping = 1e-3;
    for it in 1..=200 {
        if r.amax() < RESIDUAL_TOLERANCE {
            return (z, r.amax(), it - 1);
        }
        let j = jacobian(p, speed, faults, &z);
        let jtj = j.transpose() * j;
        let g = j.transpose() * r;
        let mut improved = false;
        for _ in 0..30 {
            let mut lhs = jtj;
            for d in 0..N {
                lhs[(d, d)] += damping * jtj[(d, d)].max(1e-12);
            }
            let Some(step) = lhs.lu().solve(&(-g)) else {
                damping *= 10.0;
                continue;
            };
            let trial = z + step;
            let (r_trial, _) = residual(p, speed, faults, &trial);
            let c = r_trial.norm_squared();
            if c.is_finite() && c < cost {
                z = trial;
                r = r_trial;
                cost = c;
                damping = (damping / 10.0).max(1e-12);
                improved = true;
                break;
            }
            damping *= 10.0;
        }
        if !improved {
            return (z, r.amax(), it);
        }
    }
    (z, r.amax(), 200)
}

fn initial_guess(p: &Params) -> Vector {
    Vector::from_column_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, p.delta_r_trim, 0.5])
}

impl TrimPoint {
    /// The first physical limit the trim exceeds, if any: throttle within [0, 1], thrust
    /// below C_Tmax, attitude within 35°, flapping within 0.3 rad, blade pitch within travel.
    pub fn limit_violation(&self) -> Option<String> {
        let a = &self.actuators;
        let af = &self.airframe;
        if a.throttle > 1.0 {
            return Some(format!(
                "the engine would need throttle {:.3} > 1 ({:.0} W at the rotor shaft, more than P_eng_max)",
                a.throttle, af.engine_power
            ));
        }
        if a.throttle < 0.0 {
            return Some(format!(
                "the engine would need negative throttle {:.3}",
                a.throttle
            ));
        }
        if af.ct_limited {
            return Some("the main rotor is at its thrust limit C_Tmax".into());
        }
        if self.phi.abs() > 0.6 || self.theta.abs() > 0.6 {
            return Some(format!(
                "attitude phi = {:.1} deg, theta = {:.1} deg is beyond 35 deg",
                self.phi.to_degrees(),
                self.theta.to_degrees()
            ));
        }
        if self.flapping[0].abs() > 0.3 || self.flapping[1].abs() > 0.3 {
            return Some(format!(
                "flapping a1 = {:.3}, b1 = {:.3} rad exceeds 0.3 rad",
                self.flapping[0], self.flapping[1]
            ));
        }
        if a.col.abs() > 0.35 || a.tail.abs() > 0.6 {
            return Some(format!(
                "blade pitch beyond its travel (collective {:.3} rad, tail {:.3} rad)",
                a.col, a.tail
            ));
        }
        None
    }
}

/// Trims the helicopter at `speed` (m/s) in level, straight flight with the given faults, and
/// refuses a solution that exceeds a physical limit ([`TrimPoint::limit_violation`]).
pub fn trim(p: &Params, speed: f64, faults: &Faults) -> Result<TrimPoint, TrimError> {
    let t = solve_trim(p, speed, faults)?;
    match t.limit_violation() {
        Some(reason) => Err(TrimError::Infeasible { speed, reason }),
        None => Ok(t),
    }
}

/// Solves the trim equations at `speed` (m/s) without checking physical limits.
pub fn solve_trim(p: &Params, speed: f64, faults: &Faults) -> Result<TrimPoint, TrimError> {
    let problems = p.problems();
    if !problems.is_empty() {
        return Err(TrimError::BadParameters(problems.join("; ")));
    }
    if !(0.0..=40.0).contains(&speed) {
        return Err(TrimError::SpeedOutOfRange(speed));
    }
    let steps = (speed / CONTINUATION_STEP).ceil().max(1.0) as usize;
    let mut z = initial_guess(p);
    let mut total = 0;
    for k in 1..=steps {
        let v = speed * k as f64 / steps as f64;
        let (sol, res, it) = solve_at(p, v, faults, z);
        total += it;
        if res.is_nan() || res >= RESIDUAL_TOLERANCE {
            let (_, af) = residual(p, v, faults, &sol);
            let hint = if af.ct_limited {
                "the main rotor reached its thrust limit: too heavy for C_Tmax".to_string()
            } else if sol[8] > 1.0 {
                "the required throttle exceeds 1: not enough engine power".to_string()
            } else if faults.engine_power * p.P_eng_max <= p.P_eng_idle {
                "the engine delivers no power (fault_engine_power or P_eng_max)".to_string()
            } else {
                "check mass, inertia, rotor and engine parameters and the faults in force"
                    .to_string()
            };
            return Err(TrimError::NotConverged {
                speed: v,
                residual: res,
                iterations: it,
                hint,
            });
        }
        z = sol;
    }
    let (r, af) = residual(p, speed, faults, &z);
    let body = body_state(p, speed, &z);
    Ok(TrimPoint {
        speed,
        phi: z[0],
        theta: z[1],
        velocity: body.velocity,
        flapping: [z[2], z[3]],
        actuators: actuators(&z),
        residual: r.amax(),
        iterations: total,
        airframe: af,
    })
}

impl TrimPoint {
    /// The full plant state at this trim: heading north, at the origin at `altitude` (m),
    /// rotor at Ω_nom, integrators zero, servos at rest on the trim positions.
    pub fn plant_state(&self, p: &Params, altitude: f64) -> PlantState {
        let mut x = [0.0; N_PLANT];
        x[U] = self.velocity[0];
        x[V] = self.velocity[1];
        x[W] = self.velocity[2];
        x[PHI] = self.phi;
        x[THETA] = self.theta;
        x[ZE] = -altitude;
        x[A1] = self.flapping[0];
        x[B1] = self.flapping[1];
        x[OMEGA] = p.Omega_nom;
        let a = self.actuators;
        x[SERVO_LON..SERVO_LON + SERVO_STATES].copy_from_slice(&S9402.steady_state(a.lon));
        x[SERVO_LAT..SERVO_LAT + SERVO_STATES].copy_from_slice(&S9402.steady_state(a.lat));
        x[SERVO_COL..SERVO_COL + SERVO_STATES].copy_from_slice(&S9402.steady_state(a.col));
        x[SERVO_TAIL..SERVO_TAIL + SERVO_STATES].copy_from_slice(&S9450.steady_state(a.tail));
        x
    }
}
