//! `cargo run --release -p testbed-tests --bin bench-heli`: the plant's real-time factor at a
//! 50 Hz communication step through the FMI interface (heli.fmu imported by rust-fmi), and
//! the cost of a step through `fmi2DoStep` against a direct Rust call of the same model.
//!
//! Blocks of the two variants alternate, so a change in machine load hits both; the median
//! block is reported. Needs `cargo xtask package` first.

use std::time::Instant;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmu_heli::plant::{Plant, PlantConfig};
use fmu_heli::{Faults, Params, yaw_gyro::YawGyro};
use testbed_tests::bench::median;
use testbed_tests::{fmu_path, value_references, workspace_root};

const H: f64 = 0.02;
const STEPS_PER_BLOCK: usize = 3000; // 60 s of flight
const BLOCKS: usize = 7;

fn lat_input(k: usize) -> f64 {
    if k % 100 < 50 { 0.01 } else { -0.01 }
}

struct Case {
    name: &'static str,
    config: PlantConfig,
    start: Vec<(&'static str, f64)>,
}

fn main() {
    let import: Fmi2Import = fmi::import::from_path(fmu_path("heli")).expect("import heli.fmu");
    let vr = value_references(&import);
    let sensed: Vec<u32> = fmu_heli::sensors::SENSED.iter().map(|n| vr[*n]).collect();
    let inputs: Vec<u32> = [
        "delta_lon",
        "delta_lat",
        "delta_col",
        "delta_ped",
        "delta_thr",
    ]
    .iter()
    .map(|n| vr[*n])
    .collect();
    let cases = [
        Case {
            name: "hover, calm",
            config: PlantConfig::default(),
            start: vec![],
        },
        Case {
            name: "10 m/s, light turbulence, 5% noise",
            config: PlantConfig {
                trim_speed: 10.0,
                turbulence_w20: 7.6,
                sensor_noise: 0.05,
                ..PlantConfig::default()
            },
            start: vec![
                ("trim_speed", 10.0),
                ("turbulence_W20", 7.6),
                ("sensor_noise", 0.05),
            ],
        },
    ];
    let mut report = Vec::new();
    println!(
        "heli.fmu at a 50 Hz communication step, {BLOCKS} alternating blocks of {STEPS_PER_BLOCK} steps, medians\n"
    );
    println!(
        "{:<36} {:>12} {:>12} {:>12} {:>10} {:>10}",
        "case", "direct [us]", "doStep [us]", "+set/get [us]", "overhead", "RTF (FMI)"
    );
    for case in &cases {
        let mut direct = Vec::new();
        let mut do_step = Vec::new();
        let mut full = Vec::new();
        let mut out = vec![0.0; sensed.len()];
        for _ in 0..BLOCKS {
            // Direct Rust: the same Plant the FMU wraps, inputs set and outputs read as fields.
            let mut plant = Plant::new(
                Params::default(),
                YawGyro::default(),
                case.config.clone(),
                Faults::default(),
            )
            .expect("trim");
            let t0 = Instant::now();
            for k in 0..STEPS_PER_BLOCK {
                plant.controls.lat = lat_input(k);
                plant.step(H).expect("step");
                out.copy_from_slice(&plant.outputs().sensed);
            }
            direct.push(t0.elapsed().as_secs_f64() / STEPS_PER_BLOCK as f64);
            std::hint::black_box(&out);

            for with_io in [false, true] {
                let mut inst = import
                    .instantiate_cs("bench", false, false)
                    .expect("instantiate");
                Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
                for (n, v) in &case.start {
                    inst.set_real(&[vr[*n]], &[*v]).expect("start value");
                }
                Common::enter_initialization_mode(&mut inst).expect("init");
                Common::exit_initialization_mode(&mut inst).expect("init");
                let lat = [vr["delta_lat"]];
                let mut values = [0.0; 5];
                let t0 = Instant::now();
                for k in 0..STEPS_PER_BLOCK {
                    if with_io {
                        values[1] = lat_input(k);
                        inst.set_real(&inputs, &values).expect("set");
                    } else {
                        inst.set_real(&lat, &[lat_input(k)]).expect("set");
                    }
                    CoSimulation::do_step(&inst, k as f64 * H, H, true).expect("step");
                    if with_io {
                        inst.get_real(&sensed, &mut out).expect("get");
                    }
                }
                let per_step = t0.elapsed().as_secs_f64() / STEPS_PER_BLOCK as f64;
                if with_io {
                    full.push(per_step)
                } else {
                    do_step.push(per_step)
                }
            }
        }
        let (d, s, f) = (median(direct), median(do_step), median(full));
        let overhead = (s - d) / d;
        println!(
            "{:<36} {:>12.2} {:>12.2} {:>12.2} {:>9.2}% {:>10.0}",
            case.name,
            d * 1e6,
            s * 1e6,
            f * 1e6,
            overhead * 100.0,
            H / f
        );
        report.push(serde_json::json!({
            "case": case.name,
            "direct_us_per_step": d * 1e6,
            "fmi_do_step_us_per_step": s * 1e6,
            "fmi_with_5_sets_and_19_gets_us_per_step": f * 1e6,
            "fmi_overhead_fraction": overhead,
            "real_time_factor_through_fmi": H / f,
        }));
    }
    println!("\noverhead = (doStep - direct) / direct, both reading the same outputs;");
    println!(
        "RTF = 0.02 s / wall time per step with 5 inputs set and 19 outputs read through FMI."
    );
    let dir = workspace_root().join("target/bench");
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join("heli.json");
    match std::fs::write(
        &path,
        serde_json::to_string_pretty(&report).unwrap_or_default(),
    ) {
        Ok(()) => println!("wrote {}", path.display()),
        Err(e) => eprintln!("could not write {}: {e}", path.display()),
    }
}
