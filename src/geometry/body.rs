//! Bodies of revolution about the x axis: the sphere and the prolate ellipsoid.
//!
//! Closed bodies are the sharpest test of the panel kernels (docs/method.md §5): the
//! potential flow about them is known in closed form. The surface is
//! x = −a cos t, r = b sin t, t ∈ [0, π], panelled with uniform steps in t (fine at the
//! nose and tail) and in the azimuth ψ; (y, z) = r (cos ψ, sin ψ). A half body
//! (ψ ∈ [−π/2, π/2], y ≥ 0) uses the symmetry plane y = 0; a full body does not.
//! Panel (k, l) has index k·n_ψ + l; the nose and tail rows are triangles.

use std::f64::consts::PI;

use super::{GridLine, Mesh, Neighbour, Panel, Stencil, Vec3};
use crate::error::{Error, Result};

/// An ellipsoid of revolution (a sphere when both semi-axes are equal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySpec {
    /// Semi-axis along x (half the length).
    pub semi_axis: f64,
    /// Radius (semi-axis across the stream).
    pub radius: f64,
    /// Panels from nose to tail.
    pub axial: usize,
    /// Panels around the azimuth (of the half body when `half`).
    pub azimuthal: usize,
    /// Mesh only y ≥ 0 and use the symmetry plane.
    pub half: bool,
}

impl BodySpec {
    /// A sphere of radius `r`.
    pub fn sphere(r: f64, axial: usize, azimuthal: usize, half: bool) -> Self {
        BodySpec { semi_axis: r, radius: r, axial, azimuthal, half }
    }

    /// Checks the panel counts and sizes.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [("body.semi_axis", self.semi_axis), ("body.radius", self.radius)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(name, v, "a finite number > 0"));
            }
        }
        if !(2..=400).contains(&self.axial) {
            return Err(Error::invalid("body.axial", self.axial, "an integer in [2, 400]"));
        }
        let min_az = if self.half { 2 } else { 3 };
        if !(min_az..=400).contains(&self.azimuthal) {
            return Err(Error::invalid("body.azimuthal", self.azimuthal, format!("an integer in [{min_az}, 400]")));
        }
        Ok(())
    }

    fn point(&self, k: usize, l: usize) -> Vec3 {
        let t = PI * k as f64 / self.axial as f64;
        let (x, r) = (-self.semi_axis * t.cos(), self.radius * t.sin());
        let psi = if self.half {
            -0.5 * PI + PI * l as f64 / self.azimuthal as f64
        } else {
            2.0 * PI * l as f64 / self.azimuthal as f64
        };
        // Exact zeros on the axis and in the symmetry plane keep the surface closed.
        let (mut y, mut z) = (r * psi.cos(), r * psi.sin());
        if self.half && (l == 0 || l == self.azimuthal) {
            y = 0.0;
        }
        if k == 0 || k == self.axial {
            y = 0.0;
            z = 0.0;
        }
        Vec3::new(x, y, z)
    }

    /// The panel mesh (no wake).
    pub fn mesh(&self) -> Result<Mesh> {
        self.validate()?;
        let (nk, nl) = (self.axial, self.azimuthal);
        let mut panels = Vec::with_capacity(nk * nl);
        for k in 0..nk {
            for l in 0..nl {
                let l1 = if !self.half && l + 1 == nl { 0 } else { l + 1 };
                // Order (t, ψ) → (t, ψ+) → (t+, ψ+) → (t+, ψ): n ∝ ∂ψ × ∂t points outward.
                panels.push(Panel::new([
                    self.point(k, l),
                    self.point(k, l1),
                    self.point(k + 1, l1),
                    self.point(k + 1, l),
                ]));
            }
        }
        let stencils = (0..nk * nl).map(|i| self.stencil(i / nl, i % nl)).collect();
        Ok(Mesh::closed_body(panels, stencils, self.half, PI * self.radius * self.radius, 2.0 * self.semi_axis))
    }

    fn stencil(&self, k: usize, l: usize) -> Stencil {
        let (nk, nl) = (self.axial, self.azimuthal);
        let idx = |k: usize, l: usize| Neighbour::direct(k * nl + l);
        let axial = GridLine {
            before: (1..=2).filter(|&q| k >= q).map(|q| idx(k - q, l)).collect(),
            after: (1..=2).filter(|&q| k + q < nk).map(|q| idx(k + q, l)).collect(),
        };
        let around = if self.half {
            // Beyond either edge of the half body lie the mirror images of the edge panels.
            let mut before: Vec<Neighbour> = (1..=2).filter(|&q| l >= q).map(|q| idx(k, l - q)).collect();
            let mut m = 0;
            while before.len() < 2 {
                before.push(Neighbour { panel: k * nl + m, mirrored: true });
                m += 1;
            }
            let mut after: Vec<Neighbour> = (1..=2).filter(|&q| l + q < nl).map(|q| idx(k, l + q)).collect();
            let mut m = 0;
            while after.len() < 2 {
                after.push(Neighbour { panel: k * nl + nl - 1 - m, mirrored: true });
                m += 1;
            }
            GridLine { before, after }
        } else {
            GridLine {
                before: (1..=2).map(|q| idx(k, (l + nl - q) % nl)).collect(),
                after: (1..=2).map(|q| idx(k, (l + q) % nl)).collect(),
            }
        };
        Stencil { lines: [axial, around] }
    }
}
