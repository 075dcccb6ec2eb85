//! Model error: the plant's physical parameters off from the nominal X-Cell the controller's
//! a priori model is built on (nnrfc.fmu trims and linearizes the nominal helicopter
//! whatever heli.fmu is given).

use xcell::params::PARAM_META;

/// One plant dispersion: a heli.fmu parameter scaled from its Table 2.2 value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dispersion {
    /// Name for tables.
    pub name: &'static str,
    /// heli.fmu parameter.
    pub parameter: &'static str,
    /// Factor on its nominal value.
    pub factor: f64,
}

impl Dispersion {
    /// The parameter's value in the dispersed plant, or None if heli.fmu has no such
    /// parameter.
    pub fn value(self) -> Option<f64> {
        PARAM_META
            .iter()
            .find(|m| m.name == self.parameter)
            .map(|m| m.start * self.factor)
    }

    /// The `[parameters]` entry of the dispersed plant.
    pub fn parameter_line(self) -> Option<(String, String)> {
        self.value()
            .map(|v| (format!("heli.{}", self.parameter), format!("{v:?}")))
    }
}

const fn d(name: &'static str, parameter: &'static str, factor: f64) -> Dispersion {
    Dispersion {
        name,
        parameter,
        factor,
    }
}

/// The dispersions flown, one at a time: roll and pitch inertia ±20%, hub stiffness ±20%,
/// mass +10%, and the flapping time constant τ_e = 16/(γ_fb Ω) ±20% through the
/// stabilizer bar's Lock number (γ_fb / 1.2 makes τ_e 20% longer).
pub const DISPERSIONS: [Dispersion; 9] = [
    d("Ixx +20%", "Ixx", 1.2),
    d("Ixx −20%", "Ixx", 0.8),
    d("Iyy +20%", "Iyy", 1.2),
    d("Iyy −20%", "Iyy", 0.8),
    d("K_β +20%", "K_beta", 1.2),
    d("K_β −20%", "K_beta", 0.8),
    d("mass +10%", "m", 1.1),
    d("τ_e +20%", "gamma_fb", 1.0 / 1.2),
    d("τ_e −20%", "gamma_fb", 1.0 / 0.8),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_dispersion_names_a_heli_parameter() {
        for d in DISPERSIONS {
            assert!(d.value().is_some(), "{}", d.parameter);
        }
        let (k, v) = DISPERSIONS[0]
            .parameter_line()
            .expect("Ixx is a vehicle parameter");
        assert_eq!(k, "heli.Ixx");
        assert!((v.parse::<f64>().expect("a number") - 0.216).abs() < 1e-12);
    }
}
