//! The estimator's accuracy evaluation: identification flights of the plant
//! library (one 3211 multistep per control, thesis 4.6 and appendix C), fed sample by sample
//! to the estimator library in every setting, and each derivative scored on the flight that
//! excites it against the plant's own reference derivatives (`ref.*`).
//!
//! A flight is simulated once and replayed to every setting, so all settings see the same
//! data; everything is deterministic (fixed seeds, no threads inside a run), so the table is
//! reproducible bit for bit.

use fmu_estimator::signals::{DERIVATIVES, N_CHANNELS, N_DERIVATIVES, N_INPUTS};
use fmu_estimator::{Config, DerivativeOutput, Estimator, Method, Mode};
use xcell::plant::{Plant, PlantConfig};
use xcell::sensors::NoiseScales;
use xcell::yaw_gyro::YawGyro;
use xcell::{Controls, Faults, Params};

use crate::EvalError;

/// Communication step (s): 50 Hz, as the thesis records.
pub const STEP: f64 = 0.02;
/// Flight length (steps).
pub const STEPS: usize = 500;
/// The 3211 starts here (s) ...
pub const START: f64 = 0.5;
/// ... with this unit time (s).
pub const UNIT_TIME: f64 = 0.5;
/// Turbulence W20 of the noisy case (m/s).
pub const NOISY_W20: f64 = 7.6;
/// Sensor noise of the noisy case (fraction of a typical excursion).
pub const NOISY_SENSOR_NOISE: f64 = 0.05;
/// Base seed of turbulence and noise; flight `f` at condition `c` uses BASE_SEED + 10 c + f.
pub const BASE_SEED: u64 = 2011;
/// Derivatives whose reference is smaller than this (SI) are not scored at that condition
/// (M_col at hover is 0: relative errors mean nothing there).
pub const NEGLIGIBLE_REFERENCE: f64 = 1e-3;

/// Flight conditions (trim speed, m/s).
pub const SPEEDS: [f64; 3] = [0.0, 10.0, 20.0];
/// Window lengths of the thesis.
pub const WINDOWS: [usize; 3] = [50, 100, 150];
/// Methods.
pub const METHODS: [Method; 2] = [Method::Delta, Method::ModifiedDelta];

/// Ideal (calm, no noise) or noisy (light turbulence, 5% sensor noise), thesis 4.6.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Case {
    /// Calm air, no sensor noise.
    Ideal,
    /// W20 = 7.6 m/s turbulence and 5% sensor noise.
    Noisy,
}

impl Case {
    /// Name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ideal => "ideal",
            Self::Noisy => "noisy",
        }
    }
}

/// One identification flight: a 3211 on one control.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flight {
    /// Name in tables.
    pub name: &'static str,
    /// Control index (lon, lat, col, ped, thr).
    pub control: usize,
    /// 3211 amplitude (rad; throttle 1).
    pub amplitude: f64,
    /// Whether the heading-lock gyro is on.
    pub gyro: bool,
    /// The derivatives this flight excites (appendix C's channel choice per control).
    pub derivatives: &'static [&'static str],
}

/// The flights: one per control, and the pedal flight again with the gyro off (to show why
/// the yaw damping cannot be identified with it on).
pub const FLIGHTS: [Flight; 6] = [
    Flight {
        name: "lon",
        control: 0,
        amplitude: 0.004,
        gyro: true,
        derivatives: &["X_u", "X_theta", "X_a1", "M_a1", "A_a1", "A_lon"],
    },
    Flight {
        name: "lat",
        control: 1,
        amplitude: 0.004,
        gyro: true,
        derivatives: &["Y_v", "Y_phi", "Y_b1", "L_v", "L_b1", "B_b1", "B_lat"],
    },
    Flight {
        name: "col",
        control: 2,
        amplitude: 0.02,
        gyro: true,
        derivatives: &["Z_w", "Z_col", "M_col"],
    },
    Flight {
        name: "ped",
        control: 3,
        amplitude: 0.05,
        gyro: true,
        derivatives: &["N_r", "N_ped"],
    },
    Flight {
        name: "thr",
        control: 4,
        amplitude: 0.05,
        gyro: true,
        derivatives: &["N_thr"],
    },
    Flight {
        name: "ped_gyro_off",
        control: 3,
        amplitude: 0.05,
        gyro: false,
        derivatives: &["N_r", "N_ped"],
    },
];

/// The 3211 multistep: +A for 3 units, −A for 2, +A for 1, −A for 1 (thesis figure 4.2).
pub fn multistep_3211(t: f64, start: f64, unit: f64, amplitude: f64) -> f64 {
    let x = (t - start) / unit;
    if !(0.0..7.0).contains(&x) {
        0.0
    } else if x < 3.0 {
        amplitude
    } else if x < 5.0 {
        -amplitude
    } else if x < 6.0 {
        amplitude
    } else {
        -amplitude
    }
}

/// A simulated flight: what the estimator is fed, and the references.
#[derive(Debug, Clone)]
pub struct FlightData {
    /// Per step: network inputs (sensed states, commanded deltas) and channels (sensed).
    pub samples: Vec<([f64; N_INPUTS], [f64; N_CHANNELS])>,
    /// The plant's reference derivative for each of [`DERIVATIVES`].
    pub references: [f64; N_DERIVATIVES],
    /// The plant's N_r with the gyro's proportional path (diagnostics).
    pub n_r_gyro: f64,
    /// Seed used.
    pub seed: u64,
}

/// How an identification flight is flown: when its 3211 starts, its unit, how long the
/// flight is, and the air of the noisy case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightPlan {
    /// Start of the 3211 (s).
    pub start: f64,
    /// Unit time of the 3211 (s; the multistep lasts 7 units).
    pub unit: f64,
    /// Flight length (steps of [`STEP`]).
    pub steps: usize,
    /// Turbulence and sensor noise of the noisy case.
    pub noisy: Air,
    /// Whether the sensor noise reaches the sensed states the networks take as inputs
    /// (true) or only the sensed accelerations they identify (false: a hypothesis of the
    /// reproduction, the states then noise-free).
    pub noisy_states: bool,
    /// Whether the sensor noise reaches the flapping angles and their rates (true) or only
    /// the variables thesis 4.1.4 lists as recorded by the flight-test instrumentation
    /// (false: attitude, rates, accelerations and velocities; a1, b1, a1', b1' taken from
    /// the simulation noise-free, a hypothesis of the reproduction).
    pub noisy_flapping: bool,
    /// Steps each sensor-noise draw is held for (1: a fresh draw every step; 5: held 0.1 s,
    /// as a Simulink Band-Limited White Noise block's default sample time would hold it, a
    /// hypothesis of the reproduction).
    pub noise_hold: usize,
    /// The additive part of the sensor noise as a multiple of the plant's (1; 0: the noise
    /// multiplicative only, a hypothesis of the reproduction: the thesis gives "a mixture of
    /// additive and multiplicative noise" without the shares).
    pub additive_noise: f64,
}

impl FlightPlan {
    /// The accuracy evaluation's flights: from 0.5 s with a 0.5 s unit, 10 s; noisy: W20
    /// 7.6 m/s (MIL-F-8785C light turbulence at low altitude) and 5% sensor noise.
    pub const EVALUATION: Self = Self {
        start: START,
        unit: UNIT_TIME,
        steps: STEPS,
        noisy: Air {
            turbulence_w20: NOISY_W20,
            sensor_noise: NOISY_SENSOR_NOISE,
        },
        noisy_states: true,
        noisy_flapping: true,
        noise_hold: 1,
        additive_noise: 1.0,
    };

    /// The air of `case`: calm and noise-free, or this plan's noisy air.
    pub fn air(&self, case: Case) -> Air {
        match case {
            Case::Ideal => Air::CALM,
            Case::Noisy => self.noisy,
        }
    }

    /// How this plan senses a flight in `case`.
    fn sensing(&self, case: Case) -> Sensing {
        Sensing {
            air: self.air(case),
            noisy_states: self.noisy_states,
            noisy_flapping: self.noisy_flapping,
            noise_hold: self.noise_hold,
            additive_noise: self.additive_noise,
        }
    }
}

/// Flies `flight` at `speed` in `case` with the plant library.
pub fn simulate(
    speed_index: usize,
    case: Case,
    flight_index: usize,
) -> Result<FlightData, EvalError> {
    simulate_planned(speed_index, case, flight_index, FlightPlan::EVALUATION)
}

/// Flies `flight` at `speed` in `case` as `plan` says.
pub fn simulate_planned(
    speed_index: usize,
    case: Case,
    flight_index: usize,
    plan: FlightPlan,
) -> Result<FlightData, EvalError> {
    let flight = FLIGHTS[flight_index];
    let seed = BASE_SEED + 10 * speed_index as u64 + flight_index as u64;
    let controls = |t: f64| {
        let mut c = [0.0; 5];
        c[flight.control] = multistep_3211(t, plan.start, plan.unit, flight.amplitude);
        c
    };
    fly_plant(
        SPEEDS[speed_index],
        plan.sensing(case),
        seed,
        flight.gyro,
        plan.steps,
        controls,
    )
}

/// Flies `steps` steps at `speed` (m/s) in `case` with the control perturbations
/// `controls(t)` (lon, lat, col, ped, thr), the heading-lock gyro on.
pub fn simulate_schedule(
    speed: f64,
    case: Case,
    seed: u64,
    steps: usize,
    controls: impl Fn(f64) -> [f64; 5],
) -> Result<FlightData, EvalError> {
    fly_plant(
        speed,
        FlightPlan::EVALUATION.sensing(case),
        seed,
        true,
        steps,
        controls,
    )
}

/// Turbulence W20 (m/s) and sensor noise of a flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    /// Turbulence W20 (m/s).
    pub turbulence_w20: f64,
    /// Sensor noise (fraction of a typical excursion).
    pub sensor_noise: f64,
}

impl Air {
    /// Calm air, no sensor noise.
    pub const CALM: Self = Self {
        turbulence_w20: 0.0,
        sensor_noise: 0.0,
    };
}

/// How a flight's signals are sensed: its air, and where and how the sensor noise enters.
#[derive(Debug, Clone, Copy)]
struct Sensing {
    air: Air,
    /// The networks' state inputs with the noise (else noise-free).
    noisy_states: bool,
    /// The flapping angles and rates with the noise (else noise-free).
    noisy_flapping: bool,
    /// Steps each noise draw is held for (at least 1).
    noise_hold: usize,
    /// The noise's additive part as a multiple of the plant's.
    additive_noise: f64,
}

/// Flies the plant at `speed` (m/s) for `steps` steps with `controls(t)`, sensed as
/// `sensing` says.
fn fly_plant(
    speed: f64,
    sensing: Sensing,
    seed: u64,
    gyro_on: bool,
    steps: usize,
    controls: impl Fn(f64) -> [f64; 5],
) -> Result<FlightData, EvalError> {
    let Sensing {
        air,
        noisy_states,
        noisy_flapping,
        noise_hold,
        additive_noise,
    } = sensing;
    let config = PlantConfig {
        trim_speed: speed,
        turbulence_w20: air.turbulence_w20,
        sensor_noise: air.sensor_noise,
        seed,
        noise_scales: NoiseScales::default().scaled(additive_noise),
        ..PlantConfig::default()
    };
    let gyro = YawGyro {
        on: gyro_on,
        ..YawGyro::default()
    };
    let mut plant = Plant::new(Params::default(), gyro, config, Faults::default())
        .map_err(|e| EvalError::Model(e.to_string()))?;
    let refs = plant.reference_derivatives().to_vec();
    let find = |name: &str| {
        refs.iter()
            .find(|d| d.name == name)
            .map(|d| d.value)
            .ok_or_else(|| EvalError::Model(format!("the plant has no reference {name}")))
    };
    let mut references = [0.0; N_DERIVATIVES];
    for (r, d) in references.iter_mut().zip(DERIVATIVES.iter()) {
        *r = find(d.name)?;
    }
    let mut samples = Vec::with_capacity(steps);
    let mut held = [0.0; xcell::sensors::N_SENSED];
    for k in 0..steps {
        let t = k as f64 * STEP;
        let c = controls(t);
        let outputs = plant.outputs();
        // A draw step senses as the plant does; between draws the held noise stands in.
        let between: [f64; xcell::sensors::N_SENSED];
        let s = if k % noise_hold.max(1) == 0 {
            held = std::array::from_fn(|i| outputs.sensed[i] - outputs.truth[i]);
            &outputs.sensed
        } else {
            between = std::array::from_fn(|i| outputs.truth[i] + held[i]);
            &between
        };
        let q = if noisy_states { s } else { &outputs.truth };
        let f = if noisy_flapping { q } else { &outputs.truth };
        let g = if noisy_flapping { s } else { &outputs.truth };
        // Sensed order: u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot.
        let inputs = [
            q[0], q[1], q[2], q[6], q[7], q[8], q[3], q[4], f[9], f[10], c[0], c[1], c[2], c[3],
            c[4],
        ];
        let channels = [s[11], s[12], s[13], s[14], s[15], s[16], g[17], g[18]];
        samples.push((inputs, channels));
        plant.controls = Controls::from_array(c);
        plant
            .step(STEP)
            .map_err(|e| EvalError::Model(format!("t = {t} s: {e}")))?;
    }
    Ok(FlightData {
        samples,
        references,
        n_r_gyro: find("N_r_gyro")?,
        seed,
    })
}

/// Every published derivative after each step of a replay.
pub fn replay(
    data: &FlightData,
    config: &Config,
) -> Result<Vec<[DerivativeOutput; N_DERIVATIVES]>, EvalError> {
    let mut est = Estimator::new(config.clone()).map_err(|e| EvalError::Model(e.to_string()))?;
    Ok(data
        .samples
        .iter()
        .map(|(x, y)| {
            est.step(x, y, STEP);
            *est.outputs()
        })
        .collect())
}

/// How one derivative fared over a flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Score {
    /// Share of scored steps (%) within 5% of the reference.
    pub within_5: f64,
    /// Share within 40%.
    pub within_40: f64,
    /// Median absolute percentage error (%).
    pub median_ape: f64,
    /// The estimate at the end of the flight.
    pub last: f64,
}

/// Scores derivative `k` over the steps after the first full window (`window` samples).
/// A step without an estimate counts with the published value (0).
pub fn score(
    series: &[[DerivativeOutput; N_DERIVATIVES]],
    k: usize,
    reference: f64,
    window: usize,
) -> Score {
    let mut ape: Vec<f64> = series[window - 1..]
        .iter()
        .map(|o| ((o[k].value - reference) / reference).abs() * 100.0)
        .collect();
    let n = ape.len() as f64;
    let share = |limit: f64| 100.0 * ape.iter().filter(|&&e| e <= limit).count() as f64 / n;
    let (within_5, within_40) = (share(5.0), share(40.0));
    ape.sort_by(f64::total_cmp);
    Score {
        within_5,
        within_40,
        median_ape: ape[ape.len() / 2],
        last: series.last().map_or(0.0, |o| o[k].value),
    }
}

/// One setting of the estimator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setting {
    /// Mode.
    pub mode: Mode,
    /// Method.
    pub method: Method,
    /// Window (samples).
    pub window: usize,
}

impl Setting {
    /// The estimator configuration (defaults of the mode, this window and method).
    pub fn config(&self) -> Config {
        Config {
            window: self.window,
            method: self.method,
            max_neurons: self.window,
            ..Config::for_mode(self.mode)
        }
    }

    /// "DM" or "MDM".
    pub fn method_name(&self) -> &'static str {
        method_name(self.method)
    }
}

/// A method's name in tables: "DM" or "MDM".
pub fn method_name(method: Method) -> &'static str {
    match method {
        Method::Delta => "DM",
        Method::ModifiedDelta => "MDM",
    }
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Case.
    pub case: Case,
    /// Trim speed (m/s).
    pub speed: f64,
    /// Flight name.
    pub flight: &'static str,
    /// Seed of the flight.
    pub seed: u64,
    /// Setting.
    pub setting: Setting,
    /// Derivative name.
    pub derivative: &'static str,
    /// Reference value.
    pub reference: f64,
    /// Score.
    pub score: Score,
}

/// Every published derivative after each step of a replay.
pub type Series = Vec<[DerivativeOutput; N_DERIVATIVES]>;

/// Scores every setting on one flight (the rows of its derivatives with a reference worth
/// scoring) and returns the rows and the replays (for plots).
pub fn evaluate_flight(
    data: &FlightData,
    case: Case,
    speed: f64,
    flight: &Flight,
    settings: &[Setting],
) -> Result<Vec<(Vec<Row>, Series)>, EvalError> {
    settings
        .iter()
        .map(|setting| {
            let series = replay(data, &setting.config())?;
            let rows = flight
                .derivatives
                .iter()
                .filter_map(|name| {
                    let k = fmu_estimator::signals::derivative(name)?;
                    let reference = data.references[k];
                    (reference.abs() >= NEGLIGIBLE_REFERENCE).then(|| Row {
                        case,
                        speed,
                        flight: flight.name,
                        seed: data.seed,
                        setting: *setting,
                        derivative: DERIVATIVES[k].name,
                        reference,
                        score: score(&series, k, reference, setting.window),
                    })
                })
                .collect();
            Ok((rows, series))
        })
        .collect()
}

/// A candidate matrix from a real window, for comparing the OLS selection with other
/// implementations: the hover lateral 3211 (ideal), samples 50 to 199 (the 3211 inside),
/// the ten states and five deltas standardized, bias, linear tail and one Gaussian per
/// sample at newrb's default spread; the target is b1_dot. Returns (matrix column-major,
/// rows, columns, target).
pub fn frols_problem() -> Result<(Vec<f64>, usize, usize, Vec<f64>), EvalError> {
    use fmu_estimator::rbf::{SQRT_LN2, Scaling, Trainer};
    use fmu_estimator::statistics::mean_std;
    let data = simulate(0, Case::Ideal, 1)?;
    let window = &data.samples[50..200];
    let rows = window.len();
    let flat: Vec<f64> = window.iter().flat_map(|(x, _)| x.iter().copied()).collect();
    let mut inputs = Vec::new();
    let mut scaling = Scaling {
        offset: Vec::new(),
        factor: Vec::new(),
    };
    for i in 0..N_INPUTS {
        let column: Vec<f64> = window.iter().map(|(x, _)| x[i]).collect();
        let (mean, std) = mean_std(&column);
        if std > 1e-9 {
            inputs.push(i);
            scaling.offset.push(mean);
            scaling.factor.push(1.0 / std);
        }
    }
    let mut trainer = Trainer::new(rows, N_INPUTS);
    if !trainer.load(&flat, N_INPUTS, rows, &inputs, &scaling, true) {
        return Err(EvalError::Model(
            "the window does not load into the trainer".into(),
        ));
    }
    trainer.build(SQRT_LN2 / 0.8326);
    let (matrix, r, c) = trainer.candidates();
    let b1_dot = fmu_estimator::signals::CHANNELS
        .iter()
        .position(|c| *c == "b1_dot")
        .ok_or_else(|| EvalError::Model("the estimator has no channel b1_dot".into()))?;
    let target = window.iter().map(|(_, y)| y[b1_dot]).collect();
    Ok((matrix.to_vec(), r, c, target))
}

/// Writes a matrix (column-major) for `evaluation/python/frols_select.py`: two
/// little-endian u64 (rows, columns), then the values as little-endian f64.
pub fn write_matrix(
    path: &std::path::Path,
    values: &[f64],
    rows: usize,
    columns: usize,
) -> Result<(), EvalError> {
    let mut bytes = Vec::with_capacity(16 + 8 * values.len());
    bytes.extend_from_slice(&(rows as u64).to_le_bytes());
    bytes.extend_from_slice(&(columns as u64).to_le_bytes());
    for v in values {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    std::fs::write(path, bytes).map_err(|e| EvalError::file(path, e))
}

/// Writes values as little-endian f64.
pub fn write_values(path: &std::path::Path, values: &[f64]) -> Result<(), EvalError> {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(path, bytes).map_err(|e| EvalError::file(path, e))
}
