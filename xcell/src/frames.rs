//! Body and Earth axes: the rotation L_BI of eq. 2.5 and the Euler-angle kinematics.

/// L_BI (eq. 2.5): coordinates in north-east-down axes to body axes, from (φ, θ, ψ) in rad.
pub fn earth_to_body(phi: f64, theta: f64, psi: f64) -> [[f64; 3]; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    [
        [ct * cp, ct * sp, -st],
        [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
        [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
    ]
}

/// `m v`.
pub fn apply(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// `mᵀ v`: body coordinates to north-east-down.
pub fn apply_transposed(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// Euler angle rates [φ̇, θ̇, ψ̇] (rad/s) from body rates p, q, r.
pub fn euler_rates(phi: f64, theta: f64, p: f64, q: f64, r: f64) -> [f64; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let inner = q * sf + r * cf;
    [p + inner * st / ct, q * cf - r * sf, inner / ct]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_is_orthonormal_and_matches_gravity_components() {
        let (phi, theta, psi) = (0.3, -0.2, 1.1);
        let m = earth_to_body(phi, theta, psi);
        for i in 0..3 {
            for j in 0..3 {
                let dot: f64 = (0..3).map(|k| m[i][k] * m[j][k]).sum();
                assert!((dot - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
        // Gravity in body axes: (−sinθ, sinφ cosθ, cosφ cosθ) g — the v̇ term of the
        // thesis (printed g sinθ cosφ) is a misprint of the second component.
        let g = apply(&m, [0.0, 0.0, 1.0]);
        assert!((g[0] + theta.sin()).abs() < 1e-15);
        assert!((g[1] - phi.sin() * theta.cos()).abs() < 1e-15);
        assert!((g[2] - phi.cos() * theta.cos()).abs() < 1e-15);
        let back = apply_transposed(&m, apply(&m, [1.0, 2.0, 3.0]));
        assert!((back[1] - 2.0).abs() < 1e-14);
    }
}
