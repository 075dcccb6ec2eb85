//! The FMU's variables: the Rust side of `modelDescription/heli/modelDescription.xml`.
//!
//! Each variable has a [`Slot`] saying where its value lives. The table is built once from
//! the physics modules' own name lists (parameters, sensed signals, states, derivatives), so a
//! renamed state or derivative shows up here; a test compares it with the XML.

use std::sync::LazyLock;

use fmi2_export::{
    Causality, Initial, SlotBuilder, SlottedVariables, Start, VarType, Variability, VariableSpec,
    static_name, static_names,
};

use super::structure;

use xcell::linearize::DERIVATIVES;
use xcell::params::PARAM_META;
use xcell::sensors::{N_SENSED, SENSED, SENSED_DESCRIPTIONS, SENSED_UNITS};
use xcell::state::{N_PLANT, STATE_NAMES};

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// Control perturbation `delta_*` (index into [lon, lat, col, ped, thr]).
    Control(usize),
    /// Fault multiplier (index into [`FAULT_INPUTS`]).
    Fault(usize),
    /// Steady wind, north-east-down component.
    Wind(usize),
    /// Transport delay of the cyclic input [lon, lat].
    Delay(usize),
    /// A scenario parameter.
    Config(ConfigField),
    /// A vehicle parameter (index into [`PARAM_META`]).
    Vehicle(usize),
    /// A sensed signal (index into [`SENSED`]).
    Sensed(usize),
    /// A noise-free sensed signal that is not a state (index into [`SENSED`]).
    Truth(usize),
    /// A plant state (index into the state vector).
    State(usize),
    /// The derivative of a plant state.
    Derivative(usize),
    /// Another output.
    Extra(ExtraOutput),
    /// A trim value (index into [`TRIM_NAMES`]).
    Trim(usize),
    /// A reference derivative (index into the reference list: [`DERIVATIVES`], then N_r_gyro).
    Reference(usize),
    /// A derivative in effect now, faults applied (index as for [`Slot::Reference`]).
    InEffect(usize),
}

/// Scenario parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)] // each is the FMU parameter of the same name
pub enum ConfigField {
    TrimSpeed,
    Altitude,
    TurbulenceW20,
    TurbulenceVMin,
    SensorNoise,
    IntegrationStep,
    GyroKp,
    GyroKi,
    NoiseScale(usize),
    Seed,
    ImuSuspension,
    GyroOn,
}

/// Outputs beyond the sensed signals and states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)] // each is the FMU output of the same name
pub enum ExtraOutput {
    Thrust,
    MainRotorTorque,
    TailRotorThrust,
    EnginePower,
    Throttle,
    ServoLon,
    ServoLat,
    ServoCol,
    ServoTail,
    GustU,
    GustV,
    GustW,
    Airspeed,
    InflowRatio,
}

/// Fault inputs, in [`Slot::Fault`] order: name, largest value accepted, description. The
/// effectiveness multipliers go to 4 (+12 dB) so that a gain margin can be found by
/// simulation beyond the +6 dB specification.
pub const FAULT_INPUTS: [(&str, f64, &str); 6] = [
    (
        "eff_lon",
        4.0,
        "effectiveness of delta_lon: multiplies the perturbation about trim",
    ),
    (
        "eff_lat",
        4.0,
        "effectiveness of delta_lat: multiplies the perturbation about trim",
    ),
    (
        "eff_col",
        4.0,
        "effectiveness of delta_col: multiplies the perturbation about trim",
    ),
    (
        "eff_ped",
        4.0,
        "effectiveness of the tail rotor pitch perturbation (pedal and gyro)",
    ),
    (
        "fault_hub_stiffness",
        2.0,
        "multiplier on the hub torsional stiffness K_beta",
    ),
    (
        "fault_engine_power",
        2.0,
        "multiplier on the engine's maximum power P_eng_max",
    ),
];

/// Trim values, in [`Slot::Trim`] order: actuators, then the 11 states of the reduced model.
pub const TRIM_NAMES: [(&str, &str, &str); 18] = [
    ("trim.delta_lon", "rad", "longitudinal cyclic at trim"),
    ("trim.delta_lat", "rad", "lateral cyclic at trim"),
    (
        "trim.delta_col",
        "rad",
        "main rotor collective pitch at trim",
    ),
    (
        "trim.delta_ped",
        "rad",
        "tail rotor blade pitch at trim (held by the heading-lock gyro)",
    ),
    (
        "trim.delta_thr",
        "1",
        "throttle at trim (held by the governor)",
    ),
    ("trim.u", "m/s", "body velocity u at trim"),
    ("trim.v", "m/s", "body velocity v at trim"),
    ("trim.w", "m/s", "body velocity w at trim"),
    ("trim.phi", "rad", "roll angle at trim"),
    ("trim.theta", "rad", "pitch angle at trim"),
    ("trim.psi", "rad", "heading at trim (north)"),
    ("trim.p", "rad/s", "roll rate at trim"),
    ("trim.q", "rad/s", "pitch rate at trim"),
    ("trim.r", "rad/s", "yaw rate at trim"),
    ("trim.a1", "rad", "longitudinal flapping at trim"),
    ("trim.b1", "rad", "lateral flapping at trim"),
    ("trim.thrust", "N", "main rotor thrust at trim"),
    ("trim.power", "W", "engine power at trim"),
];

/// Value reference blocks, unique across types: inputs 1.., scenario 100.. (Integer and
/// Boolean ones from 120), vehicle 200.., sensed 300..,
/// truth 400.., other outputs 500.., local states 600.., derivatives 700.., trim 800..,
/// reference derivatives 900...
pub mod vr {
    /// First control input.
    pub const CONTROLS: u32 = 1;
    /// First fault input.
    pub const FAULTS: u32 = 6;
    /// First wind input.
    pub const WIND: u32 = 12;
    /// First cyclic delay input.
    pub const DELAY: u32 = 15;
    /// First scenario parameter.
    pub const CONFIG: u32 = 100;
    /// First vehicle parameter.
    pub const VEHICLE: u32 = 200;
    /// First sensed output.
    pub const SENSED: u32 = 300;
    /// First truth output.
    pub const TRUTH: u32 = 400;
    /// First other output.
    pub const EXTRA: u32 = 500;
    /// First local state.
    pub const LOCAL: u32 = 600;
    /// First state derivative.
    pub const DERIVATIVE: u32 = 700;
    /// First trim value.
    pub const TRIM: u32 = 800;
    /// First reference derivative.
    pub const REFERENCE: u32 = 900;
    /// First derivative in effect (faults applied).
    pub const IN_EFFECT: u32 = 1000;
}

/// The table and the slot of each variable.
pub type HeliVariables = SlottedVariables<Slot>;

/// Whether a state is one of the sensed signals (its variable is a `truth.*` output).
fn state_is_truth_output(name: &str) -> bool {
    name.starts_with("truth.")
}

fn real(name: &'static str, vr: u32, c: Causality, v: Variability) -> VariableSpec {
    VariableSpec::real(name, vr, c, v)
}

/// The names of the states as their derivative variables.
pub fn derivative_name(state: usize) -> String {
    format!("der({})", STATE_NAMES[state])
}

const CONTROL_INPUTS: [(&str, f64, &str); 5] = [
    (
        "delta_lon",
        0.3,
        "longitudinal cyclic perturbation about trim; positive tilts the disc back (nose up)",
    ),
    (
        "delta_lat",
        0.3,
        "lateral cyclic perturbation about trim; positive tilts the disc right (roll right)",
    ),
    (
        "delta_col",
        0.3,
        "collective pitch perturbation about trim; positive raises thrust",
    ),
    (
        "delta_ped",
        0.5,
        "pedal as tail rotor pitch perturbation into the heading-lock gyro; positive yaws right",
    ),
    (
        "delta_thr",
        1.0,
        "throttle perturbation added to the governor's command",
    ),
];

const NOISE_SCALES: [(&str, &str); 7] = [
    ("noise_scale.velocity", "m/s"),
    ("noise_scale.attitude", "rad"),
    ("noise_scale.rate", "rad/s"),
    ("noise_scale.flapping", "rad"),
    ("noise_scale.acceleration", "m/s2"),
    ("noise_scale.angular_acceleration", "rad/s2"),
    ("noise_scale.flapping_rate", "rad/s"),
];

/// Default noise scales, in [`NOISE_SCALES`] order.
pub const NOISE_SCALE_DEFAULTS: [f64; 7] = [1.0, 0.05, 0.2, 0.01, 1.0, 5.0, 0.1];

fn build() -> HeliVariables {
    use Causality::*;
    use Variability::*;
    let mut b = SlotBuilder::default();
    for (i, (name, limit, doc)) in CONTROL_INPUTS.iter().enumerate() {
        let unit = if i == 4 { "1" } else { "rad" };
        b.push(
            real(name, vr::CONTROLS + i as u32, Input, Continuous)
                .start(Start::Real(0.0))
                .bounds(-limit, *limit)
                .unit(unit)
                .describe(doc),
            Slot::Control(i),
        );
    }
    for (i, (name, max, doc)) in FAULT_INPUTS.iter().enumerate() {
        b.push(
            real(name, vr::FAULTS + i as u32, Input, Continuous)
                .start(Start::Real(1.0))
                .bounds(0.0, *max)
                .unit("1")
                .describe(doc),
            Slot::Fault(i),
        );
    }
    for (i, name) in ["wind_N", "wind_E", "wind_D"].iter().enumerate() {
        b.push(
            real(name, vr::WIND + i as u32, Input, Continuous)
                .start(Start::Real(0.0))
                .bounds(-50.0, 50.0)
                .unit("m/s")
                .describe("steady wind (air velocity over ground), north-east-down, added to the turbulence"),
            Slot::Wind(i),
        );
    }
    for (i, axis) in ["lon", "lat"].iter().enumerate() {
        b.push(
            real(
                static_name(format!("delay_{axis}")),
                vr::DELAY + i as u32,
                Input,
                Continuous,
            )
            .start(Start::Real(0.0))
            .bounds(0.0, xcell::delay::MAX_DELAY)
            .unit("s")
            .describe(static_name(format!(
                "transport delay of delta_{axis} at the plant (Co-Simulation; a latency fault, and how a time-delay margin is measured): the rotor sees the cyclic commanded this long before, at the integration step's resolution"
            ))),
            Slot::Delay(i),
        );
    }
    let configs: [(&str, f64, f64, f64, &str, &str, ConfigField); 8] = [
        (
            "trim_speed",
            0.0,
            0.0,
            25.0,
            "m/s",
            "forward speed of the level trim computed at initialization",
            ConfigField::TrimSpeed,
        ),
        (
            "altitude",
            30.0,
            3.0,
            300.0,
            "m",
            "height above ground: start position and turbulence scale lengths",
            ConfigField::Altitude,
        ),
        (
            "turbulence_W20",
            0.0,
            0.0,
            30.0,
            "m/s",
            "wind speed at 6 m of the Dryden model: 0 calm, 7.6 light, 15.3 moderate, 22.9 severe",
            ConfigField::TurbulenceW20,
        ),
        (
            "turbulence_V_min",
            5.0,
            0.5,
            30.0,
            "m/s",
            "least mean speed of the frozen-field turbulence (hover uses it)",
            ConfigField::TurbulenceVMin,
        ),
        (
            "sensor_noise",
            0.0,
            0.0,
            0.5,
            "1",
            "sensor noise fraction: y (1 + f n1) + f scale n2 (0.05 in the thesis's noisy case)",
            ConfigField::SensorNoise,
        ),
        (
            "integration_step",
            0.004,
            1e-4,
            0.02,
            "s",
            "largest RK4 step inside a communication step",
            ConfigField::IntegrationStep,
        ),
        (
            "gyro_Kp",
            0.08,
            0.001,
            1.0,
            "s",
            "heading-lock gyro: tail pitch per yaw rate",
            ConfigField::GyroKp,
        ),
        (
            "gyro_Ki",
            0.2,
            0.0,
            10.0,
            "1",
            "heading-lock gyro: tail pitch per heading error",
            ConfigField::GyroKi,
        ),
    ];
    for (i, (name, start, lo, hi, unit, doc, field)) in configs.into_iter().enumerate() {
        b.push(
            real(name, vr::CONFIG + i as u32, Parameter, Fixed)
                .start(Start::Real(start))
                .bounds(lo, hi)
                .unit(unit)
                .describe(doc),
            Slot::Config(field),
        );
    }
    for (i, (name, unit)) in NOISE_SCALES.iter().enumerate() {
        b.push(
            real(name, vr::CONFIG + 8 + i as u32, Parameter, Fixed)
                .start(Start::Real(NOISE_SCALE_DEFAULTS[i]))
                .bounds(0.0, 1000.0)
                .unit(unit)
                .describe("reference magnitude of the additive sensor noise of this signal group"),
            Slot::Config(ConfigField::NoiseScale(i)),
        );
    }
    b.push(
        real("seed", vr::CONFIG + 20, Parameter, Fixed)
            .of_type(VarType::Integer)
            .start(Start::Integer(1))
            .bounds(0.0, f64::from(i32::MAX))
            .describe("seed of turbulence and sensor noise: same seed, same result, bit for bit"),
        Slot::Config(ConfigField::Seed),
    );
    b.push(
        real("imu_suspension", vr::CONFIG + 21, Parameter, Fixed)
            .of_type(VarType::Boolean)
            .start(Start::Boolean(false))
            .describe("rate gyros on the resonant avionics suspension (f_p_s, f_q_s, f_r_s, xi_s); Co-Simulation only"),
        Slot::Config(ConfigField::ImuSuspension),
    );
    b.push(
        real("gyro_on", vr::CONFIG + 22, Parameter, Fixed)
            .of_type(VarType::Boolean)
            .start(Start::Boolean(true))
            .describe(
                "heading-lock gyro in the loop; off, delta_ped drives the tail servo directly",
            ),
        Slot::Config(ConfigField::GyroOn),
    );
    for (i, meta) in PARAM_META.iter().enumerate() {
        b.push(
            real(meta.name, vr::VEHICLE + i as u32, Parameter, Fixed)
                .start(Start::Real(meta.start))
                .bounds(meta.min, meta.max)
                .unit(meta.unit)
                .describe(meta.description),
            Slot::Vehicle(i),
        );
    }
    for i in 0..N_SENSED {
        b.push(
            real(SENSED[i], vr::SENSED + i as u32, Output, Continuous)
                .unit(SENSED_UNITS[i])
                .depends_on(structure::sensed_dependencies(SENSED[i]))
                .describe(static_name(format!(
                    "sensed {}; Co-Simulation adds the configured sensor noise",
                    SENSED_DESCRIPTIONS[i]
                ))),
            Slot::Sensed(i),
        );
    }
    // Truth outputs: the first 11 are plant states (Model Exchange states).
    for i in 0..N_SENSED {
        let name = static_name(format!("truth.{}", SENSED[i]));
        let slot = match STATE_NAMES.iter().position(|s| *s == name) {
            Some(state) => Slot::State(state),
            None => Slot::Truth(i),
        };
        b.push(
            real(name, vr::TRUTH + i as u32, Output, Continuous)
                .unit(SENSED_UNITS[i])
                .depends_on(structure::sensed_dependencies(SENSED[i]))
                .describe(static_name(format!(
                    "noise-free {}",
                    SENSED_DESCRIPTIONS[i]
                ))),
            slot,
        );
    }
    let state_outputs = [
        ("x_E", "m", "north position"),
        ("y_E", "m", "east position"),
        ("z_E", "m", "down position (negative altitude)"),
        ("Omega", "rad/s", "main rotor speed"),
    ];
    for (i, (name, unit, doc)) in state_outputs.iter().enumerate() {
        let state = STATE_NAMES.iter().position(|s| s == name).unwrap_or(0);
        b.push(
            real(name, vr::EXTRA + i as u32, Output, Continuous)
                .unit(unit)
                .describe(doc)
                .depends_on(static_names(vec![name])),
            Slot::State(state),
        );
    }
    let extras = [
        ("thrust", "N", "main rotor thrust", ExtraOutput::Thrust),
        (
            "main_rotor.torque",
            "N.m",
            "main rotor aerodynamic torque",
            ExtraOutput::MainRotorTorque,
        ),
        (
            "tail_rotor.thrust",
            "N",
            "tail rotor thrust (to the left, against the main rotor torque)",
            ExtraOutput::TailRotorThrust,
        ),
        (
            "engine.power",
            "W",
            "engine shaft power",
            ExtraOutput::EnginePower,
        ),
        ("throttle", "1", "governed throttle", ExtraOutput::Throttle),
        (
            "servo.lon",
            "rad",
            "longitudinal cyclic at the rotor (servo output)",
            ExtraOutput::ServoLon,
        ),
        (
            "servo.lat",
            "rad",
            "lateral cyclic at the rotor (servo output)",
            ExtraOutput::ServoLat,
        ),
        (
            "servo.col",
            "rad",
            "collective pitch at the rotor (servo output)",
            ExtraOutput::ServoCol,
        ),
        (
            "servo.tail",
            "rad",
            "tail rotor pitch (servo output)",
            ExtraOutput::ServoTail,
        ),
        (
            "gust.u",
            "m/s",
            "turbulence along body x",
            ExtraOutput::GustU,
        ),
        (
            "gust.v",
            "m/s",
            "turbulence along body y",
            ExtraOutput::GustV,
        ),
        (
            "gust.w",
            "m/s",
            "turbulence along body z",
            ExtraOutput::GustW,
        ),
        (
            "airspeed",
            "m/s",
            "air speed at the c.g.",
            ExtraOutput::Airspeed,
        ),
        (
            "inflow.lambda0",
            "1",
            "main rotor inflow ratio",
            ExtraOutput::InflowRatio,
        ),
    ];
    for (i, (name, unit, doc, which)) in extras.into_iter().enumerate() {
        b.push(
            real(name, vr::EXTRA + 4 + i as u32, Output, Continuous)
                .unit(unit)
                .describe(doc)
                .depends_on(structure::output_dependencies(name)),
            Slot::Extra(which),
        );
    }
    let mut local = 0;
    for (state, name) in STATE_NAMES.iter().enumerate() {
        let listed = state_is_truth_output(name) || state_outputs.iter().any(|s| s.0 == *name);
        if !listed {
            b.push(
                real(name, vr::LOCAL + local, Local, Continuous)
                    .describe("internal state (integrator or servo), a Model Exchange state"),
                Slot::State(state),
            );
            local += 1;
        }
    }
    for (state, name) in STATE_NAMES.iter().enumerate() {
        b.push(
            real(
                static_name(derivative_name(state)),
                vr::DERIVATIVE + state as u32,
                Local,
                Continuous,
            )
            .derivative_of(0)
            .describe("state derivative")
            .depends_on(structure::rate_dependencies(name)),
            Slot::Derivative(state),
        );
    }
    for (i, (name, unit, doc)) in TRIM_NAMES.iter().enumerate() {
        b.push(
            real(name, vr::TRIM + i as u32, CalculatedParameter, Fixed)
                .unit(unit)
                .describe(doc),
            Slot::Trim(i),
        );
    }
    for (i, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            real(
                static_name(format!("ref.{}", d.name)),
                vr::REFERENCE + i as u32,
                CalculatedParameter,
                Fixed,
            )
            .unit(d.unit)
            .describe(d.description),
            Slot::Reference(i),
        );
    }
    b.push(
        real(
            "ref.N_r_gyro",
            vr::REFERENCE + DERIVATIVES.len() as u32,
            CalculatedParameter,
            Fixed,
        )
        .unit("1/s")
        .describe("yaw damping with the gyro's proportional path: N_r - N_ped gyro_Kp"),
        Slot::Reference(DERIVATIVES.len()),
    );
    for (i, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            real(
                static_name(format!("truth.{}", d.name)),
                vr::IN_EFFECT + i as u32,
                Output,
                Discrete,
            )
            .unit(d.unit)
            .describe(static_name(format!(
                "{}, in effect now: ref.{} with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with",
                d.description, d.name
            )))
            .depends_on(xcell::fault_effects::fault_inputs(d.name)),
            Slot::InEffect(i),
        );
    }
    b.push(
        real(
            "truth.N_r_gyro",
            vr::IN_EFFECT + DERIVATIVES.len() as u32,
            Output,
            Discrete,
        )
        .unit("1/s")
        .describe("yaw damping with the gyro's proportional path, in effect now (faults applied)")
        .depends_on(xcell::fault_effects::fault_inputs("N_r_gyro")),
        Slot::InEffect(DERIVATIVES.len()),
    );
    // Each derivative names its state by value reference (resolved now all states exist).
    let state_vr: Vec<u32> = (0..N_PLANT)
        .map(|s| {
            b.specs
                .iter()
                .zip(&b.tags)
                .find(|(spec, slot)| **slot == Slot::State(s) && spec.var_type == VarType::Real)
                .map(|(spec, _)| spec.vr)
                .unwrap_or(0)
        })
        .collect();
    for (spec, slot) in b.specs.iter_mut().zip(&b.tags) {
        if let Slot::Derivative(s) = *slot {
            spec.derivative_of = Some(state_vr[s]);
        }
        if matches!(spec.causality, Output | Local) && spec.initial.is_none() {
            spec.initial = Some(Initial::Calculated);
        }
    }
    b.finish()
}

/// The FMU's variables, built once.
pub static VARIABLES: LazyLock<HeliVariables> = LazyLock::new(build);
