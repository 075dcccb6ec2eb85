//! The reduced reproduction CI runs (the full grid is `cargo xtask reproduce`): hover, ideal,
//! stack 150, DM and MDM, with the thesis mode, counted as the study counts, beside the
//! study's Tables 4.2-4.19. It holds the cells that reproduce (M_a1, A_a1, A_lon and X_theta
//! with both methods, X_a1 with the MDM, L_b1 and Z_col with the DM: at least half of the
//! study's count, the goal) and that the table carries the study's numbers; the cells
//! that do not (X_u with the MDM, X_a1 with the DM) are reported, not asserted.

use evaluation::estimation::Case;
use evaluation::reproduction::{Grid, csv, fly, markdown, study_hover};
use fmu_estimator::Method;

#[test]
fn stack_150_reproduces_the_study_s_hover_counts_where_it_counts_many() {
    let mut grid = Grid::full();
    grid.narrow(&[0.0], Some("ideal"), None, &[150])
        .expect("a part of the grid");
    let counts = fly(&grid).expect("the flights");
    // 18 derivatives with a reference at hover (M_col's is 0), two methods.
    assert_eq!(counts.len(), 36);
    for c in &counts {
        assert!(
            c.within_95 <= c.within_60 && c.within_60 <= c.scored,
            "{c:?}"
        );
        // Every step of the 10 s flight: the window starts full of trim samples.
        assert_eq!(c.scored, 500);
    }
    let reproduced = [
        ("M_a1", Method::ModifiedDelta),
        ("A_a1", Method::ModifiedDelta),
        ("A_lon", Method::ModifiedDelta),
        ("M_a1", Method::Delta),
        ("A_a1", Method::Delta),
        ("A_lon", Method::Delta),
        ("X_theta", Method::ModifiedDelta),
        ("X_a1", Method::ModifiedDelta),
        ("X_theta", Method::Delta),
        ("L_b1", Method::Delta),
        ("Z_col", Method::Delta),
    ];
    for (name, method) in reproduced {
        let ours = counts
            .iter()
            .find(|c| c.derivative == name && c.method == method)
            .expect("counted");
        let study = study_hover(name, Case::Ideal, method, 150).expect("study");
        assert!(
            2 * ours.within_95 >= study.within_95,
            "{name} {method:?}: {} against the study's {}",
            ours.within_95,
            study.within_95
        );
    }
    let table = csv(&counts);
    assert!(table.starts_with(
        "speed,derivative,case,method,stack,within_95,within_60,scored,reference,study_within_95,study_within_60\n"
    ));
    assert!(table.contains(",Z_col,ideal,DM,150,") && table.contains(",351,397\n"));
    let md = markdown(&counts);
    assert!(md.contains("### Z_col at 0 m/s, thesis Table 4.9"), "{md}");
    assert!(md.contains("/ 351(397)"), "{md}");
}

/// The noisy flight with the flapping noise-free (`--flapping-noise-free`) differs from the
/// noisy flight only in a1, b1 and their rates: the other inputs and channels carry the same
/// noise, bit for bit (the same turbulence and noise draws), the flapping signals none.
#[test]
fn the_flapping_noise_free_hypothesis_changes_only_the_flapping_signals() {
    use evaluation::estimation::{FlightPlan, simulate_planned};
    let plan = FlightPlan::EVALUATION;
    let clean = FlightPlan {
        noisy_flapping: false,
        ..plan
    };
    let noisy = simulate_planned(0, Case::Noisy, 3, plan).expect("noisy flight");
    let quiet = simulate_planned(0, Case::Noisy, 3, clean).expect("flapping noise-free");
    let mut moved = 0;
    for ((xa, ya), (xb, yb)) in noisy.samples.iter().zip(&quiet.samples) {
        for i in (0..xa.len()).filter(|&i| i != 8 && i != 9) {
            assert_eq!(xa[i].to_bits(), xb[i].to_bits(), "input {i}");
        }
        for c in 0..6 {
            assert_eq!(ya[c].to_bits(), yb[c].to_bits(), "channel {c}");
        }
        moved += usize::from(xa[8] != xb[8] && ya[6] != yb[6]);
    }
    assert!(moved > noisy.samples.len() / 2, "{moved} steps");
}

/// With each noise draw held for five steps (`--noise-hold 5`) the noisy flight is the
/// plain noisy flight at every fifth step, where a draw is taken, and differs in between,
/// where the held draw stands in for the fresh one.
#[test]
fn a_held_noise_draw_is_the_fresh_one_at_every_fifth_step_only() {
    use evaluation::estimation::{FlightPlan, simulate_planned};
    let plan = FlightPlan::EVALUATION;
    let held = FlightPlan {
        noise_hold: 5,
        ..plan
    };
    let fresh = simulate_planned(0, Case::Noisy, 0, plan).expect("noisy flight");
    let slow = simulate_planned(0, Case::Noisy, 0, held).expect("noise held");
    for (k, ((xa, ya), (xb, yb))) in fresh.samples.iter().zip(&slow.samples).enumerate() {
        let same = xa.iter().zip(xb).all(|(a, b)| a.to_bits() == b.to_bits())
            && ya.iter().zip(yb).all(|(a, b)| a.to_bits() == b.to_bits());
        assert_eq!(same, k % 5 == 0, "step {k}");
    }
}
