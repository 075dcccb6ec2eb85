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

use std::time::{Duration, Instant};

use crate::error::CosimError;
use crate::fmu::description::VarType;
use crate::fmu::import::{CallError, Instance, LogMessage, Status};
use crate::scenario::{Algorithm, Scenario, Signal, Value};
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
    /// Algorithm.
    pub algorithm: Algorithm,
    /// Whether FMPy's conventions are reproduced.
    pub fmpy_compat: bool,
    /// Component order of a step.
    pub order: Vec<String>,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "outcome", rename_all = "lowercase")]
pub enum Ending {
    /// Ran to the stop time.
    Completed,
    /// An FMU discarded a step; the run stopped there.
    Discarded {
        /// Component.
        component: String,
        /// Time of the failed step's start (s).
        time: f64,
        /// Whether the FMU asked to terminate (fmi2Terminated).
        terminated: bool,
        /// What the FMU logged.
        messages: Vec<String>,
    },
    /// An FMU returned fmi2Error or fmi2Fatal.
    Failed {
        /// Component.
        component: String,
        /// The call.
        call: String,
        /// Status name.
        status: String,
        /// Simulated time when it happened (s).
        time: f64,
        /// What the FMU logged.
        messages: Vec<String>,
    },
}

impl Ending {
    /// One line for the terminal.
    pub fn describe(&self) -> String {
        match self {
            Self::Completed => "completed".into(),
            Self::Discarded {
                component,
                time,
                terminated,
                messages,
            } => format!(
                "stopped at t = {time}: {component} discarded the step{}{}",
                if *terminated {
                    " and asked to terminate"
                } else {
                    ""
                },
                if messages.is_empty() {
                    String::new()
                } else {
                    format!(": {}", messages.join(" | "))
                }
            ),
            Self::Failed {
                component,
                call,
                status,
                time,
                messages,
            } => format!(
                "failed at t = {time}: {component}: {call} returned {status}{}",
                if messages.is_empty() {
                    String::new()
                } else {
                    format!(": {}", messages.join(" | "))
                }
            ),
        }
    }
}

/// What a run produced besides its rows.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RunOutcome {
    /// How it ended.
    pub ending: Ending,
    /// Steps completed.
    pub steps: u64,
    /// Simulated time reached (s).
    pub final_time: f64,
    /// Wall time of the stepping loop (s).
    pub wall_time: f64,
    /// Wall time inside each component's calls (s), in component order.
    pub fmu_time: Vec<(String, f64)>,
    /// Every message the FMUs logged (instance, status, category, text).
    pub messages: Vec<LogMessage>,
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

/// An input (or tunable parameter) written before each step.
#[derive(Debug, Clone)]
struct Write {
    slot: usize,
    vr: u32,
    var_type: VarType,
    source: Option<usize>,
    start_value: f64,
    signals: Vec<usize>,
}

/// An output read after each step.
#[derive(Debug, Clone)]
struct Read {
    slot: usize,
    vr: u32,
    var_type: VarType,
}

struct Runtime {
    instance: Instance,
    writes: Vec<Write>,
    reads: Vec<Read>,
    time: Duration,
    /// Value references of the Real writes, and a buffer for their values (one
    /// fmi2SetReal per step, no allocation).
    real_write_vrs: Vec<u32>,
    real_write_values: Vec<f64>,
    /// Value references and slots of the Real reads, and a buffer (one fmi2GetReal).
    real_read_vrs: Vec<u32>,
    real_read_slots: Vec<usize>,
    real_read_values: Vec<f64>,
}

impl Runtime {
    fn new(instance: Instance, writes: Vec<Write>, reads: Vec<Read>) -> Self {
        let real_write_vrs: Vec<u32> = writes
            .iter()
            .filter(|w| w.var_type == VarType::Real)
            .map(|w| w.vr)
            .collect();
        let real_reads: Vec<&Read> = reads
            .iter()
            .filter(|r| r.var_type == VarType::Real)
            .collect();
        Self {
            real_write_values: vec![0.0; real_write_vrs.len()],
            real_write_vrs,
            real_read_vrs: real_reads.iter().map(|r| r.vr).collect(),
            real_read_slots: real_reads.iter().map(|r| r.slot).collect(),
            real_read_values: vec![0.0; real_reads.len()],
            instance,
            writes,
            reads,
            time: Duration::ZERO,
        }
    }
}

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

fn parse_start(text: Option<&str>, ty: VarType) -> f64 {
    match (text, ty) {
        (Some(s), VarType::Boolean) => f64::from(u8::from(s == "true" || s == "1")),
        (Some(s), _) => s.trim().parse().unwrap_or(0.0),
        (None, _) => 0.0,
    }
}

fn slot_of(slots: &mut Vec<String>, name: String) -> usize {
    match slots.iter().position(|s| *s == name) {
        Some(i) => i,
        None => {
            slots.push(name);
            slots.len() - 1
        }
    }
}

impl Simulation {
    /// Resolves the system, checks the scenario's names against it and fixes the settings.
    pub fn prepare(
        system: ResolvedSystem,
        scenario: Scenario,
        options: RunOptions,
    ) -> Result<Self, CosimError> {
        let origin = system.origin.display().to_string();
        let invalid = |m: String| CosimError::Invalid(m);
        let compat = scenario.experiment.compat.is_some();
        let algorithm = options
            .algorithm
            .or(scenario.experiment.algorithm)
            .unwrap_or(Algorithm::Jacobi);
        if compat && algorithm != Algorithm::Jacobi {
            return Err(CosimError::Usage(
                "the FMPy-compatible mode reproduces fmpy.ssp.simulate_ssp, which is Jacobi only"
                    .into(),
            ));
        }
        let defaults = system
            .components
            .first()
            .and_then(|c| c.fmu.description().default_experiment);
        let start = options
            .start
            .or(scenario.experiment.start)
            .or(system.start_time)
            .or(defaults.and_then(|d| d.start))
            .unwrap_or(0.0);
        let stop = options
            .stop
            .or(scenario.experiment.stop)
            .or(system.stop_time)
            .or(defaults.and_then(|d| d.stop))
            .unwrap_or(start + 1.0);
        let step = options
            .step
            .or(scenario.experiment.step)
            .or(defaults.and_then(|d| d.step))
            .unwrap_or(0.02);
        if !(step.is_finite() && step > 0.0) {
            return Err(CosimError::Usage(format!(
                "the step must be positive, not {step}"
            )));
        }
        if !(start.is_finite() && stop.is_finite() && stop > start) {
            return Err(CosimError::Usage(format!(
                "the stop time {stop} must be after the start time {start}"
            )));
        }
        let order: Vec<usize> = match algorithm {
            Algorithm::Jacobi => (0..system.components.len()).collect(),
            Algorithm::GaussSeidel => system.gauss_seidel_order()?,
        };

        // Slots: every declared connector (system first, then components in SSD order).
        let mut slots = Vec::new();
        let system_slots: Vec<usize> = system
            .connectors
            .iter()
            .map(|c| slot_of(&mut slots, c.name.clone()))
            .collect();
        for (ci, c) in system.components.iter().enumerate() {
            for &vi in &c.connectors {
                slot_of(
                    &mut slots,
                    system.endpoint_name(Endpoint::Component {
                        component: ci,
                        variable: vi,
                    }),
                );
            }
        }
        let slot_for =
            |slots: &mut Vec<String>, e: Endpoint| slot_of(slots, system.endpoint_name(e));
        let link_slots: Vec<(usize, usize)> = system
            .links
            .iter()
            .map(|l| (slot_for(&mut slots, l.from), slot_for(&mut slots, l.to)))
            .collect();

        // Resolve signal targets: a system connector, or component.variable.
        let mut system_signals = Vec::new();
        let mut component_signals: Vec<Vec<(usize, usize)>> =
            vec![Vec::new(); system.components.len()];
        for (si, s) in scenario.signals.iter().enumerate() {
            if let Some(i) = system.connectors.iter().position(|c| c.name == s.target) {
                system_signals.push((system_slots[i], si));
                continue;
            }
            let (ci, vi) = target(&system, &s.target)
                .map_err(|m| invalid(format!("scenario signal on {}: {m}", s.target)))?;
            let v = &system.components[ci].fmu.description().variables[vi];
            let settable = v.causality == "input"
                || (v.causality == "parameter" && v.variability == "tunable");
            if !settable {
                return Err(invalid(format!(
                    "scenario signal on {}: it has causality {} and variability {}; only inputs and tunable parameters can change during a run",
                    s.target, v.causality, v.variability
                )));
            }
            if v.var_type == VarType::String {
                return Err(invalid(format!(
                    "scenario signal on {}: String variables take no signals",
                    s.target
                )));
            }
            component_signals[ci].push((vi, si));
        }
        for (name, value) in &scenario.parameters {
            let (ci, vi) = target(&system, name)
                .map_err(|m| invalid(format!("scenario parameter {name}: {m}")))?;
            let v = &system.components[ci].fmu.description().variables[vi];
            if !matches!(v.causality.as_str(), "parameter" | "input") {
                return Err(invalid(format!(
                    "scenario parameter {name}: it has causality {}; only parameters and inputs take values before initialization",
                    v.causality
                )));
            }
            if let Some(why) = value.misfit(v.var_type) {
                return Err(invalid(format!("scenario parameter {name}: {why}")));
            }
        }

        // What each component writes and reads.
        let mut plan = Vec::new();
        for (ci, c) in system.components.iter().enumerate() {
            let md = c.fmu.description();
            let mut writes: Vec<Write> = Vec::new();
            let mut reads: Vec<Read> = Vec::new();
            for (li, l) in system.links.iter().enumerate() {
                if let Endpoint::Component {
                    component,
                    variable,
                } = l.to
                    && component == ci
                {
                    let v = &md.variables[variable];
                    writes.push(Write {
                        slot: link_slots[li].1,
                        vr: v.vr,
                        var_type: v.var_type,
                        source: Some(link_slots[li].0),
                        start_value: parse_start(v.start.as_deref(), v.var_type),
                        signals: Vec::new(),
                    });
                }
                if let Endpoint::Component {
                    component,
                    variable,
                } = l.from
                    && component == ci
                    && !reads.iter().any(|r| r.slot == link_slots[li].0)
                {
                    let v = &md.variables[variable];
                    reads.push(Read {
                        slot: link_slots[li].0,
                        vr: v.vr,
                        var_type: v.var_type,
                    });
                }
            }
            for &(vi, si) in &component_signals[ci] {
                let v = &md.variables[vi];
                let slot = slot_of(&mut slots, format!("{}.{}", c.name, v.name));
                match writes.iter_mut().find(|w| w.slot == slot) {
                    Some(w) => w.signals.push(si),
                    None => writes.push(Write {
                        slot,
                        vr: v.vr,
                        var_type: v.var_type,
                        source: None,
                        start_value: parse_start(v.start.as_deref(), v.var_type),
                        signals: vec![si],
                    }),
                }
            }
            // Declared output connectors are read even when unconnected (they are recorded).
            for &vi in &c.connectors {
                let v = &md.variables[vi];
                let slot = slot_of(&mut slots, format!("{}.{}", c.name, v.name));
                if v.causality == "output" && !reads.iter().any(|r| r.slot == slot) {
                    reads.push(Read {
                        slot,
                        vr: v.vr,
                        var_type: v.var_type,
                    });
                }
            }
            plan.push((writes, reads));
        }

        // What to record.
        let mut recorded: Vec<usize> = Vec::new();
        let mut extra: Vec<String> = Vec::new();
        match &scenario.record.signals {
            Some(list) => extra.extend(list.iter().cloned()),
            None => {
                recorded.extend(0..slots.len());
                extra.extend(scenario.record.add.iter().cloned());
            }
        }
        for name in extra {
            let slot = match slots.iter().position(|s| *s == name) {
                Some(i) => i,
                None => {
                    let (ci, vi) = target(&system, &name)
                        .map_err(|m| invalid(format!("recorded signal {name}: {m}")))?;
                    let v = &system.components[ci].fmu.description().variables[vi];
                    if v.var_type == VarType::String {
                        return Err(invalid(format!(
                            "recorded signal {name}: String variables cannot be recorded"
                        )));
                    }
                    let slot = slot_of(&mut slots, name.clone());
                    plan[ci].1.push(Read {
                        slot,
                        vr: v.vr,
                        var_type: v.var_type,
                    });
                    slot
                }
            };
            if !recorded.contains(&slot) {
                recorded.push(slot);
            }
        }
        for p in &scenario.plots {
            for s in &p.signals {
                if !recorded.iter().any(|&r| slots[r] == *s) {
                    return Err(invalid(format!(
                        "plot \"{}\": {s} is not recorded (add it to [record] add)",
                        p.title
                    )));
                }
            }
        }
        let _ = origin;
        let settings = Settings {
            start,
            stop,
            step,
            algorithm,
            fmpy_compat: compat,
            order: order
                .iter()
                .map(|&i| system.components[i].name.clone())
                .collect(),
        };
        Ok(Self {
            system,
            scenario,
            settings,
            options,
            slots,
            system_signals,
            recorded,
            link_slots,
            plan,
        })
    }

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

    /// Instantiates and initializes every component (the standard order), returning the
    /// runtimes; a failure names the component and the call.
    fn initialize(&self, values: &mut [f64]) -> Result<Vec<Runtime>, CosimError> {
        let s = &self.settings;
        let setup = |name: &str, e: CallError| CosimError::Setup(format!("{name}: {e}"));
        let mut runtimes = Vec::new();
        for (ci, c) in self.system.components.iter().enumerate() {
            let mut instance = c.fmu.instantiate(&c.name, self.options.fmu_logging)?;
            // FMPy's simulate_ssp gives no stop time (and may step past it by rounding).
            instance
                .setup_experiment(None, s.start, (!s.fmpy_compat).then_some(s.stop))
                .map_err(|e| setup(&c.name, e))?;
            let md = c.fmu.description();
            for (vi, value, origin) in &c.parameters {
                let v = &md.variables[*vi];
                set_parameter(&mut instance, v.vr, v.var_type, &Value::from(value.clone()))
                    .map_err(|e| {
                        CosimError::Setup(format!(
                            "{} (parameter {} from {origin}): {e}",
                            c.name, v.name
                        ))
                    })?;
            }
            for (name, value) in &self.scenario.parameters {
                let (pc, vi) = target(&self.system, name).map_err(CosimError::Invalid)?;
                if pc == ci {
                    let v = &md.variables[vi];
                    set_parameter(&mut instance, v.vr, v.var_type, value).map_err(|e| {
                        CosimError::Setup(format!("{} (scenario parameter {name}): {e}", c.name))
                    })?;
                }
            }
            instance
                .enter_initialization_mode()
                .map_err(|e| setup(&c.name, e))?;
            let (writes, reads) = &self.plan[ci];
            runtimes.push(Runtime::new(instance, writes.clone(), reads.clone()));
        }
        if !s.fmpy_compat {
            // Inputs at t0, then initial outputs propagated to a fixed point.
            self.apply_system_signals(values, s.start);
            let limit = 2 * runtimes.len() + 2;
            let mut converged = false;
            for _ in 0..limit {
                for (ci, rt) in runtimes.iter_mut().enumerate() {
                    self.write_inputs(rt, values, s.start, false)
                        .map_err(|e| setup(&self.system.components[ci].name, e))?;
                }
                let before: Vec<u64> = values.iter().map(|v| v.to_bits()).collect();
                for (ci, rt) in runtimes.iter_mut().enumerate() {
                    read_outputs(rt, values)
                        .map_err(|e| setup(&self.system.components[ci].name, e))?;
                }
                self.update_system_outputs(values);
                if values.iter().map(|v| v.to_bits()).eq(before) {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(CosimError::Setup(format!(
                    "the initial outputs did not settle after {limit} exchanges: an algebraic loop through components with direct feedthrough"
                )));
            }
        }
        for (ci, rt) in runtimes.iter_mut().enumerate() {
            rt.instance
                .exit_initialization_mode()
                .map_err(|e| setup(&self.system.components[ci].name, e))?;
        }
        if !s.fmpy_compat {
            for (ci, rt) in runtimes.iter_mut().enumerate() {
                read_outputs(rt, values).map_err(|e| setup(&self.system.components[ci].name, e))?;
            }
            self.update_system_outputs(values);
        }
        Ok(runtimes)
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

    /// Runs the prepared system, sending rows to `sink` (the header first).
    pub fn run(
        &self,
        sink: &mut dyn RowSink,
        progress: Progress<'_>,
    ) -> Result<RunOutcome, CosimError> {
        let s = self.settings.clone();
        let mut values = vec![0.0; self.slots.len()];
        sink.header(&self.recorded_names())?;
        let mut runtimes = self.initialize(&mut values)?;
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
            sink.row(s.start, &row)?;
        }
        let order = self.order();
        let started = Instant::now();
        let mut steps: u64 = 0;
        let mut time = s.start;
        // Standard: t_n = t0 + n h, as many whole steps as fit (rounding of (stop-t0)/h
        // within 1e-9 counts as whole). FMPy: time += h while time < stop.
        let whole = ((s.stop - s.start) / s.step * (1.0 + 1e-12)).floor() as u64;
        let mut ending = Ending::Completed;
        let mut messages = Vec::new();
        loop {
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
                sink.row(time, &row)?;
                time += s.step;
            } else {
                self.update_system_outputs(&mut values);
                time = s.start + steps as f64 * s.step;
                record(&values, &mut row);
                sink.row(time, &row)?;
            }
            progress(time, &s);
        }
        let wall_time = started.elapsed().as_secs_f64();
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
        })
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

/// Steps one component; `Ok(Some(messages))` on fmi2Discard.
fn step(rt: &mut Runtime, t: f64, h: f64) -> Result<Option<Vec<String>>, CallError> {
    let started = Instant::now();
    let status = rt.instance.do_step(t, h);
    rt.time += started.elapsed();
    match status? {
        Status::Discard => Ok(Some(
            rt.instance
                .take_messages()
                .into_iter()
                .filter(|m| m.status != "fmi2OK")
                .map(|m| m.message)
                .collect(),
        )),
        Status::Pending => Err(CallError {
            call: "fmi2DoStep",
            status: "fmi2Pending",
            fatal: false,
            messages: vec!["asynchronous steps are not supported by this master".into()],
        }),
        _ => Ok(None),
    }
}

/// Reads a component's outputs into their slots.
fn read_outputs(rt: &mut Runtime, values: &mut [f64]) -> Result<(), CallError> {
    let started = Instant::now();
    if !rt.real_read_vrs.is_empty() {
        rt.instance
            .get_real(&rt.real_read_vrs, &mut rt.real_read_values)?;
        for (&slot, &v) in rt.real_read_slots.iter().zip(&rt.real_read_values) {
            values[slot] = v;
        }
    }
    for r in rt.reads.iter().filter(|r| r.var_type != VarType::Real) {
        values[r.slot] = match r.var_type {
            VarType::Integer | VarType::Enumeration => {
                let mut v = [0];
                rt.instance.get_integer(&[r.vr], &mut v)?;
                f64::from(v[0])
            }
            VarType::Boolean => {
                let mut v = [false];
                rt.instance.get_boolean(&[r.vr], &mut v)?;
                f64::from(u8::from(v[0]))
            }
            _ => 0.0,
        };
    }
    rt.time += started.elapsed();
    Ok(())
}

fn set_parameter(
    instance: &mut Instance,
    vr: u32,
    ty: VarType,
    value: &Value,
) -> Result<Status, CallError> {
    let mismatch = |what: &str| CallError {
        call: "fmi2Set*",
        status: "not called",
        fatal: false,
        messages: vec![format!("a {what} value for a {} variable", ty.name())],
    };
    match (ty, value) {
        (VarType::Real, Value::Number(x)) => instance.set_real(&[vr], &[*x]),
        (VarType::Integer | VarType::Enumeration, Value::Number(x)) if x.fract() == 0.0 => {
            instance.set_integer(&[vr], &[*x as i32])
        }
        (VarType::Boolean, Value::Boolean(b)) => instance.set_boolean(&[vr], &[*b]),
        (VarType::Boolean, Value::Number(x)) if *x == 0.0 || *x == 1.0 => {
            instance.set_boolean(&[vr], &[*x == 1.0])
        }
        (VarType::String, Value::Text(s)) => instance.set_string(&[vr], &[s.as_str()]),
        (_, Value::Number(_)) => Err(mismatch("numeric")),
        (_, Value::Boolean(_)) => Err(mismatch("Boolean")),
        (_, Value::Text(_)) => Err(mismatch("String")),
    }
}

/// Resolves `component.variable` (the longest component name that prefixes it).
fn target(system: &ResolvedSystem, name: &str) -> Result<(usize, usize), String> {
    let (ci, c) = system
        .components
        .iter()
        .enumerate()
        .filter(|(_, c)| name.starts_with(&format!("{}.", c.name)))
        .max_by_key(|(_, c)| c.name.len())
        .ok_or_else(|| {
            format!(
                "no component or system connector is called that (components: {}; system connectors: {})",
                system.components.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", "),
                if system.connectors.is_empty() {
                    "none".to_string()
                } else {
                    system.connectors.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                }
            )
        })?;
    let variable = &name[c.name.len() + 1..];
    let vi = c
        .fmu
        .description()
        .variables
        .iter()
        .position(|v| v.name == variable)
        .ok_or_else(|| format!("{} has no variable {variable}", c.name))?;
    Ok((ci, vi))
}
