//! Equation-error least squares on the moving window, with standard errors corrected for
//! coloured residuals (Morelli and Klein, "Accuracy of aerodynamic model parameters
//! estimated from flight test data", J. Guidance, Control and Dynamics 20(1), 1997; first
//! as AIAA 95-3499): the interval behind every `.ci95` the estimator publishes.
//!
//! For one channel y and the regressors X of the window (the inputs active in it, each
//! centred and scaled; an intercept for absolute values), θ = (XᵀX)⁻¹ Xᵀ y. Each estimate
//! θ_i = c_iᵀ y is a weighted sum of the samples, c_i the i-th row of (XᵀX)⁻¹ Xᵀ, so with
//! residuals v whose autocorrelation is R(l),
//!
//! Var θ_i = Σ_k Σ_j c_ik c_ij R(k − j) = R(0) Σ_k c_ik² + 2 Σ_{l≥1} R(l) Σ_k c_ik c_i,k+l,
//!
//! which reduces to the textbook σ² (XᵀX)⁻¹_ii when the residuals are white. In flight data
//! they are not (turbulence, unmodelled dynamics, the window's own smoothing), and the white
//! formula then understates the error by a large factor; the correction is what makes an
//! interval hold the true value as often as it claims. The sum runs over every lag of the
//! window (the biased autocorrelation estimate tapers the long lags; truncating them, e.g.
//! to a quarter of the window, would be cheaper and has not been measured).
//!
//! The colour correction is the costly part (a sum over every lag for the residuals and for
//! each regressor's weights, O(n²) each). Its ratio to the white variance changes slowly, with
//! the spectra of the residuals and of the regressors over the window, so a caller may hold
//! it between refreshes ([`Colour`]): a held fit scales the present white variance, which is
//! recomputed every time, by the ratio last measured on the same regressor set.
//!
//! Collinear regressors (closed-loop data, where the cyclic follows the states) give large
//! standard errors, not wrong confident ones: the Cholesky factorization reports a pivot
//! that vanishes against its column, and that coefficient's error is infinite.

use crate::lanes::{dot, lag_products};
use crate::signals::N_INPUTS;

/// Most regressors: every input and an intercept.
pub const MAX_REGRESSORS: usize = N_INPUTS + 1;
/// A pivot smaller than this fraction of its diagonal entry marks a regressor as collinear
/// with those before it.
const COLLINEAR: f64 = 1e-10;

/// The fit of one channel: coefficient and standard error per input (`None` for inputs not
/// in the regression).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// dy/dx_i per input, in the inputs' own units.
    pub slope: [Option<f64>; N_INPUTS],
    /// Its standard error, coloured-residual corrected (infinite when not identifiable).
    pub standard_error: [f64; N_INPUTS],
    /// The two-sided 95% quantile each standard error is multiplied by: Student's t at the
    /// effective degrees of freedom of its estimate (the samples over the variance
    /// inflation the colour causes, less the regressors), 1.96 when the residuals are
    /// white and the window long.
    pub quantile: [f64; N_INPUTS],
    /// RMS of the residuals.
    pub residual_rms: f64,
    /// Each input's share of the channel: |slope| × the regressor's RMS over the channel's
    /// RMS (how much of what the window shows this derivative explains).
    pub contribution: [f64; N_INPUTS],
    /// Each input's variance inflation factor 1/(1 − R²), R² of the regressor on the
    /// others: 1 for a regressor independent of the rest, large when the window cannot
    /// separate it from them (closed-loop feedback, a state that follows another).
    pub inflation: [f64; N_INPUTS],
    /// Each slope's first-order errors-in-variables correction for the regressor noise
    /// given to [`EquationError::set_noise`]: (XᵀX)⁻¹ D θ̂, to be added to the slope (0
    /// without noise).
    pub noise_correction: [f64; N_INPUTS],
}

/// One channel's colour correction held between refreshes: per input the ratio of the
/// coloured-residual variance of its estimate to the white one (at least 1; 0 where not yet
/// measured), and the regressor set it was measured on.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Colour {
    /// Coloured over white variance per input (0: not measured on this regressor set).
    pub ratio: [f64; N_INPUTS],
    /// [`EquationError::key`] of the regressors the ratios were measured on.
    pub key: u64,
}

/// Buffers for fits on up to `max_rows` samples (sized once: a fit allocates nothing).
///
/// Use: [`EquationError::factor`] the window's regressors once per step, then
/// [`EquationError::fit`] each channel on them (the channels share one regressor matrix,
/// so its Gram matrix and Cholesky factor are computed once).
#[derive(Debug, Clone)]
pub struct EquationError {
    max_rows: usize,
    /// Rows and regressors of the factored window (p = 0: nothing factored).
    rows: usize,
    p: usize,
    /// The factored regressor set: a bit per column's input (bit 15 the intercept) and the
    /// rows above them.
    key: u64,
    /// Regressors, column-major, scaled.
    columns: Vec<f64>,
    /// Which input each column is (`None`: the intercept).
    which: [Option<usize>; MAX_REGRESSORS],
    scale: [f64; MAX_REGRESSORS],
    gram: [[f64; MAX_REGRESSORS]; MAX_REGRESSORS],
    /// Lower Cholesky factor of `gram` on the usable columns.
    chol: [[f64; MAX_REGRESSORS]; MAX_REGRESSORS],
    /// Columns not collinear with those before them.
    usable: [bool; MAX_REGRESSORS],
    /// The fitted values, then the residuals.
    residuals: Vec<f64>,
    weights: Vec<f64>,
    autocorrelation: Vec<f64>,
    /// Per regressor, once computed for the factored window: z = G⁻¹ e_a and the lag
    /// products Σ_k c_k c_{k+l} of its weights c = X z (every lag, `rows` values at
    /// a * max_rows). They depend on the regressors only, so the channels share them.
    z: [[f64; MAX_REGRESSORS]; MAX_REGRESSORS],
    lag_products: Vec<f64>,
    /// Which regressors have z, and which their lag products, for the factored window.
    solved: [bool; MAX_REGRESSORS],
    computed: [bool; MAX_REGRESSORS],
    /// The regressors' noise energy over the window, D = rows × each scaled column's noise
    /// variance (zero unless [`EquationError::set_noise`] gave it).
    noise: [f64; MAX_REGRESSORS],
}

impl EquationError {
    /// Buffers for windows of up to `max_rows` samples.
    pub fn new(max_rows: usize) -> Self {
        Self {
            max_rows,
            rows: 0,
            p: 0,
            key: 0,
            columns: vec![0.0; max_rows * MAX_REGRESSORS],
            which: [None; MAX_REGRESSORS],
            scale: [1.0; MAX_REGRESSORS],
            gram: [[0.0; MAX_REGRESSORS]; MAX_REGRESSORS],
            chol: [[0.0; MAX_REGRESSORS]; MAX_REGRESSORS],
            usable: [true; MAX_REGRESSORS],
            residuals: vec![0.0; max_rows],
            weights: vec![0.0; max_rows],
            autocorrelation: vec![0.0; max_rows],
            z: [[0.0; MAX_REGRESSORS]; MAX_REGRESSORS],
            lag_products: vec![0.0; max_rows * MAX_REGRESSORS],
            solved: [false; MAX_REGRESSORS],
            computed: [false; MAX_REGRESSORS],
            noise: [0.0; MAX_REGRESSORS],
        }
    }

    /// Takes the regressors of the next fits: the inputs `active` of the row-major samples
    /// `x` (`N_INPUTS` per row, `rows` rows), with an intercept when `intercept`; false
    /// (and every following fit `None`) when there are no more rows than regressors.
    #[allow(clippy::needless_range_loop)] // matrix indices, as the algebra reads
    pub fn factor(&mut self, x: &[f64], rows: usize, active: &[usize], intercept: bool) -> bool {
        let rows = rows.min(self.max_rows);
        let p = active.len().min(N_INPUTS) + usize::from(intercept);
        if rows <= p + 2 || p == 0 {
            self.p = 0;
            return false;
        }
        // Columns: the intercept (1), then each active input as measured (the intercept
        // absorbs the means), scaled to unit RMS for the factorization.
        let mut k = 0;
        if intercept {
            self.which[k] = None;
            self.scale[k] = 1.0;
            self.columns[..rows].fill(1.0);
            k += 1;
        }
        for &i in active.iter().take(N_INPUTS) {
            let col = &mut self.columns[k * rows..(k + 1) * rows];
            for (r, c) in col.iter_mut().enumerate() {
                *c = x[r * N_INPUTS + i];
            }
            let rms = (dot(col, col) / rows as f64).sqrt();
            let s = if rms > 0.0 && rms.is_finite() {
                1.0 / rms
            } else {
                1.0
            };
            col.iter_mut().for_each(|c| *c *= s);
            self.which[k] = Some(i);
            self.scale[k] = s;
            k += 1;
        }
        for a in 0..p {
            for b in 0..=a {
                let v = dot(self.column(a, rows), self.column(b, rows));
                self.gram[a][b] = v;
                self.gram[b][a] = v;
            }
        }
        for a in 0..p {
            self.usable[a] = true;
            for b in 0..=a {
                let mut s = self.gram[a][b];
                for m in 0..b {
                    s -= self.chol[a][m] * self.chol[b][m];
                }
                if a == b {
                    if s <= COLLINEAR * self.gram[a][a].max(f64::MIN_POSITIVE) || !s.is_finite() {
                        // Collinear with the columns before: drop it from the fit.
                        self.usable[a] = false;
                        self.chol[a][a] = 0.0;
                    } else {
                        self.chol[a][a] = s.sqrt();
                    }
                } else if self.usable[b] && self.chol[b][b] > 0.0 {
                    self.chol[a][b] = s / self.chol[b][b];
                } else {
                    self.chol[a][b] = 0.0;
                }
            }
        }
        self.rows = rows;
        self.p = p;
        self.key = self.which[..p]
            .iter()
            .fold((rows as u64) << 16, |key, w| key | (1 << w.unwrap_or(15)));
        self.solved = [false; MAX_REGRESSORS];
        self.computed = [false; MAX_REGRESSORS];
        self.noise = [0.0; MAX_REGRESSORS];
        true
    }

    /// Gives the noise in the factored regressors: per input, the variance of its noise in
    /// one row (in the input's units; 0 for an input taken as exact). Least squares on
    /// noisy regressors is biased: E\[XᵀX\] = X₀ᵀX₀ + D while E\[Xᵀy\] = X₀ᵀX₀ θ, so to first
    /// order θ̂ ≈ θ − (XᵀX)⁻¹ D θ and the fits then carry (XᵀX)⁻¹ D θ̂ as each slope's
    /// correction (Söderström, "Errors-in-variables methods in system identification",
    /// Automatica 43, 2007). Through the regressors' correlation the noise of one moves the
    /// others' slopes too: in closed loop the cyclic follows the flapping.
    pub fn set_noise(&mut self, noise: &[f64; N_INPUTS]) {
        let rows = self.rows as f64;
        for (d, (which, scale)) in self
            .noise
            .iter_mut()
            .zip(self.which.iter().zip(&self.scale))
            .take(self.p)
        {
            *d = which.map_or(0.0, |i| rows * noise[i] * scale * scale);
        }
    }

    /// The regressor set of the last [`EquationError::factor`] (which inputs, whether an
    /// intercept, how many rows): a held [`Colour`] applies only to the same key.
    pub fn key(&self) -> u64 {
        self.key
    }

    /// Solves G z = e_a for regressor `a` (row a of G⁻¹), once per
    /// [`EquationError::factor`].
    fn solve_z(&mut self, a: usize) {
        if !self.solved[a] {
            let mut e = [0.0; MAX_REGRESSORS];
            e[a] = 1.0;
            self.z[a] = solve(&self.chol, &self.usable, self.p, &e);
            self.solved[a] = true;
        }
    }

    /// Computes regressor `a`'s z = G⁻¹ e_a and the lag products of its weights, once per
    /// [`EquationError::factor`].
    fn weight_lags(&mut self, a: usize) {
        let (rows, p) = (self.rows, self.p);
        if !self.computed[a] {
            // c_a = row a of G⁻¹ Xᵀ: solve G z = e_a, c = X z.
            self.solve_z(a);
            Self::combine(&self.columns, rows, &self.z[a][..p], &mut self.weights);
            let w = &self.weights[..rows];
            let out = &mut self.lag_products[a * self.max_rows..a * self.max_rows + rows];
            lag_products(w, out);
            self.computed[a] = true;
        }
    }

    /// Regressor column `a` of a window of `rows` samples.
    fn column(&self, a: usize, rows: usize) -> &[f64] {
        &self.columns[a * rows..(a + 1) * rows]
    }

    /// Writes Σ_a coefficient_a × column_a into `out` (`rows` values), summed in column
    /// order.
    fn combine(columns: &[f64], rows: usize, coefficients: &[f64], out: &mut [f64]) {
        let out = &mut out[..rows];
        out.fill(0.0);
        for (a, t) in coefficients.iter().enumerate() {
            let col = &columns[a * rows..(a + 1) * rows];
            for (o, c) in out.iter_mut().zip(col) {
                *o += t * c;
            }
        }
    }

    /// Fits `y` (one value per factored row) on the regressors of the last
    /// [`EquationError::factor`]; `None` when nothing is factored. Every regressor gets its
    /// slope; the standard error, quantile, contribution and inflation only the inputs
    /// marked in `judged`, the others keep their "not identifiable" values. The colour
    /// correction of a judged input is measured (the costly part: a sum over every lag) when
    /// `refresh`, when `colour` was measured on other regressors or not yet for that input,
    /// and stored in `colour`; otherwise its held ratio scales the present white variance.
    #[allow(clippy::needless_range_loop)] // regressor indices, as the algebra reads
    pub fn fit(
        &mut self,
        y: &[f64],
        judged: &[bool; N_INPUTS],
        colour: &mut Colour,
        refresh: bool,
    ) -> Option<Fit> {
        let (rows, p) = (self.rows, self.p);
        if p == 0 || y.len() < rows {
            return None;
        }
        let y = &y[..rows];
        // θ = G⁻¹ Xᵀ y on the usable columns (dropped ones held at zero).
        let mut xty = [0.0; MAX_REGRESSORS];
        for (a, v) in xty.iter_mut().enumerate().take(p) {
            *v = dot(self.column(a, rows), y);
        }
        let theta = solve(&self.chol, &self.usable, p, &xty);
        let mut d_theta = [0.0; MAX_REGRESSORS];
        for (v, (d, t)) in d_theta
            .iter_mut()
            .zip(self.noise.iter().zip(&theta))
            .take(p)
        {
            *v = d * t;
        }
        let correction = solve(&self.chol, &self.usable, p, &d_theta);
        Self::combine(&self.columns, rows, &theta[..p], &mut self.residuals);
        for (v, target) in self.residuals[..rows].iter_mut().zip(y) {
            *v = target - *v;
        }
        let residuals = &self.residuals[..rows];
        let ss = dot(residuals, residuals);
        let dof = rows
            .saturating_sub(self.usable[..p].iter().filter(|u| **u).count())
            .max(1);
        let lags = rows - 1;
        if refresh || colour.key != self.key {
            *colour = Colour {
                ratio: [0.0; N_INPUTS],
                key: self.key,
            };
        }
        // R(l) with the degrees-of-freedom correction at lag 0, the biased estimate beyond;
        // beyond lag 0 only when a colour correction is to be measured.
        let measure =
            |input: Option<usize>| input.is_some_and(|i| judged[i] && colour.ratio[i] == 0.0);
        let all_lags = (0..p).any(|a| self.usable[a] && measure(self.which[a]));
        let measured = &mut self.autocorrelation[..=if all_lags { lags } else { 0 }];
        lag_products(residuals, measured);
        for (l, r) in measured.iter_mut().enumerate() {
            *r /= if l == 0 { dof as f64 } else { rows as f64 };
        }
        let mut out = Fit {
            slope: [None; N_INPUTS],
            standard_error: [f64::INFINITY; N_INPUTS],
            quantile: [f64::INFINITY; N_INPUTS],
            residual_rms: (ss / rows as f64).sqrt(),
            contribution: [0.0; N_INPUTS],
            inflation: [f64::INFINITY; N_INPUTS],
            noise_correction: [0.0; N_INPUTS],
        };
        let y_rms = (dot(y, y) / rows as f64).sqrt();
        for a in 0..p {
            let Some(input) = self.which[a] else {
                continue;
            };
            if !self.usable[a] {
                out.slope[input] = Some(0.0);
                continue;
            }
            out.slope[input] = Some(theta[a] * self.scale[a]);
            out.noise_correction[input] = correction[a] * self.scale[a];
            if !judged[input] {
                continue;
            }
            let var = if colour.ratio[input] == 0.0 {
                self.weight_lags(a);
                let lag_products = &self.lag_products[a * self.max_rows..a * self.max_rows + rows];
                let white = lag_products[0] * self.autocorrelation[0];
                let mut coloured = white;
                for (r, products) in self.autocorrelation[1..=lags]
                    .iter()
                    .zip(&lag_products[1..=lags])
                {
                    coloured += 2.0 * r * products;
                }
                let var = coloured.max(white);
                colour.ratio[input] = if white > 0.0 { var / white } else { 1.0 };
                var
            } else {
                // Σ_k c_k² = zᵀ G z = z_a: the white variance without the weights.
                self.solve_z(a);
                colour.ratio[input] * self.z[a][a] * self.autocorrelation[0]
            };
            let za = self.z[a][a];
            out.standard_error[input] = var.sqrt() * self.scale[a];
            // (G⁻¹)_aa G_aa: the inflation of the scaled regressor's variance (with the
            // intercept in the fit, of the centred one).
            out.inflation[input] = za * self.gram[a][a];
            // The scaled regressor has unit RMS: its slope is its contribution.
            out.contribution[input] = if y_rms > 0.0 {
                theta[a].abs() / y_rms
            } else {
                0.0
            };
            // Effective samples: the window over the inflation the colour causes.
            let effective = rows as f64 / colour.ratio[input];
            out.quantile[input] = t_975(effective - p as f64);
        }
        Some(out)
    }
}

/// Student's t two-sided 95% quantile for `dof` degrees of freedom (Cornish–Fisher
/// expansion about 1.96, within 0.3% from 3 degrees on; exact values below).
pub fn t_975(dof: f64) -> f64 {
    if dof.is_nan() || dof < 1.0 {
        return 12.706;
    }
    if dof < 2.0 {
        return 12.706 + (4.303 - 12.706) * (dof - 1.0);
    }
    if dof < 3.0 {
        return 4.303 + (3.182 - 4.303) * (dof - 2.0);
    }
    let z: f64 = 1.959_964;
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * dof)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * dof * dof)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * dof.powi(3))
}

/// Solves L Lᵀ z = b on the usable columns (the others are zero).
#[allow(clippy::needless_range_loop)] // matrix indices, as the algebra reads
fn solve(
    chol: &[[f64; MAX_REGRESSORS]; MAX_REGRESSORS],
    usable: &[bool; MAX_REGRESSORS],
    p: usize,
    b: &[f64; MAX_REGRESSORS],
) -> [f64; MAX_REGRESSORS] {
    let mut w = [0.0; MAX_REGRESSORS];
    for a in 0..p {
        if !usable[a] {
            continue;
        }
        let mut s = b[a];
        for m in 0..a {
            s -= chol[a][m] * w[m];
        }
        w[a] = s / chol[a][a];
    }
    let mut z = [0.0; MAX_REGRESSORS];
    for a in (0..p).rev() {
        if !usable[a] {
            continue;
        }
        let mut s = w[a];
        for m in a + 1..p {
            s -= chol[m][a] * z[m];
        }
        z[a] = s / chol[a][a];
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic pseudo-random sequence in (−1, 1).
    fn noise(seed: u64, n: usize) -> Vec<f64> {
        let mut s = seed | 1;
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s % 2_000_001) as f64 / 1_000_000.0 - 1.0
            })
            .collect()
    }

    fn sample(rows: usize, f: impl Fn(usize, usize) -> f64) -> Vec<f64> {
        let mut x = vec![0.0; rows * N_INPUTS];
        for r in 0..rows {
            for i in 0..N_INPUTS {
                x[r * N_INPUTS + i] = f(r, i);
            }
        }
        x
    }

    /// y = 2 x₀ + x₁ with x₁ following x₀ (the cyclic following the flapping in closed
    /// loop) and x₀ measured with noise: least squares attenuates the slope of x₀ and moves
    /// x₁'s to make up for it; the first-order correction for the known noise takes both
    /// most of the way back, and without noise there is none.
    #[test]
    fn the_noise_correction_undoes_most_of_the_errors_in_variables_bias() {
        let rows = 400;
        let sigma = 0.1;
        let n = noise(7, rows);
        let m = noise(11, rows);
        let e = noise(13, rows);
        let truth = |r: usize| (r as f64 * 0.07).sin();
        let x = sample(rows, |r, i| match i {
            0 => truth(r) + sigma * 3f64.sqrt() * n[r],
            1 => 0.8 * truth(r) + 0.3 * m[r],
            _ => 0.0,
        });
        let y: Vec<f64> = (0..rows)
            .map(|r| 2.0 * truth(r) + (0.8 * truth(r) + 0.3 * m[r]) + 1e-3 * e[r])
            .collect();
        let mut ee = EquationError::new(rows);
        let plain = ee.fit_window(&x, rows, &[0, 1], &y, false).expect("fit");
        assert_eq!(
            plain.noise_correction[0], 0.0,
            "no noise given, no correction"
        );
        ee.factor(&x, rows, &[0, 1], false);
        let mut variance = [0.0; N_INPUTS];
        // Uniform on (−√3σ, √3σ): variance σ².
        variance[0] = sigma * sigma;
        ee.set_noise(&variance);
        let fit = ee
            .fit(&y, &[true; N_INPUTS], &mut Colour::default(), true)
            .expect("fit");
        let slope = |i: usize| fit.slope[i].expect("slope");
        let before = [(slope(0) - 2.0).abs(), (slope(1) - 1.0).abs()];
        let after = [
            (slope(0) + fit.noise_correction[0] - 2.0).abs(),
            (slope(1) + fit.noise_correction[1] - 1.0).abs(),
        ];
        assert!(before[0] > 0.1, "the noise biases the fit: {before:?}");
        for i in 0..2 {
            assert!(
                after[i] < 0.5 * before[i],
                "input {i}: {before:?} -> {after:?}"
            );
        }
    }

    impl EquationError {
        /// Factors and fits in one call, every input judged.
        fn fit_window(
            &mut self,
            x: &[f64],
            rows: usize,
            active: &[usize],
            y: &[f64],
            intercept: bool,
        ) -> Option<Fit> {
            self.factor(x, rows, active, intercept);
            self.fit(y, &[true; N_INPUTS], &mut Colour::default(), true)
        }
    }

    #[test]
    fn the_t_quantile_is_students() {
        for (dof, t) in [
            (3.0, 3.182),
            (5.0, 2.571),
            (10.0, 2.228),
            (30.0, 2.042),
            (1e6, 1.960),
        ] {
            assert!((t_975(dof) - t).abs() < 0.01 * t, "{dof}: {}", t_975(dof));
        }
    }

    #[test]
    fn an_exact_linear_map_is_recovered_with_no_error() {
        let rows = 120;
        let x = sample(rows, |r, i| {
            ((r * (i + 3)) as f64 * 0.37).sin() + 0.1 * i as f64
        });
        let y: Vec<f64> = (0..rows)
            .map(|r| 2.0 + 3.0 * x[r * N_INPUTS] - 0.5 * x[r * N_INPUTS + 4])
            .collect();
        let mut ee = EquationError::new(rows);
        let fit = ee.fit_window(&x, rows, &[0, 4], &y, true).expect("a fit");
        assert!((fit.slope[0].expect("slope") - 3.0).abs() < 1e-9);
        assert!((fit.slope[4].expect("slope") + 0.5).abs() < 1e-9);
        assert!(fit.standard_error[0] < 1e-6 && fit.residual_rms < 1e-9);
        assert!(fit.slope[1].is_none());
    }

    #[test]
    fn a_collinear_regressor_is_unidentifiable_not_confident() {
        let rows = 100;
        // Input 1 is twice input 0: only their sum is identifiable.
        let x = sample(rows, |r, i| match i {
            0 => (r as f64 * 0.3).sin(),
            1 => 2.0 * (r as f64 * 0.3).sin(),
            _ => (r as f64 * 0.11 * (i + 1) as f64).cos(),
        });
        let y: Vec<f64> = (0..rows)
            .map(|r| x[r * N_INPUTS] + x[r * N_INPUTS + 2])
            .collect();
        let mut ee = EquationError::new(rows);
        let fit = ee
            .fit_window(&x, rows, &[0, 1, 2], &y, false)
            .expect("a fit");
        assert!(fit.standard_error[1].is_infinite() || fit.slope[1] == Some(0.0));
        assert!((fit.slope[2].expect("slope") - 1.0).abs() < 1e-9);
    }

    /// A held colour correction on the window it was measured on gives the measured interval;
    /// on other regressors it is measured again, not carried over.
    #[test]
    fn a_held_colour_correction_applies_only_to_its_own_regressors() {
        let rows = 150;
        let (u, v, e) = (noise(3, rows), noise(5, rows), noise(7, rows));
        let mut slow = 0.0;
        let x = sample(rows, |r, i| match i {
            0 => u[r],
            1 => v[r],
            _ => 0.0,
        });
        let y: Vec<f64> = (0..rows)
            .map(|r| {
                slow = 0.9 * slow + e[r];
                2.0 * u[r] - v[r] + 0.2 * slow
            })
            .collect();
        let mut ee = EquationError::new(rows);
        let mut colour = Colour::default();
        ee.factor(&x, rows, &[0, 1], false);
        let measured = ee
            .fit(&y, &[true; N_INPUTS], &mut colour, true)
            .expect("fit");
        assert!(colour.ratio[0] > 1.0 && colour.key == ee.key());
        let held = ee
            .fit(&y, &[true; N_INPUTS], &mut colour, false)
            .expect("fit");
        for i in [0, 1] {
            let (a, b) = (measured.standard_error[i], held.standard_error[i]);
            assert!(
                (a - b).abs() <= 1e-9 * a,
                "input {i}: {a} measured, {b} held"
            );
            assert_eq!(measured.quantile[i], held.quantile[i]);
        }
        // Input 1 alone: another key, so the ratio of input 0 is not used and input 1's is
        // measured on the new regression.
        let fresh = {
            let mut own = Colour::default();
            ee.factor(&x, rows, &[1], false);
            ee.fit(&y, &[true; N_INPUTS], &mut own, true).expect("fit")
        };
        let reused = ee
            .fit(&y, &[true; N_INPUTS], &mut colour, false)
            .expect("fit");
        assert_eq!(colour.ratio[0], 0.0);
        assert_eq!(fresh.standard_error[1], reused.standard_error[1]);
    }

    /// White noise: the interval is the textbook one and holds the truth about 95% of the
    /// time; coloured noise (a slow random walk): the corrected interval still does, where
    /// the white formula's holds it far less often.
    #[test]
    fn the_corrected_interval_holds_the_truth_as_often_as_it_claims() {
        let rows = 150;
        let mut ee = EquationError::new(rows);
        let (mut white_hits, mut coloured_hits, mut naive_hits) = (0, 0, 0);
        let trials = 400;
        for t in 0..trials {
            let u = noise(11 + t as u64, rows);
            let x = sample(rows, |r, i| if i == 0 { u[r] } else { 0.0 });
            let e = noise(1000 + t as u64, rows);
            let y_white: Vec<f64> = (0..rows).map(|r| 1.5 * u[r] + 0.3 * e[r]).collect();
            let fit = ee.fit_window(&x, rows, &[0], &y_white, true).expect("fit");
            if (fit.slope[0].expect("slope") - 1.5).abs() <= fit.quantile[0] * fit.standard_error[0]
            {
                white_hits += 1;
            }
            // A slowly varying input and residual: AR(1) with 0.8 (about 17 effective
            // samples in the window; with 0.95, about 4, the corrected interval holds the
            // truth 85% of the time and the white one 38%).
            let (mut a, mut b) = (0.0, 0.0);
            let slow: Vec<(f64, f64)> = (0..rows)
                .map(|r| {
                    a = 0.8 * a + u[r];
                    b = 0.8 * b + e[r];
                    (a, b)
                })
                .collect();
            let xs = sample(rows, |r, i| if i == 0 { slow[r].0 } else { 0.0 });
            let ys: Vec<f64> = slow.iter().map(|(a, b)| 1.5 * a + 0.3 * b).collect();
            let fit = ee.fit_window(&xs, rows, &[0], &ys, true).expect("fit");
            let err = (fit.slope[0].expect("slope") - 1.5).abs();
            if err <= fit.quantile[0] * fit.standard_error[0] {
                coloured_hits += 1;
            }
            // The white formula on the same data: R(0) Σ c² only.
            let white_se = {
                let w = &ee.weights[..rows];
                (w.iter().map(|c| c * c).sum::<f64>() * ee.autocorrelation[0]).sqrt() * ee.scale[1]
            };
            if err <= 1.96 * white_se {
                naive_hits += 1;
            }
        }
        let share = |h: usize| h as f64 / trials as f64;
        assert!(
            (0.92..=0.98).contains(&share(white_hits)),
            "white {}",
            share(white_hits)
        );
        assert!(
            share(coloured_hits) >= 0.9,
            "coloured {} naive {}",
            share(coloured_hits),
            share(naive_hits)
        );
        assert!(
            share(naive_hits) < share(coloured_hits) - 0.1,
            "naive {}",
            share(naive_hits)
        );
    }
}
