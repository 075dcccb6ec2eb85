//! Rigid-body equations of motion in body axes (thesis 2.3.1, eqs. 2.3-2.4 expanded).

/// Mass, principal moments of inertia and gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass m (kg).
    pub m: f64,
    /// Principal moments of inertia [I_xx, I_yy, I_zz] (kg m²).
    pub inertia: [f64; 3],
    /// Gravitational acceleration g (m/s²).
    pub g: f64,
}

/// [u̇, v̇, ẇ] and [ṗ, q̇, ṙ] from body velocities, rates, attitude and the external force
/// (gravity excluded) and moment. Gravity in v̇ is g sinφ cosθ (the thesis prints
/// g sinθ cosφ, which is not a component of the gravity vector in body axes).
pub fn rigid_body_rates(
    mp: &MassProperties,
    velocity: [f64; 3],
    rates: [f64; 3],
    phi: f64,
    theta: f64,
    force: [f64; 3],
    moment: [f64; 3],
) -> ([f64; 3], [f64; 3]) {
    let [u, v, w] = velocity;
    let [p, q, r] = rates;
    let [ixx, iyy, izz] = mp.inertia;
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let g = mp.g;
    let m = mp.m;
    (
        [
            v * r - q * w - g * st + force[0] / m,
            w * p - u * r + g * sf * ct + force[1] / m,
            u * q - v * p + g * cf * ct + force[2] / m,
        ],
        [
            (q * r * (iyy - izz) + moment[0]) / ixx,
            (p * r * (izz - ixx) + moment[1]) / iyy,
            (p * q * (ixx - iyy) + moment[2]) / izz,
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{apply_transposed, earth_to_body, euler_rates};

    const MP: MassProperties = MassProperties {
        m: 8.2,
        inertia: [0.18, 0.34, 0.28],
        g: 9.81,
    };

    /// State: u v w p q r φ θ ψ x y z; RK4 with zero external force and moment.
    fn free_flight(mut s: [f64; 12], h: f64, steps: usize) -> Vec<[f64; 12]> {
        let f = |s: &[f64; 12]| {
            let (dv, dw) = rigid_body_rates(
                &MP,
                [s[0], s[1], s[2]],
                [s[3], s[4], s[5]],
                s[6],
                s[7],
                [0.0; 3],
                [0.0; 3],
            );
            let e = euler_rates(s[6], s[7], s[3], s[4], s[5]);
            let ned = apply_transposed(&earth_to_body(s[6], s[7], s[8]), [s[0], s[1], s[2]]);
            [
                dv[0], dv[1], dv[2], dw[0], dw[1], dw[2], e[0], e[1], e[2], ned[0], ned[1], ned[2],
            ]
        };
        let mut out = vec![s];
        for _ in 0..steps {
            let add = |a: &[f64; 12], b: &[f64; 12], k: f64| {
                let mut o = *a;
                for i in 0..12 {
                    o[i] += k * b[i];
                }
                o
            };
            let k1 = f(&s);
            let k2 = f(&add(&s, &k1, h / 2.0));
            let k3 = f(&add(&s, &k2, h / 2.0));
            let k4 = f(&add(&s, &k3, h));
            for i in 0..12 {
                s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            out.push(s);
        }
        out
    }

    #[test]
    fn torque_free_body_conserves_kinetic_energy_and_angular_momentum_in_earth_axes() {
        // A tumbling body (rates about all axes) with no moment: |I ω| and ½ ωᵀ I ω are
        // invariants, and so is the angular momentum vector in Earth axes.
        let start = [0.0, 0.0, 0.0, 1.0, 0.5, -0.8, 0.1, 0.2, 0.3, 0.0, 0.0, 0.0];
        let traj = free_flight(start, 1e-3, 3000);
        let invariants = |s: &[f64; 12]| {
            let [ixx, iyy, izz] = MP.inertia;
            let hb = [ixx * s[3], iyy * s[4], izz * s[5]];
            let energy = 0.5 * (ixx * s[3] * s[3] + iyy * s[4] * s[4] + izz * s[5] * s[5]);
            (
                apply_transposed(&earth_to_body(s[6], s[7], s[8]), hb),
                energy,
            )
        };
        let (h0, e0) = invariants(&traj[0]);
        for s in &traj {
            let (h, e) = invariants(s);
            assert!((e - e0).abs() < 1e-9 * e0, "energy drift {}", e - e0);
            for i in 0..3 {
                assert!(
                    (h[i] - h0[i]).abs() < 1e-7,
                    "momentum component {i}: {} vs {}",
                    h[i],
                    h0[i]
                );
            }
        }
    }

    #[test]
    fn free_fall_conserves_mechanical_energy_and_accelerates_at_g() {
        // Gravity only, tilted and rotating: ½|V|² − g z_E is constant (z down), and the
        // Earth-frame velocity grows by g t downwards.
        let start = [
            3.0, -1.0, 0.5, 0.2, -0.1, 0.3, 0.2, -0.3, 1.0, 0.0, 0.0, 0.0,
        ];
        let traj = free_flight(start, 1e-3, 2000);
        let energy = |s: &[f64; 12]| 0.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) - MP.g * s[11];
        let e0 = energy(&traj[0]);
        for s in &traj {
            assert!(
                (energy(s) - e0).abs() < 1e-8,
                "energy drift {}",
                energy(s) - e0
            );
        }
        let ned =
            |s: &[f64; 12]| apply_transposed(&earth_to_body(s[6], s[7], s[8]), [s[0], s[1], s[2]]);
        let (v0, v1) = (ned(&traj[0]), ned(&traj[2000]));
        assert!((v1[2] - v0[2] - MP.g * 2.0).abs() < 1e-8);
        assert!((v1[0] - v0[0]).abs() < 1e-8 && (v1[1] - v0[1]).abs() < 1e-8);
    }
}
