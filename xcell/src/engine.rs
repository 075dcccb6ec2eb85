//! Engine, PI governor and rotor speed (thesis 2.4.2).

use crate::params::Params;

/// Throttle δ_t ∈ [0, 1] commanded by the governor around the trim throttle.
///
/// δ_t = δ_t,trim + K_p (Ω_nom − Ω) + x_gov + δ_thr, with the integrator x_gov
/// (ẋ_gov = K_i (Ω_nom − Ω)) zero at trim; δ_thr is the pilot's throttle perturbation.
pub fn governor_throttle(
    p: &Params,
    trim_throttle: f64,
    omega: f64,
    integrator: f64,
    pilot: f64,
) -> f64 {
    (trim_throttle + p.K_p * (p.Omega_nom - omega) + integrator + pilot).clamp(0.0, 1.0)
}

/// The governor integrator rate (1/s), held while the throttle is saturated in the same
/// direction (anti-windup).
pub fn governor_integrator_rate(p: &Params, omega: f64, throttle: f64) -> f64 {
    let rate = p.K_i * (p.Omega_nom - omega);
    if (throttle >= 1.0 && rate > 0.0) || (throttle <= 0.0 && rate < 0.0) {
        0.0
    } else {
        rate
    }
}

/// Engine torque at the main rotor shaft Q_e = P / Ω (N m), with P = P_idle + δ_t (P_max −
/// P_idle) and the engine power fault factor applied to P_max.
pub fn engine_torque(p: &Params, throttle: f64, omega: f64, power_factor: f64) -> f64 {
    let power = p.P_eng_idle + throttle * (p.P_eng_max * power_factor - p.P_eng_idle);
    power / omega.max(1.0)
}

/// Rotor speed rate Ω̇ (rad/s²), eq. 2.48, given the fuselage yaw acceleration ṙ.
///
/// The rotor turns clockwise seen from above (the −Q_e reaction in ṙ says so), so its
/// inertial speed is Ω + r and Ω̇ = −ṙ + (Q_e − Q_mr − n_tr Q_tr) / I_rot; eq. 2.48 prints +ṙ,
/// which breaks conservation of angular momentum of fuselage and rotor together.
pub fn rotor_speed_rate(p: &Params, q_engine: f64, q_main: f64, q_tail: f64, r_dot: f64) -> f64 {
    -r_dot + (q_engine - q_main - p.n_tr * q_tail) / p.I_rot()
}
