//! The case specification: the plain data a case file resolves to.
//!
//! Python reads and validates the TOML case file (`spardyn.cases`) and hands the core this
//! structure with every default filled in; its field names are the case file's keys. The core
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
    /// Weight of the structure (N).
    pub weight: f64,
    /// Design draft (m): the keel sits at z = -draft when the pose is zero.
    pub draft: f64,
    /// Height of the CG above the keel (m).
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

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MooringSpec {
    /// H0 of every line in the initial configuration (N).
    pub initial_horizontal_force: f64,
    /// Line angle at the fairlead in the initial configuration (deg).
    pub fairlead_angle: f64,
    pub fairlead_angle_from: AngleReference,
    /// Direction from the spar to each anchor (deg from +X, counter-clockwise).
    pub headings: Vec<f64>,
    /// Radius of the fairleads from the spar axis (m).
    pub fairlead_radius: f64,
    /// Height of the fairleads above the CG (m).
    pub fairlead_above_cg: f64,
    /// Young's modulus used for segments given by effective area (Pa).
    pub youngs_modulus: f64,
    /// Largest mean strain `T/EA` a segment may take before it counts as overstretched.
    pub maximum_strain: f64,
    pub model: MooringModel,
    pub stretch: StretchSpec,
    /// Segments from the fairlead to the anchor.
    pub segments: Vec<SegmentSpec>,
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
    /// EA (N).
    pub axial_stiffness: f64,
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
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WavesSpec {
    pub kind: WaveKind,
    /// Wave height H (m).
    pub height: f64,
    /// Wave period T (s).
    pub period: f64,
    /// Direction the wave travels (deg from +X).
    pub heading: f64,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum WaveKind {
    Regular,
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
    /// Where the platform is at rest at t = 0.
    pub initial_position: InitialPosition,
    /// Time window of the steady-state statistics (s).
    pub output_window: [f64; 2],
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
