//! The estimator's sums, each added in four lanes in one fixed order, and the same sums on
//! the AVX2 unit of the x86-64 CPUs that have one.
//!
//! Every product sum of the estimator is summed in four lanes: lane l adds the products of
//! the entries 4m + l in order of m, then [`lane_sum`] adds the lanes and the tail. The
//! portable kernels ([`Portable`]) write that with arrays of four, which the compiler maps
//! onto two SSE2 registers. The AVX2 kernels ([`Avx2`]) hold the four lanes in one 256-bit
//! register and do the same multiplications and additions (no fused multiply-add, which
//! would round once instead of twice), so both give the same bits: an estimate does not
//! depend on the CPU that computed it. [`run`] picks AVX2 when the CPU has it (detected
//! once) unless [`set_portable_only`] says not to; the detection and the switch into code
//! compiled for AVX2 are the `pulp` crate's, so this crate stays free of `unsafe`.

use std::sync::atomic::{AtomicBool, Ordering};

/// Whether [`run`] is held to the portable kernels.
static PORTABLE_ONLY: AtomicBool = AtomicBool::new(false);

/// Holds every later [`run`] of this process to the portable kernels (`true`) or lets it use
/// AVX2 where the CPU has it (`false`, the default): for benchmarks and tests that compare
/// the two. The results are the same bits either way.
pub fn set_portable_only(portable_only: bool) {
    PORTABLE_ONLY.store(portable_only, Ordering::Relaxed);
}

/// Whether [`run`] uses the AVX2 kernels now (the CPU has AVX2 and they are not switched
/// off).
pub fn uses_avx2() -> bool {
    chosen_avx2().is_some()
}

/// The AVX2 lanes if [`run`] is to use them: the CPU has AVX2 and they are not switched off.
fn chosen_avx2() -> Option<Avx2> {
    if PORTABLE_ONLY.load(Ordering::Relaxed) {
        None
    } else {
        Avx2::detect()
    }
}

/// Four lanes of arithmetic, and the estimator's sums written once on them: whichever
/// implements the lanes, the same multiplications and additions in the same order, so the
/// same bits.
pub trait Lanes: Copy {
    /// Four values, one per lane.
    type Quad: Copy;
    /// Four lanes of `v`.
    fn splat(self, v: f64) -> Self::Quad;
    /// `s[i..i + 4]`.
    fn load(self, s: &[f64], i: usize) -> Self::Quad;
    /// Lane by lane a + b.
    fn add(self, a: Self::Quad, b: Self::Quad) -> Self::Quad;
    /// Lane by lane a × b.
    fn mul(self, a: Self::Quad, b: Self::Quad) -> Self::Quad;
    /// The four lanes, in order.
    fn lanes(self, q: Self::Quad) -> [f64; 4];

    /// `s[i..i + 4]` = q.
    #[inline(always)]
    fn store(self, q: Self::Quad, s: &mut [f64], i: usize) {
        s[i..i + 4].copy_from_slice(&self.lanes(q));
    }

    /// The dot product of `w` with each of `G` columns over the shortest length, one
    /// accumulator per column (so that each column's lanes stay in registers of their own).
    #[inline(always)]
    fn dots<const G: usize>(self, w: &[f64], columns: [&[f64]; G]) -> [f64; G] {
        let n = columns.iter().fold(w.len(), |n, c| n.min(c.len()));
        let (w, columns) = (&w[..n], columns.map(|c| &c[..n]));
        let mut acc = [self.splat(0.0); G];
        for m in 0..n / 4 {
            let wq = self.load(w, 4 * m);
            for (a, c) in acc.iter_mut().zip(&columns) {
                *a = self.add(*a, self.mul(wq, self.load(c, 4 * m)));
            }
        }
        let rest = 4 * (n / 4);
        let mut out = [0.0; G];
        for ((o, a), c) in out.iter_mut().zip(acc).zip(&columns) {
            *o = lane_sum(self.lanes(a), tail_dot(w, c, rest));
        }
        out
    }

    /// The dot product of two slices over the shorter length.
    #[inline(always)]
    fn dot(self, a: &[f64], b: &[f64]) -> f64 {
        let [v] = self.dots(a, [b]);
        v
    }

    /// (x'x, x'd) in one pass, each as [`Lanes::dot`] sums it.
    #[inline(always)]
    fn dot_pair(self, x: &[f64], d: &[f64]) -> (f64, f64) {
        let n = x.len().min(d.len());
        let (x, d) = (&x[..n], &d[..n]);
        let (mut xx, mut xd) = (self.splat(0.0), self.splat(0.0));
        for m in 0..n / 4 {
            let (xq, dq) = (self.load(x, 4 * m), self.load(d, 4 * m));
            xx = self.add(xx, self.mul(xq, xq));
            xd = self.add(xd, self.mul(xq, dq));
        }
        let quads = 4 * (n / 4);
        (
            lane_sum(self.lanes(xx), tail_dot(x, x, quads)),
            lane_sum(self.lanes(xd), tail_dot(x, d, quads)),
        )
    }

    /// [`Lanes::dot`] of `w` with each of four columns.
    #[inline(always)]
    fn dot4(self, w: &[f64], columns: [&[f64]; 4]) -> [f64; 4] {
        self.dots(w, columns)
    }

    /// y_k −= a_k w for four columns y_k (over the shortest length).
    #[inline(always)]
    fn axpy4(self, a: [f64; 4], w: &[f64], columns: [&mut [f64]; 4]) {
        let n = columns.iter().fold(w.len(), |n, c| n.min(c.len()));
        let a = a.map(|a| -a);
        let av = a.map(|a| self.splat(a));
        let mut columns = columns.map(|c| &mut c[..n]);
        for m in 0..n / 4 {
            let wq = self.load(w, 4 * m);
            for (c, &ac) in columns.iter_mut().zip(&av) {
                let q = self.add(self.load(c, 4 * m), self.mul(ac, wq));
                self.store(q, c, 4 * m);
            }
        }
        for r in 4 * (n / 4)..n {
            for (c, &ac) in columns.iter_mut().zip(&a) {
                c[r] += ac * w[r];
            }
        }
    }

    /// y −= a w (over the shorter length), each entry as [`Lanes::axpy4`] updates it.
    #[inline(always)]
    fn axpy(self, a: f64, w: &[f64], y: &mut [f64]) {
        for (yi, wi) in y.iter_mut().zip(w) {
            *yi += -a * wi;
        }
    }

    /// `out[l]` = [`Lanes::dot`]`(&x[..n - l], &x[l..])` for every lag `l < out.len()`
    /// (`n` the length of `x`; lags from `n` on are left alone), four lags at a time
    /// sharing the loads of x.
    #[inline(always)]
    fn lag_products(self, x: &[f64], out: &mut [f64]) {
        let n = x.len();
        let lags = out.len().min(n);
        let mut l0 = 0;
        while l0 + 4 <= lags {
            let len = |j: usize| n - l0 - j;
            let shared = len(3) / 4;
            let mut acc = [self.splat(0.0); 4];
            for m in 0..shared {
                let xq = self.load(x, 4 * m);
                for (j, a) in acc.iter_mut().enumerate() {
                    *a = self.add(*a, self.mul(xq, self.load(x, l0 + j + 4 * m)));
                }
            }
            for (j, a) in acc.iter_mut().enumerate() {
                let quads = len(j) / 4;
                for m in shared..quads {
                    let (xq, yq) = (self.load(x, 4 * m), self.load(x, l0 + j + 4 * m));
                    *a = self.add(*a, self.mul(xq, yq));
                }
                let tail = tail_dot(&x[..len(j)], &x[l0 + j..], 4 * quads);
                out[l0 + j] = lane_sum(self.lanes(*a), tail);
            }
            l0 += 4;
        }
        for (l, o) in out.iter_mut().enumerate().take(lags).skip(l0) {
            *o = self.dot(&x[..n - l], &x[l..]);
        }
    }
}

/// A computation generic over its kernels, run by [`run`] with the best the CPU has.
pub trait Job {
    /// What it returns.
    type Output;
    /// Runs it with `lanes`. Implementations mark this `#[inline(always)]`: only code
    /// inlined into the AVX2 entry point is compiled for AVX2.
    fn run<K: Lanes>(self, lanes: K) -> Self::Output;
}

/// Runs `job` with the AVX2 kernels if the CPU has them (and they are not switched off),
/// else with the portable ones.
#[inline]
pub fn run<J: Job>(job: J) -> J::Output {
    match chosen_avx2() {
        Some(avx2) => avx2.run(job),
        None => job.run(Portable),
    }
}

/// The dot product of two slices (over the shorter length), summed in four lanes.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    /// [`dot`] as a job.
    struct Dot<'a>(&'a [f64], &'a [f64]);
    impl Job for Dot<'_> {
        type Output = f64;
        #[inline(always)]
        fn run<K: Lanes>(self, lanes: K) -> f64 {
            lanes.dot(self.0, self.1)
        }
    }
    run(Dot(a, b))
}

/// [`Lanes::lag_products`] with the best kernels the CPU has.
pub fn lag_products(x: &[f64], out: &mut [f64]) {
    /// [`lag_products`] as a job.
    struct LagProducts<'a>(&'a [f64], &'a mut [f64]);
    impl Job for LagProducts<'_> {
        type Output = ();
        #[inline(always)]
        fn run<K: Lanes>(self, lanes: K) {
            lanes.lag_products(self.0, self.1)
        }
    }
    run(LagProducts(x, out))
}

/// The four lanes of a sum and its tail, added in the one order every sum here uses: the
/// kernels give [`Lanes::dot`]'s bits only because they all add this way.
#[inline(always)]
fn lane_sum(lanes: [f64; 4], tail: f64) -> f64 {
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) + tail
}

/// The sum of the products of the entries from `from` on (the tail after the lanes).
#[inline(always)]
fn tail_dot(a: &[f64], b: &[f64], from: usize) -> f64 {
    a[from..].iter().zip(&b[from..]).map(|(x, y)| x * y).sum()
}

/// The lanes as plain Rust arrays of four (SSE2 on x86-64, whatever the target has
/// elsewhere): what runs on a CPU without AVX2 or when [`set_portable_only`] says so.
#[derive(Debug, Clone, Copy)]
pub struct Portable;

impl Lanes for Portable {
    type Quad = [f64; 4];

    #[inline(always)]
    fn splat(self, v: f64) -> [f64; 4] {
        [v; 4]
    }

    #[inline(always)]
    fn load(self, s: &[f64], i: usize) -> [f64; 4] {
        let q = &s[i..i + 4];
        [q[0], q[1], q[2], q[3]]
    }

    #[inline(always)]
    fn add(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
    }

    #[inline(always)]
    fn mul(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        [a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]]
    }

    #[inline(always)]
    fn lanes(self, q: [f64; 4]) -> [f64; 4] {
        q
    }

    /// [`Lanes::axpy4`] row by row across the four columns, which the compiler maps onto
    /// SSE2 better than quads (the whole step 6% faster on this machine): the same updates.
    #[inline(always)]
    fn axpy4(self, a: [f64; 4], w: &[f64], columns: [&mut [f64]; 4]) {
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
}

/// The AVX2 lanes: the four lanes of a sum in one 256-bit register. A value of this type
/// exists only on a CPU that has AVX2 ([`Avx2::detect`]).
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub struct Avx2(pulp::x86::V3);

/// No AVX2 off x86-64: a type without values.
#[cfg(not(target_arch = "x86_64"))]
#[derive(Debug, Clone, Copy)]
pub enum Avx2 {}

#[cfg(not(target_arch = "x86_64"))]
impl Avx2 {
    /// Never: there is no AVX2 off x86-64.
    pub fn detect() -> Option<Self> {
        None
    }

    fn run<J: Job>(self, _job: J) -> J::Output {
        match self {}
    }
}

#[cfg(not(target_arch = "x86_64"))]
impl Lanes for Avx2 {
    type Quad = [f64; 4];
    fn splat(self, _: f64) -> [f64; 4] {
        match self {}
    }
    fn load(self, _: &[f64], _: usize) -> [f64; 4] {
        match self {}
    }
    fn add(self, _: [f64; 4], _: [f64; 4]) -> [f64; 4] {
        match self {}
    }
    fn mul(self, _: [f64; 4], _: [f64; 4]) -> [f64; 4] {
        match self {}
    }
    fn lanes(self, _: [f64; 4]) -> [f64; 4] {
        match self {}
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{Avx2, Job, Lanes};
    use pulp::f64x4;

    /// A job and the lanes to run it with, as pulp's entry point into AVX2 code takes it.
    struct Entry<J>(J, Avx2);

    impl<J: Job> pulp::NullaryFnOnce for Entry<J> {
        type Output = J::Output;
        #[inline(always)]
        fn call(self) -> J::Output {
            self.0.run(self.1)
        }
    }

    impl Avx2 {
        /// The AVX2 lanes, if this CPU has AVX2 (and the other x86-64-v3 features).
        pub fn detect() -> Option<Self> {
            pulp::x86::V3::try_new().map(Avx2)
        }

        /// Runs `job` compiled for AVX2.
        pub(super) fn run<J: Job>(self, job: J) -> J::Output {
            self.0.vectorize(Entry(job, self))
        }
    }

    impl Lanes for Avx2 {
        type Quad = f64x4;

        #[inline(always)]
        fn splat(self, v: f64) -> f64x4 {
            self.0.splat_f64x4(v)
        }

        #[inline(always)]
        fn load(self, s: &[f64], i: usize) -> f64x4 {
            // One bounds check, then one load.
            let q = &s[i..i + 4];
            f64x4(q[0], q[1], q[2], q[3])
        }

        #[inline(always)]
        fn add(self, a: f64x4, b: f64x4) -> f64x4 {
            self.0.add_f64x4(a, b)
        }

        #[inline(always)]
        fn mul(self, a: f64x4, b: f64x4) -> f64x4 {
            self.0.mul_f64x4(a, b)
        }

        #[inline(always)]
        fn lanes(self, q: f64x4) -> [f64; 4] {
            pulp::cast(q)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic test values of all magnitudes and both signs.
    fn values(n: usize, seed: usize) -> Vec<f64> {
        (0..n)
            .map(|k| {
                ((k * 31 + seed * 7 + 1) as f64 * 0.377).sin() * 10f64.powi((k % 7) as i32 - 3)
            })
            .collect()
    }

    /// The four-lane sum written out plainly: lane l adds a[4m + l] b[4m + l] in order of m,
    /// then (lane 0 + lane 1) + (lane 2 + lane 3) + the tail's sum.
    fn reference_dot(a: &[f64], b: &[f64]) -> f64 {
        let n = a.len().min(b.len());
        let quads = n / 4;
        let mut lane = [0.0; 4];
        for (l, v) in lane.iter_mut().enumerate() {
            for m in 0..quads {
                *v += a[4 * m + l] * b[4 * m + l];
            }
        }
        let tail: f64 = (4 * quads..n).map(|k| a[k] * b[k]).sum();
        (lane[0] + lane[1]) + (lane[2] + lane[3]) + tail
    }

    /// Every sum of `lanes` gives the bits of [`reference_dot`], and every update the bits
    /// of y + (−a) w entry by entry, whatever the length's remainder after the lanes.
    fn same_bits_as_the_reference<K: Lanes>(lanes: K) {
        for n in [1, 2, 3, 4, 5, 7, 8, 74, 75, 149, 150] {
            let w = values(n, 9);
            let d = values(n, 5);
            let mut columns: Vec<Vec<f64>> = (0..4).map(|c| values(n, c)).collect();
            let before = columns.clone();
            let bits = |v: f64| v.to_bits();
            assert_eq!(
                bits(lanes.dot(&w, &d)),
                bits(reference_dot(&w, &d)),
                "dot, n {n}"
            );
            let (xx, xd) = lanes.dot_pair(&w, &d);
            assert_eq!(
                (bits(xx), bits(xd)),
                (bits(reference_dot(&w, &w)), bits(reference_dot(&w, &d))),
                "dot_pair, n {n}"
            );
            let [c0, c1, c2, c3] = &mut columns[..] else {
                panic!("four columns");
            };
            let a = lanes.dot4(&w, [c0, c1, c2, c3]);
            lanes.axpy4(a, &w, [c0, c1, c2, c3]);
            for c in 0..4 {
                assert_eq!(
                    bits(a[c]),
                    bits(reference_dot(&w, &before[c])),
                    "dot4, n {n}"
                );
                for r in 0..n {
                    let expected = before[c][r] + -a[c] * w[r];
                    assert_eq!(bits(columns[c][r]), bits(expected), "axpy4, n {n}");
                }
            }
            let mut single = before[2].clone();
            lanes.axpy(a[1], &w, &mut single);
            for r in 0..n {
                assert_eq!(
                    bits(single[r]),
                    bits(before[2][r] + -a[1] * w[r]),
                    "axpy, n {n}"
                );
            }
            let mut lagged = vec![0.0; n + 2];
            lanes.lag_products(&w, &mut lagged);
            for (l, v) in lagged.iter().enumerate() {
                let expected = if l < n {
                    reference_dot(&w[..n - l], &w[l..])
                } else {
                    0.0
                };
                assert_eq!(bits(*v), bits(expected), "lag {l}, n {n}");
            }
        }
    }

    #[test]
    fn the_portable_lanes_sum_as_the_reference() {
        same_bits_as_the_reference(Portable);
    }

    #[test]
    fn the_avx2_lanes_sum_as_the_reference() {
        match Avx2::detect() {
            Some(avx2) => {
                /// The check, compiled for AVX2.
                struct Check;
                impl Job for Check {
                    type Output = ();
                    #[inline(always)]
                    fn run<K: Lanes>(self, lanes: K) {
                        same_bits_as_the_reference(lanes);
                    }
                }
                avx2.run(Check);
                // And called from code not compiled for AVX2.
                same_bits_as_the_reference(avx2);
            }
            None => eprintln!("this CPU has no AVX2: only the portable lanes are checked"),
        }
    }

    #[test]
    fn the_switch_holds_run_to_the_portable_kernels() {
        set_portable_only(true);
        assert!(!uses_avx2());
        set_portable_only(false);
        assert_eq!(uses_avx2(), Avx2::detect().is_some());
    }
}
