//! Development harness: one identification flight per control through the plant library and
//! the estimator, scored against the plant's reference derivatives.
use fmu_estimator::signals::{DERIVATIVES, N_CHANNELS, N_INPUTS};
use fmu_estimator::{Config, Estimator, Method};
use fmu_heli::plant::{Plant, PlantConfig};
use fmu_heli::{Controls, Faults, Params, yaw_gyro::YawGyro};

fn m3211(t: f64, start: f64, unit: f64, amp: f64) -> f64 {
    let x = (t - start) / unit;
    if x < 0.0 {
        0.0
    } else if x < 3.0 {
        amp
    } else if x < 5.0 {
        -amp
    } else if x < 6.0 {
        amp
    } else if x < 7.0 {
        -amp
    } else {
        0.0
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let speed: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let noisy = args.get(2).map(|s| s == "noisy").unwrap_or(false);
    let mode = args.get(3).cloned().unwrap_or("thesis".into());
    let method = if args.get(4).map(|s| s == "dm").unwrap_or(false) {
        Method::Delta
    } else {
        Method::ModifiedDelta
    };
    let window: usize = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(100);
    let spread: f64 = args.get(6).and_then(|s| s.parse().ok()).unwrap_or(0.8326);
    let goal: f64 = args.get(7).and_then(|s| s.parse().ok()).unwrap_or(1e-7);
    let h = 0.02;

    let controls = [
        ("lon", 0.004),
        ("lat", 0.004),
        ("col", 0.02),
        ("ped", 0.05),
        ("thr", 0.05),
    ];
    let flights: [(&str, &[&str]); 5] = [
        ("lon", &["X_u", "X_theta", "X_a1", "M_a1", "A_a1", "A_lon"]),
        (
            "lat",
            &["Y_v", "Y_phi", "Y_b1", "L_v", "L_b1", "B_b1", "B_lat"],
        ),
        ("col", &["Z_w", "Z_col", "M_col"]),
        ("ped", &["N_r", "N_ped"]),
        ("thr", &["N_thr"]),
    ];
    let mut variant = fmu_estimator::Mode::from_name(&mode)
        .expect("mode")
        .variant();
    if std::env::var("GYRO").is_ok() {
        variant.gyro_model = true;
    }
    for (ci, (name, derivs)) in flights.iter().enumerate() {
        let config = PlantConfig {
            trim_speed: speed,
            turbulence_w20: if noisy { 7.6 } else { 0.0 },
            sensor_noise: if noisy { 0.05 } else { 0.0 },
            seed: 2011,
            ..PlantConfig::default()
        };
        let gyro = YawGyro {
            on: std::env::var("NOGYRO").is_err(),
            ..YawGyro::default()
        };
        let mut plant =
            Plant::new(Params::default(), gyro, config, Faults::default()).expect("trim");
        let refs = plant.reference_derivatives().to_vec();
        let cfg = Config {
            window,
            method,
            spread,
            goal,
            variant,
            max_neurons: window,
            ..Config::default()
        };
        let mut est = Estimator::new(cfg).expect("config");
        let n = 500;
        let mut hits = vec![(0usize, 0usize, Vec::new()); DERIVATIVES.len()];
        let mut counted = 0;
        let t0 = std::time::Instant::now();
        for k in 0..n {
            let t = k as f64 * h;
            let mut c = [0.0; 5];
            c[ci] = m3211(t, 0.2, 0.5, controls[ci].1);
            let o = plant.outputs();
            let s = &o.sensed;
            // sensed: u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot
            let inputs: [f64; N_INPUTS] = [
                s[0], s[1], s[2], s[6], s[7], s[8], s[3], s[4], s[9], s[10], c[0], c[1], c[2],
                c[3], c[4],
            ];
            let channels: [f64; N_CHANNELS] =
                [s[11], s[12], s[13], s[14], s[15], s[16], s[17], s[18]];
            est.step(&inputs, &channels, h);
            plant.controls = Controls::from_array(c);
            plant.step(h).expect("step");
            if let Ok(name) = std::env::var("TRACE") {
                if let Some(j) = fmu_estimator::signals::derivative(&name) {
                    if DERIVATIVES[j].channel
                        == DERIVATIVES
                            .iter()
                            .position(|_| true)
                            .map(|_| DERIVATIVES[j].channel)
                            .unwrap_or(0)
                        && derivs.contains(&DERIVATIVES[j].name)
                        && k % 5 == 0
                    {
                        let o = est.outputs()[j];
                        eprintln!("{t:6.2} {:10.4} {:8.4} {}", o.value, o.ci95, o.ok);
                    }
                }
            }
            if k + 1 >= window {
                counted += 1;
                for (j, d) in DERIVATIVES.iter().enumerate() {
                    let r = refs
                        .iter()
                        .find(|x| x.name == d.name)
                        .map(|x| x.value)
                        .unwrap_or(f64::NAN);
                    let out = est.outputs()[j];
                    if out.estimated {
                        let ape = ((out.value - r) / r).abs();
                        if ape <= 0.05 {
                            hits[j].0 += 1;
                        }
                        if ape <= 0.40 {
                            hits[j].1 += 1;
                        }
                        hits[j].2.push(ape);
                    } else {
                        hits[j].2.push(f64::INFINITY);
                    }
                }
            }
        }
        let wall = t0.elapsed().as_secs_f64();
        if std::env::var("VERBOSE").is_ok() {
            println!(
                "{name} flight ({:.2} ms/step, {} retrains, nets {:?}):",
                wall / n as f64 * 1e3,
                est.retrains(),
                (0..8).map(|c| est.net_size(c)).collect::<Vec<_>>()
            );
        }
        for (j, d) in DERIVATIVES.iter().enumerate() {
            if !derivs.contains(&d.name) {
                continue;
            }
            let r = refs
                .iter()
                .find(|x| x.name == d.name)
                .map(|x| x.value)
                .unwrap_or(f64::NAN);
            let mut a = hits[j].2.clone();
            a.sort_by(f64::total_cmp);
            let med = a[a.len() / 2];
            let out = est.outputs()[j];
            println!(
                "  {:8} {:10.4} {:10.4} {:6.1} {:6.1} {:8.3}",
                d.name,
                r,
                out.value,
                100.0 * hits[j].0 as f64 / counted as f64,
                100.0 * hits[j].1 as f64 / counted as f64,
                med
            );
        }
    }
}
