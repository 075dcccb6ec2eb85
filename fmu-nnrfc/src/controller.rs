//! The NN-RFC (thesis fig. 5.2): the two axis inversions, the reference models with
//! hedging, the adaptive element and the choice of derivatives, stepped at the
//! communication rate.
//!
//! Outputs are a function of the present inputs and the controller's state (direct
//! feedthrough, as a discrete controller that samples and acts at the same instant);
//! [`Controller::step`] then moves the state over the step.

use serde::{Deserialize, Serialize};

use crate::adaptive::{AdaptiveElement, AdaptiveError, Learning, N_INPUTS};
use crate::apriori::{AprioriError, AprioriModel};
use crate::axis::{AxisCommand, AxisModel, AxisState, invert, state_gains};
use crate::config::{Config, ConfigError};
use crate::derivatives::{AttitudeDerivatives, FLAPPING_TERMS, N_DERIVATIVES};
use crate::gate::{Acceptance, Estimate, Gate, Verdict};
use crate::reference_model::ReferenceModel;

/// The sensed states the controller reads (absolute, as heli.fmu outputs them).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Measurements {
    /// Roll angle φ (rad).
    pub phi: f64,
    /// Pitch angle θ (rad).
    pub theta: f64,
    /// Roll rate p (rad/s).
    pub p: f64,
    /// Pitch rate q (rad/s).
    pub q: f64,
    /// Longitudinal flapping a1 (rad).
    pub a1: f64,
    /// Lateral flapping b1 (rad).
    pub b1: f64,
    /// Roll acceleration p' (rad/s²).
    pub p_dot: f64,
    /// Pitch acceleration q' (rad/s²).
    pub q_dot: f64,
}

/// The largest magnitude of each measurement a flying X-Cell can show, in
/// [`Measurements`] order: attitude within the Euler range (π, π/2), rates of 20 rad/s
/// (the aerobatic rolls of Gavrilets et al. reach about 4), flapping of 0.5 rad (the hub
/// stops near 0.3), angular accelerations of 500 rad/s². A measurement beyond them is a
/// sensor or importer fault, treated as missing.
pub const MEASUREMENT_LIMITS: [f64; 8] = [
    std::f64::consts::PI,
    std::f64::consts::FRAC_PI_2,
    20.0,
    20.0,
    0.5,
    0.5,
    500.0,
    500.0,
];

/// The largest attitude command (about trim) taken (rad); beyond it, the last valid one.
pub const COMMAND_LIMIT: f64 = std::f64::consts::FRAC_PI_2;
/// The largest excitation added to the cyclic (rad); beyond it, none.
pub const EXCITATION_LIMIT: f64 = 0.5;

impl Measurements {
    fn to_array(self) -> [f64; 8] {
        [
            self.phi, self.theta, self.p, self.q, self.a1, self.b1, self.p_dot, self.q_dot,
        ]
    }

    /// Whether every measurement is finite and within [`MEASUREMENT_LIMITS`].
    pub fn plausible(&self) -> bool {
        self.to_array()
            .iter()
            .zip(MEASUREMENT_LIMITS)
            .all(|(v, limit)| v.abs() <= limit)
    }
}

/// Attitude commands, as perturbations about the trim attitude like the control deltas
/// (zero holds the trim), and the excitation added to the cyclic.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Commands {
    /// Roll attitude reference φ_ref − trim.phi (rad).
    pub phi_ref: f64,
    /// Pitch attitude reference θ_ref − trim.theta (rad).
    pub theta_ref: f64,
    /// Excitation added to [δ_lon, δ_lat] after the law and its limit (rad): test inputs for
    /// the estimator and loop-break injection for frequency sweeps.
    pub excitation: [f64; 2],
}

/// Everything the law reads from the importer: the measurements and the commands. Also the
/// shape of a row of [`Controller::jacobian`], each field then holding the cyclic's
/// derivative with respect to that input.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// The sensed states.
    pub measured: Measurements,
    /// The attitude commands and the excitation.
    pub commands: Commands,
}

impl Inputs {
    /// A row of the Jacobian in its column order (φ, θ, p, q, a1, b1, p', q', φ_ref, θ_ref,
    /// excitation_lon, excitation_lat), by name.
    fn from_columns(r: &[f64; N_JACOBIAN_INPUTS]) -> Self {
        Self {
            measured: Measurements {
                phi: r[0],
                theta: r[1],
                p: r[2],
                q: r[3],
                a1: r[4],
                b1: r[5],
                p_dot: r[6],
                q_dot: r[7],
            },
            commands: Commands {
                phi_ref: r[8],
                theta_ref: r[9],
                excitation: [r[10], r[11]],
            },
        }
    }
}

/// What the controller gives, and why (index 0 roll, 1 pitch where paired).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Longitudinal cyclic perturbation (rad).
    pub delta_lon: f64,
    /// Lateral cyclic perturbation (rad).
    pub delta_lat: f64,
    /// Adaptive element's pseudo-control correction ν_ad (rad/s³).
    pub nu_ad: [f64; 2],
    /// Pseudo-control lost to the cyclic limit (rad/s³).
    pub hedge: [f64; 2],
    /// Whether each cyclic is at its limit.
    pub saturated: [bool; 2],
    /// Reference model attitude, absolute (rad).
    pub reference: [f64; 2],
    /// Attitude tracking error reference − measured (rad).
    pub error: [f64; 2],
}

impl Outputs {
    /// Whether every value is finite.
    pub fn finite(&self) -> bool {
        [self.delta_lon, self.delta_lat]
            .iter()
            .chain(&self.nu_ad)
            .chain(&self.hedge)
            .chain(&self.reference)
            .chain(&self.error)
            .all(|v| v.is_finite())
    }
}

/// Why a controller cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ControllerError {
    /// A setting is out of range.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// No a priori model at the trim speed.
    #[error(transparent)]
    Apriori(#[from] AprioriError),
    /// The error dynamics are not stable.
    #[error(transparent)]
    Adaptive(#[from] AdaptiveError),
    /// The a priori derivatives cannot be inverted.
    #[error("the a priori derivatives {0:?} cannot be inverted")]
    NotInvertible(AttitudeDerivatives),
}

/// Inputs the Jacobian is taken with respect to (see [`Controller::jacobian`]).
pub const N_JACOBIAN_INPUTS: usize = 12;

/// One evaluation of the law at given inputs.
#[derive(Debug, Clone, Copy)]
struct Evaluation {
    outputs: Outputs,
    axes: [AxisCommand; 2],
    commands: [f64; 2],
    network_inputs: [f64; N_INPUTS],
}

/// The controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    config: Config,
    apriori: AprioriModel,
    gates: [Gate; N_DERIVATIVES],
    reference: [ReferenceModel; 2],
    network: AdaptiveElement,
    hedge: [f64; 2],
    last_commands: Commands,
    /// What the importer reads while the measurements are not finite: the law at the last
    /// valid inputs and the state after them.
    last_outputs: Outputs,
    /// The cyclic [δ_lon, δ_lat] applied over the last step (a network input).
    applied: [f64; 2],
    held_steps: u64,
    /// The network's output through the low-pass of `adaptive_bandwidth` (when it is set):
    /// the correction the law applies (rad/s³).
    nu_ad_filtered: [f64; 2],
}

impl Controller {
    /// Whether a controller read back from a serialized state is one [`Controller::new`]
    /// and [`Controller::step`] can make: settings in range, the network whole and finite.
    pub fn check_restored(&self) -> Result<(), String> {
        self.config.check().map_err(|e| e.to_string())?;
        self.network.check()
    }

    /// A controller trimmed for `config.trim_speed`, at rest on the trim attitude.
    pub fn new(config: Config) -> Result<Self, ControllerError> {
        config.check()?;
        let apriori = AprioriModel::nominal(config.trim_speed)?;
        if !apriori.derivatives.invertible() {
            return Err(ControllerError::NotInvertible(apriori.derivatives));
        }
        let d = apriori.derivatives;
        let network = AdaptiveElement::new(
            &config.roll.dynamics(d.l_b1),
            &config.pitch.dynamics(d.m_a1),
            &Learning {
                rate: [config.roll.learning_rate, config.pitch.learning_rate],
                e_modification: config.e_modification,
                bound: config.weight_bound,
                rate_error_weight: [
                    config.roll.rate_error_weight,
                    config.pitch.rate_error_weight,
                ],
            },
        )?;
        let reference = [
            ReferenceModel::new(&config.reference),
            ReferenceModel::new(&config.reference),
        ];
        let trim = apriori.trim;
        Ok(Self {
            gates: d.to_array().map(Gate::new),
            reference,
            network,
            hedge: [0.0; 2],
            last_commands: Commands::default(),
            last_outputs: Outputs {
                reference: [trim.phi, trim.theta],
                ..Outputs::default()
            },
            applied: [0.0; 2],
            held_steps: 0,
            nu_ad_filtered: [0.0; 2],
            apriori,
            config,
        })
    }

    /// The settings.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The a priori model (trim and derivatives of the nominal helicopter).
    pub fn apriori(&self) -> &AprioriModel {
        &self.apriori
    }

    /// The derivatives the inversion uses now.
    pub fn model(&self) -> AttitudeDerivatives {
        AttitudeDerivatives::from_array(self.gates.each_ref().map(Gate::value))
    }

    /// Whether each derivative's latest estimate moved the value in use: taken (`.ok` and
    /// plausible) or, not `.ok`, its interval ruling that value out (in
    /// [`crate::derivatives::NAMES`] order).
    pub fn accepted(&self) -> [bool; N_DERIVATIVES] {
        self.gates
            .each_ref()
            .map(|g| matches!(g.verdict(), Verdict::Accepted | Verdict::Bounded))
    }

    /// The network's own output at the present measurements, before any low-pass
    /// ([roll, pitch], rad/s³; zero without adaptation): what the learning law drives.
    pub fn network_output(&self, m: &Measurements) -> [f64; 2] {
        if !self.config.adaptation || !m.plausible() {
            return [0.0; 2];
        }
        let t = self.apriori.trim;
        let x = [
            m.phi - t.phi,
            m.theta - t.theta,
            m.p,
            m.q,
            m.a1 - t.a1,
            m.b1 - t.b1,
            self.applied[1],
            self.applied[0],
        ];
        self.network.output(&x)
    }

    /// Norm of the adaptive element's weights, roll and pitch (rad/s³).
    pub fn weight_norms(&self) -> [f64; 2] {
        self.network.weight_norms()
    }

    /// Steps with non-finite measurements so far (outputs held).
    pub fn held_steps(&self) -> u64 {
        self.held_steps
    }

    fn axis_models(&self) -> [AxisModel; 2] {
        let d = self.model();
        [
            AxisModel {
                spring: d.l_b1,
                flap: d.b_b1,
                control: d.b_lat,
            },
            AxisModel {
                spring: d.m_a1,
                flap: d.a_a1,
                control: d.a_lon,
            },
        ]
    }

    fn axis_gains(&self, models: &[AxisModel; 2]) -> [[f64; 3]; 2] {
        [
            self.config.roll.dynamics(models[0].spring).gains(),
            self.config.pitch.dynamics(models[1].spring).gains(),
        ]
    }

    /// Whether every command is finite and within [`COMMAND_LIMIT`] and
    /// [`EXCITATION_LIMIT`] (else the step replaces it).
    pub fn commands_valid(&self, c: &Commands) -> bool {
        self.valid_commands(c) == *c
    }

    /// The commands with a non-finite or implausible one replaced: an attitude command by
    /// the last valid one, an excitation by none.
    fn valid_commands(&self, c: &Commands) -> Commands {
        let valid = |x: f64, limit: f64| x.abs() <= limit;
        Commands {
            excitation: c
                .excitation
                .map(|x| if valid(x, EXCITATION_LIMIT) { x } else { 0.0 }),
            phi_ref: if valid(c.phi_ref, COMMAND_LIMIT) {
                c.phi_ref
            } else {
                self.last_commands.phi_ref
            },
            theta_ref: if valid(c.theta_ref, COMMAND_LIMIT) {
                c.theta_ref
            } else {
                self.last_commands.theta_ref
            },
        }
    }

    fn evaluate(&self, m: &Measurements, c: &Commands) -> Evaluation {
        let t = self.apriori.trim;
        let x = [
            m.phi - t.phi,
            m.theta - t.theta,
            m.p,
            m.q,
            m.a1 - t.a1,
            m.b1 - t.b1,
            self.applied[1],
            self.applied[0],
        ];
        let measured = self.config.measured_acceleration;
        let states = [
            AxisState {
                attitude: x[0],
                rate: x[2],
                flapping: x[5],
                acceleration: measured.then_some(m.p_dot),
            },
            AxisState {
                attitude: x[1],
                rate: x[3],
                flapping: x[4],
                acceleration: measured.then_some(m.q_dot),
            },
        ];
        let commands = [c.phi_ref, c.theta_ref];
        let nu_ad = if !self.config.adaptation {
            [0.0; 2]
        } else if self.config.adaptive_bandwidth > 0.0 {
            self.nu_ad_filtered
        } else {
            self.network.output(&x)
        };
        let models = self.axis_models();
        let gains = self.axis_gains(&models);
        let limit = self.config.cyclic_limit;
        let mut out = Outputs {
            nu_ad,
            ..Outputs::default()
        };
        let mut axes = [AxisCommand::default(); 2];
        for i in 0..2 {
            let r = &self.reference[i];
            let jerk = r.jerk(commands[i], self.hedge[i]);
            let a = invert(
                &gains[i],
                &models[i],
                &r.state(),
                jerk,
                &states[i],
                nu_ad[i],
            );
            let delta = a.delta.clamp(-limit, limit);
            out.hedge[i] = models[i].effectiveness() * (a.delta - delta);
            out.saturated[i] = delta != a.delta;
            out.reference[i] = r.state().y + [t.phi, t.theta][i];
            out.error[i] = a.error[0];
            axes[i] = a;
            if i == 0 {
                out.delta_lat = delta + c.excitation[1];
            } else {
                out.delta_lon = delta + c.excitation[0];
            }
        }
        Evaluation {
            outputs: out,
            axes,
            commands,
            network_inputs: x,
        }
    }

    /// The outputs for the present inputs (no state change). Non-finite or implausible
    /// measurements give the last outputs; such a command is replaced by the last valid
    /// one. The outputs are always finite.
    pub fn outputs(&self, m: &Measurements, c: &Commands) -> Outputs {
        if !m.plausible() {
            return self.last_outputs;
        }
        let out = self.evaluate(m, &self.valid_commands(c)).outputs;
        if out.finite() { out } else { self.last_outputs }
    }

    /// Applies the law at the present inputs and moves the state `h` seconds on; returns the
    /// outputs applied over the step. Non-finite measurements freeze the state and give the
    /// outputs last read ([`Controller::outputs`] at the last valid inputs). `estimates` are the estimator's outputs in
    /// [`crate::derivatives::NAMES`] order (`None`: no estimator connected).
    pub fn step(
        &mut self,
        m: &Measurements,
        c: &Commands,
        estimates: &[Option<Estimate>; N_DERIVATIVES],
        h: f64,
    ) -> Outputs {
        if !m.plausible() {
            self.held_steps += 1;
            return self.last_outputs;
        }
        let c = self.valid_commands(c);
        let ev = self.evaluate(m, &c);
        if !ev.outputs.finite() {
            // Plausible inputs cannot get here; hold rather than let a NaN into the state.
            self.held_steps += 1;
            return self.last_outputs;
        }
        for i in 0..2 {
            self.reference[i].advance(ev.commands[i], ev.outputs.hedge[i], h);
        }
        if self.config.adaptation {
            let errors = ev.axes.map(|a| a.error);
            self.network.update(&ev.network_inputs, &errors, h);
            let w = self.config.adaptive_bandwidth;
            if w > 0.0 {
                // The exact discretization of ν_f' = w (ν − ν_f) over the held step.
                let a = 1.0 - (-w * h).exp();
                let target = self.network.output(&ev.network_inputs);
                for (f, t) in self.nu_ad_filtered.iter_mut().zip(target) {
                    *f += a * (t - *f);
                }
            }
        }
        let cfg = &self.config;
        for (k, (g, e)) in self.gates.iter_mut().zip(estimates).enumerate() {
            let e = if cfg.use_estimates { *e } else { None };
            let rule = if FLAPPING_TERMS.contains(&k) {
                Acceptance {
                    significance: cfg.rotor_significance,
                    ..Acceptance::within((1.0 / cfg.rotor_ratio, cfg.rotor_ratio))
                }
            } else {
                Acceptance {
                    range: (cfg.estimate_floor, cfg.estimate_ratio),
                    interval_shift: cfg.interval_shift,
                    bound_shift: cfg.bound_shift,
                    bound_width: cfg.bound_width,
                    significance: 0.0,
                }
            };
            g.update(e, &rule, cfg.estimate_tau, cfg.gain_rise_rate, h);
        }
        self.hedge = ev.outputs.hedge;
        self.last_commands = c;
        self.applied = [ev.outputs.delta_lon, ev.outputs.delta_lat];
        self.last_outputs = self.evaluate(m, &c).outputs;
        ev.outputs
    }

    /// d[δ_lon, δ_lat]/d(each input) at the present inputs, one row per cyclic, each field
    /// the derivative with respect to that input (a cyclic law at its limit does not move:
    /// only the excitation does).
    pub fn jacobian(&self, m: &Measurements, c: &Commands) -> [Inputs; 2] {
        self.jacobian_columns(m, c)
            .map(|row| Inputs::from_columns(&row))
    }

    /// [`Self::jacobian`] in the column order of [`Inputs::from_columns`].
    fn jacobian_columns(&self, m: &Measurements, c: &Commands) -> [[f64; N_JACOBIAN_INPUTS]; 2] {
        let mut j = [[0.0; N_JACOBIAN_INPUTS]; 2];
        j[0][10] = 1.0;
        j[1][11] = 1.0;
        if !m.to_array().iter().all(|v| v.is_finite()) {
            return j;
        }
        let ev = self.evaluate(m, &self.valid_commands(c));
        let models = self.axis_models();
        let gains = self.axis_gains(&models);
        // Filtered, the correction is a state: it does not move with the present inputs.
        let dnn = if self.config.adaptation && self.config.adaptive_bandwidth <= 0.0 {
            self.network.jacobian(&ev.network_inputs)
        } else {
            [[0.0; N_INPUTS]; 2]
        };
        let k_ref = self.config.reference.gains()[0];
        // Inputs of each axis in the Jacobian's column order: attitude, rate, flapping,
        // acceleration, command.
        let columns = [[0, 2, 5, 6, 8], [1, 3, 4, 7, 9]];
        let measured = self.config.measured_acceleration;
        for axis in 0..2 {
            let row = 1 - axis; // outputs: δ_lon (pitch) first, δ_lat (roll) second
            if ev.outputs.saturated[axis] {
                continue;
            }
            let g = state_gains(&gains[axis], &models[axis], measured);
            let eff = models[axis].effectiveness();
            let cols = columns[axis];
            for k in 0..4 {
                j[row][cols[k]] += g[k];
            }
            j[row][cols[4]] += k_ref / eff;
            // The network's last two inputs are the previous step's cyclic, not inputs.
            for k in 0..6 {
                j[row][k] -= dnn[axis][k] / eff;
            }
        }
        j
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flapping_terms_are_held_to_the_tighter_rotor_ratio() {
        let config = Config {
            use_estimates: true,
            estimate_tau: 0.0,
            ..Config::default()
        };
        let mut c = Controller::new(config).expect("controller");
        let apriori = c.model().to_array();
        // B_lat halved (a lateral effectiveness fault) is taken; B_b1 off by 40% is not,
        // A_a1 off by 20% is.
        let mut values = apriori;
        values[5] *= 0.5;
        values[3] *= 0.6;
        values[2] *= 0.8;
        let estimates = values.map(|value| {
            Some(Estimate {
                value,
                ok: true,
                ci95: 0.0,
            })
        });
        let trim = c.apriori().trim;
        let m = Measurements {
            phi: trim.phi,
            theta: trim.theta,
            p: 0.0,
            q: 0.0,
            a1: trim.a1,
            b1: trim.b1,
            p_dot: 0.0,
            q_dot: 0.0,
        };
        c.step(&m, &Commands::default(), &estimates, 0.02);
        let used = c.model().to_array();
        assert_eq!(used[5], values[5]);
        assert_eq!(used[3], apriori[3]);
        assert_eq!(used[2], values[2]);
        assert_eq!(
            c.accepted(),
            [true, true, true, false, true, true],
            "{used:?}"
        );
    }
}
