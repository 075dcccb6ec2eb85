//! The neural-network reconfigurable flight controller (NN-RFC) of Kantue 2011 ch. 5 for the
//! X-Cell .60: roll and pitch attitude tracking by dynamic inversion of the parametrized model
//! of thesis 4.5.6 through the flapping states, an RBF neural network that learns the
//! inversion error online, and pseudo-control hedging at the actuator limits; as a plain Rust
//! library and (feature `fmi-export`) an FMI 2.0 Co-Simulation FMU.
#![forbid(unsafe_code)]

pub mod adaptive;
pub mod apriori;
pub mod axis;
pub mod config;
pub mod controller;
pub mod derivatives;
pub mod fmu;
pub mod gate;
pub mod reference_model;

pub use config::{AxisDesign, Config, ConfigError, DesiredDynamics};
pub use controller::{Controller, Measurements, Outputs};
pub use derivatives::AttitudeDerivatives;

#[cfg(feature = "fmi-export")]
fmi2_export::export_fmi2!(fmu::NnrfcFmu);
