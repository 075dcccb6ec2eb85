//! A safe FMI 2.0 export layer for Rust models (Co-Simulation and Model Exchange).
//!
//! A model implements [`Fmi2Model`]; its FMU crate invokes [`export_fmi2!`] once, behind the
//! feature that builds the FMU. The layer enforces the FMI 2.0 call sequence, checks every
//! argument against the model's [`VariableTable`], catches panics, supports many instances per
//! process, `fmi2Reset` and bit-exact FMU state get/set/serialize. All export-side `unsafe`
//! is in [`ffi`].

pub use fmi2_abi::fmi2_function_table as abi_table;
pub use fmi2_abi::functions as abi;
pub mod description;
pub mod ffi;
pub mod fields;
pub mod instance;
pub mod logger;
pub mod machine;
pub mod model;
pub mod slots;
pub mod state_blob;
pub mod state_fuzz;
pub use fmi2_abi::status;
mod uri;
pub mod variables;

pub use description::{DefaultExperiment, ModelInfo};
pub use instance::{EventInfo, Instance, SavedState};
pub use logger::{LogSink, Logger};
pub use machine::{Call, MachineState};
pub use model::{Fmi2Model, InstanceInfo, ModelError};
pub use slots::{SlotBuilder, SlottedVariables};
pub use status::{FmuKind, Status, StatusKind};
pub use uri::resource_dir_from_uri;
pub use variables::{
    Causality, Initial, Start, VarType, Variability, VariableSpec, VariableTable, static_name,
    static_names,
};
