//! Preparing a run: resolving every name of the scenario against the system, fixing the
//! settings, and planning what each component writes and reads.

use super::runtime::{Read, Write};
use super::{RunOptions, Settings, Simulation};
use crate::error::CosimError;
use crate::fmu::description::VarType;
use crate::scenario::{Algorithm, Origin, Scenario};
use crate::system::{Endpoint, ResolvedSystem};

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
        let steps = super::step_count(start, stop, step)?;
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
            // "scenario signal on x" or "fault 2 on x".
            let what = match s.origin {
                Origin::Signal(_) => format!("scenario signal on {}", s.target),
                Origin::Fault(_) => format!("{} on {}", s.origin, s.target),
            };
            let (ci, vi) =
                target(&system, &s.target).map_err(|m| invalid(format!("{what}: {m}")))?;
            let v = &system.components[ci].fmu.description().variables[vi];
            let settable = v.causality == "input"
                || (v.causality == "parameter" && v.variability == "tunable");
            if !settable {
                return Err(invalid(format!(
                    "{what}: it has causality {} and variability {}; only inputs and tunable parameters can change during a run",
                    v.causality, v.variability
                )));
            }
            if v.var_type == VarType::String {
                return Err(invalid(format!("{what}: String variables take no signals")));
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
            if let Some(why) = value.refusal(v) {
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
        for name in &scenario.snapshots.components {
            let Some(c) = system.components.iter().find(|c| c.name == *name) else {
                let known: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
                return Err(invalid(format!(
                    "[snapshots] component {name}: the system has {}",
                    known.join(", ")
                )));
            };
            let cs = c.fmu.description().co_simulation.as_ref();
            if !cs.is_some_and(|cs| cs.can_get_and_set_state && cs.can_serialize_state) {
                return Err(invalid(format!(
                    "[snapshots] component {name}: its FMU does not declare canGetAndSetFMUstate and canSerializeFMUstate"
                )));
            }
        }
        let is_recorded = |name: &str| recorded.iter().any(|&r| slots[r] == name);
        for p in &scenario.plots {
            for s in p.signals.iter().chain(p.valid.values()) {
                if !is_recorded(s) {
                    return Err(invalid(format!(
                        "plot \"{}\": {s} is not recorded (add it to [record] add)",
                        p.title
                    )));
                }
            }
            if let Some(s) = p.valid.keys().find(|k| !p.signals.contains(k)) {
                return Err(invalid(format!(
                    "plot \"{}\": valid names {s}, which the plot does not draw",
                    p.title
                )));
            }
        }
        for m in &scenario.metrics {
            for s in std::iter::once(&m.signal).chain(&m.minus) {
                if !is_recorded(s) {
                    return Err(invalid(format!(
                        "metric {}: {s} is not recorded (add it to [record] add)",
                        m.name
                    )));
                }
            }
            if let Some(to) = m.to
                && to <= start
            {
                return Err(invalid(format!(
                    "metric {}: to = {to} is not after the run's start ({start} s)",
                    m.name
                )));
            }
        }
        let _ = origin;
        let settings = Settings {
            start,
            stop,
            step,
            steps,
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
}

/// Resolves `component.variable` (the longest component name that prefixes it).
pub(super) fn target(system: &ResolvedSystem, name: &str) -> Result<(usize, usize), String> {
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
