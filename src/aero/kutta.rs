//! The Kutta condition (docs/method.md §3.2).
//!
//! The first wake row of strip j carries the potential jump of the two trailing-edge
//! panels of strip j at the same time level: Δφ_j = φ_upper(j) − φ_lower(j). The jump
//! operator K (n_s × n_B) has a +1 and a −1 per row; it is kept sparse.

use faer::Mat;

use crate::geometry::TrailingEdge;

/// The jump operator K of the trailing edge.
#[derive(Debug, Clone, PartialEq)]
pub struct KuttaJump {
    edges: Vec<TrailingEdge>,
    body_panels: usize,
}

impl KuttaJump {
    /// K for the trailing-edge pairs of a mesh with `body_panels` unknown potentials.
    pub fn new(edges: &[TrailingEdge], body_panels: usize) -> Self {
        KuttaJump { edges: edges.to_vec(), body_panels }
    }

    /// Number of wake strips n_s (rows of K).
    pub fn strips(&self) -> usize {
        self.edges.len()
    }

    /// The trailing-edge pairs.
    pub fn edges(&self) -> &[TrailingEdge] {
        &self.edges
    }

    /// K φ: the jump φ_upper − φ_lower at each strip's trailing edge.
    pub fn apply(&self, phi: &[f64]) -> Vec<f64> {
        self.edges.iter().map(|e| phi[e.upper] - phi[e.lower]).collect()
    }

    /// M + W K for an n_B-column matrix M and an n_s-column matrix W: the wake influence
    /// W of the jumps folded into the columns of the trailing-edge potentials.
    pub fn fold_into(&self, m: &mut Mat<f64>, w: &Mat<f64>) {
        debug_assert_eq!(m.ncols(), self.body_panels);
        for (j, e) in self.edges.iter().enumerate() {
            for i in 0..m.nrows() {
                let v = w[(i, j)];
                m[(i, e.upper)] += v;
                m[(i, e.lower)] -= v;
            }
        }
    }

    /// K as a dense n_s × n_B matrix (for tests and small problems).
    pub fn to_dense(&self) -> Mat<f64> {
        let mut k = Mat::zeros(self.edges.len(), self.body_panels);
        for (j, e) in self.edges.iter().enumerate() {
            k[(j, e.upper)] = 1.0;
            k[(j, e.lower)] = -1.0;
        }
        k
    }
}
