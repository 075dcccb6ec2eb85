//! Sobol' points (Sobol' 1967) for campaign samples: a low-discrepancy sequence whose first
//! 2^m points put exactly one point in each of 2^m equal intervals of every parameter (and
//! fill two-dimensional projections nearly as evenly), so means over a campaign converge
//! faster than with independent draws. Direction numbers of Joe and Kuo (2008, "Constructing
//! Sobol sequences with better two-dimensional projections", SIAM J. Sci. Comput. 30,
//! 2635-2654; their file new-joe-kuo-6.21201) for the first [`MAX_DIMS`] dimensions, points
//! in Gray-code order (Antonov and Saleev 1979), each coordinate XOR-ed with a random digital
//! shift drawn from the campaign seed, which keeps those properties and makes the points
//! differ from campaign seed to campaign seed.

/// Bits of each coordinate.
const BITS: usize = 32;

/// The dimensions this sequence provides (parameters sampled at once).
pub const MAX_DIMS: usize = 21;

/// Dimensions 2 to [`MAX_DIMS`]: the degree s of the primitive polynomial, its inner
/// coefficients a (bits a_1 ... a_{s-1}, a_1 the highest), and the initial m_1 ... m_s.
const PRIMITIVES: [(usize, u32, &[u32]); MAX_DIMS - 1] = [
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
    (5, 4, &[1, 1, 5, 5, 5]),
    (5, 7, &[1, 1, 7, 11, 19]),
    (5, 11, &[1, 1, 5, 1, 1]),
    (5, 13, &[1, 1, 1, 3, 11]),
    (5, 14, &[1, 3, 5, 5, 31]),
    (6, 1, &[1, 3, 3, 9, 7, 49]),
    (6, 13, &[1, 1, 1, 15, 21, 21]),
    (6, 16, &[1, 3, 1, 13, 27, 49]),
    (6, 19, &[1, 1, 1, 15, 7, 5]),
    (6, 22, &[1, 3, 1, 15, 13, 25]),
    (6, 25, &[1, 1, 5, 5, 19, 61]),
    (7, 1, &[1, 3, 7, 11, 23, 15, 103]),
    (7, 4, &[1, 3, 7, 13, 13, 15, 69]),
];

/// The direction integers v_1 ... v_32 of dimension `d` (0-based): v_k = m_k 2^(32-k).
fn directions(d: usize) -> [u32; BITS] {
    let mut m = [0u32; BITS];
    match d.checked_sub(1).and_then(|i| PRIMITIVES.get(i)) {
        None => m = [1; BITS],
        Some(&(s, a, initial)) => {
            m[..s].copy_from_slice(initial);
            for k in s..BITS {
                // m_k = 2 a_1 m_{k-1} ^ 4 a_2 m_{k-2} ^ ... ^ 2^s m_{k-s} ^ m_{k-s}.
                let mut next = m[k - s] ^ (m[k - s] << s);
                for j in 1..s {
                    if (a >> (s - 1 - j)) & 1 == 1 {
                        next ^= m[k - j] << j;
                    }
                }
                m[k] = next;
            }
        }
    }
    let mut v = [0u32; BITS];
    for (k, (v, m)) in v.iter_mut().zip(m).enumerate() {
        *v = m << (BITS - 1 - k);
    }
    v
}

/// The first `count` points in `dims` ≤ [`MAX_DIMS`] dimensions as 32-bit integers, without
/// shift, in Gray-code order (the first is 0).
pub fn integers(count: usize, dims: usize) -> Vec<Vec<u32>> {
    let v: Vec<[u32; BITS]> = (0..dims.min(MAX_DIMS)).map(directions).collect();
    let mut x = vec![0u32; v.len()];
    let mut out = Vec::with_capacity(count);
    for n in 0..count {
        out.push(x.clone());
        // The next point flips the direction of the lowest zero bit of n.
        let c = (n.trailing_ones() as usize).min(BITS - 1);
        for (x, v) in x.iter_mut().zip(&v) {
            *x ^= v[c];
        }
    }
    out
}

/// The first `count` points in `dims` ≤ [`MAX_DIMS`] dimensions, each coordinate shifted by
/// XOR with `shifts[d]` and mapped into (0, 1) at the middle of its 2^-32 cell.
pub fn points(count: usize, dims: usize, shifts: &[u32]) -> Vec<Vec<f64>> {
    let scale = (1u64 << BITS) as f64;
    integers(count, dims)
        .into_iter()
        .map(|p| {
            p.iter()
                .zip(shifts)
                .map(|(x, s)| (f64::from(x ^ s) + 0.5) / scale)
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_dimension_puts_one_point_in_each_dyadic_interval() {
        let shifts: Vec<u32> = (0..MAX_DIMS as u32)
            .map(|d| d.wrapping_mul(0x9e37_79b9))
            .collect();
        for m in [1, 4, 7] {
            let n = 1usize << m;
            let p = points(n, MAX_DIMS, &shifts);
            for d in 0..MAX_DIMS {
                let mut cells: Vec<usize> = p.iter().map(|x| (x[d] * n as f64) as usize).collect();
                cells.sort_unstable();
                assert_eq!(cells, (0..n).collect::<Vec<_>>(), "dimension {d}, 2^{m}");
            }
        }
    }

    #[test]
    fn the_first_dimensions_are_the_textbook_sequence() {
        // Dimension 1 is the van der Corput sequence in Gray-code order (0, 1/2, 3/4, 1/4);
        // dimension 2 (m_1 = 1, m_2 = 3) goes 0, 1/2, 1/4, 3/4.
        let (half, quarter) = (1u32 << 31, 1u32 << 30);
        let p = integers(4, 2);
        assert_eq!(p[0], [0, 0]);
        assert_eq!(p[1], [half, half]);
        assert_eq!(p[2], [half | quarter, quarter]);
        assert_eq!(p[3], [quarter, half | quarter]);
    }

    #[test]
    fn the_direction_numbers_are_scipys() {
        // m_1 ... m_12 of every dimension as scipy 1.17.1 gives them
        // (`qmc.Sobol(d=21, scramble=False, bits=32)`: the point at position 2^k - 1 is v_k),
        // which exercises the recurrence beyond each polynomial's initial values.
        let expected: [[u32; 12]; MAX_DIMS] = [
            [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1],
            [1, 3, 5, 15, 17, 51, 85, 255, 257, 771, 1285, 3855],
            [1, 3, 3, 9, 29, 23, 71, 197, 209, 627, 1907, 1369],
            [1, 3, 1, 5, 31, 29, 81, 147, 433, 149, 719, 3693],
            [1, 1, 1, 11, 31, 55, 61, 157, 181, 191, 1291, 3851],
            [1, 1, 3, 3, 25, 9, 43, 251, 449, 449, 1347, 323],
            [1, 3, 5, 13, 11, 37, 31, 227, 381, 143, 241, 3889],
            [1, 1, 5, 5, 17, 9, 9, 45, 237, 633, 65, 1601],
            [1, 1, 5, 5, 5, 53, 53, 113, 113, 353, 1873, 785],
            [1, 1, 7, 11, 19, 37, 69, 91, 103, 871, 913, 1009],
            [1, 1, 5, 1, 1, 27, 79, 35, 175, 695, 1021, 2333],
            [1, 1, 1, 3, 11, 43, 75, 43, 425, 37, 1813, 1317],
            [1, 3, 5, 5, 31, 35, 113, 51, 31, 133, 1197, 1511],
            [1, 3, 3, 9, 7, 49, 33, 163, 483, 681, 2023, 2129],
            [1, 1, 1, 15, 21, 21, 77, 157, 61, 371, 1001, 2257],
            [1, 3, 1, 13, 27, 49, 35, 133, 331, 475, 1389, 1707],
            [1, 1, 1, 15, 7, 5, 123, 103, 287, 321, 1109, 255],
            [1, 3, 1, 15, 13, 25, 27, 109, 131, 897, 1687, 2495],
            [1, 1, 5, 5, 19, 61, 87, 187, 463, 599, 225, 3331],
            [1, 3, 7, 11, 23, 15, 103, 65, 67, 327, 75, 2135],
            [1, 3, 7, 13, 13, 15, 69, 81, 339, 887, 733, 925],
        ];
        for (d, want) in expected.iter().enumerate() {
            let v = directions(d);
            let m: Vec<u32> = (0..12).map(|k| v[k] >> (BITS - 1 - k)).collect();
            assert_eq!(m, want, "dimension {}", d + 1);
        }
        let p = integers(1 << 12, MAX_DIMS);
        for k in 1..=12 {
            for d in 0..MAX_DIMS {
                assert_eq!(p[(1 << k) - 1][d] >> (BITS - k), expected[d][k - 1]);
            }
        }
    }
}
