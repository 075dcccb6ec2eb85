//! Vertical fin with stall limit (thesis 2.4.4).

use crate::params::Params;
use crate::saturate::saturate;

/// Vertical fin results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinOutput {
    /// Side force Y_vf (N).
    pub side_force: f64,
    /// Rolling moment L_vf (N m), eq. 2.60.
    pub roll_moment: f64,
    /// Yawing moment N_vf (N m), eq. 2.59.
    pub yaw_moment: f64,
}

/// Fin force from the side velocity at the fin v_vf (eq. 2.56) and the axial speed V∞^tr
/// (eq. 2.57), both air-relative (m/s).
///
/// Eq. 2.55 with ρ/2 and the sign that opposes the sideslip; the magnitude is limited to
/// the flat-plate value ρ/2 S_vf (V∞² + v_vf²) when the fin stalls.
pub fn fin(p: &Params, v_vf: f64, v_axial: f64) -> FinOutput {
    let half_rho_s = 0.5 * p.rho * p.S_vf;
    let lift = -half_rho_s * (p.CLa_vf * v_axial + v_vf.abs()) * v_vf;
    let limit = half_rho_s * (v_axial * v_axial + v_vf * v_vf);
    let side_force = saturate(lift, -limit, limit);
    FinOutput {
        side_force,
        roll_moment: side_force * p.h_tr,
        yaw_moment: -side_force * p.l_tr,
    }
}
