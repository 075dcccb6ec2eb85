//! Dryden turbulence (thesis 2.4.9, after McLean 1990 and MIL-F-8785C): shaping filters
//! driven by seeded white noise, with the low-altitude scale lengths and intensities.

use serde::{Deserialize, Serialize};

const FEET_PER_METRE: f64 = 1.0 / 0.3048;

/// Number of filter states: u (1), v (2), w (2), filtered v̇_g and ẇ_g (1 each).
pub const TURBULENCE_STATES: usize = 7;

/// The filters for one flight condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Dryden {
    /// Intensities [σ_u, σ_v, σ_w] (m/s), eqs. 2.95-2.96.
    pub sigma: [f64; 3],
    /// Scale lengths [L_u, L_v, L_w] (m), eqs. 2.93-2.94.
    pub length: [f64; 3],
    /// Mean speed V0 of the frozen-field model (m/s).
    pub v0: f64,
    /// Time constant of the gust-rate filters 4b/(π V0) with b the rotor diameter (s).
    pub rate_lag: f64,
    /// Filter poles λ_i = V0 / L_i (1/s).
    lambda: [f64; 3],
    /// Filter gains √K_i (eqs. after 2.86).
    gain: [f64; 3],
}

impl Dryden {
    /// Filters for wind speed `w20` at 6 m (m/s), `altitude` (m), mean speed `v0` (m/s) and a
    /// vehicle of span `span` (m). The low-altitude formulas hold up to 1000 ft; the altitude
    /// is clamped to 10-1000 ft.
    pub fn new(w20: f64, altitude: f64, v0: f64, span: f64) -> Self {
        let h = (altitude * FEET_PER_METRE).clamp(10.0, 1000.0);
        let denom = 0.177 + 0.000823 * h;
        let l_uv = h / denom.powf(1.2) / FEET_PER_METRE;
        let l_w = h / FEET_PER_METRE;
        let sigma_w = 0.1 * w20;
        let sigma_uv = sigma_w / denom.powf(0.4);
        let sigma = [sigma_uv, sigma_uv, sigma_w];
        let length = [l_uv, l_uv, l_w];
        let pi = std::f64::consts::PI;
        let k = [
            2.0 * v0 * sigma[0] * sigma[0] / (length[0] * pi),
            3.0 * v0 * sigma[1] * sigma[1] / (length[1] * pi),
            3.0 * v0 * sigma[2] * sigma[2] / (length[2] * pi),
        ];
        Self {
            sigma,
            length,
            v0,
            rate_lag: 4.0 * span / (pi * v0),
            lambda: [v0 / length[0], v0 / length[1], v0 / length[2]],
            gain: [k[0].sqrt(), k[1].sqrt(), k[2].sqrt()],
        }
    }

    /// Whether the turbulence is off (calm air).
    pub fn is_calm(&self) -> bool {
        self.sigma.iter().all(|s| *s == 0.0)
    }

    /// Filter rates for white noise `eta` = [η_u, η_v, η_w] of two-sided intensity π, so
    /// that the outputs have the variances σ² (eqs. 2.84-2.90).
    pub fn rates(&self, x: &[f64], eta: [f64; 3], dx: &mut [f64]) {
        let [lu, lv, lw] = self.lambda;
        let [gu, gv, gw] = self.gain;
        // u: G_u = √K_u / (s + λ_u)
        dx[0] = -lu * x[0] + gu * eta[0];
        // v, w: G = √K (s + β) / (s + λ)², controllable canonical form, β = λ/√3
        dx[1] = x[2];
        dx[2] = -lv * lv * x[1] - 2.0 * lv * x[2] + eta[1];
        dx[3] = x[4];
        dx[4] = -lw * lw * x[3] - 2.0 * lw * x[4] + eta[2];
        let v_g_dot = gv * (lv / 3f64.sqrt() * dx[1] + dx[2]);
        let w_g_dot = gw * (lw / 3f64.sqrt() * dx[3] + dx[4]);
        // Gust rates of eqs. 2.91-2.92, low-passed as in MIL-F-8785C.
        dx[5] = (v_g_dot - x[5]) / self.rate_lag;
        dx[6] = (w_g_dot - x[6]) / self.rate_lag;
    }

    /// A draw from the stationary distribution of the filter states, so the gusts have their
    /// full intensity from the start (for η of intensity π: var x_u = σ_u², and for the
    /// critically damped pairs var x1 = π/(4λ³), var x2 = π/(4λ), uncorrelated). The
    /// gust-rate filters start at rest.
    pub fn stationary_state(
        &self,
        rng: &mut [crate::rng::Gaussian; 3],
    ) -> [f64; TURBULENCE_STATES] {
        let pi = std::f64::consts::PI;
        let [_, lv, lw] = self.lambda;
        let mut x = [0.0; TURBULENCE_STATES];
        if self.is_calm() {
            return x;
        }
        x[0] = self.sigma[0] * rng[0].sample();
        x[1] = (pi / (4.0 * lv.powi(3))).sqrt() * rng[1].sample();
        x[2] = (pi / (4.0 * lv)).sqrt() * rng[1].sample();
        x[3] = (pi / (4.0 * lw.powi(3))).sqrt() * rng[2].sample();
        x[4] = (pi / (4.0 * lw)).sqrt() * rng[2].sample();
        x
    }

    /// The gusts at filter state `x` (functions of the states only).
    pub fn output(&self, x: &[f64]) -> TurbulenceOutput {
        let [_, lv, lw] = self.lambda;
        let [_, gv, gw] = self.gain;
        TurbulenceOutput {
            gust: [
                x[0],
                gv * (lv / 3f64.sqrt() * x[1] + x[2]),
                gw * (lw / 3f64.sqrt() * x[3] + x[4]),
            ],
            r_g: x[5] / self.v0,
            q_g: x[6] / self.v0,
        }
    }
}

/// Gust velocities in body axes and gust rates.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TurbulenceOutput {
    /// [u_g, v_g, w_g] (m/s).
    pub gust: [f64; 3],
    /// q_g (rad/s).
    pub q_g: f64,
    /// r_g (rad/s).
    pub r_g: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Gaussian;

    #[test]
    fn light_turbulence_at_30_m_has_the_thesis_intensities() {
        let d = Dryden::new(7.6, 30.0, 10.0, 1.55);
        assert!((d.sigma[2] - 0.76).abs() < 1e-12);
        // h = 98.4 ft: σ_u = σ_w / (0.177 + 0.000823 h)^0.4
        let h_ft: f64 = 30.0 / 0.3048;
        assert!((d.sigma[0] - 0.76 / (0.177 + 0.000823 * h_ft).powf(0.4)).abs() < 1e-12);
        assert!((d.length[2] - 30.0).abs() < 1e-9);
    }

    #[test]
    fn simulated_gusts_have_the_specified_standard_deviations() {
        let d = Dryden::new(15.3, 30.0, 10.0, 1.55);
        let mut g = [
            Gaussian::new(3, 0),
            Gaussian::new(3, 1),
            Gaussian::new(3, 2),
        ];
        let h: f64 = 0.01;
        let mut x = [0.0; TURBULENCE_STATES];
        let mut sum2 = [0.0; 3];
        let n = 400_000; // 4000 s, about 90 correlation times L_u/V of the slowest filter
        for k in 0..n {
            let scale = (std::f64::consts::PI / h).sqrt();
            let eta = [
                g[0].sample() * scale,
                g[1].sample() * scale,
                g[2].sample() * scale,
            ];
            // RK4 with the noise held over the step, as the plant integrates it.
            let mut k1 = [0.0; TURBULENCE_STATES];
            let mut k2 = k1;
            let mut k3 = k1;
            let mut k4 = k1;
            let add = |a: &[f64; TURBULENCE_STATES], b: &[f64; TURBULENCE_STATES], s: f64| {
                let mut o = *a;
                for i in 0..TURBULENCE_STATES {
                    o[i] += s * b[i];
                }
                o
            };
            d.rates(&x, eta, &mut k1);
            d.rates(&add(&x, &k1, h / 2.0), eta, &mut k2);
            d.rates(&add(&x, &k2, h / 2.0), eta, &mut k3);
            d.rates(&add(&x, &k3, h), eta, &mut k4);
            for i in 0..TURBULENCE_STATES {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            if k > 10_000 {
                let o = d.output(&x);
                for (s, g) in sum2.iter_mut().zip(o.gust) {
                    *s += g * g;
                }
            }
        }
        for (i, s) in sum2.iter().enumerate() {
            let sd = (s / (n - 10_001) as f64).sqrt();
            // ~90 independent correlation times: a 15% band is about 2 standard errors.
            assert!(
                (sd / d.sigma[i] - 1.0).abs() < 0.15,
                "axis {i}: {sd} vs {}",
                d.sigma[i]
            );
        }
    }
}
