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
