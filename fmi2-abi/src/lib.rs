//! The C interface of FMI 2.0 (Co-Simulation and Model Exchange) in Rust, shared by the
//! export layer (`fmi2-export`) and the co-simulation master's importer: the standard's C
//! types and structs, the 44 function types and names, and the status codes as enums.
//! Declarations only: nothing here calls or dereferences anything.

pub mod functions;
pub mod status;
pub mod types;

pub use functions::{FUNCTION_NAMES, MODEL_EXCHANGE_ONLY};
pub use status::{FmuKind, Status, StatusKind};
