//! The tabulated lines (`mooring.evaluation = "table"`, the default) give the response of the
//! lines solved at every evaluation.
use spardyn_sim::DOF_NAMES;
use spardyn_sim::spec::{LineEvaluationSpec, StartSpec};

use crate::support::{histories, paper_a_with};

#[test]
fn tabulated_lines_give_the_solved_response() {
    // The paper's abrupt start: surge swings out to 14.6 m, so the windward line crosses the
    // clump's lift-off, where the table refines its cells and solves the last ones.
    let run = |evaluation| {
        histories(&paper_a_with(|spec| {
            spec.mooring.evaluation = evaluation;
            spec.simulation.start = StartSpec::Abrupt;
            spec.simulation.duration = 300.0;
            spec.simulation.output_window = [0.0, 300.0];
        }))
    };
    let (table, solve) = (
        run(LineEvaluationSpec::Table),
        run(LineEvaluationSpec::Solve),
    );
    for dof in 0..6 {
        let largest = |rows: &[[f64; 6]]| rows.iter().fold(0.0_f64, |m, r| m.max(r[dof].abs()));
        let difference = table
            .displacements()
            .iter()
            .zip(solve.displacements())
            .fold(0.0_f64, |m, (a, b)| m.max((a[dof] - b[dof]).abs()));
        let response = largest(solve.displacements());
        eprintln!(
            "{}: largest response {response:.3e}, table - solve {difference:.1e}",
            DOF_NAMES[dof]
        );
        // Measured 1.8e-8 of the largest surge (2.7e-7 m of 14.6 m), 5e-9 of heave: the
        // table's forces are within 1e-8 of the tension, and each run's Newton iterations stop
        // at 1e-4 of the step's increment. 1e-6 of the largest response (or 1e-9 m, 1e-11
        // rad for a DOF that stays at rest) leaves a margin of 50.
        let floor = if dof < 3 { 1e-9 } else { 1e-11 };
        assert!(
            difference <= 1e-6 * response + floor,
            "{}: {difference:e} against {response:e}",
            DOF_NAMES[dof]
        );
    }
}
