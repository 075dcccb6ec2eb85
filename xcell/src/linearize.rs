//! Central-difference linearization at trim (thesis 3.2) of the reduced 11-state model of
//! thesis 4.5.6 (states u v w φ θ ψ p q r a1 b1, inputs the five actuator perturbations),
//! and the reference stability and control derivatives read off it.

use nalgebra::{DMatrix, SMatrix};
use serde::{Deserialize, Serialize};

use crate::dynamics::{BodyState, Helicopter, airframe};
use crate::frames::euler_rates;
use crate::state::*;
use crate::trim::TrimPoint;

/// Number of states of the reduced model.
pub const NX: usize = 11;
/// Number of inputs of the reduced model.
pub const NU: usize = 5;
/// State names of the reduced model, in order.
pub const STATES: [&str; NX] = [
    "u", "v", "w", "phi", "theta", "psi", "p", "q", "r", "a1", "b1",
];
/// Input names of the reduced model, in order: servo outputs at the rotor, and throttle.
pub const INPUTS: [&str; NU] = [
    "delta_lon",
    "delta_lat",
    "delta_col",
    "delta_ped",
    "delta_thr",
];

/// The linear model ẋ = A x + B u about a trim point.
#[derive(Debug, Clone, PartialEq)]
pub struct ReducedModel {
    /// State matrix (11×11).
    pub a: SMatrix<f64, NX, NX>,
    /// Input matrix (11×5).
    pub b: SMatrix<f64, NX, NU>,
}

fn reduced_rates(
    heli: &Helicopter,
    x: &[f64; NX],
    u: &[f64; NU],
    trim: &TrimPoint,
    faults: &Faults,
) -> [f64; NX] {
    let body = BodyState {
        velocity: [x[0], x[1], x[2]],
        rates: [x[6], x[7], x[8]],
        phi: x[3],
        theta: x[4],
        flapping: [x[9], x[10]],
        omega: heli.params.Omega_nom,
    };
    let t = trim.actuators;
    // Effectiveness faults scale the perturbations about trim, as the plant applies them.
    let act = Actuators::from_array([
        t.lon + faults.eff_lon * u[0],
        t.lat + faults.eff_lat * u[1],
        t.col + faults.eff_col * u[2],
        t.tail + faults.eff_ped * u[3],
        t.throttle + u[4],
    ]);
    let af = airframe(&heli.params, &body, &act, faults, &Wind::default());
    let e = euler_rates(x[3], x[4], x[6], x[7], x[8]);
    [
        af.velocity_rates[0],
        af.velocity_rates[1],
        af.velocity_rates[2],
        e[0],
        e[1],
        e[2],
        af.rate_rates[0],
        af.rate_rates[1],
        af.rate_rates[2],
        af.flap_rates[0],
        af.flap_rates[1],
    ]
}

/// Perturbation of the central differences for a state of magnitude `x`.
fn state_step(_: usize, x: f64) -> f64 {
    1e-6 * x.abs().max(1.0)
}

/// Perturbation of the central differences for a control (rad or throttle).
fn input_step(_: usize, _: f64) -> f64 {
    1e-7
}

/// The Jacobian ∂f/∂x (R×N) of `f` at `x0` by central differences, perturbing component k
/// by `step(k, x0[k])`.
pub fn central_jacobian<const N: usize, const R: usize>(
    f: impl Fn(&[f64; N]) -> [f64; R],
    x0: &[f64; N],
    step: impl Fn(usize, f64) -> f64,
) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(R, N);
    for k in 0..N {
        let h = step(k, x0[k]);
        let (mut xp, mut xm) = (*x0, *x0);
        xp[k] += h;
        xm[k] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        for i in 0..R {
            j[(i, k)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    j
}

/// Linearizes the reduced model at `trim`: rotor speed, servos, gyro and governor are held
/// at trim, the inputs are the rotor-level actuator perturbations (servo DC gain is 1).
pub fn linearize_reduced(heli: &Helicopter, trim: &TrimPoint, faults: &Faults) -> ReducedModel {
    let x0 = [
        trim.velocity[0],
        trim.velocity[1],
        trim.velocity[2],
        trim.phi,
        trim.theta,
        0.0,
        0.0,
        0.0,
        0.0,
        trim.flapping[0],
        trim.flapping[1],
    ];
    let u0 = [0.0; NU];
    let a = central_jacobian(
        |x| reduced_rates(heli, x, &u0, trim, faults),
        &x0,
        state_step,
    );
    let b = central_jacobian(
        |u| reduced_rates(heli, &x0, u, trim, faults),
        &u0,
        input_step,
    );
    ReducedModel {
        a: SMatrix::from_fn(|i, j| a[(i, j)]),
        b: SMatrix::from_fn(|i, j| b[(i, j)]),
    }
}

/// Linearizes the full 29-state plant (servos, gyro, governor, rotor speed) about `x0` with
/// zero control perturbations: ẋ ≈ A (x − x0) + B δ, for cross-checks of Model Exchange.
pub fn linearize_full(
    heli: &Helicopter,
    x0: &PlantState,
    faults: &Faults,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let wind = Wind::default();
    let eval = |x: &PlantState, c: &Controls| {
        let mut dx = [0.0; N_PLANT];
        heli.derivatives(x, c, faults, &wind, &mut dx);
        dx
    };
    let c0 = Controls::default();
    let a = central_jacobian(|x| eval(x, &c0), x0, state_step);
    let b = central_jacobian(
        |u| eval(x0, &Controls::from_array(*u)),
        &c0.to_array(),
        input_step,
    );
    (a, b)
}

/// A named stability or control derivative and where it sits in (A, B).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DerivativeSpec {
    /// Name, the thesis symbol (`ref.<name>` in heli.fmu, the same name in estimator.fmu).
    pub name: &'static str,
    /// Row (state whose rate it is).
    pub row: usize,
    /// Column in A (`Some`) or, for `None`, the input column in B.
    pub state: Option<usize>,
    /// Input column in B when `state` is `None`.
    pub input: usize,
    /// SI unit of the derivative.
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

const fn a(
    name: &'static str,
    row: usize,
    col: usize,
    unit: &'static str,
    description: &'static str,
) -> DerivativeSpec {
    DerivativeSpec {
        name,
        row,
        state: Some(col),
        input: 0,
        unit,
        description,
    }
}

const fn b(
    name: &'static str,
    row: usize,
    col: usize,
    unit: &'static str,
    description: &'static str,
) -> DerivativeSpec {
    DerivativeSpec {
        name,
        row,
        state: None,
        input: col,
        unit,
        description,
    }
}

/// The derivatives of the parametrized model of thesis 4.5.6 (reduced-model indices).
pub const DERIVATIVES: [DerivativeSpec; 31] = [
    a("X_u", 0, 0, "1/s", "speed damping: du'/du"),
    a("X_theta", 0, 4, "m/s2", "gravity in pitch: du'/dtheta"),
    a("X_a1", 0, 9, "m/s2", "thrust tilt: du'/da1"),
    a("X_b1", 0, 10, "m/s2", "du'/db1"),
    a("Y_v", 1, 1, "1/s", "side-force damping: dv'/dv"),
    a("Y_phi", 1, 3, "m/s2", "gravity in roll: dv'/dphi"),
    a("Y_a1", 1, 9, "m/s2", "dv'/da1"),
    a("Y_b1", 1, 10, "m/s2", "thrust tilt: dv'/db1"),
    a("Z_w", 2, 2, "1/s", "heave damping: dw'/dw"),
    a("Z_a1", 2, 9, "m/s2", "dw'/da1"),
    a("Z_b1", 2, 10, "m/s2", "dw'/db1"),
    b(
        "Z_col",
        2,
        2,
        "m/s2",
        "collective sensitivity: dw'/ddelta_col",
    ),
    a("L_u", 6, 0, "rad/(m.s)", "dp'/du"),
    a("L_v", 6, 1, "rad/(m.s)", "dihedral effect: dp'/dv"),
    a("L_a1", 6, 9, "1/s2", "dp'/da1"),
    a("L_b1", 6, 10, "1/s2", "roll flapping spring: dp'/db1"),
    b("L_col", 6, 2, "1/s2", "dp'/ddelta_col"),
    a("M_u", 7, 0, "rad/(m.s)", "speed stability: dq'/du"),
    a("M_v", 7, 1, "rad/(m.s)", "dq'/dv"),
    a("M_a1", 7, 9, "1/s2", "pitch flapping spring: dq'/da1"),
    a("M_b1", 7, 10, "1/s2", "dq'/db1"),
    b("M_col", 7, 2, "1/s2", "collective to pitch: dq'/ddelta_col"),
    a("N_v", 8, 1, "rad/(m.s)", "weathercock stability: dr'/dv"),
    a("N_r", 8, 8, "1/s", "bare-airframe yaw damping: dr'/dr"),
    b("N_col", 8, 2, "1/s2", "collective to yaw: dr'/ddelta_col"),
    b(
        "N_ped",
        8,
        3,
        "1/s2",
        "tail rotor pitch sensitivity: dr'/ddelta_ped",
    ),
    b(
        "N_thr",
        8,
        4,
        "rad/s2",
        "engine torque reaction: dr'/ddelta_thr",
    ),
    a(
        "A_a1",
        9,
        9,
        "1/s",
        "longitudinal flapping: da1'/da1 = -1/tau_e",
    ),
    b(
        "A_lon",
        9,
        0,
        "1/s",
        "longitudinal cyclic: da1'/ddelta_lon = A_lon/tau_e",
    ),
    a(
        "B_b1",
        10,
        10,
        "1/s",
        "lateral flapping: db1'/db1 = -1/tau_e",
    ),
    b(
        "B_lat",
        10,
        1,
        "1/s",
        "lateral cyclic: db1'/ddelta_lat = B_lat/tau_e",
    ),
];

/// Value of one named derivative.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Derivative {
    /// Name.
    pub name: String,
    /// Value (SI).
    pub value: f64,
    /// Unit.
    pub unit: String,
}

impl ReducedModel {
    /// The value of a derivative spec.
    pub fn value(&self, d: &DerivativeSpec) -> f64 {
        match d.state {
            Some(col) => self.a[(d.row, col)],
            None => self.b[(d.row, d.input)],
        }
    }

    /// All named derivatives, plus `N_r_gyro`, the yaw damping the heading-lock gyro's
    /// proportional path adds: N_r − N_ped K_p^g (what a regression on r sees in closed loop).
    pub fn derivatives(&self, gyro_kp: f64) -> Vec<Derivative> {
        let mut out: Vec<Derivative> = DERIVATIVES
            .iter()
            .map(|d| Derivative {
                name: d.name.to_owned(),
                value: self.value(d),
                unit: d.unit.to_owned(),
            })
            .collect();
        out.push(Derivative {
            name: "N_r_gyro".into(),
            value: self.a[(8, 8)] - self.b[(8, 3)] * gyro_kp,
            unit: "1/s".into(),
        });
        out
    }
}
