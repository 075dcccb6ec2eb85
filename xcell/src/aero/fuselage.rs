//! Fuselage drag in and out of the rotor downwash (thesis 2.4.3).

use crate::params::Params;

/// Fuselage force [X, Y, Z] (N) from the air-relative velocity and the main rotor downwash.
///
/// The fuselage sits in the downwash, so the air moves past it with (u_a, v_a, w_a − V_imr);
/// each component meets the drag of its effective area with the total speed V∞
/// (eqs. 2.52-2.54; ρ/2 as in Gavrilets et al. 2003, missing from the printed equations).
/// In hover this is the download; fast, it tends to flat-plate drag at the flight speed.
pub fn fuselage_force(p: &Params, air_velocity: [f64; 3], v_induced: f64) -> [f64; 3] {
    let [u_a, v_a, w_a] = air_velocity;
    let w_rel = w_a - v_induced;
    let v_inf = (u_a * u_a + v_a * v_a + w_rel * w_rel).sqrt();
    let q = 0.5 * p.rho * v_inf;
    [
        -q * p.S_x_fus * u_a,
        -q * p.S_y_fus * v_a,
        -q * p.S_z_fus * w_rel,
    ]
}
