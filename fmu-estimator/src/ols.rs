//! Forward selection of regressors by orthogonal least squares (Chen, Cowan and Grant 1991;
//! thesis 4.5.2).
//!
//! The candidates p_j are orthogonalized one selection at a time by modified Gram-Schmidt
//! against the regressors already chosen; the next regressor is the candidate with the
//! largest error reduction ratio \[err\]_j = (w_j'd)^2 / (w_j'w_j d'd) (thesis 4.54). Columns
//! that must be in the model (the bias, say) are taken first whatever their ratio. A
//! candidate whose orthogonal remainder falls below `collinearity` of its own energy lies in
//! the span of the chosen ones: it is dropped, never divided by. Selection ends when the
//! mean square residual of the least-squares fit on the chosen columns reaches `goal`, at the
//! regressor limit, or when no candidate reduces the error. The weights follow by back
//! substitution through the unit upper-triangular A of P = W A (thesis 4.45).
//!
//! All storage is sized once for the largest problem ([`OlsWorkspace::new`]); a selection
//! allocates nothing.

/// Error reduction ratios below this are rounding, not information: a double carries about
/// 16 digits, and the bookkeeping of a selection loses a few.
pub const MIN_ERR: f64 = 1e-13;

/// Stopping rules of a selection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// Mean square residual at which selection ends (newrb's goal).
    pub goal: f64,
    /// Most regressors chosen, forced ones included.
    pub max_regressors: usize,
    /// Relative energy below which an orthogonalized candidate counts as collinear.
    pub collinearity: f64,
}

/// The outcome of a selection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Selection {
    /// Regressors chosen (forced ones included).
    pub count: usize,
    /// Mean square residual of the fit.
    pub mse: f64,
    /// Whether the goal was reached.
    pub reached_goal: bool,
}

/// Samples kept out of the selection, to choose the number of regressors by their error
/// (early stopping) instead of a fixed goal.
#[derive(Debug, Clone, Copy)]
pub struct HoldOut<'a> {
    /// Candidate values at the held-out samples, column-major (`rows` per column), columns
    /// as in the selection.
    pub candidates: &'a [f64],
    /// Held-out samples.
    pub rows: usize,
    /// Targets at the held-out samples.
    pub d: &'a [f64],
    /// Selections without improvement of the held-out error after which selection ends.
    pub patience: usize,
}

/// Buffers for selections of up to `max_rows` × `max_columns` candidates.
#[derive(Debug, Clone)]
pub struct OlsWorkspace {
    max_rows: usize,
    max_columns: usize,
    /// Orthogonalized candidates, column-major (column j at j * rows).
    q: Vec<f64>,
    /// A copy of the regressor last chosen (its orthogonalized column).
    w: Vec<f64>,
    /// The model's values at the held-out samples.
    fitted: Vec<f64>,
    /// ||q_j||^2 now, and of the original candidate.
    energy: Vec<f64>,
    energy0: Vec<f64>,
    /// q_j'd.
    qd: Vec<f64>,
    alive: Vec<bool>,
    /// α_{i j} = w_i'p_j / w_i'w_i for selection i and candidate j (row i at i * columns).
    alpha_by_candidate: Vec<f64>,
    /// Chosen candidate indices, in order.
    chosen: Vec<usize>,
    /// g_i = w_i'd / w_i'w_i.
    g: Vec<f64>,
    /// Weights of the chosen candidates, in selection order.
    theta: Vec<f64>,
    /// Residual energy after each selection.
    residuals: Vec<f64>,
    /// Held-out error of the model kept by the last hold-out selection.
    last_holdout: f64,
}

impl OlsWorkspace {
    /// Buffers for up to `max_rows` samples and `max_columns` candidates.
    pub fn new(max_rows: usize, max_columns: usize) -> Self {
        Self {
            max_rows,
            max_columns,
            q: vec![0.0; max_rows * max_columns],
            w: vec![0.0; max_rows],
            fitted: vec![0.0; max_rows],
            energy: vec![0.0; max_columns],
            energy0: vec![0.0; max_columns],
            qd: vec![0.0; max_columns],
            alive: vec![false; max_columns],
            alpha_by_candidate: vec![0.0; max_columns * max_columns],
            chosen: Vec::with_capacity(max_columns),
            g: Vec::with_capacity(max_columns),
            theta: Vec::with_capacity(max_columns),
            residuals: Vec::with_capacity(max_columns),
            last_holdout: f64::NAN,
        }
    }

    /// The largest problem the buffers hold: (rows, columns).
    pub fn capacity(&self) -> (usize, usize) {
        (self.max_rows, self.max_columns)
    }

    /// Memory the buffers hold (bytes).
    pub fn memory_bytes(&self) -> usize {
        8 * (self.q.capacity()
            + self.w.capacity()
            + self.fitted.capacity()
            + self.energy.capacity()
            + self.energy0.capacity()
            + self.qd.capacity()
            + self.alpha_by_candidate.capacity()
            + self.g.capacity()
            + self.theta.capacity()
            + self.chosen.capacity()
            + self.residuals.capacity())
            + self.alive.capacity()
    }

    /// Held-out mean square error of the model the last hold-out selection kept.
    pub fn last_holdout_mse(&self) -> f64 {
        self.last_holdout
    }

    /// Indices of the chosen candidates, in selection order.
    pub fn chosen(&self) -> &[usize] {
        &self.chosen
    }

    /// The least-squares weight of each chosen candidate, in selection order.
    pub fn weights(&self) -> &[f64] {
        &self.theta
    }

    /// Selects regressors for target `d` (`rows` samples) among `columns` candidates given
    /// column-major in `candidates`; the first `forced` candidates are taken first (unless
    /// they are zero). Returns `None` if the problem exceeds the buffers or the target is
    /// zero or not finite. With `holdout`, selection goes on past the goal while the
    /// held-out error improves (up to `patience` selections without improvement) and the
    /// model is cut back to the count with the least held-out error.
    #[allow(clippy::too_many_arguments)]
    pub fn select(
        &mut self,
        candidates: &[f64],
        rows: usize,
        columns: usize,
        forced: usize,
        d: &[f64],
        stop: Stop,
        holdout: Option<&HoldOut<'_>>,
    ) -> Option<Selection> {
        if rows == 0
            || rows > self.max_rows
            || columns > self.max_columns
            || candidates.len() < rows * columns
            || d.len() < rows
            || forced > columns
        {
            return None;
        }
        let d = &d[..rows];
        let dd = dot(d, d);
        if !(dd > 0.0 && dd.is_finite()) {
            return None;
        }
        if let Some(h) = holdout
            && (h.candidates.len() < h.rows * columns
                || h.d.len() < h.rows
                || h.rows == 0
                || h.rows > self.max_rows)
        {
            return None;
        }
        self.chosen.clear();
        self.g.clear();
        self.residuals.clear();
        for j in 0..columns {
            let column = &mut self.q[j * rows..(j + 1) * rows];
            column.copy_from_slice(&candidates[j * rows..(j + 1) * rows]);
            let (e, cd) = dot_pair(column, d);
            self.energy[j] = e;
            self.energy0[j] = e;
            self.qd[j] = cd;
            self.alive[j] = e > 0.0 && e.is_finite();
        }
        let limit = stop.max_regressors.min(columns).min(rows);
        let mut residual = dd;
        let mut best = (0, f64::INFINITY);
        for f in 0..forced {
            if self.chosen.len() < limit && self.alive[f] {
                self.choose(f, &mut residual);
                if self.chosen.len() < limit {
                    self.orthogonalize(f, rows, columns, d, stop.collinearity);
                }
            }
        }
        if let Some(h) = holdout {
            best = (self.chosen.len(), self.holdout_mse(h));
        }
        let go_on = |chosen: usize, residual: f64, best: (usize, f64)| {
            chosen < limit
                && match holdout {
                    None => residual / rows as f64 > stop.goal,
                    Some(h) => chosen < best.0 + h.patience.max(1),
                }
        };
        let mut more = go_on(self.chosen.len(), residual, best);
        while more {
            let Some(j) = self.best_candidate(columns, dd) else {
                break;
            };
            self.choose(j, &mut residual);
            if let Some(h) = holdout {
                let e = self.holdout_mse(h);
                if e < best.1 {
                    best = (self.chosen.len(), e);
                }
            }
            // The candidates are orthogonalized against the new regressor only if another
            // is to be chosen (the last selection's update would go unread).
            more = go_on(self.chosen.len(), residual, best);
            if more {
                self.orthogonalize(j, rows, columns, d, stop.collinearity);
            }
        }
        self.last_holdout = best.1;
        if holdout.is_some() && best.0 < self.chosen.len() {
            self.chosen.truncate(best.0);
            self.g.truncate(best.0);
            residual = if best.0 == 0 {
                dd
            } else {
                self.residuals[best.0 - 1]
            };
        }
        self.back_substitute();
        let mse = residual.max(0.0) / rows as f64;
        Some(Selection {
            count: self.chosen.len(),
            mse,
            reached_goal: mse <= stop.goal,
        })
    }

    /// The alive candidate with the largest error reduction ratio, if any reduces the error
    /// by more than [`MIN_ERR`] of the target's energy.
    fn best_candidate(&self, columns: usize, dd: f64) -> Option<usize> {
        let mut best = None;
        let mut best_err = MIN_ERR;
        for j in 0..columns {
            if self.alive[j] {
                let err = self.qd[j] * self.qd[j] / (self.energy[j] * dd);
                if err > best_err {
                    best_err = err;
                    best = Some(j);
                }
            }
        }
        best
    }

    /// Chooses candidate `j`: its weight in the orthogonal basis and the residual after it.
    fn choose(&mut self, j: usize, residual: &mut f64) {
        let h = self.energy[j];
        let gk = self.qd[j] / h;
        *residual -= gk * gk * h;
        self.residuals.push(*residual);
        self.alive[j] = false;
        self.chosen.push(j);
        self.g.push(gk);
    }

    /// Orthogonalizes every alive candidate against `j`, the candidate chosen last.
    fn orthogonalize(
        &mut self,
        j: usize,
        rows: usize,
        columns: usize,
        d: &[f64],
        collinearity: f64,
    ) {
        let k = self.chosen.len() - 1;
        let h = self.energy[j];
        let wd = self.qd[j];
        let Self {
            q,
            w,
            energy,
            energy0,
            qd,
            alive,
            alpha_by_candidate,
            max_columns,
            ..
        } = self;
        // The chosen column is copied out so that the others can be updated in place. Each
        // column's update reads only w and itself, so updating four at a time (w loaded once
        // for four columns) gives exactly the numbers of one at a time.
        let w = &mut w[..rows];
        w.copy_from_slice(&q[j * rows..(j + 1) * rows]);
        let w = &*w;
        let alpha = &mut alpha_by_candidate[k * *max_columns..k * *max_columns + columns];
        let mut others = q[..columns * rows]
            .chunks_exact_mut(rows)
            .zip(alive.iter_mut())
            .enumerate()
            .filter(|(_, (_, alive))| **alive)
            .map(|(i, (column, alive))| Candidate { i, column, alive });
        let mut update = |c: Candidate<'_>, a: f64| {
            let i = c.i;
            alpha[i] = a;
            // |q - a w|^2 = |q|^2 - a^2 h and (q - a w)'d = q'd - a w'd, since w'q = a h;
            // recomputed from the column when most of its energy went (the subtraction
            // would then lose the digits the collinearity test needs).
            let mut e = energy[i] - a * a * h;
            if e < 1e-3 * energy[i] {
                (e, qd[i]) = dot_pair(c.column, d);
            } else {
                qd[i] -= a * wd;
            }
            energy[i] = e;
            // A NaN energy ends the candidate too.
            *c.alive = e > collinearity * energy0[i];
        };
        loop {
            match std::array::from_fn(|_| others.next()) {
                [Some(c0), Some(c1), Some(c2), Some(c3)] => {
                    let mut group = [c0, c1, c2, c3];
                    let a = dot4(
                        w,
                        [
                            group[0].column,
                            group[1].column,
                            group[2].column,
                            group[3].column,
                        ],
                    )
                    .map(|p| p / h);
                    let [g0, g1, g2, g3] = &mut group;
                    axpy4(
                        a,
                        w,
                        [
                            &mut *g0.column,
                            &mut *g1.column,
                            &mut *g2.column,
                            &mut *g3.column,
                        ],
                    );
                    for (c, a) in group.into_iter().zip(a) {
                        update(c, a);
                    }
                }
                rest => {
                    for c in rest.into_iter().flatten() {
                        let a = dot(w, c.column) / h;
                        axpy(-a, w, c.column);
                        update(c, a);
                    }
                    break;
                }
            }
        }
    }

    /// Mean square error at the held-out samples of the model chosen so far.
    fn holdout_mse(&mut self, h: &HoldOut<'_>) -> f64 {
        self.back_substitute();
        let Self {
            fitted,
            chosen,
            theta,
            ..
        } = self;
        // Column by column (contiguous), each sample's sum in the same order as sample by
        // sample; the buffer holds as many samples as a selection may have.
        let rows = h.rows.min(fitted.len());
        let fitted = &mut fitted[..rows];
        fitted.fill(0.0);
        for (&t, &j) in theta.iter().zip(chosen.iter()) {
            let column = &h.candidates[j * h.rows..j * h.rows + rows];
            for (y, &p) in fitted.iter_mut().zip(column) {
                *y += t * p;
            }
        }
        let mut sse = 0.0;
        for (y, &target) in fitted.iter().zip(h.d) {
            let e = y - target;
            sse += e * e;
        }
        sse / rows as f64
    }

    /// θ = A^{-1} g, A unit upper triangular with A_{i k} = α_{i, chosen[k]} for i < k.
    fn back_substitute(&mut self) {
        let n = self.chosen.len();
        self.theta.clear();
        self.theta.extend_from_slice(&self.g);
        for k in (0..n).rev() {
            let mut v = self.theta[k];
            for m in k + 1..n {
                v -= self.alpha_by_candidate[k * self.max_columns + self.chosen[m]] * self.theta[m];
            }
            self.theta[k] = v;
        }
    }
}

/// The dot product of two slices (over the shorter length), summed in four lanes so that
/// it vectorizes.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut lanes = [0.0; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ar, br) = (ac.remainder(), bc.remainder());
    for (x, y) in ac.zip(bc) {
        for l in 0..4 {
            lanes[l] += x[l] * y[l];
        }
    }
    let tail: f64 = ar.iter().zip(br).map(|(x, y)| x * y).sum();
    lane_sum(lanes, tail)
}

/// The four lanes of a sum and its tail, added in the one order every sum of this module
/// uses: the kernels below give [`dot`]'s bits only because they all add this way.
fn lane_sum(lanes: [f64; 4], tail: f64) -> f64 {
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) + tail
}

/// `out[l]` = [`dot`]`(&x[..n - l], &x[l..])` for every lag `l < out.len()` (`n` the length
/// of `x`, lags beyond it left alone): a series' lag products, four lags at a time sharing
/// the loads of `x`, each summed exactly as [`dot`] sums it.
pub fn lag_products(x: &[f64], out: &mut [f64]) {
    let n = x.len();
    let lags = out.len().min(n);
    let mut l0 = 0;
    while l0 + 4 <= lags {
        let len = |j: usize| n - l0 - j;
        let shared = len(3) / 4;
        let mut lanes = [[0.0; 4]; 4];
        for m in 0..shared {
            let xq = &x[4 * m..4 * m + 4];
            for (j, lane) in lanes.iter_mut().enumerate() {
                let yq = &x[l0 + j + 4 * m..l0 + j + 4 * m + 4];
                for i in 0..4 {
                    lane[i] += xq[i] * yq[i];
                }
            }
        }
        for (j, lane) in lanes.iter_mut().enumerate() {
            let quads = len(j) / 4;
            for m in shared..quads {
                let (xq, yq) = (&x[4 * m..4 * m + 4], &x[l0 + j + 4 * m..l0 + j + 4 * m + 4]);
                for i in 0..4 {
                    lane[i] += xq[i] * yq[i];
                }
            }
            let tail: f64 = x[4 * quads..len(j)]
                .iter()
                .zip(&x[l0 + j + 4 * quads..])
                .map(|(a, b)| a * b)
                .sum();
            out[l0 + j] = lane_sum(*lane, tail);
        }
        l0 += 4;
    }
    for (l, o) in out.iter_mut().enumerate().take(lags).skip(l0) {
        *o = dot(&x[..n - l], &x[l..]);
    }
}

/// (x'x, x'd) in one pass, each summed exactly as [`dot`] sums it.
fn dot_pair(x: &[f64], d: &[f64]) -> (f64, f64) {
    let n = x.len().min(d.len());
    let (x, d) = (&x[..n], &d[..n]);
    let (mut xx, mut xd) = ([0.0; 4], [0.0; 4]);
    for (xq, dq) in x.chunks_exact(4).zip(d.chunks_exact(4)) {
        for l in 0..4 {
            xx[l] += xq[l] * xq[l];
            xd[l] += xq[l] * dq[l];
        }
    }
    let quads = 4 * (n / 4);
    let (xt, dt) = (&x[quads..], &d[quads..]);
    let xx_tail: f64 = xt.iter().map(|v| v * v).sum();
    let xd_tail: f64 = xt.iter().zip(dt).map(|(a, b)| a * b).sum();
    (lane_sum(xx, xx_tail), lane_sum(xd, xd_tail))
}

/// An alive candidate during an update: its index, its orthogonalized column and its flag.
struct Candidate<'a> {
    i: usize,
    column: &'a mut [f64],
    alive: &'a mut bool,
}

/// [`dot`] of `w` with each of four columns, each summed exactly as [`dot`] sums it (one
/// accumulator array per column, so that each column's four lanes stay in registers of
/// their own).
fn dot4(w: &[f64], columns: [&[f64]; 4]) -> [f64; 4] {
    let n = columns.iter().fold(w.len(), |n, c| n.min(c.len()));
    let [c0, c1, c2, c3] = columns.map(|c| &c[..n]);
    let w = &w[..n];
    let (mut a0, mut a1, mut a2, mut a3) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
    let quads = w
        .chunks_exact(4)
        .zip(c0.chunks_exact(4))
        .zip(c1.chunks_exact(4))
        .zip(c2.chunks_exact(4))
        .zip(c3.chunks_exact(4));
    for ((((wq, q0), q1), q2), q3) in quads {
        for l in 0..4 {
            a0[l] += wq[l] * q0[l];
        }
        for l in 0..4 {
            a1[l] += wq[l] * q1[l];
        }
        for l in 0..4 {
            a2[l] += wq[l] * q2[l];
        }
        for l in 0..4 {
            a3[l] += wq[l] * q3[l];
        }
    }
    let rest = 4 * (n / 4);
    let finish = |lanes: [f64; 4], c: &[f64]| {
        let tail: f64 = w[rest..].iter().zip(&c[rest..]).map(|(x, y)| x * y).sum();
        lane_sum(lanes, tail)
    };
    [
        finish(a0, c0),
        finish(a1, c1),
        finish(a2, c2),
        finish(a3, c3),
    ]
}

/// y_k -= a_k w for four columns y_k, each exactly as [`axpy`] with −a_k.
fn axpy4(a: [f64; 4], w: &[f64], columns: [&mut [f64]; 4]) {
    let n = columns.iter().fold(w.len(), |n, c| n.min(c.len()));
    let a = a.map(|a| -a);
    let [c0, c1, c2, c3] = columns;
    let (c0, c1, c2, c3) = (&mut c0[..n], &mut c1[..n], &mut c2[..n], &mut c3[..n]);
    for (r, &wr) in w[..n].iter().enumerate() {
        c0[r] += a[0] * wr;
        c1[r] += a[1] * wr;
        c2[r] += a[2] * wr;
        c3[r] += a[3] * wr;
    }
}

/// y += a x.
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four columns updated together carry exactly the bits of four updated one at a time,
    /// whatever the length's remainder after the four lanes.
    #[test]
    fn four_columns_at_a_time_give_the_bits_of_one_at_a_time() {
        for n in [1, 3, 4, 149, 150] {
            let value = |k: usize, c: usize| ((k * 31 + c * 7 + 1) as f64 * 0.377).sin() * 1e3;
            let w: Vec<f64> = (0..n).map(|k| value(k, 9)).collect();
            let mut columns: Vec<Vec<f64>> = (0..4)
                .map(|c| (0..n).map(|k| value(k, c)).collect())
                .collect();
            let mut single = columns.clone();
            let [c0, c1, c2, c3] = &mut columns[..] else {
                panic!("four columns");
            };
            let a = dot4(&w, [c0, c1, c2, c3]);
            axpy4(a, &w, [c0, c1, c2, c3]);
            for (c, column) in single.iter_mut().enumerate() {
                let one = dot(&w, column);
                assert_eq!(one.to_bits(), a[c].to_bits(), "dot, n {n}, column {c}");
                axpy(-one, &w, column);
            }
            let mut lagged = vec![0.0; n + 2];
            lag_products(&w, &mut lagged);
            for (l, v) in lagged.iter().enumerate().take(n) {
                assert_eq!(
                    v.to_bits(),
                    dot(&w[..n - l], &w[l..]).to_bits(),
                    "lag {l}, n {n}"
                );
            }
            let (xx, xd) = dot_pair(&columns[0], &w);
            assert_eq!(xx.to_bits(), dot(&columns[0], &columns[0]).to_bits());
            assert_eq!(xd.to_bits(), dot(&columns[0], &w).to_bits());
            for (together, alone) in columns.iter().flatten().zip(single.iter().flatten()) {
                assert_eq!(together.to_bits(), alone.to_bits(), "axpy, n {n}");
            }
        }
    }
}
