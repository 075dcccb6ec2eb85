//! The training schedule of the real-time modes: which channel trains next, on which copy
//! of the window, and how far its training has got.
//!
//! A channel whose network stops fitting the window is due; due channels train one at a
//! time, longest due first. A training runs in phases, at most one per step: a snapshot of
//! the window is taken and the candidate matrices built (once for every channel trained on
//! that snapshot), then the spread and size are chosen on held-out samples, then the final
//! network is selected on all samples and its derivatives read off. No step therefore does
//! more than one phase of one training, however many channels fall due at once (all eight,
//! when the window's active inputs change). A snapshot serves for at most
//! [`SNAPSHOT_STEPS`] steps and only while the window's active inputs are the ones it was
//! taken with; a training in progress on a snapshot that no longer serves starts again.

use crate::rbf::{HoldoutChoice, Scaling};
use crate::signals::{N_CHANNELS, N_INPUTS};

/// Steps a snapshot serves for (0.5 s at 50 Hz): long enough to train all eight channels on
/// it (two or three phases each), short against the window (2 to 3 s).
pub const SNAPSHOT_STEPS: u64 = 25;

/// The window as it was when a training began.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Snapshot {
    /// The estimator step it was taken at (`None`: no snapshot).
    pub taken: Option<u64>,
    /// Training rows.
    pub rows: usize,
    /// The window's active inputs.
    pub active: Vec<usize>,
    /// Their scaling.
    pub scaling: Scaling,
    /// Training inputs, row-major, `N_INPUTS` per row.
    pub x: Vec<f64>,
    /// Training targets, channel-major, `rows` per channel.
    pub y: Vec<f64>,
}

/// How far the training of one channel has got.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    /// Next: choose spread and size on held-out samples (or, at a fixed spread, train).
    Choose,
    /// Next: the final selection with the spread and size chosen.
    Finish(HoldoutChoice),
}

/// A training in progress.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Job {
    /// The channel.
    pub channel: usize,
    /// Its next phase.
    pub phase: Phase,
}

/// The schedule's state (part of the estimator's, so that a restored estimator goes on
/// exactly as the original would).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Schedule {
    /// Steps taken with a full window.
    pub step: u64,
    /// Since which step each channel has been due (`None`: its network fits).
    pub due_since: [Option<u64>; N_CHANNELS],
    /// The snapshot trainings run on.
    pub snapshot: Snapshot,
    /// The training in progress.
    pub job: Option<Job>,
}

impl Schedule {
    /// An empty schedule with a snapshot sized for `window` samples.
    pub fn new(window: usize) -> Self {
        Self {
            step: 0,
            due_since: [None; N_CHANNELS],
            snapshot: Snapshot {
                taken: None,
                rows: 0,
                active: Vec::with_capacity(N_INPUTS),
                scaling: Scaling {
                    offset: Vec::with_capacity(N_INPUTS),
                    factor: Vec::with_capacity(N_INPUTS),
                },
                x: Vec::with_capacity(window * N_INPUTS),
                y: Vec::with_capacity(window * N_CHANNELS),
            },
            job: None,
        }
    }

    /// Records whether `channel` is due now.
    pub fn mark(&mut self, channel: usize, due: bool) {
        let since = &mut self.due_since[channel];
        if !due {
            *since = None;
            if self.job.is_some_and(|j| j.channel == channel) {
                self.job = None;
            }
        } else if since.is_none() {
            *since = Some(self.step);
        }
    }

    /// The channel due longest (the lowest of equals), if any.
    pub fn next_due(&self) -> Option<usize> {
        (0..N_CHANNELS)
            .filter_map(|c| self.due_since[c].map(|s| (s, c)))
            .min()
            .map(|(_, c)| c)
    }

    /// Whether the snapshot can still be trained on: taken less than [`SNAPSHOT_STEPS`]
    /// ago with the window's present active inputs.
    pub fn snapshot_serves(&self, active: &[usize]) -> bool {
        self.snapshot
            .taken
            .is_some_and(|t| self.step < t + SNAPSHOT_STEPS && self.snapshot.active == active)
    }

    /// Takes a snapshot of training data (`rows` rows of `x` and of each channel's `y`).
    pub fn take_snapshot(
        &mut self,
        rows: usize,
        active: &[usize],
        scaling: &Scaling,
        x: &[f64],
        y: &[f64],
    ) {
        let s = &mut self.snapshot;
        s.taken = Some(self.step);
        s.rows = rows;
        s.active.clear();
        s.active.extend_from_slice(active);
        s.scaling.offset.clear();
        s.scaling.offset.extend_from_slice(&scaling.offset);
        s.scaling.factor.clear();
        s.scaling.factor.extend_from_slice(&scaling.factor);
        s.x.clear();
        s.x.extend_from_slice(&x[..rows * N_INPUTS]);
        s.y.clear();
        s.y.extend_from_slice(&y[..rows * N_CHANNELS]);
        // A training begun on the old snapshot starts again on this one.
        self.job = None;
    }

    /// Channel `c`'s targets in the snapshot.
    pub fn targets(&self, c: usize) -> &[f64] {
        let rows = self.snapshot.rows;
        &self.snapshot.y[c * rows..(c + 1) * rows]
    }

    /// Whether a schedule read back from a serialized state is consistent for a window of
    /// `window` samples; what is wrong if not.
    pub fn check(&self, window: usize) -> Result<(), String> {
        let s = &self.snapshot;
        let n = s.active.len();
        let sized = s.rows <= window
            && s.x.len() == s.rows * N_INPUTS
            && s.y.len() == s.rows * N_CHANNELS
            && s.active.iter().all(|&i| i < N_INPUTS)
            && s.active.windows(2).all(|p| p[0] < p[1])
            && s.scaling.offset.len() == n
            && s.scaling.factor.len() == n;
        if !sized {
            return Err(format!(
                "training snapshot of {} rows over {n} inputs does not fit a window of {window}",
                s.rows
            ));
        }
        if s.taken.is_some_and(|t| t > self.step)
            || self.due_since.iter().flatten().any(|&d| d > self.step)
        {
            return Err("training schedule refers to steps not yet taken".into());
        }
        if self
            .job
            .is_some_and(|j| j.channel >= N_CHANNELS || s.taken.is_none())
        {
            return Err("training in progress without its channel or snapshot".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_channel_due_longest_trains_first_and_a_fitting_one_leaves_the_queue() {
        let mut s = Schedule::new(10);
        s.mark(5, true);
        s.step = 1;
        s.mark(2, true);
        s.mark(5, true);
        assert_eq!(s.next_due(), Some(5));
        s.job = Some(Job {
            channel: 5,
            phase: Phase::Choose,
        });
        s.mark(5, false);
        assert_eq!(s.job, None);
        assert_eq!(s.next_due(), Some(2));
    }

    #[test]
    fn a_snapshot_serves_only_its_inputs_and_only_for_a_while() {
        let mut s = Schedule::new(10);
        let scaling = Scaling::identity(2);
        let x = vec![0.0; 10 * N_INPUTS];
        let y = vec![0.0; 10 * N_CHANNELS];
        assert!(!s.snapshot_serves(&[0, 3]));
        s.take_snapshot(10, &[0, 3], &scaling, &x, &y);
        assert!(s.snapshot_serves(&[0, 3]));
        assert!(!s.snapshot_serves(&[0, 4]));
        s.step = SNAPSHOT_STEPS - 1;
        assert!(s.snapshot_serves(&[0, 3]));
        s.step = SNAPSHOT_STEPS;
        assert!(!s.snapshot_serves(&[0, 3]));
        assert!(s.check(10).is_ok());
        assert!(s.check(9).is_err());
    }
}
