//! Tail rotor in the main rotor's wake: wake factor, thrust with iterated inflow, fin
//! blockage, torque and moments (thesis 2.4.6).

use super::inflow::RotorDisc;
use crate::params::Params;

/// The main rotor wake intensity factor K_λ at the tail (eqs. 2.65-2.67).
///
/// The printed text gives K_λ = 0 in both limiting cases; the wake covers the tail fully
/// (K_λ = 1) once its skew passes g_f, as in Gavrilets et al. (2003).
pub fn wake_factor(p: &Params, u_a: f64, w_a: f64, v_induced: f64) -> f64 {
    let down = v_induced - w_a;
    if down <= 0.0 {
        return 0.0; // the wake does not go down past the rotor: no wake at the tail
    }
    let skew = u_a / down;
    let g_i = (p.l_tr - p.R_mr - p.R_tr) / p.h_tr;
    let g_f = (p.l_tr - p.R_mr + p.R_tr) / p.h_tr;
    if skew <= g_i {
        0.0
    } else if skew >= g_f {
        1.0
    } else {
        (skew - g_i) / (g_f - g_i)
    }
}

/// What the tail rotor sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TailRotorInput {
    /// Air-relative forward velocity u_a (m/s).
    pub u_a: f64,
    /// Air-relative side velocity at the tail rotor hub v_tr (m/s), eq. after 2.70.
    pub v_tr: f64,
    /// Air-relative vertical velocity at the tail w_tr (m/s), eq. 2.58.
    pub w_tr: f64,
    /// Main rotor speed Ω (rad/s); the tail turns at n_tr Ω.
    pub omega: f64,
    /// Tail rotor blade pitch δ_r (rad).
    pub pitch: f64,
}

/// Tail rotor results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TailRotorOutput {
    /// Side force Y_tr (N); positive blade pitch pushes the tail to the left (Y < 0).
    pub side_force: f64,
    /// Rolling moment L_tr (N m).
    pub roll_moment: f64,
    /// Yawing moment N_tr (N m).
    pub yaw_moment: f64,
    /// Aerodynamic torque on the tail rotor shaft Q_tr (N m).
    pub torque: f64,
    /// Induced velocity V_itr (m/s), blowing along +y.
    pub v_induced: f64,
    /// Thrust coefficient C_T^tr (1).
    pub ct: f64,
}

/// Thrust, torque and moments of the tail rotor.
pub fn tail_rotor(p: &Params, inp: &TailRotorInput) -> TailRotorOutput {
    let omega_tr = p.n_tr * inp.omega;
    let tip_speed = omega_tr * p.R_tr;
    let mu = (inp.u_a * inp.u_a + inp.w_tr * inp.w_tr).sqrt() / tip_speed; // eq. 2.69
    // Eq. 2.70. The thrust points to −y, so flow along +y comes through the disc against
    // the thrust; eq. 2.68 as printed has μ_tr where this μ_z belongs.
    let mu_z = inp.v_tr / tip_speed;
    let disc = RotorDisc {
        lift_slope: p.a_tr,
        solidity: p.sigma_tr(),
        ct_max: p.CTmax_tr,
        eta_w: p.eta_w,
    };
    let inflow = disc.solve(inp.pitch, mu, mu_z);
    let area = std::f64::consts::PI * p.R_tr * p.R_tr;
    let dynamic = p.rho * tip_speed * tip_speed * area;
    // Eq. 2.71 with the sign that makes positive pitch counter the main rotor torque.
    let side_force = -p.fin_blockage() * inflow.ct * dynamic;
    let cq = inflow.ct * (inflow.lambda0 - mu_z)
        + 0.125 * p.CD0_tr * p.sigma_tr() * (1.0 + 7.0 / 3.0 * mu * mu); // eq. 2.75
    TailRotorOutput {
        side_force,
        roll_moment: side_force * p.h_tr, // eq. 2.74
        yaw_moment: -side_force * p.l_tr, // eq. 2.73
        torque: cq * dynamic * p.R_tr,
        v_induced: inflow.lambda0 * tip_speed,
        ct: inflow.ct,
    }
}
