//! Hull geometry: a stack of cylinders and cone frustums, from the keel up.
//!
//! Heights `zeta` are measured along the hull axis from the keel (m). A section's diameter
//! varies linearly from `bottom_diameter` to `top_diameter`, so its cross-section area
//! `A(zeta) = pi D(zeta)^2 / 4` is quadratic in `zeta`; the integrals below (volume, centroid,
//! moments) are polynomials of degree at most 5 in `zeta` per section and are evaluated
//! exactly by 3-point Gauss-Legendre quadrature.

use std::f64::consts::PI;

use crate::error::{HydroError, at_least, positive, strictly_between};

/// One axisymmetric section of the hull: a cylinder when both diameters are equal, else a cone
/// frustum. Lengths and diameters in m; the Morison coefficients are dimensionless.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// Length along the hull axis (m).
    pub length: f64,
    /// Diameter at the section's lower end (m).
    pub bottom_diameter: f64,
    /// Diameter at the section's upper end (m).
    pub top_diameter: f64,
    /// Morison drag coefficient `Cd` (-).
    pub drag_coefficient: f64,
    /// Morison inertia coefficient `Cm = 1 + Ca` (-): 1 for the Froude-Krylov part plus the
    /// added-mass coefficient `Ca`.
    pub inertia_coefficient: f64,
}

impl Section {
    /// A cylinder of `length` (m) and `diameter` (m) with Morison coefficients `Cd`, `Cm`.
    #[must_use]
    pub fn cylinder(
        length: f64,
        diameter: f64,
        drag_coefficient: f64,
        inertia_coefficient: f64,
    ) -> Self {
        Self {
            length,
            bottom_diameter: diameter,
            top_diameter: diameter,
            drag_coefficient,
            inertia_coefficient,
        }
    }

    /// Diameter (m) at `height` (m) above the section's lower end (linear in height).
    #[must_use]
    pub fn diameter_at(&self, height: f64) -> f64 {
        self.bottom_diameter + (self.top_diameter - self.bottom_diameter) * (height / self.length)
    }

    fn validate(&self, index: usize) -> Result<(), HydroError> {
        let name = |field: &str| format!("sections[{index}].{field}");
        positive(name("length"), self.length)?;
        positive(name("bottom_diameter"), self.bottom_diameter)?;
        positive(name("top_diameter"), self.top_diameter)?;
        at_least(name("drag_coefficient"), self.drag_coefficient, 0.0)?;
        // Cm < 1 would be a negative added mass: an indefinite mass matrix.
        at_least(name("inertia_coefficient"), self.inertia_coefficient, 1.0)?;
        Ok(())
    }
}

/// Cross-section area `pi D^2 / 4` (m^2) of a circle of diameter `D` (m).
#[must_use]
pub fn circle_area(diameter: f64) -> f64 {
    0.25 * PI * diameter * diameter
}

/// A node of the Morison integration along the hull axis ([`Hull::nodes`]): `int f dzeta` is
/// `sum weight f(height)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisNode {
    /// Height above the keel (m).
    pub height: f64,
    /// Quadrature weight (m).
    pub weight: f64,
    /// Diameter at the node (m).
    pub diameter: f64,
    /// The section the node lies in (its Morison coefficients).
    pub section: Section,
}

/// The composite Simpson rule on `[lower, lower + intervals spacing]`: the nodes
/// `lower + j spacing`, `j = 0..=intervals` (`intervals` even), with the weights
/// `spacing / 3 (1, 4, 2, 4, ..., 2, 4, 1)`; for a smooth `f` the sum exceeds the integral by
/// `(upper - lower) spacing^4 f^(4)(xi) / 180` at some `xi` of the interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Simpson {
    pub lower: f64,
    pub spacing: f64,
    pub intervals: usize,
}

impl Simpson {
    /// `intervals` (even, at least 2) intervals over `[lower, upper]`.
    pub fn new(lower: f64, upper: f64, intervals: usize) -> Self {
        debug_assert!(intervals >= 2 && intervals.is_multiple_of(2));
        Self {
            lower,
            spacing: (upper - lower) / intervals as f64,
            intervals,
        }
    }

    /// Height of node `j` (m).
    pub fn position(&self, j: usize) -> f64 {
        self.lower + self.spacing * j as f64
    }

    /// Weight of node `j` (m).
    pub fn weight(&self, j: usize) -> f64 {
        let third = self.spacing / 3.0;
        if j == 0 || j == self.intervals {
            third
        } else if j % 2 == 1 {
            4.0 * third
        } else {
            2.0 * third
        }
    }
}

/// The validated hull: sections from the keel up, the draft and the height of the CG.
#[derive(Clone, Debug, PartialEq)]
pub struct Hull {
    sections: Vec<Section>,
    /// Height of each section's lower end above the keel (m).
    bottoms: Vec<f64>,
    height: f64,
    draft: f64,
    cg_above_keel: f64,
}

impl Hull {
    /// The hull of `sections` (from the keel up) floating upright at `draft` (m), with its
    /// centre of gravity `cg_above_keel` (m) above the keel on the axis.
    ///
    /// # Errors
    /// [`HydroError::NoSections`]; [`HydroError::NotPositive`] for a length or diameter;
    /// [`HydroError::BelowMinimum`] for `Cd < 0` or `Cm < 1`; [`HydroError::OutOfRange`] for a
    /// draft or CG height outside `(0, total height)`. Each names the field, e.g.
    /// `sections[2].top_diameter`.
    pub fn new(sections: Vec<Section>, draft: f64, cg_above_keel: f64) -> Result<Self, HydroError> {
        if sections.is_empty() {
            return Err(HydroError::NoSections);
        }
        let mut bottoms = Vec::with_capacity(sections.len());
        let mut height = 0.0;
        for (index, section) in sections.iter().enumerate() {
            section.validate(index)?;
            bottoms.push(height);
            height += section.length;
        }
        strictly_between("draft", draft, 0.0, height)?;
        strictly_between("cg_above_keel", cg_above_keel, 0.0, height)?;
        Ok(Self {
            sections,
            bottoms,
            height,
            draft,
            cg_above_keel,
        })
    }

    /// The sections, from the keel up.
    #[must_use]
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }

    /// Height above the keel of each section's lower end (m).
    #[must_use]
    pub fn section_bottoms(&self) -> &[f64] {
        &self.bottoms
    }

    /// Total height of the hull, keel to top (m).
    #[must_use]
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Draft: depth of the keel below the still water level at rest (m).
    #[must_use]
    pub fn draft(&self) -> f64 {
        self.draft
    }

    /// Height of the centre of gravity above the keel (m).
    #[must_use]
    pub fn cg_above_keel(&self) -> f64 {
        self.cg_above_keel
    }

    /// Reference height of the CG in the global frame, `z_G = -draft + cg_above_keel` (m).
    #[must_use]
    pub fn cg_elevation(&self) -> f64 {
        self.cg_above_keel - self.draft
    }

    /// Diameter of the keel face (m).
    #[must_use]
    pub fn keel_diameter(&self) -> f64 {
        self.sections[0].bottom_diameter
    }

    /// Diameter (m) at `height` (m) above the keel, `None` outside the hull. At a section
    /// boundary the lower section's top diameter is returned.
    #[must_use]
    pub fn diameter_at(&self, height: f64) -> Option<f64> {
        if !(0.0..=self.height).contains(&height) {
            return None;
        }
        let (bottom, section) = self
            .bottoms
            .iter()
            .zip(&self.sections)
            .find(|(bottom, section)| height <= *bottom + section.length)?;
        Some(section.diameter_at(height - bottom))
    }

    /// The Morison model's integration nodes from the keel up to `top` (m above the keel,
    /// clipped to the hull): `count` intervals shared among the sections in proportion to their
    /// lengths (at least one each, each share rounded up to an even number), each section's
    /// wetted part integrated by the composite Simpson rule on its own (the diameter and the
    /// coefficients may jump between sections).
    #[must_use]
    pub fn nodes(&self, count: usize, top: f64) -> Vec<AxisNode> {
        let lengths: Vec<f64> = self.sections.iter().map(|s| s.length).collect();
        let top = top.clamp(0.0, self.height);
        let mut nodes = Vec::new();
        for ((&bottom, section), intervals) in self
            .bottoms
            .iter()
            .zip(&self.sections)
            .zip(section_intervals(&lengths, count))
        {
            let upper = top.min(bottom + section.length);
            if upper <= bottom {
                break;
            }
            let rule = Simpson::new(bottom, upper, intervals);
            nodes.extend((0..=intervals).map(|j| {
                let height = rule.position(j);
                AxisNode {
                    height,
                    weight: rule.weight(j),
                    diameter: section.diameter_at(height - bottom),
                    section: *section,
                }
            }));
        }
        nodes
    }

    /// `int_from^to f(zeta, section, D(zeta)) dzeta` over the hull between heights `from` and
    /// `to` (m above the keel, clipped to the hull), exact for integrands polynomial of degree
    /// at most 5 within each section.
    pub(crate) fn integrate(
        &self,
        from: f64,
        to: f64,
        f: impl Fn(f64, &Section, f64) -> f64,
    ) -> f64 {
        // 3-point Gauss-Legendre nodes on [-1, 1] and weights.
        const NODES: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
        const WEIGHTS: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        let mut total = 0.0;
        for (bottom, section) in self.bottoms.iter().zip(&self.sections) {
            let lower = from.max(*bottom);
            let upper = to.min(bottom + section.length);
            if upper <= lower {
                continue;
            }
            let (middle, half) = (0.5 * (upper + lower), 0.5 * (upper - lower));
            for (node, weight) in NODES.iter().zip(WEIGHTS) {
                let zeta = middle + half * node;
                total += weight * half * f(zeta, section, section.diameter_at(zeta - bottom));
            }
        }
        total
    }

    /// Total volume of the hull, keel to top (m^3).
    #[must_use]
    pub fn volume(&self) -> f64 {
        self.integrate(0.0, self.height, |_, _, d| circle_area(d))
    }

    /// Submerged (displaced) volume of the upright hull at its draft (m^3).
    #[must_use]
    pub fn submerged_volume(&self) -> f64 {
        self.integrate(0.0, self.draft, |_, _, d| circle_area(d))
    }

    /// Height of the centre of buoyancy above the keel, the centroid of the submerged volume (m).
    #[must_use]
    pub fn centre_of_buoyancy_above_keel(&self) -> f64 {
        self.integrate(0.0, self.draft, |zeta, _, d| zeta * circle_area(d))
            / self.submerged_volume()
    }

    /// Diameter of the hull at the still water line (m).
    #[must_use]
    pub fn waterline_diameter(&self) -> f64 {
        // The draft lies strictly inside the hull (validated), so the lookup succeeds.
        self.diameter_at(self.draft).unwrap_or(0.0)
    }

    /// Waterplane area `A_wp = pi D_wl^2 / 4` (m^2).
    #[must_use]
    pub fn waterplane_area(&self) -> f64 {
        circle_area(self.waterline_diameter())
    }

    /// Second moment of the waterplane area about a horizontal diameter,
    /// `I_wp = pi D_wl^4 / 64` (m^4).
    #[must_use]
    pub fn waterplane_inertia(&self) -> f64 {
        let d = self.waterline_diameter();
        PI * d.powi(4) / 64.0
    }
}

/// Simpson intervals per section: `total` shared in proportion to the sections' lengths
/// (largest remainder, at least one each), each share rounded up to an even number.
pub(crate) fn section_intervals(lengths: &[f64], total: usize) -> Vec<usize> {
    allocate_strips(lengths, total)
        .into_iter()
        .map(|count| count + count % 2)
        .collect()
}

/// Shares of `total` in proportion to `lengths` (largest remainder), at least one each.
pub(crate) fn allocate_strips(lengths: &[f64], total: usize) -> Vec<usize> {
    let height: f64 = lengths.iter().sum();
    let ideal: Vec<f64> = lengths.iter().map(|l| total as f64 * l / height).collect();
    let mut counts: Vec<usize> = ideal.iter().map(|x| (x.floor() as usize).max(1)).collect();
    let shortfall = |counts: &[usize], i: usize| ideal[i] - counts[i] as f64;
    let mut assigned: usize = counts.iter().sum();
    while assigned < total {
        let i = (0..counts.len())
            .max_by(|&a, &b| shortfall(&counts, a).total_cmp(&shortfall(&counts, b)))
            .unwrap_or(0);
        counts[i] += 1;
        assigned += 1;
    }
    while assigned > total {
        let Some(i) = (0..counts.len())
            .filter(|&i| counts[i] > 1)
            .min_by(|&a, &b| shortfall(&counts, a).total_cmp(&shortfall(&counts, b)))
        else {
            break;
        };
        counts[i] -= 1;
        assigned -= 1;
    }
    counts
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn frustum(length: f64, bottom: f64, top: f64) -> Section {
        Section {
            length,
            bottom_diameter: bottom,
            top_diameter: top,
            drag_coefficient: 1.0,
            inertia_coefficient: 2.0,
        }
    }

    #[test]
    fn uniform_cylinder_closed_forms() {
        let (d, draft) = (40.52, 198.14);
        let hull = Hull::new(vec![Section::cylinder(216.4, d, 1.0, 2.0)], draft, 92.4).unwrap();
        let area = PI * d * d / 4.0;
        assert_relative_eq!(hull.submerged_volume(), area * draft, max_relative = 1e-14);
        assert_relative_eq!(hull.volume(), area * 216.4, max_relative = 1e-14);
        assert_relative_eq!(
            hull.centre_of_buoyancy_above_keel(),
            draft / 2.0,
            max_relative = 1e-14
        );
        assert_relative_eq!(hull.waterplane_area(), area, max_relative = 1e-15);
        assert_relative_eq!(
            hull.waterplane_inertia(),
            PI * d.powi(4) / 64.0,
            max_relative = 1e-15
        );
        assert_relative_eq!(hull.cg_elevation(), 92.4 - 198.14, max_relative = 1e-15);
    }

    /// Keel cylinder 10 m x 12 m, a 20 m frustum from 12 m to 6 m, a 15 m cylinder of 6 m with
    /// drag coefficient `top_cd`; draft 20 m, CG 12 m above the keel.
    fn stepped_hull(top_cd: f64) -> Hull {
        Hull::new(
            vec![
                Section::cylinder(10.0, 12.0, 1.0, 2.0),
                frustum(20.0, 12.0, 6.0),
                Section::cylinder(15.0, 6.0, top_cd, 2.0),
            ],
            20.0,
            12.0,
        )
        .unwrap()
    }

    #[test]
    fn frustum_cut_by_the_waterline_matches_the_cone_formulas() {
        // The frustum is cut at mid height.
        let hull = stepped_hull(1.0);
        // The wetted part of the frustum: 10 m from D = 12 m to D = 9 m.
        let (r1, r2, l) = (6.0_f64, 4.5_f64, 10.0);
        let cone = PI * l * (r1 * r1 + r1 * r2 + r2 * r2) / 3.0;
        let cone_centroid =
            l * (r1 * r1 + 2.0 * r1 * r2 + 3.0 * r2 * r2) / (4.0 * (r1 * r1 + r1 * r2 + r2 * r2));
        let cylinder = PI * 36.0 * 10.0;
        let volume = cylinder + cone;
        assert_relative_eq!(hull.submerged_volume(), volume, max_relative = 1e-14);
        let centroid = (cylinder * 5.0 + cone * (10.0 + cone_centroid)) / volume;
        assert_relative_eq!(
            hull.centre_of_buoyancy_above_keel(),
            centroid,
            max_relative = 1e-14
        );
        assert_relative_eq!(hull.waterline_diameter(), 9.0, max_relative = 1e-15);
        assert_eq!(hull.diameter_at(30.0), Some(6.0));
        assert_eq!(hull.diameter_at(10.0), Some(12.0));
        assert_eq!(hull.diameter_at(-0.1), None);
        assert_eq!(hull.diameter_at(45.1), None);
        assert_eq!(hull.section_bottoms(), &[0.0, 10.0, 30.0]);
    }

    #[test]
    fn nodes_integrate_each_wetted_section_by_simpsons_rule() {
        let hull = stepped_hull(0.5);
        // 4 intervals over sections of 10, 20 and 15 m: 0.89, 1.78 and 1.33 ideal, so 1, 2, 1
        // (largest remainder), each rounded up to 2; the top section wetted up to 40 m.
        let nodes = hull.nodes(4, 40.0);
        let heights: Vec<f64> = nodes.iter().map(|n| n.height).collect();
        let want = [0.0, 5.0, 10.0, 10.0, 20.0, 30.0, 30.0, 35.0, 40.0];
        assert_eq!(heights.len(), want.len());
        for (height, want) in heights.iter().zip(want) {
            assert_relative_eq!(*height, want, epsilon = 1e-12);
        }
        let weights: Vec<f64> = nodes.iter().map(|n| n.weight).collect();
        for (weight, want) in weights
            .iter()
            .zip([5.0, 20.0, 5.0, 10.0, 40.0, 10.0, 5.0, 20.0, 5.0])
        {
            assert_relative_eq!(*weight, want / 3.0, epsilon = 1e-12);
        }
        assert_relative_eq!(nodes[4].diameter, 9.0);
        assert_eq!(nodes[6].section.drag_coefficient, 0.5);
        // Exact for the frustum's volume (a quadratic in the height) and for a cubic.
        let volume = |nodes: &[AxisNode]| -> f64 {
            nodes
                .iter()
                .map(|n| n.weight * circle_area(n.diameter))
                .sum()
        };
        assert_relative_eq!(
            volume(&nodes[3..6]),
            PI * 20.0 * (36.0 + 18.0 + 9.0) / 3.0,
            max_relative = 1e-14
        );
        let cubic: f64 = nodes[..3].iter().map(|n| n.weight * n.height.powi(3)).sum();
        assert_relative_eq!(cubic, 1e4 / 4.0, max_relative = 1e-14);
        // A quartic is not exact: the error is (b - a) h^4 f^(4) / 180 = 10 * 5^4 * 24 / 180.
        let quartic: f64 = nodes[..3].iter().map(|n| n.weight * n.height.powi(4)).sum();
        assert_relative_eq!(
            quartic - 1e5 / 5.0,
            10.0 * 625.0 * 24.0 / 180.0,
            max_relative = 1e-12
        );
        assert!(hull.nodes(40, -1.0).is_empty());
        // Cut by the top at 25 m, the frustum's two intervals span its wetted 15 m.
        let cut = hull.nodes(4, 25.0);
        assert_eq!(cut.len(), 6);
        assert_relative_eq!(cut[4].height, 17.5, epsilon = 1e-12);
        assert_relative_eq!(cut[5].height, 25.0, epsilon = 1e-12);
    }

    #[test]
    fn paper_spar_centre_of_buoyancy_is_6_67_m_above_the_cg() {
        let hull = Hull::new(
            vec![Section::cylinder(216.4, 40.52, 1.0, 2.0)],
            198.14,
            92.4,
        )
        .unwrap();
        assert_relative_eq!(
            hull.centre_of_buoyancy_above_keel() - hull.cg_above_keel(),
            6.67,
            epsilon = 1e-12
        );
    }

    #[test]
    fn invalid_hulls_name_the_field_and_value() {
        let good = Section::cylinder(10.0, 5.0, 1.0, 2.0);
        let cases: Vec<(Vec<Section>, f64, f64, &str)> = vec![
            (
                vec![good, good, frustum(5.0, 5.0, -1.0)],
                5.0,
                5.0,
                "sections[2].top_diameter",
            ),
            (vec![frustum(0.0, 5.0, 5.0)], 5.0, 5.0, "sections[0].length"),
            (
                vec![frustum(f64::INFINITY, 5.0, 5.0)],
                5.0,
                5.0,
                "sections[0].length",
            ),
            (
                vec![good, frustum(5.0, f64::NAN, 5.0)],
                5.0,
                5.0,
                "sections[1].bottom_diameter",
            ),
            (
                vec![Section::cylinder(10.0, 5.0, -0.1, 2.0)],
                5.0,
                5.0,
                "sections[0].drag_coefficient",
            ),
            (
                vec![Section::cylinder(10.0, 5.0, 1.0, 0.5)],
                5.0,
                5.0,
                "sections[0].inertia_coefficient",
            ),
            (vec![good], 10.0, 5.0, "draft"),
            (vec![good], 0.0, 5.0, "draft"),
            (vec![good], 5.0, 10.5, "cg_above_keel"),
        ];
        for (sections, draft, cg, name) in cases {
            let error = Hull::new(sections, draft, cg).unwrap_err();
            let field = match &error {
                HydroError::NotPositive { field, .. }
                | HydroError::BelowMinimum { field, .. }
                | HydroError::OutOfRange { field, .. } => field.clone(),
                other => panic!("unexpected error {other:?}"),
            };
            assert_eq!(field, name, "{error}");
            assert!(error.to_string().starts_with(name));
        }
        assert_eq!(Hull::new(vec![], 1.0, 1.0), Err(HydroError::NoSections));
        let message = Hull::new(vec![good], 12.0, 5.0).unwrap_err().to_string();
        assert!(
            message.contains("12") && message.contains("draft"),
            "{message}"
        );
    }
}
