//! `cargo run --release -p evaluation --bin estimator-eval -- [--quick] [--out DIR]
//! [--threads N] [--no-plots]`: the estimator's accuracy table.
//!
//! For hover, 10 m/s and 20 m/s, ideal and noisy, every mode, DM and MDM, windows 50, 100 and
//! 150: one identification flight per control (a 3211 multistep, thesis 4.6), each derivative
//! scored on the flight that excites it (appendix C) by the share of steps after the first
//! full window within 5% and 40% of the plant's reference and the median absolute percentage
//! error. Writes DIR/table.csv, DIR/table.md and DIR/plots/*.png (estimate, 95% interval and
//! reference over time, thesis and adaptive modes, MDM, window 150). `--quick`: hover and
//! 20 m/s, modes thesis and adaptive, MDM, window 100. The output is the same bit for bit
//! whatever the number of threads.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use clap::Parser;
use evaluation::estimation::{
    Case, FLIGHTS, METHODS, Row, SPEEDS, STEP, Setting, WINDOWS, evaluate_flight, method_name,
    simulate,
};
use evaluation::paths::workspace_root;
use fmu_estimator::signals::{DERIVATIVES, N_DERIVATIVES};
use fmu_estimator::{DerivativeOutput, MODES, Method, Mode};
use master::tabular::markdown_header;

/// The derivatives of the goals.
const GOAL_DERIVATIVES: [&str; 7] = ["L_b1", "M_a1", "A_a1", "A_lon", "B_b1", "B_lat", "Z_col"];

/// The estimator's accuracy table: every mode, method and window on the identification
/// flights at 0, 10 and 20 m/s, ideal and noisy.
#[derive(Parser)]
#[command(name = "estimator-eval")]
struct Options {
    /// Hover and 20 m/s, modes thesis and adaptive, MDM, window 100 only.
    #[arg(long)]
    quick: bool,
    /// Output directory (default out/estimation).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..))]
    threads: u16,
    /// No plots.
    #[arg(long)]
    no_plots: bool,
}

impl Options {
    fn out(&self) -> PathBuf {
        self.out
            .clone()
            .unwrap_or_else(|| workspace_root().join("out/estimation"))
    }
}

/// A unit of work: one flight at one condition and case.
#[derive(Debug, Clone, Copy)]
struct Job {
    speed: usize,
    case: Case,
    flight: usize,
}

/// The replays kept for plots: (case, speed, flight) → (mode name, outputs per step).
type Replays =
    BTreeMap<(usize, usize, usize), Vec<(&'static str, Vec<[DerivativeOutput; N_DERIVATIVES]>)>>;

fn plotted(setting: &Setting) -> bool {
    matches!(setting.mode, Mode::Thesis | Mode::Adaptive)
        && setting.method == Method::ModifiedDelta
        && setting.window == 150
}

fn main() {
    let o = Options::parse();
    let speeds: Vec<usize> = if o.quick {
        vec![0, 2]
    } else {
        (0..SPEEDS.len()).collect()
    };
    let settings: Vec<Setting> = if o.quick {
        [Mode::Thesis, Mode::Adaptive]
            .into_iter()
            .map(|mode| Setting {
                mode,
                method: Method::ModifiedDelta,
                window: 100,
            })
            .collect()
    } else {
        let mut v = Vec::new();
        for mode in MODES {
            for method in METHODS {
                for window in WINDOWS {
                    v.push(Setting {
                        mode,
                        method,
                        window,
                    });
                }
            }
        }
        v
    };
    let mut jobs = Vec::new();
    for &speed in &speeds {
        for case in [Case::Ideal, Case::Noisy] {
            for flight in 0..FLIGHTS.len() {
                jobs.push(Job {
                    speed,
                    case,
                    flight,
                });
            }
        }
    }
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<(usize, Vec<Row>)>> = Mutex::new(Vec::new());
    let failures: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let replays: Mutex<Replays> = Mutex::new(BTreeMap::new());
    let started = std::time::Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..o.threads {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(job) = jobs.get(i) else { break };
                    let flight = &FLIGHTS[job.flight];
                    let evaluated = simulate(job.speed, job.case, job.flight).and_then(|data| {
                        evaluate_flight(&data, job.case, SPEEDS[job.speed], flight, &settings)
                    });
                    let evaluated = match evaluated {
                        Ok(e) => e,
                        Err(e) => {
                            let why = format!(
                                "{} {} m/s {}: {e}",
                                job.case.name(),
                                SPEEDS[job.speed],
                                flight.name
                            );
                            eprintln!("estimator-eval: {why}");
                            if let Ok(mut f) = failures.lock() {
                                f.push(why);
                            }
                            continue;
                        }
                    };
                    let mut rows = Vec::new();
                    let mut keep = Vec::new();
                    for (setting, (r, series)) in settings.iter().zip(evaluated) {
                        rows.extend(r);
                        if !o.no_plots && (plotted(setting) || o.quick) {
                            keep.push((setting.mode.name(), series));
                        }
                    }
                    eprintln!(
                        "estimator-eval: {} {} m/s {}: done ({:.0} s)",
                        job.case.name(),
                        SPEEDS[job.speed],
                        flight.name,
                        started.elapsed().as_secs_f64()
                    );
                    if let Ok(mut r) = results.lock() {
                        r.push((i, rows));
                    }
                    if let Ok(mut p) = replays.lock() {
                        p.insert((job.case as usize, job.speed, job.flight), keep);
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap_or_default();
    if !failures.is_empty() {
        eprintln!(
            "estimator-eval: {} flights failed; nothing written",
            failures.len()
        );
        std::process::exit(4);
    }
    let mut results = results.into_inner().unwrap_or_default();
    results.sort_by_key(|(i, _)| *i);
    let rows: Vec<Row> = results.into_iter().flat_map(|(_, r)| r).collect();
    if let Err(e) = write_outputs(
        &o,
        &rows,
        &settings,
        &replays.into_inner().unwrap_or_default(),
        &jobs,
    ) {
        eprintln!("estimator-eval: {e}");
        std::process::exit(5);
    }
    eprintln!(
        "estimator-eval: {} rows in {:.0} s; wrote {}",
        rows.len(),
        started.elapsed().as_secs_f64(),
        o.out().display()
    );
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> String + '_ {
    move |e| format!("{}: {e}", path.display())
}

fn write_outputs(
    o: &Options,
    rows: &[Row],
    settings: &[Setting],
    replays: &Replays,
    jobs: &[Job],
) -> Result<(), String> {
    let out = o.out();
    std::fs::create_dir_all(&out).map_err(io(&out))?;
    let csv = out.join("table.csv");
    std::fs::write(&csv, table_csv(rows)).map_err(io(&csv))?;
    let md = out.join("table.md");
    std::fs::write(&md, table_markdown(rows, settings, o.quick)).map_err(io(&md))?;
    if !o.no_plots {
        let dir = out.join("plots");
        std::fs::create_dir_all(&dir).map_err(io(&dir))?;
        for job in jobs {
            let Some(kept) = replays.get(&(job.case as usize, job.speed, job.flight)) else {
                continue;
            };
            plot_flight(&dir, rows, job, kept)?;
        }
    }
    Ok(())
}

fn table_csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "case,speed,flight,seed,mode,method,window,derivative,reference,within_5,within_40,median_ape,last\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.case.name(),
            r.speed,
            r.flight,
            r.seed,
            r.setting.mode.name(),
            r.setting.method_name(),
            r.setting.window,
            r.derivative,
            r.reference,
            r.score.within_5,
            r.score.within_40,
            r.score.median_ape,
            r.score.last
        );
    }
    s
}

/// The rows of one case, speed and flight family (the gyro-off flight apart).
fn select(rows: &[Row], case: Case, speed: f64, diagnostic: bool) -> impl Iterator<Item = &Row> {
    rows.iter().filter(move |r| {
        r.case == case && r.speed == speed && (r.flight == "ped_gyro_off") == diagnostic
    })
}

fn best<'a>(rows: impl Iterator<Item = &'a Row>, key: impl Fn(&Row) -> f64) -> Option<&'a Row> {
    rows.fold(None, |b: Option<&Row>, r| match b {
        Some(b) if key(b) >= key(r) => Some(b),
        _ => Some(r),
    })
}

fn table_markdown(rows: &[Row], settings: &[Setting], quick: bool) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Estimator accuracy{}\n\nShare of steps after the first full window at which the estimate is within 5% / 40% of the plant's reference (`ref.*`), per derivative, each on the 3211 flight of its control (thesis 4.6, appendix C). Flights of {} s at {} Hz; seeds {} + 10 × condition + flight. Command: `cargo run --release -p evaluation --bin estimator-eval{}`.\n",
        if quick { " (quick run)" } else { "" },
        evaluation::estimation::STEPS as f64 * STEP,
        1.0 / STEP,
        evaluation::estimation::BASE_SEED,
        if quick { " -- --quick" } else { "" }
    );
    let speeds: Vec<f64> = {
        let mut v: Vec<f64> = rows.iter().map(|r| r.speed).collect();
        v.dedup();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    // Goals.
    let _ = writeln!(s, "## Goals\n");
    let _ = writeln!(
        s,
        "Best setting per derivative and condition (ideal: within 5%, goal ≥ 90; noisy: within 40%, goal ≥ 60), and the best the thesis mode reaches.\n"
    );
    let _ = write!(s, "| derivative |");
    for sp in &speeds {
        let _ = write!(s, " ideal {sp} m/s | noisy {sp} m/s |");
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "|---|{}", "---|---|".repeat(speeds.len()));
    for d in GOAL_DERIVATIVES {
        let _ = write!(s, "| {d} |");
        for &sp in &speeds {
            for (case, key) in [(Case::Ideal, 5), (Case::Noisy, 40)] {
                let k = |r: &Row| {
                    if key == 5 {
                        r.score.within_5
                    } else {
                        r.score.within_40
                    }
                };
                let all = select(rows, case, sp, false).filter(|r| r.derivative == d);
                let thesis = select(rows, case, sp, false)
                    .filter(|r| r.derivative == d && r.setting.mode == Mode::Thesis);
                match (best(all, k), best(thesis, k)) {
                    (Some(b), Some(t)) => {
                        let _ = write!(
                            s,
                            " **{:.0}** ({} {} {}; thesis {:.0}) |",
                            k(b),
                            b.setting.mode.name(),
                            b.setting.method_name(),
                            b.setting.window,
                            k(t)
                        );
                    }
                    _ => {
                        let _ = write!(s, " – |");
                    }
                }
            }
        }
        let _ = writeln!(s);
    }
    // Against the thesis.
    let _ = writeln!(
        s,
        "\n## Every derivative: the best mode against the thesis mode (within 5%)\n\nEach cell: best share over all settings (its setting) / best share of the thesis mode.\n"
    );
    let _ = write!(s, "| derivative |");
    for sp in &speeds {
        let _ = write!(s, " ideal {sp} m/s | noisy {sp} m/s |");
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "|---|{}", "---|---|".repeat(speeds.len()));
    for d in DERIVATIVES.iter().map(|d| d.name) {
        let _ = write!(s, "| {d} |");
        for &sp in &speeds {
            for case in [Case::Ideal, Case::Noisy] {
                let all = select(rows, case, sp, false).filter(|r| r.derivative == d);
                let thesis = select(rows, case, sp, false)
                    .filter(|r| r.derivative == d && r.setting.mode == Mode::Thesis);
                let k = |r: &Row| r.score.within_5;
                match (best(all, k), best(thesis, k)) {
                    (Some(b), Some(t)) => {
                        let mark = if k(b) > k(t) { "**" } else { "" };
                        let _ = write!(
                            s,
                            " {mark}{:.0}{mark} ({} {} {}) / {:.0} |",
                            k(b),
                            b.setting.mode.name(),
                            b.setting.method_name(),
                            b.setting.window,
                            k(t)
                        );
                    }
                    _ => {
                        let _ = write!(s, " not scored |");
                    }
                }
            }
        }
        let _ = writeln!(s);
    }
    // Gyro off.
    let _ = writeln!(
        s,
        "\n## Yaw without the heading-lock gyro (diagnostic pedal flight, within 5% / 40%)\n"
    );
    for &sp in &speeds {
        for case in [Case::Ideal, Case::Noisy] {
            for d in ["N_r", "N_ped"] {
                let on = best(
                    select(rows, case, sp, false).filter(|r| r.derivative == d),
                    |r| r.score.within_5,
                );
                let off = best(
                    select(rows, case, sp, true).filter(|r| r.derivative == d),
                    |r| r.score.within_5,
                );
                if let (Some(a), Some(b)) = (on, off) {
                    let _ = writeln!(
                        s,
                        "- {} {sp} m/s {d}: gyro on {:.0} / {:.0} (median error {:.0}%), gyro off {:.0} / {:.0} (median error {:.0}%, {} {} {})",
                        case.name(),
                        a.score.within_5,
                        a.score.within_40,
                        a.score.median_ape,
                        b.score.within_5,
                        b.score.within_40,
                        b.score.median_ape,
                        b.setting.mode.name(),
                        b.setting.method_name(),
                        b.setting.window
                    );
                }
            }
        }
    }
    // Full tables.
    let _ = writeln!(
        s,
        "\n## Full tables\n\nCells: within 5% / within 40% / median absolute error (%).\n"
    );
    for case in [Case::Ideal, Case::Noisy] {
        for &sp in &speeds {
            for method in METHODS {
                let cols: Vec<&Setting> =
                    settings.iter().filter(|st| st.method == method).collect();
                if cols.is_empty() {
                    continue;
                }
                let _ = writeln!(s, "### {} {sp} m/s, {}\n", case.name(), method_name(method));
                let titles = ["derivative", "reference"].map(String::from).into_iter();
                s.push_str(&markdown_header(
                    &titles
                        .chain(
                            cols.iter()
                                .map(|c| format!("{} {}", c.mode.name(), c.window)),
                        )
                        .collect::<Vec<_>>(),
                ));
                for d in DERIVATIVES.iter().map(|d| d.name) {
                    let mine: Vec<&Row> = select(rows, case, sp, false)
                        .filter(|r| r.derivative == d && r.setting.method == method)
                        .collect();
                    let Some(first) = mine.first() else { continue };
                    let _ = write!(s, "| {d} | {:.4} |", first.reference);
                    for c in &cols {
                        match mine.iter().find(|r| r.setting == **c) {
                            Some(r) => {
                                let _ = write!(
                                    s,
                                    " {:.0} / {:.0} / {:.1} |",
                                    r.score.within_5, r.score.within_40, r.score.median_ape
                                );
                            }
                            None => {
                                let _ = write!(s, " |");
                            }
                        }
                    }
                    let _ = writeln!(s);
                }
                let _ = writeln!(s);
            }
        }
    }
    s
}

fn plot_flight(
    dir: &Path,
    rows: &[Row],
    job: &Job,
    kept: &[(&'static str, Vec<[DerivativeOutput; N_DERIVATIVES]>)],
) -> Result<(), String> {
    let flight = &FLIGHTS[job.flight];
    let times: Vec<f64> = (1..=evaluation::estimation::STEPS)
        .map(|k| k as f64 * STEP)
        .collect();
    for name in flight.derivatives {
        let Some(k) = fmu_estimator::signals::derivative(name) else {
            continue;
        };
        let Some(reference) = rows
            .iter()
            .find(|r| {
                r.case == job.case
                    && r.speed == SPEEDS[job.speed]
                    && r.flight == flight.name
                    && r.derivative == *name
            })
            .map(|r| r.reference)
        else {
            continue;
        };
        let mut series: Vec<(String, Vec<f64>)> = Vec::new();
        for (mode, outputs) in kept {
            let v: Vec<f64> = outputs.iter().map(|o| o[k].value).collect();
            let up: Vec<f64> = outputs.iter().map(|o| o[k].value + o[k].ci95).collect();
            let down: Vec<f64> = outputs.iter().map(|o| o[k].value - o[k].ci95).collect();
            series.push((mode.to_string(), v));
            series.push((format!("{mode} + ci95"), up));
            series.push((format!("{mode} - ci95"), down));
        }
        series.push(("reference".into(), vec![reference; times.len()]));
        let refs: Vec<(&str, &[f64])> = series
            .iter()
            .map(|(n, v)| (n.as_str(), v.as_slice()))
            .collect();
        let title = format!(
            "{name}, {} {} m/s, {} flight: estimate, 95% interval, reference",
            job.case.name(),
            SPEEDS[job.speed],
            flight.name
        );
        let plot = master::scenario::Plot {
            title,
            signals: Vec::new(),
            file: Some(format!(
                "{}_{}_{}_{}.png",
                name,
                job.case.name(),
                SPEEDS[job.speed],
                flight.name
            )),
            y_label: Some(DERIVATIVES[k].unit.to_owned()),
            valid: Default::default(),
        };
        let path = dir.join(master::plot::file_name(&plot));
        master::plot::draw(&path, &plot, &times, &refs).map_err(|e| e.to_string())?;
    }
    Ok(())
}
