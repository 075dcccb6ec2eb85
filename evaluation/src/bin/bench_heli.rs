//! `cargo run --release -p evaluation --bin bench-heli`: the plant's real-time factor at a
//! 50 Hz communication step through the FMI interface (heli.fmu loaded by cosim's importer),
//! and the cost of a step through `fmi2DoStep` against a direct Rust call of the same model.
//!
//! Blocks of the two variants alternate, so a change in machine load hits both; the median
//! block is reported. Needs `cargo xtask package` first.

use std::time::Instant;

use std::collections::HashMap;

use evaluation::EvalError;
use evaluation::bench::{median, write_report};
use evaluation::paths::packaged;
use master::fmu::Fmu;
use xcell::plant::{Plant, PlantConfig};
use xcell::{Faults, Params, yaw_gyro::YawGyro};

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

/// The benchmark takes no arguments (a misspelt one is an error, not ignored).
#[derive(clap::Parser)]
#[command(
    name = "bench-heli",
    about = "See the module documentation and the README's Speed section"
)]
struct Options {}

fn main() -> std::process::ExitCode {
    let _: Options = clap::Parser::parse();
    evaluation::run_main("bench-heli", bench)
}

fn bench() -> Result<(), EvalError> {
    let fmu =
        Fmu::open(&packaged("target/fmu/heli.fmu")?).map_err(|e| EvalError::Cosim(e.into()))?;
    let vr: HashMap<&str, u32> = fmu
        .description()
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.vr))
        .collect();
    let by_name = |n: &str| {
        vr.get(n)
            .copied()
            .ok_or_else(|| EvalError::Model(format!("heli.fmu has no variable {n}")))
    };
    let sensed = xcell::sensors::SENSED
        .iter()
        .map(|n| by_name(n))
        .collect::<Result<Vec<u32>, _>>()?;
    let inputs = [
        "delta_lon",
        "delta_lat",
        "delta_col",
        "delta_ped",
        "delta_thr",
    ]
    .iter()
    .map(|n| by_name(n))
    .collect::<Result<Vec<u32>, _>>()?;
    let fmi = |e: master::fmu::import::CallError| EvalError::Model(e.to_string());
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
            .map_err(|e| EvalError::Model(e.to_string()))?;
            let t0 = Instant::now();
            for k in 0..STEPS_PER_BLOCK {
                plant.controls.lat = lat_input(k);
                plant.step(H).map_err(|e| EvalError::Model(e.to_string()))?;
                out.copy_from_slice(&plant.outputs().sensed);
            }
            direct.push(t0.elapsed().as_secs_f64() / STEPS_PER_BLOCK as f64);
            std::hint::black_box(&out);

            for with_io in [false, true] {
                let mut inst = fmu
                    .instantiate("bench", false)
                    .map_err(|e| EvalError::Cosim(e.into()))?;
                inst.setup_experiment(None, 0.0, None).map_err(fmi)?;
                for (n, v) in &case.start {
                    inst.set_real(&[by_name(n)?], &[*v]).map_err(fmi)?;
                }
                inst.enter_initialization_mode().map_err(fmi)?;
                inst.exit_initialization_mode().map_err(fmi)?;
                let lat = [by_name("delta_lat")?];
                let mut values = [0.0; 5];
                let t0 = Instant::now();
                for k in 0..STEPS_PER_BLOCK {
                    if with_io {
                        values[1] = lat_input(k);
                        inst.set_real(&inputs, &values).map_err(fmi)?;
                    } else {
                        inst.set_real(&lat, &[lat_input(k)]).map_err(fmi)?;
                    }
                    inst.do_step(k as f64 * H, H).map_err(fmi)?;
                    if with_io {
                        inst.get_real(&sensed, &mut out).map_err(fmi)?;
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
    write_report("heli", &serde_json::Value::Array(report))
}
