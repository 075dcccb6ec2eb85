//! The testbed's studies: the closed-loop and estimation cases, their metrics and the
//! runs behind the evaluation and benchmark binaries. Nothing here depends on a crate that
//! exists only for cross-checks; the main job (`cargo xtask demo`) runs `closed-loop-eval`.

pub mod bench;
pub mod closed_loop;
pub mod closed_loop_cases;
pub mod cosim;
pub mod error;
pub mod estimation;
pub mod loop_metrics;
pub mod loop_sweep;
pub mod parallel;
pub mod paths;
pub mod reproduction;
pub mod robustness;
pub mod sim_margins;
pub mod trust;

pub use error::{EvalError, run_main};
