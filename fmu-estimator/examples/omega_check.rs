//! Development check: how rotor speed couples into the yaw channel.
use fmu_heli::linearize::linearize_full;
use fmu_heli::plant::{Plant, PlantConfig};
use fmu_heli::state::{OMEGA, R};
use fmu_heli::{Faults, Params, yaw_gyro::YawGyro};
fn main() {
    for v in [0.0, 10.0, 20.0] {
        let plant = Plant::new(
            Params::default(),
            YawGyro::default(),
            PlantConfig {
                trim_speed: v,
                ..PlantConfig::default()
            },
            Faults::default(),
        )
        .expect("trim");
        let (a, _b) = linearize_full(plant.helicopter(), plant.state(), &Faults::default());
        println!(
            "{v}: dr'/dr {:.4}  dr'/dOmega {:.5}  dOmega'/dr {:.4}  dOmega'/dOmega {:.4}",
            a[(R, R)],
            a[(R, OMEGA)],
            a[(OMEGA, R)],
            a[(OMEGA, OMEGA)]
        );
    }
}
