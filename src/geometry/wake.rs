//! The flat wake behind the trailing edge (docs/method.md §2).
//!
//! One strip per spanwise wing strip, in the wing plane z = 0, `rows` values of Δφ per
//! strip (the unknowns of the discrete-time model), δ = wake length / rows apart. Each
//! strip leaves its own trailing edge: its edges start at the trailing-edge nodes
//! x_TE(y_j) of the strip edges (one x for a straight trailing edge, a line of them for
//! a swept or tapered wing, docs/method.md §2.1) and run downstream in x, so that every
//! row of a strip is the same streamwise distance behind its edge and the Kelvin shift
//! (row k at step n + 1 holds row k − 1 at step n) convects it by δ = UΔt. How
//! the values are spread along the strip is the wake model:
//!
//! * [`WakeModel::Constant`]: row r is a constant-strength panel; rows 1.. are δ long,
//!   row 0 (the one the Kutta condition feeds) is `first_row`·δ long (Katz & Plotkin's
//!   0.2–0.3 UΔt rule for the latest shed panel); with `first_row` = 1 the paper's wake
//!   (docs/method.md §2 says why it is not the default).
//! * [`WakeModel::Linear`]: Δφ varies linearly between nodes at x = rδ behind the
//!   trailing edge (node 0 is the Kutta value at the edge) and falls linearly to zero
//!   over the last δ. The shed vorticity is then a sheet of piecewise-constant strength
//!   instead of point vortices δ apart, so trailing-edge panels much smaller than δ do
//!   not see the discreteness of the wake. It is realised with constant-strength
//!   sub-panels, graded from the trailing-edge panel's size near the edge, each
//!   weighting the two nodes of its interval by the hat functions at its midpoint.
//!
//! Either way the influence of value r is a column of D, so the algebra of the
//! discrete-time model is the same.
//!
//! The steady wake's tail ([`tail_elements`]): in steady flow every value of a strip is
//! its circulation Γ_j, and the truncated sheet ends where the last value falls to zero,
//! leaving a starting vortex Γ_j at the wake's end whose upwash is a steady lift loss
//! (2.7 % at aspect ratio 20 for 10 chords). The steady problem adds the rest of the sheet
//! at Γ_j, to [`TAIL_END`] chords: the linear model's last interval's missing part (the
//! hat function of a node R that is not there) and one panel beyond (docs/method.md §2).

use super::{Panel, Vec3};

pub use crate::config::WakeModel;

/// Geometry of the wake rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WakeLayout {
    /// Spacing δ of the values (UΔt of the discrete-time model), in mesh units.
    pub delta: f64,
    /// Length of row 0 as a fraction of δ (constant model).
    pub first_row: f64,
    /// Number of values per strip.
    pub rows: usize,
    /// The wake model.
    pub model: WakeModel,
    /// Chordwise size of the trailing-edge panels: the first sub-panel of the linear
    /// model is no larger.
    pub edge_size: f64,
}

/// Where the steady wake's tail ends, in chords behind the trailing edge: its end's
/// vortex induces ~c²/x² of the wake's own upwash at the wing, 10⁻⁸ at 10⁴ chords.
pub const TAIL_END: f64 = 1e4;

/// One constant-strength panel of the wake and the values it carries.
#[derive(Debug, Clone, PartialEq)]
pub struct WakeElement {
    /// The panel.
    pub panel: Panel,
    /// (wake unknown index, weight): the panel's strength is Σ weight·Δφ.
    pub weights: Vec<(usize, f64)>,
}

impl WakeLayout {
    /// Streamwise offsets of the row edges of the constant model: 0, first·δ, …
    pub fn row_edges(&self) -> Vec<f64> {
        let mut edges = Vec::with_capacity(self.rows + 1);
        edges.push(0.0);
        for r in 0..self.rows {
            let len = if r == 0 { self.first_row * self.delta } else { self.delta };
            edges.push(edges[r] + len);
        }
        edges
    }

    /// Constant-strength elements per wake strip: the influence stage evaluates each
    /// against every body panel ([`crate::resources`] counts them). Strip 0's extra cuts
    /// along a body's side line are not counted (a few per row at most).
    pub fn elements_per_strip(&self) -> usize {
        match self.model {
            WakeModel::Constant => self.rows,
            WakeModel::Linear => {
                // Beyond two chords an interval is one sub-panel: no need to build it.
                let graded = ((4.0 / self.delta).floor() as usize + 1).min(self.rows);
                (0..graded).map(|r| self.linear_subdivision(r).len() - 1).sum::<usize>() + (self.rows - graded)
            }
        }
    }

    /// Constant-strength elements per strip of the steady tail ([`tail_elements`]; strip
    /// 0's cuts on a body not counted, as in [`WakeLayout::elements_per_strip`]).
    pub fn tail_elements_per_strip(&self) -> usize {
        match self.model {
            WakeModel::Constant => 1,
            WakeModel::Linear => self.linear_subdivision(self.rows.saturating_sub(1)).len(),
        }
    }

    /// Sub-panel edges of the linear model within interval r ([rδ, (r+1)δ]), as
    /// fractions of the interval. The local size is h(x) = min(h_TE + 0.3 x, δ/2): it
    /// starts at the trailing-edge panel's size and grows by ~30 % per sub-panel, so the
    /// count is logarithmic in δ/h_TE; beyond two chords (x > 4b) an interval is one
    /// sub-panel.
    fn linear_subdivision(&self, r: usize) -> Vec<f64> {
        let d = self.delta;
        let x0 = r as f64 * d;
        if x0 > 4.0 {
            return vec![0.0, 1.0];
        }
        let mut edges = vec![0.0];
        let mut x = x0;
        loop {
            let h = (self.edge_size + 0.3 * x).min(0.5 * d).max(1e-6 * d);
            // Merge a remainder shorter than half a step into the last sub-panel.
            if x + 1.5 * h >= x0 + d {
                edges.push(1.0);
                return edges;
            }
            x += h;
            edges.push((x - x0) / d);
        }
    }
}

/// The inner edge of wake strip 0 where it runs along a body: the body's side line
/// (x, y) from the trailing edge to the tail, then y = 0 on the symmetry plane (where
/// the edge's vortex and its mirror image cancel). `None` is the straight edge at
/// y = strip_edges[0].
pub type RootEdge<'a> = Option<&'a [[f64; 2]]>;

/// y of strip 0's inner edge at x.
fn inner_y(root: RootEdge, y0: f64, x: f64) -> f64 {
    let Some(line) = root else { return y0 };
    match line.iter().position(|p| p[0] >= x) {
        None => line.last().map_or(y0, |p| p[1]),
        Some(0) => line[0][1],
        Some(k) if line[k][0] == x => line[k][1],
        Some(k) => {
            let (a, b) = (line[k - 1], line[k]);
            a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0])
        }
    }
}

/// The streamwise cuts of the row [o0, o1] behind the trailing edge for strip j, as
/// (x on the inner edge, x on the outer edge): the row's ends, and for strip 0 on a body
/// the root edge's nodes in between (the outer edge shifted by the same amount), so that
/// its inner edge follows the body's side line exactly through the body's own nodes.
fn cuts(root: RootEdge, x_te: &[f64], j: usize, o0: f64, o1: f64) -> Vec<[f64; 2]> {
    let (x0, x1) = (x_te[j] + o0, x_te[j] + o1);
    let mut out = vec![[x0, x_te[j + 1] + o0]];
    if let (Some(line), 0) = (root, j) {
        let shift = x_te[1] - x_te[0];
        out.extend(line.iter().map(|p| p[0]).filter(|&x| x > x0 + 1e-12 && x < x1 - 1e-12).map(|x| [x, x + shift]));
    }
    out.push([x1, x_te[j + 1] + o1]);
    out
}

/// The wake row panels (row-major: index = row · strips + strip) behind the trailing
/// edge, whose node at strip edge y_j is at x = `x_te[j]`, z = 0; with the constant
/// model these are the elements. Strip 0's panels are drawn with their inner edge
/// straight between the row's ends.
pub fn flat_wake(x_te: &[f64], strip_edges: &[f64], layout: &WakeLayout, root: RootEdge) -> Vec<Panel> {
    let strips = strip_edges.len() - 1;
    let xs: Vec<f64> = match layout.model {
        WakeModel::Constant => layout.row_edges(),
        // Display panels centred on the nodes (row 0 from the edge to δ/2).
        WakeModel::Linear => {
            let mut e = vec![0.0];
            e.extend((0..layout.rows).map(|r| (r as f64 + 0.5) * layout.delta));
            e
        }
    };
    let mut panels = Vec::with_capacity(strips * layout.rows);
    for r in 0..layout.rows {
        for j in 0..strips {
            let c = [[x_te[j] + xs[r], x_te[j + 1] + xs[r]], [x_te[j] + xs[r + 1], x_te[j + 1] + xs[r + 1]]];
            panels.push(strip_panel(root, strip_edges, j, c[0], c[1]));
        }
    }
    panels
}

/// The panel of strip j between the cuts `from` and `to` ((inner x, outer x) each, as
/// from [`cuts`]): between its edges y_j and y_{j+1}, strip 0's inner edge on the root
/// edge.
fn strip_panel(root: RootEdge, strip_edges: &[f64], j: usize, from: [f64; 2], to: [f64; 2]) -> Panel {
    let inner = if j == 0 {
        [inner_y(root, strip_edges[0], from[0]), inner_y(root, strip_edges[0], to[0])]
    } else {
        [strip_edges[j]; 2]
    };
    let y1 = strip_edges[j + 1];
    // Normal +z: a panel's doublet strength is the jump φ(above) − φ(below).
    Panel::new([
        Vec3::new(from[0], inner[0], 0.0),
        Vec3::new(to[0], inner[1], 0.0),
        Vec3::new(to[1], y1, 0.0),
        Vec3::new(from[1], y1, 0.0),
    ])
}

/// The constant-strength elements that make up the wake, with their weights; the
/// trailing edge as in [`flat_wake`]. Strip 0 is cut at the root edge's nodes (each
/// piece weighted at its own midpoint).
pub fn wake_elements(x_te: &[f64], strip_edges: &[f64], layout: &WakeLayout, root: RootEdge) -> Vec<WakeElement> {
    let strips = strip_edges.len() - 1;
    let mut out = Vec::new();
    match layout.model {
        WakeModel::Constant => {
            let edges = layout.row_edges();
            for r in 0..layout.rows {
                for j in 0..strips {
                    let c = cuts(root, x_te, j, edges[r], edges[r + 1]);
                    for w in c.windows(2) {
                        out.push(WakeElement {
                            panel: strip_panel(root, strip_edges, j, w[0], w[1]),
                            weights: vec![(r * strips + j, 1.0)],
                        });
                    }
                }
            }
        }
        WakeModel::Linear => {
            let d = layout.delta;
            for r in 0..layout.rows {
                let edges = layout.linear_subdivision(r);
                for q in 0..edges.len() - 1 {
                    let (o0, o1) = ((r as f64 + edges[q]) * d, (r as f64 + edges[q + 1]) * d);
                    for j in 0..strips {
                        let c = cuts(root, x_te, j, o0, o1);
                        for w in c.windows(2) {
                            // Hat-function weights at the piece's midpoint.
                            let s = if c.len() == 2 {
                                0.5 * (edges[q] + edges[q + 1])
                            } else {
                                (0.5 * (w[0][0] + w[1][0]) - x_te[j]) / d - r as f64
                            };
                            let mut weights = vec![(r * strips + j, 1.0 - s)];
                            if r + 1 < layout.rows {
                                weights.push(((r + 1) * strips + j, s));
                            }
                            out.push(WakeElement { panel: strip_panel(root, strip_edges, j, w[0], w[1]), weights });
                        }
                    }
                }
            }
        }
    }
    out
}

/// The steady wake's tail (module docs): constant-strength elements whose weights
/// `(j, w)` name the strip j whose circulation they carry, from where each strip's last
/// value starts to fall (the constant model: its last row's end) to [`TAIL_END`] chords.
/// With the truncated wake's columns summed per strip they make the steady wake of
/// infinite length: Σ_r D_r + D_tail.
pub fn tail_elements(x_te: &[f64], strip_edges: &[f64], layout: &WakeLayout, root: RootEdge) -> Vec<WakeElement> {
    let strips = strip_edges.len() - 1;
    let mut out = Vec::new();
    let mut push = |o0: f64, o1: f64, weight: &dyn Fn(usize, [f64; 2], f64) -> f64| {
        for j in 0..strips {
            let c = cuts(root, x_te, j, o0, o1);
            for w in c.windows(2) {
                let weight = weight(j, [w[0][0], w[1][0]], c.len() as f64);
                out.push(WakeElement {
                    panel: strip_panel(root, strip_edges, j, w[0], w[1]),
                    weights: vec![(j, weight)],
                });
            }
        }
    };
    let end = match layout.model {
        WakeModel::Constant => layout.row_edges()[layout.rows],
        WakeModel::Linear => {
            // The last interval carries node R − 1's hat (1 − s); the tail adds s.
            let (d, r) = (layout.delta, layout.rows.saturating_sub(1));
            let edges = layout.linear_subdivision(r);
            for q in 0..edges.len() - 1 {
                let (e0, e1) = (edges[q], edges[q + 1]);
                push((r as f64 + e0) * d, (r as f64 + e1) * d, &|j, x, pieces| {
                    if pieces == 2.0 {
                        0.5 * (e0 + e1)
                    } else {
                        (0.5 * (x[0] + x[1]) - x_te[j]) / d - r as f64
                    }
                });
            }
            layout.rows as f64 * d
        }
    };
    push(end, TAIL_END * super::CHORD, &|_, _, _| 1.0);
    out
}
