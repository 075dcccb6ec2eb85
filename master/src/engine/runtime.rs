//! A component at run time: its instance, what is written to it and read from it each
//! step, and the FMI calls of a step.

use std::time::{Duration, Instant};

use crate::fmu::description::VarType;
use crate::fmu::import::{CallError, Instance, Status};
use crate::scenario::Value;

/// An input (or tunable parameter) written before each step.
#[derive(Debug, Clone)]
pub(super) struct Write {
    pub(super) slot: usize,
    pub(super) vr: u32,
    pub(super) var_type: VarType,
    pub(super) source: Option<usize>,
    pub(super) start_value: f64,
    pub(super) signals: Vec<usize>,
}

/// An output read after each step.
#[derive(Debug, Clone)]
pub(super) struct Read {
    pub(super) slot: usize,
    pub(super) vr: u32,
    pub(super) var_type: VarType,
}

pub(super) struct Runtime {
    pub(super) instance: Instance,
    pub(super) writes: Vec<Write>,
    pub(super) reads: Vec<Read>,
    pub(super) time: Duration,
    /// Value references of the Real writes, and a buffer for their values (one
    /// fmi2SetReal per step, no allocation).
    pub(super) real_write_vrs: Vec<u32>,
    pub(super) real_write_values: Vec<f64>,
    /// Value references and slots of the Real reads, and a buffer (one fmi2GetReal).
    pub(super) real_read_vrs: Vec<u32>,
    pub(super) real_read_slots: Vec<usize>,
    pub(super) real_read_values: Vec<f64>,
}

impl Runtime {
    pub(super) fn new(instance: Instance, writes: Vec<Write>, reads: Vec<Read>) -> Self {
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

/// Steps one component; `Ok(Some(messages))` on fmi2Discard.
pub(super) fn step(rt: &mut Runtime, t: f64, h: f64) -> Result<Option<Vec<String>>, CallError> {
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
pub(super) fn read_outputs(rt: &mut Runtime, values: &mut [f64]) -> Result<(), CallError> {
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

pub(super) fn set_parameter(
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
