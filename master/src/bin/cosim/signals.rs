//! SIGINT and SIGTERM: the first one asks the run to stop after the step in progress (and
//! cosim to clean up and exit 130); a second one ends cosim at once with 130.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use master::error::EXIT_INTERRUPTED;
use signal_hook::consts::{SIGINT, SIGTERM};

/// The signal that asked cosim to stop (0: none yet).
pub struct Signals {
    received: Arc<AtomicUsize>,
}

impl Signals {
    /// Installs the handlers; `Err` names the signal that could not be handled.
    pub fn install() -> Result<Self, String> {
        let received = Arc::new(AtomicUsize::new(0));
        let seen = Arc::new(std::sync::atomic::AtomicBool::new(false));
        for signal in [SIGINT, SIGTERM] {
            let fail = |e: std::io::Error| format!("cannot handle {}: {e}", name(signal));
            // A second signal: out at once (the temporary folders may stay behind).
            signal_hook::flag::register_conditional_shutdown(
                signal,
                i32::from(EXIT_INTERRUPTED),
                Arc::clone(&seen),
            )
            .map_err(fail)?;
            signal_hook::flag::register(signal, Arc::clone(&seen)).map_err(fail)?;
            signal_hook::flag::register_usize(signal, Arc::clone(&received), signal as usize)
                .map_err(fail)?;
        }
        Ok(Self { received })
    }

    /// Signals not handled (when installing failed): cosim dies by them as before.
    pub fn unhandled() -> Self {
        Self {
            received: Arc::new(AtomicUsize::new(0)),
        }
    }

    /// The name of the signal received, if one was.
    pub fn received(&self) -> Option<String> {
        match self.received.load(Ordering::SeqCst) {
            0 => None,
            n => Some(name(n as i32).to_owned()),
        }
    }
}

fn name(signal: i32) -> &'static str {
    match signal {
        SIGINT => "SIGINT",
        SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}
