//! Initialization in the standard order: instantiate, setup experiment, parameters (SSD
//! bindings, then the scenario), enter initialization, inputs at t0 and initial outputs
//! propagated to a fixed point, exit initialization.

use super::Simulation;
use super::prepare::target;
use super::runtime::{Runtime, read_outputs, set_parameter};
use crate::error::CosimError;
use crate::fmu::import::CallError;
use crate::scenario::Value;

/// Why initialization stopped: an FMU call that failed (the run's ending), or anything
/// else (an FMU that does not instantiate, initial outputs that do not settle).
pub(super) enum InitFailure {
    /// An FMU call failed: the component, what was being done, the call's error.
    Call {
        component: usize,
        context: Option<String>,
        error: CallError,
    },
    /// Anything else.
    Other(CosimError),
}

impl Simulation {
    /// Instantiates and initializes every component (the standard order) into `runtimes`;
    /// a failure names the component and the call.
    pub(super) fn initialize(
        &self,
        values: &mut [f64],
        runtimes: &mut Vec<Runtime>,
    ) -> Result<(), InitFailure> {
        let s = &self.settings;
        let call = |ci: usize, context: Option<String>| {
            move |error: CallError| InitFailure::Call {
                component: ci,
                context,
                error,
            }
        };
        for (ci, c) in self.system.components.iter().enumerate() {
            let mut instance = c
                .fmu
                .instantiate(&c.name, self.options.fmu_logging)
                .map_err(|e| InitFailure::Other(e.into()))?;
            // FMPy's simulate_ssp gives no stop time (and may step past it by rounding).
            let setup =
                instance.setup_experiment(None, s.start, (!s.fmpy_compat).then_some(s.stop));
            let md = c.fmu.description();
            let (writes, reads) = &self.plan[ci];
            runtimes.push(Runtime::new(instance, writes.clone(), reads.clone()));
            let Some(rt) = runtimes.last_mut() else {
                continue;
            };
            setup.map_err(call(ci, None))?;
            for (vi, value, origin) in &c.parameters {
                let v = &md.variables[*vi];
                set_parameter(
                    &mut rt.instance,
                    v.vr,
                    v.var_type,
                    &Value::from(value.clone()),
                )
                .map_err(call(
                    ci,
                    Some(format!("setting parameter {} from {origin}", v.name)),
                ))?;
            }
            for (name, value) in &self.scenario.parameters {
                let (pc, vi) = target(&self.system, name)
                    .map_err(|m| InitFailure::Other(CosimError::Invalid(m)))?;
                if pc == ci {
                    let v = &md.variables[vi];
                    set_parameter(&mut rt.instance, v.vr, v.var_type, value)
                        .map_err(call(ci, Some(format!("setting scenario parameter {name}"))))?;
                }
            }
            rt.instance
                .enter_initialization_mode()
                .map_err(call(ci, None))?;
        }
        if !s.fmpy_compat {
            // Inputs at t0, then initial outputs propagated to a fixed point.
            self.apply_system_signals(values, s.start);
            let limit = 2 * runtimes.len() + 2;
            let mut converged = false;
            for _ in 0..limit {
                for (ci, rt) in runtimes.iter_mut().enumerate() {
                    self.write_inputs(rt, values, s.start, false)
                        .map_err(call(ci, None))?;
                }
                let before: Vec<u64> = values.iter().map(|v| v.to_bits()).collect();
                for (ci, rt) in runtimes.iter_mut().enumerate() {
                    read_outputs(rt, values).map_err(call(ci, None))?;
                }
                self.update_system_outputs(values);
                if values.iter().map(|v| v.to_bits()).eq(before) {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(InitFailure::Other(CosimError::Setup(format!(
                    "the initial outputs did not settle after {limit} exchanges: an algebraic loop through components with direct feedthrough"
                ))));
            }
        }
        for (ci, rt) in runtimes.iter_mut().enumerate() {
            rt.instance
                .exit_initialization_mode()
                .map_err(call(ci, None))?;
        }
        if !s.fmpy_compat {
            for (ci, rt) in runtimes.iter_mut().enumerate() {
                read_outputs(rt, values).map_err(call(ci, None))?;
            }
            self.update_system_outputs(values);
        }
        Ok(())
    }
}
