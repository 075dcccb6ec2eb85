//! The FMU's variables: the Rust side of `modelDescription/heli/modelDescription.xml`.
//!
//! Each variable has a [`Slot`] saying where its value lives. The table is built once from
//! the physics modules' own name lists (parameters, sensed signals, states, derivatives), so a
//! renamed state or derivative shows up here; a test compares it with the XML.

use std::sync::LazyLock;

use fmi2_export::fields::Field;
use fmi2_export::{
    Causality, Initial, SlotBuilder, SlottedVariables, Start, VarType, Variability, VariableSpec,
    field, static_name, static_names,
};
use xcell::state::Faults;
use xcell::trim::TrimPoint;

use super::{Scenario, structure};

use xcell::linearize::DERIVATIVES;
use xcell::params::PARAM_META;
use xcell::sensors::{N_SENSED, SENSED, SENSED_DESCRIPTIONS, SENSED_UNITS};
use xcell::state::{N_PLANT, STATE_NAMES};

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// Control perturbation `delta_*` (index into [lon, lat, col, ped, thr]).
    Control(usize),
    /// Fault multiplier (index into [`FAULTS`]).
    Fault(usize),
    /// Steady wind, north-east-down component.
    Wind(usize),
    /// Transport delay of the cyclic input [lon, lat].
    Delay(usize),
    /// A scenario setting (index into [`SETTINGS`]).
    Setting(usize),
    /// A scenario switch (index into [`SWITCHES`]).
    Switch(usize),
    /// The seed of turbulence and noise.
    Seed,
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
    /// A trim value (index into [`TRIM`]).
    Trim(usize),
    /// A reference derivative (index into the reference list: [`DERIVATIVES`], then N_r_gyro).
    Reference(usize),
    /// A derivative in effect now, faults applied (index as for [`Slot::Reference`]).
    InEffect(usize),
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

/// A row of [`SETTINGS`] for one sensor noise group's reference magnitude.
macro_rules! noise_scale {
    ($name:literal, $field:ident, $unit:literal) => {
        field!(
            Scenario,
            $name,
            config.noise_scales.$field,
            0.0..=1000.0,
            $unit,
            "reference magnitude of the additive sensor noise of this signal group"
        )
    };
}

/// Fault inputs, each read and written through its field of [`Faults`]: name, largest value
/// accepted, description. The effectiveness multipliers go to 4 (+12 dB) so that a gain
/// margin can be found by simulation beyond the +6 dB specification.
pub const FAULTS: [Field<Faults>; 6] = [
    field!(
        Faults,
        "eff_lon",
        eff_lon,
        0.0..=4.0,
        "1",
        "effectiveness of delta_lon: multiplies the perturbation about trim"
    ),
    field!(
        Faults,
        "eff_lat",
        eff_lat,
        0.0..=4.0,
        "1",
        "effectiveness of delta_lat: multiplies the perturbation about trim"
    ),
    field!(
        Faults,
        "eff_col",
        eff_col,
        0.0..=4.0,
        "1",
        "effectiveness of delta_col: multiplies the perturbation about trim"
    ),
    field!(
        Faults,
        "eff_ped",
        eff_ped,
        0.0..=4.0,
        "1",
        "effectiveness of the tail rotor pitch perturbation (pedal and gyro)"
    ),
    field!(
        Faults,
        "fault_hub_stiffness",
        hub_stiffness,
        0.0..=2.0,
        "1",
        "multiplier on the hub torsional stiffness K_beta"
    ),
    field!(
        Faults,
        "fault_engine_power",
        engine_power,
        0.0..=2.0,
        "1",
        "multiplier on the engine's maximum power P_eng_max"
    ),
];

/// The scenario settings, each read and written through its field of [`Scenario`], at
/// value references from [`vr::CONFIG`] in this order (append new ones at the end).
pub const SETTINGS: [Field<Scenario>; 15] = [
    field!(
        Scenario,
        "trim_speed",
        config.trim_speed,
        0.0..=25.0,
        "m/s",
        "forward speed of the level trim computed at initialization"
    ),
    field!(
        Scenario,
        "altitude",
        config.altitude,
        3.0..=300.0,
        "m",
        "height above ground: start position and turbulence scale lengths"
    ),
    field!(
        Scenario,
        "turbulence_W20",
        config.turbulence_w20,
        0.0..=30.0,
        "m/s",
        "wind speed at 6 m of the Dryden model: 0 calm, 7.6 light, 15.3 moderate, 22.9 severe"
    ),
    field!(
        Scenario,
        "turbulence_V_min",
        config.turbulence_v_min,
        0.5..=30.0,
        "m/s",
        "least mean speed of the frozen-field turbulence (hover uses it)"
    ),
    field!(
        Scenario,
        "sensor_noise",
        config.sensor_noise,
        0.0..=0.5,
        "1",
        "sensor noise fraction: y (1 + f n1) + f scale n2 (0.05 in the thesis's noisy case)"
    ),
    field!(
        Scenario,
        "integration_step",
        config.integration_step,
        1e-4..=0.02,
        "s",
        "largest RK4 step inside a communication step"
    ),
    field!(
        Scenario,
        "gyro_Kp",
        gyro.kp,
        0.001..=1.0,
        "s",
        "heading-lock gyro: tail pitch per yaw rate"
    ),
    field!(
        Scenario,
        "gyro_Ki",
        gyro.ki,
        0.0..=10.0,
        "1",
        "heading-lock gyro: tail pitch per heading error"
    ),
    noise_scale!("noise_scale.velocity", velocity, "m/s"),
    noise_scale!("noise_scale.attitude", attitude, "rad"),
    noise_scale!("noise_scale.rate", rate, "rad/s"),
    noise_scale!("noise_scale.flapping", flapping, "rad"),
    noise_scale!("noise_scale.acceleration", acceleration, "m/s2"),
    noise_scale!(
        "noise_scale.angular_acceleration",
        angular_acceleration,
        "rad/s2"
    ),
    noise_scale!("noise_scale.flapping_rate", flapping_rate, "rad/s"),
];

/// The scenario switches, at value references from [`vr::SWITCHES`].
pub const SWITCHES: [Field<Scenario>; 2] = [
    field!(
        Scenario,
        "imu_suspension",
        config.imu_suspension,
        "rate gyros on the resonant avionics suspension (f_p_s, f_q_s, f_r_s, xi_s); Co-Simulation only"
    ),
    field!(
        Scenario,
        "gyro_on",
        gyro.on,
        "heading-lock gyro in the loop; off, delta_ped drives the tail servo directly"
    ),
];

/// One trim value: its variable and where it is read from the trim point.
#[derive(Debug, Clone, Copy)]
pub struct TrimValue {
    /// Variable name.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Description.
    pub description: &'static str,
    /// Reads it.
    pub read: fn(&TrimPoint) -> f64,
}

/// Trim values: actuators, then the 11 states of the reduced model (a level trim has no
/// heading or body rates).
pub const TRIM: [TrimValue; 18] = [
    TrimValue {
        name: "trim.delta_lon",
        unit: "rad",
        description: "longitudinal cyclic at trim",
        read: |t| t.actuators.lon,
    },
    TrimValue {
        name: "trim.delta_lat",
        unit: "rad",
        description: "lateral cyclic at trim",
        read: |t| t.actuators.lat,
    },
    TrimValue {
        name: "trim.delta_col",
        unit: "rad",
        description: "main rotor collective pitch at trim",
        read: |t| t.actuators.col,
    },
    TrimValue {
        name: "trim.delta_ped",
        unit: "rad",
        description: "tail rotor blade pitch at trim (held by the heading-lock gyro)",
        read: |t| t.actuators.tail,
    },
    TrimValue {
        name: "trim.delta_thr",
        unit: "1",
        description: "throttle at trim (held by the governor)",
        read: |t| t.actuators.throttle,
    },
    TrimValue {
        name: "trim.u",
        unit: "m/s",
        description: "body velocity u at trim",
        read: |t| t.velocity[0],
    },
    TrimValue {
        name: "trim.v",
        unit: "m/s",
        description: "body velocity v at trim",
        read: |t| t.velocity[1],
    },
    TrimValue {
        name: "trim.w",
        unit: "m/s",
        description: "body velocity w at trim",
        read: |t| t.velocity[2],
    },
    TrimValue {
        name: "trim.phi",
        unit: "rad",
        description: "roll angle at trim",
        read: |t| t.phi,
    },
    TrimValue {
        name: "trim.theta",
        unit: "rad",
        description: "pitch angle at trim",
        read: |t| t.theta,
    },
    TrimValue {
        name: "trim.psi",
        unit: "rad",
        description: "heading at trim (north)",
        read: |_| 0.0,
    },
    TrimValue {
        name: "trim.p",
        unit: "rad/s",
        description: "roll rate at trim",
        read: |_| 0.0,
    },
    TrimValue {
        name: "trim.q",
        unit: "rad/s",
        description: "pitch rate at trim",
        read: |_| 0.0,
    },
    TrimValue {
        name: "trim.r",
        unit: "rad/s",
        description: "yaw rate at trim",
        read: |_| 0.0,
    },
    TrimValue {
        name: "trim.a1",
        unit: "rad",
        description: "longitudinal flapping at trim",
        read: |t| t.flapping[0],
    },
    TrimValue {
        name: "trim.b1",
        unit: "rad",
        description: "lateral flapping at trim",
        read: |t| t.flapping[1],
    },
    TrimValue {
        name: "trim.thrust",
        unit: "N",
        description: "main rotor thrust at trim",
        read: |t| t.airframe.thrust,
    },
    TrimValue {
        name: "trim.power",
        unit: "W",
        description: "engine power at trim",
        read: |t| t.airframe.engine_power,
    },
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
    /// First scenario setting.
    pub const CONFIG: u32 = 100;
    /// First scenario switch.
    pub const SWITCHES: u32 = 121;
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
    let healthy = Faults::default();
    for (i, fault) in FAULTS.iter().enumerate() {
        b.push(
            fault.input(vr::FAULTS + i as u32, Continuous, &healthy),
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
    let defaults = Scenario::default();
    for (i, setting) in SETTINGS.iter().enumerate() {
        b.push(
            setting.parameter(vr::CONFIG + i as u32, &defaults),
            Slot::Setting(i),
        );
    }
    b.push(
        real("seed", vr::CONFIG + 20, Parameter, Fixed)
            .of_type(VarType::Integer)
            .start(Start::Integer(1))
            .bounds(0.0, f64::from(i32::MAX))
            .describe("seed of turbulence and sensor noise: same seed, same result, bit for bit"),
        Slot::Seed,
    );
    for (i, switch) in SWITCHES.iter().enumerate() {
        b.push(
            switch.parameter(vr::SWITCHES + i as u32, &defaults),
            Slot::Switch(i),
        );
    }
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
    for (i, value) in TRIM.iter().enumerate() {
        b.push(
            real(value.name, vr::TRIM + i as u32, CalculatedParameter, Fixed)
                .unit(value.unit)
                .describe(value.description),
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
