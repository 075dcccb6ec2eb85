//! `heli-trim [--speed M_PER_S]... [--json]`: trim, reference derivatives and natural modes of
//! the X-Cell .60 at one or more forward speeds.

use std::process::ExitCode;

use fmu_heli::Params;
use fmu_heli::report::trim_report;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut speeds = Vec::new();
    let mut json = false;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--json" => json = true,
            "--speed" => {
                let Some(v) = args.get(i + 1).and_then(|s| s.parse::<f64>().ok()) else {
                    eprintln!("heli-trim: --speed needs a number in m/s");
                    return ExitCode::from(2);
                };
                speeds.push(v);
                i += 1;
            }
            "-h" | "--help" => {
                println!(
                    "usage: heli-trim [--speed M_PER_S]... [--json]\n  default speeds: 0 10 20"
                );
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("heli-trim: unknown argument {other:?} (try --help)");
                return ExitCode::from(2);
            }
        }
        i += 1;
    }
    if speeds.is_empty() {
        speeds = vec![0.0, 10.0, 20.0];
    }
    let params = Params::default();
    let mut reports = Vec::new();
    for v in speeds {
        match trim_report(&params, v) {
            Ok(r) => reports.push(r),
            Err(e) => {
                eprintln!("heli-trim: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    if json {
        match serde_json::to_string_pretty(&reports) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("heli-trim: {e}");
                return ExitCode::FAILURE;
            }
        }
    } else {
        for r in &reports {
            println!("{}", r.table());
        }
    }
    ExitCode::SUCCESS
}
