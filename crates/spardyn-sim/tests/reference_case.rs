//! The reference case built in code (`spardyn_sim::reference::paper_a`, used by the Rust tests
//! and benches) against the shipped case file: `tests/data/paper-A.native.json` is what
//! `python/spardyn/cases/paper-A.toml` resolves to (`Case.native()`, every default filled in;
//! `tests/test_cases.py` checks the file against the TOML), so the two copies cannot drift.
use spardyn_sim::reference::paper_a;
use spardyn_sim::spec::CaseSpec;

const NATIVE: &str = include_str!("../../../tests/data/paper-A.native.json");

#[test]
fn the_reference_case_is_the_shipped_paper_a() {
    let mut shipped: CaseSpec = serde_json::from_str(NATIVE).expect("the case file's spec");
    let mut reference = paper_a();
    // The description is prose of the file; the file writes the default extra stiffness and
    // damping out as zero matrices, which the reference leaves absent (the same zero: the model
    // reads an absent matrix as zeros). Everything else must agree value for value.
    reference.description.clone_from(&shipped.description);
    let zeros = Some(vec![vec![0.0; 6]; 6]);
    for matrix in [
        &mut shipped.spar.additional_stiffness,
        &mut shipped.spar.additional_damping,
    ] {
        assert_eq!(*matrix, zeros);
        *matrix = None;
    }
    assert_eq!(format!("{reference:#?}"), format!("{shipped:#?}"));
}

#[test]
fn the_mooring_crates_table_1_is_the_reference_cases_mooring() {
    // `spardyn_mooring::paper` (Table 1, for the mooring crate's own tests and benches) against
    // the reference case: the same water depth, angle, modulus, H0 and segments.
    use spardyn_mooring::paper;
    let spec = paper_a();
    assert_eq!(paper::WATER_DEPTH, spec.site.water_depth);
    assert_eq!(
        Some(paper::FAIRLEAD_ANGLE_DEGREES),
        spec.mooring.fairlead_angle
    );
    assert_eq!(paper::YOUNGS_MODULUS, spec.mooring.youngs_modulus);
    assert_eq!(
        Some(paper::CASE_A_HORIZONTAL_FORCE),
        spec.mooring.initial_horizontal_force
    );
    let segments = paper::segments(paper::YOUNGS_MODULUS);
    let case_segments = spec
        .mooring
        .segments
        .as_ref()
        .expect("paper-A gives [mooring] segments");
    assert_eq!(segments.len(), case_segments.len());
    for (table_1, case) in segments.iter().zip(case_segments) {
        assert_eq!(table_1.name, case.name);
        assert_eq!(
            table_1.weight_per_length, case.weight_per_length,
            "{}",
            case.name
        );
        assert_eq!(table_1.diameter, case.diameter, "{}", case.name);
        assert_eq!(
            Some(table_1.axial_stiffness),
            case.axial_stiffness,
            "{}",
            case.name
        );
        match case.length {
            Some(length) => assert_eq!(table_1.length, length, "{}", case.name),
            None => assert!(
                table_1.length.is_nan(),
                "{}: derived from the initial state",
                case.name
            ),
        }
    }
}

#[test]
fn table_1_fairlead_height_and_the_case_geometry_differ_by_the_documented_6_cm() {
    // `spardyn_mooring::paper::FAIRLEAD_HEIGHT` is Table 1's 808.8 m; the case derives the
    // fairleads' height from Table 2's geometry, h - (draft - z_G - 0.2 m) = 914.4 - (198.14 -
    // 92.4 - 0.2) = 808.86 m (docs/validation.md, "Fairlead height").
    let spec = paper_a();
    let geometry = spec.site.water_depth
        - (spec.spar.draft
            - spec.spar.cg_above_keel
            - spec.mooring.fairlead_above_cg.expect("paper-A gives it"));
    assert!((geometry - 808.86).abs() < 1e-9, "{geometry}");
    let table_1 = spardyn_mooring::paper::FAIRLEAD_HEIGHT;
    assert!((geometry - table_1 - 0.06).abs() < 1e-9, "{table_1}");
}
