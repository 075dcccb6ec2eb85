//! Gaussian radial basis function networks (thesis 4.3.3) trained as MATLAB's `newrb` does:
//! the candidate centres are the training samples, chosen one at a time by orthogonal least
//! squares ([`crate::ols`]), the output weights and bias solved by least squares on the chosen
//! set, until the mean square error reaches the goal or the neuron limit is met.
//!
//! A neuron is exp(-(b ||s(x) - c||)^2) with b = sqrt(ln 2) / spread = 0.8326 / spread, so a
//! neuron's output is one half at a distance `spread` from its centre (newrb's meaning).
//! s(x) is an affine scaling of each input (the identity in the thesis's mode). Optionally the
//! scaled inputs themselves are candidates too (a linear tail), chosen by the same OLS.

use crate::lanes::{self, Job, Lanes};
use crate::ols::{HoldOut, OlsWorkspace, Stop};

/// sqrt(ln 2): b = this / spread.
pub const SQRT_LN2: f64 = 0.832_554_611_157_697_7;

/// How the network's inputs are scaled before distances are taken: s_i = (x_i - offset_i) f_i.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Scaling {
    /// Offsets (input units).
    pub offset: Vec<f64>,
    /// Factors (1 / input unit).
    pub factor: Vec<f64>,
}

impl Scaling {
    /// The identity for `n` inputs.
    pub fn identity(n: usize) -> Self {
        Self {
            offset: vec![0.0; n],
            factor: vec![1.0; n],
        }
    }
}

/// Training settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Training {
    /// newrb's spread (in scaled input units).
    pub spread: f64,
    /// Mean square error goal.
    pub goal: f64,
    /// Most neurons (newrb: the number of samples).
    pub max_neurons: usize,
    /// Whether the scaled inputs are candidates as well (a linear tail).
    pub linear_tail: bool,
    /// Whether the linear tail enters the model before any Gaussian (for a channel linear
    /// by physics: selection cannot then trade a collinear input's effect onto another).
    pub forced_tail: bool,
    /// Relative energy below which a candidate counts as collinear with the chosen ones.
    pub collinearity: f64,
}

/// A trained network over a subset of the estimator's inputs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Network {
    /// Which of the full input vector's entries the network reads, in order.
    pub inputs: Vec<usize>,
    /// Scaling of those inputs.
    pub scaling: Scaling,
    /// b (1 / scaled unit).
    pub b: f64,
    /// Centres, row-major: neuron k at k * inputs.len(), in scaled units.
    pub centres: Vec<f64>,
    /// Output weight of each neuron.
    pub weights: Vec<f64>,
    /// Linear-tail weight of each input (scaled units; zero when unused).
    pub linear: Vec<f64>,
    /// Output bias.
    pub bias: f64,
}

impl Network {
    /// Neurons.
    pub fn size(&self) -> usize {
        self.weights.len()
    }

    /// The output for the full input vector `x` (entries the network does not read are
    /// ignored).
    pub fn eval(&self, x: &[f64]) -> f64 {
        let n = self.inputs.len();
        // The scaled inputs once, not once per neuron (a network reads at most every input
        // of the full vector, so x's length bounds them).
        let mut scaled = [0.0; crate::signals::N_INPUTS];
        let scaled = &mut scaled[..n.min(crate::signals::N_INPUTS)];
        for (i, (s, &idx)) in scaled.iter_mut().zip(&self.inputs).enumerate() {
            *s = self.scaled(i, x[idx]);
        }
        let mut y = self.bias;
        for (l, s) in self.linear.iter().zip(&*scaled) {
            y += l * s;
        }
        let b2 = self.b * self.b;
        for (k, w) in self.weights.iter().enumerate() {
            let c = &self.centres[k * n..(k + 1) * n];
            let mut r2 = 0.0;
            for (s, ci) in scaled.iter().zip(c) {
                let e = s - ci;
                r2 += e * e;
            }
            y += w * (-b2 * r2).exp();
        }
        y
    }

    fn scaled(&self, i: usize, x: f64) -> f64 {
        (x - self.scaling.offset[i]) * self.scaling.factor[i]
    }

    /// Position of full-vector input `idx` among the network's inputs.
    pub fn position(&self, idx: usize) -> Option<usize> {
        self.inputs.iter().position(|&i| i == idx)
    }

    /// Whether the network's vectors agree with each other, read at most `max_inputs`
    /// inputs and have at most `max_neurons` neurons (a network read back from a serialized
    /// state); what is wrong if not.
    pub fn check(&self, max_inputs: usize, max_neurons: usize) -> Result<(), String> {
        let n = self.inputs.len();
        let consistent = self.inputs.iter().all(|&i| i < max_inputs)
            && self.scaling.offset.len() == n
            && self.scaling.factor.len() == n
            && self.linear.len() == n
            && self.weights.len() <= max_neurons
            && self.weights.len().checked_mul(n) == Some(self.centres.len());
        if consistent {
            Ok(())
        } else {
            Err(format!(
                "network of {} neurons over {n} inputs ({:?}) with {} centre values",
                self.weights.len(),
                self.inputs,
                self.centres.len()
            ))
        }
    }

    /// Memory held by the network (bytes): its vectors' capacities.
    pub fn memory_bytes(&self) -> usize {
        8 * (self.centres.capacity()
            + self.weights.capacity()
            + self.linear.capacity()
            + self.scaling.offset.capacity()
            + self.scaling.factor.capacity())
            + std::mem::size_of::<usize>() * self.inputs.capacity()
            + std::mem::size_of::<Self>()
    }
}

/// Buffers for training networks on up to `max_samples` samples of `max_inputs` inputs.
///
/// Use: [`Trainer::load`] the window's samples once, then per channel either
/// [`Trainer::build`] + [`Trainer::train`] (a fixed spread and goal, as newrb) or
/// [`Trainer::train_holdout`] (spread and neuron count chosen by held-out error).
#[derive(Debug, Clone)]
pub struct Trainer {
    max_samples: usize,
    max_inputs: usize,
    /// Scaled samples of the loaded window, row-major.
    scaled: Vec<f64>,
    n: usize,
    rows: usize,
    tail: usize,
    /// The width the full candidate matrix was built for (0: not built).
    built_b: f64,
    /// Full candidate matrix, column-major: bias, the linear tail, one Gaussian per sample.
    candidates: Vec<f64>,
    /// Per spread of the last hold-out training: (b, fit matrix on the even samples,
    /// the same columns at the odd samples).
    halves: Vec<(f64, Vec<f64>, Vec<f64>)>,
    /// Whether each spread slot's matrices hold every Gaussian's own exponential (not a
    /// power of a wider spread's), so that the full matrix of that width can take them.
    direct: [bool; MAX_SPREADS],
    half_d: Vec<f64>,
    check_d: Vec<f64>,
    ols: OlsWorkspace,
}

/// What a training produced besides the network.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainingReport {
    /// Mean square error on the training samples.
    pub mse: f64,
    /// Whether the goal was reached (hold-out training: always true).
    pub reached_goal: bool,
    /// The spread used.
    pub spread: f64,
    /// Mean square error at the held-out samples (hold-out training), else `mse`.
    pub holdout_mse: f64,
}

/// What the hold-out half of a training chose.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HoldoutChoice {
    /// The spread.
    pub spread: f64,
    /// Regressors (bias and linear tail included).
    pub count: usize,
    /// Mean square error at the held-out samples.
    pub holdout_mse: f64,
}

/// The even (fitting) and odd (held-out) sample indices of `rows` samples.
fn halves(rows: usize) -> (&'static [usize], &'static [usize]) {
    /// first, first + 2, first + 4, ...
    const fn every_other(first: usize) -> [usize; crate::config::MAX_WINDOW] {
        let mut a = [0; crate::config::MAX_WINDOW];
        let mut k = 0;
        while k < a.len() {
            a[k] = first + 2 * k;
            k += 1;
        }
        a
    }
    static EVEN: [usize; crate::config::MAX_WINDOW] = every_other(0);
    static ODD: [usize; crate::config::MAX_WINDOW] = every_other(1);
    (&EVEN[..rows.div_ceil(2)], &ODD[..rows / 2])
}

/// Most spreads tried by one hold-out training.
pub const MAX_SPREADS: usize = 4;

/// Held-out selections without improvement before selection ends.
const PATIENCE: usize = 4;

impl Trainer {
    /// Buffers for up to `max_samples` samples of `max_inputs` inputs.
    pub fn new(max_samples: usize, max_inputs: usize) -> Self {
        let columns = 1 + max_inputs + max_samples;
        let half = max_samples.div_ceil(2);
        let half_columns = 1 + max_inputs + half;
        Self {
            max_samples,
            max_inputs,
            scaled: vec![0.0; max_samples * max_inputs],
            n: 0,
            rows: 0,
            tail: 0,
            built_b: 0.0,
            candidates: vec![0.0; max_samples * columns],
            halves: Vec::with_capacity(MAX_SPREADS),
            direct: [false; MAX_SPREADS],
            half_d: vec![0.0; half],
            check_d: vec![0.0; half],
            ols: OlsWorkspace::new(max_samples, columns.max(half_columns)),
        }
        .with_halves(half * half_columns)
    }

    fn with_halves(mut self, len: usize) -> Self {
        for _ in 0..MAX_SPREADS {
            self.halves.push((0.0, vec![0.0; len], vec![0.0; len]));
        }
        self
    }

    /// Memory the buffers hold (bytes).
    pub fn memory_bytes(&self) -> usize {
        let halves: usize = self
            .halves
            .iter()
            .map(|(_, a, b)| a.capacity() + b.capacity())
            .sum();
        8 * (self.scaled.capacity()
            + self.candidates.capacity()
            + halves
            + self.half_d.capacity()
            + self.check_d.capacity())
            + self.ols.memory_bytes()
    }

    /// Loads `rows` samples (full input vectors, `stride` long) read through `inputs` and
    /// `scaling`; false if they exceed the buffers.
    pub fn load(
        &mut self,
        samples: &[f64],
        stride: usize,
        rows: usize,
        inputs: &[usize],
        scaling: &Scaling,
        linear_tail: bool,
    ) -> bool {
        let n = inputs.len();
        if rows < 2
            || rows > self.max_samples
            || n > self.max_inputs
            || samples.len() < rows * stride
        {
            return false;
        }
        for s in 0..rows {
            for (i, &idx) in inputs.iter().enumerate() {
                let x = samples[s * stride + idx];
                self.scaled[s * n + i] = (x - scaling.offset[i]) * scaling.factor[i];
            }
        }
        self.n = n;
        self.rows = rows;
        self.tail = if linear_tail { n } else { 0 };
        self.built_b = 0.0;
        for h in &mut self.halves {
            h.0 = 0.0;
        }
        self.direct = [false; MAX_SPREADS];
        true
    }

    /// Squared scaled distance between loaded samples `a` and `b`.
    fn r2(&self, a: usize, b: usize) -> f64 {
        let n = self.n;
        let (x, y) = (
            &self.scaled[a * n..(a + 1) * n],
            &self.scaled[b * n..(b + 1) * n],
        );
        x.iter().zip(y).map(|(p, q)| (p - q) * (p - q)).sum()
    }

    /// The Gaussian of width² `b2` centred on loaded sample `centre`, at sample `r` (exactly
    /// 1 at its own centre).
    fn gaussian(&self, r: usize, centre: usize, b2: f64) -> f64 {
        if r == centre {
            1.0
        } else {
            (-b2 * self.r2(r, centre)).exp()
        }
    }

    /// Writes candidate columns (bias, linear tail, Gaussians at `centres`) evaluated at
    /// `rows` into `out`, column-major.
    fn fill(&self, out: &mut [f64], rows: &[usize], centres: &[usize], b: f64) {
        let m = rows.len();
        self.fill_linear(out, rows);
        let b2 = b * b;
        for (c, &centre) in centres.iter().enumerate() {
            let col = (1 + self.tail + c) * m;
            for (k, &r) in rows.iter().enumerate() {
                out[col + k] = self.gaussian(r, centre, b2);
            }
        }
    }

    /// Writes the bias and linear-tail columns evaluated at `rows` into `out`, column-major.
    fn fill_linear(&self, out: &mut [f64], rows: &[usize]) {
        let m = rows.len();
        out[..m].fill(1.0);
        for i in 0..self.tail {
            for (k, &r) in rows.iter().enumerate() {
                out[(1 + i) * m + k] = self.scaled[r * self.n + i];
            }
        }
    }

    /// Builds the full candidate matrix (centres at every loaded sample) for width `b`;
    /// returns its column count.
    pub fn build(&mut self, b: f64) -> usize {
        let slot = (0..self.halves.len()).find(|&si| self.direct[si] && self.halves[si].0 == b);
        self.build_reusing(b, slot)
    }

    /// [`Trainer::build`], taking the Gaussians the hold-out matrices of spread slot `slot`
    /// hold (three in four: every entry with an even sample or an even centre) instead of
    /// computing their exponentials again. They are the same numbers: both are
    /// [`Trainer::gaussian`] of the same samples and width, and a sample's distance to a
    /// centre is the centre's to the sample, bit for bit.
    fn build_reusing(&mut self, b: f64, slot: Option<usize>) -> usize {
        let (rows, tail) = (self.rows, self.tail);
        let columns = 1 + tail + rows;
        if self.built_b == b {
            return columns;
        }
        let mut candidates = std::mem::take(&mut self.candidates);
        candidates[..rows].fill(1.0);
        for i in 0..tail {
            for s in 0..rows {
                candidates[(1 + i) * rows + s] = self.scaled[s * self.n + i];
            }
        }
        let b2 = b * b;
        let (ne, no) = (rows.div_ceil(2), rows / 2);
        let halves = slot.map(|si| (&self.halves[si].1, &self.halves[si].2));
        for c in 0..rows {
            let col = (1 + tail + c) * rows;
            for s in 0..rows {
                candidates[col + s] = if s == c {
                    1.0
                } else if s < c {
                    // Symmetric: sample s at centre c equals sample c at centre s.
                    candidates[(1 + tail + s) * rows + c]
                } else {
                    match (halves, s % 2, c % 2) {
                        // Sample and centre even: the fit matrix.
                        (Some((fit, _)), 0, 0) => fit[(1 + tail + c / 2) * ne + s / 2],
                        // An odd sample at an even centre: the check matrix.
                        (Some((_, check)), 1, 0) => check[(1 + tail + c / 2) * no + s / 2],
                        // An even sample at an odd centre: the odd one at the even one.
                        (Some((_, check)), 0, 1) => check[(1 + tail + s / 2) * no + c / 2],
                        _ => self.gaussian(s, c, b2),
                    }
                };
            }
        }
        self.candidates = candidates;
        self.built_b = b;
        columns
    }

    /// How many leading candidates enter first: the bias, and the linear tail if forced.
    fn forced(&self, training: &Training) -> usize {
        1 + if training.forced_tail { self.tail } else { 0 }
    }

    /// The full candidate matrix as last built: values (column-major), rows, columns.
    pub fn candidates(&self) -> (&[f64], usize, usize) {
        let columns = 1 + self.tail + self.rows;
        (&self.candidates[..self.rows * columns], self.rows, columns)
    }

    /// Trains a network on the full candidate matrix (built for `b`) for target `d` to
    /// `training`'s goal, writing it into `net` (whose vectors are reused). `None` if the
    /// target is unusable.
    pub fn train(
        &mut self,
        d: &[f64],
        inputs: &[usize],
        scaling: &Scaling,
        b: f64,
        training: &Training,
        net: &mut Network,
    ) -> Option<TrainingReport> {
        let columns = self.build(b);
        let stop = Stop {
            goal: training.goal,
            // The bias and linear-tail terms do not count as neurons.
            max_regressors: training.max_neurons + 1 + self.tail,
            collinearity: training.collinearity,
        };
        let sel = self.ols.select(
            &self.candidates,
            self.rows,
            columns,
            self.forced(training),
            d,
            stop,
            None,
        )?;
        self.write(net, inputs, scaling, b);
        Some(TrainingReport {
            mse: sel.mse,
            reached_goal: sel.reached_goal,
            spread: SQRT_LN2 / b,
            holdout_mse: sel.mse,
        })
    }

    /// Chooses the spread among `spreads` and the number of neurons by the error at the odd
    /// samples of networks selected on the even ones (early stopping), then trains on all
    /// samples with that spread and size. `None` if the target is unusable.
    pub fn train_holdout(
        &mut self,
        d: &[f64],
        inputs: &[usize],
        scaling: &Scaling,
        spreads: &[f64],
        training: &Training,
        net: &mut Network,
    ) -> Option<TrainingReport> {
        let choice = self.choose_holdout(d, spreads, training)?;
        self.finish_holdout(d, inputs, scaling, choice, training, net)
    }

    /// Builds the hold-out candidate matrices of every spread in `spreads` (the part of a
    /// hold-out training that does not depend on the target; kept until the next load).
    /// Spreads that double one after another (the adaptive mode's ½, 1, 2, 4 × spread)
    /// share one exponential per entry: halving the spread raises a Gaussian to the fourth
    /// power, exp(−4b²r²) = exp(−b²r²)⁴, two squarings instead of an `exp`.
    pub fn prepare_holdout(&mut self, spreads: &[f64]) {
        let spreads = &spreads[..spreads.len().min(MAX_SPREADS)];
        let b = |si: usize| SQRT_LN2 / spreads[si];
        if (0..spreads.len()).all(|si| self.halves[si].0 == b(si)) {
            return;
        }
        let (fit_rows, check_rows) = halves(self.rows);
        let doubling = spreads.len() > 1 && spreads.windows(2).all(|w| w[1] == 2.0 * w[0]);
        if !doubling {
            for si in 0..spreads.len() {
                self.fill_half(si, b(si), fit_rows, check_rows);
            }
            return;
        }
        let widest = spreads.len() - 1;
        let mut matrices: [(Vec<f64>, Vec<f64>); MAX_SPREADS] = Default::default();
        for (si, m) in matrices.iter_mut().enumerate().take(spreads.len()) {
            *m = (
                std::mem::take(&mut self.halves[si].1),
                std::mem::take(&mut self.halves[si].2),
            );
        }
        for (first, rows) in [(true, fit_rows), (false, check_rows)] {
            let m = rows.len();
            for (fit, check) in matrices.iter_mut().take(spreads.len()) {
                let out = if first { fit } else { check };
                self.fill_linear(out, rows);
            }
            let b2 = b(widest) * b(widest);
            let gaussians = (1 + self.tail) * m..(1 + self.tail + fit_rows.len()) * m;
            // The widest spread's Gaussians, one exponential each.
            let (fit, check) = &mut matrices[widest];
            let out = if first { fit } else { check };
            for (c, &centre) in fit_rows.iter().enumerate() {
                let col = (1 + self.tail + c) * m;
                for (k, &r) in rows.iter().enumerate() {
                    out[col + k] = if first && k < c {
                        // The fit matrix is symmetric (its rows are its centres): sample k
                        // at centre c is sample c at centre k, already computed.
                        out[(1 + self.tail + k) * m + c]
                    } else {
                        self.gaussian(r, centre, b2)
                    };
                }
            }
            // Each narrower spread's, the fourth powers of the next wider one's.
            for si in (0..widest).rev() {
                let (narrower, wider) = matrices.split_at_mut(si + 1);
                let (to, from) = if first {
                    (&mut narrower[si].0, &wider[0].0)
                } else {
                    (&mut narrower[si].1, &wider[0].1)
                };
                lanes::run(FourthPowers {
                    to: &mut to[gaussians.clone()],
                    from: &from[gaussians.clone()],
                });
            }
        }
        for (si, (fit, check)) in matrices.into_iter().enumerate().take(spreads.len()) {
            self.halves[si] = (b(si), fit, check);
            // Only the widest spread's entries are exponentials; the others are its powers.
            self.direct[si] = si == widest;
        }
    }

    /// The hold-out candidate matrices of spread slot `si` for width `b`, unless built.
    fn fill_half(&mut self, si: usize, b: f64, fit_rows: &[usize], check_rows: &[usize]) {
        if self.halves[si].0 != b {
            let (mut fit, mut check) = (
                std::mem::take(&mut self.halves[si].1),
                std::mem::take(&mut self.halves[si].2),
            );
            self.fill(&mut fit, fit_rows, fit_rows, b);
            self.fill(&mut check, check_rows, fit_rows, b);
            self.halves[si] = (b, fit, check);
            // Each entry its own exponential. A slot already at `b` keeps what it holds, and
            // its flag with it (the powers of a doubling preparation are not exponentials).
            self.direct[si] = true;
        }
    }

    /// The first part of [`Trainer::train_holdout`]: the spread and neuron count with the
    /// least error at the odd samples. `None` if the target is unusable.
    pub fn choose_holdout(
        &mut self,
        d: &[f64],
        spreads: &[f64],
        training: &Training,
    ) -> Option<HoldoutChoice> {
        let (fit_rows, check_rows) = halves(self.rows);
        let (ne, no) = (fit_rows.len(), check_rows.len());
        for (k, &r) in fit_rows.iter().enumerate() {
            self.half_d[k] = d[r];
        }
        for (k, &r) in check_rows.iter().enumerate() {
            self.check_d[k] = d[r];
        }
        let columns = 1 + self.tail + ne;
        let mut best: Option<HoldoutChoice> = None;
        self.prepare_holdout(spreads);
        for (si, &spread) in spreads.iter().take(MAX_SPREADS).enumerate() {
            let holdout = HoldOut {
                candidates: &self.halves[si].2,
                rows: no,
                d: &self.check_d[..no],
                patience: PATIENCE,
            };
            let stop = Stop {
                goal: 0.0,
                max_regressors: training.max_neurons + 1 + self.tail,
                collinearity: training.collinearity,
            };
            let Some(_) = self.ols.select(
                &self.halves[si].1,
                ne,
                columns,
                self.forced(training),
                &self.half_d[..ne],
                stop,
                Some(&holdout),
            ) else {
                continue;
            };
            let holdout_mse = self.ols.last_holdout_mse();
            let count = self.ols.chosen().len();
            if best.is_none_or(|b| holdout_mse < b.holdout_mse) {
                best = Some(HoldoutChoice {
                    spread,
                    count,
                    holdout_mse,
                });
            }
        }
        best
    }

    /// The second part of [`Trainer::train_holdout`]: the network of `choice`'s spread and
    /// size selected on all samples, written into `net`. `None` if the target is unusable.
    pub fn finish_holdout(
        &mut self,
        d: &[f64],
        inputs: &[usize],
        scaling: &Scaling,
        choice: HoldoutChoice,
        training: &Training,
        net: &mut Network,
    ) -> Option<TrainingReport> {
        let b = SQRT_LN2 / choice.spread;
        let full = self.build(b);
        let stop = Stop {
            goal: 0.0,
            max_regressors: choice.count,
            collinearity: training.collinearity,
        };
        let sel = self.ols.select(
            &self.candidates,
            self.rows,
            full,
            self.forced(training),
            d,
            stop,
            None,
        )?;
        self.write(net, inputs, scaling, b);
        Some(TrainingReport {
            mse: sel.mse,
            reached_goal: true,
            spread: choice.spread,
            holdout_mse: choice.holdout_mse,
        })
    }

    /// Writes the last full-matrix selection into `net`.
    fn write(&self, net: &mut Network, inputs: &[usize], scaling: &Scaling, b: f64) {
        let (n, tail) = (self.n, self.tail);
        net.inputs.clear();
        net.inputs.extend_from_slice(inputs);
        net.scaling.offset.clear();
        net.scaling.offset.extend_from_slice(&scaling.offset[..n]);
        net.scaling.factor.clear();
        net.scaling.factor.extend_from_slice(&scaling.factor[..n]);
        net.b = b;
        net.bias = 0.0;
        net.linear.clear();
        net.linear.resize(n, 0.0);
        net.centres.clear();
        net.weights.clear();
        for (&j, &w) in self.ols.chosen().iter().zip(self.ols.weights()) {
            if j == 0 {
                net.bias = w;
            } else if j <= tail {
                net.linear[j - 1] = w;
            } else {
                let s = j - 1 - tail;
                net.centres
                    .extend_from_slice(&self.scaled[s * n..(s + 1) * n]);
                net.weights.push(w);
            }
        }
    }
}

/// The Gaussians of half the spread: each entry's fourth power, exp(−4b²r²) = exp(−b²r²)⁴,
/// as a [`Job`] (entry by entry, so the compiler may take several at a time).
struct FourthPowers<'a> {
    to: &'a mut [f64],
    from: &'a [f64],
}

impl Job for FourthPowers<'_> {
    type Output = ();

    #[inline(always)]
    fn run<K: Lanes>(self, _: K) {
        for (t, &g) in self.to.iter_mut().zip(self.from) {
            // Below 1e-76 the fourth power would be subnormal (slow, and nothing a selection
            // can use): zero instead.
            *t = if g < 1e-76 { 0.0 } else { (g * g) * (g * g) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The full matrix built on the hold-out matrices' Gaussians is the one built from its
    /// own exponentials, bit for bit, for an even and an odd number of samples, and only
    /// the spreads whose Gaussians are exponentials are reused.
    #[test]
    fn the_full_matrix_takes_the_hold_out_gaussians_bit_for_bit() {
        let n = 3;
        for rows in [61, 60] {
            let samples: Vec<f64> = (0..rows * n)
                .map(|k| ((k * 11 + 5) as f64 * 0.43).cos() * (1.0 + (k % 3) as f64))
                .collect();
            let mut trainer = Trainer::new(rows, n);
            assert!(trainer.load(&samples, n, rows, &[0, 1, 2], &Scaling::identity(n), true));
            let mut own = trainer.clone();
            let spreads = [0.4, 0.8, 1.6, 3.2];
            trainer.prepare_holdout(&spreads);
            assert_eq!(trainer.direct, [false, false, false, true]);
            let b = SQRT_LN2 / spreads[3];
            let columns = trainer.build(b);
            assert_eq!(own.build_reusing(b, None), columns);
            let (a, _, _) = trainer.candidates();
            let (e, _, _) = own.candidates();
            assert!(a.iter().zip(e).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
    }

    /// A spread slot that a doubling preparation filled with powers is not refilled by a
    /// later preparation of the same width, and the full matrix of that width does not take
    /// its powers for exponentials.
    #[test]
    fn a_slot_of_powers_kept_by_a_later_preparation_is_not_reused() {
        let (rows, n) = (40, 2);
        let samples: Vec<f64> = (0..rows * n)
            .map(|k| ((k * 13 + 3) as f64 * 0.57).sin() * (1.0 + (k % 4) as f64))
            .collect();
        let mut trainer = Trainer::new(rows, n);
        assert!(trainer.load(&samples, n, rows, &[0, 1], &Scaling::identity(n), false));
        let mut own = trainer.clone();
        trainer.prepare_holdout(&[0.4, 0.8, 1.6, 3.2]);
        trainer.prepare_holdout(&[0.4, 0.8, 1.6, 3.0]);
        assert_eq!(trainer.direct, [false, false, false, true]);
        let b = SQRT_LN2 / 0.8;
        assert_eq!(trainer.build(b), own.build_reusing(b, None));
        let (a, _, _) = trainer.candidates();
        let (e, _, _) = own.candidates();
        assert!(a.iter().zip(e).all(|(x, y)| x.to_bits() == y.to_bits()));
    }

    /// The hold-out matrices of doubling spreads derived from one exponential agree with
    /// each spread's own exponentials to rounding (and are zero only where those are
    /// negligible).
    #[test]
    fn doubling_spreads_share_one_exponential_to_rounding() {
        let (rows, n) = (60, 3);
        let samples: Vec<f64> = (0..rows * n)
            .map(|k| ((k * 7 + 3) as f64 * 0.61).sin() * (1.0 + (k % 5) as f64))
            .collect();
        let mut shared = Trainer::new(rows, n);
        assert!(shared.load(&samples, n, rows, &[0, 1, 2], &Scaling::identity(n), true));
        let mut own = shared.clone();
        let spreads = [0.4, 0.8, 1.6, 3.2];
        shared.prepare_holdout(&spreads);
        let (fit_rows, check_rows) = halves(rows);
        for (si, &spread) in spreads.iter().enumerate() {
            own.fill_half(si, SQRT_LN2 / spread, fit_rows, check_rows);
            for (a, b) in [
                (&shared.halves[si].1, &own.halves[si].1),
                (&shared.halves[si].2, &own.halves[si].2),
            ] {
                assert_eq!(shared.halves[si].0, own.halves[si].0);
                for (x, y) in a.iter().zip(b.iter()) {
                    assert!((x - y).abs() <= 1e-13 * y.abs().max(1e-290), "{x} vs {y}");
                }
            }
        }
    }
}
