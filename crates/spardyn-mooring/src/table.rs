//! Tabulated line response: the exact solution of a [`Line`] on a square grid of
//! `(span, height)` nodes, interpolated between them by bicubic Hermite patches.
//!
//! A time-domain run solves every line at every load evaluation, a few hundred nanoseconds
//! each even from a warm start; the fairleads, though, sweep only a small region of the
//! `(span, height)` plane, so the same answers to a stated accuracy come from a table filled
//! lazily over that region. Each node holds `f`, `df/dspan`, `df/dheight` and
//! `d2f/(dspan dheight)` of `f = H` and `f = V`: the first three from the exact solve and its
//! analytic stiffness, the cross derivative from the stiffness at `height +/- 1 cm` (central
//! difference, error about `1e-4 f''''` in N/m^2). On a cell of side `h`, with local
//! coordinates `u = (span - x_i) / h`, `w = (height - z_j) / h` in `[0, 1]`,
//!
//! ```text
//! f(u, w) = [1 u u^2 u^3] A G A^T [1 w w^2 w^3]^T,    A = [ 1  0  0  0 ]
//!                                                           [ 0  0  1  0 ]
//!                                                           [-3  3 -2 -1 ]
//!                                                           [ 2 -2  1  1 ]
//! G = [ f00      f01      h fz00    h fz01   ]   (first index: span node,
//!     [ f10      f11      h fz10    h fz11   ]    second: height node)
//!     [ h fx00   h fx01   h^2 fxz00 h^2 fxz01]
//!     [ h fx10   h fx11   h^2 fxz10 h^2 fxz11]
//! ```
//!
//! which matches the four nodes' values and derivatives, so the interpolant is C1 across cells
//! and its stiffness is the exact derivative of its force (Newton on it converges as on the
//! exact line). The error is `O(h^4)` where the line stays in one regime; where the touchdown
//! crosses from one segment to the next, or the line lifts off the seabed, the exact response
//! is only C1 and the patch error is `O(h^2)`. Each cell is therefore accepted only if its four
//! nodes and its centre are in the same regime and, at its centre, the patch's `(H, V)` put
//! the line's fairlead within `tolerance` (m) of the centre (one closure evaluation: the
//! position error of the tabulated force, independent of the stiffness' magnitude) and its
//! stiffness is within `1e-4` (relative to its largest entry) of the exact one there. A cell
//! that fails is solved exactly at every evaluation, as is one whose nodes cannot be solved.
//!
//! Nodes are solved from the line's cold guess, so a table's entries depend only on the line
//! and the node, not on the order in which the run visits them: results are reproducible.

use std::collections::HashMap;

use nalgebra::{Matrix2, Matrix4, Vector2};
use spardyn_isa::{MulAdd, multiversion};

use crate::catenary::closure;
use crate::error::MooringError;
use crate::line::{Equilibrium, Line, Regime};

/// Grid and acceptance test of a [`LineTable`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableSettings {
    /// Node spacing in span and height (m).
    pub spacing: f64,
    /// Largest fairlead position error (m) of a patch's forces at its cell's centre.
    pub tolerance: f64,
}

impl Default for TableSettings {
    /// 0.5 m cells, accepted to 1e-6 m.
    fn default() -> Self {
        Self {
            spacing: 0.5,
            tolerance: 1e-6,
        }
    }
}

impl TableSettings {
    /// `InvalidInput` for the first setting that is not finite and positive.
    pub(crate) fn validate(&self) -> Result<(), MooringError> {
        for (field, value) in [
            ("table_spacing", self.spacing),
            ("table_tolerance", self.tolerance),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(MooringError::InvalidInput {
                    field,
                    value,
                    reason: "must be finite and positive",
                });
            }
        }
        Ok(())
    }
}

/// Relative stiffness error a patch may have at its cell's centre.
const STIFFNESS_TOLERANCE: f64 = 1e-4;
/// Height step of the cross derivative's central difference (m).
const CROSS_STEP: f64 = 0.01;

/// `f`, `df/dspan`, `df/dheight`, `d2f/(dspan dheight)` at a node, for `f = H` and `f = V`.
#[derive(Clone, Copy, Debug)]
struct Node {
    values: [[f64; 4]; 2],
    regime: Regime,
}

/// The interpolant of one cell: `f(u, w) = p(u)^T C p(w)` for `H` and `V`, laid out for
/// [`evaluate_patch`]: `lanes[i][j] = [C_H[i][j], C_H[i][j], C_V[i][j], C_V[i][j]]`, one lane
/// for each product of a force with `p(u)` or `p'(u)`.
#[derive(Clone, Copy, Debug)]
struct Patch {
    lanes: [[PatchLanes; 4]; 4],
    /// `1 / h` (1/m), `h` the cell's side.
    inverse_side: f64,
    regime: Regime,
}

/// The lanes of [`Patch`]: `(H, p(u))`, `(H, p'(u))`, `(V, p(u))`, `(V, p'(u))`.
type PatchLanes = [f64; 4];

/// How a cell is evaluated.
// Most cells are patches: boxing them would add an indirection to every evaluation.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug)]
enum Cell {
    Patch(Patch),
    /// Failed its check: evaluated by its four children, a level deeper.
    Refine,
    /// Failed its check at the deepest level, or has an unsolvable node: solve exactly.
    Solve,
}

/// Levels of refinement: cells of side `spacing / 2^level` for `level < LEVELS`.
const LEVELS: u32 = 5;

/// `(level, span index, height index)` of a cell or a node.
type Key = (u32, i64, i64);

/// The lazily filled table of one line (see the module docs).
#[derive(Clone, Debug)]
pub struct LineTable {
    settings: TableSettings,
    /// `2^level / spacing` (1/m) for each level.
    cells_per_metre: [f64; LEVELS as usize],
    /// Nodes by their coarsest key (a node of level `l` at even indices is one of `l - 1`).
    nodes: HashMap<Key, Option<Node>>,
    cells: HashMap<Key, Cell>,
    /// The last leaf cell used: consecutive evaluations of a run mostly fall in it.
    last: Option<(Key, Cell)>,
}

impl LineTable {
    /// An empty table.
    #[must_use]
    pub fn new(settings: TableSettings) -> Self {
        Self {
            settings,
            cells_per_metre: std::array::from_fn(|level| {
                f64::from(1_u32 << level) / settings.spacing
            }),
            nodes: HashMap::new(),
            cells: HashMap::new(),
            last: None,
        }
    }

    fn side(&self, level: u32) -> f64 {
        self.settings.spacing / f64::from(1_u32 << level)
    }

    /// [`Line::equilibrium`] of `line` from the table, written into `slot`: interpolated where
    /// a cell passed its check, solved where none did, from the solution `slot` holds (the
    /// line's last, `None` for a cold start). `line` must be the line the table was made for.
    /// The tension limits are checked as for a solve, and on an error `slot` is left as it
    /// was; `iterations` is 0 and `residual` the tolerance for an interpolated answer, which
    /// is built in `slot` rather than moved there (a copy the caller's reads waited on).
    // Always: in both of the mooring's evaluations (with and without the tangent); out of
    // line, a paper-A run took 1.7 % more instructions.
    #[inline(always)]
    pub fn equilibrium<'s>(
        &mut self,
        line: &Line,
        span: f64,
        height: f64,
        slot: &'s mut Option<Equilibrium>,
    ) -> Result<&'s Equilibrium, MooringError> {
        let guess = |slot: &Option<Equilibrium>| slot.as_ref().map(|e| e.predict(span, height));
        // Coordinates in cells of `level` and the cell they fall in (non-negative below, so
        // the truncating cast is the floor, without baseline x86-64's `floor` call). The scales
        // are read in place: a copy of them per call was ten moves.
        let locate = |cells_per_metre: &[f64; LEVELS as usize], level: u32| {
            let cells_per_metre = cells_per_metre[level as usize];
            let (u, w) = (span * cells_per_metre, height * cells_per_metre);
            ((u, w), (level, u as i64, w as i64))
        };
        let ((u, w), _) = locate(&self.cells_per_metre, LEVELS - 1);
        // Off the table (and NaN): the solver gives the answer or says what is wrong.
        if !((0.0..1e15).contains(&u) && (0.0..1e15).contains(&w)) {
            return Ok(slot.insert(line.equilibrium(span, height, guess(slot))?));
        }
        let cached = self.last.as_ref().and_then(|(key, _)| {
            let (local, found) = locate(&self.cells_per_metre, key.0);
            (found == *key).then_some(local)
        });
        let (u, w) = match cached {
            Some(local) => local,
            None => {
                let mut level = 0;
                loop {
                    let (local, key) = locate(&self.cells_per_metre, level);
                    match self.cell(line, key) {
                        Cell::Refine => level += 1,
                        cell => {
                            self.last = Some((key, cell));
                            break local;
                        }
                    }
                }
            }
        };
        let Some((key, cell)) = &self.last else {
            unreachable!("set above")
        };
        match cell {
            // `last` never holds a `Refine` (the search above descends through them).
            Cell::Refine | Cell::Solve => {
                Ok(slot.insert(line.equilibrium(span, height, guess(slot))?))
            }
            Cell::Patch(patch) => {
                let (forces, stiffness) = patch.evaluate(u - key.1 as f64, w - key.2 as f64);
                line.check_tensions(span, height, forces.x, forces.y)?;
                Ok(slot.insert(Equilibrium {
                    span,
                    height,
                    horizontal_force: forces.x,
                    vertical_force: forces.y,
                    stiffness,
                    regime: patch.regime,
                    iterations: 0,
                    residual: self.settings.tolerance,
                }))
            }
        }
    }

    fn cell(&mut self, line: &Line, key: Key) -> Cell {
        if let Some(cell) = self.cells.get(&key) {
            return *cell;
        }
        let (level, i, j) = key;
        let corners = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
            .map(|(a, b)| self.node(line, (level, a, b)));
        let refine_or_solve = if level + 1 < LEVELS {
            Cell::Refine
        } else {
            Cell::Solve
        };
        let cell = match corners {
            [Some(n00), Some(n10), Some(n01), Some(n11)] => {
                match Patch::new([[n00, n01], [n10, n11]], self.side(level)) {
                    Some(patch)
                        if patch.passes_check(line, key, self.side(level), &self.settings) =>
                    {
                        Cell::Patch(patch)
                    }
                    _ => refine_or_solve,
                }
            }
            _ => Cell::Solve,
        };
        self.cells.insert(key, cell);
        cell
    }

    /// The node `key`, its derivatives scaled to the side of the cells of `key`'s level.
    fn node(&mut self, line: &Line, key: Key) -> Option<Node> {
        let (mut level, mut i, mut j) = key;
        while level > 0 && i % 2 == 0 && j % 2 == 0 {
            (level, i, j) = (level - 1, i / 2, j / 2);
        }
        let h = self.side(level);
        let node = *self
            .nodes
            .entry((level, i, j))
            .or_insert_with(|| solve_node(line, i as f64 * h, j as f64 * h, h));
        // Rescale the derivatives from the coarsest level's side to the asked one's.
        let ratio = f64::from(1_u32 << (key.0 - level));
        node.map(|n| n.rescaled(1.0 / ratio))
    }
}

impl Node {
    /// The same node with its derivatives scaled for cells `factor` times the side.
    fn rescaled(self, factor: f64) -> Self {
        let scale =
            |[f, fx, fz, fxz]: [f64; 4]| [f, factor * fx, factor * fz, factor * factor * fxz];
        Self {
            values: self.values.map(scale),
            regime: self.regime,
        }
    }
}

/// The node at `(span, height)`, its derivatives scaled to the cell side `h`
/// (`[f, h fx, h fz, h^2 fxz]`); `None` where the line or its neighbours 1 cm above and
/// below cannot be solved.
fn solve_node(line: &Line, span: f64, height: f64, h: f64) -> Option<Node> {
    let e = line.equilibrium(span, height, None).ok()?;
    let above = line.equilibrium(span, height + CROSS_STEP, None).ok()?;
    let below = line.equilibrium(span, height - CROSS_STEP, None).ok()?;
    let cross = (above.stiffness - below.stiffness) / (2.0 * CROSS_STEP);
    let k = e.stiffness;
    let scaled =
        |f: f64, row: usize| [f, h * k[(row, 0)], h * k[(row, 1)], h * h * cross[(row, 0)]];
    Some(Node {
        values: [scaled(e.horizontal_force, 0), scaled(e.vertical_force, 1)],
        regime: e.regime,
    })
}

impl Patch {
    /// The patch through `nodes[span node][height node]` of a cell of side `h` (m), `None`
    /// unless all four are in the same regime.
    fn new(nodes: [[Node; 2]; 2], h: f64) -> Option<Self> {
        let regime = nodes[0][0].regime;
        if nodes.iter().flatten().any(|n| n.regime != regime) {
            return None;
        }
        #[rustfmt::skip]
        let A = Matrix4::new(
            1.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.0,
            -3.0, 3.0, -2.0, -1.0,
            2.0, -2.0, 1.0, 1.0,
        );
        let [H, V] = [0, 1].map(|f| {
            let v = |a: usize, b: usize, k: usize| nodes[a][b].values[f][k];
            #[rustfmt::skip]
            let G = Matrix4::new(
                v(0, 0, 0), v(0, 1, 0), v(0, 0, 2), v(0, 1, 2),
                v(1, 0, 0), v(1, 1, 0), v(1, 0, 2), v(1, 1, 2),
                v(0, 0, 1), v(0, 1, 1), v(0, 0, 3), v(0, 1, 3),
                v(1, 0, 1), v(1, 1, 1), v(1, 0, 3), v(1, 1, 3),
            );
            A * G * A.transpose()
        });
        let lanes = std::array::from_fn(|i| {
            std::array::from_fn(|j| [H[(i, j)], H[(i, j)], V[(i, j)], V[(i, j)]])
        });
        Some(Self {
            lanes,
            inverse_side: 1.0 / h,
            regime,
        })
    }

    /// `(H, V)` (N) and `d(H, V)/d(span, height)` (N/m) at the local coordinates `(u, w)`.
    #[inline]
    fn evaluate(&self, u: f64, w: f64) -> (Vector2<f64>, Matrix2<f64>) {
        let [value, height] = evaluate_patch(&self.lanes, u, w, self.inverse_side);
        (
            Vector2::new(value[0], value[2]),
            Matrix2::new(value[1], height[0], value[3], height[2]),
        )
    }

    /// The check of the module docs at the centre of the cell `key`: same regime, fairlead
    /// position error within the tolerance, stiffness within [`STIFFNESS_TOLERANCE`].
    fn passes_check(&self, line: &Line, key: Key, h: f64, settings: &TableSettings) -> bool {
        let (span, height) = ((key.1 as f64 + 0.5) * h, (key.2 as f64 + 0.5) * h);
        let (forces, stiffness) = self.evaluate(0.5, 0.5);
        if forces.x.is_nan() || forces.x <= 0.0 {
            return false;
        }
        let c = closure(
            line.segments(),
            line.point_loads(),
            line.elasticity(),
            forces.x,
            forces.y,
        );
        let regime = c.regime;
        let position_error = (c.x - span).abs().max((c.z - height).abs());
        let exact = c.jacobian.try_inverse();
        regime == self.regime
            && position_error <= settings.tolerance
            && exact.is_some_and(|k| (stiffness - k).amax() <= STIFFNESS_TOLERANCE * k.amax())
    }
}

/// `r_j = sum_i P_i C_ij`, lane by lane ([`evaluate_patch`]).
#[inline(always)]
fn patch_row<M: MulAdd>(lanes: &[[PatchLanes; 4]; 4], p: &[PatchLanes; 4], j: usize) -> PatchLanes {
    let mut row = lanes[0][j];
    for l in 0..4 {
        row[l] *= p[0][l];
        for i in 1..4 {
            row[l] = M::mul_add(lanes[i][j][l], p[i][l], row[l]);
        }
    }
    row
}

multiversion! {
    /// `p(u)^T C p(w)` and its derivatives for `H` and `V` from [`Patch::lanes`]: with
    /// `P_i = [p_i(u), p_i'(u)/h, p_i(u), p_i'(u)/h]` and `r_j = sum_i P_i C_ij` (lane by lane),
    /// `[H, dH/dspan, V, dV/dspan] = sum_j r_j p_j(w)` and `[dH/dheight, -, dV/dheight, -] =
    /// sum_j r_j p_j'(w)/h`, both by Horner's rule in `w`.
    fn evaluate_patch<M>(
        lanes: &[[PatchLanes; 4]; 4],
        u: f64,
        w: f64,
        inverse_side: f64,
    ) -> [PatchLanes; 2] {
        let d = inverse_side;
        let (u2, du) = (u * u, u * d);
        let p = [
            [1.0, 0.0, 1.0, 0.0],
            [u, d, u, d],
            [u2, 2.0 * du, u2, 2.0 * du],
            [u2 * u, 3.0 * u * du, u2 * u, 3.0 * u * du],
        ];
        // Each row made whole (an array zeroed and then filled was a `memset` call), without
        // a closure (`multiversion!`).
        let r = [
            patch_row::<M>(lanes, &p, 0),
            patch_row::<M>(lanes, &p, 1),
            patch_row::<M>(lanes, &p, 2),
            patch_row::<M>(lanes, &p, 3),
        ];
        let mut value = [0.0; 4];
        let mut height = [0.0; 4];
        for l in 0..4 {
            value[l] = M::mul_add(M::mul_add(M::mul_add(r[3][l], w, r[2][l]), w, r[1][l]), w, r[0][l]);
            let slope = M::mul_add(M::mul_add(3.0 * r[3][l], w, 2.0 * r[2][l]), w, r[1][l]);
            height[l] = slope * d;
        }
        [value, height]
    }
}

#[cfg(test)]
mod tests;
