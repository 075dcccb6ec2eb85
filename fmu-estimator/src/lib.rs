//! Online identification of the X-Cell .60 by radial basis function networks on a moving
//! window, and its stability and control derivatives by the Delta Method and the Modified
//! Delta Method (Kantue 2011 ch. 4 and appendix C), as a plain Rust library and (feature
//! `fmi-export`) an FMI 2.0 Co-Simulation FMU.
#![forbid(unsafe_code)]

pub mod actuators;
pub mod config;
pub mod equation_error;
pub mod estimator;
pub mod extract;
pub mod fmu;
pub mod lanes;
pub mod ols;
pub mod prefilter;
pub mod rbf;
pub mod schedule;
pub mod sensor_noise;
pub mod signals;
pub mod statistics;
pub mod window;

pub use config::{Config, ConfigError, DropRule, MODES, Mode, Variant};
pub use estimator::{DerivativeOutput, Estimator, StepReport};
pub use extract::Method;

#[cfg(feature = "fmi-export")]
fmi2_export::export_fmi2!(fmu::EstimatorFmu);
