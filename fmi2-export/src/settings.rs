//! A model's settings declared once: each as a row of name, bounds, unit, description and
//! one accessor (a field path, through the [`setting!`](crate::setting) macro) that both
//! `fmi2Get*` and `fmi2Set*` use, the start value read from the default configuration. The
//! rows' positions give the value references (append, never insert, so a setting keeps its
//! number).

use crate::variables::{Start, VariableSpec};

/// What a setting holds.
#[derive(Debug, Clone, Copy)]
pub enum Access<C> {
    /// A Real setting.
    Real {
        /// Reads it.
        get: fn(&C) -> f64,
        /// Writes it.
        set: fn(&mut C, f64),
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
        /// Unit.
        unit: &'static str,
    },
    /// A Boolean setting.
    Boolean {
        /// Reads it.
        get: fn(&C) -> bool,
        /// Writes it.
        set: fn(&mut C, bool),
    },
}

/// One setting of a configuration `C`.
#[derive(Debug, Clone, Copy)]
pub struct Setting<C> {
    /// The variable name.
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// How it is read and written.
    pub access: Access<C>,
}

/// A Real setting: `setting!(Config, "roll.pole", roll.pole, 0.01..=200.0, "rad/s", "doc")`;
/// a Boolean one: `setting!(Config, "adaptation", adaptation, "doc")`.
#[macro_export]
macro_rules! setting {
    ($c:ty, $name:literal, $($field:ident).+, $min:literal ..= $max:literal, $unit:literal, $doc:expr) => {
        $crate::settings::Setting::<$c> {
            name: $name,
            description: $doc,
            access: $crate::settings::Access::Real {
                get: |c: &$c| c.$($field).+,
                set: |c: &mut $c, v: f64| c.$($field).+ = v,
                min: $min,
                max: $max,
                unit: $unit,
            },
        }
    };
    ($c:ty, $name:literal, $($field:ident).+, $doc:expr) => {
        $crate::settings::Setting::<$c> {
            name: $name,
            description: $doc,
            access: $crate::settings::Access::Boolean {
                get: |c: &$c| c.$($field).+,
                set: |c: &mut $c, v: bool| c.$($field).+ = v,
            },
        }
    };
}

impl<C> Setting<C> {
    /// The parameter's variable at value reference `vr`, its start read from `defaults`.
    pub fn spec(&self, vr: u32, defaults: &C) -> VariableSpec {
        match self.access {
            Access::Real {
                get,
                min,
                max,
                unit,
                ..
            } => VariableSpec::parameter(self.name, vr, Start::Real(get(defaults)))
                .bounds(min, max)
                .unit(unit)
                .describe(self.description),
            Access::Boolean { get, .. } => {
                VariableSpec::parameter(self.name, vr, Start::Boolean(get(defaults)))
                    .describe(self.description)
            }
        }
    }

    /// The value as a Real (a Boolean setting reads as none).
    pub fn real(&self, c: &C) -> Option<f64> {
        match self.access {
            Access::Real { get, .. } => Some(get(c)),
            Access::Boolean { .. } => None,
        }
    }

    /// The value as a Boolean (a Real setting reads as none).
    pub fn boolean(&self, c: &C) -> Option<bool> {
        match self.access {
            Access::Boolean { get, .. } => Some(get(c)),
            Access::Real { .. } => None,
        }
    }

    /// Writes a Real value; false for a Boolean setting.
    pub fn set_real(&self, c: &mut C, v: f64) -> bool {
        match self.access {
            Access::Real { set, .. } => {
                set(c, v);
                true
            }
            Access::Boolean { .. } => false,
        }
    }

    /// Writes a Boolean value; false for a Real setting.
    pub fn set_boolean(&self, c: &mut C, v: bool) -> bool {
        match self.access {
            Access::Boolean { set, .. } => {
                set(c, v);
                true
            }
            Access::Real { .. } => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::variables::{Start, VarType};

    #[derive(Default)]
    struct Inner {
        pole: f64,
    }

    #[derive(Default)]
    struct Cfg {
        inner: Inner,
        on: bool,
    }

    #[test]
    fn one_accessor_reads_and_writes_and_gives_the_variable() {
        let pole = setting!(Cfg, "inner.pole", inner.pole, 0.5..=2.0, "rad/s", "a pole");
        let on = setting!(Cfg, "on", on, "a switch");
        let mut c = Cfg {
            inner: Inner { pole: 1.5 },
            on: true,
        };
        assert_eq!(pole.real(&c), Some(1.5));
        assert!(pole.set_real(&mut c, 0.75));
        assert_eq!(c.inner.pole, 0.75);
        assert!(!pole.set_boolean(&mut c, false));
        assert_eq!(on.boolean(&c), Some(true));
        assert!(on.set_boolean(&mut c, false) && !c.on);
        let spec = pole.spec(7, &Cfg::default());
        assert_eq!(
            (spec.vr, spec.min, spec.max, spec.unit),
            (7, Some(0.5), Some(2.0), Some("rad/s"))
        );
        assert_eq!(spec.start, Some(Start::Real(0.0)));
        assert_eq!(on.spec(8, &Cfg::default()).var_type, VarType::Boolean);
    }
}
