//! The plant's continuous state vector (the Model Exchange states, in this order), the
//! controls, faults and trim point it is driven by.

use serde::{Deserialize, Serialize};

/// Body velocity u (m/s).
pub const U: usize = 0;
/// Body velocity v (m/s).
pub const V: usize = 1;
/// Body velocity w (m/s).
pub const W: usize = 2;
/// Roll rate p (rad/s).
pub const P: usize = 3;
/// Pitch rate q (rad/s).
pub const Q: usize = 4;
/// Yaw rate r (rad/s).
pub const R: usize = 5;
/// Roll angle φ (rad).
pub const PHI: usize = 6;
/// Pitch angle θ (rad).
pub const THETA: usize = 7;
/// Heading ψ (rad).
pub const PSI: usize = 8;
/// North position x_E (m).
pub const XE: usize = 9;
/// East position y_E (m).
pub const YE: usize = 10;
/// Down position z_E (m).
pub const ZE: usize = 11;
/// Longitudinal flapping a1 (rad).
pub const A1: usize = 12;
/// Lateral flapping b1 (rad).
pub const B1: usize = 13;
/// Rotor speed Ω (rad/s).
pub const OMEGA: usize = 14;
/// Governor integrator x_gov (1).
pub const GOV: usize = 15;
/// Yaw gyro integrator x_g (rad).
pub const GYRO: usize = 16;
/// First of the three states of the longitudinal cyclic servo.
pub const SERVO_LON: usize = 17;
/// First of the three states of the lateral cyclic servo.
pub const SERVO_LAT: usize = 20;
/// First of the three states of the collective servo.
pub const SERVO_COL: usize = 23;
/// First of the three states of the tail rotor pitch servo.
pub const SERVO_TAIL: usize = 26;
/// Number of plant states.
pub const N_PLANT: usize = 29;

/// The plant state vector.
pub type PlantState = [f64; N_PLANT];

/// Names of the states as FMU variables (the ME state order).
pub const STATE_NAMES: [&str; N_PLANT] = [
    "truth.u",
    "truth.v",
    "truth.w",
    "truth.p",
    "truth.q",
    "truth.r",
    "truth.phi",
    "truth.theta",
    "truth.psi",
    "x_E",
    "y_E",
    "z_E",
    "truth.a1",
    "truth.b1",
    "Omega",
    "governor.integrator",
    "gyro.integrator",
    "servo.lon.x1",
    "servo.lon.x2",
    "servo.lon.z",
    "servo.lat.x1",
    "servo.lat.x2",
    "servo.lat.z",
    "servo.col.x1",
    "servo.col.x2",
    "servo.col.z",
    "servo.tail.x1",
    "servo.tail.x2",
    "servo.tail.z",
];

/// Nominal magnitudes of the states (for ME solvers' error control).
pub const STATE_NOMINALS: [f64; N_PLANT] = [
    10.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.1, 0.1, 1.0, 100.0, 100.0, 100.0, 0.01, 0.01, 167.0, 0.1, 0.1,
    0.1, 1.0, 0.01, 0.1, 1.0, 0.01, 0.1, 1.0, 0.01, 0.1, 1.0, 0.01,
];

/// The five control perturbations about trim (the FMU inputs `delta_*`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Controls {
    /// Longitudinal cyclic δ_lon (rad); positive tilts the disc back (nose up).
    pub lon: f64,
    /// Lateral cyclic δ_lat (rad); positive tilts the disc right (roll right).
    pub lat: f64,
    /// Collective δ_col (rad); positive raises thrust.
    pub col: f64,
    /// Pedal δ_ped (rad of tail rotor pitch); positive yaws the nose right.
    pub ped: f64,
    /// Throttle δ_thr (1), added to the governor's command.
    pub thr: f64,
}

impl Controls {
    /// The controls as an array [lon, lat, col, ped, thr].
    pub fn to_array(self) -> [f64; 5] {
        [self.lon, self.lat, self.col, self.ped, self.thr]
    }

    /// The controls from an array [lon, lat, col, ped, thr].
    pub fn from_array(a: [f64; 5]) -> Self {
        Self {
            lon: a[0],
            lat: a[1],
            col: a[2],
            ped: a[3],
            thr: a[4],
        }
    }
}

/// Fault multipliers (1 is healthy).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Faults {
    /// Effectiveness of δ_lon: scales the perturbation about trim.
    pub eff_lon: f64,
    /// Effectiveness of δ_lat.
    pub eff_lat: f64,
    /// Effectiveness of δ_col.
    pub eff_col: f64,
    /// Effectiveness of the tail rotor pitch perturbation (pedal and gyro together).
    pub eff_ped: f64,
    /// Hub torsional stiffness multiplier on K_β.
    pub hub_stiffness: f64,
    /// Engine power multiplier on P_eng^max.
    pub engine_power: f64,
}

impl Default for Faults {
    fn default() -> Self {
        Self {
            eff_lon: 1.0,
            eff_lat: 1.0,
            eff_col: 1.0,
            eff_ped: 1.0,
            hub_stiffness: 1.0,
            engine_power: 1.0,
        }
    }
}

/// Rotor-level actuator positions: blade angles (rad) and throttle (1).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Actuators {
    /// Longitudinal cyclic at the rotor (rad).
    pub lon: f64,
    /// Lateral cyclic at the rotor (rad).
    pub lat: f64,
    /// Main rotor collective pitch (rad).
    pub col: f64,
    /// Tail rotor blade pitch (rad).
    pub tail: f64,
    /// Engine throttle (1).
    pub throttle: f64,
}

impl Actuators {
    /// As an array [lon, lat, col, tail, throttle].
    pub fn to_array(self) -> [f64; 5] {
        [self.lon, self.lat, self.col, self.tail, self.throttle]
    }

    /// From an array [lon, lat, col, tail, throttle].
    pub fn from_array(a: [f64; 5]) -> Self {
        Self {
            lon: a[0],
            lat: a[1],
            col: a[2],
            tail: a[3],
            throttle: a[4],
        }
    }
}

/// Wind the airframe meets, in body axes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Wind {
    /// Wind velocity at the c.g. [u_wind, v_wind, w_wind] (m/s).
    pub body: [f64; 3],
    /// Turbulence pitch rate q_g = ẇ_g / V0 (rad/s): the tail meets w_wind − l_ht q_g.
    pub q_g: f64,
    /// Turbulence yaw rate r_g = v̇_g / V0 (rad/s): the tail meets v_wind − l_tr r_g.
    pub r_g: f64,
}
