//! Reference cases shared by the tests and the benchmarks: the paper's case A, built in code
//! with the values of `python/spardyn/cases/paper-A.toml`. The TOML is the source of truth for
//! users and the Python tests run it; the core never reads files, so this is a copy, and
//! `tests/reference_case.rs` fails when it differs from what the TOML resolves to
//! (`tests/data/paper-A.native.json`, itself checked against the TOML by `tests/test_cases.py`).
use crate::spec::{
    AdditionalPoint, AngleReference, CaseSpec, CurrentSpec, DampingForm, DampingSpec,
    DiscretizationSpec, HeaveAddedMassSpec, HydrodynamicsSpec, Imbalance, InertiaSpec,
    InitialPosition, IterationSpec, LineEvaluationSpec, MooringModel, MooringSpec, SectionSpec,
    SegmentSpec, SimulationSpec, SiteSpec, SparSpec, StartSpec, StiffnessSpec, StretchSpec,
    StretchingSpec, WaveKind, WavesSpec,
};

fn segment(
    name: &str,
    length: Option<f64>,
    weight_per_length: f64,
    diameter: f64,
    area: f64,
) -> SegmentSpec {
    SegmentSpec {
        name: name.to_owned(),
        length,
        weight_per_length,
        diameter,
        effective_area: Some(area),
        axial_stiffness: Some(2.0e11 * area),
        maximum_tension: None,
    }
}

/// `[waves]` with every key at its default (still water of the regular kind): the base for
/// the waves of a test case, e.g. `WavesSpec { kind: WaveKind::Jonswap, significant_height:
/// 7.0, peak_period: 12.5, ..waves_defaults() }`.
#[must_use]
pub fn waves_defaults() -> WavesSpec {
    WavesSpec {
        kind: WaveKind::Regular,
        height: 0.0,
        period: 0.0,
        heading: 0.0,
        significant_height: 0.0,
        peak_period: 0.0,
        gamma: 3.3,
        seed: 0,
        component_count: 200,
        discretization: DiscretizationSpec::EqualFrequency,
        frequency_min: None,
        frequency_max: None,
        spreading_exponent: None,
        direction_count: 1,
        frequencies: Vec::new(),
        densities: Vec::new(),
    }
}

/// Agarwal & Jain (2003) case A: H0 = 2500 kN, coupled, 5 % damping, Cm = 2.0, Cd = 1.0.
#[must_use]
pub fn paper_a() -> CaseSpec {
    CaseSpec {
        name: "paper-A".into(),
        description: String::new(),
        extends: None,
        site: SiteSpec {
            water_depth: 914.4,
            water_density: 1025.0,
            gravity: 9.81,
        },
        spar: SparSpec {
            weight: 2.6e9,
            draft: 198.14,
            cg_above_keel: 92.4,
            inertia: InertiaSpec::Named("solid_cylinder".into()),
            imbalance: Imbalance::Sink,
            sections: vec![SectionSpec {
                length: 216.4,
                diameter: None,
                bottom_diameter: 40.52,
                top_diameter: 40.52,
                drag_coefficient: 1.0,
                inertia_coefficient: 2.0,
            }],
            additional_stiffness: None,
            additional_damping: None,
            additional_about: AdditionalPoint::Cg,
            masses: Vec::new(),
        },
        mooring: MooringSpec {
            initial_horizontal_force: Some(2.5e6),
            fairlead_angle: Some(30.0),
            fairlead_angle_from: Some(AngleReference::Horizontal),
            headings: Some(vec![0.0, 90.0, 180.0, 270.0]),
            fairlead_radius: Some(20.26),
            fairlead_above_cg: Some(0.2),
            fairlead_depth: None,
            anchor_radius: None,
            youngs_modulus: 2.0e11,
            maximum_strain: 0.02,
            model: MooringModel::Exact,
            stretch: StretchSpec::Exact,
            evaluation: LineEvaluationSpec::Table,
            table_spacing: 0.5,
            table_tolerance: 1e-6,
            segments: Some(vec![
                segment("mooring_line", None, 293.2, 0.0889, 0.0032),
                segment("clump", Some(40.0), 25000.0, 1.055, 0.8742),
                segment("anchor_line", Some(800.0), 293.2, 0.0889, 0.0032),
            ]),
            points: None,
            lines: Vec::new(),
        },
        hydrodynamics: HydrodynamicsSpec {
            drag_coefficient: 1.0,
            inertia_coefficient: 2.0,
            stretching: StretchingSpec::Wheeler,
            heave_added_mass: HeaveAddedMassSpec::KeelDisk,
            strip_count: 22,
            axial_added_mass_coefficient: None,
            axial_drag_coefficient: 0.0,
        },
        waves: WavesSpec {
            kind: WaveKind::Regular,
            height: 7.0,
            period: 12.5,
            heading: 0.0,
            ..waves_defaults()
        },
        current: CurrentSpec::default(),
        damping: DampingSpec {
            ratio: 0.05,
            form: DampingForm::Modal,
            rayleigh_periods: None,
        },
        stiffness: StiffnessSpec { coupled: true },
        simulation: SimulationSpec {
            time_step: 0.05,
            duration: 3600.0,
            start: StartSpec::Ramp,
            ramp_duration: 400.0,
            tolerance: 1e-4,
            maximum_iterations: 30,
            iteration: IterationSpec::Newton,
            tangent_interval: 20,
            initial_position: InitialPosition::Equilibrium,
            initial_displacement: [0.0; 6],
            initial_velocity: [0.0; 6],
            output_window: [2400.0, 3600.0],
            record_interval: 1,
        },
    }
}

/// Case A in a three-hour JONSWAP sea (`python/spardyn/cases/paper-jonswap.toml`): Hs = 7 m,
/// Tp = 12.5 s (the paper's regular wave as a sea state), gamma = 3.3, 200 components, seed 1,
/// dt = 0.1 s over 10,800 s after the 400 s ramp.
#[must_use]
pub fn paper_jonswap() -> CaseSpec {
    let mut spec = paper_a();
    spec.name = "paper-jonswap".into();
    spec.waves = WavesSpec {
        kind: WaveKind::Jonswap,
        significant_height: 7.0,
        peak_period: 12.5,
        seed: 1,
        ..waves_defaults()
    };
    spec.simulation.time_step = 0.1;
    spec.simulation.duration = 11_200.0;
    spec.simulation.output_window = [400.0, 11_200.0];
    spec
}
