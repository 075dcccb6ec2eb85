//! The OLS forward selection against a dense least-squares solution, exact recovery of a
//! sparse model, and collinear candidates.

use fmu_estimator::ols::{HoldOut, OlsWorkspace, Stop};
use nalgebra::{DMatrix, DVector};

/// A deterministic pseudo-random sequence in [-1, 1).
fn noise(seed: u64, n: usize) -> Vec<f64> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

fn candidates(rows: usize, columns: usize) -> Vec<f64> {
    let mut c = vec![1.0; rows];
    for j in 1..columns {
        c.extend(noise(j as u64, rows));
    }
    c
}

const STOP: Stop = Stop {
    goal: 0.0,
    max_regressors: 4,
    collinearity: 1e-10,
};

#[test]
fn a_sparse_model_is_recovered_exactly() {
    let (rows, columns) = (60, 20);
    let p = candidates(rows, columns);
    let col = |j: usize| &p[j * rows..(j + 1) * rows];
    let d: Vec<f64> = (0..rows)
        .map(|r| 0.7 + 2.0 * col(3)[r] - 0.5 * col(11)[r])
        .collect();
    let mut ws = OlsWorkspace::new(rows, columns);
    let sel = ws
        .select(
            &p,
            rows,
            columns,
            1,
            &d,
            Stop {
                // The residual is bookkept as d'd minus what each pick explains: exact up to
                // rounding of d'd (about 300 here), a few 1e-14.
                goal: 1e-12,
                max_regressors: 10,
                ..STOP
            },
            None,
        )
        .expect("selection");
    assert_eq!(ws.chosen(), &[0, 3, 11]);
    let w = ws.weights();
    assert!((w[0] - 0.7).abs() < 1e-12 && (w[1] - 2.0).abs() < 1e-12 && (w[2] + 0.5).abs() < 1e-12);
    assert!(sel.reached_goal && sel.mse < 1e-12, "{sel:?}");
}

#[test]
fn the_weights_are_the_least_squares_solution_on_the_chosen_columns() {
    let (rows, columns) = (50, 30);
    let p = candidates(rows, columns);
    let d = noise(99, rows);
    let mut ws = OlsWorkspace::new(rows, columns);
    let sel = ws
        .select(&p, rows, columns, 1, &d, STOP, None)
        .expect("selection");
    assert_eq!(sel.count, 4);
    let chosen = ws.chosen().to_vec();
    let a = DMatrix::from_fn(rows, chosen.len(), |r, k| p[chosen[k] * rows + r]);
    let b = DVector::from_column_slice(&d);
    let ls = a.clone().svd(true, true).solve(&b, 1e-14).expect("svd");
    for (k, w) in ws.weights().iter().enumerate() {
        assert!((w - ls[k]).abs() < 1e-10, "weight {k}: {w} vs {}", ls[k]);
    }
    let residual = &b - &a * &ls;
    assert!((residual.norm_squared() / rows as f64 - sel.mse).abs() < 1e-12);
    // Each pick had the largest error reduction ratio: the first free pick correlates most
    // with d after the bias is removed.
    let centred: Vec<f64> = {
        let m = d.iter().sum::<f64>() / rows as f64;
        d.iter().map(|x| x - m).collect()
    };
    let best = (1..columns)
        .max_by(|&i, &j| {
            let err = |c: usize| {
                let col = &p[c * rows..(c + 1) * rows];
                let m = col.iter().sum::<f64>() / rows as f64;
                let w: Vec<f64> = col.iter().map(|x| x - m).collect();
                let wd: f64 = w.iter().zip(&centred).map(|(a, b)| a * b).sum();
                wd * wd / w.iter().map(|x| x * x).sum::<f64>()
            };
            err(i).total_cmp(&err(j))
        })
        .expect("columns");
    assert_eq!(chosen[1], best);
}

#[test]
fn collinear_and_zero_candidates_are_skipped_not_inverted() {
    let rows = 40;
    let a = noise(1, rows);
    let b = noise(2, rows);
    let mut p = vec![1.0; rows];
    p.extend(&a);
    p.extend(a.iter().map(|x| 3.0 * x)); // collinear with column 1
    p.extend(vec![0.0; rows]); // zero
    p.extend(&b);
    let d: Vec<f64> = (0..rows).map(|r| a[r] + b[r]).collect();
    let mut ws = OlsWorkspace::new(rows, 5);
    let sel = ws
        .select(
            &p,
            rows,
            5,
            1,
            &d,
            Stop {
                goal: 1e-24,
                max_regressors: 5,
                collinearity: 1e-10,
            },
            None,
        )
        .expect("selection");
    assert!(ws.weights().iter().all(|w| w.is_finite()));
    assert!(!ws.chosen().contains(&3), "the zero column");
    assert!(
        !(ws.chosen().contains(&1) && ws.chosen().contains(&2)),
        "both collinear columns: {:?}",
        ws.chosen()
    );
    assert!(sel.mse < 1e-24, "{sel:?}");
}

#[test]
fn unusable_problems_are_refused() {
    let mut ws = OlsWorkspace::new(10, 3);
    let p = vec![1.0; 30];
    assert!(
        ws.select(&p, 11, 3, 1, &[0.0; 11], STOP, None).is_none(),
        "too many rows"
    );
    assert!(
        ws.select(&p, 10, 3, 1, &[0.0; 10], STOP, None).is_none(),
        "zero target"
    );
    assert!(
        ws.select(&p, 10, 3, 1, &[f64::NAN; 10], STOP, None)
            .is_none(),
        "NaN target"
    );
    let d: Vec<f64> = (0..10).map(|k| k as f64).collect();
    let wide = vec![1.0; 33];
    let held = |rows: usize| HoldOut {
        candidates: &wide,
        rows,
        d: &wide,
        patience: 2,
    };
    assert!(
        ws.select(&p, 10, 3, 1, &d, STOP, Some(&held(11))).is_none(),
        "a hold-out with more samples than the workspace holds"
    );
    assert!(
        ws.select(&p, 10, 3, 1, &d, STOP, Some(&held(0))).is_none(),
        "an empty hold-out"
    );
}
