//! heli.fmu: the X-Cell .60 of the `xcell` crate as an FMI 2.0 Co-Simulation and Model
//! Exchange FMU (feature `fmi-export` emits the C symbols).
#![forbid(unsafe_code)]

pub mod fmu;

#[cfg(feature = "fmi-export")]
fmi2_export::export_fmi2!(fmu::HeliFmu);
