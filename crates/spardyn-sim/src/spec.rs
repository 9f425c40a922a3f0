//! The case specification: the plain data a case file resolves to.
//!
//! Python reads the TOML case file, checks its keys and types (`spardyn.cases`) and hands the
//! core this structure with every default filled in; its field names are the case file's keys.
//! The core judges the values ([`crate::ranges`], [`crate::rules`]). The core
//! never reads files. Everything is SI (m, kg, s, N), angles in degrees as in the case file.
use serde::Deserialize;

/// A whole analysis: site, spar, mooring, hydrodynamics, waves, damping, stiffness, simulation.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseSpec {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// The case this one was derived from (informative only: Python has already merged it).
    #[serde(default)]
    pub extends: Option<String>,
    pub site: SiteSpec,
    pub spar: SparSpec,
    pub mooring: MooringSpec,
    pub hydrodynamics: HydrodynamicsSpec,
    pub waves: WavesSpec,
    /// Steady current (none when absent).
    #[serde(default)]
    pub current: CurrentSpec,
    pub damping: DampingSpec,
    pub stiffness: StiffnessSpec,
    pub simulation: SimulationSpec,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SiteSpec {
    /// Water depth h (m).
    pub water_depth: f64,
    /// Water density rho (kg/m3).
    pub water_density: f64,
    /// Gravity g (m/s2).
    pub gravity: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SparSpec {
    /// Weight of the platform (N): the whole structure but `masses`.
    pub weight: f64,
    /// Design draft (m): the keel sits at z = -draft when the pose is zero.
    pub draft: f64,
    /// Height of the platform's CG above the keel (m).
    pub cg_above_keel: f64,
    pub inertia: InertiaSpec,
    pub imbalance: Imbalance,
    /// Sections from the keel up.
    pub sections: Vec<SectionSpec>,
    /// Extra linear stiffness about the still-water equilibrium (6x6, SI).
    #[serde(default)]
    pub additional_stiffness: Option<Vec<Vec<f64>>>,
    /// Extra linear damping (6x6, SI).
    #[serde(default)]
    pub additional_damping: Option<Vec<Vec<f64>>>,
    /// The point the additional matrices act about.
    #[serde(default)]
    pub additional_about: AdditionalPoint,
    /// Lumped masses (tower, rotor-nacelle assembly, ballast) besides the platform.
    #[serde(default)]
    pub masses: Vec<PointMassSpec>,
}

/// The point `spar.additional_stiffness` and `spar.additional_damping` act about.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AdditionalPoint {
    /// The system's CG, where the DOFs are.
    #[default]
    Cg,
    /// The reference point: the still-water level on the axis at the zero pose (FAST's
    /// platform reference point).
    ReferencePoint,
}

/// A lumped mass: its mass, CG and inertia about its own CG.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassSpec {
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// Its CG (m), body frame, from the still-water level on the axis at the zero pose.
    pub position: [f64; 3],
    /// Moments of inertia about its own CG along the body axes (kg m2); zero when absent.
    #[serde(default)]
    pub inertia: Option<PrincipalInertiaSpec>,
}

/// Roll, pitch and yaw moments of inertia (kg m2), each zero when absent.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PrincipalInertiaSpec {
    #[serde(default)]
    pub roll: f64,
    #[serde(default)]
    pub pitch: f64,
    #[serde(default)]
    pub yaw: f64,
}

/// Roll, pitch and yaw inertias about the CG.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum InertiaSpec {
    /// `"solid_cylinder"`: a uniform solid body of the hull's shape.
    Named(String),
    /// Explicit inertias (kg m2).
    Given { roll: f64, pitch: f64, yaw: f64 },
}

/// How the mismatch between weight + mooring pull and buoyancy at the design draft is resolved.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Imbalance {
    /// Keep the weight; the still-water equilibrium (solved) sits lower or higher than the design draft.
    Sink,
    /// Adjust the mass so that the design draft is the still-water equilibrium.
    Ballast,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    pub length: f64,
    /// Shorthand kept by the case file; `bottom_diameter` and `top_diameter` are authoritative.
    #[serde(default)]
    pub diameter: Option<f64>,
    pub bottom_diameter: f64,
    pub top_diameter: f64,
    pub drag_coefficient: f64,
    pub inertia_coefficient: f64,
}

/// `[mooring]`: the lines' common definition (see docs/case-format.md). A line is given either
/// the paper's way (`initial_horizontal_force` and `fairlead_angle`, the first segment's length
/// derived) or MoorDyn's (every segment's length and the anchor); `lines` may give each line
/// its own keys, which override these. The core checks which combinations are valid.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MooringSpec {
    /// H0 of every line in the initial configuration (N).
    #[serde(default)]
    pub initial_horizontal_force: Option<f64>,
    /// Line angle at the fairlead in the initial configuration (deg).
    #[serde(default)]
    pub fairlead_angle: Option<f64>,
    #[serde(default)]
    pub fairlead_angle_from: Option<AngleReference>,
    /// Direction from the spar to each anchor (deg from +X, counter-clockwise); one line each
    /// (absent when `lines` is given).
    #[serde(default)]
    pub headings: Option<Vec<f64>>,
    /// Radius of the fairleads from the spar axis (m).
    #[serde(default)]
    pub fairlead_radius: Option<f64>,
    /// Height of the fairleads above the CG (m).
    #[serde(default)]
    pub fairlead_above_cg: Option<f64>,
    /// Depth of the fairleads below the still-water level at the zero pose (m).
    #[serde(default)]
    pub fairlead_depth: Option<f64>,
    /// Horizontal distance from the spar axis to each anchor at the zero pose (m).
    #[serde(default)]
    pub anchor_radius: Option<f64>,
    /// Young's modulus used for segments given by effective area (Pa).
    pub youngs_modulus: f64,
    /// Largest mean strain `T/EA` a segment may take before it counts as overstretched.
    pub maximum_strain: f64,
    pub model: MooringModel,
    pub stretch: StretchSpec,
    /// How the line forces are found at each load evaluation.
    #[serde(default)]
    pub evaluation: LineEvaluationSpec,
    /// Node spacing of the line tables (m).
    #[serde(default = "default_table_spacing")]
    pub table_spacing: f64,
    /// Largest fairlead position error (m) a table cell may have at its centre.
    #[serde(default = "default_table_tolerance")]
    pub table_tolerance: f64,
    /// Segments from the fairlead to the anchor.
    #[serde(default)]
    pub segments: Option<Vec<SegmentSpec>>,
    /// Point masses and buoys at connections between segments.
    #[serde(default)]
    pub points: Option<Vec<PointSpec>>,
    /// One entry per line, each with its own keys (a heterogeneous system).
    #[serde(default)]
    pub lines: Vec<LineSpec>,
}

/// `[[mooring.points]]`: a point mass or buoy at the connection below segment `after`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    pub name: String,
    /// The name of the segment just above the connection (fairlead side).
    pub after: String,
    /// Mass (kg).
    #[serde(default)]
    pub mass: f64,
    /// Displaced volume (m3).
    #[serde(default)]
    pub volume: f64,
}

/// `[[mooring.lines]]`: one line's own keys; whatever it leaves out comes from `[mooring]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// Direction from the spar to the anchor (deg from +X, counter-clockwise).
    #[serde(default)]
    pub heading: Option<f64>,
    /// Anchor position (m, global, from the undisplaced axis), on the seabed.
    #[serde(default)]
    pub anchor: Option<[f64; 2]>,
    /// Fairlead position (m, body frame, from the still-water level on the axis at the zero
    /// pose).
    #[serde(default)]
    pub fairlead: Option<[f64; 3]>,
    #[serde(default)]
    pub anchor_radius: Option<f64>,
    #[serde(default)]
    pub fairlead_radius: Option<f64>,
    #[serde(default)]
    pub fairlead_above_cg: Option<f64>,
    #[serde(default)]
    pub fairlead_depth: Option<f64>,
    #[serde(default)]
    pub initial_horizontal_force: Option<f64>,
    #[serde(default)]
    pub fairlead_angle: Option<f64>,
    #[serde(default)]
    pub fairlead_angle_from: Option<AngleReference>,
    #[serde(default)]
    pub segments: Option<Vec<SegmentSpec>>,
    #[serde(default)]
    pub points: Option<Vec<PointSpec>>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AngleReference {
    Horizontal,
    Vertical,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MooringModel {
    /// Line forces from the line geometry at the displaced pose.
    Exact,
    /// The paper's nonlinear horizontal springs (eqs. 15-17).
    Paper,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum LineEvaluationSpec {
    /// Lazily tabulated exact solutions, interpolated to `table_tolerance`.
    #[default]
    Table,
    /// An exact catenary solve at every evaluation.
    Solve,
}

fn default_table_spacing() -> f64 {
    spardyn_mooring::TableSettings::default().spacing
}

fn default_table_tolerance() -> f64 {
    spardyn_mooring::TableSettings::default().tolerance
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum StretchSpec {
    /// The exact elastic catenary.
    Exact,
    /// The paper's approximate stretch (eqs. 8-9).
    Paper,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    pub name: String,
    /// Unstretched length (m); `None` for the first segment means "derived from the initial
    /// configuration" (paper section 6).
    #[serde(default)]
    pub length: Option<f64>,
    /// Submerged weight per length (N/m).
    pub weight_per_length: f64,
    pub diameter: f64,
    #[serde(default)]
    pub effective_area: Option<f64>,
    /// EA (N); a case file gives it or `effective_area` (and derives it from
    /// `mooring.youngs_modulus`).
    #[serde(default)]
    pub axial_stiffness: Option<f64>,
    #[serde(default)]
    pub maximum_tension: Option<f64>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HydrodynamicsSpec {
    pub drag_coefficient: f64,
    pub inertia_coefficient: f64,
    pub stretching: StretchingSpec,
    pub heave_added_mass: HeaveAddedMassSpec,
    pub strip_count: usize,
    /// `Ca_ax` of every end with `heave_added_mass = "ends"`.
    #[serde(default)]
    pub axial_added_mass_coefficient: Option<f64>,
    /// `Cd_ax` of every end (0: no axial drag).
    #[serde(default)]
    pub axial_drag_coefficient: f64,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum StretchingSpec {
    Wheeler,
    None,
    Extrapolation,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum HeaveAddedMassSpec {
    KeelDisk,
    None,
    Lateral,
    /// Every end's axial added mass with `axial_added_mass_coefficient`.
    Ends,
}

impl HeaveAddedMassSpec {
    /// Its name in a case file.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::KeelDisk => "keel_disk",
            Self::None => "none",
            Self::Lateral => "lateral",
            Self::Ends => "ends",
        }
    }
}

/// `[waves]`: the keys of every kind in one table; those a kind does not use keep their
/// defaults (Python validates which keys a kind accepts).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WavesSpec {
    pub kind: WaveKind,
    /// Regular wave height H (m).
    #[serde(default)]
    pub height: f64,
    /// Regular wave period T (s).
    #[serde(default)]
    pub period: f64,
    /// Direction the waves travel (deg from +X); the mean direction of a spread sea.
    #[serde(default)]
    pub heading: f64,
    /// Significant wave height Hs = 4 sqrt(m0) (m) of a parametric spectrum.
    #[serde(default)]
    pub significant_height: f64,
    /// Peak period Tp (s) of a parametric spectrum.
    #[serde(default)]
    pub peak_period: f64,
    /// JONSWAP peak enhancement factor.
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// Seed of the random phases and frequency offsets.
    #[serde(default)]
    pub seed: u64,
    /// Number of frequency components.
    #[serde(default = "default_component_count")]
    pub component_count: usize,
    #[serde(default)]
    pub discretization: DiscretizationSpec,
    /// Frequency limits (Hz); `None` for the spectrum's defaults.
    #[serde(default)]
    pub frequency_min: Option<f64>,
    #[serde(default)]
    pub frequency_max: Option<f64>,
    /// cos-2s spreading exponent s; `None` for a long-crested sea.
    #[serde(default)]
    pub spreading_exponent: Option<f64>,
    /// Number of directions of a spread sea.
    #[serde(default = "default_direction_count")]
    pub direction_count: usize,
    /// A tabulated spectrum: frequencies (Hz) and densities (m2/Hz).
    #[serde(default)]
    pub frequencies: Vec<f64>,
    #[serde(default)]
    pub densities: Vec<f64>,
}

fn default_gamma() -> f64 {
    3.3
}

fn default_component_count() -> usize {
    200
}

fn default_direction_count() -> usize {
    1
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum WaveKind {
    Regular,
    Jonswap,
    PiersonMoskowitz,
    Table,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum DiscretizationSpec {
    /// Equal-width bins, a random frequency within each.
    #[default]
    EqualFrequency,
    /// Equal-energy bins, each at its energy median.
    EqualEnergy,
}

/// `[current]`: a steady current added to the wave velocity in the drag term.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurrentSpec {
    /// Surface speed U0 (m/s).
    #[serde(default)]
    pub speed: f64,
    /// Direction the current flows toward (deg from +X).
    #[serde(default)]
    pub heading: f64,
    #[serde(default)]
    pub profile: CurrentProfileSpec,
    /// Power-law exponent p of `U0 ((z + h)/h)^p`.
    #[serde(default = "default_current_exponent")]
    pub exponent: f64,
}

fn default_current_exponent() -> f64 {
    1.0 / 7.0
}

impl Default for CurrentSpec {
    fn default() -> Self {
        Self {
            speed: 0.0,
            heading: 0.0,
            profile: CurrentProfileSpec::Uniform,
            exponent: default_current_exponent(),
        }
    }
}

#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum CurrentProfileSpec {
    #[default]
    Uniform,
    PowerLaw,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingSpec {
    /// Damping ratio xi of every mode.
    pub ratio: f64,
    pub form: DampingForm,
    /// The two periods (s) at which Rayleigh damping has the ratio `ratio`.
    #[serde(default)]
    pub rayleigh_periods: Option<[f64; 2]>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum DampingForm {
    /// Phi^T C Phi = diag(2 xi omega_i m_i) (eq. 19).
    Modal,
    /// C = a M + b K.
    Rayleigh,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StiffnessSpec {
    /// `false`: the paper's uncoupled stiffness (each DOF restored by its own displacement only).
    pub coupled: bool,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    pub time_step: f64,
    pub duration: f64,
    pub start: StartSpec,
    /// Length of the smooth start-up ramp (s).
    pub ramp_duration: f64,
    /// Relative change of the displacement between iterations that ends a step.
    pub tolerance: f64,
    pub maximum_iterations: usize,
    pub iteration: IterationSpec,
    /// Steps between Newton's fresh tangents (`NewmarkConfig::tangent_interval`).
    pub tangent_interval: usize,
    /// Where the platform is at rest at t = 0.
    pub initial_position: InitialPosition,
    /// Offset of the pose at t = 0 from the one `initial_position` gives: surge, sway, heave
    /// (m), roll, pitch, yaw (deg, as every angle of a case).
    #[serde(default)]
    pub initial_displacement: [f64; 6],
    /// Velocity at t = 0: surge, sway, heave (m/s), roll, pitch, yaw (deg/s).
    #[serde(default)]
    pub initial_velocity: [f64; 6],
    /// Time window of the steady-state statistics (s).
    pub output_window: [f64; 2],
    /// Steps between the recorded instants of the time histories: every `record_interval`-th
    /// step from t = 0 is kept (1: every step). The statistics use every step all the same.
    #[serde(default = "every_step")]
    pub record_interval: usize,
}

const fn every_step() -> usize {
    1
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum StartSpec {
    /// Wave kinematics ramped smoothly from zero over `ramp_duration`.
    Ramp,
    /// The paper's start: the full wave at t = 0 on a platform at rest.
    Abrupt,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum InitialPosition {
    /// The solved still-water equilibrium.
    Equilibrium,
    /// The design position (zero pose): weight, buoyancy and mooring pull need not balance
    /// there, so the platform starts moving toward its equilibrium.
    Design,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum IterationSpec {
    Newton,
    Paper,
}
