//! Main rotor: thrust with iterated inflow, torque, tip-path-plane flapping and the forces
//! and moments it puts on the fuselage (thesis 2.4.1, Gavrilets et al. 2003).

use super::inflow::RotorDisc;
use crate::params::Params;

/// What the main rotor sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainRotorInput {
    /// Air-relative body velocities at the c.g. u_a, v_a, w_a (m/s).
    pub air_velocity: [f64; 3],
    /// Body roll and pitch rates p, q (rad/s).
    pub p: f64,
    /// Body pitch rate (rad/s).
    pub q: f64,
    /// Rotor speed Ω (rad/s).
    pub omega: f64,
    /// Collective blade pitch θ0 = δ_col (rad).
    pub collective: f64,
    /// Longitudinal cyclic δ_lon at the rotor (rad).
    pub lon: f64,
    /// Lateral cyclic δ_lat at the rotor (rad).
    pub lat: f64,
    /// Longitudinal flapping a1 (rad), positive tilting the disc back.
    pub a1: f64,
    /// Lateral flapping b1 (rad), positive tilting the disc to the right.
    pub b1: f64,
    /// Hub stiffness multiplier (1 healthy; the hub-stiffness fault).
    pub hub_stiffness_factor: f64,
}

/// Main rotor results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainRotorOutput {
    /// Thrust T (N), along −z of the tip-path plane.
    pub thrust: f64,
    /// Aerodynamic torque Q_mr (N m) opposing the rotation.
    pub torque: f64,
    /// Thrust coefficient C_T (1).
    pub ct: f64,
    /// Whether C_T is at its limit.
    pub ct_limited: bool,
    /// Inflow ratio λ0 (1).
    pub lambda0: f64,
    /// Induced velocity V_imr = λ0 Ω R (m/s), downwards.
    pub v_induced: f64,
    /// Advance ratio μ (1).
    pub mu: f64,
    /// Force on the c.g. [X, Y, Z] (N), body axes.
    pub force: [f64; 3],
    /// Moment [L, M, N] (N m), body axes (N is carried by the engine torque term).
    pub moment: [f64; 2],
    /// Flapping rates [ȧ1, ḃ1] (rad/s).
    pub flap_rates: [f64; 2],
}

/// The rotor disc of the main rotor for the inflow solver.
pub fn main_disc(p: &Params) -> RotorDisc {
    RotorDisc {
        lift_slope: p.a_mr,
        solidity: p.sigma_mr(),
        ct_max: p.CTmax_mr,
        eta_w: p.eta_w,
    }
}

/// Thrust, torque, flapping dynamics, forces and moments of the main rotor.
pub fn main_rotor(p: &Params, inp: &MainRotorInput) -> MainRotorOutput {
    let [u_a, v_a, w_a] = inp.air_velocity;
    let omega = inp.omega;
    let tip_speed = omega * p.R_mr;
    let mu = (u_a * u_a + v_a * v_a).sqrt() / tip_speed; // eq. 2.25
    let mu_z = w_a / tip_speed; // eq. 2.26
    let disc = main_disc(p);
    let inflow = disc.solve(inp.collective, mu, mu_z);
    let area = std::f64::consts::PI * p.R_mr * p.R_mr;
    let dynamic = p.rho * tip_speed * tip_speed * area;
    let thrust = inflow.ct * dynamic; // eq. 2.21
    let sigma = p.sigma_mr();
    // Torque coefficient, eq. 2.28 (eq. 2.49 as printed inverts the coefficient; this is
    // the dimensional form of 2.28, Gavrilets et al. 2003).
    let cq = inflow.ct * (inflow.lambda0 - mu_z)
        + 0.125 * p.CD0_mr * sigma * (1.0 + 7.0 / 3.0 * mu * mu);
    let torque = cq * dynamic * p.R_mr;

    // Flapping, eqs. 2.33-2.40. Signs follow the physics the thesis states ("both cause the
    // rotor to flap away from the incoming air"): with a1 positive tilting the disc back and
    // b1 to the right, forward speed raises a1 and sideward speed lowers b1. The printed
    // equations carry the opposite sign on both dihedral terms.
    let tau_e = p.tau_e(omega);
    let speed_ratio = omega / p.Omega_nom;
    let a_lon = p.A_lon_nom * speed_ratio * speed_ratio; // eq. 2.37
    let b_lat = p.B_lat_nom * speed_ratio * speed_ratio; // eq. 2.36
    let da1_dmu = 2.0 * p.K_mu * (4.0 * inp.collective / 3.0 - inflow.lambda0); // eq. 2.38
    let db1_dmuv = -da1_dmu; // eq. 2.39
    let da1_dmuz = p.K_mu * 16.0 * mu * mu / ((1.0 - 0.5 * mu * mu) * (8.0 * mu + p.a_mr * sigma)); // eq. 2.40
    let a1_dot = -inp.q - inp.a1 / tau_e
        + (da1_dmu * u_a / tip_speed + da1_dmuz * w_a / tip_speed) / tau_e
        + a_lon / tau_e * inp.lon;
    let b1_dot =
        -inp.p - inp.b1 / tau_e + db1_dmuv * v_a / tip_speed / tau_e + b_lat / tau_e * inp.lat;

    // Forces and moments, eqs. 2.43-2.47.
    let spring = p.K_beta * inp.hub_stiffness_factor + thrust * p.h_mr;
    MainRotorOutput {
        thrust,
        torque,
        ct: inflow.ct,
        ct_limited: inflow.ct_limited,
        lambda0: inflow.lambda0,
        v_induced: inflow.lambda0 * tip_speed,
        mu,
        force: [-thrust * inp.a1, thrust * inp.b1, -thrust],
        moment: [spring * inp.b1, spring * inp.a1],
        flap_rates: [a1_dot, b1_dot],
    }
}
