//! Vehicle data of the MIT instrumented X-Cell .60 (thesis Table 2.2, after Gavrilets,
//! Mettler and Feron 2003) and the few constants the thesis leaves implicit.
//!
//! One list below declares each parameter's name, Table 2.2 value, unit, bounds and
//! description: the struct, its default, the FMU variable table and the accessors all
//! come from it, so they cannot disagree.

use serde::{Deserialize, Serialize};

/// Name, start value, unit, bounds and description of one vehicle parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamMeta {
    /// Field and FMU variable name.
    pub name: &'static str,
    /// Start value (Table 2.2).
    pub start: f64,
    /// Unit (as declared in the model description's UnitDefinitions).
    pub unit: &'static str,
    /// Lower bound accepted by the FMU.
    pub min: f64,
    /// Upper bound accepted by the FMU.
    pub max: f64,
    /// Description.
    pub description: &'static str,
}

macro_rules! vehicle_params {
    ($( #[doc = $doc:literal] $field:ident : $default:expr, $unit:literal, [$min:expr, $max:expr]; )*) => {
        /// Physical parameters of the helicopter and its environment (SI units).
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[allow(non_snake_case)] // the thesis's symbols
        pub struct Params {
            $( #[doc = $doc] pub $field: f64, )*
        }

        impl Default for Params {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        /// Metadata of every field of [`Params`], in declaration order.
        pub const PARAM_META: &[ParamMeta] = &[
            $( ParamMeta { name: stringify!($field), start: $default, unit: $unit, min: $min, max: $max, description: $doc.trim_ascii() }, )*
        ];

        impl Params {
            /// The value of the parameter at position `i` of [`PARAM_META`].
            pub fn get(&self, i: usize) -> Option<f64> {
                [$( self.$field ),*].get(i).copied()
            }

            /// The parameter at position `i` of [`PARAM_META`], for writing.
            pub fn get_mut(&mut self, i: usize) -> Option<&mut f64> {
                [$( &mut self.$field ),*].into_iter().nth(i)
            }
        }
    };
}

vehicle_params! {
    /// Longitudinal cyclic to flap gain at nominal rotor speed, A_δlon^nom (rad/rad).
    A_lon_nom: 4.2, "1", [0.0, 20.0];
    /// Main rotor blade lift curve slope a_mr (1/rad).
    a_mr: 5.5, "1/rad", [0.1, 10.0];
    /// Tail rotor blade lift curve slope a_tr (1/rad).
    a_tr: 5.0, "1/rad", [0.1, 10.0];
    /// Lateral cyclic to flap gain at nominal rotor speed, B_δlat^nom (rad/rad).
    B_lat_nom: 4.2, "1", [0.0, 20.0];
    /// Vertical fin lift curve slope C_Lα^vf (1/rad).
    CLa_vf: 2.0, "1/rad", [0.0, 10.0];
    /// Horizontal stabilizer lift curve slope C_Lα^ht (1/rad).
    CLa_ht: 3.0, "1/rad", [0.0, 10.0];
    /// Main rotor blade zero-lift drag coefficient C_D0^mr (1).
    CD0_mr: 0.024, "1", [0.0, 0.5];
    /// Main rotor maximum thrust coefficient C_Tmax^mr (1).
    CTmax_mr: 0.0055, "1", [0.0001, 0.1];
    /// Main rotor chord c_mr (m).
    c_mr: 0.058, "m", [0.001, 1.0];
    /// Tail rotor blade zero-lift drag coefficient C_D0^tr (1).
    CD0_tr: 0.024, "1", [0.0, 0.5];
    /// Tail rotor maximum thrust coefficient C_Tmax^tr (1).
    CTmax_tr: 0.05, "1", [0.0001, 0.5];
    /// Tail rotor chord c_tr (m).
    c_tr: 0.029, "m", [0.001, 1.0];
    /// Tail rotor pitch trim offset δ_r^trim (rad): the trim solver's first guess.
    delta_r_trim: 0.1, "rad", [-0.5, 0.5];
    /// Fraction of the vertical fin exposed to the tail rotor induced velocity ε_vf^tr (1).
    eps_vf_tr: 0.2, "1", [0.0, 1.0];
    /// Rolling resonance frequency of the avionics suspension f_p^s (Hz).
    f_p_s: 12.5, "Hz", [0.1, 1000.0];
    /// Pitching resonance frequency of the avionics suspension f_q^s (Hz).
    f_q_s: 9.0, "Hz", [0.1, 1000.0];
    /// Yawing resonance frequency of the avionics suspension f_r^s (Hz).
    f_r_s: 9.6, "Hz", [0.1, 1000.0];
    /// Stabilizer bar Lock number γ_fb (1).
    gamma_fb: 0.8, "1", [0.01, 10.0];
    /// Main rotor hub height above the c.g. h_mr (m).
    h_mr: 0.235, "m", [-1.0, 2.0];
    /// Tail rotor hub height above the c.g. h_tr (m).
    h_tr: 0.08, "m", [0.001, 2.0];
    /// Main rotor blade flapping inertia I_β,mr (kg m²).
    I_beta_mr: 0.038, "kg.m2", [0.0001, 10.0];
    /// Rolling moment of inertia I_xx (kg m²).
    Ixx: 0.18, "kg.m2", [0.001, 100.0];
    /// Pitching moment of inertia I_yy (kg m²).
    Iyy: 0.34, "kg.m2", [0.001, 100.0];
    /// Yawing moment of inertia I_zz (kg m²).
    Izz: 0.28, "kg.m2", [0.001, 100.0];
    /// Hub torsional stiffness K_β (N m/rad).
    K_beta: 54.0, "N.m/rad", [0.0, 1000.0];
    /// Integral governor gain K_i (1/rad).
    K_i: 0.02, "1/rad", [0.0, 10.0];
    /// Proportional governor gain K_p (s/rad).
    K_p: 0.01, "s/rad", [0.0, 10.0];
    /// Scaling of the flap response to speed variation K_μ (1).
    K_mu: 0.2, "1", [0.0, 10.0];
    /// Stabilizer location behind the c.g. l_ht (m).
    l_ht: 0.71, "m", [0.0, 5.0];
    /// Tail rotor hub location behind the c.g. l_tr (m).
    l_tr: 0.91, "m", [0.01, 5.0];
    /// Helicopter mass m (kg).
    m: 8.2, "kg", [0.1, 200.0];
    /// Gear ratio of the engine shaft to the main rotor n_es (1).
    n_es: 9.0, "1", [0.1, 100.0];
    /// Gear ratio of the tail rotor to the main rotor n_tr (1).
    n_tr: 4.66, "1", [0.1, 100.0];
    /// Nominal main rotor speed Ω_nom (rad/s), also the governor's set point.
    Omega_nom: 167.0, "rad/s", [10.0, 1000.0];
    /// Engine idle power P_eng^idle (W).
    P_eng_idle: 0.0, "W", [0.0, 100000.0];
    /// Engine maximum power P_eng^max (W).
    P_eng_max: 2000.0, "W", [1.0, 100000.0];
    /// Main rotor radius R_mr (m).
    R_mr: 0.775, "m", [0.05, 10.0];
    /// Tail rotor radius R_tr (m).
    R_tr: 0.13, "m", [0.01, 5.0];
    /// Frontal fuselage drag area S_x^fus (m²).
    S_x_fus: 0.1, "m2", [0.0, 10.0];
    /// Side fuselage drag area S_y^fus (m²).
    S_y_fus: 0.22, "m2", [0.0, 10.0];
    /// Vertical fuselage drag area S_z^fus (m²).
    S_z_fus: 0.15, "m2", [0.0, 10.0];
    /// Horizontal stabilizer area S_ht (m²).
    S_ht: 0.01, "m2", [0.0, 5.0];
    /// Effective vertical fin area S_vf (m²).
    S_vf: 0.012, "m2", [0.0, 5.0];
    /// Damping ratio of the avionics suspension ξ^s (1).
    xi_s: 0.05, "1", [0.001, 2.0];
    /// Air density ρ (kg/m³), sea-level standard atmosphere.
    rho: 1.225, "kg/m3", [0.1, 2.0];
    /// Gravitational acceleration g (m/s²).
    g: 9.81, "m/s2", [0.1, 30.0];
    /// Gavrilets et al. (2003).
    eta_w: 0.9, "1", [0.1, 2.0];
    /// Rotating inertia as a multiple of I_β,mr (eq. 2.51: 2.5).
    I_rot_factor: 2.5, "1", [0.1, 100.0];
}

#[allow(non_snake_case)]
impl Params {
    /// Main rotor solidity σ_mr = 2 c / (π R) (eq. 2.27).
    pub fn sigma_mr(&self) -> f64 {
        2.0 * self.c_mr / (std::f64::consts::PI * self.R_mr)
    }

    /// Tail rotor solidity σ_tr = 2 c / (π R).
    pub fn sigma_tr(&self) -> f64 {
        2.0 * self.c_tr / (std::f64::consts::PI * self.R_tr)
    }

    /// Effective rotor and stabilizer-bar time constant τ_e = 16 / (γ_fb Ω) (s), eq. 2.35.
    pub fn tau_e(&self, omega: f64) -> f64 {
        16.0 / (self.gamma_fb * omega)
    }

    /// Total rotating inertia referred to the main rotor, I_rot (kg m²), eq. 2.51.
    pub fn I_rot(&self) -> f64 {
        self.I_rot_factor * self.I_beta_mr
    }

    /// Fin blockage factor of the tail rotor thrust f_t = 1 - 3 S_vf / (4 π R_tr²), eq. 2.72.
    pub fn fin_blockage(&self) -> f64 {
        1.0 - 3.0 * self.S_vf / (4.0 * std::f64::consts::PI * self.R_tr * self.R_tr)
    }

    /// Problems that make the parameter set physically meaningless, as messages.
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        let positive = [
            ("a_mr", self.a_mr),
            ("a_tr", self.a_tr),
            ("CTmax_mr", self.CTmax_mr),
            ("CTmax_tr", self.CTmax_tr),
            ("c_mr", self.c_mr),
            ("c_tr", self.c_tr),
            ("gamma_fb", self.gamma_fb),
            ("I_beta_mr", self.I_beta_mr),
            ("Ixx", self.Ixx),
            ("Iyy", self.Iyy),
            ("Izz", self.Izz),
            ("m", self.m),
            ("n_tr", self.n_tr),
            ("Omega_nom", self.Omega_nom),
            ("P_eng_max", self.P_eng_max),
            ("R_mr", self.R_mr),
            ("R_tr", self.R_tr),
            ("rho", self.rho),
            ("g", self.g),
            ("eta_w", self.eta_w),
            ("I_rot_factor", self.I_rot_factor),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                out.push(format!("{name} = {v} must be positive"));
            }
        }
        if self.P_eng_idle >= self.P_eng_max {
            out.push(format!(
                "P_eng_idle = {} must be below P_eng_max = {}",
                self.P_eng_idle, self.P_eng_max
            ));
        }
        if self.fin_blockage() <= 0.0 {
            out.push("S_vf blocks the whole tail rotor disc (fin blockage factor <= 0)".into());
        }
        if self.h_tr <= 0.0 {
            out.push(format!(
                "h_tr = {} must be positive (wake geometry of eq. 2.65)",
                self.h_tr
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn effective_rotor_time_constant_is_8_35_per_second_at_nominal_speed() {
        let p = Params::default();
        let inv_tau = 1.0 / p.tau_e(p.Omega_nom);
        assert!((inv_tau - 8.35).abs() < 0.005, "1/tau_e = {inv_tau}");
    }

    #[test]
    fn accessors_follow_the_metadata_order() {
        let mut p = Params::default();
        for (i, meta) in PARAM_META.iter().enumerate() {
            assert_eq!(p.get(i), Some(meta.start), "{}", meta.name);
            *p.get_mut(i).expect("in range") = 1000.0 + i as f64;
        }
        let json = serde_json::to_value(&p).expect("serialize");
        for (i, meta) in PARAM_META.iter().enumerate() {
            assert_eq!(json[meta.name], 1000.0 + i as f64, "{}", meta.name);
            assert!(
                meta.min <= meta.start && meta.start <= meta.max,
                "{}",
                meta.name
            );
        }
        assert_eq!(p.get(PARAM_META.len()), None);
    }

    #[test]
    fn table_2_2_fuselage_areas_keep_the_thesis_ratios() {
        let p = Params::default();
        assert!((p.S_y_fus / p.S_x_fus - 2.2).abs() < 1e-12);
        assert!((p.S_z_fus / p.S_x_fus - 1.5).abs() < 1e-12);
        assert!(p.problems().is_empty());
    }
}
