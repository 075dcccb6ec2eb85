//! The FMU's variables: the Rust side of `modelDescription/estimator/modelDescription.xml`.

use std::sync::LazyLock;

use fmi2_export::{
    Causality, Initial, SlotBuilder, SlottedVariables, Start, VarType, Variability, VariableSpec,
    static_name,
};

use crate::signals::{CHANNELS, DERIVATIVES, INPUTS};

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// A network input (index into [`INPUTS`]).
    Input(usize),
    /// An identified channel's measured value (index into [`CHANNELS`]).
    Channel(usize),
    /// A setting.
    Param(Param),
    /// Whether a channel is identified (index into [`CHANNELS`]).
    Enable(usize),
    /// A derivative's estimate (index into [`DERIVATIVES`]).
    Value(usize),
    /// Its 95% confidence half-width.
    Ci95(usize),
    /// Whether it is an estimate.
    Ok(usize),
    /// Neurons of a channel's network.
    NetSize(usize),
    /// Memory the estimator holds.
    MemoryBytes,
    /// Trainings so far.
    Retrains,
    /// Samples in the window.
    Samples,
}

/// The settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)] // each is the FMU parameter of the same name
pub enum Param {
    Mode,
    Method,
    Window,
    MaxNeurons,
    Spread,
    Goal,
    GoalRDot,
    ValidationMse,
    ExcitationGate,
    PrefilterHz,
    GyroModel,
}

/// Value reference blocks, unique across types.
pub mod vr {
    /// First network input (then the channels).
    pub const INPUTS: u32 = 1;
    /// First setting.
    pub const PARAMS: u32 = 100;
    /// First channel switch.
    pub const ENABLE: u32 = 120;
    /// First derivative estimate.
    pub const VALUE: u32 = 200;
    /// First confidence half-width.
    pub const CI95: u32 = 300;
    /// First `.ok` flag.
    pub const OK: u32 = 400;
    /// First network size.
    pub const NET_SIZE: u32 = 500;
    /// Memory, trainings, samples.
    pub const HEALTH: u32 = 510;
}

/// Unit, description of each network input.
const INPUT_DOCS: [(&str, &str); 15] = [
    ("m/s", "body velocity u (sensed)"),
    ("m/s", "body velocity v (sensed)"),
    ("m/s", "body velocity w (sensed)"),
    ("rad/s", "roll rate p (sensed)"),
    ("rad/s", "pitch rate q (sensed)"),
    ("rad/s", "yaw rate r (sensed)"),
    ("rad", "roll angle phi (sensed)"),
    ("rad", "pitch angle theta (sensed)"),
    ("rad", "longitudinal flapping a1 (sensed)"),
    ("rad", "lateral flapping b1 (sensed)"),
    ("rad", "longitudinal cyclic perturbation as commanded"),
    ("rad", "lateral cyclic perturbation as commanded"),
    ("rad", "collective perturbation as commanded"),
    ("rad", "pedal perturbation as commanded"),
    ("1", "throttle perturbation as commanded"),
];

/// Unit, description of each channel.
const CHANNEL_DOCS: [(&str, &str); 8] = [
    ("m/s2", "body acceleration u' (sensed)"),
    ("m/s2", "body acceleration v' (sensed)"),
    ("m/s2", "body acceleration w' (sensed)"),
    ("rad/s2", "roll acceleration (sensed)"),
    ("rad/s2", "pitch acceleration (sensed)"),
    ("rad/s2", "yaw acceleration (sensed)"),
    ("rad/s", "longitudinal flapping rate (sensed)"),
    ("rad/s", "lateral flapping rate (sensed)"),
];

/// The table and the slot of each variable.
pub type EstimatorVariables = SlottedVariables<Slot>;

fn integer(name: &'static str, vr: u32, start: i32, min: f64, max: f64) -> VariableSpec {
    VariableSpec::parameter(name, vr, Start::Integer(start)).bounds(min, max)
}

fn real_param(name: &'static str, vr: u32, start: f64, min: f64, max: f64) -> VariableSpec {
    VariableSpec::parameter(name, vr, Start::Real(start)).bounds(min, max)
}

fn build() -> EstimatorVariables {
    use Causality::*;
    use Variability::*;
    let mut b = SlotBuilder::default();
    for (i, (name, (unit, doc))) in INPUTS.iter().zip(INPUT_DOCS).enumerate() {
        b.push(
            VariableSpec::real(name, vr::INPUTS + i as u32, Input, Continuous)
                .start(Start::Real(0.0))
                .unit(unit)
                .describe(doc)
                .non_finite_allowed(),
            Slot::Input(i),
        );
    }
    for (i, (name, (unit, doc))) in CHANNELS.iter().zip(CHANNEL_DOCS).enumerate() {
        b.push(
            VariableSpec::real(
                name,
                vr::INPUTS + (INPUTS.len() + i) as u32,
                Input,
                Continuous,
            )
            .start(Start::Real(0.0))
            .unit(unit)
            .describe(doc)
            .non_finite_allowed(),
            Slot::Channel(i),
        );
    }
    let p = vr::PARAMS;
    let params = [
        (
            integer("mode", p, 4, 0.0, 6.0).describe(
                "0 thesis (appendix C), 1 scaled, 2 linear, 3 filtered, 4 adaptive, 5 variable window, 6 equation-error least squares (the flight-test peer)",
            ),
            Param::Mode,
        ),
        (
            integer("method", p + 1, 1, 0.0, 1.0)
                .describe("0 Delta Method (absolute values), 1 Modified Delta Method (differences)"),
            Param::Method,
        ),
        (
            integer("window", p + 2, 100, 10.0, 500.0)
                .describe("moving window length in samples (thesis: 50, 100, 150)"),
            Param::Window,
        ),
        (
            integer("max_neurons", p + 3, 150, 1.0, 500.0)
                .describe("neuron limit of each network (newrb: the number of samples)"),
            Param::MaxNeurons,
        ),
        (
            real_param("spread", p + 4, 0.8326, 1e-3, 1e3).unit("1").describe(
                "newrb spread: a neuron gives 0.5 at this distance (input units; standard deviations in the modes that scale)",
            ),
            Param::Spread,
        ),
        (
            real_param("goal", p + 5, 1e-7, 0.0, 1.0)
                .unit("1")
                .describe("training MSE goal of every channel but r_dot (appendix C: 1e-7)"),
            Param::Goal,
        ),
        (
            real_param("goal_r_dot", p + 6, 1e-5, 0.0, 1.0)
                .unit("1")
                .describe("training MSE goal of r_dot (appendix C: 1e-5)"),
            Param::GoalRDot,
        ),
        (
            real_param("validation_mse", p + 7, 1e-5, 0.0, 1.0)
                .unit("1")
                .describe("a stored network is kept while its MSE on the new window is at most this"),
            Param::ValidationMse,
        ),
        (
            real_param("excitation_gate", p + 8, crate::config::EXCITATION_GATE, 0.0, 1.0)
                .unit("1")
                .describe(
                    "modes past the thesis: an estimate is updated only while its input's spread is at least this fraction of the largest seen",
                ),
            Param::ExcitationGate,
        ),
        (
            real_param("prefilter_hz", p + 9, crate::config::PREFILTER_HZ, 0.01, 1e3)
                .unit("Hz")
                .describe("modes filtered, adaptive and variable: cut-off of the low-pass on every signal"),
            Param::PrefilterHz,
        ),
        (
            VariableSpec::parameter("gyro_model", p + 10, Start::Boolean(false)).describe(
                    "modes past the thesis: model the heading-lock gyro between pedal and tail servo",
                ),
            Param::GyroModel,
        ),
    ];
    for (spec, param) in params {
        b.push(spec, Slot::Param(param));
    }
    for (i, name) in CHANNELS.iter().enumerate() {
        b.push(
            VariableSpec::parameter(
                static_name(format!("enable.{name}")),
                vr::ENABLE + i as u32,
                Start::Boolean(true),
            )
            .describe("whether this channel is identified"),
            Slot::Enable(i),
        );
    }
    let output = |name: &'static str, vr: u32| {
        VariableSpec::real(name, vr, Output, Discrete)
            .initial(Initial::Calculated)
            // Computed in fmi2DoStep from the window: no direct feedthrough.
            .depends_on(&[])
    };
    for (k, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            output(d.name, vr::VALUE + k as u32)
                .unit(d.unit)
                .describe("estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok"),
            Slot::Value(k),
        );
    }
    for (k, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            output(static_name(format!("{}.ci95", d.name)), vr::CI95 + k as u32)
                .unit(d.unit)
                .describe("half-width of a 95% interval on the true derivative, on the present window: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it"),
            Slot::Ci95(k),
        );
    }
    for (k, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            output(static_name(format!("{}.ok", d.name)), vr::OK + k as u32)
                .of_type(VarType::Boolean)
                .describe("the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok"),
            Slot::Ok(k),
        );
    }
    for (i, name) in CHANNELS.iter().enumerate() {
        b.push(
            output(
                static_name(format!("net_size.{name}")),
                vr::NET_SIZE + i as u32,
            )
            .of_type(VarType::Integer)
            .describe("neurons of this channel's network (0 without one)"),
            Slot::NetSize(i),
        );
    }
    b.push(
        output("memory_bytes", vr::HEALTH)
            .of_type(VarType::Integer)
            .describe("memory the estimator holds: window, networks, training buffers (bytes)"),
        Slot::MemoryBytes,
    );
    b.push(
        output("retrains", vr::HEALTH + 1)
            .of_type(VarType::Integer)
            .describe("network trainings so far, all channels"),
        Slot::Retrains,
    );
    b.push(
        output("samples", vr::HEALTH + 2)
            .of_type(VarType::Integer)
            .describe("samples in the window"),
        Slot::Samples,
    );
    b.finish()
}

/// The FMU's variables, built once.
pub static VARIABLES: LazyLock<EstimatorVariables> = LazyLock::new(build);
