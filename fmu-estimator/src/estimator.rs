//! The online estimator of thesis 4.5.7 and appendix C: per communication step, the newest
//! sample enters the moving window; inputs without spread are dropped; each channel's stored
//! network is kept while its MSE on the new window stays under the validation threshold and
//! retrained otherwise (or when the set of inputs changed); after a training the channel's
//! derivatives are read off by the Delta or the Modified Delta Method. Between trainings, and
//! whenever a derivative's input is dropped, the last estimate is held. The thesis mode
//! retrains every such channel in the step it stops fitting; the others phase trainings over
//! steps ([`crate::schedule`]) so that a step's work stays bounded.

use crate::actuators::ServoFilters;
use crate::config::{Config, ConfigError, DropRule};
use crate::equation_error::{Colour, EquationError, Fit};
use crate::extract::{Method, delta_values, modified_delta_values};
use crate::prefilter::Prefilter;
use crate::rbf::{Network, SQRT_LN2, Scaling, Trainer, Training, TrainingReport};
use crate::schedule::{Job, Phase, Schedule};
use crate::sensor_noise::{N_SENSED, NoiseMonitor};
use crate::signals::{DERIVATIVES, N_CHANNELS, N_DERIVATIVES, N_INPUTS};
use crate::statistics::{Estimate, mean_std, robust_mean};
use crate::window::{SAMPLE_LEN, Window};

/// The thesis's MDM denominator floor (appendix C).
const THESIS_MIN_STEP: f64 = 1e-5;
/// Outlier passes (appendix C: two).
const OUTLIER_PASSES: usize = 2;
/// DM perturbation as a fraction of the input's spread in the window.
const DM_STEP: f64 = 1e-3;
/// Fewest samples a variable window shrinks to.
const MIN_SPAN: usize = 10;

/// One estimated derivative as published.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct DerivativeOutput {
    /// Estimate (SI).
    pub value: f64,
    /// Half-width of the 95% interval on the true derivative: [`Self::ci95_fit`] plus, with
    /// [`crate::Variant::eiv_allowance`], the errors-in-variables bias the flapping angles'
    /// noise puts into the estimate (on a derivative [`crate::Variant::noise_correction`]
    /// corrects, half the correction instead); infinite without a fit.
    pub ci95: f64,
    /// The fit's own half-width: the equation-error fit's coloured-residual standard error
    /// on the present window times Student's t at its effective degrees of freedom, plus
    /// the distance of `value` from that fit and the model-structure allowance
    /// ([`crate::equation_error`]); what `.ok` is judged on.
    #[serde(default)]
    pub ci95_fit: f64,
    /// Whether `value` can be trusted now: an estimate exists, the newest sample was
    /// usable, the derivative's input moved in the window (its spread at least
    /// [`EXCITED`] of a typical manoeuvre's) and [`Self::ci95_fit`] is at most
    /// [`OK_FRACTION`] of the value.
    pub ok: bool,
    /// Whether an estimate was ever made.
    pub estimated: bool,
}

/// The interval may be at most this fraction of the value for an estimate to be `.ok`.
pub const OK_FRACTION: f64 = 0.25;

/// How long (s) every other condition of `.ok` must have held without a break: an estimate
/// that qualifies for a moment (a window edge passing a manoeuvre) is not yet one to act on.
pub const OK_PERSISTENCE: f64 = 0.5;

/// A derivative explains less than this share of its channel in the window (its slope times
/// its regressor's RMS over the channel's RMS): the window cannot tell it from the other
/// terms' errors, and it is not `.ok` however narrow its interval.
pub const SIGNIFICANT: f64 = 0.05;

/// The largest variance inflation factor of a derivative's regressor for it to be `.ok`:
/// beyond it the window cannot separate that input's effect from the others' (Klein and
/// Morelli, *Aircraft System Identification*, 2006, sec. 5.4, where 10 marks severe
/// collinearity in noisy data; noise-free windows stay accurate up to about 100, and the
/// in-turn flights show no false `.ok` below it).
pub const MAX_INFLATION: f64 = 100.0;

/// The model-structure allowance of every interval, as a fraction of the value: a window's
/// local slope and the reduced model's linearization at trim (what the plant publishes)
/// differ by up to this much in noise-free flight, where the statistical part of the
/// interval is nearly nothing (rotor speed, servo and inflow dynamics the parametrized
/// model leaves out, the nonlinearity over a manoeuvre's range). Measured on the in-turn
/// flights of `evaluation::trust`: the 90th percentile of that difference in ideal air
/// is 2.5% over the judged derivatives at 0, 10 and 20 m/s.
pub const MODEL_ALLOWANCE: f64 = 0.03;

/// The derivatives [`crate::Variant::noise_correction`] corrects: the cyclic derivatives of
/// the flapping channels. Correcting the flapping terms A_a1 and B_b1 as well made their
/// intervals miss (B_b1 on 33-70% of its `.ok` steps, measured).
pub const NOISE_CORRECTED: [&str; 2] = ["A_lon", "B_lat"];
/// The inputs whose noise the correction counts: the flapping angles a1, b1.
const NOISY_FLAPPING: [usize; 2] = [crate::signals::A1, crate::signals::B1];
/// Share of a correction added to the interval: the correction is itself an estimate.
pub const CORRECTION_UNCERTAINTY: f64 = 0.5;

fn zero_derivatives() -> [f64; N_DERIVATIVES] {
    [0.0; N_DERIVATIVES]
}

fn unmeasured_widths() -> [f64; N_DERIVATIVES] {
    [f64::INFINITY; N_DERIVATIVES]
}

/// The spread over the window (standard deviation of the absolute values) below which an
/// input has not moved, per input: velocities 0.05 m/s, rates 0.01 rad/s, attitude 0.002
/// rad, flapping and cyclic 2.5e-4 rad, collective, pedal and throttle 1e-3 (a 3211 of the
/// identification flights moves each by about ten times this; hover in calm air with the
/// loop closed moves the cyclic by a tenth of it).
pub const EXCITED: [f64; N_INPUTS] = [
    0.05, 0.05, 0.05, 0.01, 0.01, 0.01, 0.002, 0.002, 2.5e-4, 2.5e-4, 2.5e-4, 2.5e-4, 1e-3, 1e-3,
    1e-3,
];

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// Which channels (in [`crate::signals::CHANNELS`] order) got a new network this step.
    pub trained: [bool; N_CHANNELS],
    /// The sample was refused (non-finite values): nothing changed but `.ok`.
    pub refused: bool,
}

impl StepReport {
    /// How many channels got a new network this step.
    pub fn retrained(&self) -> usize {
        self.trained.iter().filter(|&&t| t).count()
    }
}

/// One channel's network and whether it holds one.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct ChannelNet {
    net: Network,
    trained: bool,
    /// The network's error when trained (held-out error for online spread selection).
    fit_mse: f64,
    /// The network's prediction for the training row whose newest sample sits in each
    /// window slot, and whether it is computed: a kept network is only evaluated on the
    /// newest row each step.
    predictions: Vec<f64>,
    predicted: Vec<bool>,
}

/// The online estimator.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Estimator {
    config: Config,
    window: Window,
    servos: ServoFilters,
    prefilter: Option<Prefilter>,
    nets: Vec<ChannelNet>,
    outputs: [DerivativeOutput; N_DERIVATIVES],
    retrains: u64,
    /// Largest spread of each input over the windows seen.
    peak_spread: [f64; N_INPUTS],
    /// Samples used for training (the whole window unless the window is variable).
    span: usize,
    /// How long each derivative has met the conditions of `.ok` without a break (s).
    qualified_for: [f64; N_DERIVATIVES],
    /// Which channel trains next and how far its training has got (phased training).
    schedule: Schedule,
    /// Each channel's interval colour correction, held between refreshes.
    colour: [Colour; N_CHANNELS],
    /// The channel whose colour correction is measured next: one per step, in turn.
    colour_turn: usize,
    /// With [`crate::Variant::noise_correction`] or [`crate::Variant::eiv_allowance`]: each
    /// sensed input's noise, measured on its raw samples over the window.
    #[serde(default)]
    noise: Option<NoiseMonitor>,
    /// Each derivative's value as its network last gave it, and the noise correction held
    /// on it between qualifying steps (0 without [`crate::Variant::noise_correction`]).
    #[serde(default = "zero_derivatives")]
    network_value: [f64; N_DERIVATIVES],
    #[serde(default = "zero_derivatives")]
    correction: [f64; N_DERIVATIVES],
    /// The relative uncorrected interval (`.ci95` / |value|) of the window the held
    /// correction came from: the narrowest qualifying one since the network (∞: none yet).
    #[serde(default = "unmeasured_widths")]
    correction_width: [f64; N_DERIVATIVES],
    #[serde(skip, default = "Workspace::empty")]
    work: Workspace,
}

/// Buffers rebuilt from the window at each step (not part of the state).
#[derive(Debug, Clone)]
struct Workspace {
    /// The window length the buffers are sized for.
    window: usize,
    /// Training inputs, row-major, N_INPUTS per row (absolute or differences).
    x: Vec<f64>,
    /// Training targets, channel-major.
    y: Vec<f64>,
    rows: usize,
    active: Vec<usize>,
    /// Spread of every input in the current window.
    spread: [f64; N_INPUTS],
    scaling: Scaling,
    trainer: Trainer,
    values: Vec<f64>,
    /// Equation-error fits of the present window, per channel (the intervals).
    equation_error: EquationError,
    fits: [Option<Fit>; N_CHANNELS],
    /// Spread of each input's absolute values over the training span.
    excitation: [f64; N_INPUTS],
    /// The snapshot (its step) the trainer holds, if it holds one.
    loaded_snapshot: Option<u64>,
    /// Which channels got a new network this step.
    trained_now: [bool; N_CHANNELS],
    /// The noise gain of prefilter and difference, and the step it was computed for.
    noise_gain: Option<(f64, f64)>,
}

impl Workspace {
    fn new(window: usize) -> Self {
        Self {
            window,
            x: vec![0.0; window * N_INPUTS],
            y: vec![0.0; window * N_CHANNELS],
            rows: 0,
            active: Vec::with_capacity(N_INPUTS),
            spread: [0.0; N_INPUTS],
            scaling: Scaling::identity(N_INPUTS),
            trainer: Trainer::new(window, N_INPUTS),
            values: Vec::with_capacity(window),
            equation_error: EquationError::new(window),
            fits: [None; N_CHANNELS],
            excitation: [0.0; N_INPUTS],
            loaded_snapshot: None,
            trained_now: [false; N_CHANNELS],
            noise_gain: None,
        }
    }

    /// A placeholder after deserialization (`step` sizes it).
    fn empty() -> Self {
        Self::new(1)
    }
}

impl Estimator {
    /// An estimator with an empty window; fails on a setting out of range.
    pub fn new(config: Config) -> Result<Self, ConfigError> {
        config.check()?;
        // Each network gets its largest size up front, so that no training allocates.
        let network = || Network {
            inputs: Vec::with_capacity(N_INPUTS),
            scaling: Scaling {
                offset: Vec::with_capacity(N_INPUTS),
                factor: Vec::with_capacity(N_INPUTS),
            },
            b: 1.0,
            centres: Vec::with_capacity(config.window * N_INPUTS),
            weights: Vec::with_capacity(config.window),
            linear: Vec::with_capacity(N_INPUTS),
            bias: 0.0,
        };
        Ok(Self {
            window: Window::new(config.window),
            servos: if config.variant.gyro_model {
                ServoFilters::with_gyro(xcell::yaw_gyro::YawGyro::default())
            } else {
                ServoFilters::default()
            },
            prefilter: config.variant.prefilter_hz.map(Prefilter::new),
            nets: (0..N_CHANNELS)
                .map(|_| ChannelNet {
                    net: network(),
                    trained: false,
                    fit_mse: f64::INFINITY,
                    predictions: vec![0.0; config.window],
                    predicted: vec![false; config.window],
                })
                .collect(),
            outputs: [DerivativeOutput::default(); N_DERIVATIVES],
            retrains: 0,
            peak_spread: [0.0; N_INPUTS],
            span: config.window,
            qualified_for: [0.0; N_DERIVATIVES],
            schedule: Schedule::new(config.window),
            colour: [Colour::default(); N_CHANNELS],
            colour_turn: 0,
            noise: config
                .variant
                .measures_noise()
                .then(|| NoiseMonitor::new(config.window)),
            network_value: [0.0; N_DERIVATIVES],
            correction: [0.0; N_DERIVATIVES],
            correction_width: unmeasured_widths(),
            work: Workspace::new(config.window),
            config,
        })
    }

    /// Whether an estimator read back from a serialized state is one [`Estimator::new`] and
    /// [`Estimator::step`] can make: settings in range, every buffer sized for the window,
    /// every network consistent; what is wrong if not. Without this a corrupted length
    /// would reach an allocation or an index on the next step.
    pub fn check_restored(&self) -> Result<(), String> {
        let c = &self.config;
        c.check().map_err(|e| e.to_string())?;
        self.window.check()?;
        if self.window.capacity() != c.window {
            return Err(format!(
                "window of {} samples under the setting window = {}",
                self.window.capacity(),
                c.window
            ));
        }
        if self.nets.len() != N_CHANNELS {
            return Err(format!(
                "{} channel networks, not {N_CHANNELS}",
                self.nets.len()
            ));
        }
        for (channel, n) in self.nets.iter().enumerate() {
            if n.predictions.len() != c.window || n.predicted.len() != c.window {
                return Err(format!(
                    "channel {channel}: predictions not sized for the window"
                ));
            }
            n.net
                .check(N_INPUTS, c.window)
                .map_err(|e| format!("channel {channel}: {e}"))?;
        }
        if !self
            .qualified_for
            .iter()
            .all(|t| t.is_finite() && *t >= 0.0)
        {
            return Err("negative or non-finite qualification times".into());
        }
        if self.span == 0 || self.span > c.window {
            return Err(format!(
                "training span {} in a window of {}",
                self.span, c.window
            ));
        }
        self.schedule.check(c.window)?;
        match (&self.noise, c.variant.measures_noise()) {
            (Some(n), true) => n.check(c.window)?,
            (None, false) => {}
            _ => {
                return Err(
                    "sensor-noise state does not match the noise_correction and eiv_allowance settings".into(),
                );
            }
        }
        if !self
            .network_value
            .iter()
            .chain(&self.correction)
            .all(|v| v.is_finite())
        {
            return Err("non-finite network values or noise corrections".into());
        }
        if self.correction_width.iter().any(|w| w.is_nan() || *w < 0.0) {
            return Err("negative or NaN noise-correction widths".into());
        }
        match (&self.prefilter, c.variant.prefilter_hz) {
            (Some(p), Some(_)) => p.check()?,
            (None, None) => {}
            _ => return Err("prefilter state does not match the prefilter setting".into()),
        }
        Ok(())
    }

    /// The settings.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// Every derivative, in [`DERIVATIVES`] order.
    pub fn outputs(&self) -> &[DerivativeOutput; N_DERIVATIVES] {
        &self.outputs
    }

    /// Neurons of each channel's network (0 without one).
    pub fn net_size(&self, channel: usize) -> usize {
        let c = &self.nets[channel];
        if c.trained { c.net.size() } else { 0 }
    }

    /// The inputs (in [`crate::signals::INPUTS`] order) that carry information in the
    /// present window: appendix C's `signals` after it drops the constant ones.
    pub fn active_inputs(&self) -> &[usize] {
        &self.work.active
    }

    /// Channel `c`'s derivative with respect to each of its network's inputs, in the
    /// network's input order, by the configured method on the present window (NaN where
    /// the outlier passes leave nothing; empty without a network): appendix C's
    /// `par_est(:, cd)` for a step at which the channel's network is new.
    pub fn input_estimates(&mut self, c: usize) -> Vec<f64> {
        if c >= N_CHANNELS || !self.nets[c].trained {
            return Vec::new();
        }
        let inputs = self.nets[c].net.inputs.clone();
        inputs
            .into_iter()
            .map(|i| self.estimate_input(c, i).map_or(f64::NAN, |e| e.value))
            .collect()
    }

    /// Trainings so far (all channels).
    pub fn retrains(&self) -> u64 {
        self.retrains
    }

    /// Samples in the window.
    pub fn window_len(&self) -> usize {
        self.window.len()
    }

    /// Memory the estimator holds (bytes): window, networks and training buffers.
    pub fn memory_bytes(&self) -> usize {
        let nets: usize = self.nets.iter().map(|c| c.net.memory_bytes()).sum();
        let work =
            8 * (self.work.x.capacity() + self.work.y.capacity() + self.work.values.capacity());
        let snapshot = &self.schedule.snapshot;
        let snapshot = 8 * (snapshot.x.capacity() + snapshot.y.capacity());
        self.window.memory_bytes() + nets + work + snapshot + self.work.trainer.memory_bytes()
    }

    /// Takes one sample: `inputs` in [`crate::signals::INPUTS`] order (control deltas as
    /// commanded), `channels` in [`crate::signals::CHANNELS`] order, `h` the step to the
    /// next sample (s).
    pub fn step(
        &mut self,
        inputs: &[f64; N_INPUTS],
        channels: &[f64; N_CHANNELS],
        h: f64,
    ) -> StepReport {
        if self.work.window != self.config.window {
            // Restored from a serialized state: the buffers are derived, build them again.
            self.work = Workspace::new(self.config.window);
        }
        if inputs.iter().chain(channels).any(|v| !v.is_finite()) || !(h > 0.0 && h.is_finite()) {
            for o in &mut self.outputs {
                o.ok = false;
            }
            return StepReport {
                refused: true,
                ..StepReport::default()
            };
        }
        if let Some(n) = &mut self.noise {
            n.push(&inputs[..N_SENSED]);
        }
        let mut sample = [0.0; SAMPLE_LEN];
        sample[..N_INPUTS].copy_from_slice(inputs);
        sample[N_INPUTS..].copy_from_slice(channels);
        if self.config.variant.servo_model {
            self.servos.apply(&mut sample[..N_INPUTS], h);
        }
        if let Some(f) = &mut self.prefilter {
            f.apply(&mut sample, h);
        }
        let slot = self.window.next_slot();
        for ch in &mut self.nets {
            ch.predicted[slot] = false;
        }
        self.window.push(&sample);
        for o in &mut self.outputs {
            o.ok = o.estimated;
        }
        if !self.window.is_full() {
            return StepReport::default();
        }
        self.fill_training_data();
        self.choose_inputs();
        if self.config.variant.variable_window {
            if self.dynamics_changed() {
                self.span = (self.config.window / 3).max(MIN_SPAN);
                self.fill_training_data();
                self.choose_inputs();
            } else {
                self.span = (self.span + 1).min(self.config.window);
            }
        }
        let train = !self.work.active.is_empty() && !self.config.variant.equation_error_estimates;
        self.work.trained_now = [false; N_CHANNELS];
        match (train, self.config.variant.phased_training) {
            (false, _) => {}
            (true, false) => self.train_every_due_channel(),
            (true, true) => self.train_one_phase(),
        }
        self.fit_equation_error(h);
        self.judge(h);
        StepReport {
            trained: self.work.trained_now,
            refused: false,
        }
    }

    /// Appendix C: every channel whose network no longer fits retrains now, on the present
    /// window.
    fn train_every_due_channel(&mut self) {
        let mut loaded = false;
        for c in 0..N_CHANNELS {
            if !self.config.channels[c] || self.keeps_network(c) {
                continue;
            }
            if !loaded {
                let w = &mut self.work;
                if !w.trainer.load(
                    &w.x,
                    N_INPUTS,
                    w.rows,
                    &w.active,
                    &w.scaling,
                    self.config.variant.linear_tail,
                ) {
                    break;
                }
                w.loaded_snapshot = None;
                loaded = true;
            }
            self.train(c);
        }
    }

    /// Phased training ([`crate::schedule`]): one phase of one due channel's training this
    /// step.
    fn train_one_phase(&mut self) {
        self.schedule.step += 1;
        for c in 0..N_CHANNELS {
            let due = self.config.channels[c] && !self.keeps_network(c);
            self.schedule.mark(c, due);
        }
        let serves = self.schedule.snapshot_serves(&self.work.active);
        if let Some(job) = self.schedule.job {
            if serves {
                self.run_phase(job);
                return;
            }
            self.schedule.job = None;
        }
        let Some(c) = self.schedule.next_due() else {
            return;
        };
        // The snapshot must show what made the channel due.
        let fresh = self
            .schedule
            .snapshot
            .taken
            .zip(self.schedule.due_since[c])
            .is_some_and(|(taken, due)| taken >= due);
        if serves && fresh {
            self.run_phase(Job {
                channel: c,
                phase: Phase::Choose,
            });
            return;
        }
        // This step's phase: the snapshot and the candidates every training on it shares.
        let w = &self.work;
        self.schedule
            .take_snapshot(w.rows, &w.active, &w.scaling, &w.x, &w.y);
        if self.load_snapshot() {
            if self.config.variant.online_spread {
                let spreads = self.spreads();
                self.work.trainer.prepare_holdout(&spreads);
            } else {
                self.work.trainer.build(SQRT_LN2 / self.config.spread);
            }
        }
    }

    /// Loads the snapshot into the trainer unless it holds it already; false if the
    /// trainer cannot take it.
    fn load_snapshot(&mut self) -> bool {
        let snapshot = &self.schedule.snapshot;
        if snapshot.taken.is_some() && self.work.loaded_snapshot == snapshot.taken {
            return true;
        }
        let loaded = self.work.trainer.load(
            &snapshot.x,
            N_INPUTS,
            snapshot.rows,
            &snapshot.active,
            &snapshot.scaling,
            self.config.variant.linear_tail,
        );
        self.work.loaded_snapshot = if loaded { snapshot.taken } else { None };
        loaded
    }

    /// Runs `job`'s phase on the snapshot.
    fn run_phase(&mut self, job: Job) {
        let c = job.channel;
        self.schedule.job = None;
        if !self.load_snapshot() {
            return;
        }
        let training = self.training(c);
        let spreads = self.spreads();
        let (w, schedule) = (&mut self.work, &self.schedule);
        let (d, snapshot) = (schedule.targets(c), &schedule.snapshot);
        let net = &mut self.nets[c].net;
        let report = match job.phase {
            Phase::Choose if self.config.variant.online_spread => {
                if let Some(choice) = w.trainer.choose_holdout(d, &spreads, &training) {
                    self.schedule.job = Some(Job {
                        channel: c,
                        phase: Phase::Finish(choice),
                    });
                    return;
                }
                None
            }
            Phase::Choose => {
                let b = SQRT_LN2 / self.config.spread;
                w.trainer
                    .train(d, &snapshot.active, &snapshot.scaling, b, &training, net)
            }
            Phase::Finish(choice) => w.trainer.finish_holdout(
                d,
                &snapshot.active,
                &snapshot.scaling,
                choice,
                &training,
                net,
            ),
        };
        self.schedule.due_since[c] = None;
        self.adopt(c, report);
    }

    /// The equation-error fit of every identified channel on the present window, and the
    /// spread of each input's absolute values over it.
    fn fit_equation_error(&mut self, h: f64) {
        let n = self.span.min(self.window.len());
        let first = self.window.len() - n;
        // Sample by sample (each input's sums in the same order as input by input).
        let (mut s, mut ss) = ([0.0; N_INPUTS], [0.0; N_INPUTS]);
        for k in first..first + n {
            let sample = &self.window.sample(k)[..N_INPUTS];
            for ((s, ss), &v) in s.iter_mut().zip(&mut ss).zip(sample) {
                *s += v;
                *ss += v * v;
            }
        }
        for ((e, s), ss) in self.work.excitation.iter_mut().zip(s).zip(ss) {
            let mean = s / n as f64;
            *e = (ss / n as f64 - mean * mean).max(0.0).sqrt();
        }
        let intercept = !self.differenced();
        let w = &mut self.work;
        let factored =
            !w.active.is_empty() && w.equation_error.factor(&w.x, w.rows, &w.active, intercept);
        if let Some(monitor) = self.noise.as_ref().filter(|_| factored) {
            // The flapping angles' raw noise as it reaches the training rows (the other
            // inputs taken as exact: their correction was measured to cost more than it
            // gives, see the README). The chain's gain changes only with the step.
            let gain = match w.noise_gain {
                Some((step, gain)) if step == h => gain,
                _ => {
                    // Unfiltered: white noise, and twice its variance in differences.
                    let plain = if intercept { 1.0 } else { 2.0 };
                    let gain = self
                        .prefilter
                        .as_ref()
                        .and_then(|f| f.noise_gain(!intercept))
                        .unwrap_or(plain);
                    w.noise_gain = Some((h, gain));
                    gain
                }
            };
            let mut noise = [0.0; N_INPUTS];
            for i in NOISY_FLAPPING {
                noise[i] = monitor.variance(i) * gain;
            }
            w.equation_error.set_noise(&noise);
        }
        // One channel's colour correction measured this step, in turn over the identified
        // channels (every channel's at least every N_CHANNELS steps); the others hold
        // theirs unless their regressors changed.
        let refreshed = (0..N_CHANNELS)
            .map(|k| (self.colour_turn + k) % N_CHANNELS)
            .find(|&c| self.config.channels[c]);
        self.colour_turn = refreshed.map_or(0, |c| (c + 1) % N_CHANNELS);
        for c in 0..N_CHANNELS {
            w.fits[c] = if self.config.channels[c] && factored {
                // Intervals only for the inputs whose derivative this channel publishes.
                let mut judged = [false; N_INPUTS];
                for spec in DERIVATIVES.iter().filter(|d| d.channel == c) {
                    judged[spec.input] = true;
                }
                w.equation_error.fit(
                    &w.y[c * w.rows..(c + 1) * w.rows],
                    &judged,
                    &mut self.colour[c],
                    refreshed == Some(c),
                )
            } else {
                None
            };
        }
    }

    /// Every derivative's interval and `.ok` on the present window.
    fn judge(&mut self, h: f64) {
        let peer = self.config.variant.equation_error_estimates;
        let corrects = self.config.variant.noise_correction;
        let allows = self.config.variant.eiv_allowance;
        for (k, spec) in DERIVATIVES.iter().enumerate() {
            let fit = self.work.fits[spec.channel].as_ref();
            let slope = fit.and_then(|f| f.slope[spec.input]);
            let o = &mut self.outputs[k];
            let Some(slope) = slope.filter(|s| s.is_finite()) else {
                o.ci95 = f64::INFINITY;
                o.ci95_fit = f64::INFINITY;
                o.ok = false;
                self.qualified_for[k] = 0.0;
                continue;
            };
            let (se, q, share, inflation, noise_correction) = fit.map_or(
                (f64::INFINITY, f64::INFINITY, 0.0, f64::INFINITY, 0.0),
                |f| {
                    (
                        f.standard_error[spec.input],
                        f.quantile[spec.input],
                        f.contribution[spec.input],
                        f.inflation[spec.input],
                        f.noise_correction[spec.input],
                    )
                },
            );
            if peer {
                o.value = slope;
                o.estimated = true;
            }
            let corrected = corrects && !peer && NOISE_CORRECTED.contains(&spec.name);
            if corrected {
                // Judged as the network gave it; corrected below.
                o.value = self.network_value[k];
            }
            o.ci95 = q * se + (o.value - slope).abs() + MODEL_ALLOWANCE * o.value.abs();
            o.ci95_fit = o.ci95;
            let excited = self.work.excitation[spec.input] >= EXCITED[spec.input];
            let qualifies = o.ok
                && o.estimated
                && excited
                && share >= SIGNIFICANT
                && inflation <= MAX_INFLATION
                && o.value.is_finite()
                && o.ci95 <= OK_FRACTION * o.value.abs();
            self.qualified_for[k] = if qualifies {
                self.qualified_for[k] + h
            } else {
                0.0
            };
            o.ok = qualifies && self.qualified_for[k] >= OK_PERSISTENCE - 1e-9;
            if corrected {
                // A qualifying window's own correction is used on it; between them, the one
                // of the narrowest qualifying window since the network, not the last (the
                // one a manoeuvre was leaving, whose correction is the largest).
                let applied = if qualifies && noise_correction.is_finite() {
                    let width = o.ci95 / o.value.abs();
                    if width <= self.correction_width[k] {
                        self.correction[k] = noise_correction;
                        self.correction_width[k] = width;
                    }
                    noise_correction
                } else {
                    self.correction[k]
                };
                o.value = self.network_value[k] + applied;
                o.ci95 += CORRECTION_UNCERTAINTY * applied.abs();
            } else if allows && !peer {
                // The estimate as it is; its interval also holds the bias the flapping
                // angles' noise may have put into it (the fit's first-order bias, whole).
                if noise_correction.is_finite() {
                    o.ci95 += noise_correction.abs();
                } else {
                    o.ci95 = f64::INFINITY;
                }
            }
        }
    }

    /// Whether a trained network stopped predicting the newest third of the training rows
    /// (four times its error at training): the dynamics changed.
    fn dynamics_changed(&self) -> bool {
        let w = &self.work;
        let recent = (w.rows / 3).max(2);
        (0..N_CHANNELS).any(|c| {
            let ch = &self.nets[c];
            if !self.config.channels[c] || !ch.trained || ch.net.inputs != w.active {
                return false;
            }
            let mut sse = 0.0;
            for r in w.rows - recent..w.rows {
                let e = ch.net.eval(&w.x[r * N_INPUTS..(r + 1) * N_INPUTS]) - w.y[c * w.rows + r];
                sse += e * e;
            }
            sse / recent as f64 > 4.0 * ch.fit_mse.max(self.config.validation_mse)
        })
    }

    /// Copies the newest `span` samples into training rows: sample differences when
    /// [`Self::differenced`], absolute values otherwise.
    fn fill_training_data(&mut self) {
        let diff = self.differenced();
        let w = &mut self.work;
        let n = self.span.min(self.window.len());
        let first = self.window.len() - n;
        w.rows = if diff { n - 1 } else { n };
        for r in 0..w.rows {
            let (now, before) = if diff {
                (
                    self.window.sample(first + r + 1),
                    Some(self.window.sample(first + r)),
                )
            } else {
                (self.window.sample(first + r), None)
            };
            for i in 0..N_INPUTS {
                w.x[r * N_INPUTS + i] = now[i] - before.map_or(0.0, |b| b[i]);
            }
            for c in 0..N_CHANNELS {
                w.y[c * w.rows + r] = now[N_INPUTS + c] - before.map_or(0.0, |b| b[N_INPUTS + c]);
            }
        }
    }

    /// Whether the networks are trained on sample-to-sample differences (the MDM, and the DM
    /// with [`crate::Variant::dm_on_differences`]) rather than absolute values.
    fn differenced(&self) -> bool {
        self.config.method == Method::ModifiedDelta || self.config.variant.dm_on_differences
    }

    /// The inputs that carry information in this window, and their scaling.
    fn choose_inputs(&mut self) {
        let differenced = self.differenced();
        let w = &mut self.work;
        w.active.clear();
        w.scaling.offset.clear();
        w.scaling.factor.clear();
        let mut column = [0.0; crate::config::MAX_WINDOW];
        for i in 0..N_INPUTS {
            for (r, v) in column.iter_mut().take(w.rows).enumerate() {
                *v = w.x[r * N_INPUTS + i];
            }
            let (mean, std) = mean_std(&column[..w.rows]);
            w.spread[i] = std;
            self.peak_spread[i] = self.peak_spread[i].max(std);
            let keep = match self.config.variant.drop_rule {
                // Appendix C (written for sample differences) keeps a signal unless both
                // hold, its mean compared signed; for absolute values (the DM outside the
                // thesis mode) only the spread can say a signal is constant.
                DropRule::Thesis => {
                    if differenced {
                        !(std < 1e-6 && mean < 1e-7)
                    } else {
                        std >= 1e-6
                    }
                }
                DropRule::Sized => std > sized_floor(i, differenced),
            };
            if keep {
                w.active.push(i);
                if self.config.variant.scaling {
                    w.scaling.offset.push(mean);
                    w.scaling.factor.push(1.0 / std);
                } else {
                    w.scaling.offset.push(0.0);
                    w.scaling.factor.push(1.0);
                }
            }
        }
    }

    /// The window slot of training row `r`'s newest sample.
    fn row_slot(&self, r: usize) -> usize {
        let n = self.span.min(self.window.len());
        let first = self.window.len() - n;
        let newest = first + r + usize::from(self.differenced());
        self.window.slot(newest)
    }

    /// Whether channel `c`'s stored network still fits the new window (same inputs, MSE at
    /// most the validation threshold).
    fn keeps_network(&mut self, c: usize) -> bool {
        let ch = &self.nets[c];
        if !ch.trained || ch.net.inputs != self.work.active {
            return false;
        }
        let rows = self.work.rows;
        let mut sse = 0.0;
        for r in 0..rows {
            let slot = self.row_slot(r);
            let ch = &mut self.nets[c];
            let w = &self.work;
            if !ch.predicted[slot] {
                ch.predictions[slot] = ch.net.eval(&w.x[r * N_INPUTS..(r + 1) * N_INPUTS]);
                ch.predicted[slot] = true;
            }
            let e = ch.predictions[slot] - w.y[c * rows + r];
            sse += e * e;
        }
        let ch = &self.nets[c];
        let mse = sse / rows as f64;
        // With online spread and goal the network is kept while it predicts the new window
        // about as well as it predicted its held-out samples.
        let relative = if self.config.variant.online_spread {
            2.0 * ch.fit_mse
        } else {
            0.0
        };
        mse <= self.config.validation_mse.max(relative)
    }

    /// The training settings of channel `c`.
    fn training(&self, c: usize) -> Training {
        let goal = if crate::signals::CHANNELS[c] == "r_dot" {
            self.config.goal_r_dot
        } else {
            self.config.goal
        };
        Training {
            spread: self.config.spread,
            goal,
            max_neurons: self.config.max_neurons,
            linear_tail: self.config.variant.linear_tail,
            // The flapping equations are first order and linear in the states and controls
            // (thesis 2.4.1); in closed loop the quasi-steady flapping makes b1 and the
            // cyclic collinear, and free selection traded B_lat's effect onto b1 (B_lat fell
            // to 0). The body channels keep free selection: forced there, the noisy 20 m/s
            // flight's M_a1 fell from 90% to 40% within 40%.
            forced_tail: matches!(crate::signals::CHANNELS[c], "a1_dot" | "b1_dot"),
            collinearity: self.config.variant.collinearity,
        }
    }

    /// The spreads an online-spread training chooses among.
    fn spreads(&self) -> [f64; 4] {
        let s = self.config.spread;
        [s / 2.0, s, 2.0 * s, 4.0 * s]
    }

    /// Trains channel `c` on the loaded window and reads its derivatives off the new
    /// network.
    fn train(&mut self, c: usize) {
        let training = self.training(c);
        let spreads = self.spreads();
        let w = &mut self.work;
        let rows = w.rows;
        let d = &w.y[c * rows..(c + 1) * rows];
        let net = &mut self.nets[c].net;
        let report = if self.config.variant.online_spread {
            w.trainer
                .train_holdout(d, &w.active, &w.scaling, &spreads, &training, net)
        } else {
            let b = SQRT_LN2 / self.config.spread;
            w.trainer.train(d, &w.active, &w.scaling, b, &training, net)
        };
        self.adopt(c, report);
    }

    /// Records the outcome of channel `c`'s training and, when it gave a network, counts it
    /// and reads the channel's derivatives off it.
    fn adopt(&mut self, c: usize, report: Option<TrainingReport>) {
        let ch = &mut self.nets[c];
        ch.trained = report.is_some();
        ch.fit_mse = report.map_or(f64::INFINITY, |r| r.holdout_mse);
        ch.predicted.fill(false);
        if ch.trained {
            self.retrains += 1;
            self.work.trained_now[c] = true;
            self.extract(c);
        }
    }

    /// Reads channel `c`'s derivatives off its new network.
    fn extract(&mut self, c: usize) {
        for (k, spec) in DERIVATIVES.iter().enumerate() {
            if spec.channel != c {
                continue;
            }
            let net = &self.nets[c].net;
            let Some(position) = net.position(spec.input) else {
                continue;
            };
            // A network that does not vary with the input says nothing about it.
            if net.size() == 0 && net.linear[position] == 0.0 {
                continue;
            }
            if let Some(gate) = self.config.variant.excitation_gate
                && self.work.spread[spec.input] < gate * self.peak_spread[spec.input]
            {
                continue;
            }
            if let Some(Estimate { value, ci95, .. }) = self.estimate_input(c, spec.input) {
                self.outputs[k] = DerivativeOutput {
                    value,
                    ci95,
                    ci95_fit: ci95,
                    ok: true,
                    estimated: true,
                };
                self.network_value[k] = value;
                self.correction[k] = 0.0;
                self.correction_width[k] = f64::INFINITY;
            }
        }
    }

    /// The DM or MDM estimate of channel `c`'s derivative with respect to `input` on the
    /// present window, off the channel's network, outliers removed (None if nothing is left).
    fn estimate_input(&mut self, c: usize, input: usize) -> Option<Estimate> {
        let net = &self.nets[c].net;
        let w = &mut self.work;
        match self.config.method {
            Method::Delta => {
                let std = column_std(&w.x, w.rows, input);
                let h = (DM_STEP * std).max(1e-9);
                delta_values(net, &w.x, w.rows, input, h, &mut w.values);
            }
            Method::ModifiedDelta => {
                let min_step = match self.config.variant.relative_min_step {
                    None => THESIS_MIN_STEP,
                    Some(f) => f * column_max_abs(&w.x, w.rows, input),
                };
                modified_delta_values(
                    net,
                    &w.x,
                    w.rows,
                    input,
                    min_step,
                    self.config.variant.zero_corrected,
                    &mut w.values,
                );
            }
        }
        robust_mean(&mut w.values, OUTLIER_PASSES)
    }
}

/// Sample standard deviation of input column `i` of row-major training inputs.
fn column_std(x: &[f64], rows: usize, i: usize) -> f64 {
    let mean = (0..rows).map(|r| x[r * N_INPUTS + i]).sum::<f64>() / rows as f64;
    let var = (0..rows)
        .map(|r| (x[r * N_INPUTS + i] - mean).powi(2))
        .sum::<f64>()
        / (rows.max(2) - 1) as f64;
    var.sqrt()
}

/// Largest |x| of input column `i`.
fn column_max_abs(x: &[f64], rows: usize, i: usize) -> f64 {
    (0..rows)
        .map(|r| x[r * N_INPUTS + i].abs())
        .fold(0.0, f64::max)
}

/// The spread below which input `i` counts as constant: about a thousandth of the signal's
/// excursion in an identification flight (velocities 1 m/s, rates 0.1 rad/s, attitudes and
/// flapping 0.01 rad, controls 0.005 rad), and a tenth of that for sample differences.
fn sized_floor(i: usize, differenced: bool) -> f64 {
    let typical = match i {
        0..=2 => 1.0,
        3..=5 => 0.1,
        6..=9 => 0.01,
        _ => 0.005,
    };
    let per_sample = if differenced { 0.1 } else { 1.0 };
    1e-3 * typical * per_sample
}
