//! cosim's FMPy-compatible mode (`compat = "fmpy"`, Jacobi) against `fmpy.ssp.simulate_ssp`
//! itself on the same `.ssp` with the same test signals on the system inputs: the open-loop
//! plant (`target/ssp/heli.ssp`) and the closed loop of `tests/systems/heli_pd` (heli.fmu and
//! the C FMU pd_attitude).
//!
//! simulate_ssp (fmpy 0.3.32, fmpy/ssp/simulation.py): every connector starts at 0; each FMU
//! gets fmi2SetupExperiment(start, no stop time), parameters, enter/exit initialization with
//! no inputs set; then while t < stop: system inputs = input[name](t); for each component in
//! SSD order: set its inputs from its own input connectors, fmi2DoStep(t, h), get its
//! outputs into its output connectors; then every connection copies start to end (so values
//! reach their consumers one step later, system inputs included); the row, stamped t, holds
//! every connector; t += h. cosim's compat mode is meant to make the same FMI calls with the
//! same arguments, so every recorded value, the time column and the number of rows must
//! agree exactly; the comparison allows 1e-12 relative only so that a failure message shows
//! the size of a difference. Measured: 0 on all 50 columns of heli.ssp and all 20 of heli_pd
//! (bit for bit) once the two differences below are out of the way.
//!
//! Two differences these tests found, now fixed in cosim, each kept as a test of its own
//! (the `..._on_the_grid` variants take both out of play and must agree as well):
//! - a signal on a system input connector ends with its window (the connector is 0 where no
//!   signal is active, as FMPy's input function gives), in both modes;
//! - in compat mode cosim passes no stop time to fmi2SetupExperiment, as FMPy: FMPy's
//!   running time t += h stays below the stop time after the last whole step
//!   (9.999999999999876 after 500 steps of 0.02), so FMPy makes one more step, to
//!   10.019999999999875, which an FMU that knew the stop time 10 would refuse.

use std::path::Path;
use testbed_tests::cosim::Recorded;

use serde_json::json;
use testbed_tests::cosim::{
    Table, heli_ssp, max_relative_difference, package_ssp, run_fmpy_ssp, run_master, test_system,
};
use testbed_tests::fmu_path;

/// Relative tolerance of every comparison (see the module docs: measured 0).
const TOLERANCE: f64 = 1e-12;

/// A test signal on a system input connector, written both as a cosim `[[signal]]` and as
/// an input function of `fmpy_ssp_run.py` (which evaluates cosim's shapes the same way).
#[derive(Debug, Clone, Copy)]
struct Sig {
    connector: &'static str,
    kind: &'static str,
    mode: &'static str,
    start: f64,
    amplitude: f64,
    /// unit_time (3211), duration (doublet) or value (constant).
    length: f64,
}

impl Sig {
    fn toml(&self) -> String {
        let shape = match self.kind {
            "3211" => format!(
                "start = {:?}\namplitude = {:?}\nunit_time = {:?}\n",
                self.start, self.amplitude, self.length
            ),
            "doublet" => format!(
                "start = {:?}\namplitude = {:?}\nduration = {:?}\n",
                self.start, self.amplitude, self.length
            ),
            "constant" => format!("value = {:?}\n", self.length),
            k => panic!("kind {k}"),
        };
        format!(
            "[[signal]]\ntarget = \"{}\"\nkind = \"{}\"\nmode = \"{}\"\n{shape}",
            self.connector, self.kind, self.mode
        )
    }

    fn json(&self) -> serde_json::Value {
        let mut v = json!({"connector": self.connector, "kind": self.kind, "mode": self.mode});
        match self.kind {
            "3211" => {
                v["start"] = json!(self.start);
                v["amplitude"] = json!(self.amplitude);
                v["unit_time"] = json!(self.length);
            }
            "doublet" => {
                v["start"] = json!(self.start);
                v["amplitude"] = json!(self.amplitude);
                v["duration"] = json!(self.length);
            }
            _ => v["value"] = json!(self.length),
        }
        v
    }
}

fn m3211(connector: &'static str, start: f64, unit_time: f64, amplitude: f64) -> Sig {
    Sig {
        connector,
        kind: "3211",
        mode: "set",
        start,
        amplitude,
        length: unit_time,
    }
}

fn doublet(connector: &'static str, start: f64, duration: f64, amplitude: f64) -> Sig {
    Sig {
        connector,
        kind: "doublet",
        mode: "set",
        start,
        amplitude,
        length: duration,
    }
}

/// An explicit `constant 0` (set) before the signals of each connector, which are then added
/// onto it (two set signals at once on one target are refused).
fn zero(connector: &'static str) -> Sig {
    Sig {
        connector,
        kind: "constant",
        mode: "set",
        start: 0.0,
        amplitude: 0.0,
        length: 0.0,
    }
}

/// Runs `ssp` in both masters and compares every column; returns the FMPy and cosim tables.
fn compare(ssp: &Path, signals: &[Sig], stop: f64, step: f64, dir: &Path) -> (Table, Table) {
    let spec = json!({
        "start": 0.0,
        "stop": stop,
        "step": step,
        "inputs": signals.iter().map(Sig::json).collect::<Vec<_>>(),
    });
    let fmpy = run_fmpy_ssp(ssp, &spec, dir);
    let mut scenario = format!(
        "[experiment]\nstart = 0.0\nstop = {stop:?}\nstep = {step:?}\nalgorithm = \"jacobi\"\ncompat = \"fmpy\"\n"
    );
    for s in signals {
        scenario += &s.toml();
    }
    let ours = run_master(ssp, &scenario, dir);
    let ending = ours.outcome.ending.describe();
    let cosim = ours.table;
    // Every difference is collected, so that one failure shows all of them.
    let mut problems = Vec::new();
    if cosim.names != fmpy.names {
        problems.push(format!(
            "recorded columns differ:\n  cosim {:?}\n  FMPy  {:?}",
            cosim.names, fmpy.names
        ));
    }
    if cosim.rows.len() != fmpy.rows.len() {
        problems.push(format!(
            "rows: cosim {} (run {ending}; last row t = {:?}), FMPy {} (last row t = {:?})",
            cosim.rows.len(),
            cosim.times.last(),
            fmpy.rows.len(),
            fmpy.times.last()
        ));
    }
    // Values are compared over the rows both have.
    let n = cosim.rows.len().min(fmpy.rows.len());
    let (dt, kt) = max_relative_difference(&cosim.times[..n], &fmpy.times[..n]);
    if dt > TOLERANCE {
        problems.push(format!(
            "time of row {kt}: cosim {:?}, FMPy {:?}",
            cosim.times[kt], fmpy.times[kt]
        ));
    }
    let mut worst = (0.0, String::new());
    for name in fmpy.names.iter().filter(|n| cosim.names.contains(n)) {
        let (a, b) = (&cosim.col(name)[..n], &fmpy.col(name)[..n]);
        let (d, k) = max_relative_difference(a, b);
        if d > TOLERANCE {
            let first = (0..n)
                .find(|&i| (a[i] - b[i]).abs() > TOLERANCE * a[i].abs().max(b[i].abs()))
                .unwrap_or(k);
            problems.push(format!(
                "{name}: first differs at row {first} (t = {:?}): cosim {:?}, FMPy {:?}; largest relative difference {d:e} at row {k}",
                fmpy.times[first], a[first], b[first]
            ));
        }
        if d >= worst.0 {
            worst = (d, name.clone());
        }
    }
    // The first few are enough to see the cause (later columns follow from earlier ones).
    const SHOWN: usize = 8;
    let more = problems.len().saturating_sub(SHOWN);
    problems.truncate(SHOWN);
    if more > 0 {
        problems.push(format!("... and {more} more columns differ"));
    }
    assert!(
        problems.is_empty(),
        "cosim (compat = \"fmpy\") and fmpy.ssp.simulate_ssp differ on {}:\n{}",
        ssp.display(),
        problems.join("\n")
    );
    eprintln!(
        "{}: {} rows x {} columns, largest relative difference {:e} ({})",
        ssp.display(),
        fmpy.rows.len(),
        fmpy.names.len(),
        worst.0,
        worst.1
    );
    (fmpy, cosim)
}

/// A 3211 on each control in turn (the schedule of tests/tests/rust_fmi.rs).
fn heli_3211s() -> Vec<Sig> {
    vec![
        m3211("delta_lon", 0.5, 0.3, 0.01),
        m3211("delta_lat", 3.0, 0.3, 0.01),
        m3211("delta_col", 5.5, 0.3, 0.02),
        m3211("delta_ped", 8.0, 0.3, 0.05),
    ]
}

/// The shape checks that make the comparison meaningful: the signals switched where they
/// should (in FMPy's own output) and the helicopter moved.
fn check_heli_open_loop(fmpy: &Table) {
    let lon = fmpy.col("delta_lon");
    // Rows are stamped with FMPy's running time; the first +A row is the first with
    // t >= 0.5 - 1e-9 (t = 0.5000000000000001 after 25 additions of 0.02).
    let first = lon
        .iter()
        .position(|&v| v == 0.01)
        .expect("the lon 3211 starts");
    assert_eq!(first, 25, "row of the first +A of the lon 3211");
    // heli.delta_lon receives the connector one step later (connections after the step).
    let heli_lon = fmpy.col("heli.delta_lon");
    assert_eq!(
        heli_lon[first], 0.01,
        "the connection copies in the same row"
    );
    // The collective 3211 starts at 5.5 s, which FMPy's running time reaches as
    // 5.499999999999971 in row 275: inside the window only thanks to the edge tolerance
    // both sides use (with a plain t >= 5.5 the switch would come a row later).
    let col = fmpy.col("delta_col");
    let first_col = col
        .iter()
        .position(|&v| v == 0.02)
        .expect("the col 3211 starts");
    assert_eq!(first_col, 275, "row of the first +A of the col 3211");
    assert!(
        fmpy.times[first_col] < 5.5,
        "t = {:?}",
        fmpy.times[first_col]
    );
    let phi = fmpy.col("phi");
    let span =
        phi.iter().cloned().fold(f64::MIN, f64::max) - phi.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.01, "roll moved only {span} rad");
}

/// heli.ssp with 3211s on its system inputs, exactly as a user writes them. The stop time
/// 10 s with h = 0.02 is where FMPy's running time (9.999999999999876 after 500 additions)
/// makes one more step, to 10.019999999999875, than t0 + n h would.
#[test]
fn heli_ssp_3211_cosim_fmpy_compat_equals_simulate_ssp() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let (fmpy, _) = compare(&heli_ssp(), &heli_3211s(), 10.0, 0.02, dir.path());
    check_heli_open_loop(&fmpy);
    assert_eq!(fmpy.rows.len(), 501, "FMPy's rows for stop 10, h 0.02");
}

/// FMPy's running time after `n` steps of `h` (t += h from 0).
fn running_time(n: usize, h: f64) -> f64 {
    let mut t = 0.0;
    for _ in 0..n {
        t += h;
    }
    t
}

/// The same flight with both conventions of the module docs out of play: each connector
/// first gets an explicit constant 0 (a windowed signal's end does not matter), and the stop
/// time is FMPy's own running time after 500 steps (9.999999999999876), so FMPy makes
/// exactly 500 steps. Everything else of the comparison is as strict.
#[test]
fn heli_ssp_3211_equals_simulate_ssp_with_explicit_zero_and_stop_on_the_grid() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let mut signals = Vec::new();
    for s in heli_3211s() {
        signals.push(zero(s.connector));
        signals.push(Sig { mode: "add", ..s });
    }
    let stop = running_time(500, 0.02);
    let (fmpy, _) = compare(&heli_ssp(), &signals, stop, 0.02, dir.path());
    check_heli_open_loop(&fmpy);
    assert_eq!(
        fmpy.rows.len(),
        500,
        "FMPy's rows up to its own time after 500 steps"
    );
    // After its window (5.5 s + 7 x 0.3 s) the collective connector is back at 0.
    let col = fmpy.col("delta_col");
    assert_eq!(*col.last().expect("rows"), 0.0, "delta_col after its 3211");
}

/// Packages tests/systems/heli_pd with heli.fmu and a freshly built pd_attitude.fmu.
fn heli_pd_ssp(dir: &Path) -> std::path::PathBuf {
    let pd = c_fmus::pd_attitude::build(&dir.join("fmu"));
    let ssp = dir.join("heli_pd.ssp");
    package_ssp(
        &test_system("heli_pd"),
        &[("heli.fmu", &fmu_path("heli")), ("pd_attitude.fmu", &pd)],
        &ssp,
    );
    ssp
}

fn heli_pd_doublets() -> Vec<Sig> {
    vec![
        doublet("phi_ref", 1.0, 1.0, 0.05),
        doublet("theta_ref", 4.0, 1.0, 0.05),
    ]
}

fn check_closed_loop(fmpy: &Table) {
    // The loop is closed: the controller's command reaches the plant.
    let cmd = fmpy.col("pd.delta_lat");
    let applied = fmpy.col("heli.delta_lat");
    assert!(cmd.iter().any(|&v| v != 0.0), "pd commands something");
    assert_eq!(cmd, applied, "connections copy within the row");
    let phi = fmpy.col("heli.phi");
    assert!(phi.iter().any(|&v| (v - phi[0]).abs() > 0.01), "roll moved");
}

/// The closed loop heli + pd_attitude with doublets on the attitude references.
#[test]
fn heli_pd_doublets_cosim_fmpy_compat_equals_simulate_ssp() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let ssp = heli_pd_ssp(dir.path());
    let (fmpy, _) = compare(&ssp, &heli_pd_doublets(), 10.0, 0.02, dir.path());
    check_closed_loop(&fmpy);
}

/// The closed loop with the two cosim differences neutralized, as for the open loop.
#[test]
fn heli_pd_doublets_equal_simulate_ssp_with_explicit_zero_and_stop_on_the_grid() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let ssp = heli_pd_ssp(dir.path());
    let mut signals = Vec::new();
    for s in heli_pd_doublets() {
        signals.push(zero(s.connector));
        signals.push(Sig { mode: "add", ..s });
    }
    let (fmpy, _) = compare(&ssp, &signals, running_time(500, 0.02), 0.02, dir.path());
    check_closed_loop(&fmpy);
}
