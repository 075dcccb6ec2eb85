//! cosim: an FMI 2.0 Co-Simulation master driven by SSP 1.0 system descriptions and TOML
//! scenarios, for any conformant linux64 FMUs.
//!
//! [`fmu`] opens FMUs (all import-side `unsafe` is in [`fmu::import`]); [`ssp`] and
//! [`scenario`] read what to run; [`system`] resolves and checks it and [`order`] orders it; [`limits`] bounds its
//! size; [`engine`] runs it; [`metrics`] measures it as it records; [`record`], [`plot`] and [`report`] write what came out, into
//! the folder [`output`] clears first; [`show`] formats numbers for people; [`tabular`] writes CSV fields and markdown headers; [`campaign`] runs
//! grid and Monte Carlo studies of many runs.

pub mod campaign;
pub mod engine;
pub mod error;
pub mod fmu;
pub mod limits;
pub mod metrics;
pub mod order;
pub mod output;
pub mod plot;
pub mod record;
pub mod report;
pub mod scenario;
pub mod show;
pub mod ssp;
pub mod system;
pub mod tabular;
pub mod xml;
