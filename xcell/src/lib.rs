//! The MIT X-Cell .60 miniature helicopter: the nonlinear model of Kantue (2011) chapter 2,
//! after Gavrilets, Mettler and Feron (2003), as a plain Rust library with no FMU code: the
//! plant FMU (`fmu-heli`), the estimator's actuator models and the controller's a priori
//! model are all built on it.
#![forbid(unsafe_code)]

pub mod aero;
pub mod delay;
pub mod dynamics;
pub mod engine;
pub mod fault_effects;
pub mod frames;
pub mod linearize;
pub mod modes;
pub mod params;
pub mod plant;
pub mod report;
pub mod rigid_body;
pub mod rng;
pub mod saturate;
pub mod sensors;
pub mod servo;
pub mod state;
pub mod trim;
pub mod turbulence;
pub mod yaw_gyro;

pub use dynamics::{Airframe, Helicopter};
pub use params::Params;
pub use state::{Actuators, Controls, Faults, PlantState, Wind};
pub use trim::{TrimError, TrimPoint, solve_trim, trim};
