//! The estimator's signals, named as heli.fmu publishes them: the network inputs of thesis
//! 4.6 (ten states and the five control deltas), the eight identified channels, and the
//! derivatives of the parametrized model of thesis 4.5.6 with the channel and input each is
//! read from.

/// A measured signal: its variable name, unit and description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Signal {
    /// The variable name (as heli.fmu publishes it).
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Description.
    pub description: &'static str,
}

const fn signal(name: &'static str, unit: &'static str, description: &'static str) -> Signal {
    Signal {
        name,
        unit,
        description,
    }
}

/// The names of `signals`, in their order.
const fn names<const N: usize>(signals: [Signal; N]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = signals[i].name;
        i += 1;
    }
    out
}

/// Network inputs, in this order in every sample (SI units, radians).
pub const INPUT_SIGNALS: [Signal; 15] = [
    signal("u", "m/s", "body velocity u (sensed)"),
    signal("v", "m/s", "body velocity v (sensed)"),
    signal("w", "m/s", "body velocity w (sensed)"),
    signal("p", "rad/s", "roll rate p (sensed)"),
    signal("q", "rad/s", "pitch rate q (sensed)"),
    signal("r", "rad/s", "yaw rate r (sensed)"),
    signal("phi", "rad", "roll angle phi (sensed)"),
    signal("theta", "rad", "pitch angle theta (sensed)"),
    signal("a1", "rad", "longitudinal flapping a1 (sensed)"),
    signal("b1", "rad", "lateral flapping b1 (sensed)"),
    signal(
        "delta_lon",
        "rad",
        "longitudinal cyclic perturbation as commanded",
    ),
    signal(
        "delta_lat",
        "rad",
        "lateral cyclic perturbation as commanded",
    ),
    signal("delta_col", "rad", "collective perturbation as commanded"),
    signal("delta_ped", "rad", "pedal perturbation as commanded"),
    signal("delta_thr", "1", "throttle perturbation as commanded"),
];

/// Their names.
pub const INPUTS: [&str; 15] = names(INPUT_SIGNALS);

/// Number of network inputs.
pub const N_INPUTS: usize = INPUTS.len();

/// Index of the yaw rate in [`INPUTS`].
pub const R: usize = input("r");

/// Index of the longitudinal flapping a1 in [`INPUTS`].
pub const A1: usize = input("a1");

/// Index of the lateral flapping b1 in [`INPUTS`].
pub const B1: usize = input("b1");

/// Index of the first control delta in [`INPUTS`].
pub const FIRST_CONTROL: usize = 10;

/// Identified channels (outputs), one network each.
pub const CHANNEL_SIGNALS: [Signal; 8] = [
    signal("ax", "m/s2", "body acceleration u' (sensed)"),
    signal("ay", "m/s2", "body acceleration v' (sensed)"),
    signal("az", "m/s2", "body acceleration w' (sensed)"),
    signal("p_dot", "rad/s2", "roll acceleration (sensed)"),
    signal("q_dot", "rad/s2", "pitch acceleration (sensed)"),
    signal("r_dot", "rad/s2", "yaw acceleration (sensed)"),
    signal("a1_dot", "rad/s", "longitudinal flapping rate (sensed)"),
    signal("b1_dot", "rad/s", "lateral flapping rate (sensed)"),
];

/// Their names.
pub const CHANNELS: [&str; 8] = names(CHANNEL_SIGNALS);

/// Number of channels.
pub const N_CHANNELS: usize = CHANNELS.len();

/// Index of a named input (compile-time tables only: an unknown name fails the build).
const fn input(name: &str) -> usize {
    let mut i = 0;
    while i < N_INPUTS {
        if str_eq(INPUTS[i], name) {
            return i;
        }
        i += 1;
    }
    panic!("unknown input");
}

/// Index of a named channel (compile-time tables only: an unknown name fails the build).
const fn channel(name: &str) -> usize {
    let mut i = 0;
    while i < N_CHANNELS {
        if str_eq(CHANNELS[i], name) {
            return i;
        }
        i += 1;
    }
    panic!("unknown channel");
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// A derivative: the change of a channel with one input, others held (thesis 4.5.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DerivativeSpec {
    /// Name, the thesis symbol (`ref.<name>` in heli.fmu).
    pub name: &'static str,
    /// Channel index.
    pub channel: usize,
    /// Input index.
    pub input: usize,
    /// SI unit.
    pub unit: &'static str,
}

const fn d(name: &'static str, ch: &str, inp: &str, unit: &'static str) -> DerivativeSpec {
    DerivativeSpec {
        name,
        channel: channel(ch),
        input: input(inp),
        unit,
    }
}

/// The estimated derivatives, in output order.
pub const DERIVATIVES: [DerivativeSpec; 19] = [
    d("X_u", "ax", "u", "1/s"),
    d("X_theta", "ax", "theta", "m/s2"),
    d("X_a1", "ax", "a1", "m/s2"),
    d("Y_v", "ay", "v", "1/s"),
    d("Y_phi", "ay", "phi", "m/s2"),
    d("Y_b1", "ay", "b1", "m/s2"),
    d("Z_w", "az", "w", "1/s"),
    d("Z_col", "az", "delta_col", "m/s2"),
    d("L_v", "p_dot", "v", "rad/(m.s)"),
    d("L_b1", "p_dot", "b1", "1/s2"),
    d("M_a1", "q_dot", "a1", "1/s2"),
    d("M_col", "q_dot", "delta_col", "1/s2"),
    d("N_r", "r_dot", "r", "1/s"),
    d("N_ped", "r_dot", "delta_ped", "1/s2"),
    d("N_thr", "r_dot", "delta_thr", "rad/s2"),
    d("A_a1", "a1_dot", "a1", "1/s"),
    d("A_lon", "a1_dot", "delta_lon", "1/s"),
    d("B_b1", "b1_dot", "b1", "1/s"),
    d("B_lat", "b1_dot", "delta_lat", "1/s"),
];

/// Number of derivatives.
pub const N_DERIVATIVES: usize = DERIVATIVES.len();

/// Index of a named derivative.
pub fn derivative(name: &str) -> Option<usize> {
    DERIVATIVES.iter().position(|d| d.name == name)
}
