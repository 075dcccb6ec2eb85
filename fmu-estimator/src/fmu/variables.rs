//! The FMU's variables: the Rust side of `modelDescription/estimator/modelDescription.xml`.

use std::sync::LazyLock;

use fmi2_export::fields::Field;
use fmi2_export::{
    Causality, Initial, SlotBuilder, SlottedVariables, Start, VarType, Variability, VariableSpec,
    field, static_name,
};

use super::Settings;

use crate::signals::{CHANNEL_SIGNALS, CHANNELS, DERIVATIVES, INPUT_SIGNALS, INPUTS};

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// A network input (index into [`INPUTS`]).
    Input(usize),
    /// An identified channel's measured value (index into [`CHANNELS`]).
    Channel(usize),
    /// A setting (index into [`SETTINGS`]).
    Setting(usize),
    /// Whether a channel is identified (index into [`CHANNELS`]).
    Enable(usize),
    /// A derivative's estimate (index into [`DERIVATIVES`]).
    Value(usize),
    /// Its 95% confidence half-width.
    Ci95(usize),
    /// The fit's own half-width, without the errors-in-variables allowance.
    Ci95Fit(usize),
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

/// The settings, each read and written through its field, in the order that gives their
/// value references (append new ones at the end).
pub const SETTINGS: [Field<Settings>; 12] = [
    field!(
        Settings,
        "mode",
        mode,
        integer 0..=6,
        "0 thesis (appendix C), 1 scaled, 2 linear, 3 filtered, 4 adaptive, 5 variable window, 6 equation-error least squares (the flight-test peer)"
    ),
    field!(
        Settings,
        "method",
        method,
        integer 0..=1,
        "0 Delta Method (central differences of a network of absolute values; of sample differences in mode 0, as appendix C trains both methods), 1 Modified Delta Method (a network of sample differences, one input at a time)"
    ),
    field!(
        Settings,
        "window",
        window,
        integer 10..=500,
        "moving window length in samples (thesis: 50, 100, 150)"
    ),
    field!(
        Settings,
        "max_neurons",
        max_neurons,
        integer 1..=500,
        "neuron limit of each network (newrb: the number of samples)"
    ),
    field!(
        Settings,
        "spread",
        spread,
        1e-3..=1e3,
        "1",
        "newrb spread: a neuron gives 0.5 at this distance (input units; standard deviations in the modes that scale)"
    ),
    field!(
        Settings,
        "goal",
        goal,
        0.0..=1.0,
        "1",
        "training MSE goal of every channel but r_dot (appendix C: 1e-7)"
    ),
    field!(
        Settings,
        "goal_r_dot",
        goal_r_dot,
        0.0..=1.0,
        "1",
        "training MSE goal of r_dot (appendix C: 1e-5)"
    ),
    field!(
        Settings,
        "validation_mse",
        validation_mse,
        0.0..=1.0,
        "1",
        "a stored network is kept while its MSE on the new window is at most this"
    ),
    field!(
        Settings,
        "excitation_gate",
        excitation_gate,
        0.0..=1.0,
        "1",
        "modes past the thesis: an estimate is updated only while its input's spread is at least this fraction of the largest seen"
    ),
    field!(
        Settings,
        "prefilter_hz",
        prefilter_hz,
        0.01..=1e3,
        "Hz",
        "modes filtered, adaptive and variable: cut-off of the low-pass on every signal"
    ),
    field!(
        Settings,
        "gyro_model",
        gyro_model,
        "modes past the thesis: model the heading-lock gyro between pedal and tail servo"
    ),
    field!(
        Settings,
        "noise_correction",
        noise_correction,
        "modes past the thesis: correct A_lon and B_lat for the bias the flapping angles' sensor noise puts into them (errors in variables: in closed loop it makes them undershoot), the noise measured online on the window, the correction taken while the estimate qualifies for .ok and, between, the one of the narrowest window that qualified since the network was trained; their .ci95 then grows by half the correction. Off by default: flown as the default with the controller at an interval_shift of 0.25 it met the closed-loop interval goal but lost Monte Carlo fault flights (README)"
    ),
];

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
    /// First fit-only half-width.
    pub const CI95_FIT: u32 = 600;
}

/// The table and the slot of each variable.
pub type EstimatorVariables = SlottedVariables<Slot>;

fn build() -> EstimatorVariables {
    use Causality::*;
    use Variability::*;
    let mut b = SlotBuilder::default();
    for (i, input) in INPUT_SIGNALS.iter().enumerate() {
        b.push(
            VariableSpec::real(input.name, vr::INPUTS + i as u32, Input, Continuous)
                .start(Start::Real(0.0))
                .unit(input.unit)
                .describe(input.description)
                .non_finite_allowed(),
            Slot::Input(i),
        );
    }
    for (i, channel) in CHANNEL_SIGNALS.iter().enumerate() {
        b.push(
            VariableSpec::real(
                channel.name,
                vr::INPUTS + (INPUTS.len() + i) as u32,
                Input,
                Continuous,
            )
            .start(Start::Real(0.0))
            .unit(channel.unit)
            .describe(channel.description)
            .non_finite_allowed(),
            Slot::Channel(i),
        );
    }
    let defaults = Settings::default();
    for (i, setting) in SETTINGS.iter().enumerate() {
        b.push(
            setting.parameter(vr::PARAMS + i as u32, &defaults),
            Slot::Setting(i),
        );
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
                .describe("half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction"),
            Slot::Ci95(k),
        );
    }
    for (k, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            output(static_name(format!("{}.ci95_fit", d.name)), vr::CI95_FIT + k as u32)
                .unit(d.unit)
                .describe("half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)"),
            Slot::Ci95Fit(k),
        );
    }
    for (k, d) in DERIVATIVES.iter().enumerate() {
        b.push(
            output(static_name(format!("{}.ok", d.name)), vr::OK + k as u32)
                .of_type(VarType::Boolean)
                .describe("the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok"),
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
