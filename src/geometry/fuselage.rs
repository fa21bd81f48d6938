//! The fuselage: a half body of revolution on the symmetry plane, panelled so that it
//! conforms with the wing root (docs/method.md §2, the paper's Figs. 1a and 3a).
//!
//! Profile r(x): an ellipsoidal nose of length l_n, a cylinder of radius R = D/2 that
//! carries the whole root chord, and an ellipsoidal tail of length l_t. The wing sits at
//! mid-height on the cylinder's side: its root section is the curve where the wing
//! surface z = ±z_t(x) meets the cylinder, y = √(R² − z²).
//!
//! The body grid is structured: axial stations × azimuth nodes ψ ∈ [−π/2, π/2] (bottom
//! to top of the half body, (y, z) = r(cos ψ, sin ψ)), in two parts — the lower grid
//! from ψ = −π/2 up to the wing's lower root contour, the upper grid from the upper
//! root contour to ψ = π/2. Along the root chord the axial stations are the wing's
//! chord stations and the grids' junction nodes are the wing's root nodes (the same
//! floating-point numbers), so every junction edge is shared by one wing and one body
//! panel: no gap, no overlap. Ahead of the leading edge and behind the trailing edge the
//! two grids meet on the side line ψ = 0.
//!
//! The wake leaves the wing's trailing edge only. Its root edge (the inner edge of
//! wake strip 0) runs along the body's side line ψ = 0, through the body's own nodes,
//! from the trailing edge over the cylinder and down the tail to its tip, and then on
//! the symmetry plane y = 0, where its vortex and the mirror image's cancel. So the
//! far wake spans the body too, as the Trefftz-plane picture of a lifting wing-body
//! wants (the body carries lift, the carry-over of slender-body theory), and the
//! potential on the body jumps across the side line behind the trailing edge by the
//! wake's Δφ: the body's gradient stencils do not cross that line there (as the
//! wing's do not cross the trailing edge). A root edge that ran straight on at y = R
//! would leave the tapering tail as a free vortex next to its surface: the body would
//! then carry lift that the wake does not account for (C_Lα by pressure 11 % above the
//! Trefftz-plane value at AR 1, against 0.3 % with the edge on the body).
//!
//! Lengths in mesh units (semichord b = 1, chord c = 2), x = 0 at the wing's leading
//! edge. Panel (i, k) of the body is axial segment i (nose to tail) and azimuthal panel
//! k, lower grid first (k < n_lower, bottom up) then upper; index i·(n_lower + n_upper) + k
//! after the wing's panels. The first and last axial segments are triangles at the poles.

use std::f64::consts::FRAC_PI_2;

use super::{Component, GridLine, Mesh, Neighbour, Panel, Stencil, Vec3};
use crate::config::Config;

/// Largest growth of the axial panel length from one station to the next along the
/// cylinder: the body's panels grow from the wing's leading- and trailing-edge panel
/// size towards the nose and the tail.
const AXIAL_GROWTH: f64 = 1.5;

/// How the azimuthal grid lines treat the side line ψ = 0 in one axial segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Seam {
    /// The lower and upper grids meet; the potential is continuous across ψ = 0.
    Open,
    /// The wing root lies between the grids.
    Wing,
    /// The wake's root edge lies on the side line: the potential jumps across it.
    Wake,
}

/// A wing's root on the body: its chord stations and the root contour's height there.
#[derive(Debug, Clone, PartialEq)]
pub struct Junction {
    /// x of the chord stations, leading edge (0) to trailing edge.
    pub x: Vec<f64>,
    /// z of the lower root contour at each station (≤ 0, exactly the wing's values).
    pub z_lower: Vec<f64>,
    /// z of the upper root contour at each station (≥ 0).
    pub z_upper: Vec<f64>,
}

/// The fuselage mesh's geometry and panel counts.
#[derive(Debug, Clone, PartialEq)]
pub struct FuselageSpec {
    /// Cylinder radius R.
    pub radius: f64,
    /// x of the nose tip.
    pub nose_x: f64,
    /// Nose length l_n.
    pub nose_length: f64,
    /// x where the tail begins (the end of the cylinder).
    pub tail_x: f64,
    /// Tail length l_t.
    pub tail_length: f64,
    /// Axial panels on the nose and on the tail (uniform in the ellipse's angle).
    pub cap_panels: usize,
    /// Azimuthal panels of the lower grid and of the upper grid.
    pub side_panels: usize,
    /// The wing's root, or `None` for the body alone.
    pub junction: Option<Junction>,
    /// Axial panels on the cylinder of a body alone (with a junction, the cylinder's
    /// stations are graded from the wing's edges instead).
    pub cylinder_panels: usize,
}

/// One axial station: x, radius and the root contour's heights (zero off the chord).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Station {
    x: f64,
    r: f64,
    z_lower: f64,
    z_upper: f64,
    /// A station on the root chord: its junction nodes are the wing's.
    on_root: bool,
}

/// Offsets 0 = d_0 < d_1 < … < d_n = `length` whose steps grow from `first` by at most
/// [`AXIAL_GROWTH`] a step and stop growing at `largest`; the steps are then scaled to
/// fit the length exactly.
pub fn graded_offsets(length: f64, first: f64, largest: f64) -> Vec<f64> {
    // Lengths below 1e-9 (mesh units ~ 1) are rounding, not a cylinder.
    if length <= 1e-9 {
        return vec![0.0];
    }
    let largest = largest.max(first);
    let mut steps = Vec::new();
    let (mut h, mut sum) = (first.min(length), 0.0);
    while sum + 0.5 * h < length {
        steps.push(h);
        sum += h;
        h = (h * AXIAL_GROWTH).min(largest);
    }
    if steps.is_empty() {
        steps.push(length);
        sum = length;
    }
    let scale = length / sum;
    let mut out = vec![0.0];
    for s in steps {
        out.push(out.last().copied().unwrap_or(0.0) + s * scale);
    }
    let n = out.len() - 1;
    out[n] = length;
    out
}

/// Azimuthal panels of the fuselage above (and below) the wing. Why fixed, not growing
/// with the wing's chordwise count as they once did (n_c/4): on the auto mesh (32 or 40
/// chordwise) that doubled the body's panels and the cost, and changed U_F by less than
/// 0.01 % (t/c 0.04–0.2, AR 1–7, D/c 0.4: 2.84279 against 2.84265 at AR 2).
pub const BODY_SIDE_PANELS: usize = 4;

/// Panels along the fuselage's nose and along its tail (the n_c/3 of 16 chordwise panels;
/// fixed for the reason of [`BODY_SIDE_PANELS`]).
pub const BODY_CAP_PANELS: usize = 5;

impl FuselageSpec {
    /// The fuselage of a configuration with D > 0 (lengths not validated here), with the
    /// root of a wing of `chordwise` panels per surface and thickness `t`. Along the root
    /// the body's stations are the wing's; around it [`BODY_SIDE_PANELS`] azimuthal
    /// panels above and below the wing, and [`BODY_CAP_PANELS`] on the nose and on the
    /// tail.
    pub fn from_config(cfg: &Config) -> Self {
        let chord = super::CHORD;
        let (nc, _) = cfg.panels();
        let f = &cfg.fuselage;
        // The wing's own stations (with a station on a free flap's hinge).
        let xs = super::naca::chord_stations(nc.max(2), cfg.flap.hinge_station());
        let contour = super::naca::section_contour_at(&xs, cfg.thickness_ratio);
        let junction = Junction {
            x: xs.iter().map(|x| x * chord).collect(),
            z_lower: (0..=nc).map(|m| contour[nc - m][1] * chord).collect(),
            z_upper: (0..=nc).map(|m| contour[nc + m][1] * chord).collect(),
        };
        let nose_x = -f.wing_position * chord;
        FuselageSpec {
            radius: 0.5 * cfg.body_diameter_ratio * chord,
            nose_x,
            nose_length: f.nose_length * chord,
            tail_x: nose_x + (f.length - f.tail_length) * chord,
            tail_length: f.tail_length * chord,
            cap_panels: BODY_CAP_PANELS,
            side_panels: BODY_SIDE_PANELS,
            junction: Some(junction),
            cylinder_panels: 0,
        }
    }

    /// A body alone: nose, cylinder of `cylinder_length` and tail; with a zero cylinder
    /// and equal caps, a prolate ellipsoid (the analytic test case).
    pub fn alone(radius: f64, nose_length: f64, cylinder_length: f64, tail_length: f64, panels: [usize; 3]) -> Self {
        FuselageSpec {
            radius,
            nose_x: -nose_length,
            nose_length,
            tail_x: cylinder_length,
            tail_length,
            cap_panels: panels[0],
            side_panels: panels[1],
            junction: None,
            cylinder_panels: panels[2],
        }
    }

    /// Azimuthal panels around the half body.
    pub fn azimuthal(&self) -> usize {
        2 * self.side_panels
    }

    /// The axial stations, nose to tail, and the seam of each segment.
    fn stations(&self) -> (Vec<Station>, Vec<Seam>) {
        let r0 = self.radius;
        let n = self.cap_panels;
        let plain = |x: f64, r: f64| Station { x, r, z_lower: 0.0, z_upper: 0.0, on_root: false };
        let mut st = Vec::new();
        let mut seams = Vec::new();
        // Nose: x = x_n + l_n(1 − cos θ), r = R sin θ, θ uniform in [0, π/2].
        for q in 0..n {
            let th = FRAC_PI_2 * q as f64 / n as f64;
            let r = if q == 0 { 0.0 } else { r0 * th.sin() };
            st.push(plain(self.nose_x + self.nose_length * (1.0 - th.cos()), r));
            seams.push(Seam::Open);
        }
        let cyl_start = self.nose_x + self.nose_length;
        // Without an afterbody the trailing-edge station is the tail's first.
        let mut skip_tail_start = false;
        match &self.junction {
            None => {
                let len = self.tail_x - cyl_start;
                // A cylinder of nonzero length has at least one panel.
                let m = self.cylinder_panels.max(usize::from(len > 1e-9));
                for q in 0..m {
                    st.push(plain(cyl_start + len * q as f64 / m as f64, r0));
                    seams.push(Seam::Open);
                }
            }
            Some(j) => {
                let nc = j.x.len() - 1;
                let first = j.x[1] - j.x[0];
                let last = j.x[nc] - j.x[nc - 1];
                // The cylinder's largest panel: that of the nose where it meets the cylinder,
                // and no smaller than a twelfth of the cylinder (a tiny nose must not
                // fill a long cylinder with leading-edge-sized panels).
                let cylinder = self.tail_x - cyl_start;
                let largest = (self.nose_length * (FRAC_PI_2 / n as f64).sin()).max(cylinder / 12.0);
                let fore = graded_offsets(j.x[0] - cyl_start, first, largest);
                // From the cylinder's start (offset fore[n]) to the leading edge (fore[0]).
                for d in fore.iter().rev().take(fore.len() - 1) {
                    st.push(plain(j.x[0] - d, r0));
                    seams.push(Seam::Open);
                }
                for m in 0..nc {
                    st.push(Station { x: j.x[m], r: r0, z_lower: j.z_lower[m], z_upper: j.z_upper[m], on_root: true });
                    seams.push(Seam::Wing);
                }
                // The trailing-edge station; the afterbody behind it carries the wake's root
                // edge on its side line. Without an afterbody the tail starts here.
                let aft = graded_offsets(self.tail_x - j.x[nc], last, largest);
                st.push(Station { x: j.x[nc], r: r0, z_lower: j.z_lower[nc], z_upper: j.z_upper[nc], on_root: true });
                if aft.len() > 1 {
                    seams.push(Seam::Wake);
                    for d in &aft[1..aft.len() - 1] {
                        st.push(plain(j.x[nc] + d, r0));
                        seams.push(Seam::Wake);
                    }
                } else {
                    seams.push(Seam::Wake);
                    skip_tail_start = true;
                }
            }
        }
        // Tail: x = x_t + l_t sin φ, r = R cos φ, φ uniform in [0, π/2]. Behind a wing
        // the wake's root edge follows the side line to the tip.
        let tail_seam = if self.junction.is_some() { Seam::Wake } else { Seam::Open };
        for q in usize::from(skip_tail_start)..=n {
            let ph = FRAC_PI_2 * q as f64 / n as f64;
            let r = if q == n { 0.0 } else { r0 * ph.cos() };
            let x = if q == n { self.tail_x + self.tail_length } else { self.tail_x + self.tail_length * ph.sin() };
            st.push(plain(x, r));
            if q < n {
                seams.push(tail_seam);
            }
        }
        (st, seams)
    }

    /// Axial segments (panels along the body).
    pub fn axial(&self) -> usize {
        self.stations().1.len()
    }

    /// Number of body panels.
    pub fn panel_count(&self) -> usize {
        self.axial() * self.azimuthal()
    }

    /// The point where the wing surface at height z meets the cylinder: the wing's root
    /// nodes and the body's junction nodes are both this one expression.
    pub fn side_point(&self, x: f64, z: f64) -> Vec3 {
        Vec3::new(x, (self.radius * self.radius - z * z).sqrt(), z)
    }

    /// Node k of the lower (`upper` false) or upper grid at a station.
    fn node(&self, s: &Station, k: usize, upper: bool) -> Vec3 {
        let n = self.side_panels;
        if s.r == 0.0 {
            return Vec3::new(s.x, 0.0, 0.0);
        }
        // The grid's end at the side line, and its end on the symmetry plane.
        let (seam_end, plane_end) = if upper { (0, n) } else { (n, 0) };
        let z_root = if upper { s.z_upper } else { s.z_lower };
        if k == seam_end {
            // On the root chord the wing's root node; elsewhere ψ = 0 exactly.
            return if s.on_root { self.side_point(s.x, z_root) } else { Vec3::new(s.x, s.r, 0.0) };
        }
        if k == plane_end {
            return Vec3::new(s.x, 0.0, if upper { s.r } else { -s.r });
        }
        let root = (z_root / s.r).asin();
        let (a, b) = if upper { (root, FRAC_PI_2) } else { (-FRAC_PI_2, root) };
        let psi = a + (b - a) * k as f64 / n as f64;
        Vec3::new(s.x, s.r * psi.cos(), s.r * psi.sin())
    }

    /// The body panels, their stencils (indices offset by `base`) and the seams.
    pub fn panels(&self, base: usize) -> (Vec<Panel>, Vec<Stencil>, Vec<Seam>) {
        let (st, seams) = self.stations();
        let n = self.side_panels;
        let naz = 2 * n;
        let mut panels = Vec::with_capacity(seams.len() * naz);
        for i in 0..seams.len() {
            for k in 0..naz {
                let (upper, kk) = if k < n { (false, k) } else { (true, k - n) };
                let p = |s: &Station, q: usize| self.node(s, q, upper);
                // Order (x, ψ) → (x, ψ+) → (x+, ψ+) → (x+, ψ): the normal points outward.
                panels.push(Panel::new([p(&st[i], kk), p(&st[i], kk + 1), p(&st[i + 1], kk + 1), p(&st[i + 1], kk)]));
            }
        }
        let stencils = (0..panels.len()).map(|q| self.stencil(q / naz, q % naz, &seams, base)).collect();
        (panels, stencils, seams)
    }

    fn stencil(&self, i: usize, k: usize, seams: &[Seam], base: usize) -> Stencil {
        let naz = self.azimuthal();
        let na = seams.len();
        let idx = |i: usize, k: usize| base + i * naz + k;
        let d = Neighbour::direct;
        let axial = GridLine {
            before: (1..=2).filter(|&q| i >= q).map(|q| d(idx(i - q, k))).collect(),
            after: (1..=2).filter(|&q| i + q < na).map(|q| d(idx(i + q, k))).collect(),
        };
        // The azimuthal run that panel k belongs to: all of [0, naz) where the seam is
        // open, else the lower or the upper grid alone. Beyond the symmetry plane lie
        // the mirror images of the run's end panels; at the seam the line stops.
        let n = self.side_panels;
        let (lo, hi) = match seams[i] {
            Seam::Open => (0, naz),
            _ if k < n => (0, n),
            _ => (n, naz),
        };
        let mut before: Vec<Neighbour> = (1..=2).filter(|&q| k >= lo + q).map(|q| d(idx(i, k - q))).collect();
        if lo == 0 {
            let mut m = 0;
            while before.len() < 2 && m < hi {
                before.push(Neighbour { panel: idx(i, m), mirrored: true });
                m += 1;
            }
        }
        let mut after: Vec<Neighbour> = (1..=2).filter(|&q| k + q < hi).map(|q| d(idx(i, k + q))).collect();
        if hi == naz {
            let mut m = 0;
            while after.len() < 2 && m < hi - lo {
                after.push(Neighbour { panel: idx(i, naz - 1 - m), mirrored: true });
                m += 1;
            }
        }
        Stencil { lines: [axial, GridLine { before, after }] }
    }

    /// The mesh of a body alone (no wing, no wake), on the symmetry plane.
    pub fn mesh_alone(&self) -> Mesh {
        let (panels, stencils, _) = self.panels(0);
        let area = std::f64::consts::PI * self.radius * self.radius;
        Mesh::closed_body(panels, stencils, true, area, self.tail_x + self.tail_length - self.nose_x)
    }

    /// Appends the body to a wing mesh whose root was built on this body.
    pub fn attach(&self, mesh: &mut Mesh) {
        let (panels, stencils, _) = self.panels(mesh.panels.len());
        mesh.components.extend(std::iter::repeat_n(Component::Body, panels.len()));
        mesh.panels.extend(panels);
        mesh.stencils.extend(stencils);
    }

    /// The inner edge of the wake's strip 0: the body's side line ψ = 0 from the
    /// trailing edge to the tail's tip, through the body's own nodes (empty for a body
    /// alone).
    pub fn wake_root_edge(&self) -> Vec<[f64; 2]> {
        let (st, seams) = self.stations();
        let n = self.side_panels;
        let Some(first) = seams.iter().position(|s| *s == Seam::Wake) else { return Vec::new() };
        st[first..]
            .iter()
            .map(|s| {
                let p = self.node(s, n, false);
                [p.x, p.y]
            })
            .collect()
    }

    /// The seam of each axial segment (for tests and the mesh view).
    pub fn seams(&self) -> Vec<Seam> {
        self.stations().1
    }

    /// x of each axial station, nose to tail.
    pub fn station_x(&self) -> Vec<f64> {
        self.stations().0.iter().map(|s| s.x).collect()
    }
}
