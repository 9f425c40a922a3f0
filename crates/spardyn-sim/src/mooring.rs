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

/// The finite, positive value of a key.
fn positive(keyed: &Keyed<f64>) -> Result<f64, SimError> {
    if keyed.value.is_finite() && keyed.value > 0.0 {
        Ok(keyed.value)
    } else {
        Err(invalid(
            &keyed.key,
            keyed.value,
            "must be finite and positive",
        ))
    }
}

/// The case's lines at the zero pose and the mooring system built on them.
pub(crate) fn build_mooring(
    spec: &CaseSpec,
    hull: &Hull,
) -> Result<(Vec<LineSetup>, MooringSystem), SimError> {
    let m = &spec.mooring;
    let count = match (&m.headings, m.lines.is_empty()) {
        (Some(_), false) => {
            return Err(invalid(
                "mooring.headings",
                m.headings.as_ref().map_or(0, Vec::len),
                "give either mooring.headings or [[mooring.lines]], not both",
            ));
        }
        (Some(headings), true) => headings.len(),
        (None, false) => m.lines.len(),
        (None, true) => {
            return Err(invalid(
                "mooring.headings",
                "missing",
                "required unless [[mooring.lines]] is given",
            ));
        }
    };
    if count == 0 {
        return Err(invalid("mooring.headings", 0, "needs at least one line"));
    }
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
    Coordinates([f64; 2]),
}

/// Where a line's fairlead is (body frame, from the CG) and the key that set its depth.
struct Fairlead {
    position: Vector3<f64>,
    /// Depth below the still-water level at the zero pose (m).
    depth: f64,
    /// The key its depth came from.
    key: String,
    /// Its radius from the axis, when given as one (with its key).
    radius: Option<Keyed<f64>>,
}

impl LineKeys<'_> {
    fn m(&self) -> &crate::spec::MooringSpec {
        &self.spec.mooring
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
                let here = format!("mooring.lines[{}]", self.index);
                match (line.heading, line.anchor) {
                    (Some(_), Some(_)) => {
                        return Err(invalid(
                            &format!("{here}.heading"),
                            line.heading.unwrap_or_default(),
                            format!("give either {here}.heading or {here}.anchor, not both"),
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
                        return Err(invalid(
                            &format!("{here}.heading"),
                            "missing",
                            format!("each line needs a heading or an anchor ({here}.anchor)"),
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
        let here = format!("mooring.lines[{}]", self.index);
        if let Some([x, y, z]) = self.own.and_then(|l| l.fairlead) {
            let own = self.own.into_iter();
            for (name, given) in own.flat_map(|l| {
                [
                    ("fairlead_radius", l.fairlead_radius.is_some()),
                    ("fairlead_above_cg", l.fairlead_above_cg.is_some()),
                    ("fairlead_depth", l.fairlead_depth.is_some()),
                ]
            }) {
                if given {
                    return Err(invalid(
                        &format!("{here}.{name}"),
                        "given",
                        format!("{here}.fairlead gives the fairlead already: leave it out"),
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
                invalid(
                    "mooring.fairlead_radius",
                    "missing",
                    "required (or a line's own fairlead = [x, y, z])",
                )
            })?;
        if !(radius.value.is_finite() && radius.value >= 0.0) {
            return Err(invalid(
                &radius.key,
                radius.value,
                "must be finite and non-negative",
            ));
        }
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
                    return Err(invalid(
                        &format!("{prefix}.fairlead_depth"),
                        depth.unwrap_or_default(),
                        format!(
                            "give either {prefix}.fairlead_above_cg or {prefix}.fairlead_depth, not both"
                        ),
                    ));
                }
                (Some(above), None) => {
                    vertical = Some((
                        above,
                        cg_depth - above,
                        format!("{prefix}.fairlead_above_cg"),
                    ));
                }
                (None, Some(depth)) => {
                    vertical = Some((cg_depth - depth, depth, format!("{prefix}.fairlead_depth")));
                }
                (None, None) => continue,
            }
            break;
        }
        let Some((above_cg, depth, key)) = vertical else {
            return Err(invalid(
                "mooring.fairlead_above_cg",
                "missing",
                "give mooring.fairlead_above_cg or mooring.fairlead_depth",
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
            radius: Some(radius),
        })
    }

    fn segments(&self) -> Result<(Vec<SegmentSpec>, String), SimError> {
        self.pick("segments", |l| &l.segments, &self.m().segments)
            .map(|k| (k.value, k.key))
            .filter(|(segments, _)| !segments.is_empty())
            .ok_or_else(|| {
                invalid(
                    "mooring.segments",
                    "missing",
                    "a line needs at least one segment ([[mooring.segments]])",
                )
            })
    }

    /// The line's segments with the keys checked; `derived_first`: the paper's way, whose
    /// first length is left out.
    fn line_segments(
        &self,
        specs: &[SegmentSpec],
        key: &str,
        derived_first: bool,
    ) -> Result<Vec<Segment>, SimError> {
        let mut segments = Vec::with_capacity(specs.len());
        for (index, s) in specs.iter().enumerate() {
            let here = format!("{key}[{index}]");
            if let Some(earlier) = specs[..index].iter().position(|e| e.name == s.name) {
                return Err(invalid(
                    &format!("{here}.name"),
                    s.name.as_str(),
                    format!("is the name of {key}[{earlier}] too: segment names must be unique"),
                ));
            }
            let length = match (s.length, derived_first && index == 0) {
                (Some(length), true) => {
                    return Err(invalid(
                        &format!("{here}.length"),
                        length,
                        "is derived from the initial configuration (initial_horizontal_force and \
                         fairlead_angle, paper section 6): leave it out, or give the anchor \
                         (mooring.anchor_radius) instead of H0 and the angle",
                    ));
                }
                // The unknown of the initial configuration (a placeholder).
                (None, true) => 1.0,
                (Some(length), false) => length,
                (None, false) => {
                    return Err(invalid(
                        &format!("{here}.length"),
                        "missing",
                        if derived_first {
                            "only the first segment's length is derived"
                        } else {
                            "every segment's length is needed where the anchor is given"
                        },
                    ));
                }
            };
            for (name, value) in [
                ("length", length),
                ("weight_per_length", s.weight_per_length),
                ("axial_stiffness", s.axial_stiffness),
            ] {
                positive(&Keyed {
                    key: format!("{here}.{name}"),
                    value,
                })?;
            }
            segments.push(Segment {
                name: s.name.clone(),
                length,
                weight_per_length: s.weight_per_length,
                axial_stiffness: s.axial_stiffness,
                diameter: s.diameter,
                maximum_tension: s.maximum_tension,
            });
        }
        Ok(segments)
    }

    /// The line's points, their net weights `(m - rho v) g` (N).
    fn points(&self, segments: &[Segment]) -> Result<(Vec<Point>, Option<String>), SimError> {
        let Some(points) = self.pick("points", |l| &l.points, &self.m().points) else {
            return Ok((Vec::new(), None));
        };
        let site = &self.spec.site;
        let mut built = Vec::with_capacity(points.value.len());
        for (index, p) in points.value.iter().enumerate() {
            let here = format!("{}[{index}]", points.key);
            built.push(point(p, &here, &points.value[..index], segments, site)?);
        }
        Ok((built, Some(points.key)))
    }

    /// How the line is given. A line's own keys decide before `[mooring]`'s: a line giving its
    /// anchor (`anchor` or `anchor_radius`) is anchored even where `[mooring]` has H0 and the
    /// angle, and one giving H0 or the angle takes the paper's way; at one level, both ways at
    /// once are an error.
    fn way(&self) -> Result<Way, SimError> {
        let m = self.m();
        let here = format!("mooring.lines[{}]", self.index);
        let levels = [
            self.own.map(|l| {
                (
                    l.anchor
                        .map(|xy| (AnchorGiven::Coordinates(xy), format!("{here}.anchor"))),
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
            let radius = radius.map(|value| {
                let key = format!("{prefix}.anchor_radius");
                (
                    AnchorGiven::Radius(Keyed {
                        key: key.clone(),
                        value,
                    }),
                    key,
                )
            });
            let anchor = match (coordinates, radius) {
                (Some((_, key)), Some((_, radius_key))) => {
                    return Err(invalid(
                        &radius_key,
                        "given",
                        format!("{key} gives the anchor already: give one of them"),
                    ));
                }
                (one, other) => one.or(other),
            };
            match (anchor, paper) {
                (Some((_, key)), Some(paper_key)) => {
                    return Err(invalid(
                        &format!("{prefix}.{paper_key}"),
                        "given",
                        format!(
                            "the anchor is given too ({key}): a line is given either by every \
                             segment's length and its anchor, or the paper's way by \
                             initial_horizontal_force and fairlead_angle, not both"
                        ),
                    ));
                }
                (Some((given, _)), None) => return Ok(Way::Anchored(given)),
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
                        (None, _) => Err(invalid(
                            "mooring.initial_horizontal_force",
                            "missing",
                            "goes with fairlead_angle (the paper's initial configuration)",
                        )),
                        (_, None) => Err(invalid(
                            "mooring.fairlead_angle",
                            "missing",
                            "goes with initial_horizontal_force (the paper's initial \
                             configuration)",
                        )),
                    };
                }
                (None, None) => {}
            }
        }
        Err(invalid(
            "mooring.anchor_radius",
            "missing",
            "give the anchor (mooring.anchor_radius, or a line's anchor or anchor_radius) with \
             every segment's length, or mooring.initial_horizontal_force and \
             mooring.fairlead_angle (the paper's way)",
        ))
    }

    fn build(&self, cg_depth: f64, seabed_z: f64) -> Result<(LineSetup, MooredLine), SimError> {
        let m = self.m();
        let water_depth = self.spec.site.water_depth;
        let heading = self.heading()?;
        let fairlead = self.fairlead(heading, cg_depth)?;
        if !(fairlead.depth > 0.0 && fairlead.depth < water_depth) {
            let where_ = if fairlead.depth <= 0.0 {
                "at or above the water"
            } else {
                "at or below the seabed"
            };
            return Err(SimError::invalid_input(
                fairlead.key.as_str(),
                fairlead.depth,
                format!(
                    "puts the fairlead {where_}: its depth below the still water must be \
                     between 0 and site.water_depth = {} m (the value shown is the depth)",
                    shown(water_depth)
                ),
                &["site.water_depth", "spar.draft", "spar.cg_above_keel"],
            ));
        }
        let height = water_depth - fairlead.depth;
        let way = self.way()?;
        let (specs, segments_key) = self.segments()?;
        let stretch = match m.stretch {
            StretchSpec::Exact => StretchModel::Exact,
            StretchSpec::Paper => StretchModel::Paper,
        };
        let (sin, cos) = heading.sin_cos();
        let radial = Vector3::new(cos, sin, 0.0);
        let horizontal = Vector3::new(fairlead.position.x, fairlead.position.y, 0.0);
        let (line, span, anchor, initial, anchor_radius) = if let Way::Anchored(given) = way {
            let segments = self.line_segments(&specs, &segments_key, false)?;
            let (points, _) = self.points(&segments)?;
            let (anchor, anchor_key, radius) = match given {
                AnchorGiven::Radius(r) => {
                    let radius = positive(&r)?;
                    (radial * radius, r.key, radius)
                }
                AnchorGiven::Coordinates([x, y]) => {
                    let key = format!("mooring.lines[{}].anchor", self.index);
                    if !(x.is_finite() && y.is_finite()) {
                        return Err(invalid(
                            &key,
                            format!("[{}, {}]", shown(x), shown(y)).as_str(),
                            "must be finite",
                        ));
                    }
                    (Vector3::new(x, y, 0.0), key, x.hypot(y))
                }
            };
            let fairlead_radius = horizontal.norm();
            if radius <= fairlead_radius {
                let fairlead_key = fairlead
                    .radius
                    .as_ref()
                    .map_or(fairlead.key.clone(), |k| k.key.clone());
                return Err(invalid(
                    &anchor_key,
                    radius,
                    format!(
                        "puts the anchor {} m from the axis, inside the fairlead's radius {} m \
                         ({fairlead_key}): the anchor must lie beyond the fairlead",
                        shown(radius),
                        shown(fairlead_radius)
                    ),
                ));
            }
            let span = (anchor - horizontal).norm();
            let line = Line::with_points(segments, points, stretch)
                .and_then(|line| line.with_strain_limit(m.maximum_strain))
                .map_err(|e| self.line_error(e, &segments_key))?;
            self.check_reach(&line, span, height, &anchor_key, &segments_key)?;
            (line, span, anchor + Vector3::z() * seabed_z, None, radius)
        } else {
            let Way::Paper { force, angle } = way else {
                unreachable!("the other way is handled above")
            };
            if let (_, Some(key)) = self.points(&[])? {
                return Err(invalid(
                    &key,
                    "given",
                    "points need every segment's length and the anchor (mooring.anchor_radius), \
                     not the paper's initial configuration",
                ));
            }
            let segments = self.line_segments(&specs, &segments_key, true)?;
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
            let mut initial = initial_configuration(
                &segments,
                force.value,
                degrees.to_radians(),
                height,
                stretch,
            )
            .map_err(|e| self.line_error(e, &segments_key))?;
            initial.line = initial
                .line
                .with_strain_limit(m.maximum_strain)
                .map_err(|e| self.line_error(e, &segments_key))?;
            let span = initial.span;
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
            (
                line,
                span,
                anchor + Vector3::z() * seabed_z,
                Some(initial),
                radius,
            )
        };
        let solution = match &initial {
            Some(i) => i.solution.clone(),
            None => line
                .solve(span, height, None)
                .map_err(|e| self.line_error(e, &segments_key))?,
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
            return Err(SimError::invalid_input(
                segments_key,
                length,
                format!(
                    "is the line's length (m): too short to reach its anchor ({anchor_key}), {} m away \
                     ({} m horizontally, {} m down), even stretched to the strain limit \
                     (mooring.maximum_strain = {})",
                    shown(chord),
                    shown(span),
                    shown(height),
                    shown(line.strain_limit())
                ),
                &["mooring.maximum_strain", "site.water_depth"],
            ));
        }
        // Without buoys (which may lift a part of the line into an arch) a line no shorter
        // than the span plus the height has no taut equilibrium on a frictionless seabed.
        if length >= span + height && line.points().iter().all(|p| !p.is_buoy()) {
            return Err(SimError::invalid_input(
                segments_key,
                length,
                format!(
                    "is the line's length (m): at least the span {} m plus the fairlead height \
                     {} m, so it would pile up on the seabed beyond its anchor with no \
                     horizontal force (slack); shorten it or move the anchor out ({anchor_key})",
                    shown(span),
                    shown(height)
                ),
                &["site.water_depth"],
            ));
        }
        Ok(())
    }

    /// A mooring error of this line with the case keys it concerns.
    fn line_error(&self, error: MooringError, segments_key: &str) -> SimError {
        match error {
            MooringError::InvalidInput {
                field: "points",
                value,
                reason,
            } => {
                let key = self
                    .pick("points", |l| &l.points, &self.m().points)
                    .map_or_else(|| "mooring.points".to_owned(), |k| k.key);
                SimError::invalid_input(
                    key,
                    value,
                    format!("{reason} (with the segments of {segments_key})"),
                    &[],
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
                        Some((index, k.value[index].axial_stiffness))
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
/// before it (`earlier`) and the line's segments.
fn point(
    p: &PointSpec,
    here: &str,
    earlier: &[PointSpec],
    segments: &[Segment],
    site: &crate::spec::SiteSpec,
) -> Result<Point, SimError> {
    if earlier.iter().any(|e| e.name == p.name) {
        return Err(invalid(
            &format!("{here}.name"),
            p.name.as_str(),
            "is another point's name too: point names must be unique",
        ));
    }
    let after = segments.iter().position(|s| s.name == p.after);
    let after = match after {
        Some(after) if after + 1 < segments.len() => after,
        Some(_) => {
            return Err(invalid(
                &format!("{here}.after"),
                p.after.as_str(),
                "is the last segment: a point sits at a connection between two segments",
            ));
        }
        None => {
            return Err(invalid(
                &format!("{here}.after"),
                p.after.as_str(),
                "is not the name of one of the line's segments",
            ));
        }
    };
    for (name, value) in [("mass", p.mass), ("volume", p.volume)] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(invalid(
                &format!("{here}.{name}"),
                value,
                "must be finite and non-negative",
            ));
        }
    }
    let weight = (p.mass - site.water_density * p.volume) * site.gravity;
    if weight == 0.0 {
        return Err(SimError::invalid_input(
            format!("{here}.mass"),
            p.mass,
            format!(
                "equals the water density x the volume ({} m3): the point has no net weight, \
                 neither a clump nor a buoy",
                shown(p.volume)
            ),
            &["site.water_density"],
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
