//! The co-simulation algorithm: initialization in the standard order, fixed steps
//! t = t0 + n h, Jacobi or Gauss-Seidel exchange, scenario signals, and a clean stop with
//! everything recorded so far when an FMU discards or fails.
//!
//! Conventions (standard mode): a row at t_k holds the outputs at t_k and the inputs that were
//! applied over the step that ended at t_k (at t0: the inputs set during initialization).
//! Signals are evaluated at the start of each step and held over it.
//!
//! `compat = "fmpy"` reproduces `fmpy.ssp.simulate_ssp` instead: every connector starts at 0
//! (no initial propagation), each component sets its inputs from its own connector values,
//! which connections update only after all components have stepped (so values, system inputs
//! included, reach their consumers one step later), rows are stamped with the start time of
//! the step that produced them, no row is written at t0, and time advances by repeated
//! addition while t < stop. Only Jacobi is defined there.

mod grid;
mod init;
mod outcome;
mod prepare;
mod runtime;

use std::time::{Duration, Instant};

pub use grid::{FIT_TOLERANCE, step_count};
use init::InitFailure;
pub use outcome::{Ending, RunOutcome, Snapshot};
use runtime::{Read, Runtime, Write, read_outputs, step};

use crate::error::CosimError;
use crate::fmu::description::VarType;
use crate::fmu::import::{CallError, LogMessage};
use crate::limits::RunSize;
use crate::scenario::{Algorithm, Scenario, Signal};
use crate::system::{Endpoint, ResolvedSystem};

/// Run settings from the command line (each overrides the scenario and the SSD).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunOptions {
    /// Algorithm.
    pub algorithm: Option<Algorithm>,
    /// Communication step (s).
    pub step: Option<f64>,
    /// Stop time (s).
    pub stop: Option<f64>,
    /// Start time (s).
    pub start: Option<f64>,
    /// Ask FMUs for debug logging.
    pub fmu_logging: bool,
}

/// The settings a run uses, after all overrides.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Settings {
    /// Start time (s).
    pub start: f64,
    /// Stop time (s).
    pub stop: f64,
    /// Communication step (s).
    pub step: f64,
    /// Number of steps from start to stop ((stop − start)/step, whole within
    /// [`FIT_TOLERANCE`]).
    pub steps: u64,
    /// Algorithm.
    pub algorithm: Algorithm,
    /// Whether FMPy's conventions are reproduced.
    pub fmpy_compat: bool,
    /// Component order of a step.
    pub order: Vec<String>,
}

/// Receives the recorded rows.
pub trait RowSink {
    /// The column names (after `time`).
    fn header(&mut self, names: &[String]) -> Result<(), CosimError>;
    /// One row.
    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), CosimError>;
}

/// Called with the simulated time after each step (progress display).
pub type Progress<'a> = &'a mut dyn FnMut(f64, &Settings);

/// Asked before initialization and before each step: the name of the signal that asks the
/// run to stop (`"SIGINT"`), or `None` to go on.
pub type Interrupt<'a> = &'a dyn Fn() -> Option<String>;

/// A system prepared to run: resolved, with its scenario checked against it.
pub struct Simulation {
    system: ResolvedSystem,
    scenario: Scenario,
    settings: Settings,
    options: RunOptions,
    /// Slot names (`component.variable` or system connector).
    slots: Vec<String>,
    /// Signals on system connectors: (connector slot, signal index).
    system_signals: Vec<(usize, usize)>,
    /// Recorded slots.
    recorded: Vec<usize>,
    /// Slots of links (from, to), for FMPy-compatible propagation and system outputs.
    link_slots: Vec<(usize, usize)>,
    plan: Vec<(Vec<Write>, Vec<Read>)>,
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("settings", &self.settings)
            .finish()
    }
}

impl Simulation {
    /// The settings the run will use.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The resolved system.
    pub fn system(&self) -> &ResolvedSystem {
        &self.system
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The size of the run: steps, rows and columns of the CSV and its estimated bytes.
    pub fn size(&self) -> RunSize {
        let names = self.recorded_names();
        // "time" and a comma before each name, and the line end.
        let header: usize = 5 + names.iter().map(|n| n.len() + 1).sum::<usize>();
        let steps = self.settings.steps;
        // Standard: a row at t0 and after each step; FMPy: after each step only.
        let rows = if self.settings.fmpy_compat {
            steps
        } else {
            steps.saturating_add(1)
        };
        RunSize::estimate(steps, rows, names.len() as u64 + 1, header as u64)
    }

    /// The names of the recorded columns.
    pub fn recorded_names(&self) -> Vec<String> {
        self.recorded
            .iter()
            .map(|&s| self.slots[s].clone())
            .collect()
    }

    fn order(&self) -> Vec<usize> {
        self.settings
            .order
            .iter()
            .filter_map(|n| self.system.components.iter().position(|c| &c.name == n))
            .collect()
    }

    fn signals(&self) -> &[Signal] {
        &self.scenario.signals
    }

    /// Sets the signalled system connectors for time `t`: each starts from 0 (what an
    /// unconnected connector delivers) and takes its signals in file order, so a windowed
    /// signal leaves 0 behind when its window ends.
    fn apply_system_signals(&self, values: &mut [f64], t: f64) {
        let mut started: Vec<usize> = Vec::new();
        for &(slot, si) in &self.system_signals {
            if !started.contains(&slot) {
                values[slot] = 0.0;
                started.push(slot);
            }
            values[slot] = self.signals()[si].apply(t, values[slot]);
        }
    }

    fn update_system_outputs(&self, values: &mut [f64]) {
        for (&(from, to), l) in self.link_slots.iter().zip(&self.system.links) {
            if matches!(l.to, Endpoint::System { .. }) {
                values[to] = values[from];
            }
        }
    }

    /// Sets a component's inputs for a step starting at `t`.
    fn write_inputs(
        &self,
        rt: &mut Runtime,
        values: &mut [f64],
        t: f64,
        own: bool,
    ) -> Result<(), CallError> {
        let started = Instant::now();
        let mut k = 0;
        for w in &rt.writes {
            // Standard: what the connection delivers now; FMPy-compatible: the input
            // connector's own value, which connections update after each step.
            let base = match (own, w.source) {
                (true, Some(_)) => values[w.slot],
                (false, Some(src)) => values[src],
                (_, None) => w.start_value,
            };
            let mut v = base;
            for &si in &w.signals {
                v = self.signals()[si].apply(t, v);
            }
            values[w.slot] = v;
            match w.var_type {
                VarType::Real => {
                    rt.real_write_values[k] = v;
                    k += 1;
                }
                VarType::Integer | VarType::Enumeration => {
                    rt.instance.set_integer(&[w.vr], &[v.round() as i32])?;
                }
                VarType::Boolean => {
                    rt.instance.set_boolean(&[w.vr], &[v != 0.0])?;
                }
                VarType::String => {}
            }
        }
        if !rt.real_write_vrs.is_empty() {
            rt.instance
                .set_real(&rt.real_write_vrs, &rt.real_write_values)?;
        }
        rt.time += started.elapsed();
        Ok(())
    }

    /// Runs the prepared system, sending rows to `sink` (the header first); see
    /// [`Simulation::run_interruptible`].
    pub fn run(
        &self,
        sink: &mut dyn RowSink,
        progress: Progress<'_>,
    ) -> Result<RunOutcome, CosimError> {
        self.run_interruptible(sink, progress, &|| None)
    }

    /// Runs the prepared system, sending rows to `sink` (the header first) and stopping
    /// after the step in progress when `interrupt` names a signal. An FMU failure (in
    /// initialization too), an interrupt and a row that cannot be written end the run with
    /// their [`Ending`]; `Err` only when it cannot start for another reason (an FMU that
    /// does not instantiate, initial outputs that do not settle).
    pub fn run_interruptible(
        &self,
        sink: &mut dyn RowSink,
        progress: Progress<'_>,
        interrupt: Interrupt<'_>,
    ) -> Result<RunOutcome, CosimError> {
        let s = self.settings.clone();
        let mut values = vec![0.0; self.slots.len()];
        let mut messages = Vec::new();
        let stopped = |ending: Ending, messages: Vec<LogMessage>| RunOutcome {
            ending,
            steps: 0,
            final_time: s.start,
            wall_time: 0.0,
            fmu_time: Vec::new(),
            messages,
            snapshots: Vec::new(),
        };
        if let Err(e) = sink.header(&self.recorded_names()) {
            return Ok(stopped(
                Ending::OutputFailed {
                    time: s.start,
                    message: e.to_string(),
                },
                messages,
            ));
        }
        if let Some(signal) = interrupt() {
            let ending = Ending::Interrupted {
                time: s.start,
                signal,
            };
            return Ok(stopped(ending, messages));
        }
        let mut runtimes = Vec::new();
        let initialized = self.initialize(&mut values, &mut runtimes);
        if let Err(failure) = initialized {
            // fmi2Terminate is not allowed before initialization ended: the instances are
            // only freed (when `runtimes` drops).
            for rt in &runtimes {
                messages.extend(rt.instance.take_messages());
            }
            return match failure {
                InitFailure::Other(e) => Err(e),
                InitFailure::Call {
                    component,
                    context,
                    error,
                } => Ok(stopped(
                    Ending::Failed {
                        component: self.system.components[component].name.clone(),
                        call: error.call.to_owned(),
                        status: error.status.to_owned(),
                        time: s.start,
                        messages: context.into_iter().chain(error.messages).collect(),
                    },
                    messages,
                )),
            };
        }
        // Time in the FMUs is reported against the stepping loop's wall time: the loop's only.
        for rt in &mut runtimes {
            rt.time = Duration::ZERO;
        }
        let mut row = vec![0.0; self.recorded.len()];
        let record = |values: &[f64], row: &mut Vec<f64>| {
            for (r, &slot) in row.iter_mut().zip(&self.recorded) {
                *r = values[slot];
            }
        };
        if !s.fmpy_compat {
            record(&values, &mut row);
        }
        let order = self.order();
        let mut snapshots = Vec::new();
        let mut due = self.snapshot_times();
        let started = Instant::now();
        let mut steps: u64 = 0;
        let mut time = s.start;
        // Standard: t_n = t0 + n h for the whole number of steps prepare found.
        // FMPy: time += h while time < stop.
        let whole = s.steps;
        let mut ending = Ending::Completed;
        if !s.fmpy_compat
            && let Err(e) = sink.row(s.start, &row)
        {
            ending = Ending::OutputFailed {
                time: s.start,
                message: e.to_string(),
            };
        }
        loop {
            if ending != Ending::Completed {
                break;
            }
            if let Some(signal) = interrupt() {
                ending = Ending::Interrupted { time, signal };
                break;
            }
            if s.fmpy_compat {
                if time >= s.stop {
                    break;
                }
            } else if steps >= whole {
                break;
            }
            let t = if s.fmpy_compat {
                time
            } else {
                s.start + steps as f64 * s.step
            };
            self.apply_system_signals(&mut values, t);
            let failure = match s.algorithm {
                Algorithm::Jacobi => {
                    let mut failure = None;
                    for &ci in &order {
                        if let Err(e) =
                            self.write_inputs(&mut runtimes[ci], &mut values, t, s.fmpy_compat)
                        {
                            failure = Some((ci, e));
                            break;
                        }
                    }
                    if failure.is_none() {
                        for &ci in &order {
                            match step(&mut runtimes[ci], t, s.step) {
                                Ok(None) => {}
                                Ok(Some(d)) => {
                                    ending = self.discarded(&mut runtimes[ci], ci, t, d);
                                    break;
                                }
                                Err(e) => {
                                    failure = Some((ci, e));
                                    break;
                                }
                            }
                        }
                    }
                    if failure.is_none() && ending == Ending::Completed {
                        for &ci in &order {
                            if let Err(e) = read_outputs(&mut runtimes[ci], &mut values) {
                                failure = Some((ci, e));
                                break;
                            }
                        }
                    }
                    failure
                }
                Algorithm::GaussSeidel => {
                    let mut failure = None;
                    for &ci in &order {
                        let result = self
                            .write_inputs(&mut runtimes[ci], &mut values, t, false)
                            .and_then(|_| step(&mut runtimes[ci], t, s.step));
                        match result {
                            Ok(None) => {}
                            Ok(Some(d)) => {
                                ending = self.discarded(&mut runtimes[ci], ci, t, d);
                                break;
                            }
                            Err(e) => {
                                failure = Some((ci, e));
                                break;
                            }
                        }
                        if let Err(e) = read_outputs(&mut runtimes[ci], &mut values) {
                            failure = Some((ci, e));
                            break;
                        }
                    }
                    failure
                }
            };
            for rt in &runtimes {
                messages.extend(rt.instance.take_messages());
            }
            if let Some((ci, e)) = failure {
                ending = Ending::Failed {
                    component: self.system.components[ci].name.clone(),
                    call: e.call.to_owned(),
                    status: e.status.to_owned(),
                    time: t,
                    messages: e.messages.clone(),
                };
            }
            if ending != Ending::Completed {
                break;
            }
            steps += 1;
            if s.fmpy_compat {
                for &(from, to) in &self.link_slots {
                    values[to] = values[from];
                }
                record(&values, &mut row);
                let written = sink.row(time, &row);
                time += s.step;
                if let Err(e) = written {
                    ending = Ending::OutputFailed {
                        time,
                        message: e.to_string(),
                    };
                }
            } else {
                self.update_system_outputs(&mut values);
                time = s.start + steps as f64 * s.step;
                record(&values, &mut row);
                if let Err(e) = sink.row(time, &row) {
                    ending = Ending::OutputFailed {
                        time,
                        message: e.to_string(),
                    };
                }
            }
            while due
                .first()
                .is_some_and(|&at| time >= at - FIT_TOLERANCE * s.step)
            {
                due.remove(0);
                self.take_snapshots(&mut runtimes, time, &mut snapshots);
            }
            progress(time, &s);
        }
        let wall_time = started.elapsed().as_secs_f64();
        if ending == Ending::Completed && time < s.stop - FIT_TOLERANCE * (s.stop - s.start) {
            // Not reachable with the grid prepare checked; never call such a run complete.
            ending = Ending::Failed {
                component: String::new(),
                call: "the stepping loop".into(),
                status: "stopped short".into(),
                time,
                messages: vec![format!(
                    "the run ended at t = {time} s before its stop time {} s",
                    s.stop
                )],
            };
        }
        for rt in runtimes.iter_mut() {
            let _ = rt.instance.terminate();
            messages.extend(rt.instance.take_messages());
        }
        let fmu_time = runtimes
            .iter()
            .zip(&self.system.components)
            .map(|(rt, c)| (c.name.clone(), rt.time.as_secs_f64()))
            .collect();
        Ok(RunOutcome {
            ending,
            steps,
            final_time: time,
            wall_time,
            fmu_time,
            messages,
            snapshots,
        })
    }

    /// The scenario's snapshot times within the run, ascending (a time at or before the
    /// start is taken after the first step).
    fn snapshot_times(&self) -> Vec<f64> {
        let mut t: Vec<f64> = self.scenario.snapshots.times.clone();
        t.sort_by(f64::total_cmp);
        t.dedup();
        t
    }

    /// Serializes the state of each component the scenario names (default: each that can)
    /// at `time`; a component that cannot is recorded with the reason.
    fn take_snapshots(&self, runtimes: &mut [Runtime], time: f64, out: &mut Vec<Snapshot>) {
        let wanted = &self.scenario.snapshots.components;
        for (rt, c) in runtimes.iter_mut().zip(&self.system.components) {
            let cs = c.fmu.description().co_simulation.as_ref();
            let can = cs.is_some_and(|cs| cs.can_get_and_set_state && cs.can_serialize_state);
            let named = wanted.contains(&c.name);
            if !(named || (wanted.is_empty() && can)) {
                continue;
            }
            let state = if can {
                rt.instance.serialize_state().map_err(|e| e.to_string())
            } else {
                Err(format!(
                    "{} does not declare canGetAndSetFMUstate and canSerializeFMUstate",
                    c.name
                ))
            };
            out.push(Snapshot {
                component: c.name.clone(),
                time,
                state,
            });
        }
    }

    fn discarded(&self, rt: &mut Runtime, ci: usize, t: f64, messages: Vec<String>) -> Ending {
        let terminated = rt.instance.terminated().unwrap_or(true);
        Ending::Discarded {
            component: self.system.components[ci].name.clone(),
            time: t,
            terminated,
            messages,
        }
    }
}
