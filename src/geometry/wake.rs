//! The flat wake behind the trailing edge (DESIGN.md §2).
//!
//! One strip per spanwise wing strip, in the wing plane z = 0, `rows` rows downstream.
//! Rows 1.. are δ long (δ = wake length / rows, the convective step Δt·U of the
//! discrete-time model); row 0, the one the Kutta condition feeds, is `first_row`·δ long
//! (Katz & Plotkin's 0.2–0.3 UΔt rule for the latest shed panel).

use super::{Panel, Vec3};

/// Geometry of the wake rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WakeLayout {
    /// Row length δ of rows 1.., in the mesh's length unit.
    pub delta: f64,
    /// Length of row 0 as a fraction of δ.
    pub first_row: f64,
    /// Number of rows.
    pub rows: usize,
}

impl WakeLayout {
    /// Streamwise offsets of the row edges from the trailing edge: 0, first·δ, first·δ + δ, …
    pub fn row_edges(&self) -> Vec<f64> {
        let mut edges = Vec::with_capacity(self.rows + 1);
        edges.push(0.0);
        for r in 0..self.rows {
            let len = if r == 0 { self.first_row * self.delta } else { self.delta };
            edges.push(edges[r] + len);
        }
        edges
    }
}

/// Wake panels, row-major (index = row · strips + strip), behind a straight trailing
/// edge at x = `x_te`, z = 0 with strip edges `strip_edges` (root to tip). Normals +z,
/// so a panel's doublet strength is the jump φ(above) − φ(below).
pub fn flat_wake(x_te: f64, strip_edges: &[f64], layout: &WakeLayout) -> Vec<Panel> {
    let strips = strip_edges.len() - 1;
    let xs = layout.row_edges();
    let mut panels = Vec::with_capacity(strips * layout.rows);
    for r in 0..layout.rows {
        let (x0, x1) = (x_te + xs[r], x_te + xs[r + 1]);
        for j in 0..strips {
            let (y0, y1) = (strip_edges[j], strip_edges[j + 1]);
            panels.push(Panel::new([
                Vec3::new(x0, y0, 0.0),
                Vec3::new(x1, y0, 0.0),
                Vec3::new(x1, y1, 0.0),
                Vec3::new(x0, y1, 0.0),
            ]));
        }
    }
    panels
}
