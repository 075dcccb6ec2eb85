//! Aerodynamic components, each a pure function of typed inputs (thesis 2.4).

pub mod fin;
pub mod fuselage;
pub mod inflow;
pub mod main_rotor;
pub mod stabilizer;
pub mod tail_rotor;
