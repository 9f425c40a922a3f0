//! The case's mooring lines, each resolved from `[mooring]` and its own `[[mooring.lines]]`
//! entry, checked against one another with errors naming the case keys, and assembled into a
//! [`MooringSystem`].
//!
//! Frames: the pose's reference point is the CG at the zero pose; a case gives fairleads from
//! the still-water level on the axis (`fairlead = [x, y, z]`, `fairlead_depth`) or from the CG
//! (`fairlead_above_cg`), and anchors from the undisplaced axis (`anchor_radius` along the
//! line's heading, or `anchor = [x, y]`), on the seabed `site.water_depth` below the still
//! water.
//!
//! A line is given one of two ways:
//! 1. the paper's (section 6): `initial_horizontal_force` H0 and `fairlead_angle` fix the
//!    fairlead forces, the first segment's length is derived and the anchor follows;
//! 2. MoorDyn's and MoorPy's: every segment's length and the anchor; the line is solved there.
//!
//! A line longer than the span plus the fairlead height would pile up on the seabed beyond its
//! anchor with no horizontal force (slack: the frictionless seabed gives it no equilibrium) and
//! is refused; any shorter line may lie partly on the seabed. A line whose stretched length at
//! the strain limit cannot reach the anchor is refused too.
use nalgebra::Vector3;
use spardyn_hydro::Hull;
use spardyn_mooring::{
    InitialConfiguration, Line, LineEvaluation, LineSolution, MooredLine, MooringError,
    MooringSystem, Point, Segment, StretchModel, SystemForm, TableSettings, initial_configuration,
};

use crate::error::{SimError, shown};
use crate::spec::{
    AngleReference, CaseSpec, LineEvaluationSpec, LineSpec, MooringModel, PointSpec, SegmentSpec,
    StretchSpec,
};

/// One line of the case at the zero pose.
#[derive(Clone, Debug)]
pub struct LineSetup {
    /// The line, its lengths all known (the first derived in the paper's way).
    pub line: Line,
    /// Horizontal fairlead-anchor distance at the zero pose (m).
    pub span: f64,
    /// Fairlead height above the seabed at the zero pose (m).
    pub height: f64,
    /// Horizontal distance from the spar axis to the anchor (m).
    pub anchor_radius: f64,
    /// The paper's initial configuration, for a line given by H0 and the fairlead angle.
    pub initial: Option<InitialConfiguration>,
    /// The line solved at the zero pose.
    pub solution: LineSolution,
}

impl LineSetup {
    /// H and V at the zero pose (N): H0 and V0 for a line given the paper's way.
    #[must_use]
    pub fn forces(&self) -> (f64, f64) {
        match &self.initial {
            Some(i) => (i.horizontal_force, i.vertical_force),
            None => (self.solution.horizontal_force, self.solution.vertical_force),
        }
    }
}

/// A value that came from a case key: the key (dotted) and the value.
#[derive(Clone, Debug)]
struct Keyed<T> {
    key: String,
    value: T,
}

/// One line's keys: its own where given, else `[mooring]`'s.
struct LineKeys<'a> {
    index: usize,
    own: Option<&'a LineSpec>,
    spec: &'a CaseSpec,
}

fn invalid(field: &str, value: impl crate::error::Shown, reason: impl Into<String>) -> SimError {
    SimError::invalid_input(field, value, reason, &[])
}

impl<'a> LineKeys<'a> {
    fn pick<T: Clone>(
        &self,
        name: &str,
        own: impl Fn(&'a LineSpec) -> &'a Option<T>,
        common: &'a Option<T>,
    ) -> Option<Keyed<T>> {
        if let Some(line) = self.own
            && let Some(value) = own(line)
        {
            return Some(Keyed {
                key: format!("mooring.lines[{}].{name}", self.index),
                value: value.clone(),
            });
        }
        common.as_ref().map(|value| Keyed {
            key: format!("mooring.{name}"),
            value: value.clone(),
        })
    }
}

/// The paper's key given at one level (H0 before the angle), if any.
fn paper_key(force: Option<f64>, angle: Option<f64>) -> Option<&'static str> {
    if force.is_some() {
        Some("initial_horizontal_force")
    } else if angle.is_some() {
        Some("fairlead_angle")
    } else {
        None
    }
}

/// The dotted keys `names`, owned (the keys an input error was judged with).
fn keys(names: &[&str]) -> Vec<String> {
    names.iter().map(|&name| name.to_owned()).collect()
}

/// How many lines the case has: one a `[[mooring.lines]]` table, else one a heading.
fn line_count(spec: &CaseSpec) -> Result<usize, SimError> {
    let m = &spec.mooring;
    match (&m.headings, m.lines.is_empty()) {
        (Some(_), false) => Err(SimError::stated(
            "mooring.headings",
            "give either mooring.headings (identical lines at these headings) or \
             [[mooring.lines]] (one table a line), not both",
            keys(&["mooring.lines"]),
        )),
        (Some(headings), true) if headings.is_empty() => {
            Err(invalid("mooring.headings", 0, "needs at least one line"))
        }
        (Some(headings), true) => Ok(headings.len()),
        (None, false) => Ok(m.lines.len()),
        (None, true) => Err(SimError::stated(
            "mooring.headings",
            "required key missing (or give [[mooring.lines]], one table a line)",
            Vec::new(),
        )),
    }
}

/// The rules of the case's lines on `hull` (the system's, [`crate::structure`]), each line's
/// keys resolved and checked as far as they go without solving it: its heading, fairlead (in
/// the water), segments and points, how it is given and, given by its anchor, that its length
/// reaches the anchor without piling up beyond it.
///
/// # Errors
/// The first broken rule, as an input error naming the key.
pub(crate) fn check_lines(spec: &CaseSpec, hull: &Hull) -> Result<(), SimError> {
    let cg_depth = -hull.cg_elevation();
    for index in 0..line_count(spec)? {
        let keys = LineKeys {
            index,
            own: spec.mooring.lines.get(index),
            spec,
        };
        keys.resolve(cg_depth)?;
    }
    Ok(())
}

/// The case's lines at the zero pose and the mooring system built on them.
pub(crate) fn build_mooring(
    spec: &CaseSpec,
    hull: &Hull,
) -> Result<(Vec<LineSetup>, MooringSystem), SimError> {
    let m = &spec.mooring;
    let count = line_count(spec)?;
    let cg_depth = -hull.cg_elevation();
    let water_depth = spec.site.water_depth;
    let seabed_z = -(water_depth - cg_depth);
    let mut setups = Vec::with_capacity(count);
    let mut moored = Vec::with_capacity(count);
    for index in 0..count {
        let keys = LineKeys {
            index,
            own: m.lines.get(index),
            spec,
        };
        let (setup, line) = keys.build(cg_depth, seabed_z)?;
        setups.push(setup);
        moored.push(line);
    }
    let form = match m.model {
        MooringModel::Exact => SystemForm::Exact,
        MooringModel::Paper => SystemForm::PaperSprings,
    };
    let system = MooringSystem::new(moored, seabed_z, water_depth, form)?.with_evaluation(
        match m.evaluation {
            LineEvaluationSpec::Solve => LineEvaluation::Solve,
            LineEvaluationSpec::Table => LineEvaluation::Table(TableSettings {
                spacing: m.table_spacing,
                tolerance: m.table_tolerance,
            }),
        },
    )?;
    Ok((setups, system))
}

/// How a line is given (see [`LineKeys::way`]).
enum Way {
    /// The paper's: H0 and the fairlead angle.
    Paper {
        force: Keyed<f64>,
        angle: Keyed<f64>,
    },
    /// Every segment's length and the anchor.
    Anchored(AnchorGiven),
}

/// Where an anchor is given.
enum AnchorGiven {
    /// `anchor_radius` along the line's heading.
    Radius(Keyed<f64>),
    /// `mooring.lines[i].anchor = [x, y]`.
    Coordinates(Keyed<[f64; 2]>),
}

impl AnchorGiven {
    fn key(&self) -> &str {
        match self {
            Self::Radius(keyed) => &keyed.key,
            Self::Coordinates(keyed) => &keyed.key,
        }
    }
}

/// Where a line's fairlead is (body frame, from the CG) and the key that set its depth.
struct Fairlead {
    position: Vector3<f64>,
    /// Depth below the still-water level at the zero pose (m).
    depth: f64,
    /// The key its depth came from.
    key: String,
    /// `fairlead_above_cg` (m), when that key set the depth.
    above_cg: Option<f64>,
    /// Its radius from the axis, when given as one (with its key).
    radius: Option<Keyed<f64>>,
}

/// A line's keys resolved and checked, everything but its solve at the zero pose.
struct Resolved {
    fairlead: Fairlead,
    /// Fairlead height above the seabed at the zero pose (m).
    height: f64,
    /// The unit vector along the line's heading.
    radial: Vector3<f64>,
    /// The key of the line's segments.
    segments_key: String,
    given: Given,
}

/// A resolved line, as it is given.
enum Given {
    /// Every length and the anchor: the line and where its anchor is.
    Anchored {
        line: Line,
        /// Horizontal fairlead-anchor distance at the zero pose (m).
        span: f64,
        /// The anchor's horizontal position (m, from the undisplaced axis).
        anchor: Vector3<f64>,
        /// Its distance from the axis (m).
        radius: f64,
    },
    /// The paper's: the segments (the first length a placeholder), H0 and the fairlead angle
    /// from the horizontal (deg).
    Paper {
        segments: Vec<Segment>,
        force: Keyed<f64>,
        degrees: f64,
    },
}

impl LineKeys<'_> {
    fn m(&self) -> &crate::spec::MooringSpec {
        &self.spec.mooring
    }

    /// `mooring.lines[i]` for a line of its own, `mooring` for one of `mooring.headings`.
    fn here(&self) -> String {
        match self.own {
            Some(_) => format!("mooring.lines[{}]", self.index),
            None => "mooring".to_owned(),
        }
    }

    /// The line's heading (rad).
    fn heading(&self) -> Result<f64, SimError> {
        let degrees = match self.own {
            None => {
                let headings = self.m().headings.as_deref().unwrap_or_default();
                Keyed {
                    key: format!("mooring.headings[{}]", self.index),
                    value: headings[self.index],
                }
            }
            Some(line) => {
                let here = self.here();
                match (line.heading, line.anchor) {
                    (Some(_), Some(_)) => {
                        return Err(SimError::stated(
                            format!("{here}.heading"),
                            format!(
                                "give either {here}.heading or its anchor = [x, y], not both \
                                 (the anchor fixes the heading)"
                            ),
                            vec![format!("{here}.anchor")],
                        ));
                    }
                    (Some(heading), None) => Keyed {
                        key: format!("{here}.heading"),
                        value: heading,
                    },
                    (None, Some([x, y])) => {
                        return Ok(y.atan2(x));
                    }
                    (None, None) => {
                        return Err(SimError::stated(
                            format!("{here}.heading"),
                            "required key missing (or give the line's anchor = [x, y])",
                            Vec::new(),
                        ));
                    }
                }
            }
        };
        if !degrees.value.is_finite() {
            return Err(invalid(&degrees.key, degrees.value, "must be finite"));
        }
        Ok(degrees.value.to_radians())
    }

    fn fairlead(&self, heading: f64, cg_depth: f64) -> Result<Fairlead, SimError> {
        let m = self.m();
        let here = self.here();
        if let Some(line) = self.own
            && let Some([x, y, z]) = line.fairlead
        {
            for (name, given) in [
                ("fairlead_radius", line.fairlead_radius.is_some()),
                ("fairlead_above_cg", line.fairlead_above_cg.is_some()),
                ("fairlead_depth", line.fairlead_depth.is_some()),
            ] {
                if given {
                    return Err(SimError::stated(
                        format!("{here}.{name}"),
                        format!(
                            "{here}.fairlead = [x, y, z] gives the fairlead already: leave \
                             this out"
                        ),
                        vec![format!("{here}.fairlead")],
                    ));
                }
            }
            if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                return Err(invalid(
                    &format!("{here}.fairlead"),
                    format!("[{}, {}, {}]", shown(x), shown(y), shown(z)).as_str(),
                    "must be finite",
                ));
            }
            return Ok(Fairlead {
                position: Vector3::new(x, y, z + cg_depth),
                depth: -z,
                key: format!("{here}.fairlead"),
                above_cg: None,
                radius: None,
            });
        }
        let radius = self
            .pick(
                "fairlead_radius",
                |l| &l.fairlead_radius,
                &m.fairlead_radius,
            )
            .ok_or_else(|| {
                SimError::stated(
                    "mooring.fairlead_radius",
                    "required key missing (or give a line's fairlead = [x, y, z])",
                    Vec::new(),
                )
            })?;
        // The line's own vertical position beats the common one; at either level exactly one.
        let levels = [
            self.own
                .map(|l| (l.fairlead_above_cg, l.fairlead_depth, here.clone())),
            Some((m.fairlead_above_cg, m.fairlead_depth, "mooring".to_owned())),
        ];
        let mut vertical = None;
        for (above, depth, prefix) in levels.into_iter().flatten() {
            match (above, depth) {
                (Some(_), Some(_)) => {
                    return Err(SimError::stated(
                        format!("{prefix}.fairlead_depth"),
                        format!(
                            "give either {prefix}.fairlead_above_cg or {prefix}.fairlead_depth, \
                             not both"
                        ),
                        vec![format!("{prefix}.fairlead_above_cg")],
                    ));
                }
                (Some(above), None) => {
                    vertical = Some((
                        above,
                        cg_depth - above,
                        format!("{prefix}.fairlead_above_cg"),
                        Some(above),
                    ));
                }
                (None, Some(depth)) => {
                    vertical = Some((
                        cg_depth - depth,
                        depth,
                        format!("{prefix}.fairlead_depth"),
                        None,
                    ));
                }
                (None, None) => continue,
            }
            break;
        }
        let Some((above_cg, depth, key, given_above)) = vertical else {
            return Err(SimError::stated(
                "mooring.fairlead_above_cg",
                "required key missing (or give mooring.fairlead_depth)",
                Vec::new(),
            ));
        };
        if !above_cg.is_finite() {
            return Err(invalid(&key, depth, "must be finite"));
        }
        let (sin, cos) = heading.sin_cos();
        let radial = Vector3::new(cos, sin, 0.0);
        Ok(Fairlead {
            position: radial * radius.value + Vector3::z() * above_cg,
            depth,
            key,
            above_cg: given_above,
            radius: Some(radius),
        })
    }

    /// The fairlead below the still water and above the seabed at the zero pose, the error
    /// saying how its depth came about (`cg_depth`: the system's CG below the still water, m).
    fn fairlead_in_the_water(&self, fairlead: &Fairlead, cg_depth: f64) -> Result<(), SimError> {
        let water_depth = self.spec.site.water_depth;
        if fairlead.depth > 0.0 && fairlead.depth < water_depth {
            return Ok(());
        }
        let where_ = if fairlead.depth <= 0.0 {
            "at or above the water"
        } else {
            "at or below the seabed"
        };
        let (key, depth, spar) = (&fairlead.key, shown(fairlead.depth), &self.spec.spar);
        let detail = match fairlead.above_cg {
            Some(above) if !spar.masses.is_empty() => format!(
                "the depth of the system's CG (the platform's and spar.masses') - {key} = {} - \
                 {} = {depth} m",
                shown(cg_depth),
                shown(above)
            ),
            Some(above) => format!(
                "spar.draft - spar.cg_above_keel - {key} = {} - {} - {} = {depth} m",
                shown(spar.draft),
                shown(spar.cg_above_keel),
                shown(above)
            ),
            None if fairlead.radius.is_none() => format!("minus its z = {depth} m"),
            None => format!("{depth} m"),
        };
        Err(SimError::stated(
            key.as_str(),
            format!(
                "puts the fairlead {where_}: its depth below the still water at the zero pose, \
                 {detail}, must be between 0 and site.water_depth = {} m",
                shown(water_depth)
            ),
            keys(&["spar.draft", "spar.cg_above_keel", "site.water_depth"]),
        ))
    }

    /// The line's segments and their key: at least one, names unique.
    fn segments(&self) -> Result<(Vec<SegmentSpec>, String), SimError> {
        let Some(picked) = self
            .pick("segments", |l| &l.segments, &self.m().segments)
            .filter(|picked| !picked.value.is_empty())
        else {
            return Err(SimError::stated(
                "mooring.segments",
                "required key missing (a line needs at least one segment)",
                Vec::new(),
            ));
        };
        for (index, s) in picked.value.iter().enumerate() {
            let here = format!("{}[{index}]", picked.key);
            if let Some(earlier) = picked.value[..index].iter().position(|e| e.name == s.name) {
                return Err(SimError::stated(
                    format!("{here}.name"),
                    format!(
                        "duplicate name \"{}\": {}[{earlier}] has it too",
                        s.name, picked.key
                    ),
                    Vec::new(),
                ));
            }
        }
        Ok((picked.value, picked.key))
    }

    /// The line's segments, each with its axial stiffness; `derived_first`: the paper's way,
    /// whose first length is left out; else every length is given, where `anchor_key` is.
    /// (Their values' ranges are [`crate::ranges`]'.)
    fn line_segments(
        &self,
        specs: &[SegmentSpec],
        key: &str,
        derived_first: bool,
        anchor_key: &str,
    ) -> Result<Vec<Segment>, SimError> {
        let mut segments = Vec::with_capacity(specs.len());
        for (index, s) in specs.iter().enumerate() {
            let here = format!("{key}[{index}]");
            let length = match (s.length, derived_first && index == 0) {
                (Some(length), true) => {
                    return Err(invalid(
                        &format!("{here}.length"),
                        length,
                        "is derived from the initial configuration (initial_horizontal_force and \
                         fairlead_angle, paper section 6), not given: leave it out, or give the \
                         anchor (mooring.anchor_radius) instead of H0 and the angle",
                    ));
                }
                // The unknown of the initial configuration (a placeholder).
                (None, true) => 1.0,
                (Some(length), false) => length,
                (None, false) if derived_first => {
                    return Err(SimError::stated(
                        format!("{here}.length"),
                        "required key missing (only the first segment's length is left out: it \
                         is derived from the initial configuration)",
                        Vec::new(),
                    ));
                }
                (None, false) => {
                    return Err(SimError::stated(
                        format!("{here}.length"),
                        "required key missing (every segment's length is given where the line's \
                         anchor is)",
                        vec![anchor_key.to_owned()],
                    ));
                }
            };
            let Some(axial_stiffness) = s.axial_stiffness else {
                return Err(match s.effective_area {
                    None => SimError::stated(
                        format!("{here}.effective_area"),
                        "required key missing (or give axial_stiffness)",
                        Vec::new(),
                    ),
                    Some(_) => SimError::stated(
                        format!("{here}.axial_stiffness"),
                        "required key missing (a case file derives it as youngs_modulus x \
                         effective_area)",
                        Vec::new(),
                    ),
                });
            };
            segments.push(Segment {
                name: s.name.clone(),
                length,
                weight_per_length: s.weight_per_length,
                axial_stiffness,
                diameter: s.diameter,
                maximum_tension: s.maximum_tension,
            });
        }
        Ok(segments)
    }

    /// The line's points, their net weights `(m - rho v) g` (N), checked against its segments
    /// (of `segments_key`).
    fn points(&self, segments: &[Segment], segments_key: &str) -> Result<Vec<Point>, SimError> {
        let Some(points) = self.pick("points", |l| &l.points, &self.m().points) else {
            return Ok(Vec::new());
        };
        let site = &self.spec.site;
        let mut built = Vec::with_capacity(points.value.len());
        for (index, p) in points.value.iter().enumerate() {
            let here = format!("{}[{index}]", points.key);
            built.push(point(
                p,
                &here,
                &points.value[..index],
                (segments, segments_key),
                site,
            )?);
        }
        Ok(built)
    }

    /// How the line is given. A line's own keys decide before `[mooring]`'s: a line giving its
    /// anchor (`anchor` or `anchor_radius`) is anchored even where `[mooring]` has H0 and the
    /// angle, and one giving H0 or the angle takes the paper's way; at one level, both ways at
    /// once are an error.
    fn way(&self) -> Result<Way, SimError> {
        let m = self.m();
        let here = self.here();
        let levels = [
            self.own.map(|l| {
                (
                    l.anchor.map(|value| Keyed {
                        key: format!("{here}.anchor"),
                        value,
                    }),
                    l.anchor_radius,
                    paper_key(l.initial_horizontal_force, l.fairlead_angle),
                    here.clone(),
                )
            }),
            Some((
                None,
                m.anchor_radius,
                paper_key(m.initial_horizontal_force, m.fairlead_angle),
                "mooring".to_owned(),
            )),
        ];
        for (coordinates, radius, paper, prefix) in levels.into_iter().flatten() {
            let radius = radius.map(|value| Keyed {
                key: format!("{prefix}.anchor_radius"),
                value,
            });
            let anchor = match (coordinates, radius) {
                (Some(coordinates), Some(radius)) => {
                    return Err(SimError::stated(
                        radius.key,
                        format!(
                            "{} gives the anchor already: give one of them",
                            coordinates.key
                        ),
                        vec![coordinates.key],
                    ));
                }
                (Some(coordinates), None) => Some(AnchorGiven::Coordinates(coordinates)),
                (None, radius) => radius.map(AnchorGiven::Radius),
            };
            match (anchor, paper) {
                (Some(anchor), Some(paper_key)) => {
                    return Err(SimError::stated(
                        format!("{prefix}.{paper_key}"),
                        format!(
                            "the anchor is given too ({}): a line is given either by every \
                             segment's length and its anchor, or the paper's way by \
                             initial_horizontal_force and fairlead_angle, not both",
                            anchor.key()
                        ),
                        vec![anchor.key().to_owned()],
                    ));
                }
                (Some(anchor), None) => return Ok(Way::Anchored(anchor)),
                (None, Some(_)) => {
                    let force = self.pick(
                        "initial_horizontal_force",
                        |l| &l.initial_horizontal_force,
                        &m.initial_horizontal_force,
                    );
                    let angle =
                        self.pick("fairlead_angle", |l| &l.fairlead_angle, &m.fairlead_angle);
                    return match (force, angle) {
                        (Some(force), Some(angle)) => Ok(Way::Paper { force, angle }),
                        (None, _) => Err(SimError::stated(
                            "mooring.initial_horizontal_force",
                            "required key missing (it goes with fairlead_angle: the paper's \
                             initial configuration)",
                            Vec::new(),
                        )),
                        (_, None) => Err(SimError::stated(
                            "mooring.fairlead_angle",
                            "required key missing (it goes with initial_horizontal_force: the \
                             paper's initial configuration)",
                            Vec::new(),
                        )),
                    };
                }
                (None, None) => {}
            }
        }
        Err(SimError::stated(
            "mooring.anchor_radius",
            "required key missing: give the anchor (mooring.anchor_radius, or a line's anchor or \
             anchor_radius) with every segment's length, or mooring.initial_horizontal_force \
             and mooring.fairlead_angle (the paper's way)",
            Vec::new(),
        ))
    }

    /// The line's keys resolved and checked, in the order a reader meets them: its heading,
    /// its fairlead (in the water), its segments, how it is given and then, given by its
    /// anchor, the anchor beyond the fairlead, the points and a length that reaches the anchor
    /// without piling up beyond it; given the paper's way, no points and at least two
    /// segments.
    fn resolve(&self, cg_depth: f64) -> Result<Resolved, SimError> {
        let m = self.m();
        let heading = self.heading()?;
        let fairlead = self.fairlead(heading, cg_depth)?;
        self.fairlead_in_the_water(&fairlead, cg_depth)?;
        let height = self.spec.site.water_depth - fairlead.depth;
        let (specs, segments_key) = self.segments()?;
        let way = self.way()?;
        let stretch = self.stretch();
        let (sin, cos) = heading.sin_cos();
        let radial = Vector3::new(cos, sin, 0.0);
        let horizontal = Vector3::new(fairlead.position.x, fairlead.position.y, 0.0);
        let given = match way {
            Way::Anchored(given) => {
                let segments = self.line_segments(&specs, &segments_key, false, given.key())?;
                let (anchor, radius) = match &given {
                    AnchorGiven::Radius(r) => (radial * r.value, r.value),
                    AnchorGiven::Coordinates(keyed) => {
                        let [x, y] = keyed.value;
                        if !(x.is_finite() && y.is_finite()) {
                            return Err(invalid(
                                &keyed.key,
                                format!("[{}, {}]", shown(x), shown(y)).as_str(),
                                "must be finite",
                            ));
                        }
                        (Vector3::new(x, y, 0.0), x.hypot(y))
                    }
                };
                let fairlead_radius = horizontal.norm();
                if radius <= fairlead_radius {
                    let fairlead_key = fairlead
                        .radius
                        .as_ref()
                        .map_or(fairlead.key.clone(), |k| k.key.clone());
                    return Err(SimError::stated(
                        given.key(),
                        format!(
                            "puts the anchor {} m from the axis, inside the fairlead's radius {} \
                             m: the anchor must lie beyond the fairlead",
                            shown(radius),
                            shown(fairlead_radius)
                        ),
                        vec![fairlead_key],
                    ));
                }
                let points = self.points(&segments, &segments_key)?;
                let span = (anchor - horizontal).norm();
                let line = Line::with_points(segments, points, stretch)
                    .and_then(|line| line.with_strain_limit(m.maximum_strain))
                    .map_err(|e| self.line_error(e, &segments_key))?;
                self.check_reach(&line, span, height, given.key(), &segments_key)?;
                Given::Anchored {
                    line,
                    span,
                    anchor,
                    radius,
                }
            }
            Way::Paper { force, angle } => {
                if let Some(points) = self.pick("points", |l| &l.points, &m.points) {
                    return Err(SimError::stated(
                        points.key,
                        "points need every segment's length and the anchor \
                         (mooring.anchor_radius), not the paper's initial configuration \
                         (mooring.initial_horizontal_force)",
                        Vec::new(),
                    ));
                }
                if specs.len() < 2 {
                    return Err(SimError::stated(
                        segments_key.as_str(),
                        format!(
                            "needs at least 2 segments, got {} (the paper's initial \
                             configuration touches down in a segment after the first; or give \
                             every length and the anchor)",
                            specs.len()
                        ),
                        Vec::new(),
                    ));
                }
                let segments = self.line_segments(&specs, &segments_key, true, "")?;
                let from = self
                    .pick(
                        "fairlead_angle_from",
                        |l| &l.fairlead_angle_from,
                        &m.fairlead_angle_from,
                    )
                    .map_or(AngleReference::Horizontal, |k| k.value);
                let degrees = match from {
                    AngleReference::Horizontal => angle.value,
                    AngleReference::Vertical => 90.0 - angle.value,
                };
                Given::Paper {
                    segments,
                    force,
                    degrees,
                }
            }
        };
        Ok(Resolved {
            fairlead,
            height,
            radial,
            segments_key,
            given,
        })
    }

    fn build(&self, cg_depth: f64, seabed_z: f64) -> Result<(LineSetup, MooredLine), SimError> {
        let Resolved {
            fairlead,
            height,
            radial,
            segments_key,
            given,
        } = self.resolve(cg_depth)?;
        let on_the_seabed = Vector3::z() * seabed_z;
        let (line, span, anchor, initial, anchor_radius, solution) = match given {
            Given::Anchored {
                line,
                span,
                anchor,
                radius,
            } => {
                let solution = line
                    .solve(span, height, None)
                    .map_err(|e| self.line_error(e, &segments_key))?;
                (line, span, anchor + on_the_seabed, None, radius, solution)
            }
            Given::Paper {
                segments,
                force,
                degrees,
            } => {
                let mut initial = initial_configuration(
                    &segments,
                    force.value,
                    degrees.to_radians(),
                    height,
                    self.stretch(),
                )
                .map_err(|e| self.line_error(e, &segments_key))?;
                initial.line = initial
                    .line
                    .with_strain_limit(self.m().maximum_strain)
                    .map_err(|e| self.line_error(e, &segments_key))?;
                let span = initial.span;
                let horizontal = Vector3::new(fairlead.position.x, fairlead.position.y, 0.0);
                let anchor = match &fairlead.radius {
                    // As the paper's cases were built (their bits).
                    Some(radius) => radial * (radius.value + span),
                    None => horizontal + radial * span,
                };
                let radius = match &fairlead.radius {
                    Some(r) => r.value + span,
                    None => anchor.norm(),
                };
                let line = initial.line.clone();
                let solution = initial.solution.clone();
                (
                    line,
                    span,
                    anchor + on_the_seabed,
                    Some(initial),
                    radius,
                    solution,
                )
            }
        };
        let moored = MooredLine {
            line: line.clone(),
            fairlead: fairlead.position,
            anchor,
        };
        Ok((
            LineSetup {
                line,
                span,
                height,
                anchor_radius,
                initial,
                solution,
            },
            moored,
        ))
    }

    /// The model of the segments' stretch (`mooring.stretch`).
    fn stretch(&self) -> StretchModel {
        match self.m().stretch {
            StretchSpec::Exact => StretchModel::Exact,
            StretchSpec::Paper => StretchModel::Paper,
        }
    }

    /// A line too short for its anchor (even stretched to the strain limit) or so long that it
    /// would pile up on the seabed beyond it (slack).
    fn check_reach(
        &self,
        line: &Line,
        span: f64,
        height: f64,
        anchor_key: &str,
        segments_key: &str,
    ) -> Result<(), SimError> {
        let length = line.total_length();
        let chord = span.hypot(height);
        let reach = length * (1.0 + line.strain_limit());
        if reach <= chord {
            return Err(SimError::stated(
                segments_key,
                format!(
                    "the line's length {} m is too short to reach its anchor ({anchor_key}), {} m \
                     away ({} m horizontally, {} m down), even stretched to the strain limit \
                     (mooring.maximum_strain = {})",
                    shown(length),
                    shown(chord),
                    shown(span),
                    shown(height),
                    shown(line.strain_limit())
                ),
                vec![
                    anchor_key.to_owned(),
                    "mooring.maximum_strain".to_owned(),
                    "site.water_depth".to_owned(),
                ],
            ));
        }
        // Without buoys (which may lift a part of the line into an arch) a line no shorter
        // than the span plus the height has no taut equilibrium on a frictionless seabed.
        if length >= span + height && line.points().iter().all(|p| !p.is_buoy()) {
            return Err(SimError::stated(
                segments_key,
                format!(
                    "the line's length {} m is at least the span {} m plus the fairlead height {} \
                     m: it would pile up on the seabed beyond its anchor with no horizontal force \
                     (slack); shorten it or move the anchor ({anchor_key}) out",
                    shown(length),
                    shown(span),
                    shown(height)
                ),
                vec![anchor_key.to_owned(), "site.water_depth".to_owned()],
            ));
        }
        Ok(())
    }

    /// A mooring error of this line with the case keys it concerns.
    fn line_error(&self, error: MooringError, segments_key: &str) -> SimError {
        match error {
            // The line's net weight (the only input error about its points as a whole).
            MooringError::InvalidInput {
                field: "points",
                value,
                ..
            } => {
                let key = self
                    .pick("points", |l| &l.points, &self.m().points)
                    .map_or_else(|| "mooring.points".to_owned(), |k| k.key);
                SimError::stated(
                    key,
                    format!(
                        "the buoys outweigh the line: its net weight in water, segments and \
                         points, is {} N, so it would float to the surface",
                        shown(value)
                    ),
                    vec![segments_key.to_owned(), "site.water_density".to_owned()],
                )
            }
            MooringError::BuoyNotSuspended { ref point, .. } => {
                let key = self
                    .pick("points", |l| &l.points, &self.m().points)
                    .and_then(|k| {
                        k.value
                            .iter()
                            .position(|p| &p.name == point)
                            .map(|i| format!("{}[{i}].volume", k.key))
                    })
                    .unwrap_or_else(|| "mooring.points".to_owned());
                SimError::invalid_input(key, "see below", error.to_string(), &[])
            }
            // A segment that the paper's H0 (or the anchor's distance) stretches past the strain
            // limit: its axial stiffness is too low for the line's tension.
            MooringError::Overstretched { ref segment, .. } => {
                let found = self
                    .pick("segments", |l| &l.segments, &self.m().segments)
                    .and_then(|k| {
                        let index = k.value.iter().position(|s| &s.name == segment)?;
                        Some((index, k.value[index].axial_stiffness?))
                    });
                match found {
                    Some((index, stiffness)) => SimError::invalid_input(
                        format!("{segments_key}[{index}].axial_stiffness"),
                        stiffness,
                        error.to_string(),
                        &["mooring.maximum_strain"],
                    ),
                    None => SimError::from(error),
                }
            }
            // H0 and the fairlead angle that no line of these segments reaches the fairlead with.
            MooringError::NoInitialConfiguration { .. } => {
                match self.pick(
                    "initial_horizontal_force",
                    |l| &l.initial_horizontal_force,
                    &self.m().initial_horizontal_force,
                ) {
                    Some(force) => SimError::invalid_input(
                        force.key,
                        force.value,
                        error.to_string(),
                        &["mooring.fairlead_angle", "mooring.fairlead_angle_from"],
                    ),
                    None => SimError::from(error),
                }
            }
            // Identical lines (`headings`) fail together; a line of its own is named.
            other if self.own.is_none() => SimError::from(other),
            other => SimError::from(MooringError::InLine {
                line: self.index,
                source: Box::new(other),
            }),
        }
    }
}

/// One point of `[[mooring.points]]` (`here` its key), after checking it against the points
/// before it (`earlier`) and the line's segments (with their key).
fn point(
    p: &PointSpec,
    here: &str,
    earlier: &[PointSpec],
    (segments, segments_key): (&[Segment], &str),
    site: &crate::spec::SiteSpec,
) -> Result<Point, SimError> {
    if let Some(other) = earlier.iter().position(|e| e.name == p.name) {
        let points_key = here.rsplit_once('[').map_or(here, |(key, _)| key);
        return Err(SimError::stated(
            format!("{here}.name"),
            format!(
                "duplicate name \"{}\": {points_key}[{other}] has it too",
                p.name
            ),
            Vec::new(),
        ));
    }
    let after = segments.iter().position(|s| s.name == p.after);
    let after = match after {
        Some(after) if after + 1 < segments.len() => after,
        Some(_) => {
            return Err(SimError::stated(
                format!("{here}.after"),
                format!(
                    "\"{}\" is the line's last segment: a point sits at a connection between two \
                     segments",
                    p.after
                ),
                vec![segments_key.to_owned()],
            ));
        }
        None => {
            let names: Vec<&str> = segments.iter().map(|s| s.name.as_str()).collect();
            return Err(SimError::stated(
                format!("{here}.after"),
                format!(
                    "\"{}\" is not one of the line's segments ({segments_key}: {})",
                    p.after,
                    names.join(", ")
                ),
                vec![segments_key.to_owned()],
            ));
        }
    };
    let weight = (p.mass - site.water_density * p.volume) * site.gravity;
    if weight == 0.0 {
        return Err(SimError::stated(
            format!("{here}.mass"),
            format!(
                "equals site.water_density x volume ({} m3): the point has no net weight, \
                 neither a clump nor a buoy",
                shown(p.volume)
            ),
            vec![format!("{here}.volume"), "site.water_density".to_owned()],
        ));
    }
    Ok(Point {
        name: p.name.clone(),
        after,
        weight,
    })
}

#[cfg(test)]
mod tests;
