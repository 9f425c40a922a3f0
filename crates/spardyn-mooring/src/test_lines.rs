//! Lines shared by the unit tests.

use crate::line::{Line, StretchModel};
use crate::paper;
use crate::segment::Segment;

pub(crate) fn segment(name: &str, length: f64, w: f64, EA: f64) -> Segment {
    Segment {
        name: name.to_owned(),
        length,
        weight_per_length: w,
        axial_stiffness: EA,
        diameter: 0.1,
        maximum_tension: None,
    }
}

pub(crate) fn uniform(length: f64, w: f64, EA: f64) -> Line {
    Line::new(vec![segment("chain", length, w, EA)], StretchModel::Exact).expect("valid line")
}

/// The paper's line for case A (H0 = 2500 kN), its initial span and fairlead height.
pub(crate) fn paper_a(stretch: StretchModel) -> (Line, f64, f64) {
    let initial = paper::initial(paper::CASE_A_HORIZONTAL_FORCE, stretch).expect("paper case A");
    (initial.line, initial.span, initial.height)
}
