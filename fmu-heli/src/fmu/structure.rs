//! What each output and state derivative of heli.fmu depends on directly: the
//! `ModelStructure` of its model description, declared from the physics. A test measures
//! every dependency by perturbation and fails on one not declared here.

use fmi2_export::static_names;

/// The steady wind inputs.
const WIND: &[&str] = &["wind_N", "wind_E", "wind_D"];
/// The air velocity at the c.g. in body axes: body velocity and the wind rotated by attitude.
const AIR: &[&str] = &[
    "truth.u",
    "truth.v",
    "truth.w",
    "truth.phi",
    "truth.theta",
    "truth.psi",
];
/// The main rotor's thrust, inflow and torque: air velocity, rotor speed, collective.
const MAIN_ROTOR: &[&str] = &["Omega", "servo.col.x1", "servo.col.z"];
/// The body rates the tail rotor and fin see beyond the c.g. velocity.
const RATES: &[&str] = &["truth.p", "truth.q", "truth.r"];
/// The tail rotor's pitch (servo output).
const TAIL_SERVO: &[&str] = &["servo.tail.x1", "servo.tail.z"];
/// The engine: throttle perturbation, power fault, rotor speed and the governor.
const ENGINE: &[&str] = &[
    "delta_thr",
    "fault_engine_power",
    "Omega",
    "governor.integrator",
];
fn join(groups: &[&[&'static str]]) -> &'static [&'static str] {
    let mut names: Vec<&'static str> = Vec::new();
    for g in groups {
        for n in *g {
            if !names.contains(n) {
                names.push(n);
            }
        }
    }
    static_names(names)
}

/// The inputs and states the rate of the state named `state` depends on (the state's
/// variable name: `truth.u`, `Omega`, `servo.lat.x2`, ...).
pub fn rate_dependencies(state: &str) -> &'static [&'static str] {
    match state {
        "truth.u" => join(&[WIND, AIR, MAIN_ROTOR, &["truth.q", "truth.r", "truth.a1"]]),
        "truth.v" => join(&[WIND, AIR, MAIN_ROTOR, RATES, TAIL_SERVO, &["truth.b1"]]),
        "truth.w" => join(&[WIND, AIR, MAIN_ROTOR, &["truth.p", "truth.q"]]),
        // The hub spring moves the roll and pitch moments.
        "truth.p" => join(&[
            WIND,
            AIR,
            MAIN_ROTOR,
            RATES,
            TAIL_SERVO,
            &["truth.b1", "fault_hub_stiffness"],
        ]),
        "truth.q" => join(&[
            WIND,
            AIR,
            MAIN_ROTOR,
            RATES,
            &["truth.a1", "fault_hub_stiffness"],
        ]),
        // Yaw and rotor speed: the main rotor torque against the engine, the tail rotor.
        "truth.r" | "Omega" => join(&[WIND, AIR, MAIN_ROTOR, RATES, TAIL_SERVO, ENGINE]),
        "truth.phi" => &["truth.phi", "truth.theta", "truth.p", "truth.q", "truth.r"],
        "truth.theta" => &["truth.phi", "truth.q", "truth.r"],
        "truth.psi" => &["truth.phi", "truth.theta", "truth.q", "truth.r"],
        "x_E" | "y_E" => AIR,
        "z_E" => &["truth.u", "truth.v", "truth.w", "truth.phi", "truth.theta"],
        "truth.a1" => join(&[
            WIND,
            AIR,
            MAIN_ROTOR,
            &["truth.q", "truth.a1", "servo.lon.x1", "servo.lon.z"],
        ]),
        "truth.b1" => join(&[
            WIND,
            AIR,
            MAIN_ROTOR,
            &["truth.p", "truth.b1", "servo.lat.x1", "servo.lat.z"],
        ]),
        "governor.integrator" => &["Omega"],
        "gyro.integrator" => &["delta_ped", "truth.r"],
        "servo.tail.x2" => &[
            "delta_ped",
            "eff_ped",
            "truth.r",
            "gyro.integrator",
            "servo.tail.x1",
            "servo.tail.x2",
        ],
        other => servo_rate(other),
    }
}

/// The rates of the cyclic and collective servos (`servo.<axis>.<state>`): second order
/// from the effectiveness-scaled command, and a lag state `z` on the position.
fn servo_rate(state: &str) -> &'static [&'static str] {
    let Some((axis, which)) = state
        .strip_prefix("servo.")
        .and_then(|rest| rest.split_once('.'))
    else {
        return &[];
    };
    let s = |n: &str| fmi2_export::static_name(format!("servo.{axis}.{n}"));
    match which {
        "x1" => static_names(vec![s("x2")]),
        "z" => static_names(vec![s("x1"), s("z")]),
        "x2" => static_names(vec![
            fmi2_export::static_name(format!("delta_{axis}")),
            fmi2_export::static_name(format!("eff_{axis}")),
            s("x1"),
            s("x2"),
        ]),
        _ => &[],
    }
}

/// The inputs and states an output other than a state or a state rate depends on.
pub fn output_dependencies(name: &str) -> &'static [&'static str] {
    match name {
        "thrust" | "main_rotor.torque" | "inflow.lambda0" => join(&[WIND, AIR, MAIN_ROTOR]),
        "tail_rotor.thrust" => join(&[WIND, AIR, MAIN_ROTOR, RATES, TAIL_SERVO]),
        "engine.power" => ENGINE,
        "throttle" => &["delta_thr", "Omega", "governor.integrator"],
        "airspeed" => join(&[WIND, AIR]),
        "servo.lon" | "servo.lat" | "servo.col" | "servo.tail" => {
            let axis = name.trim_start_matches("servo.");
            static_names(vec![
                fmi2_export::static_name(format!("servo.{axis}.x1")),
                fmi2_export::static_name(format!("servo.{axis}.z")),
            ])
        }
        // Turbulence is its own filter state, not an FMI state (off in Model Exchange).
        _ => &[],
    }
}

/// The state whose rate a sensed acceleration is (`ax` is u', thesis 4.5.6), or whose value
/// a sensed state is: sensed signal `name` depends on what that state or rate depends on.
pub fn sensed_dependencies(name: &str) -> &'static [&'static str] {
    let rate_of = match name {
        "ax" => Some("truth.u"),
        "ay" => Some("truth.v"),
        "az" => Some("truth.w"),
        "p_dot" => Some("truth.p"),
        "q_dot" => Some("truth.q"),
        "r_dot" => Some("truth.r"),
        "a1_dot" => Some("truth.a1"),
        "b1_dot" => Some("truth.b1"),
        _ => None,
    };
    match rate_of {
        Some(state) => rate_dependencies(state),
        None => static_names(vec![fmi2_export::static_name(format!("truth.{name}"))]),
    }
}
