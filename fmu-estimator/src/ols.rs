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

use crate::lanes::{self, Job, Lanes};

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
        let dd = lanes::dot(d, d);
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
        lanes::run(Load {
            ws: self,
            candidates,
            rows,
            columns,
            d,
        });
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
        lanes::run(Orthogonalize {
            ws: self,
            j,
            rows,
            columns,
            d,
            collinearity,
        });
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
        lanes::run(Fitted {
            fitted,
            chosen,
            theta,
            candidates: h.candidates,
            stride: h.rows,
        });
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

/// An alive candidate during an update: its index, its orthogonalized column and its flag.
struct Candidate<'a> {
    i: usize,
    column: &'a mut [f64],
    alive: &'a mut bool,
}

/// The start of a selection as a [`Job`]: the candidates copied into the workspace, with
/// their energies and correlations with the target.
struct Load<'a> {
    ws: &'a mut OlsWorkspace,
    candidates: &'a [f64],
    rows: usize,
    columns: usize,
    d: &'a [f64],
}

impl Job for Load<'_> {
    type Output = ();

    #[inline(always)]
    fn run<K: Lanes>(self, lanes: K) {
        let Self {
            ws,
            candidates,
            rows,
            columns,
            d,
        } = self;
        for j in 0..columns {
            let column = &mut ws.q[j * rows..(j + 1) * rows];
            column.copy_from_slice(&candidates[j * rows..(j + 1) * rows]);
            let (e, cd) = lanes.dot_pair(column, d);
            ws.energy[j] = e;
            ws.energy0[j] = e;
            ws.qd[j] = cd;
            ws.alive[j] = e > 0.0 && e.is_finite();
        }
    }
}

/// [`OlsWorkspace::orthogonalize`] as a [`Job`].
struct Orthogonalize<'a> {
    ws: &'a mut OlsWorkspace,
    j: usize,
    rows: usize,
    columns: usize,
    d: &'a [f64],
    collinearity: f64,
}

impl Job for Orthogonalize<'_> {
    type Output = ();

    #[inline(always)]
    fn run<K: Lanes>(self, lanes: K) {
        let Self {
            ws,
            j,
            rows,
            columns,
            d,
            collinearity,
        } = self;
        let k = ws.chosen.len() - 1;
        let (h, wd) = (ws.energy[j], ws.qd[j]);
        let OlsWorkspace {
            q,
            w,
            energy,
            energy0,
            qd,
            alive,
            alpha_by_candidate,
            max_columns,
            ..
        } = ws;
        // The chosen column is copied out so that the others can be updated in place. Each
        // column's update reads only w and itself, so updating four at a time (w loaded once
        // for four columns) gives exactly the numbers of one at a time.
        let w = &mut w[..rows];
        w.copy_from_slice(&q[j * rows..(j + 1) * rows]);
        let w = &*w;
        let mut update = Update {
            alpha: &mut alpha_by_candidate[k * *max_columns..k * *max_columns + columns],
            energy,
            energy0,
            qd,
            h,
            wd,
            d,
            collinearity,
        };
        let mut others = q[..columns * rows]
            .chunks_exact_mut(rows)
            .zip(alive.iter_mut())
            .enumerate()
            .filter(|(_, (_, alive))| **alive)
            .map(|(i, (column, alive))| Candidate { i, column, alive });
        loop {
            match std::array::from_fn(|_| others.next()) {
                [Some(c0), Some(c1), Some(c2), Some(c3)] => {
                    let mut group = [c0, c1, c2, c3];
                    let a = lanes
                        .dot4(w, std::array::from_fn(|g| &*group[g].column))
                        .map(|p| p / h);
                    let [g0, g1, g2, g3] = &mut group;
                    lanes.axpy4(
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
                        update.apply(lanes, c, a);
                    }
                }
                rest => {
                    for c in rest.into_iter().flatten() {
                        let a = lanes.dot(w, c.column) / h;
                        lanes.axpy(a, w, c.column);
                        update.apply(lanes, c, a);
                    }
                    break;
                }
            }
        }
    }
}

/// What an orthogonalization updates besides the columns.
struct Update<'a> {
    alpha: &'a mut [f64],
    energy: &'a mut [f64],
    energy0: &'a [f64],
    qd: &'a mut [f64],
    /// The chosen regressor's energy w'w and correlation w'd.
    h: f64,
    wd: f64,
    d: &'a [f64],
    collinearity: f64,
}

impl Update<'_> {
    /// Records candidate `c`, just orthogonalized with coefficient `a`: α, its energy, its
    /// correlation with the target and whether it is still alive.
    #[inline(always)]
    fn apply<K: Lanes>(&mut self, lanes: K, c: Candidate<'_>, a: f64) {
        let i = c.i;
        self.alpha[i] = a;
        // |q - a w|^2 = |q|^2 - a^2 h and (q - a w)'d = q'd - a w'd, since w'q = a h;
        // recomputed from the column when most of its energy went (the subtraction would
        // then lose the digits the collinearity test needs).
        let mut e = self.energy[i] - a * a * self.h;
        if e < 1e-3 * self.energy[i] {
            (e, self.qd[i]) = lanes.dot_pair(c.column, self.d);
        } else {
            self.qd[i] -= a * self.wd;
        }
        self.energy[i] = e;
        // A NaN energy ends the candidate too.
        *c.alive = e > self.collinearity * self.energy0[i];
    }
}

/// The model's values at the held-out samples as a [`Job`]: each sample's sum over the
/// chosen columns in their order (independent samples, so the compiler may take several at
/// a time without changing a sum).
struct Fitted<'a> {
    fitted: &'a mut [f64],
    chosen: &'a [usize],
    theta: &'a [f64],
    candidates: &'a [f64],
    /// Samples per candidate column.
    stride: usize,
}

impl Job for Fitted<'_> {
    type Output = ();

    #[inline(always)]
    fn run<K: Lanes>(self, _: K) {
        let rows = self.fitted.len();
        self.fitted.fill(0.0);
        for (&t, &j) in self.theta.iter().zip(self.chosen) {
            let column = &self.candidates[j * self.stride..j * self.stride + rows];
            for (y, &p) in self.fitted.iter_mut().zip(column) {
                *y += t * p;
            }
        }
    }
}
