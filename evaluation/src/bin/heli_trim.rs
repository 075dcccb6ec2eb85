//! `heli-trim [--speed M_PER_S]... [--json]`: trim, reference derivatives and natural modes of
//! the X-Cell .60 at one or more forward speeds.

use std::process::ExitCode;

use clap::Parser;
use xcell::Params;
use xcell::report::trim_report;

/// Trim, reference derivatives and natural modes of the X-Cell .60.
#[derive(Parser)]
#[command(name = "heli-trim")]
struct Options {
    /// Forward speed of a trim (m/s, 0 to 25); repeat for several (default 0, 10 and 20).
    #[arg(long = "speed", value_name = "M_PER_S")]
    speeds: Vec<f64>,
    /// Print the reports as JSON.
    #[arg(long)]
    json: bool,
}

fn main() -> ExitCode {
    let o = Options::parse();
    let speeds = if o.speeds.is_empty() {
        vec![0.0, 10.0, 20.0]
    } else {
        o.speeds
    };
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
    if o.json {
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
