//! The units the FMUs here use, with their SI base-unit exponents (FMI 2.0 section 2.2.2).

/// A unit name and the exponents of kg, m, s, A, K, mol, cd and rad it is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnitDefinition {
    /// The unit as variables name it.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i8; 8],
}

/// The base units in `BaseUnit` attribute order.
pub const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

const fn unit(name: &'static str, kg: i8, m: i8, s: i8, rad: i8) -> UnitDefinition {
    UnitDefinition {
        name,
        exponents: [kg, m, s, 0, 0, 0, 0, rad],
    }
}

/// Every unit a variable here may name.
pub const UNITS: &[UnitDefinition] = &[
    unit("1", 0, 0, 0, 0),
    unit("1/rad", 0, 0, 0, -1),
    unit("1/s", 0, 0, -1, 0),
    unit("1/s2", 0, 0, -2, 0),
    unit("Hz", 0, 0, -1, 0),
    unit("N", 1, 1, -2, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("N.m/rad", 1, 2, -2, -1),
    unit("W", 1, 2, -3, 0),
    unit("kg", 1, 0, 0, 0),
    unit("kg.m2", 1, 2, 0, 0),
    unit("kg/m3", 1, -3, 0, 0),
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("m2", 0, 2, 0, 0),
    unit("rad", 0, 0, 0, 1),
    unit("rad/(m.s)", 0, -1, -1, 1),
    unit("rad/s", 0, 0, -1, 1),
    unit("rad/s2", 0, 0, -2, 1),
    unit("rad/s3", 0, 0, -3, 1),
    unit("s", 0, 0, 1, 0),
    unit("s/rad", 0, 0, 1, -1),
];

/// The definition of a unit name, if it is one of [`UNITS`].
pub fn find(name: &str) -> Option<&'static UnitDefinition> {
    UNITS.iter().find(|u| u.name == name)
}
