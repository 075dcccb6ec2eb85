//! Joint solution of uniform inflow and thrust coefficient (thesis eqs. 2.22 and 2.23).
//!
//! Momentum theory gives λ0 = C_T / (2 η_w √(μ² + (λ0 − μ_z)²)) and blade-element theory
//! C_T = a σ / 2 · (θ0 (1/3 + μ²/2) + (μ_z − λ0)/2), clipped to ±C_Tmax. Both hold at once
//! where g(λ) = 2 η_w λ √(μ² + (λ − μ_z)²) − C_T(λ) vanishes. g is continuous and goes from
//! −∞ to +∞, so a root always exists; it is bracketed and found by safeguarded Newton
//! iteration to machine precision (not a fixed number of iterations), at hover, in fast
//! forward flight and in the rotor's own wake alike.

use crate::saturate::saturate;

/// The rotor properties the inflow solution depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorDisc {
    /// Blade lift curve slope a (1/rad).
    pub lift_slope: f64,
    /// Solidity σ (1).
    pub solidity: f64,
    /// Largest |C_T| the rotor can produce (blade stall), C_Tmax (1).
    pub ct_max: f64,
    /// Wake coefficient η_w (1).
    pub eta_w: f64,
}

/// A converged inflow and thrust coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inflow {
    /// Induced inflow ratio λ0 = v_i / (Ω R), positive through the disc against the thrust.
    pub lambda0: f64,
    /// Thrust coefficient C_T (1), within ±C_Tmax.
    pub ct: f64,
    /// Whether the thrust limit is active.
    pub ct_limited: bool,
    /// Newton or bisection iterations used.
    pub iterations: u32,
}

/// Absolute tolerance on λ0 at which the iteration stops.
const LAMBDA_TOLERANCE: f64 = 1e-15;
/// Iteration cap; bisection alone reaches the tolerance in well under this.
const MAX_ITERATIONS: u32 = 200;

impl RotorDisc {
    /// The clipped thrust coefficient for inflow λ, and whether the clip is active.
    fn thrust_coefficient(&self, c0: f64, lambda: f64) -> (f64, bool) {
        let ct = c0 - 0.25 * self.lift_slope * self.solidity * lambda;
        if ct > self.ct_max {
            (self.ct_max, true)
        } else if ct < -self.ct_max {
            (-self.ct_max, true)
        } else {
            (ct, false)
        }
    }

    /// g(λ) and its derivative.
    fn residual(&self, c0: f64, mu: f64, mu_z: f64, lambda: f64) -> (f64, f64) {
        let d = lambda - mu_z;
        let s = (mu * mu + d * d).sqrt();
        let (ct, limited) = self.thrust_coefficient(c0, lambda);
        let g = 2.0 * self.eta_w * lambda * s - ct;
        let dct = if limited {
            0.0
        } else {
            -0.25 * self.lift_slope * self.solidity
        };
        let ds = if s > 0.0 { lambda * d / s } else { 0.0 };
        (g, 2.0 * self.eta_w * (s + ds) - dct)
    }

    /// Solves for λ0 and C_T at collective θ0 (rad), advance ratio μ ≥ 0 and normal flow
    /// ratio μ_z (positive when the air comes up through the disc against the thrust).
    pub fn solve(&self, theta0: f64, mu: f64, mu_z: f64) -> Inflow {
        let a_sigma = self.lift_slope * self.solidity;
        let c0 = 0.5 * a_sigma * (theta0 * (1.0 / 3.0 + 0.5 * mu * mu) + 0.5 * mu_z);
        // First guess: hover momentum theory corrected for edgewise flow.
        let ct_guess = saturate(c0, -self.ct_max, self.ct_max);
        let hover = ct_guess.signum() * (ct_guess.abs() / (2.0 * self.eta_w)).sqrt();
        let guess = ct_guess
            / (2.0 * self.eta_w * (mu * mu + hover * hover).sqrt().max(1e-6) + 0.25 * a_sigma);

        let g = |l: f64| self.residual(c0, mu, mu_z, l);
        let (mut lo, mut hi);
        let mut iterations = 0;
        let g0 = g(guess).0;
        let mut step = guess.abs().max(0.01);
        if g0 > 0.0 {
            hi = guess;
            lo = guess - step;
            while g(lo).0 > 0.0 && iterations < MAX_ITERATIONS {
                step *= 2.0;
                lo = guess - step;
                iterations += 1;
            }
        } else {
            lo = guess;
            hi = guess + step;
            while g(hi).0 < 0.0 && iterations < MAX_ITERATIONS {
                step *= 2.0;
                hi = guess + step;
                iterations += 1;
            }
        }
        let mut lambda = saturate(guess, lo, hi);
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            let (r, dr) = g(lambda);
            if r == 0.0 {
                break;
            }
            if r > 0.0 {
                hi = lambda;
            } else {
                lo = lambda;
            }
            let newton = lambda - r / dr;
            let next = if dr > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let change = (next - lambda).abs();
            lambda = next;
            if change <= LAMBDA_TOLERANCE || hi - lo <= LAMBDA_TOLERANCE {
                break;
            }
        }
        let (ct, ct_limited) = self.thrust_coefficient(c0, lambda);
        Inflow {
            lambda0: lambda,
            ct,
            ct_limited,
            iterations,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAIN: RotorDisc = RotorDisc {
        lift_slope: 5.5,
        solidity: 0.047_64,
        ct_max: 0.0055,
        eta_w: 0.9,
    };

    fn check(theta0: f64, mu: f64, mu_z: f64) -> Inflow {
        let s = MAIN.solve(theta0, mu, mu_z);
        let momentum = 2.0 * MAIN.eta_w * s.lambda0 * (mu * mu + (s.lambda0 - mu_z).powi(2)).sqrt();
        assert!(
            (momentum - s.ct).abs() < 1e-14,
            "momentum {momentum} vs C_T {}",
            s.ct
        );
        let (blade, _) = MAIN.thrust_coefficient(
            0.5 * 5.5 * 0.047_64 * (theta0 * (1.0 / 3.0 + 0.5 * mu * mu) + 0.5 * mu_z),
            s.lambda0,
        );
        assert_eq!(blade, s.ct);
        assert!(s.iterations < 60, "{} iterations", s.iterations);
        s
    }

    #[test]
    fn hover_inflow_matches_momentum_theory() {
        let s = check(0.1, 0.0, 0.0);
        assert!((s.lambda0 - (s.ct / (2.0 * 0.9)).sqrt()).abs() < 1e-12);
        assert!(s.lambda0 > 0.03 && s.lambda0 < 0.04, "λ0 = {}", s.lambda0);
    }

    #[test]
    fn converges_from_hover_to_25_mps_climb_descent_and_negative_pitch() {
        for &mu in &[0.0, 0.01, 0.05, 0.1, 0.15, 0.2] {
            for &mu_z in &[-0.05, -0.01, 0.0, 0.01, 0.03, 0.08] {
                for &theta0 in &[-0.1, 0.0, 0.05, 0.1, 0.2, 0.3] {
                    check(theta0, mu, mu_z);
                }
            }
        }
    }

    #[test]
    fn thrust_is_limited_at_high_collective() {
        let s = check(0.5, 0.0, 0.0);
        assert!(s.ct_limited);
        assert_eq!(s.ct, 0.0055);
    }

    #[test]
    fn inflow_falls_with_forward_speed() {
        let hover = check(0.1, 0.0, 0.0).lambda0;
        let fast = check(0.1, 0.15, 0.0).lambda0;
        assert!(fast < 0.5 * hover, "{fast} vs {hover}");
    }
}
