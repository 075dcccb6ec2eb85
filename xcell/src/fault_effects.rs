//! The stability and control derivatives in effect under faults: the trim point's own
//! linearization with each fault's exact effect on the model's equations, so that an
//! estimate after a fault is compared with what the aircraft now is.
//!
//! - Control-effectiveness faults multiply the control perturbation about trim
//!   (`Helicopter::actuator_chain`), so they scale that control's column of B:
//!   `eff_lat` 0.5 halves B_lat.
//! - The hub-stiffness fault multiplies K_β in the hub spring (K_β + T h_mr) of the flapping
//!   moments (thesis 2.43-2.44), so L_b1 and M_a1 change by ΔK_β / I_xx and ΔK_β / I_yy.
//! - The engine-power fault scales P_eng^max in the throttle's power (idle + δ_thr
//!   (P_max f − idle)), so N_thr scales by (P_max f − idle) / (P_max f_trim − idle).
//!
//! Nothing else in the reduced model depends on a fault.

use crate::linearize::{DERIVATIVES, Derivative};
use crate::params::Params;
use crate::state::Faults;

/// The fault inputs a derivative in effect depends on, by derivative name.
pub fn fault_inputs(name: &str) -> &'static [&'static str] {
    match name {
        "A_lon" => &["eff_lon"],
        "B_lat" => &["eff_lat"],
        "Z_col" | "L_col" | "M_col" | "N_col" => &["eff_col"],
        "N_ped" | "N_r_gyro" => &["eff_ped"],
        "N_thr" => &["fault_engine_power"],
        "L_b1" | "M_a1" => &["fault_hub_stiffness"],
        _ => &[],
    }
}

/// The control column of a control derivative (0 lon, 1 lat, 2 col, 3 ped, 4 throttle).
fn control_column(name: &str) -> Option<usize> {
    DERIVATIVES
        .iter()
        .find(|d| d.name == name)
        .and_then(|d| d.state.is_none().then_some(d.input))
}

/// The derivatives in effect under `now`, from the `reference` ones of a trim flown with
/// `trimmed` (same order and names as [`crate::linearize::ReducedModel::derivatives`]).
pub fn in_effect(
    reference: &[Derivative],
    params: &Params,
    trimmed: &Faults,
    now: &Faults,
    gyro_kp: f64,
) -> Vec<Derivative> {
    let ratio = |now: f64, then: f64| if then == 0.0 { 0.0 } else { now / then };
    let throttle_power = |f: f64| params.P_eng_max * f - params.P_eng_idle;
    let scale = [
        ratio(now.eff_lon, trimmed.eff_lon),
        ratio(now.eff_lat, trimmed.eff_lat),
        ratio(now.eff_col, trimmed.eff_col),
        ratio(now.eff_ped, trimmed.eff_ped),
        ratio(
            throttle_power(now.engine_power),
            throttle_power(trimmed.engine_power),
        ),
    ];
    let spring_change = params.K_beta * (now.hub_stiffness - trimmed.hub_stiffness);
    let mut out: Vec<Derivative> = reference
        .iter()
        .map(|d| {
            let value = match (d.name.as_str(), control_column(&d.name)) {
                (_, Some(column)) => d.value * scale[column],
                ("L_b1", None) => d.value + spring_change / params.Ixx,
                ("M_a1", None) => d.value + spring_change / params.Iyy,
                _ => d.value,
            };
            Derivative {
                name: d.name.clone(),
                value,
                unit: d.unit.clone(),
            }
        })
        .collect();
    let find = |out: &[Derivative], n: &str| out.iter().find(|d| d.name == n).map(|d| d.value);
    if let (Some(n_r), Some(n_ped)) = (find(&out, "N_r"), find(&out, "N_ped"))
        && let Some(gyro) = out.iter_mut().find(|d| d.name == "N_r_gyro")
    {
        gyro.value = n_r - n_ped * gyro_kp;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Helicopter;
    use crate::linearize::linearize_reduced;
    use crate::trim::trim;
    use crate::yaw_gyro::YawGyro;

    /// The exact effects against a relinearization with the faults in the equations: equal
    /// to the central differences' truncation (1e-6 relative), at every condition.
    #[test]
    fn fault_effects_agree_with_relinearizing_the_faulted_model() {
        let params = Params::default();
        let healthy = Faults::default();
        let faulted = Faults {
            eff_lon: 0.6,
            eff_lat: 0.5,
            eff_col: 0.8,
            eff_ped: 0.7,
            hub_stiffness: 0.8,
            engine_power: 0.9,
        };
        for speed in [0.0, 10.0, 20.0] {
            let t = trim(&params, speed, &healthy).expect("trim");
            let heli = Helicopter {
                params: params.clone(),
                gyro: YawGyro::default(),
                trim: t.actuators,
            };
            let kp = heli.gyro.kp;
            let reference = linearize_reduced(&heli, &t, &healthy).derivatives(kp);
            let relinearized = linearize_reduced(&heli, &t, &faulted).derivatives(kp);
            let exact = in_effect(&reference, &params, &healthy, &faulted, kp);
            for (e, r) in exact.iter().zip(&relinearized) {
                let scale = r.value.abs().max(1e-3);
                assert!(
                    (e.value - r.value).abs() <= 1e-6 * scale,
                    "{speed} m/s {}: exact {} relinearized {}",
                    e.name,
                    e.value,
                    r.value
                );
            }
            let b_lat = |v: &[Derivative]| v.iter().find(|d| d.name == "B_lat").map(|d| d.value);
            assert_eq!(b_lat(&exact), b_lat(&reference).map(|v| 0.5 * v));
            assert_eq!(
                in_effect(&reference, &params, &healthy, &healthy, kp),
                reference
            );
        }
    }
}
