use super::*;
use crate::reference::paper_a;

fn fields(spec: &CaseSpec) -> Vec<&'static str> {
    warnings(spec).iter().map(|w| w.field).collect()
}

#[test]
fn the_papers_case_has_none() {
    assert!(
        warnings(&paper_a()).is_empty(),
        "{:?}",
        warnings(&paper_a())
    );
}

#[test]
fn breaking_height_limits() {
    // Deep water: H_b = 0.142 g T^2 / (2 pi) (tanh -> 1), 34.64 m at 12.5 s.
    let deep = breaking_height(12.5, 1.0e5, 9.81).unwrap();
    let closed = 0.142 * 9.81 * 12.5 * 12.5 / TAU;
    assert!((deep - closed).abs() <= 1e-12 * closed, "{deep} {closed}");
    // Shallow water: L tanh(kh) -> k h L = 2 pi h, so H_b -> 0.142 2 pi h = 0.892 h.
    let shallow = breaking_height(500.0, 1.0, 9.81).unwrap();
    assert!((shallow / (0.142 * TAU) - 1.0).abs() < 1e-3, "{shallow}");
    assert_eq!(breaking_height(-1.0, 100.0, 9.81), None);
}

#[test]
fn a_wave_above_the_breaking_height_is_named() {
    let mut spec = paper_a();
    let limit =
        breaking_height(spec.waves.period, spec.site.water_depth, spec.site.gravity).unwrap();
    spec.waves.height = limit * 0.999;
    assert!(fields(&spec).is_empty());
    spec.waves.height = limit * 1.001;
    assert_eq!(fields(&spec), ["waves.height"]);
    assert!(
        warnings(&spec)[0]
            .reason
            .contains("above the breaking height 34.6")
    );
}

#[test]
fn steepness_limit_of_dnv() {
    assert_eq!(steepness_limit(5.0), 1.0 / 15.0);
    assert_eq!(steepness_limit(20.0), 1.0 / 25.0);
    // Halfway, 11.5 s: the mean of the two.
    assert!((steepness_limit(11.5) - (1.0 / 15.0 + 1.0 / 25.0) / 2.0).abs() < 1e-15);
}

#[test]
fn a_sea_steeper_than_dnv_allows_is_named() {
    let mut spec = paper_a();
    spec.waves.kind = WaveKind::Jonswap;
    spec.waves.peak_period = 10.0;
    // S_p = 2 pi Hs / (g Tp^2) at the limit 1/15 - (2/7)(1/15 - 1/25) = 0.05905.
    let at_limit = steepness_limit(10.0) * 9.81 * 100.0 / TAU;
    assert!((at_limit - 9.22).abs() < 0.01, "{at_limit}");
    spec.waves.significant_height = 0.999 * at_limit;
    assert!(!fields(&spec).contains(&"waves.significant_height"));
    spec.waves.significant_height = 1.001 * at_limit;
    assert!(fields(&spec).contains(&"waves.significant_height"));
}

#[test]
fn period_lengthening_closed_form_and_limit() {
    // dt = T / 10: (pi / 10) / atan(pi / 10) - 1 = 0.032 07...
    let tenth = period_lengthening(10.0, 1.0);
    assert!((tenth - 0.032_075).abs() < 1e-6, "{tenth}");
    // Small steps: (omega dt)^2 / 12.
    let small = period_lengthening(1.0, 1e-3);
    let series = (TAU * 1e-3).powi(2) / 12.0;
    assert!((small / series - 1.0).abs() < 1e-5, "{small} {series}");
}

#[test]
fn a_coarse_time_step_is_named() {
    let mut spec = paper_a();
    spec.simulation.time_step = spec.waves.period / 20.0;
    assert!(fields(&spec).is_empty());
    spec.simulation.time_step = spec.waves.period / 10.0;
    assert_eq!(fields(&spec), ["simulation.time_step"]);
    assert!(warnings(&spec)[0].reason.contains("by 3.21 %"));
    // Still water has no wave period to resolve.
    spec.waves.height = 0.0;
    assert!(fields(&spec).is_empty());
    spec.waves.height = 7.0;
    // A parametric sea's peak period.
    spec.waves.kind = WaveKind::Jonswap;
    spec.waves.significant_height = 3.0;
    spec.waves.peak_period = 8.0;
    spec.simulation.time_step = 8.0 / 20.0;
    assert!(fields(&spec).is_empty());
    spec.simulation.time_step = 8.0 / 10.0;
    assert_eq!(fields(&spec), ["simulation.time_step"]);
    assert_eq!(warnings(&spec)[0].involves, ["waves.peak_period"]);
    // A table's peak period is at its largest density (1/8 Hz here).
    spec.waves.kind = WaveKind::Table;
    spec.waves.frequencies = vec![0.05, 0.125, 0.3];
    spec.waves.densities = vec![0.0, 1.0, 0.0];
    assert_eq!(fields(&spec), ["simulation.time_step"]);
    assert_eq!(
        warnings(&spec)[0].involves,
        ["waves.frequencies", "waves.densities"]
    );
    spec.simulation.time_step = 8.0 / 20.0;
    assert!(fields(&spec).is_empty());
}

#[test]
fn a_tabulated_sea_is_judged_by_its_hs_and_tp() {
    // Hs = 4 sqrt(m0), m0 the table's trapezoidal integral: a triangle of height S over
    // [0.05, 0.12] Hz has m0 = 0.035 S; Tp = 10 s, where DNV allows 2 pi Hs / (g Tp^2)
    // = 1/15 - (2/7)(1/15 - 1/25), so Hs = 9.22 m, m0 = 5.31 m2, S = 151.8 m2/Hz.
    let mut spec = paper_a();
    spec.waves.kind = WaveKind::Table;
    spec.waves.frequencies = vec![0.05, 0.1, 0.12];
    let hs_limit = steepness_limit(10.0) * 9.81 * 100.0 / TAU;
    let density_limit = (hs_limit / 4.0).powi(2) / 0.035;
    spec.waves.densities = vec![0.0, 0.999 * density_limit, 0.0];
    assert!(fields(&spec).is_empty(), "{:?}", warnings(&spec));
    spec.waves.densities = vec![0.0, 1.001 * density_limit, 0.0];
    assert_eq!(fields(&spec), ["waves.densities"]);
    assert_eq!(
        warnings(&spec)[0].involves,
        ["waves.frequencies", "waves.densities", "site.gravity"]
    );
}

#[test]
fn a_window_inside_the_ramp_is_named() {
    let mut spec = paper_a();
    spec.simulation.output_window[0] = spec.simulation.ramp_duration - 1.0;
    assert_eq!(fields(&spec), ["simulation.output_window"]);
    spec.simulation.start = StartSpec::Abrupt;
    assert!(fields(&spec).is_empty());
}
