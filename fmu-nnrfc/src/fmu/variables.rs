//! The FMU's variables: the Rust side of `modelDescription/nnrfc/modelDescription.xml`.

use std::sync::LazyLock;

use fmi2_export::fields::Field;
use fmi2_export::{
    Causality, Initial, SlotBuilder, SlottedVariables, Start, VarType, Variability, VariableSpec,
    field, static_name,
};

use crate::config::{Config, SETTINGS};
use crate::controller::Inputs;
use crate::derivatives::{FLAPPING_TERMS, N_DERIVATIVES, NAMES, UNITS};

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// A sensed state or attitude command (index into [`INPUTS`]).
    Input(usize),
    /// An estimated derivative (index into [`NAMES`]).
    Estimate(usize),
    /// Its `.ok` flag.
    EstimateOk(usize),
    /// Its `.ci95_fit` half-width.
    EstimateCi95(usize),
    /// A setting (index into [`SETTINGS`]).
    Setting(usize),
    /// The trim the controller works about: φ, θ, a1, b1.
    Trim(usize),
    /// An a priori derivative (index into [`NAMES`]).
    Apriori(usize),
    /// A computed output.
    Output(Out),
    /// The derivative the inversion uses (index into [`NAMES`]).
    Model(usize),
    /// Whether that derivative's latest estimate was taken.
    FromEstimate(usize),
}

/// The computed outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)] // each is the FMU output of the same name
pub enum Out {
    DeltaLon,
    DeltaLat,
    NuAdRoll,
    NuAdPitch,
    NetworkRoll,
    NetworkPitch,
    HedgeRoll,
    HedgePitch,
    PhiRm,
    ThetaRm,
    WeightsRoll,
    WeightsPitch,
    SaturatedRoll,
    SaturatedPitch,
    HeldSteps,
}

/// The measurements every output of the law depends on: the inversion's states, and the
/// adaptive element's network inputs.
const LAW_STATES: [&str; 6] = ["phi", "theta", "p", "q", "a1", "b1"];

/// The inputs an output depends on directly (the law evaluated at the present inputs); the
/// reference model, the weights and the derivatives in use move only in `fmi2DoStep`.
fn output_dependencies(out: Out) -> &'static [&'static str] {
    const ROLL: [&str; 8] = ["phi", "theta", "p", "q", "a1", "b1", "p_dot", "phi_ref"];
    const PITCH: [&str; 8] = ["phi", "theta", "p", "q", "a1", "b1", "q_dot", "theta_ref"];
    match out {
        Out::DeltaLat => &[
            "phi",
            "theta",
            "p",
            "q",
            "a1",
            "b1",
            "p_dot",
            "phi_ref",
            "excitation.lat",
        ],
        Out::DeltaLon => &[
            "phi",
            "theta",
            "p",
            "q",
            "a1",
            "b1",
            "q_dot",
            "theta_ref",
            "excitation.lon",
        ],
        Out::NuAdRoll | Out::NuAdPitch | Out::NetworkRoll | Out::NetworkPitch => &LAW_STATES,
        Out::HedgeRoll | Out::SaturatedRoll => &ROLL,
        Out::HedgePitch | Out::SaturatedPitch => &PITCH,
        Out::PhiRm | Out::ThetaRm | Out::WeightsRoll | Out::WeightsPitch | Out::HeldSteps => &[],
    }
}

/// The real inputs, each read and written through its field: sensed states, the attitude
/// commands, the cyclic excitation.
pub const INPUTS: [Field<Inputs>; 12] = [
    field!(Inputs, "phi", measured.phi, "rad", "roll angle (sensed)"),
    field!(
        Inputs,
        "theta",
        measured.theta,
        "rad",
        "pitch angle (sensed)"
    ),
    field!(Inputs, "p", measured.p, "rad/s", "roll rate (sensed)"),
    field!(Inputs, "q", measured.q, "rad/s", "pitch rate (sensed)"),
    field!(
        Inputs,
        "a1",
        measured.a1,
        "rad",
        "longitudinal flapping (sensed)"
    ),
    field!(
        Inputs,
        "b1",
        measured.b1,
        "rad",
        "lateral flapping (sensed)"
    ),
    field!(
        Inputs,
        "p_dot",
        measured.p_dot,
        "rad/s2",
        "roll acceleration (sensed)"
    ),
    field!(
        Inputs,
        "q_dot",
        measured.q_dot,
        "rad/s2",
        "pitch acceleration (sensed)"
    ),
    field!(
        Inputs,
        "phi_ref",
        commands.phi_ref,
        "rad",
        "roll attitude command about trim.phi (0 holds the trim)"
    ),
    field!(
        Inputs,
        "theta_ref",
        commands.theta_ref,
        "rad",
        "pitch attitude command about trim.theta (0 holds the trim)"
    ),
    field!(
        Inputs,
        "excitation.lon",
        commands.excitation[0],
        "rad",
        "added to delta_lon after the law and its limit (test input)"
    ),
    field!(
        Inputs,
        "excitation.lat",
        commands.excitation[1],
        "rad",
        "added to delta_lat after the law and its limit (test input)"
    ),
];

/// Value reference blocks, unique across types.
pub mod vr {
    /// First sensed state (then the commands).
    pub const INPUTS: u32 = 1;
    /// First estimate.
    pub const ESTIMATE: u32 = 20;
    /// First `.ok` input.
    pub const ESTIMATE_OK: u32 = 30;
    /// First `.ci95_fit` input.
    pub const ESTIMATE_CI95: u32 = 40;
    /// First setting.
    pub const PARAMS: u32 = 100;
    /// First trim value.
    pub const TRIM: u32 = 150;
    /// First a priori derivative.
    pub const APRIORI: u32 = 160;
    /// First computed output.
    pub const OUTPUTS: u32 = 200;
    /// First derivative in use.
    pub const MODEL: u32 = 220;
    /// First `from_estimate` flag.
    pub const FROM_ESTIMATE: u32 = 230;
}

/// The table and the slot of each variable.
pub type NnrfcVariables = SlottedVariables<Slot>;

fn build() -> NnrfcVariables {
    use Causality::*;
    use Variability::*;
    let mut b = SlotBuilder::default();
    let at_rest = Inputs::default();
    for (i, input) in INPUTS.iter().enumerate() {
        b.push(
            input
                .input(vr::INPUTS + i as u32, Continuous, &at_rest)
                .non_finite_allowed(),
            Slot::Input(i),
        );
    }
    for (k, name) in NAMES.iter().enumerate() {
        b.push(
            VariableSpec::real(name, vr::ESTIMATE + k as u32, Input, Discrete)
                .start(Start::Real(0.0))
                .unit(UNITS[k])
                .describe("estimate from estimator.fmu")
                .non_finite_allowed(),
            Slot::Estimate(k),
        );
    }
    // `<derivative><suffix>`, the k-th of the block at `first`: the estimate's companions.
    let companion = |k: usize, suffix: &str, first: u32| {
        VariableSpec::real(
            static_name(format!("{}{suffix}", NAMES[k])),
            first + k as u32,
            Input,
            Discrete,
        )
    };
    for k in 0..NAMES.len() {
        b.push(
            companion(k, ".ok", vr::ESTIMATE_OK)
                .of_type(VarType::Boolean)
                .start(Start::Boolean(false))
                .describe("whether the estimate is valid (estimator.fmu's .ok)"),
            Slot::EstimateOk(k),
        );
    }
    for (k, unit) in UNITS.iter().enumerate() {
        b.push(
            companion(k, ".ci95_fit", vr::ESTIMATE_CI95)
            .start(Start::Real(0.0))
            .unit(unit)
            .describe(if FLAPPING_TERMS.contains(&k) {
                "half-width of the estimator's fit interval (estimator.fmu's .ci95_fit; 0 when not connected): a .ok estimate of this flapping term is used only if the a priori value lies more than rotor_significance of these from it"
            } else {
                "half-width of the estimator's fit interval (estimator.fmu's .ci95_fit: its 95% interval before the errors-in-variables allowance; 0 when not connected): an accepted estimate is moved interval_shift of these toward the larger magnitude; with bound_shift (off by default) one that is not .ok keeps the value in use within bound_shift of these of it"
            })
            .non_finite_allowed(),
            Slot::EstimateCi95(k),
        );
    }
    let defaults = Config::default();
    for (i, setting) in SETTINGS.iter().enumerate() {
        b.push(
            setting.parameter(vr::PARAMS + i as u32, &defaults),
            Slot::Setting(i),
        );
    }
    let trim = [
        (
            "trim.phi",
            "rad",
            "roll angle at trim of the a priori model",
        ),
        (
            "trim.theta",
            "rad",
            "pitch angle at trim of the a priori model",
        ),
        (
            "trim.a1",
            "rad",
            "longitudinal flapping at trim of the a priori model",
        ),
        (
            "trim.b1",
            "rad",
            "lateral flapping at trim of the a priori model",
        ),
    ];
    for (i, (name, unit, doc)) in trim.iter().enumerate() {
        b.push(
            VariableSpec::real(name, vr::TRIM + i as u32, CalculatedParameter, Fixed)
                .unit(unit)
                .describe(doc),
            Slot::Trim(i),
        );
    }
    for (k, name) in NAMES.iter().enumerate() {
        b.push(
            VariableSpec::real(
                static_name(format!("apriori.{name}")),
                vr::APRIORI + k as u32,
                CalculatedParameter,
                Fixed,
            )
            .unit(UNITS[k])
            .describe("a priori value: the nominal model linearized at trim_speed"),
            Slot::Apriori(k),
        );
    }
    let o = vr::OUTPUTS;
    let outputs = [
        (
            "delta_lon",
            o,
            "rad",
            Continuous,
            VarType::Real,
            "longitudinal cyclic perturbation about trim",
            Out::DeltaLon,
        ),
        (
            "delta_lat",
            o + 1,
            "rad",
            Continuous,
            VarType::Real,
            "lateral cyclic perturbation about trim",
            Out::DeltaLat,
        ),
        (
            "nu_ad.roll",
            o + 2,
            "rad/s3",
            Continuous,
            VarType::Real,
            "adaptive element's correction of the roll pseudo-control",
            Out::NuAdRoll,
        ),
        (
            "nu_ad.pitch",
            o + 3,
            "rad/s3",
            Continuous,
            VarType::Real,
            "adaptive element's correction of the pitch pseudo-control",
            Out::NuAdPitch,
        ),
        (
            "hedge.roll",
            o + 4,
            "rad/s3",
            Continuous,
            VarType::Real,
            "roll pseudo-control lost to the cyclic limit",
            Out::HedgeRoll,
        ),
        (
            "hedge.pitch",
            o + 5,
            "rad/s3",
            Continuous,
            VarType::Real,
            "pitch pseudo-control lost to the cyclic limit",
            Out::HedgePitch,
        ),
        (
            "phi_rm",
            o + 6,
            "rad",
            Discrete,
            VarType::Real,
            "reference model roll attitude (absolute: trim.phi plus the filtered command)",
            Out::PhiRm,
        ),
        (
            "theta_rm",
            o + 7,
            "rad",
            Discrete,
            VarType::Real,
            "reference model pitch attitude (absolute: trim.theta plus the filtered command)",
            Out::ThetaRm,
        ),
        (
            "weights.roll",
            o + 8,
            "rad/s3",
            Discrete,
            VarType::Real,
            "norm of the roll output's network weights",
            Out::WeightsRoll,
        ),
        (
            "weights.pitch",
            o + 9,
            "rad/s3",
            Discrete,
            VarType::Real,
            "norm of the pitch output's network weights",
            Out::WeightsPitch,
        ),
        (
            "saturated.roll",
            o + 10,
            "",
            Discrete,
            VarType::Boolean,
            "lateral cyclic at its limit",
            Out::SaturatedRoll,
        ),
        (
            "saturated.pitch",
            o + 11,
            "",
            Discrete,
            VarType::Boolean,
            "longitudinal cyclic at its limit",
            Out::SaturatedPitch,
        ),
        (
            "held_steps",
            o + 12,
            "",
            Discrete,
            VarType::Integer,
            "steps with NaN or infinite measurements (outputs held)",
            Out::HeldSteps,
        ),
        (
            "nu_ad_network.roll",
            o + 13,
            "rad/s3",
            Continuous,
            VarType::Real,
            "the adaptive network's own roll output before the adaptive_bandwidth low-pass (equal to nu_ad.roll without it)",
            Out::NetworkRoll,
        ),
        (
            "nu_ad_network.pitch",
            o + 14,
            "rad/s3",
            Continuous,
            VarType::Real,
            "the adaptive network's own pitch output before the adaptive_bandwidth low-pass",
            Out::NetworkPitch,
        ),
    ];
    for (name, vr, unit, variability, ty, doc, out) in outputs {
        let mut spec = VariableSpec::real(name, vr, Output, variability)
            .of_type(ty)
            .initial(Initial::Calculated)
            .describe(doc)
            .depends_on(output_dependencies(out));
        if !unit.is_empty() {
            spec = spec.unit(unit);
        }
        b.push(spec, Slot::Output(out));
    }
    for (k, name) in NAMES.iter().enumerate() {
        b.push(
            VariableSpec::real(
                static_name(format!("model.{name}")),
                vr::MODEL + k as u32,
                Output,
                Discrete,
            )
            .initial(Initial::Calculated)
            .unit(UNITS[k])
            .describe("the value the inversion uses")
            .depends_on(&[]),
            Slot::Model(k),
        );
    }
    for (k, name) in NAMES.iter().enumerate() {
        b.push(
            VariableSpec::real(
                static_name(format!("from_estimate.{name}")),
                vr::FROM_ESTIMATE + k as u32,
                Output,
                Discrete,
            )
            .of_type(VarType::Boolean)
            .initial(Initial::Calculated)
            .describe("whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)")
            .depends_on(&[]),
            Slot::FromEstimate(k),
        );
    }
    debug_assert_eq!(NAMES.len(), N_DERIVATIVES);
    b.finish()
}

/// The FMU's variables, built once.
pub static VARIABLES: LazyLock<NnrfcVariables> = LazyLock::new(build);
