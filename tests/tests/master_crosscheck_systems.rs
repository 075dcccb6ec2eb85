//! cosim on multi-component systems, in its standard mode: two instances of the plant side
//! by side (tests/systems/two_helis), the closed loop of the plant with the C FMU pd_attitude
//! (tests/systems/heli_pd) in Jacobi and Gauss-Seidel, the determinism of noisy runs, and
//! signals on unconnected component inputs in both modes.

use std::path::{Path, PathBuf};
use testbed_tests::cosim::Recorded;

use master::engine::Ending;
use master::record::CsvSink;
use testbed_tests::cosim::{
    MasterRun, Table, bitwise_equal, heli_ssp, package_ssp, prepare, run_master, test_system,
};
use testbed_tests::fmu_path;

const STEP: f64 = 0.02;

fn completed(run: &MasterRun) {
    assert_eq!(
        run.outcome.ending,
        Ending::Completed,
        "{}",
        run.outcome.ending.describe()
    );
}

fn at(t: &Table, time: f64) -> usize {
    t.times
        .iter()
        .position(|&x| (x - time).abs() < 1e-9)
        .unwrap_or_else(|| panic!("no row at t = {time}"))
}

// ---------------------------------------------------------------------------------------
// (c) Two plant instances

/// The sensed outputs both fixture instances declare, plus a noise-free state.
const HELI_OUTPUTS: [&str; 11] = [
    "u", "v", "w", "phi", "theta", "psi", "p", "q", "r", "az", "Omega",
];

/// One instance of two_helis: its ParameterBindings and the controls its scenario drives.
struct Instance {
    name: &'static str,
    trim_speed: f64,
    seed: i64,
    /// (input, 3211 start time).
    controls: [(&'static str, f64); 2],
}

const INSTANCES: [Instance; 2] = [
    Instance {
        name: "heli_a",
        trim_speed: 0.0,
        seed: 11,
        controls: [("delta_lon", 0.5), ("delta_ped", 5.0)],
    },
    Instance {
        name: "heli_b",
        trim_speed: 10.0,
        seed: 12,
        controls: [("delta_lat", 1.0), ("delta_col", 4.0)],
    },
];

fn signals_of(component: &str, controls: &[(&str, f64)]) -> String {
    controls
        .iter()
        .map(|(input, start)| {
            format!(
                "[[signal]]\ntarget = \"{component}.{input}\"\nkind = \"3211\"\namplitude = 0.004\nunit_time = 0.4\nstart = {start:?}\n"
            )
        })
        .collect()
}

/// heli_a (hover) and heli_b (10 m/s), both in light turbulence with 5% sensor noise and
/// different seeds, fly in one system; each must produce exactly its solo flight. Shared
/// state between instances of the shared library (a global generator, a static trim cache,
/// parameters applied to the wrong instance) would show as a difference. Tolerance: none
/// (bit for bit), because the same binary makes the same computations either way.
#[test]
fn two_plant_instances_fly_exactly_as_they_do_alone() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let heli = fmu_path("heli");
    let pair_ssp = dir.path().join("two_helis.ssp");
    package_ssp(&test_system("two_helis"), &[("heli.fmu", &heli)], &pair_ssp);
    // The solo system is heli.ssp's SSD with the very same FMU file.
    let solo_ssp = dir.path().join("heli.ssp");
    package_ssp(&workspace_heli_ssd(), &[("heli.fmu", &heli)], &solo_ssp);

    let mut scenario = "[experiment]\nstop = 10.0\nstep = 0.02\n[record]\nadd = [\"heli_a.truth.u\", \"heli_b.truth.u\"]\n".to_string();
    for i in &INSTANCES {
        scenario += &signals_of(i.name, &i.controls);
    }
    let pair = run_master(&pair_ssp, &scenario, dir.path());
    completed(&pair);
    let pair = pair.table;
    assert_eq!(pair.rows.len(), 501, "rows of the pair");

    for Instance {
        name,
        trim_speed: speed,
        seed,
        controls,
    } in INSTANCES
    {
        // The same parameters as the fixture's bindings, as scenario parameters.
        let solo_scenario = format!(
            "[experiment]\nstop = 10.0\nstep = 0.02\n[parameters]\n\"heli.trim_speed\" = {speed:?}\n\"heli.turbulence_W20\" = 7.6\n\"heli.sensor_noise\" = 0.05\n\"heli.seed\" = {seed}\n[record]\nadd = [\"heli.truth.u\"]\n{}",
            signals_of("heli", &controls)
        );
        let solo = run_master(&solo_ssp, &solo_scenario, dir.path());
        completed(&solo);
        let solo = solo.table;
        assert!(bitwise_equal(&solo.times, &pair.times), "{name}: times");
        let mut compared: Vec<String> = HELI_OUTPUTS.iter().map(|s| s.to_string()).collect();
        compared.push("truth.u".into());
        for (input, _) in controls {
            compared.push(input.to_string());
        }
        for var in &compared {
            let (a, b) = (
                pair.col(&format!("{name}.{var}")),
                solo.col(&format!("heli.{var}")),
            );
            if let Some(k) = (0..a.len()).find(|&k| a[k].to_bits() != b[k].to_bits()) {
                panic!(
                    "{name}.{var} at row {k} (t = {:?}): in the pair {:?}, alone {:?}",
                    pair.times[k], a[k], b[k]
                );
            }
        }
        // The bindings took effect: each instance flies at its own trim speed (body-axis u
        // at t0 is the trim speed times cos(theta), and theta is -4.2 deg at 10 m/s).
        let u0 = pair.col(&format!("{name}.truth.u"))[0];
        assert!(
            (u0 - speed).abs() < 0.05 * speed.max(1.0),
            "{name}: u(0) = {u0}, trimmed at {speed} m/s"
        );
    }
    // And the two instances are really different flights (different trims, seeds, inputs).
    assert!(
        !bitwise_equal(&pair.col("heli_a.phi"), &pair.col("heli_b.phi")),
        "the instances fly the same"
    );
}

fn workspace_heli_ssd() -> PathBuf {
    testbed_tests::workspace_root().join("systems/heli/SystemStructure.ssd")
}

// ---------------------------------------------------------------------------------------
// (d) Closed loop heli + pd_attitude

/// pd_attitude's defaults (tests/c/fmu/modelDescription.xml).
const KP: f64 = 0.02;
const KD: f64 = 0.008;
const LIMIT: f64 = 0.05;

fn pd_law(reference: f64, angle: f64, rate: f64) -> f64 {
    (KP * (reference - angle) - KD * rate).clamp(-LIMIT, LIMIT)
}

fn heli_pd_ssp(dir: &Path) -> PathBuf {
    let pd = c_fmus::pd_attitude::build(&dir.join("fmu"));
    let ssp = dir.join("heli_pd.ssp");
    package_ssp(
        &test_system("heli_pd"),
        &[("heli.fmu", &fmu_path("heli")), ("pd_attitude.fmu", &pd)],
        &ssp,
    );
    ssp
}

/// The plant's trim attitude (heli.trim.phi, heli.trim.theta) from a one-step run.
fn trim_attitude(ssp: &Path, dir: &Path) -> (f64, f64) {
    let run = run_master(
        ssp,
        "[experiment]\nstop = 0.02\nstep = 0.02\n[record]\nsignals = [\"heli.trim.phi\", \"heli.trim.theta\"]\n",
        dir,
    );
    (run.table.rows[0][0], run.table.rows[0][1])
}

/// References at the trim attitude (a constant), plus `extra` signals.
fn loop_scenario(algorithm: &str, trim: (f64, f64), extra: &str) -> String {
    format!(
        "[experiment]\nstop = 20.0\nstep = {STEP:?}\nalgorithm = \"{algorithm}\"\n\
         [[signal]]\ntarget = \"phi_ref\"\nkind = \"constant\"\nvalue = {:?}\n\
         [[signal]]\ntarget = \"theta_ref\"\nkind = \"constant\"\nvalue = {:?}\n{extra}",
        trim.0, trim.1
    )
}

/// Doublets of A = 0.05 rad (2.9 deg) about the trim: roll from 2 s, pitch from 9 s, each
/// half 2 s long (added to the constant references, so they hold no value after the window).
const A: f64 = 0.05;
const DOUBLETS: &str = "[[signal]]\ntarget = \"phi_ref\"\nkind = \"doublet\"\nmode = \"add\"\nstart = 2.0\nduration = 2.0\namplitude = 0.05\n\
    [[signal]]\ntarget = \"theta_ref\"\nkind = \"doublet\"\nmode = \"add\"\nstart = 9.0\nduration = 2.0\namplitude = 0.05\n";

/// The first doublet starts here (roll); before it the loop sits at the trim.
const FIRST_DOUBLET: f64 = 2.0;

/// Checks an attitude channel's response to its doublet (start t0, halves of 2 s).
/// Measured, both algorithms, roll and pitch: the angle stays at the trim (to 0 and 5.6e-16
/// rad) before the first doublet; the roll doublet moves pitch by at most 1.3e-3 rad (2.6% of
/// A, roll-pitch coupling); at the end of the +A half the angle is 0.655-0.667 A from the
/// trim, at the end of the -A half -0.451 to -0.468 A; from 6 s after the doublet on the
/// error |angle - ref| stays below 7.1e-4 rad (1.4% of A): a first-order-like loop with a
/// time constant near 1.8 s. The bounds leave 30% or more margin on each measured number; a
/// loop that is open, of the wrong sign or unstable falls far outside them.
fn check_tracking(t: &Table, angle: &str, reference: &str, trim: f64, t0: f64) {
    let y = t.col(angle);
    let r = t.col(reference);
    let dev = |time: f64| y[at(t, time)] - trim;
    let before = (0..at(t, FIRST_DOUBLET))
        .map(|k| (y[k] - trim).abs())
        .fold(0.0, f64::max);
    let coupled = (at(t, FIRST_DOUBLET)..at(t, t0))
        .map(|k| (y[k] - trim).abs())
        .fold(0.0, f64::max);
    let (first, second) = (dev(t0 + 2.0), dev(t0 + 4.0));
    let settle = at(t, t0 + 10.0).min(t.rows.len() - 1);
    let late: f64 = (settle..t.rows.len())
        .map(|k| (y[k] - r[k]).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "{angle}: before {before:.1e}, other doublet {coupled:.1e}, +A half {:.3} A, -A half {:.3} A, 6 s after {late:.1e}",
        first / A,
        second / A
    );
    assert!(
        before < 1e-6,
        "{angle} leaves the trim before any doublet: {before} rad"
    );
    assert!(
        coupled < 0.05 * A,
        "{angle} moves {coupled} rad with the other channel's doublet"
    );
    assert!(
        (0.45 * A..=0.9 * A).contains(&first),
        "{angle} - trim at the end of the +A half: {first} (A = {A})"
    );
    assert!(
        (-0.7 * A..=-0.3 * A).contains(&second),
        "{angle} - trim at the end of the -A half: {second}"
    );
    // The reference is back at the trim after the doublet; the loop brings the angle there.
    assert!(
        late < 0.05 * A,
        "{angle} error {late} rad 6 s after the doublet (A = {A})"
    );
}

/// The exact exchange of each algorithm, row by row (rows hold the outputs at t_k and the
/// inputs applied over the step that ended at t_k): pd's outputs follow its law from its
/// inputs; the plant receives pd's output of the previous row; pd sees the plant's outputs
/// of the same row in Gauss-Seidel (heli steps first) and of the previous row in Jacobi.
fn check_exchange(t: &Table, gauss_seidel: bool) {
    let (phi, p, pd_phi, pd_p) = (
        t.col("heli.phi"),
        t.col("heli.p"),
        t.col("pd.phi"),
        t.col("pd.p"),
    );
    let (cmd, applied, reference) = (
        t.col("pd.delta_lat"),
        t.col("heli.delta_lat"),
        t.col("pd.phi_ref"),
    );
    for k in 0..t.rows.len() {
        let law = pd_law(reference[k], pd_phi[k], pd_p[k]);
        assert_eq!(
            cmd[k].to_bits(),
            law.to_bits(),
            "row {k}: pd.delta_lat {} vs its law {law}",
            cmd[k]
        );
        let seen = if gauss_seidel || k == 0 { k } else { k - 1 };
        assert_eq!(
            (pd_phi[k].to_bits(), pd_p[k].to_bits()),
            (phi[seen].to_bits(), p[seen].to_bits()),
            "row {k}: pd saw heli's outputs of row {seen}"
        );
        let from = k.saturating_sub(1);
        assert_eq!(
            applied[k].to_bits(),
            cmd[from].to_bits(),
            "row {k}: heli got pd's command of row {from}"
        );
    }
}

/// heli + pd_attitude with attitude doublets in Jacobi and Gauss-Seidel.
#[test]
fn pd_attitude_loop_holds_attitude_in_jacobi_and_gauss_seidel() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let ssp = heli_pd_ssp(dir.path());
    let trim = trim_attitude(&ssp, dir.path());
    // README: 5.10 deg of roll and 0 pitch at hover.
    assert!(
        (trim.0.to_degrees() - 5.10).abs() < 0.01 && trim.1.abs() < 1e-6,
        "trim {trim:?}"
    );

    let mut runs = Vec::new();
    for (algorithm, order) in [("jacobi", ["pd", "heli"]), ("gauss-seidel", ["heli", "pd"])] {
        let run = run_master(&ssp, &loop_scenario(algorithm, trim, DOUBLETS), dir.path());
        completed(&run);
        // pd is first in the SSD; Gauss-Seidel must put heli (no direct feedthrough from
        // delta_lat/delta_lon to phi theta p q) before pd (direct feedthrough).
        assert_eq!(run.settings.order, order, "{algorithm} order");
        check_exchange(&run.table, algorithm == "gauss-seidel");
        check_tracking(&run.table, "heli.phi", "pd.phi_ref", trim.0, 2.0);
        check_tracking(&run.table, "heli.theta", "pd.theta_ref", trim.1, 9.0);
        runs.push(run.table);
    }
    // The algorithms differ by one step of delay in the loop: measured at most 1.1e-3 rad
    // of roll apart (2% of A), so they must differ, but by less than 3e-3 rad.
    let (j, g) = (runs[0].col("heli.phi"), runs[1].col("heli.phi"));
    let apart = j
        .iter()
        .zip(&g)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!("Jacobi vs Gauss-Seidel: roll at most {apart:e} rad apart");
    assert!(
        apart > 0.0 && apart < 3e-3,
        "Jacobi and Gauss-Seidel roll {apart} rad apart"
    );
}

/// A constant lateral-cyclic disturbance (0.0005 rad added to pd's command at the plant's
/// input from 1 s) with the loop closed and opened (pd's roll gains 0). Closed, a
/// proportional loop settles at an offset near d / kp_lat = 0.025 rad (measured 0.0222 at
/// 6 s, 0.0196 at 16 s: the plant's own roll stiffness takes a little of it; bounds 0.6-1.1
/// d / kp); open, the plant rolls away (measured 0.127 rad at 16 s, sliding sideways at
/// 7 m/s; bound 3 d / kp = 0.075, beyond any closed-loop value allowed). Gauss-Seidel.
#[test]
fn pd_attitude_loop_rejects_a_cyclic_disturbance_the_open_plant_does_not() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let ssp = heli_pd_ssp(dir.path());
    let trim = trim_attitude(&ssp, dir.path());
    let disturbance = 0.0005;
    let extra = format!(
        "[[signal]]\ntarget = \"heli.delta_lat\"\nkind = \"step\"\nmode = \"add\"\nstart = 1.0\nvalue = {disturbance:?}\n"
    );
    let closed = run_master(
        &ssp,
        &loop_scenario("gauss-seidel", trim, &extra),
        dir.path(),
    );
    // A [parameters] table may follow the [[signal]] entries.
    let open_scenario = loop_scenario(
        "gauss-seidel",
        trim,
        &format!("{extra}[parameters]\n\"pd.kp_lat\" = 0.0\n\"pd.kd_lat\" = 0.0\n"),
    );
    let open = run_master(&ssp, &open_scenario, dir.path());
    completed(&closed);
    completed(&open);
    let offset = |t: &Table, time: f64| t.col("heli.phi")[at(t, time)] - trim.0;
    let expected = disturbance / KP;
    for time in [6.0, 7.0, 8.0, 16.0] {
        let d = offset(&closed.table, time);
        assert!(
            (0.6 * expected..=1.1 * expected).contains(&d),
            "closed loop: roll offset {d} rad at t = {time} (d / kp = {expected})"
        );
    }
    let drift = offset(&open.table, 16.0);
    eprintln!(
        "closed loop: roll offset {:.4} at 6 s, {:.4} at 16 s (d / kp = {expected}); open loop {drift:.4} at 16 s",
        offset(&closed.table, 6.0),
        offset(&closed.table, 16.0)
    );
    assert!(
        drift > 3.0 * expected,
        "open loop: roll offset {drift} rad at 16 s, not far beyond the closed loop's"
    );
    // The disturbance reached the plant on top of pd's command (mode add on a connection).
    let applied = closed.table.col("heli.delta_lat");
    let cmd = closed.table.col("pd.delta_lat");
    let k = at(&closed.table, 8.0);
    assert_eq!(
        applied[k],
        cmd[k - 1] + disturbance,
        "heli.delta_lat at 8 s"
    );
}

// ---------------------------------------------------------------------------------------
// (e) Determinism

fn noisy_scenario(seed: i64) -> String {
    format!(
        "[experiment]\nstop = 10.0\nstep = 0.02\n\
         [parameters]\n\"heli.trim_speed\" = 0.0\n\"heli.turbulence_W20\" = 7.6\n\"heli.sensor_noise\" = 0.05\n\"heli.seed\" = {seed}\n\
         [[signal]]\ntarget = \"delta_col\"\nkind = \"3211\"\namplitude = 0.02\nunit_time = 0.5\nstart = 2.0\n\
         [record]\nadd = [\"heli.truth.phi\", \"heli.gust.u\", \"heli.gust.w\"]\n"
    )
}

fn run_to_csv(system: &Path, scenario: &str, csv: &Path, dir: &Path) -> Vec<u8> {
    let sim = prepare(system, scenario, dir);
    let mut sink = CsvSink::create(csv, &[]).expect("create the CSV");
    let outcome = sim.run(&mut sink, &mut |_, _| {}).expect("run");
    sink.finish().expect("flush the CSV");
    assert_eq!(
        outcome.ending,
        Ending::Completed,
        "{}",
        outcome.ending.describe()
    );
    std::fs::read(csv).expect("read the CSV")
}

/// Two runs of a noisy scenario (light turbulence, 5% sensor noise, fixed seed) write
/// byte-identical CSV files; a different seed writes a different one (so the comparison
/// can fail), and the noise and the turbulence are really in the recorded signals.
#[test]
fn noisy_runs_with_the_same_seed_write_identical_csv_files() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let ssp = heli_ssp();
    let first = run_to_csv(
        &ssp,
        &noisy_scenario(2011),
        &dir.path().join("a.csv"),
        dir.path(),
    );
    let second = run_to_csv(
        &ssp,
        &noisy_scenario(2011),
        &dir.path().join("b.csv"),
        dir.path(),
    );
    let other = run_to_csv(
        &ssp,
        &noisy_scenario(2012),
        &dir.path().join("c.csv"),
        dir.path(),
    );
    assert_eq!(first.len(), second.len(), "CSV sizes");
    assert!(
        first == second,
        "two runs with seed 2011 wrote different CSV files"
    );
    assert!(
        first != other,
        "seeds 2011 and 2012 wrote the same CSV file"
    );

    let table = testbed_tests::cosim::read_csv(&dir.path().join("a.csv"));
    assert_eq!(table.rows.len(), 501, "rows");
    let (sensed, truth) = (table.col("heli.phi"), table.col("heli.truth.phi"));
    let noisy = sensed.iter().zip(&truth).filter(|(a, b)| a != b).count();
    assert!(
        noisy > 400,
        "only {noisy} of 501 rows have sensor noise on phi"
    );
    let gust = table.col("heli.gust.w");
    assert!(
        gust.iter().any(|&g| g.abs() > 0.05),
        "no turbulence in gust.w"
    );
}

// ---------------------------------------------------------------------------------------
// Signals on unconnected component inputs

/// A doublet on an input nothing is connected to is active only inside its window, in the
/// standard mode and in the FMPy-compatible one: before and after it the FMU gets the
/// input's start value (0), not the last value the signal gave.
#[test]
fn signals_on_unconnected_inputs_end_with_their_window_in_both_modes() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let ssp = dir.path().join("two_helis.ssp");
    package_ssp(
        &test_system("two_helis"),
        &[("heli.fmu", &fmu_path("heli"))],
        &ssp,
    );
    for compat in ["", "compat = \"fmpy\"\n"] {
        let scenario = format!(
            "[experiment]\nstop = 4.0\nstep = 0.02\n{compat}\
             [[signal]]\ntarget = \"heli_a.delta_lon\"\nkind = \"doublet\"\namplitude = 0.01\nduration = 0.5\nstart = 1.0\n\
             [record]\nsignals = [\"heli_a.delta_lon\"]\n"
        );
        let run = run_master(&ssp, &scenario, dir.path());
        let t = &run.table;
        let applied = t.col("heli_a.delta_lon");
        let mode = if compat.is_empty() {
            "standard"
        } else {
            "compat"
        };
        // Rows hold the input applied over a step: from its start (compat stamps) or up to
        // its end (standard stamps); either way the step from t_n gets the doublet at t_n.
        for (k, (&time, &v)) in t.times.iter().zip(&applied).enumerate() {
            let step_start = if compat.is_empty() && k > 0 {
                t.times[k - 1]
            } else {
                time
            };
            let expected = if !(1.0 - 1e-9..2.0 - 1e-9).contains(&step_start) {
                0.0
            } else if step_start < 1.5 - 1e-9 {
                0.01
            } else {
                -0.01
            };
            assert_eq!(
                v, expected,
                "{mode}: heli_a.delta_lon in row {k} (t = {time})"
            );
        }
    }
}
