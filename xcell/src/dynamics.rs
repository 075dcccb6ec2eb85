//! The equations of motion: one function sums the forces and moments of every component
//! (thesis 2.3.1) and the other wires servos, gyro and governor around it.

use serde::{Deserialize, Serialize};

use crate::aero::fin::fin;
use crate::aero::fuselage::fuselage_force;
use crate::aero::main_rotor::{MainRotorInput, main_rotor};
use crate::aero::stabilizer::stabilizer;
use crate::aero::tail_rotor::{TailRotorInput, tail_rotor, wake_factor};
use crate::engine::{engine_torque, governor_integrator_rate, governor_throttle, rotor_speed_rate};
use crate::frames::{apply_transposed, earth_to_body, euler_rates};
use crate::params::Params;
use crate::rigid_body::{MassProperties, rigid_body_rates};
use crate::servo::{S9402, S9450, SERVO_STATES};
use crate::state::*;
use crate::yaw_gyro::YawGyro;

/// Rates of the airframe states and everything computed on the way.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Airframe {
    /// [u̇, v̇, ẇ] (m/s²), body axes.
    pub velocity_rates: [f64; 3],
    /// [ṗ, q̇, ṙ] (rad/s²).
    pub rate_rates: [f64; 3],
    /// [ȧ1, ḃ1] (rad/s).
    pub flap_rates: [f64; 2],
    /// Ω̇ (rad/s²).
    pub omega_rate: f64,
    /// Total aerodynamic and propulsive force [X, Y, Z] (N), body axes, gravity excluded.
    pub force: [f64; 3],
    /// Total moment [L, M, N] (N m), engine torque reaction included in N.
    pub moment: [f64; 3],
    /// Main rotor thrust T (N).
    pub thrust: f64,
    /// Main rotor thrust coefficient C_T (1).
    pub ct: f64,
    /// Whether C_T is at C_Tmax.
    pub ct_limited: bool,
    /// Main rotor inflow ratio λ0 (1).
    pub lambda0: f64,
    /// Main rotor induced velocity V_imr (m/s).
    pub v_induced: f64,
    /// Main rotor torque Q_mr (N m).
    pub main_torque: f64,
    /// Tail rotor side force Y_tr (N).
    pub tail_force: f64,
    /// Tail rotor torque Q_tr (N m).
    pub tail_torque: f64,
    /// Engine torque at the main rotor shaft Q_e (N m).
    pub engine_torque: f64,
    /// Engine shaft power Q_e Ω (W).
    pub engine_power: f64,
    /// Fuselage force [X, Y, Z] (N).
    pub fuselage_force: [f64; 3],
    /// Stabilizer vertical force Z_ht (N).
    pub stabilizer_force: f64,
    /// Fin side force Y_vf (N).
    pub fin_force: f64,
    /// Main rotor wake factor at the tail K_λ (1).
    pub wake_factor: f64,
    /// Air speed |V_air| at the c.g. (m/s).
    pub airspeed: f64,
}

/// The airframe states the forces depend on.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyState {
    /// Body velocities [u, v, w] (m/s).
    pub velocity: [f64; 3],
    /// Body rates [p, q, r] (rad/s).
    pub rates: [f64; 3],
    /// Roll angle φ (rad).
    pub phi: f64,
    /// Pitch angle θ (rad).
    pub theta: f64,
    /// Flapping [a1, b1] (rad).
    pub flapping: [f64; 2],
    /// Rotor speed Ω (rad/s).
    pub omega: f64,
}

impl BodyState {
    /// The airframe part of a plant state vector.
    pub fn of(x: &PlantState) -> Self {
        Self {
            velocity: [x[U], x[V], x[W]],
            rates: [x[P], x[Q], x[R]],
            phi: x[PHI],
            theta: x[THETA],
            flapping: [x[A1], x[B1]],
            omega: x[OMEGA],
        }
    }
}

/// Forces, moments and airframe rates for given actuator positions (thesis 2.3-2.4).
///
/// This is the model the trim solves and the reduced linearization differentiates.
pub fn airframe(
    p: &Params,
    s: &BodyState,
    act: &Actuators,
    faults: &Faults,
    wind: &Wind,
) -> Airframe {
    let [u, v, w] = s.velocity;
    let [pr, qr, rr] = s.rates;
    let [u_a, v_a, w_a] = [u - wind.body[0], v - wind.body[1], w - wind.body[2]];
    let omega = s.omega.max(1.0);

    let mr = main_rotor(
        p,
        &MainRotorInput {
            air_velocity: [u_a, v_a, w_a],
            p: pr,
            q: qr,
            omega,
            collective: act.col,
            lon: act.lon,
            lat: act.lat,
            a1: s.flapping[0],
            b1: s.flapping[1],
            hub_stiffness_factor: faults.hub_stiffness,
        },
    );
    let fus = fuselage_force(p, [u_a, v_a, w_a], mr.v_induced);
    let k_lambda = wake_factor(p, u_a, w_a, mr.v_induced);

    // Air at the tail: the gust field is met l/V0 later there (q_g, r_g).
    let w_tail_air = w - (wind.body[2] - p.l_ht * wind.q_g);
    let v_tail_air = v - (wind.body[1] - p.l_tr * wind.r_g);
    let w_ht = w_tail_air + p.l_ht * qr - k_lambda * mr.v_induced; // eq. 2.61
    let ht = stabilizer(p, u_a, w_ht);

    let w_tr = w - (wind.body[2] - p.l_tr * wind.q_g) + p.l_tr * qr - k_lambda * mr.v_induced; // eq. 2.58
    let v_tr = v_tail_air - p.l_tr * rr + p.h_tr * pr;
    let tr = tail_rotor(
        p,
        &TailRotorInput {
            u_a,
            v_tr,
            w_tr,
            omega,
            pitch: act.tail,
        },
    );
    // Eq. 2.56; the fin shares the tail rotor's position, so its side velocity carries the
    // same h_tr p term as v_tr (omitted in the printed equation).
    let v_vf = v_tail_air - p.eps_vf_tr * tr.v_induced - p.l_tr * rr + p.h_tr * pr;
    let v_axial = (u_a * u_a + w_tr * w_tr).sqrt(); // eq. 2.57
    let vf = fin(p, v_vf, v_axial);

    let q_e = engine_torque(p, act.throttle, omega, faults.engine_power);

    let force = [
        mr.force[0] + fus[0],
        mr.force[1] + fus[1] + tr.side_force + vf.side_force,
        mr.force[2] + fus[2] + ht.force_z,
    ];
    let moment = [
        mr.moment[0] + vf.roll_moment + tr.roll_moment,
        mr.moment[1] + ht.pitch_moment,
        vf.yaw_moment + tr.yaw_moment - q_e,
    ];

    let mass = MassProperties {
        m: p.m,
        inertia: [p.Ixx, p.Iyy, p.Izz],
        g: p.g,
    };
    let (velocity_rates, rate_rates) =
        rigid_body_rates(&mass, s.velocity, s.rates, s.phi, s.theta, force, moment);
    let omega_rate = rotor_speed_rate(p, q_e, mr.torque, tr.torque, rate_rates[2]);

    Airframe {
        velocity_rates,
        rate_rates,
        flap_rates: mr.flap_rates,
        omega_rate,
        force,
        moment,
        thrust: mr.thrust,
        ct: mr.ct,
        ct_limited: mr.ct_limited,
        lambda0: mr.lambda0,
        v_induced: mr.v_induced,
        main_torque: mr.torque,
        tail_force: tr.side_force,
        tail_torque: tr.torque,
        engine_torque: q_e,
        engine_power: q_e * omega,
        fuselage_force: fus,
        stabilizer_force: ht.force_z,
        fin_force: vf.side_force,
        wake_factor: k_lambda,
        airspeed: (u_a * u_a + v_a * v_a + w_a * w_a).sqrt(),
    }
}

/// The helicopter with its flight-control hardware: parameters, gyro and trim actuators.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Helicopter {
    /// Physical parameters.
    pub params: Params,
    /// Heading-lock gyro.
    pub gyro: YawGyro,
    /// Actuator positions at trim, around which the control perturbations act.
    pub trim: Actuators,
}

/// Servo commands and rotor-level actuator positions for a state and control input.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ActuatorChain {
    /// Servo commands [lon, lat, col, tail] (rad).
    pub commands: [f64; 4],
    /// Servo outputs and governed throttle: what the rotor sees.
    pub actuators: Actuators,
    /// Yaw gyro integrator rate (rad/s).
    pub gyro_rate: f64,
    /// Governor integrator rate (1/s).
    pub governor_rate: f64,
}

impl Helicopter {
    /// Servo commands, actuator positions and controller rates at state `x`.
    pub fn actuator_chain(&self, x: &PlantState, c: &Controls, f: &Faults) -> ActuatorChain {
        let (tail_delta, gyro_rate) = self.gyro.output(c.ped, x[R], x[GYRO]);
        let commands = [
            self.trim.lon + f.eff_lon * c.lon,
            self.trim.lat + f.eff_lat * c.lat,
            self.trim.col + f.eff_col * c.col,
            self.trim.tail + f.eff_ped * tail_delta,
        ];
        let throttle = governor_throttle(&self.params, self.trim.throttle, x[OMEGA], x[GOV], c.thr);
        let governor_rate = governor_integrator_rate(&self.params, x[OMEGA], throttle);
        ActuatorChain {
            commands,
            actuators: Actuators {
                lon: S9402.output(&x[SERVO_LON..SERVO_LON + SERVO_STATES]),
                lat: S9402.output(&x[SERVO_LAT..SERVO_LAT + SERVO_STATES]),
                col: S9402.output(&x[SERVO_COL..SERVO_COL + SERVO_STATES]),
                tail: S9450.output(&x[SERVO_TAIL..SERVO_TAIL + SERVO_STATES]),
                throttle,
            },
            gyro_rate,
            governor_rate,
        }
    }

    /// The full plant derivative ẋ = f(x, controls, faults, wind); returns the airframe data.
    pub fn derivatives(
        &self,
        x: &PlantState,
        c: &Controls,
        f: &Faults,
        wind: &Wind,
        dx: &mut PlantState,
    ) -> Airframe {
        let chain = self.actuator_chain(x, c, f);
        let body = BodyState::of(x);
        let af = airframe(&self.params, &body, &chain.actuators, f, wind);
        dx[U] = af.velocity_rates[0];
        dx[V] = af.velocity_rates[1];
        dx[W] = af.velocity_rates[2];
        dx[P] = af.rate_rates[0];
        dx[Q] = af.rate_rates[1];
        dx[R] = af.rate_rates[2];
        let [phi_dot, theta_dot, psi_dot] = euler_rates(x[PHI], x[THETA], x[P], x[Q], x[R]);
        dx[PHI] = phi_dot;
        dx[THETA] = theta_dot;
        dx[PSI] = psi_dot;
        // Position rates are L_BIᵀ (u, v, w); the printed x_E, y_E rows are misprinted.
        let l_bi = earth_to_body(x[PHI], x[THETA], x[PSI]);
        let ned = apply_transposed(&l_bi, [x[U], x[V], x[W]]);
        dx[XE] = ned[0];
        dx[YE] = ned[1];
        dx[ZE] = ned[2];
        dx[A1] = af.flap_rates[0];
        dx[B1] = af.flap_rates[1];
        dx[OMEGA] = af.omega_rate;
        dx[GOV] = chain.governor_rate;
        dx[GYRO] = chain.gyro_rate;
        let servos = [
            (SERVO_LON, S9402, chain.commands[0]),
            (SERVO_LAT, S9402, chain.commands[1]),
            (SERVO_COL, S9402, chain.commands[2]),
            (SERVO_TAIL, S9450, chain.commands[3]),
        ];
        for (at, servo, command) in servos {
            let (xs, dxs) = (&x[at..at + SERVO_STATES], &mut dx[at..at + SERVO_STATES]);
            servo.rates(xs, command, dxs);
        }
        af
    }
}
