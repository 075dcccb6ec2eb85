//! Estimator settings: the numbers of thesis appendix C and the switches of the modes that go
//! past it, with their checks.

use crate::extract::Method;
use crate::signals::N_CHANNELS;

/// Which inputs count as carrying no information in a window.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum DropRule {
    /// Appendix C: standard deviation below 1e-6 and mean below 1e-7 (signed, as written).
    Thesis,
    /// Standard deviation below a floor sized to each signal ([`crate::signals`] units).
    Sized,
}

/// The algorithmic choices of a mode.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Variant {
    /// Standardize each input over the window before distances are taken.
    pub scaling: bool,
    /// Offer the (scaled) inputs themselves as OLS candidates.
    pub linear_tail: bool,
    /// Pass the commanded deltas through the nominal servo models.
    pub servo_model: bool,
    /// With the servo models, put the heading-lock gyro between pedal and tail servo.
    pub gyro_model: bool,
    /// Modified Delta Method: subtract the network's response to zero differences.
    pub zero_corrected: bool,
    /// Delta Method: train on sample-to-sample differences, as appendix C prepares the data
    /// for both methods (`input_set = diff(input_set')'` before either is applied), instead
    /// of absolute values (the DM as thesis 4.5.3 describes it); the central differences are
    /// then taken about each difference. The thesis mode only.
    #[serde(default)]
    pub dm_on_differences: bool,
    /// Which inputs are dropped.
    pub drop_rule: DropRule,
    /// Relative energy below which an orthogonalized OLS candidate counts as collinear with
    /// the chosen ones and is dropped ([`crate::ols`]).
    #[serde(default = "default_collinearity")]
    pub collinearity: f64,
    /// Smallest |Δx| used as an MDM denominator: absolute (thesis 1e-5) when `None`,
    /// otherwise this fraction of the largest |Δx| in the window.
    pub relative_min_step: Option<f64>,
    /// Update a derivative only while its input's spread in the window is at least this
    /// fraction of the largest spread seen so far (hold it otherwise); `None` updates at
    /// every training.
    pub excitation_gate: Option<f64>,
    /// Low-pass every input and channel alike before the window (cut-off, Hz).
    pub prefilter_hz: Option<f64>,
    /// Choose the spread (among ½, 1, 2 and 4 times `spread`) and the number of neurons by
    /// the error at held-out samples instead of a fixed spread and goal.
    pub online_spread: bool,
    /// Shorten the window to a third when the stored network stops predicting the newest
    /// samples (a change in the dynamics), and let it grow back one sample per step.
    pub variable_window: bool,
    /// Publish the equation-error least-squares slopes of the window instead of the
    /// networks' derivatives (the flight-test peer; no network is trained).
    pub equation_error_estimates: bool,
    /// Train at most one phase of one channel per step, on a snapshot of the window
    /// ([`crate::schedule`]), instead of every due channel at once (appendix C): bounds
    /// the work of a step for real time.
    pub phased_training: bool,
    /// Correct A_lon and B_lat for the errors-in-variables bias the flapping angles' sensor
    /// noise puts into them (measured online, [`crate::sensor_noise`]): in closed loop a1
    /// and b1 follow the cyclic, so the attenuation of A_a1 and B_b1 by that noise passes
    /// into the control derivatives, which then undershoot. The correction is the window
    /// fit's first-order one, taken while the estimate qualifies for `.ok` and, between,
    /// the narrowest qualifying window's held; the interval is widened by half of it. Off in
    /// every mode (a setting: as a default it lost Monte Carlo fault flights, README).
    #[serde(default)]
    pub noise_correction: bool,
    /// Widen every published interval by the errors-in-variables bias the flapping angles'
    /// sensor noise puts into the estimate (the window fit's first-order bias, whole; the
    /// noise measured online as for [`Self::noise_correction`]), without moving the
    /// estimates: intervals that left it out held the true A_lon on 84% of its `.ok` steps
    /// in noisy closed loop without excitation. `.ok` and the fit's own interval
    /// (`ci95_fit`, what nnrfc.fmu's gate moves estimates by) stay without it, so the
    /// closed loop flies as before. On in modes 1-5.
    #[serde(default)]
    pub eiv_allowance: bool,
}

/// Relative energy below which an OLS candidate is collinear in modes 1-6: a candidate whose
/// orthogonal remainder is under 1e-5 of its norm adds a direction the window barely
/// carries, and weights on it would be amplified by as much.
pub const COLLINEARITY: f64 = 1e-10;

fn default_collinearity() -> f64 {
    COLLINEARITY
}

impl Variant {
    /// Appendix C as the study ran it: the networks see the deflections the rotor gets (the
    /// study's recorded deltas drove its rotor: its A_lon and Z_col counts need them, and
    /// no fit of the commands reaches A_lon within 5% here), both methods train on sample
    /// differences, and newrb's selection has no collinearity floor.
    pub const THESIS: Self = Self {
        scaling: false,
        linear_tail: false,
        servo_model: true,
        gyro_model: false,
        zero_corrected: false,
        dm_on_differences: true,
        drop_rule: DropRule::Thesis,
        collinearity: 0.0,
        relative_min_step: None,
        excitation_gate: None,
        prefilter_hz: None,
        online_spread: false,
        variable_window: false,
        equation_error_estimates: false,
        phased_training: false,
        noise_correction: false,
        eiv_allowance: false,
    };

    /// Whether the sensed inputs' noise is measured (for the correction or the allowance).
    pub fn measures_noise(&self) -> bool {
        self.noise_correction || self.eiv_allowance
    }
}

/// The estimator's modes: the thesis algorithm, and the steps past it each adds to the one
/// before (judged by the same accuracy measure).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// Appendix C as the study ran it ([`Variant::THESIS`]).
    Thesis,
    /// Inputs standardized over the window; the DM on absolute values; a collinearity floor;
    /// signal-sized thresholds; zero-corrected MDM; estimates updated only while their input
    /// is excited (60% of the largest spread seen); trainings phased over steps; intervals
    /// widened by the flapping angles' errors-in-variables bias ([`Variant::eiv_allowance`]).
    Scaled,
    /// Scaled, with the inputs themselves as OLS candidates beside the Gaussians (a linear
    /// tail: the network then needs neurons only for what is not linear).
    Linear,
    /// Linear, with every signal low-passed alike at 4 Hz before the window.
    Filtered,
    /// Filtered, with the spread and the number of neurons chosen online by the error at
    /// held-out samples (the thesis's first recommendation), and networks kept while they
    /// predict the new window as well as their held-out samples.
    Adaptive,
    /// Adaptive, with a variable window (the thesis's third recommendation): a third of the
    /// window after a detected change in the dynamics, growing back one sample per step;
    /// every due channel trains in the step it falls due (not phased).
    Variable,
    /// The flight-test peer: equation-error least squares on the same window and the same
    /// prefiltered, servo-modelled regressors, with coloured-residual standard errors
    /// (no network).
    EquationError,
}

/// Every mode, in order.
pub const MODES: [Mode; 7] = [
    Mode::Thesis,
    Mode::Scaled,
    Mode::Linear,
    Mode::Filtered,
    Mode::Adaptive,
    Mode::Variable,
    Mode::EquationError,
];

/// Fraction of the largest spread seen below which an input's derivatives are held.
pub const EXCITATION_GATE: f64 = 0.6;
/// Cut-off of the prefilter (Hz).
pub const PREFILTER_HZ: f64 = 4.0;
/// Smallest MDM denominator as a fraction of the window's largest step.
pub const RELATIVE_MIN_STEP: f64 = 0.1;

impl Mode {
    /// The name used in parameters and tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Thesis => "thesis",
            Self::Scaled => "scaled",
            Self::Linear => "linear",
            Self::Filtered => "filtered",
            Self::Adaptive => "adaptive",
            Self::Variable => "variable",
            Self::EquationError => "equation_error",
        }
    }

    /// The mode of a name.
    pub fn from_name(name: &str) -> Option<Self> {
        MODES.into_iter().find(|m| m.name() == name)
    }

    /// The switches of the mode.
    pub fn variant(self) -> Variant {
        let scaled = Variant {
            scaling: true,
            servo_model: true,
            zero_corrected: true,
            dm_on_differences: false,
            drop_rule: DropRule::Sized,
            collinearity: COLLINEARITY,
            relative_min_step: Some(RELATIVE_MIN_STEP),
            excitation_gate: Some(EXCITATION_GATE),
            phased_training: true,
            eiv_allowance: true,
            ..Variant::THESIS
        };
        let linear = Variant {
            linear_tail: true,
            ..scaled
        };
        let filtered = Variant {
            prefilter_hz: Some(PREFILTER_HZ),
            ..linear
        };
        let adaptive = Variant {
            online_spread: true,
            ..filtered
        };
        match self {
            Self::Thesis => Variant::THESIS,
            Self::Scaled => scaled,
            Self::Linear => linear,
            Self::Filtered => filtered,
            Self::Adaptive => adaptive,
            // Not phased: its change detector compares the newest samples with networks
            // trained on the present window; a network trained on a snapshot up to 0.5 s
            // old reads as a change, the window collapses to a third and the inputs of a
            // manoeuvre drop out of it (measured: A_lon never estimated on the hover lon
            // flight at window 50 with the DM).
            Self::Variable => Variant {
                variable_window: true,
                phased_training: false,
                ..adaptive
            },
            Self::EquationError => Variant {
                equation_error_estimates: true,
                eiv_allowance: false,
                ..filtered
            },
        }
    }
}

/// Everything that configures an estimator.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    /// Window length (samples at the communication step).
    pub window: usize,
    /// DM or MDM.
    pub method: Method,
    /// newrb spread (input units; standard deviations in the modes that scale).
    pub spread: f64,
    /// Training MSE goal of every channel but r_dot (appendix C: 1e-7).
    pub goal: f64,
    /// Training MSE goal of r_dot (appendix C: 1e-5).
    pub goal_r_dot: f64,
    /// A stored network is kept while its MSE on the new window is at most this (1e-5).
    pub validation_mse: f64,
    /// Neuron limit (newrb: the number of samples).
    pub max_neurons: usize,
    /// Which channels are identified.
    pub channels: [bool; N_CHANNELS],
    /// The mode's switches.
    pub variant: Variant,
}

impl Config {
    /// The defaults with the switches of `mode`.
    pub fn for_mode(mode: Mode) -> Self {
        Self {
            variant: mode.variant(),
            ..Self::default()
        }
    }
}

impl Default for Config {
    fn default() -> Self {
        Self {
            window: 100,
            method: Method::ModifiedDelta,
            spread: 0.8326,
            goal: 1e-7,
            goal_r_dot: 1e-5,
            validation_mse: 1e-5,
            max_neurons: 150,
            channels: [true; N_CHANNELS],
            variant: Variant::THESIS,
        }
    }
}

/// A setting out of its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// A value outside its range.
    #[error("{name} = {value} is out of range: {range}")]
    OutOfRange {
        /// Setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, in words.
        range: &'static str,
    },
}

/// Longest window accepted (samples).
pub const MAX_WINDOW: usize = 500;
/// Shortest window accepted (samples).
pub const MIN_WINDOW: usize = 10;

impl Config {
    /// Checks every setting.
    pub fn check(&self) -> Result<(), ConfigError> {
        let bad = |name, value, range| Err(ConfigError::OutOfRange { name, value, range });
        if !(MIN_WINDOW..=MAX_WINDOW).contains(&self.window) {
            return bad("window", self.window as f64, "10 to 500 samples");
        }
        if !(self.spread > 0.0 && self.spread.is_finite()) {
            return bad("spread", self.spread, "positive and finite");
        }
        for (name, v) in [
            ("goal", self.goal),
            ("goal_r_dot", self.goal_r_dot),
            ("validation_mse", self.validation_mse),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return bad(name, v, "zero or positive, finite");
            }
        }
        if self.max_neurons == 0 || self.max_neurons > MAX_WINDOW {
            return bad("max_neurons", self.max_neurons as f64, "1 to 500");
        }
        if let Some(f) = self.variant.prefilter_hz
            && !(f > 0.0 && f.is_finite())
        {
            return bad("prefilter_hz", f, "positive and finite");
        }
        let c = self.variant.collinearity;
        if !(0.0..1.0).contains(&c) {
            return bad("collinearity", c, "0 or more, below 1");
        }
        if let Some(f) = self.variant.relative_min_step
            && !(f > 0.0 && f < 1.0)
        {
            return bad("relative_min_step", f, "between 0 and 1");
        }
        Ok(())
    }
}
