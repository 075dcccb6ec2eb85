//! The progress bar of `cosim run` (on a terminal, after the first second).

use std::io::Write;
use std::time::Instant;

/// A one-line progress display on stderr.
pub struct Bar {
    started: Instant,
    last: Option<Instant>,
    enabled: bool,
}

impl Bar {
    /// A bar shown only if `enabled`.
    pub fn new(enabled: bool) -> Self {
        Self {
            started: Instant::now(),
            last: None,
            enabled,
        }
    }

    /// Shows simulated time `t` (s) of a run from `start` to `stop` (s).
    pub fn update(&mut self, t: f64, start: f64, stop: f64) {
        if !self.enabled || self.started.elapsed().as_secs_f64() < 1.0 {
            return;
        }
        if self.last.is_some_and(|l| l.elapsed().as_millis() < 200) {
            return;
        }
        self.last = Some(Instant::now());
        let f = ((t - start) / (stop - start)).clamp(0.0, 1.0);
        let filled = (f * 30.0) as usize;
        let _ = write!(
            std::io::stderr(),
            "\r  [{}{}] {:5.1}%  t = {t:.2} / {stop} s",
            "#".repeat(filled),
            ".".repeat(30 - filled),
            f * 100.0
        );
    }

    /// Ends the line the bar drew on.
    pub fn done(&self) {
        if self.enabled && self.last.is_some() {
            warn!("");
        }
    }
}
