//! A model's variables that live in a struct field, declared once: each as a row of name,
//! bounds, unit, description and one accessor (a field path, through the
//! [`field!`](crate::field) macro) that both `fmi2Get*` and `fmi2Set*` use. A settings table
//! gives parameters, their start values read from the default configuration; an inputs
//! table gives inputs. Rows in a table are numbered by position (append, never insert, so a
//! variable keeps its value reference), and the accessor names the field, so no index has
//! to match another list's order.

use crate::variables::{Causality, Start, VarType, Variability, VariableSpec};

/// What a field holds and how it is read and written.
#[derive(Debug, Clone, Copy)]
pub enum Access<C> {
    /// A Real field.
    Real {
        /// Reads it.
        get: fn(&C) -> f64,
        /// Writes it.
        set: fn(&mut C, f64),
        /// Lower bound (`-inf`: none).
        min: f64,
        /// Upper bound (`inf`: none).
        max: f64,
        /// Unit.
        unit: &'static str,
    },
    /// An Integer field.
    Integer {
        /// Reads it.
        get: fn(&C) -> i32,
        /// Writes it.
        set: fn(&mut C, i32),
        /// Lower bound.
        min: i32,
        /// Upper bound.
        max: i32,
    },
    /// A Boolean field.
    Boolean {
        /// Reads it.
        get: fn(&C) -> bool,
        /// Writes it.
        set: fn(&mut C, bool),
    },
}

/// One variable held in a field of `C`.
#[derive(Debug, Clone, Copy)]
pub struct Field<C> {
    /// The variable name.
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// How it is read and written.
    pub access: Access<C>,
}

/// One row of a field table. Real with bounds:
/// `field!(Config, "roll.pole", roll.pole, 0.01..=200.0, "rad/s", "doc")`; Real without
/// bounds: `field!(Inputs, "phi", phi, "rad", "doc")`; Integer:
/// `field!(Settings, "window", window, integer 10..=500, "doc")`; Boolean:
/// `field!(Config, "adaptation", adaptation, "doc")`. The path may end in an array index:
/// `commands.excitation[0]`.
#[macro_export]
macro_rules! field {
    ($c:ty, $name:literal, $($field:ident).+ $([$index:literal])?, $min:literal ..= $max:literal, $unit:literal, $doc:expr) => {
        $crate::fields::Field::<$c> {
            name: $name,
            description: $doc,
            access: $crate::fields::Access::Real {
                get: |c: &$c| c.$($field).+$([$index])?,
                set: |c: &mut $c, v: f64| c.$($field).+$([$index])? = v,
                min: $min,
                max: $max,
                unit: $unit,
            },
        }
    };
    ($c:ty, $name:literal, $($field:ident).+ $([$index:literal])?, integer $min:literal ..= $max:literal, $doc:expr) => {
        $crate::fields::Field::<$c> {
            name: $name,
            description: $doc,
            access: $crate::fields::Access::Integer {
                get: |c: &$c| c.$($field).+$([$index])?,
                set: |c: &mut $c, v: i32| c.$($field).+$([$index])? = v,
                min: $min,
                max: $max,
            },
        }
    };
    ($c:ty, $name:literal, $($field:ident).+ $([$index:literal])?, $unit:literal, $doc:expr) => {
        $crate::fields::Field::<$c> {
            name: $name,
            description: $doc,
            access: $crate::fields::Access::Real {
                get: |c: &$c| c.$($field).+$([$index])?,
                set: |c: &mut $c, v: f64| c.$($field).+$([$index])? = v,
                min: f64::NEG_INFINITY,
                max: f64::INFINITY,
                unit: $unit,
            },
        }
    };
    ($c:ty, $name:literal, $($field:ident).+ $([$index:literal])?, $doc:expr) => {
        $crate::fields::Field::<$c> {
            name: $name,
            description: $doc,
            access: $crate::fields::Access::Boolean {
                get: |c: &$c| c.$($field).+$([$index])?,
                set: |c: &mut $c, v: bool| c.$($field).+$([$index])? = v,
            },
        }
    };
}

impl<C> Field<C> {
    /// The variable of causality `parameter` at value reference `vr`, its start read from
    /// `defaults`.
    pub fn parameter(&self, vr: u32, defaults: &C) -> VariableSpec {
        let spec = VariableSpec::parameter(self.name, vr, self.start(defaults));
        self.described(spec)
    }

    /// The variable of causality `input` and `variability` at value reference `vr`, its start
    /// read from `defaults`.
    pub fn input(&self, vr: u32, variability: Variability, defaults: &C) -> VariableSpec {
        let spec = VariableSpec::real(self.name, vr, Causality::Input, variability)
            .of_type(self.var_type())
            .start(self.start(defaults));
        self.described(spec)
    }

    /// The base type.
    pub fn var_type(&self) -> VarType {
        match self.access {
            Access::Real { .. } => VarType::Real,
            Access::Integer { .. } => VarType::Integer,
            Access::Boolean { .. } => VarType::Boolean,
        }
    }

    fn start(&self, c: &C) -> Start {
        match self.access {
            Access::Real { get, .. } => Start::Real(get(c)),
            Access::Integer { get, .. } => Start::Integer(get(c)),
            Access::Boolean { get, .. } => Start::Boolean(get(c)),
        }
    }

    fn described(&self, spec: VariableSpec) -> VariableSpec {
        let spec = match self.access {
            Access::Real { min, max, unit, .. } => {
                let spec = if min.is_finite() || max.is_finite() {
                    spec.bounds(min, max)
                } else {
                    spec
                };
                spec.unit(unit)
            }
            Access::Integer { min, max, .. } => spec.bounds(f64::from(min), f64::from(max)),
            Access::Boolean { .. } => spec,
        };
        spec.describe(self.description)
    }

    /// The value as a Real (another type reads as none).
    pub fn real(&self, c: &C) -> Option<f64> {
        match self.access {
            Access::Real { get, .. } => Some(get(c)),
            _ => None,
        }
    }

    /// The value as an Integer (another type reads as none).
    pub fn integer(&self, c: &C) -> Option<i32> {
        match self.access {
            Access::Integer { get, .. } => Some(get(c)),
            _ => None,
        }
    }

    /// The value as a Boolean (another type reads as none).
    pub fn boolean(&self, c: &C) -> Option<bool> {
        match self.access {
            Access::Boolean { get, .. } => Some(get(c)),
            _ => None,
        }
    }

    /// Writes a Real value; false for another type.
    pub fn set_real(&self, c: &mut C, v: f64) -> bool {
        match self.access {
            Access::Real { set, .. } => {
                set(c, v);
                true
            }
            _ => false,
        }
    }

    /// Writes an Integer value; false for another type.
    pub fn set_integer(&self, c: &mut C, v: i32) -> bool {
        match self.access {
            Access::Integer { set, .. } => {
                set(c, v);
                true
            }
            _ => false,
        }
    }

    /// Writes a Boolean value; false for another type.
    pub fn set_boolean(&self, c: &mut C, v: bool) -> bool {
        match self.access {
            Access::Boolean { set, .. } => {
                set(c, v);
                true
            }
            _ => false,
        }
    }

    /// The value as a Real if it is outside the field's bounds (or not finite): what a check
    /// of a configuration built outside the FMU reports.
    pub fn out_of_range(&self, c: &C) -> Option<(f64, f64, f64)> {
        match self.access {
            Access::Real { get, min, max, .. } => {
                let v = get(c);
                (!(min..=max).contains(&v)).then_some((v, min, max))
            }
            Access::Integer { get, min, max, .. } => {
                let v = get(c);
                (!(min..=max).contains(&v)).then_some((
                    f64::from(v),
                    f64::from(min),
                    f64::from(max),
                ))
            }
            Access::Boolean { .. } => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::variables::{Causality, Start, VarType, Variability};

    #[derive(Default)]
    struct Inner {
        pole: f64,
    }

    #[derive(Default)]
    struct Cfg {
        inner: Inner,
        on: bool,
        window: i32,
        phi: f64,
    }

    #[test]
    fn one_accessor_reads_and_writes_and_gives_the_variable() {
        let pole = field!(Cfg, "inner.pole", inner.pole, 0.5..=2.0, "rad/s", "a pole");
        let on = field!(Cfg, "on", on, "a switch");
        let window = field!(Cfg, "window", window, integer 10..=500, "samples");
        let mut c = Cfg {
            inner: Inner { pole: 1.5 },
            on: true,
            window: 100,
            phi: 0.0,
        };
        assert_eq!(pole.real(&c), Some(1.5));
        assert!(pole.set_real(&mut c, 0.75));
        assert_eq!(c.inner.pole, 0.75);
        assert!(!pole.set_boolean(&mut c, false));
        assert_eq!(on.boolean(&c), Some(true));
        assert!(on.set_boolean(&mut c, false) && !c.on);
        assert_eq!(window.integer(&c), Some(100));
        assert!(window.set_integer(&mut c, 5) && c.window == 5);
        assert_eq!(window.out_of_range(&c), Some((5.0, 10.0, 500.0)));
        assert_eq!(pole.out_of_range(&c), None);
        let spec = pole.parameter(7, &Cfg::default());
        assert_eq!(
            (spec.vr, spec.min, spec.max, spec.unit),
            (7, Some(0.5), Some(2.0), Some("rad/s"))
        );
        assert_eq!(spec.start, Some(Start::Real(0.0)));
        assert_eq!(on.parameter(8, &Cfg::default()).var_type, VarType::Boolean);
        let w = window.parameter(9, &Cfg::default());
        assert_eq!(
            (w.var_type, w.min, w.max, w.start),
            (
                VarType::Integer,
                Some(10.0),
                Some(500.0),
                Some(Start::Integer(0))
            )
        );
    }

    #[test]
    fn an_input_without_bounds_declares_none() {
        let phi = field!(Cfg, "phi", phi, "rad", "roll angle");
        let spec = phi.input(1, Variability::Continuous, &Cfg::default());
        assert_eq!(
            (spec.causality, spec.min, spec.max, spec.unit),
            (Causality::Input, None, None, Some("rad"))
        );
    }
}
