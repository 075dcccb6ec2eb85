//! The a priori model: trim and derivatives of the nominal X-Cell .60 (thesis Table 2.2) at
//! the flight condition the controller is set up for, from the plant's own (`xcell`) trim and
//! linearization, so plain dynamic inversion has the best model one could have offline.

use serde::{Deserialize, Serialize};
use xcell::params::Params;
use xcell::report::trim_report;

use crate::derivatives::AttitudeDerivatives;

/// The trim attitude and flapping the controller works in perturbations of.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Trim {
    /// Roll angle φ at trim (rad).
    pub phi: f64,
    /// Pitch angle θ at trim (rad).
    pub theta: f64,
    /// Longitudinal flapping a1 at trim (rad).
    pub a1: f64,
    /// Lateral flapping b1 at trim (rad).
    pub b1: f64,
}

/// Trim and derivatives of the nominal model at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AprioriModel {
    /// Forward speed of the trim (m/s).
    pub speed: f64,
    /// The trim.
    pub trim: Trim,
    /// The reference derivatives there.
    pub derivatives: AttitudeDerivatives,
}

/// Why there is no a priori model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AprioriError {
    /// The nominal model does not trim at this speed.
    #[error("the nominal X-Cell .60 does not trim at {speed} m/s: {reason}")]
    NoTrim {
        /// The speed asked for (m/s).
        speed: f64,
        /// The trim solver's reason.
        reason: String,
    },
    /// The linearization lacks a derivative the inversion needs.
    #[error("the linearization at {speed} m/s has no {name}")]
    Missing {
        /// The speed (m/s).
        speed: f64,
        /// The derivative's name.
        name: &'static str,
    },
}

impl AprioriModel {
    /// Trims and linearizes the nominal model at `speed` (m/s).
    pub fn nominal(speed: f64) -> Result<Self, AprioriError> {
        let report = trim_report(&Params::default(), speed).map_err(|e| AprioriError::NoTrim {
            speed,
            reason: e.to_string(),
        })?;
        if let Some(reason) = report.limit_violation.clone() {
            return Err(AprioriError::NoTrim { speed, reason });
        }
        let find = |name: &'static str| {
            report
                .derivatives
                .iter()
                .find(|d| d.name == name)
                .map(|d| d.value)
                .ok_or(AprioriError::Missing { speed, name })
        };
        let derivatives = AttitudeDerivatives {
            l_b1: find("L_b1")?,
            m_a1: find("M_a1")?,
            a_a1: find("A_a1")?,
            b_b1: find("B_b1")?,
            a_lon: find("A_lon")?,
            b_lat: find("B_lat")?,
        };
        let t = &report.trim;
        Ok(Self {
            speed,
            trim: Trim {
                phi: t.phi,
                theta: t.theta,
                a1: t.flapping[0],
                b1: t.flapping[1],
            },
            derivatives,
        })
    }
}
