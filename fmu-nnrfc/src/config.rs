//! The controller's settings, their defaults (and why), and their checks.

use fmi2_export::field;
use fmi2_export::fields::Field;
use serde::{Deserialize, Serialize};

/// A third-order characteristic polynomial (s + a)(s² + 2ζωs + ω²): the error dynamics the
/// inversion imposes on one axis, or the reference model's response to a command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesiredDynamics {
    /// The real pole a (rad/s).
    pub pole: f64,
    /// Damping ratio ζ of the complex pair (1).
    pub zeta: f64,
    /// Natural frequency ω of the complex pair (rad/s).
    pub omega: f64,
}

/// The error dynamics of one axis: a slow real pole and a complex pair placed relative to
/// the axis's own flapping mode (ω = ratio · √spring), so the loop keeps its shape when the
/// spring changes (a hub-stiffness loss, another flight condition).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisDesign {
    /// The real pole a (rad/s).
    pub pole: f64,
    /// Damping ratio ζ of the complex pair (1).
    pub zeta: f64,
    /// ω of the complex pair as a fraction of √L_b1 (roll) or √M_a1 (pitch) (1).
    pub omega_ratio: f64,
    /// Weight ε of the rate and acceleration errors in the learning law's training signal
    /// (1): Q = diag(k0², (ε k1)², (ε k2)²).
    pub rate_error_weight: f64,
    /// Learning rate Γ of this axis's adaptive output: a constant inversion error is learnt
    /// at Γ/2 (1/s).
    pub learning_rate: f64,
}

impl AxisDesign {
    /// The error dynamics for a flapping spring `spring` (1/s²).
    pub fn dynamics(&self, spring: f64) -> DesiredDynamics {
        DesiredDynamics {
            pole: self.pole,
            zeta: self.zeta,
            omega: self.omega_ratio * spring.abs().sqrt(),
        }
    }
}

impl DesiredDynamics {
    /// The coefficients [k0, k1, k2] of s³ + k2 s² + k1 s + k0.
    pub fn gains(&self) -> [f64; 3] {
        let (a, z, w) = (self.pole, self.zeta, self.omega);
        [a * w * w, w * w + 2.0 * z * w * a, a + 2.0 * z * w]
    }
}

/// All settings of the controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Config {
    /// Forward speed of the flight condition the a priori model is trimmed at (m/s).
    pub trim_speed: f64,
    /// Use the estimator's derivatives when they are valid (else a priori only).
    pub use_estimates: bool,
    /// Run the neural-network adaptive element (else plain dynamic inversion).
    pub adaptation: bool,
    /// Track the measured angular accelerations p', q' (else the model's L_b1 b1, M_a1 a1).
    pub measured_acceleration: bool,
    /// Roll error dynamics.
    pub roll: AxisDesign,
    /// Pitch error dynamics.
    pub pitch: AxisDesign,
    /// The command filter both attitude references pass through.
    pub reference: DesiredDynamics,
    /// Cyclic authority the controller uses, each way (rad).
    pub cyclic_limit: f64,
    /// e-modification gain κ (1).
    pub e_modification: f64,
    /// Largest norm of each output's weight vector (projection bound, rad/s³).
    pub weight_bound: f64,
    /// Time constant with which the model moves to a newly accepted estimate (s).
    pub estimate_tau: f64,
    /// An estimate is accepted only up to this factor above its a priori value, same sign (1):
    /// an estimate above a priori lowers the loop gain. 3 takes a doubled control power (a
    /// plant gain of 2, which the loop then flies at its nominal gain) with room for the
    /// estimate's error, and refuses a fourfold A_lon, which made the pitch loop ring for 4 s
    /// after a doublet (1.3° RMS); at 2 the doubled B_lat sat at the bound, was refused, and
    /// the roll loop limit-cycled at 8° RMS.
    pub estimate_ratio: f64,
    /// ... and down to this fraction of it (1): the inversion divides by these values, so an
    /// estimate below a priori raises the loop gain; 0.45 takes the largest effectiveness
    /// loss flown here (half) with room for the estimate's error, and refuses a value that
    /// would raise the gain beyond the gain margins (the roll loop's 8.5 dB, the pitch
    /// loop's 6.6 dB).
    pub estimate_floor: f64,
    /// The flapping terms A_a1, B_b1 (−1/τ_e, rotor properties no fault here changes) are
    /// accepted only within this tighter factor of a priori (1).
    pub rotor_ratio: f64,
    /// ... and only when the estimate lies more than this many of its `.ci95_fit`
    /// half-widths from the a priori value (1: its 95% interval excludes a priori),
    /// otherwise the a priori value is used (0: any estimate within the ratio). A test of
    /// the a priori value as the hypothesis: from a state trained in turbulence without
    /// excitation an A_a1 of -6.86 +- 1.61 (truth -8.35, inside the ratio) was taken and
    /// kept, and a doubled longitudinal control power then cycled the pitch loop (1.34 deg
    /// RMS); at 1 every trained state holds k 0.5-2.5 at both actuators, the Monte Carlo's
    /// fault goals are met as often (lateral 439, longitudinal 448 of 450 over nine seeds,
    /// 441 and 448 at 0), and the pitch error before the fault is below plain DI's in 1298
    /// of 1350 pairs (1330 at 0; median ratio 0.824 against 0.820).
    pub rotor_significance: f64,
    /// The fastest the loop gain may rise through a derivative in use falling (a
    /// logarithmic rate, 1/s: ln 2 lets it double in no less than a second; 0: no limit).
    pub gain_rise_rate: f64,
    /// Bandwidth of the first-order low-pass between the network and the pseudo-control
    /// (rad/s; 0: none): what the adaptive element may change in the loop above it is
    /// rolled off, as the filter of L1 adaptive designs does. Without it the update law,
    /// which learns from the measured accelerations, acts as a high-frequency feedback near
    /// the rotor-fuselage mode (about 20 rad/s) and the broken-loop sweep of the roll loop
    /// gave 4.6 dB of gain margin. 30 rad/s: at 35 a gain of 2 at the lateral actuator from
    /// states trained in turbulence without excitation grew a 24 rad/s oscillation of the
    /// network's output into a roll limit cycle at 10 and 20 m/s, while estimates were taken
    /// as they came (the cause was an undershooting B_lat kept in use: with
    /// `interval_shift` 0.5 the 35 rad/s filter holds those gains too). Lower costs phase at
    /// the crossover (at 10 rad/s the roll phase margin was 35 deg).
    pub adaptive_bandwidth: f64,
    /// An accepted estimate of a derivative the inversion divides by (L_b1, M_a1, A_lon,
    /// B_lat) is moved by this many of its `.ci95_fit` half-widths toward the larger magnitude,
    /// where the loop gain falls (1; 0: the estimate itself). 0.5, about one standard
    /// error: from states trained in turbulence without excitation, an estimate `.ok` for 2 s
    /// at 0.75 of the truth (its interval not holding it) and kept made the roll loop lose a
    /// 100 ms delay at 0 (and at 0.25); at 0.5 and 1 every trained state holds 120 ms, and 1
    /// costs the fault recovery (Monte Carlo: 2 of 50 lateral flights past half of plain
    /// DI's error, none at 0.5).
    pub interval_shift: f64,
    /// An estimate of L_b1, M_a1, A_lon or B_lat that is not `.ok` (its interval wider than
    /// a quarter of the value, say) keeps the value in use within the estimate ± this many
    /// `.ci95_fit` half-widths: a value in use outside moves to the nearer edge, if that edge
    /// is within the acceptance range (0, off: an estimate that is not `.ok` is ignored; 1:
    /// its 95% interval). Off because it costs margins: flown at 1 it met the lateral and
    /// longitudinal fault goals in all 450 Monte Carlo flights of nine seeds each (441 and
    /// 448 off; both with `rotor_significance` 0), the halved B_lat no longer waiting
    /// 20-30 s for `.ok`, but in noisy closed loop without excitation the estimate
    /// undershoots B_lat (errors in variables, which the fit interval leaves out) and the
    /// value in use follows it down: a 100 ms lateral delay was lost from four of the twelve
    /// states trained in turbulence (README, nnrfc.fmu, "Derivatives").
    pub bound_shift: f64,
    /// ... only if its `.ci95_fit` half-width is at most this fraction of its value (1):
    /// 0.5, twice the quarter `.ok` allows. Without it, in the loop that a 100 ms actuator
    /// delay makes oscillate (no excitation), estimates of B_lat of 17 ± 16 and 8 ± 19
    /// bounded it down to the acceptance floor and the roll loop cycled at 4.6 deg RMS.
    pub bound_width: f64,
}

impl Default for Config {
    /// Defaults designed on the plant's linearization at 0, 10 and 20 m/s with the cyclic
    /// servo and 30 ms of delay (README, nnrfc.fmu, desired error dynamics): roll a = 3 rad/s,
    /// ζ = 0.4, ω = 0.8 √L_b1; pitch a = 3, ζ = 0.4, ω = √M_a1; reference a = 6, ζ = 0.9,
    /// ω = 4 rad/s; learning rates roll 4, pitch 3.5 (pitch ε 0.55) and a 30 rad/s low-pass
    /// on the adaptive output, sized with the broken-loop sweep through cosim and margins by
    /// simulation (`robustness-eval`): pitch Γ 4.5 left 43° of phase margin after the
    /// longitudinal effectiveness fault and 6.3 dB of gain margin at hover; 3.0 missed the
    /// hub-stiffness fault goal (0.51).
    fn default() -> Self {
        Self {
            trim_speed: 0.0,
            use_estimates: true,
            adaptation: true,
            measured_acceleration: true,
            roll: AxisDesign {
                pole: 3.0,
                zeta: 0.4,
                omega_ratio: 0.8,
                rate_error_weight: crate::adaptive::RATE_ERROR_WEIGHT[0],
                learning_rate: 4.0,
            },
            pitch: AxisDesign {
                pole: 3.0,
                zeta: 0.4,
                omega_ratio: 1.0,
                rate_error_weight: crate::adaptive::RATE_ERROR_WEIGHT[1],
                learning_rate: 3.5,
            },
            reference: DesiredDynamics {
                pole: 6.0,
                zeta: 0.9,
                omega: 4.0,
            },
            cyclic_limit: 0.1,
            e_modification: 0.1,
            weight_bound: 500.0,
            estimate_tau: 0.5,
            estimate_ratio: 3.0,
            estimate_floor: 0.45,
            rotor_ratio: 1.3,
            rotor_significance: 1.0,
            adaptive_bandwidth: 30.0,
            gain_rise_rate: 0.0,
            interval_shift: 0.5,
            bound_shift: 0.0,
            bound_width: 0.5,
        }
    }
}

/// A setting out of its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// The value lies outside [min, max] or is not finite.
    #[error("{name} = {value} is outside [{min}, {max}]")]
    OutOfRange {
        /// The setting.
        name: String,
        /// Its value.
        value: f64,
        /// Smallest allowed.
        min: f64,
        /// Largest allowed.
        max: f64,
    },
}

/// Every setting, in the order that gives their value references (append new ones at the
/// end): name, bounds, unit, description and the field, read and written through one
/// accessor. [`Config::check`] and the FMU's parameters both come from it.
pub const SETTINGS: &[Field<Config>] = &[
    field!(
        Config,
        "trim_speed",
        trim_speed,
        0.0..=25.0,
        "m/s",
        "forward speed of the flight condition the a priori model is trimmed at"
    ),
    field!(
        Config,
        "use_estimates",
        use_estimates,
        "use the estimator's derivatives while valid (false: a priori only)"
    ),
    field!(
        Config,
        "adaptation",
        adaptation,
        "run the neural-network adaptive element (false: plain dynamic inversion)"
    ),
    field!(
        Config,
        "roll.pole",
        roll.pole,
        0.01..=200.0,
        "rad/s",
        "roll error dynamics: real pole"
    ),
    field!(
        Config,
        "roll.zeta",
        roll.zeta,
        0.01..=5.0,
        "1",
        "roll error dynamics: damping of the complex pair"
    ),
    field!(
        Config,
        "roll.omega_ratio",
        roll.omega_ratio,
        0.01..=200.0,
        "1",
        "roll error dynamics: frequency of the complex pair over sqrt(L_b1)"
    ),
    field!(
        Config,
        "pitch.pole",
        pitch.pole,
        0.01..=200.0,
        "rad/s",
        "pitch error dynamics: real pole"
    ),
    field!(
        Config,
        "pitch.zeta",
        pitch.zeta,
        0.01..=5.0,
        "1",
        "pitch error dynamics: damping of the complex pair"
    ),
    field!(
        Config,
        "pitch.omega_ratio",
        pitch.omega_ratio,
        0.01..=200.0,
        "1",
        "pitch error dynamics: frequency of the complex pair over sqrt(M_a1)"
    ),
    field!(
        Config,
        "reference.pole",
        reference.pole,
        0.01..=200.0,
        "rad/s",
        "attitude command filter: real pole"
    ),
    field!(
        Config,
        "reference.zeta",
        reference.zeta,
        0.01..=5.0,
        "1",
        "attitude command filter: damping of the complex pair"
    ),
    field!(
        Config,
        "reference.omega",
        reference.omega,
        0.01..=200.0,
        "rad/s",
        "attitude command filter: frequency of the complex pair"
    ),
    field!(
        Config,
        "cyclic_limit",
        cyclic_limit,
        1e-3..=0.3,
        "rad",
        "cyclic authority the controller uses, each way (hedged beyond)"
    ),
    field!(
        Config,
        "e_modification",
        e_modification,
        0.0..=1e3,
        "1",
        "e-modification gain of the weight update"
    ),
    field!(
        Config,
        "weight_bound",
        weight_bound,
        0.0..=1e9,
        "rad/s3",
        "projection bound on each output's weight norm"
    ),
    field!(
        Config,
        "estimate_tau",
        estimate_tau,
        0.0..=100.0,
        "s",
        "time constant with which the model moves to an accepted estimate"
    ),
    field!(
        Config,
        "estimate_ratio",
        estimate_ratio,
        1.0..=100.0,
        "1",
        "an estimate is accepted only up to this factor above its a priori value, same sign (the inversion divides by it: a high estimate lowers the loop gain)"
    ),
    field!(
        Config,
        "measured_acceleration",
        measured_acceleration,
        "track the sensed p_dot, q_dot (false: the model's L_b1 b1, M_a1 a1, as the thesis's model)"
    ),
    field!(
        Config,
        "rotor_ratio",
        rotor_ratio,
        1.0..=100.0,
        "1",
        "the flapping terms A_a1, B_b1 (rotor properties) are accepted only within this factor of a priori"
    ),
    field!(
        Config,
        "roll.rate_error_weight",
        roll.rate_error_weight,
        0.0..=10.0,
        "1",
        "roll: weight of the rate and acceleration errors in the adaptive element's training signal (Q = diag(k0^2, (w k1)^2, (w k2)^2))"
    ),
    field!(
        Config,
        "pitch.rate_error_weight",
        pitch.rate_error_weight,
        0.0..=10.0,
        "1",
        "pitch: weight of the rate and acceleration errors in the adaptive element's training signal"
    ),
    field!(
        Config,
        "roll.learning_rate",
        roll.learning_rate,
        0.0..=1e6,
        "1",
        "roll adaptive output's learning rate: a constant inversion error is learnt at half this rate (1/s)"
    ),
    field!(
        Config,
        "pitch.learning_rate",
        pitch.learning_rate,
        0.0..=1e6,
        "1",
        "pitch adaptive output's learning rate: a constant inversion error is learnt at half this rate (1/s)"
    ),
    field!(
        Config,
        "adaptive_bandwidth",
        adaptive_bandwidth,
        0.0..=1000.0,
        "rad/s",
        "bandwidth of the first-order low-pass between the adaptive element and the pseudo-control (0: none)"
    ),
    field!(
        Config,
        "gain_rise_rate",
        gain_rise_rate,
        0.0..=1000.0,
        "1/s",
        "the fastest the loop gain may rise through a derivative in use falling in magnitude (logarithmic rate: ln 2 = doubling in one second; 0: no limit)"
    ),
    field!(
        Config,
        "estimate_floor",
        estimate_floor,
        0.01..=1.0,
        "1",
        "an estimate is accepted only down to this fraction of its a priori value (the inversion divides by it: a low estimate raises the loop gain)"
    ),
    field!(
        Config,
        "interval_shift",
        interval_shift,
        0.0..=10.0,
        "1",
        "an accepted estimate of L_b1, M_a1, A_lon or B_lat is moved by this many of its ci95_fit half-widths (the estimator's fit interval, before the errors-in-variables allowance of its .ci95) toward the larger magnitude, the side where the loop gain falls (0.5: about one standard error; 1: the end of its 95% interval; 0: the estimate itself)"
    ),
    field!(
        Config,
        "bound_shift",
        bound_shift,
        0.0..=10.0,
        "1",
        "an estimate of L_b1, M_a1, A_lon or B_lat that is not .ok, of the a priori sign, with a ci95_fit reported (> 0) and at most bound_width of its value, keeps the value in use within the estimate plus or minus this many ci95_fit half-widths: a value in use outside moves to the nearer edge if that edge is within the acceptance range (estimate_floor to estimate_ratio of a priori) (0, the default: estimates that are not .ok are ignored; 1: its 95% interval; off because the fit interval leaves out the errors-in-variables bias and from states trained in turbulence the 100 ms delay margin was lost, README)"
    ),
    field!(
        Config,
        "bound_width",
        bound_width,
        0.0..=10.0,
        "1",
        "an estimate that is not .ok bounds the value in use (bound_shift) only if its ci95_fit half-width is at most this fraction of its value (0.5: twice the quarter estimator.fmu's .ok allows)"
    ),
    field!(
        Config,
        "rotor_significance",
        rotor_significance,
        0.0..=10.0,
        "1",
        "a .ok estimate of A_a1 or B_b1 within rotor_ratio is used only if it lies more than this many of its ci95_fit half-widths from the a priori value, else the a priori value is used (1, the default: its 95% interval must exclude a priori; 0: any estimate within rotor_ratio)"
    ),
];

impl Config {
    /// Checks every setting against [`SETTINGS`]; the first out of range (or not finite) is
    /// the error.
    pub fn check(&self) -> Result<(), ConfigError> {
        for s in SETTINGS {
            if let Some((value, min, max)) = s.out_of_range(self) {
                return Err(ConfigError::OutOfRange {
                    name: s.name.to_string(),
                    value,
                    min,
                    max,
                });
            }
        }
        Ok(())
    }
}
