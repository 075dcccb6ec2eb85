//! The estimator allocates nothing per step once it runs: every buffer is sized when it is
//! made. Counted by the `allocation-counter` crate (a dev-dependency: it is the global
//! allocator of this crate's test binaries).

use fmu_estimator::signals::{N_CHANNELS, N_INPUTS};
use fmu_estimator::{Config, Estimator, MODES, Method, Mode};

fn sample(k: usize) -> ([f64; N_INPUTS], [f64; N_CHANNELS]) {
    let t = k as f64 * 0.02;
    let x: [f64; N_INPUTS] = std::array::from_fn(|i| {
        0.02 * ((0.4 + 0.21 * i as f64) * std::f64::consts::TAU * t).sin()
            + 0.01 * ((1.3 + 0.37 * i as f64) * std::f64::consts::TAU * t).cos()
    });
    let y = std::array::from_fn(|c| {
        (0..N_INPUTS)
            .map(|i| ((c + 2 * i) % 5) as f64 - 2.0)
            .zip(x)
            .map(|(a, b)| a * b)
            .sum::<f64>()
            + 0.3 * (x[c] * x[c + 1]).sin()
    });
    (x, y)
}

#[test]
fn no_step_allocates_after_the_estimator_is_made() {
    // The counter counts: one allocation is seen.
    let control = allocation_counter::measure(|| drop(std::hint::black_box(vec![0u8; 64])));
    assert_eq!(control.count_total, 1);
    for mode in MODES {
        for method in [Method::Delta, Method::ModifiedDelta] {
            let mut est = Estimator::new(Config {
                window: 60,
                method,
                max_neurons: 60,
                ..Config::for_mode(mode)
            })
            .expect("settings");
            let samples: Vec<_> = (0..300).map(sample).collect();
            let mut retrained = 0;
            let info = allocation_counter::measure(|| {
                for (x, y) in &samples {
                    retrained += est.step(x, y, 0.02).retrained();
                }
            });
            let allocated = info.count_total;
            // The equation-error peer trains no network; every other mode must have.
            assert!(
                retrained > 0 || mode == Mode::EquationError,
                "{mode:?} {method:?} never trained"
            );
            assert_eq!(
                allocated, 0,
                "{mode:?} {method:?}: {allocated} allocations in 300 steps"
            );
        }
    }
}
