//! Appendix C's row bookkeeping, emulated (a hypothesis of issue 15, `--appendix-c-rows`).
//!
//! Appendix C stores each step's estimates by the input's position in that step's list of
//! active inputs (`par_est(i, cd)`, `i` counting the rows of `est_sig` after the constant
//! inputs are deleted), holds a kept network's estimates by copying the previous column's
//! first `j` rows, and after the loop reads every derivative's series from the row of its
//! input in the *last* step's list (`channel(i) = ii` where `par_ch(i)` equals
//! `signals(ii)`). Neither `par_est` nor `channel` is cleared between the channels of a run:
//! a row a step does not write keeps what the previous channel wrote there, and a derivative
//! whose input is not in the last step's list reads the row its position last named. Here
//! the bookkeeping is carried over the flights of one speed in appendix C's order (controls
//! `rs` 1-5, channels `meas_ch` in their order); what the study's runs carried in from
//! other speeds or earlier runs is not known.

use fmu_estimator::signals::{CHANNELS, DERIVATIVES, INPUTS, N_CHANNELS, N_INPUTS};
use fmu_estimator::{Config, Estimator};

use crate::EvalError;
use crate::estimation::{FlightData, STEP};

/// What one step of a replay gave, as appendix C records it.
#[derive(Debug, Clone, PartialEq)]
pub struct StepTrace {
    /// The window's active inputs ([`INPUTS`] indices, in order).
    pub active: Vec<usize>,
    /// Per channel, the estimates for every input of its network when the network is new
    /// this step (network input order), or None when it was kept.
    pub new: [Option<Vec<f64>>; N_CHANNELS],
}

/// Replays `data` at `config`, recording each step's active inputs and, for the `channels`
/// given, the estimates of every network input whenever the channel's network is new.
pub fn trace(
    data: &FlightData,
    config: &Config,
    channels: &[usize],
) -> Result<Vec<StepTrace>, EvalError> {
    let mut est = Estimator::new(config.clone()).map_err(|e| EvalError::Model(e.to_string()))?;
    Ok(data
        .samples
        .iter()
        .map(|(x, y)| {
            let report = est.step(x, y, STEP);
            let mut new: [Option<Vec<f64>>; N_CHANNELS] = Default::default();
            for &c in channels {
                if report.trained[c] {
                    new[c] = Some(est.input_estimates(c));
                }
            }
            StepTrace {
                active: est.active_inputs().to_vec(),
                new,
            }
        })
        .collect())
}

/// One channel of one flight in appendix C: its channel name and `par_ch`, the inputs
/// whose derivatives it plots (input names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plotted {
    /// The channel ([`CHANNELS`] name).
    pub channel: &'static str,
    /// `par_ch`, in its order ([`INPUTS`] names).
    pub inputs: &'static [&'static str],
}

/// Appendix C's `meas_ch` of a flight (by the grid's flight name) with each channel's
/// `par_ch`, at `speed` (m/s). The pitch channel of the collective flight plots `d_col` in
/// forward flight; at hover neither branch of its `if` applies and `par_ch` stays the
/// heave channel's.
pub fn plotted(flight: &str, speed: f64) -> &'static [Plotted] {
    const fn p(channel: &'static str, inputs: &'static [&'static str]) -> Plotted {
        Plotted { channel, inputs }
    }
    const LON: [Plotted; 3] = [
        p("ax", &["u", "theta", "a1"]),
        p("q_dot", &["a1"]),
        p("a1_dot", &["a1", "delta_lon"]),
    ];
    const LAT: [Plotted; 3] = [
        p("ay", &["v", "phi", "b1"]),
        p("p_dot", &["v", "b1"]),
        p("b1_dot", &["b1", "delta_lat"]),
    ];
    const COL_FORWARD: [Plotted; 2] = [p("az", &["w", "delta_col"]), p("q_dot", &["delta_col"])];
    const COL_HOVER: [Plotted; 2] = [
        p("az", &["w", "delta_col"]),
        p("q_dot", &["w", "delta_col"]),
    ];
    const PED: [Plotted; 1] = [p("r_dot", &["r", "delta_ped"])];
    const THR: [Plotted; 1] = [p("r_dot", &["delta_thr"])];
    match flight {
        "lon" => &LON,
        "lat" => &LAT,
        "col" if speed > 0.0 => &COL_FORWARD,
        "col" => &COL_HOVER,
        "ped" => &PED,
        "thr" => &THR,
        _ => &[],
    }
}

/// The channel indices a flight's bookkeeping needs traced.
pub fn traced_channels(flight: &str, speed: f64) -> Vec<usize> {
    plotted(flight, speed)
        .iter()
        .filter_map(|p| CHANNELS.iter().position(|&c| c == p.channel))
        .collect()
}

/// A derivative's series as appendix C plots and saves it.
#[derive(Debug, Clone, PartialEq)]
pub struct Read {
    /// Index into [`DERIVATIVES`].
    pub derivative: usize,
    /// The value at every step (NaN where the row read holds one).
    pub series: Vec<f64>,
}

/// Appendix C's `par_est` and `channel`, carried across the channels and flights of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Ledger {
    /// `par_est(i, cd)`: per step, the rows by position.
    par_est: Vec<[f64; N_INPUTS]>,
    /// `channel(i)`: the row each `par_ch` position last named.
    channel: Vec<Option<usize>>,
}

impl Ledger {
    /// An empty run of `steps` steps (MATLAB's zero fill).
    pub fn new(steps: usize) -> Self {
        Self {
            par_est: vec![[0.0; N_INPUTS]; steps],
            channel: Vec::new(),
        }
    }

    /// Runs appendix C's loop over `trace` for one plotted channel and reads its
    /// derivatives' series; a `par_ch` position never named reads NaN throughout (MATLAB
    /// would stop there). An unknown channel or input name reads nothing.
    pub fn run(&mut self, trace: &[StepTrace], plotted: &Plotted) -> Vec<Read> {
        let Some(c) = CHANNELS.iter().position(|&n| n == plotted.channel) else {
            return Vec::new();
        };
        for (cd, step) in trace.iter().enumerate().take(self.par_est.len()) {
            if cd == 0 {
                self.par_est[0] = [0.0; N_INPUTS];
                continue;
            }
            match &step.new[c] {
                Some(values) => {
                    for (row, &v) in self.par_est[cd].iter_mut().zip(values) {
                        *row = v;
                    }
                }
                None => {
                    let held = self.par_est[cd - 1];
                    let j = step.active.len().min(N_INPUTS);
                    self.par_est[cd][..j].copy_from_slice(&held[..j]);
                }
            }
        }
        let last: &[usize] = trace.last().map_or(&[], |s| &s.active);
        let mut reads = Vec::new();
        for (position, name) in plotted.inputs.iter().enumerate() {
            let Some(input) = INPUTS.iter().position(|n| n == name) else {
                continue;
            };
            if self.channel.len() <= position {
                self.channel.resize(position + 1, None);
            }
            if let Some(row) = last.iter().position(|&i| i == input) {
                self.channel[position] = Some(row);
            }
            let Some(derivative) = DERIVATIVES
                .iter()
                .position(|d| d.channel == c && d.input == input)
            else {
                continue;
            };
            let series = match self.channel[position] {
                Some(row) => self.par_est.iter().map(|r| r[row]).collect(),
                None => vec![f64::NAN; self.par_est.len()],
            };
            reads.push(Read { derivative, series });
        }
        reads
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(active: &[usize], new: Option<(usize, Vec<f64>)>) -> StepTrace {
        let mut s = StepTrace {
            active: active.to_vec(),
            new: Default::default(),
        };
        if let Some((c, v)) = new {
            s.new[c] = Some(v);
        }
        s
    }

    #[test]
    fn a_derivative_reads_the_row_of_its_input_in_the_last_list() {
        // a1_dot (channel 6) on inputs q (4), a1 (8) and delta_lon (10); delta_lon drops
        // out of the last list, so A_lon reads the row its par_ch position last named (row 0,
        // left there by an earlier channel).
        let a1_dot = 6;
        let trace = vec![
            step(&[], None),
            step(&[4, 8, 10], Some((a1_dot, vec![0.5, -9.0, 35.0]))),
            step(&[4, 8, 10], None),
            step(&[4, 8], Some((a1_dot, vec![0.4, -8.0]))),
        ];
        let mut ledger = Ledger::new(trace.len());
        ledger.channel = vec![Some(0), Some(0)];
        let reads = ledger.run(
            &trace,
            &Plotted {
                channel: "a1_dot",
                inputs: &["a1", "delta_lon"],
            },
        );
        let a_a1 = &reads[0];
        assert_eq!(DERIVATIVES[a_a1.derivative].name, "A_a1");
        assert_eq!(a_a1.series, vec![0.0, -9.0, -9.0, -8.0]);
        let a_lon = &reads[1];
        assert_eq!(DERIVATIVES[a_lon.derivative].name, "A_lon");
        // Row 0 (the stale position): q's partial, never the 35 of delta_lon.
        assert_eq!(a_lon.series, vec![0.0, 0.5, 0.5, 0.4]);
    }

    #[test]
    fn a_row_a_step_does_not_write_keeps_the_previous_channels_value() {
        let trace = vec![
            step(&[], None),
            step(&[0, 7, 8], Some((0, vec![-0.04, -9.6, -9.5]))),
            step(&[0, 7, 8], Some((0, vec![-0.05, -9.8, -9.7]))),
        ];
        let mut ledger = Ledger::new(trace.len());
        ledger.run(
            &trace,
            &Plotted {
                channel: "ax",
                inputs: &["u", "theta", "a1"],
            },
        );
        // The next channel holds only row 0 at step 2 (one input active): rows 1 and 2 keep
        // what the ax channel wrote there.
        let trace_q = vec![
            step(&[], None),
            step(&[0, 7, 8], Some((4, vec![0.1, 0.2, 99.0]))),
            step(&[0], None),
        ];
        ledger.run(
            &trace_q,
            &Plotted {
                channel: "q_dot",
                inputs: &["a1"],
            },
        );
        assert_eq!(ledger.par_est[2][..3], [0.1, -9.8, -9.7]);
    }
}
