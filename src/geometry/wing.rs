//! The NACA 00xx wing on the symmetry plane, with its tip cap and wake.
//!
//! Lengths in root semichords (b = 1, root chord c = 2). The half wing runs from the
//! root y = 0 (the reflection plane) to the tip y = s = AR·c (docs/method.md §2); its
//! planform is a straight-tapered, swept trapezoid ([`Planform`], §2.1): the section at
//! strip edge y_j is the NACA contour scaled by the local chord c(y_j) and moved to the
//! local leading edge x_LE(y_j), so the grid stays structured (the same chordwise
//! fractions on every strip edge) and each panel is a flat quadrilateral between two
//! strip edges. Panel (i, j) of the
//! surface has index j·2n_c + i: i counts around the section from the lower trailing
//! edge (i = 0) past the leading edge (i = n_c) to the upper trailing edge
//! (i = 2n_c − 1); j counts strips from the root. The n_c cap panels follow.

use std::f64::consts::PI;

use super::fuselage::FuselageSpec;
use super::naca::{chord_stations, section_contour_at, stretched_stations};
use super::planform::Planform;
use super::wake::{flat_wake, tail_elements, wake_elements, WakeLayout, WakeModel};
use super::{Component, GridLine, Mesh, Neighbour, Panel, Stencil, TrailingEdge, Vec3, CHORD};
use crate::config::{Config, SpanwiseSpacing};

/// Geometry of a wing mesh, independent of the structural parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct WingSpec {
    /// Exposed semispan over root chord.
    pub aspect_ratio: f64,
    /// Tip chord over root chord λ.
    pub taper_ratio: f64,
    /// Sweep of the quarter-chord line, degrees.
    pub sweep_deg: f64,
    /// Thickness over chord.
    pub thickness_ratio: f64,
    /// Chordwise panels per surface.
    pub chordwise: usize,
    /// Spanwise strips.
    pub spanwise: usize,
    /// Strip edge placement.
    pub spacing: SpanwiseSpacing,
    /// Wake length in chords.
    pub wake_length: f64,
    /// Wake rows.
    pub wake_rows: usize,
    /// First wake row length over δ.
    pub wake_first_row: f64,
    /// How the wake values are spread along a strip.
    pub wake_model: WakeModel,
    /// The fuselage the wing is attached to, or `None` for the wing alone on the
    /// reflection plane y = 0.
    pub body: Option<FuselageSpec>,
    /// A free flap's mesh lines: its hinge a chordwise station, its ends strip edges
    /// (`None` without a flap or with a locked one, which leaves the mesh the plain
    /// wing's).
    pub flap: Option<FlapLines>,
}

/// Where a flap puts mesh lines (docs/method.md §2.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlapLines {
    /// The hinge's chordwise station x/c = 1 − c_f.
    pub hinge: f64,
    /// The flap's ends as fractions η of the exposed semispan.
    pub span: [f64; 2],
}

impl FlapLines {
    /// The lines of a configuration's flap, if it is free.
    pub fn of_config(cfg: &Config) -> Option<Self> {
        let f = &cfg.flap;
        f.hinge_station().map(|hinge| FlapLines { hinge, span: [f.span_start, f.span_end] })
    }

    /// The flap's ends inside the span (0 and 1 are the root's and the tip's edges).
    pub fn inner_ends(&self) -> Vec<f64> {
        self.span.iter().copied().filter(|&e| e > 0.0 && e < 1.0).collect()
    }
}

impl WingSpec {
    /// The wing of a configuration whose fields lie in their ranges (a [`crate::case::Case`]
    /// holds its case's; the resource estimate counts its panels).
    pub(crate) fn resolve(cfg: &Config) -> Self {
        let (chordwise, spanwise) = cfg.panels();
        WingSpec {
            aspect_ratio: cfg.aspect_ratio,
            taper_ratio: cfg.taper_ratio,
            sweep_deg: cfg.sweep_deg,
            thickness_ratio: cfg.thickness_ratio,
            chordwise,
            spanwise,
            spacing: cfg.spanwise_spacing,
            wake_length: cfg.wake_length,
            wake_rows: cfg.wake_rows,
            wake_first_row: cfg.wake_first_row,
            wake_model: cfg.wake_model,
            body: (cfg.body_diameter_ratio > 0.0).then(|| FuselageSpec::from_config(cfg)),
            flap: FlapLines::of_config(cfg),
        }
    }

    /// The chordwise stations x/c of every section: full-cosine, with a station on a
    /// free flap's hinge.
    pub fn chord_stations(&self) -> Vec<f64> {
        chord_stations(self.chordwise, self.flap.map(|f| f.hinge))
    }

    /// y of the wing root: the body's radius R, or 0 on the reflection plane.
    pub fn root_y(&self) -> f64 {
        self.body.as_ref().map_or(0.0, |b| b.radius)
    }

    /// Semispan s = AR·c.
    pub fn semispan(&self) -> f64 {
        self.aspect_ratio * CHORD
    }

    /// The planform (root chord [`CHORD`], exposed semispan, taper and sweep).
    pub fn planform(&self) -> Planform {
        Planform {
            root_chord: CHORD,
            semispan: self.semispan(),
            root_y: self.root_y(),
            taper_ratio: self.taper_ratio,
            sweep_deg: self.sweep_deg,
        }
    }

    /// The wake's row layout (δ = wake length / rows, lengths in root chords). The
    /// first sub-panel of the linear wake is no larger than the smallest trailing-edge
    /// panel (at the tip when λ < 1).
    pub fn wake_layout(&self) -> WakeLayout {
        let xs = self.chord_stations();
        WakeLayout {
            delta: self.wake_length * CHORD / self.wake_rows as f64,
            first_row: self.wake_first_row,
            rows: self.wake_rows,
            model: self.wake_model,
            edge_size: (xs[self.chordwise] - xs[self.chordwise - 1]) * CHORD * self.taper_ratio.min(1.0),
        }
    }

    /// Strip edges y_0 = R … y_n = R + s (R = 0 for the wing alone): the exposed span.
    pub fn strip_edges(&self) -> Vec<f64> {
        let s = self.semispan();
        let r = self.root_y();
        let n = self.spanwise;
        let ends = self.flap.map(|f| f.inner_ends()).unwrap_or_default();
        if !ends.is_empty() {
            // A flap's ends are strip edges: the spacing's map stretched to put them there.
            let etas = match self.spacing {
                SpanwiseSpacing::Uniform => stretched_stations(n, &ends, |f| f, |e| e),
                SpanwiseSpacing::TipCosine => {
                    stretched_stations(n, &ends, |f| (0.5 * PI * f).sin(), |e| e.clamp(0.0, 1.0).asin() / (0.5 * PI))
                }
            };
            return etas.iter().map(|e| r + s * e).collect();
        }
        (0..=n)
            .map(|j| {
                let f = j as f64 / n as f64;
                r + match self.spacing {
                    SpanwiseSpacing::Uniform => s * f,
                    SpanwiseSpacing::TipCosine => s * (0.5 * PI * f).sin(),
                }
            })
            .collect()
    }

    /// Index of surface panel (i, j).
    pub fn surface_index(&self, i: usize, j: usize) -> usize {
        j * 2 * self.chordwise + i
    }

    /// Index of cap panel k (between chord stations k and k + 1).
    pub fn cap_index(&self, k: usize) -> usize {
        2 * self.chordwise * self.spanwise + k
    }

    /// Builds the mesh: surface, tip cap, wake, stencils and trailing-edge pairs, and the
    /// fuselage with the wing's root on it.
    pub fn mesh(&self) -> Mesh {
        let nc = self.chordwise;
        let ns = self.spanwise;
        let xs = self.chord_stations();
        let contour = section_contour_at(&xs, self.thickness_ratio);
        let ys = self.strip_edges();
        let s = ys[ns];
        let plan = self.planform();
        // Each strip edge's section: the contour scaled by the local chord, from the
        // local leading edge (the root's: x_LE = 0, c = CHORD).
        let le: Vec<f64> = ys.iter().map(|&y| plan.leading_edge(y)).collect();
        let chords: Vec<f64> = ys.iter().map(|&y| plan.chord(y)).collect();
        // On a body the root nodes are where the surface meets the cylinder, computed by
        // the body's own expression so that the junction conforms exactly.
        let point = |p: [f64; 2], j: usize| match (&self.body, j) {
            (Some(b), 0) => b.side_point(p[0] * CHORD, p[1] * CHORD),
            _ => Vec3::new(le[j] + p[0] * chords[j], ys[j], p[1] * chords[j]),
        };

        let mut panels = Vec::with_capacity(2 * nc * ns + nc);
        let mut components = Vec::with_capacity(2 * nc * ns + nc);
        for j in 0..ns {
            for i in 0..2 * nc {
                // Corner order gives n ∝ (P_{i+1} − P_i) × ŷ: outward on both surfaces.
                panels.push(Panel::new([
                    point(contour[i], j),
                    point(contour[i + 1], j),
                    point(contour[i + 1], j + 1),
                    point(contour[i], j + 1),
                ]));
                components.push(Component::Wing);
            }
        }
        // Flat tip cap at y = s, normal +y; cap k spans chord stations k..k+1.
        let (le_t, c_t) = (le[ns], chords[ns]);
        for k in 0..nc {
            let lower = |m: usize| Vec3::new(le_t + xs[m] * c_t, s, contour[nc - m][1] * c_t);
            let upper = |m: usize| Vec3::new(le_t + xs[m] * c_t, s, contour[nc + m][1] * c_t);
            panels.push(Panel::new([lower(k), upper(k), upper(k + 1), lower(k + 1)]));
            components.push(Component::TipCap);
        }

        let stencils = self.stencils();
        let trailing_edges = (0..ns)
            .map(|j| TrailingEdge { upper: self.surface_index(2 * nc - 1, j), lower: self.surface_index(0, j) })
            .collect();
        let layout = self.wake_layout();
        let root_edge = self.body.as_ref().map(|b| b.wake_root_edge());
        // The trailing-edge node of each strip edge (the root's at x = CHORD exactly, where
        // the body's side line carries the wake's root edge on).
        let x_te: Vec<f64> = (0..=ns).map(|j| if j == 0 { CHORD } else { le[j] + chords[j] }).collect();
        let wake = flat_wake(&x_te, &ys, &layout, root_edge.as_deref());
        let wake_elements = wake_elements(&x_te, &ys, &layout, root_edge.as_deref());
        let wake_tail = tail_elements(&x_te, &ys, &layout, root_edge.as_deref());
        let strip_chords = (0..ns).map(|j| 0.5 * (chords[j] + chords[j + 1])).collect();
        let mut mesh = Mesh {
            panels,
            components,
            stencils,
            wake,
            wake_elements,
            wake_tail,
            trailing_edges,
            wake_rows: self.wake_rows,
            symmetric: true,
            reference_area: plan.area(),
            chord: CHORD,
            strip_edges: ys,
            strip_chords,
            sections: (0..ns).map(|j| (0..2 * nc).map(|i| self.surface_index(i, j)).collect()).collect(),
        };
        if let Some(body) = &self.body {
            body.attach(&mut mesh);
        }
        mesh
    }

    /// Gradient stencils: chordwise lines that wrap round the leading edge but stop at
    /// the trailing edge (the potential jumps there), spanwise lines that continue into
    /// the mirror image at the root and stop at the tip. Cap panels: chordwise along the
    /// cap, and across it from the lower to the upper tip panel.
    fn stencils(&self) -> Vec<Stencil> {
        let nc = self.chordwise;
        let ns = self.spanwise;
        let mut out = Vec::with_capacity(2 * nc * ns + nc);
        let d = Neighbour::direct;
        for j in 0..ns {
            for i in 0..2 * nc {
                let idx = |i: usize, j: usize| self.surface_index(i, j);
                let chord = GridLine {
                    before: (1..=2).filter(|&k| i >= k).map(|k| d(idx(i - k, j))).collect(),
                    after: (1..=2).filter(|&k| i + k < 2 * nc).map(|k| d(idx(i + k, j))).collect(),
                };
                let mut before: Vec<Neighbour> = (1..=2).filter(|&k| j >= k).map(|k| d(idx(i, j - k))).collect();
                // Across the reflection plane the images of strips 0, 1, … continue the
                // line; on a body it stops at the root (the body turns the surface by 90°).
                let mut m = 0;
                while self.body.is_none() && before.len() < 2 && m < ns {
                    before.push(Neighbour { panel: idx(i, m), mirrored: true });
                    m += 1;
                }
                let span =
                    GridLine { before, after: (1..=2).filter(|&k| j + k < ns).map(|k| d(idx(i, j + k))).collect() };
                out.push(Stencil { lines: [chord, span] });
            }
        }
        for k in 0..nc {
            let cap = |m: usize| d(self.cap_index(m));
            let along = GridLine {
                before: (1..=2).filter(|&q| k >= q).map(|q| cap(k - q)).collect(),
                after: (1..=2).filter(|&q| k + q < nc).map(|q| cap(k + q)).collect(),
            };
            let across = GridLine {
                before: vec![d(self.surface_index(nc - 1 - k, ns - 1))],
                after: vec![d(self.surface_index(nc + k, ns - 1))],
            };
            out.push(Stencil { lines: [along, across] });
        }
        out
    }
}
