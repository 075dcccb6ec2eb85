//! The online estimator on data whose derivatives are known exactly (a linear map of
//! independently excited inputs), and its behaviour on bad input: a NaN sample, a window not
//! yet full, constant and collinear inputs, settings out of range; determinism and state
//! round trips.

use fmu_estimator::signals::{CHANNELS, DERIVATIVES, FIRST_CONTROL, N_CHANNELS, N_INPUTS};
use fmu_estimator::{Config, ConfigError, Estimator, Method, Mode, Variant};

const H: f64 = 0.02;

/// The true derivative of channel `c` with input `i` of the synthetic system: the
/// derivatives of the estimator's list get distinct values, sized so that each explains a
/// share of its channel comparable to the others' (the estimator calls a derivative that
/// explains almost nothing of its channel not identifiable), every other pair a small one.
fn truth(c: usize, i: usize) -> f64 {
    DERIVATIVES
        .iter()
        .enumerate()
        .find(|(_, d)| d.channel == c && d.input == i)
        .map_or(0.05 * ((c * N_INPUTS + i) % 7) as f64 - 0.15, |(k, _)| {
            (1.0 + k as f64) * if k % 2 == 0 { 1.0 } else { -0.7 } / scale(i)
        })
}

/// The amplitude of input `i` in [`excitation`].
fn scale(i: usize) -> f64 {
    match i {
        0..=2 => 1.0,
        3..=5 => 0.1,
        6..=9 => 0.02,
        _ => 0.01,
    }
}

/// Input `i` at step `k`: a sum of two sines at frequencies no other input shares, in units
/// the estimator's thresholds expect (velocities ~1 m/s, rates ~0.1, angles ~0.02, controls
/// ~0.01).
fn excitation(i: usize, k: usize) -> f64 {
    let t = k as f64 * H;
    let f1 = 0.31 + 0.173 * i as f64;
    let f2 = 1.07 + 0.291 * i as f64;
    scale(i)
        * ((std::f64::consts::TAU * f1 * t).sin()
            + 0.5 * (std::f64::consts::TAU * f2 * t + i as f64).sin())
}

fn sample(k: usize) -> ([f64; N_INPUTS], [f64; N_CHANNELS]) {
    let x: [f64; N_INPUTS] = std::array::from_fn(|i| excitation(i, k));
    let y = std::array::from_fn(|c| (0..N_INPUTS).map(|i| truth(c, i) * x[i]).sum());
    (x, y)
}

/// A mode's switches without the servo models (the synthetic data have none).
fn without_servos(mode: Mode) -> Variant {
    Variant {
        servo_model: false,
        ..mode.variant()
    }
}

fn config(variant: Variant, method: Method, window: usize) -> Config {
    Config {
        window,
        method,
        max_neurons: window,
        variant,
        ..Config::default()
    }
}

fn run(config: &Config, steps: usize) -> Estimator {
    run_counting_ok(config, steps).0
}

/// Runs `steps` steps and counts, per derivative, the steps at which it was `.ok`.
fn run_counting_ok(config: &Config, steps: usize) -> (Estimator, Vec<usize>) {
    let mut est = Estimator::new(config.clone()).expect("valid settings");
    let mut ok = vec![0; DERIVATIVES.len()];
    for k in 0..steps {
        let (x, y) = sample(k);
        est.step(&x, &y, H);
        for (n, o) in ok.iter_mut().zip(est.outputs()) {
            *n += usize::from(o.ok);
        }
    }
    (est, ok)
}

#[test]
fn every_derivative_of_a_linear_system_is_recovered_by_dm_and_mdm() {
    for mode in [Mode::Linear, Mode::Adaptive] {
        for method in [Method::Delta, Method::ModifiedDelta] {
            let (est, ok) = run_counting_ok(&config(without_servos(mode), method, 100), 400);
            for (k, d) in DERIVATIVES.iter().enumerate() {
                let o = est.outputs()[k];
                let want = truth(d.channel, d.input);
                assert!(o.estimated, "{mode:?} {method:?} {}: no estimate", d.name);
                // The inputs are sums of two sines: in some windows a pair of them is nearly
                // collinear (a variance inflation above 100) and the estimate is not .ok
                // there; in most it is.
                assert!(
                    ok[k] > 100,
                    "{mode:?} {method:?} {}: .ok on {} of 300 full windows",
                    d.name,
                    ok[k]
                );
                // 3%: selection stops at the MSE goal (1e-7), leaving out regressors whose
                // share is below it; what they explain shifts onto correlated ones (at most
                // 2.2%, X_theta in the linear mode by MDM; the adaptive mode stays under 1.1%).
                assert!(
                    ((o.value - want) / want).abs() < 0.03,
                    "{mode:?} {method:?} {}: {} for {want}",
                    d.name,
                    o.value
                );
                assert!(o.ci95 >= 0.0);
            }
        }
    }
}

#[test]
fn the_thesis_mode_runs_on_the_same_data_without_nan() {
    for method in [Method::Delta, Method::ModifiedDelta] {
        let est = run(&config(Variant::THESIS, method, 50), 120);
        assert!(
            est.outputs()
                .iter()
                .all(|o| o.value.is_finite() && o.ci95.is_finite())
        );
        assert!(est.retrains() > 0);
    }
}

#[test]
fn nothing_is_published_before_the_window_is_full() {
    let est = run(&Config::for_mode(Mode::Adaptive), 99);
    assert_eq!(est.window_len(), 99);
    assert!(
        est.outputs()
            .iter()
            .all(|o| o.value == 0.0 && !o.ok && !o.estimated)
    );
    assert!((0..N_CHANNELS).all(|c| est.net_size(c) == 0));
}

#[test]
fn a_nan_sample_is_refused_and_the_estimates_held() {
    let cfg = config(without_servos(Mode::Adaptive), Method::ModifiedDelta, 100);
    let mut est = run(&cfg, 250);
    let before = *est.outputs();
    assert!(
        before.iter().filter(|o| o.ok).count() > 2,
        "some estimates are .ok"
    );
    let (mut x, y) = sample(250);
    x[3] = f64::NAN;
    let report = est.step(&x, &y, H);
    assert!(report.refused);
    for (a, b) in before.iter().zip(est.outputs()) {
        assert_eq!(a.value.to_bits(), b.value.to_bits());
        assert!(!b.ok && b.estimated);
    }
    let (x, mut y) = sample(251);
    y[0] = f64::INFINITY;
    assert!(est.step(&x, &y, H).refused, "an infinite channel too");
    let (x, y) = sample(252);
    assert!(est.step(&x, &y, f64::NAN).refused, "a NaN step length too");
    let (x, y) = sample(253);
    assert!(!est.step(&x, &y, H).refused);
    assert!(
        est.outputs()
            .iter()
            .zip(&before)
            .all(|(now, was)| now.ok == was.ok),
        "a good sample restores .ok (a missing sample is no evidence against an estimate)"
    );
}

#[test]
fn constant_and_collinear_inputs_give_no_nan() {
    for mode in [Mode::Thesis, Mode::Scaled, Mode::Adaptive] {
        for method in [Method::Delta, Method::ModifiedDelta] {
            let mut est = Estimator::new(config(mode.variant(), method, 30)).expect("settings");
            // Everything constant: nothing to learn.
            for _ in 0..60 {
                est.step(&[0.25; N_INPUTS], &[1.0; N_CHANNELS], H);
            }
            assert!(
                est.outputs()
                    .iter()
                    .all(|o| o.value.is_finite() && !o.estimated),
                "{mode:?} {method:?}: {:?}",
                est.outputs().iter().find(|o| o.estimated)
            );
            // Collinear: every state input the same signal, the controls another.
            for k in 0..120 {
                let (x, y) = sample(k);
                let mut xc = x;
                let (states, controls) = xc.split_at_mut(FIRST_CONTROL);
                states.fill(x[0]);
                controls.fill(x[FIRST_CONTROL]);
                est.step(&xc, &y, H);
            }
            assert!(
                est.outputs()
                    .iter()
                    .all(|o| o.value.is_finite() && !o.ci95.is_nan()),
                "{mode:?} {method:?}"
            );
        }
    }
}

#[test]
fn settings_out_of_range_are_refused() {
    let bad = |f: fn(&mut Config)| {
        let mut c = Config::for_mode(Mode::Adaptive);
        f(&mut c);
        Estimator::new(c).expect_err("refused")
    };
    assert!(matches!(
        bad(|c| c.window = 5),
        ConfigError::OutOfRange { name: "window", .. }
    ));
    assert!(matches!(
        bad(|c| c.spread = 0.0),
        ConfigError::OutOfRange { name: "spread", .. }
    ));
    assert!(matches!(
        bad(|c| c.goal = f64::NAN),
        ConfigError::OutOfRange { name: "goal", .. }
    ));
    assert!(matches!(
        bad(|c| c.max_neurons = 0),
        ConfigError::OutOfRange {
            name: "max_neurons",
            ..
        }
    ));
    assert!(matches!(
        bad(|c| c.variant.prefilter_hz = Some(-1.0)),
        ConfigError::OutOfRange {
            name: "prefilter_hz",
            ..
        }
    ));
    for collinearity in [-1e-12, 1.0, f64::NAN] {
        let mut c = Config::for_mode(Mode::Thesis);
        c.variant.collinearity = collinearity;
        assert!(matches!(
            Estimator::new(c).expect_err("refused"),
            ConfigError::OutOfRange {
                name: "collinearity",
                ..
            }
        ));
    }
    let msg = bad(|c| c.window = 501).to_string();
    assert!(
        msg.contains("window = 501") && msg.contains("10 to 500"),
        "{msg}"
    );
}

#[test]
fn same_data_same_bits_and_a_restored_state_continues_bit_for_bit() {
    let cfg = config(without_servos(Mode::Variable), Method::ModifiedDelta, 60);
    let a = run(&cfg, 200);
    let b = run(&cfg, 200);
    for (x, y) in a.outputs().iter().zip(b.outputs()) {
        assert_eq!(x.value.to_bits(), y.value.to_bits());
        assert_eq!(x.ci95.to_bits(), y.ci95.to_bits());
    }
    let original = restored_goes_on_bit_for_bit(&cfg);
    assert!(original.retrains() > 0);
}

/// Runs `cfg` 150 samples, saves and restores the estimator, flies both 70 more and checks
/// that they agree bit for bit (values, intervals, trainings); the original.
fn restored_goes_on_bit_for_bit(cfg: &Config) -> Estimator {
    let mut original = run(cfg, 150);
    let bytes = bincode::serialize(&original).expect("serialize");
    let mut restored: Estimator = bincode::deserialize(&bytes).expect("deserialize");
    restored.check_restored().expect("consistent");
    for k in 150..220 {
        let (x, y) = sample(k);
        original.step(&x, &y, H);
        restored.step(&x, &y, H);
    }
    for (x, y) in original.outputs().iter().zip(restored.outputs()) {
        assert_eq!(x.value.to_bits(), y.value.to_bits());
        assert_eq!(x.ci95.to_bits(), y.ci95.to_bits());
    }
    assert_eq!(original.retrains(), restored.retrains());
    original
}

/// With the noise correction on, its state (the sensed inputs' noise over the window, the
/// network values and corrections in use) is part of the estimator's: a restored one goes on
/// bit for bit, and a noise-free flight is left as it was.
#[test]
fn the_noise_correction_restores_bit_for_bit_and_leaves_noise_free_data_alone() {
    let plain = config(without_servos(Mode::Adaptive), Method::ModifiedDelta, 60);
    let cfg = Config {
        variant: Variant {
            noise_correction: true,
            ..plain.variant
        },
        ..plain.clone()
    };
    let original = restored_goes_on_bit_for_bit(&cfg);
    // These samples are noise-free and smooth: the third differences that measure the noise
    // are the motion's own, and the correction moves no estimate by more than 1%.
    let reference = run(&plain, 220);
    for (k, (x, y)) in original
        .outputs()
        .iter()
        .zip(reference.outputs())
        .enumerate()
    {
        let tolerance = 0.01 * y.value.abs() + 1e-12;
        assert!(
            (x.value - y.value).abs() <= tolerance,
            "{}: {} against {}",
            DERIVATIVES[k].name,
            x.value,
            y.value
        );
    }
}

#[test]
fn a_disabled_channel_is_never_trained() {
    let mut cfg = config(without_servos(Mode::Adaptive), Method::ModifiedDelta, 50);
    let az = CHANNELS.iter().position(|c| *c == "az").expect("az");
    cfg.channels[az] = false;
    let est = run(&cfg, 120);
    for (k, d) in DERIVATIVES.iter().enumerate() {
        assert_eq!(est.outputs()[k].estimated, d.channel != az, "{}", d.name);
    }
}

/// The real-time modes: when the window fills every channel is due at once; they train one
/// phase per step (a snapshot, then two phases per channel in the adaptive mode), never two
/// channels in a step, and all have networks within 1 + 2 × 8 steps. A state saved at any
/// step of that sequence, a training half done, continues bit for bit.
#[test]
fn phased_training_trains_one_channel_at_a_time_and_restores_mid_training() {
    let cfg = config(without_servos(Mode::Adaptive), Method::ModifiedDelta, 60);
    let mut est = Estimator::new(cfg.clone()).expect("valid settings");
    let mut saved = Vec::new();
    let mut trained_at = Vec::new();
    for k in 0..60 + 17 {
        let (x, y) = sample(k);
        saved.push(bincode::serialize(&est).expect("serialize"));
        let report = est.step(&x, &y, H);
        assert!(
            report.retrained() <= 1,
            "step {k}: {} channels",
            report.retrained()
        );
        if report.retrained() == 1 {
            trained_at.push(k);
        }
    }
    assert_eq!(trained_at.len(), N_CHANNELS, "trained at {trained_at:?}");
    let unestimated: Vec<_> = DERIVATIVES
        .iter()
        .zip(est.outputs())
        .filter(|(_, o)| !o.estimated)
        .map(|(d, _)| d.name)
        .collect();
    assert!(unestimated.is_empty(), "never estimated: {unestimated:?}");
    let end = bincode::serialize(&est.outputs()).expect("outputs");
    for (k, state) in saved.iter().enumerate().skip(58) {
        let mut restored: Estimator = bincode::deserialize(state).expect("deserialize");
        restored.check_restored().expect("a consistent state");
        for j in k..60 + 17 {
            let (x, y) = sample(j);
            restored.step(&x, &y, H);
        }
        assert_eq!(
            bincode::serialize(&restored.outputs()).expect("outputs"),
            end,
            "restored before step {k}"
        );
    }
}

/// Appendix C: the thesis mode trains every due channel in the same step.
#[test]
fn the_thesis_mode_trains_every_due_channel_at_once() {
    let cfg = config(Mode::Thesis.variant(), Method::ModifiedDelta, 60);
    let mut est = Estimator::new(cfg).expect("valid settings");
    let most = (0..80)
        .map(|k| {
            let (x, y) = sample(k);
            est.step(&x, &y, H).retrained()
        })
        .max();
    assert_eq!(most, Some(N_CHANNELS));
}

/// The per-input estimates (appendix C's `par_est` column, for the row bookkeeping of the
/// reproduction) are, for the estimator's own derivatives, the values it publishes: at every
/// step a channel's network is new, its entry for a derivative's input equals that output,
/// and the entries follow the network's inputs, the window's active ones.
#[test]
fn the_per_input_estimates_are_the_published_ones_where_they_meet() {
    let cfg = config(Mode::Thesis.variant(), Method::ModifiedDelta, 60);
    let mut est = Estimator::new(cfg).expect("valid settings");
    let mut compared = 0;
    for k in 0..90 {
        let (x, y) = sample(k);
        let report = est.step(&x, &y, H);
        for (c, _) in CHANNELS
            .iter()
            .enumerate()
            .filter(|&(c, _)| report.trained[c])
        {
            let active = est.active_inputs().to_vec();
            let values = est.input_estimates(c);
            assert_eq!(values.len(), active.len(), "step {k}, channel {c}");
            for (d, o) in DERIVATIVES.iter().zip(est.outputs()) {
                if d.channel != c {
                    continue;
                }
                let Some(position) = active.iter().position(|&i| i == d.input) else {
                    continue;
                };
                assert_eq!(values[position].to_bits(), o.value.to_bits(), "{}", d.name);
                compared += 1;
            }
        }
    }
    assert!(compared >= DERIVATIVES.len(), "compared {compared}");
    assert!(est.input_estimates(N_CHANNELS).is_empty());
}
