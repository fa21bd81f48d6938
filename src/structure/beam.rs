//! The structure: a clamped–free beam along the elastic axis (docs/method.md §3.1,
//! §2.2, Eqs. 1–2).
//!
//! The beam's axis is the elastic axis: a straight line in the wing plane from the root
//! (y = `root`) at the sweep angle Λ_ea (aft positive), so its length is the exposed
//! semispan over cos Λ_ea. The station s runs along it from the root. Degrees of
//! freedom per node: bending deflection w (z, up), its slope w′ = dw/ds and torsion θ
//! (nose-up, about the axis). Bending uses Hermite cubics, torsion linear elements;
//! the consistent mass couples them through the static unbalance: the kinetic energy per
//! unit length is ½(m ẇ² − 2 S_α ẇ θ̇ + I_α θ̇²), because a point Δn aft of the elastic
//! axis (normal to it, in the wing plane) moves by w − θ Δn. A spanwise table's
//! `ea_shift` moves each section's elastic axis d(s) aft of the straight line
//! ([`Beam::axis_shift`]): w and θ are then the local axis's and Δn is measured from it,
//! while the beam stays straight for its integrals (a crooked axis's curvature coupling
//! is neglected; docs/method.md §3.1). The section properties vary
//! linearly from the root's to the tip's (equal for a uniform beam); the element
//! integrals are exact for that (4-point Gauss integrates degree 7 exactly: the mass
//! integrand m·N_i·N_j, a linear property times two cubics, is of degree 7).
//!
//! The n_q lowest modes of K v = ω² M v, normalised to unit modal mass, give the
//! diagonal M_s = I, C_s = 2γ_i ω_i, K_s = ω_i² of Eq. 2. Table 1's dimensionless
//! parameters set the section properties (b = 1, ρ = 1, ω_θ = 1): m = μ̃π, I_α = m r_α²,
//! S_α = m x_α, GJ = I_α (2Lω_θ/π)², EI = m (σ ω_θ L²/1.875104²)², so that the first
//! uncoupled torsion and bending frequencies are ω_θ and σ ω_θ.

use faer::{Mat, Side};

use crate::config::Config;
use crate::error::{short, Error, Result};
use crate::geometry::planform::Planform;

/// First root of 1 + cos β cosh β = 0: the clamped–free bending constant.
pub const BETA1: f64 = 1.875_104_068_711_961;

/// Section properties per unit length of the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Mass per length m.
    pub mass: f64,
    /// Mass moment of inertia about the elastic axis per length, I_α.
    pub inertia: f64,
    /// Static unbalance per length S_α = m x_cg (c.g. aft of the elastic axis > 0).
    pub unbalance: f64,
    /// Bending stiffness EI.
    pub ei: f64,
    /// Torsional stiffness GJ.
    pub gj: f64,
}

/// A beam clamped at y = `root`, free at its tip a length L along its axis, its
/// section properties linear from `section` (root) to `tip`.
#[derive(Debug, Clone, PartialEq)]
pub struct Beam {
    /// Section properties at the root.
    pub section: Section,
    /// Section properties at the tip (`section` again for a uniform beam).
    pub tip: Section,
    /// y of the clamped root.
    pub root: f64,
    /// Length L along the axis.
    pub length: f64,
    /// Sweep angle Λ_ea of the axis in radians, aft positive: the axis direction is
    /// (sin Λ_ea, cos Λ_ea, 0).
    pub sweep: f64,
    /// The finite elements: their nodes follow the table's stations ([`Elements`]).
    pub elements: Elements,
    /// A flap free on its hinge spring: one more degree of freedom, β (`None`: no flap,
    /// or a locked one, which is part of the wing).
    pub flap: Option<BeamFlap>,
    /// Concentrated masses on the beam.
    pub masses: Vec<BeamMass>,
    /// The section properties at stations s along the beam, linear between them (steps
    /// as two rows at one s; empty: linear from `section` to `tip`). The first is at 0
    /// with `section`, the last at L with `tip`.
    pub stations: Vec<(f64, Section)>,
    /// The local elastic axis's distance d aft of the straight axis (along ê_n) at each of
    /// `stations` (empty: 0 everywhere, as without a table): the beam's w and θ are the
    /// local axis's, and the section properties and point masses' offsets are measured
    /// from it ([`Beam::axis_shift`]).
    pub shifts: Vec<f64>,
}

/// The beam's finite elements: uniform runs of elements between the distinct stations of
/// its table, so that every station is a node and a step in the properties falls on one
/// (docs/method.md §3.1). Without a table one run: the uniform beam's nodes e L/n_e. The
/// interval i of length ΔηᵢL gets nᵢ = ⌈n_e Δηᵢ⌉ elements: none longer than the uniform
/// beam's L/n_e, n_e to n_e + (intervals − 1) in all.
#[derive(Debug, Clone, PartialEq)]
pub struct Elements {
    runs: Vec<Run>,
}

/// Uniform elements over [`start`, `end`] of the beam.
///
/// [`start`]: Run::start
/// [`end`]: Run::end
#[derive(Debug, Clone, Copy, PartialEq)]
struct Run {
    /// The first node's station.
    start: f64,
    /// The last node's station.
    end: f64,
    /// The elements' length, (`end` − `start`)/`count`.
    h: f64,
    /// Elements in the run.
    count: usize,
    /// The index of the run's first element.
    first: usize,
}

/// A station closer than this fraction of the uniform element L/n_e to the previous node
/// (or to the tip) is not made a node: integrated inside its element instead ([`Beam`]'s
/// pieces), it spares the matrices an element orders of magnitude shorter than the rest.
const NODE_SPACING: f64 = 1e-3;

impl Elements {
    /// `count` uniform elements on a beam of length `length`: nodes e · (`length`/`count`).
    pub fn uniform(length: f64, count: usize) -> Self {
        Elements { runs: vec![Run { start: 0.0, end: length, h: length / count as f64, count, first: 0 }] }
    }

    /// About `count` elements on a beam of length `length` with a node at each station
    /// η ∈ (0, 1) of `fractions` (in any order, repeats allowed: a step's two rows), a
    /// fraction of the length; the interval Δη gets ⌈`count` Δη⌉ elements (the
    /// [`Elements`] doc). Without stations inside, the [`uniform`] beam.
    ///
    /// [`uniform`]: Elements::uniform
    pub fn at_stations(length: f64, fractions: &[f64], count: usize) -> Self {
        let gap = NODE_SPACING / count.max(1) as f64;
        let mut inner: Vec<f64> = fractions.iter().copied().filter(|f| *f > 0.0 && *f < 1.0).collect();
        inner.sort_by(f64::total_cmp);
        let mut cuts = vec![0.0];
        for f in inner {
            if f - cuts[cuts.len() - 1] >= gap && 1.0 - f >= gap {
                cuts.push(f);
            }
        }
        if cuts.len() == 1 {
            return Self::uniform(length, count);
        }
        cuts.push(1.0);
        let mut runs = Vec::with_capacity(cuts.len() - 1);
        let mut first = 0;
        for w in cuts.windows(2) {
            // The 1e-9 keeps an interval of exactly k uniform elements (Δη n_e = k up to
            // round-off) at k.
            let n = ((count as f64 * (w[1] - w[0]) - 1e-9).ceil() as usize).max(1);
            let (start, end) = (w[0] * length, w[1] * length);
            runs.push(Run { start, end, h: (end - start) / n as f64, count: n, first });
            first += n;
        }
        Elements { runs }
    }

    /// The elements of a configuration's beam of length `length`: `beam_elements`, with a
    /// node at each station of `beam_table`.
    pub fn of_config(cfg: &Config, length: f64) -> Self {
        let fractions: Vec<f64> = cfg.beam_table.iter().map(|r| r.station).collect();
        Self::at_stations(length, &fractions, cfg.beam_elements)
    }

    /// The number of elements.
    pub fn count(&self) -> usize {
        let last = self.runs[self.runs.len() - 1];
        last.first + last.count
    }

    /// The run holding element `e` (the last for e past the end).
    fn run_of(&self, e: usize) -> &Run {
        &self.runs[self.runs.partition_point(|r| r.first <= e).max(1) - 1]
    }

    /// Node `i`'s station, 0 to L (the uniform beam's i L/n_e as i · h).
    pub fn node(&self, i: usize) -> f64 {
        let r = self.run_of(i);
        r.start + (i - r.first) as f64 * r.h
    }

    /// The nodes' stations, from 0 to L.
    pub fn nodes(&self) -> Vec<f64> {
        (0..=self.count()).map(|i| self.node(i)).collect()
    }

    /// Element `e`'s length.
    pub fn length(&self, e: usize) -> f64 {
        self.run_of(e).h
    }

    /// The station at ξ ∈ [0, 1] of element `e`.
    pub fn station(&self, e: usize, xi: f64) -> f64 {
        let r = self.run_of(e);
        r.start + ((e - r.first) as f64 + xi) * r.h
    }

    /// The ξ of station s in element `e`'s coordinates (outside [0, 1] off the element).
    fn local(&self, e: usize, s: f64) -> f64 {
        let r = self.run_of(e);
        (s - r.start) / r.h - (e - r.first) as f64
    }

    /// The fraction of the beam's length at ξ of element `e` ((e + ξ)/n_e when uniform).
    fn fraction(&self, e: usize, xi: f64) -> f64 {
        match self.runs.as_slice() {
            [r] => (e as f64 + xi) / r.count as f64,
            runs => self.station(e, xi) / runs[runs.len() - 1].end,
        }
    }

    /// The element holding station s and its local ξ (at most 1; the first element's at
    /// or before the root, the last's at or past the tip): a binary search on the runs'
    /// first nodes, then the uniform run's own element.
    fn locate(&self, s: f64) -> (usize, f64) {
        let r = &self.runs[self.runs.partition_point(|r| r.start <= s).max(1) - 1];
        let k = (((s - r.start) / (r.end - r.start) * r.count as f64).floor().max(0.0) as usize).min(r.count - 1);
        (r.first + k, self.local(r.first + k, s).min(1.0))
    }
}

/// A concentrated mass at station s of the beam: its mass M, its c.g. x_p aft of the
/// elastic axis (along ê_n) and its pitch inertia I_p about its c.g. A point mass moves
/// with its section, by w − x_p θ, so its kinetic energy is ½M(ẇ − x_p θ̇)² + ½I_p θ̇²: M
/// on w, −M x_p coupling w and θ, I_p + M x_p² on θ, at s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamMass {
    /// Station s along the axis from the root.
    pub station: f64,
    /// M.
    pub mass: f64,
    /// x_p.
    pub offset: f64,
    /// I_p.
    pub inertia: f64,
}

/// A trailing-edge flap on the beam (docs/method.md §2.3): a rigid surface over beam
/// stations [`start`, `end`] rotating by β (trailing edge down) about its hinge line, a
/// distance d aft of the elastic axis (linear between the two ends, less the change of
/// the axis's shift from that line where a table shifts it: [`Beam::flap_arm`]). Its static unbalance
/// and inertia about the hinge per unit length follow the beam's mass, S_β = m x_β and
/// I_β = m r_β² (as S_α = m x_α). A point of the flap Δn aft of the elastic axis moves by
/// w − θΔn − β(Δn − d), so the kinetic energy per unit length gains
/// −2S_β ẇβ̇ + 2(I_β + d S_β)θ̇β̇ + I_β β̇² (Theodorsen's with h = −w); the hinge spring is
/// K_β = ω_β² ∫ I_β ds, so that ω_β is the flap's frequency on the held wing.
///
/// [`start`]: BeamFlap::start
/// [`end`]: BeamFlap::end
#[derive(Debug, Clone, PartialEq)]
pub struct BeamFlap {
    /// Beam station of the inboard end.
    pub start: f64,
    /// Beam station of the outboard end.
    pub end: f64,
    /// The hinge's distance aft of the elastic axis, d, at the two ends (the local axis
    /// there with a table's `ea_shift`).
    pub arm: [f64; 2],
    /// x_β = S_β/m.
    pub unbalance: f64,
    /// r_β, with r_β² = I_β/m.
    pub gyration: f64,
    /// The uncoupled flap frequency ω_β.
    pub frequency: f64,
    /// The hinge line's two ends (inboard, outboard) in mesh coordinates, z = 0: the
    /// points aft of it between their spans are the flap's.
    pub hinge: [[f64; 3]; 2],
}

impl BeamFlap {
    /// Whether the point (x, y) lies on the flap: between the ends' spans (closed, with
    /// 1e-9 of slack, so the tip cap's points at the outboard end belong to it) and aft
    /// of the hinge line.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let [h0, h1] = self.hinge;
        let slack = 1e-9 * (1.0 + h1[1].abs());
        if y < h0[1] - slack || y > h1[1] + slack {
            return false;
        }
        let t = (y - h0[1]) / (h1[1] - h0[1]);
        x > h0[0] + t * (h1[0] - h0[0]) + slack
    }

    /// The hinge line's unit vector, outboard: the axis of β (a positive rotation about
    /// it moves the trailing edge down, as a nose-up pitch about ŷ does).
    pub fn axis(&self) -> [f64; 3] {
        let [h0, h1] = self.hinge;
        let d = [h1[0] - h0[0], h1[1] - h0[1], h1[2] - h0[2]];
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        [d[0] / n, d[1] / n, d[2] / n]
    }

    /// The flap's inertia about the hinge ∫ I_β ds on `beam`.
    fn inertia(&self, beam: &Beam) -> f64 {
        let mut total = 0.0;
        beam.over_flap(self, |s, wt, _, _| total += wt * s.mass * self.gyration * self.gyration);
        total
    }
}

/// Gauss–Legendre 4-point rule on [0, 1].
const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// Hermite shape functions for [w₁, w′₁, w₂, w′₂] at ξ ∈ [0, 1] on an element of length
/// h: values, first and second derivatives with respect to y.
fn hermite(xi: f64, h: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let n = [1.0 - 3.0 * x2 + 2.0 * x3, h * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, h * (-x2 + x3)];
    let d = [(-6.0 * xi + 6.0 * x2) / h, 1.0 - 4.0 * xi + 3.0 * x2, (6.0 * xi - 6.0 * x2) / h, -2.0 * xi + 3.0 * x2];
    let dd = [(-6.0 + 12.0 * xi) / (h * h), (-4.0 + 6.0 * xi) / h, (6.0 - 12.0 * xi) / (h * h), (-2.0 + 6.0 * xi) / h];
    (n, d, dd)
}

impl Section {
    /// The section at fraction t ∈ [0, 1] of the way from `self` to `other`: every
    /// property linear in t (so the mass matrix [[m, −S_α], [−S_α, I_α]] is a convex
    /// combination of two positive definite ones, positive definite too).
    pub fn lerp(&self, other: &Section, t: f64) -> Section {
        let l = |a: f64, b: f64| a + (b - a) * t;
        Section {
            mass: l(self.mass, other.mass),
            inertia: l(self.inertia, other.inertia),
            unbalance: l(self.unbalance, other.unbalance),
            ei: l(self.ei, other.ei),
            gj: l(self.gj, other.gj),
        }
    }

    /// Table 1 properties for a beam of length `length` (docs/method.md §2).
    pub fn from_table1(cfg: &Config, length: f64) -> Self {
        let mass = cfg.mass_ratio * std::f64::consts::PI;
        let inertia = mass * cfg.r_alpha * cfg.r_alpha;
        let gj = inertia * (2.0 * length / std::f64::consts::PI).powi(2);
        let ei = mass * (cfg.sigma * length * length / (BETA1 * BETA1)).powi(2);
        Section { mass, inertia, unbalance: mass * cfg.x_alpha, ei, gj }
    }
}

/// Structural modes of a beam: frequencies, unit modal masses and shapes.
#[derive(Debug, Clone)]
pub struct StructuralModes {
    /// The beam.
    pub beam: Beam,
    /// Natural frequencies ω_i, ascending.
    pub frequencies: Vec<f64>,
    /// Generalised masses m_i (1: the shapes are mass-normalised).
    pub modal_mass: Vec<f64>,
    /// Mode shapes at the free degrees of freedom (3 per node, nodes 1..=n, then β with a
    /// flap), one column per mode.
    pub shapes: Mat<f64>,
}

/// Displacements of the beam section at one station: w, w′ and θ.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionMotion {
    /// Deflection w (up).
    pub w: f64,
    /// Slope dw/ds along the beam axis.
    pub slope: f64,
    /// Torsion θ (nose-up, about the beam axis).
    pub theta: f64,
}

/// d(s) of shifts `shifts` at stations `at` ([`Beam::axis_shift`]; 0 when `shifts` is
/// empty).
fn axis_shift_of(at: &[f64], shifts: &[f64], s: f64) -> f64 {
    if shifts.len() < 2 || at.len() != shifts.len() {
        return shifts.first().copied().unwrap_or(0.0);
    }
    let i = at.windows(2).position(|w| s <= w[1] && w[1] > w[0]).unwrap_or(at.len() - 2);
    let (s0, s1) = (at[i], at[i + 1]);
    let t = ((s - s0) / (s1 - s0)).clamp(0.0, 1.0);
    shifts[i] + (shifts[i + 1] - shifts[i]) * t
}

impl Beam {
    /// The beam of a configuration's Table 1 parameters for a root chord of `chord`:
    /// clamped at the wing root (y = 0 for the wing alone, the fuselage side y = R = D/2
    /// on a body), along the elastic axis of the planform (at (1 + a) b(y) aft of the
    /// local leading edge, docs/method.md §2.2), about `beam_elements` elements with a
    /// node at each station of `beam_table` ([`Elements::at_stations`]). Table 1
    /// describes the root section: ω_θ and σ ω_θ are the uncoupled frequencies of the
    /// uniform beam of its properties and the length L = s/cos Λ_ea; the tip's are the
    /// root's times `beam_taper` (all 1 by default: a uniform beam), linear between.
    pub fn of_config(cfg: &Config, chord: f64) -> Self {
        let plan = Planform {
            root_chord: chord,
            semispan: cfg.aspect_ratio * chord,
            root_y: 0.5 * cfg.body_diameter_ratio * chord,
            taper_ratio: cfg.taper_ratio,
            sweep_deg: cfg.sweep_deg,
        };
        let tan = plan.tan_sweep_at(0.5 * (1.0 + cfg.a));
        // s/cos Λ_ea, exactly s when unswept.
        let length = plan.semispan * (1.0 + tan * tan).sqrt();
        let section = Section::from_table1(cfg, length);
        let t = &cfg.beam_taper;
        let tip = Section {
            mass: section.mass * t.mass,
            inertia: section.inertia * t.inertia,
            unbalance: section.unbalance * t.mass,
            ei: section.ei * t.ei,
            gj: section.gj * t.gj,
        };
        let sweep = tan.atan();
        // The local axis's shift at the table's stations (Δa in b = 1; none without one).
        let shifts: Vec<f64> = if cfg.beam_table.iter().any(|r| r.ea_shift != 0.0) {
            cfg.beam_table.iter().map(|r| r.ea_shift).collect()
        } else {
            Vec::new()
        };
        let station_at: Vec<f64> = cfg.beam_table.iter().map(|r| r.station * length).collect();
        let shift_at = |s: f64| axis_shift_of(&station_at, &shifts, s);
        let flap = cfg.flap.is_free().then(|| {
            let f = &cfg.flap;
            let (sn, cs) = sweep.sin_cos();
            let x_ea = 0.5 * (1.0 + cfg.a) * chord;
            let y_at = |eta: f64| plan.root_y + eta * plan.semispan;
            let station = f.hinge_station().expect("a free flap");
            let hinge = |eta: f64| [plan.x_at(y_at(eta), station), y_at(eta), 0.0];
            let h = [hinge(f.span_start), hinge(f.span_end)];
            // A point's station is its projection on the axis from (x_ea, y_root), its arm
            // the component along ê_n (as the coupling's beam_station).
            let along = |p: &[f64; 3]| (p[0] - x_ea) * sn + (p[1] - plan.root_y) * cs;
            let arm = |p: &[f64; 3]| (p[0] - x_ea) * cs - (p[1] - plan.root_y) * sn;
            let (start, end) = (along(&h[0]).clamp(0.0, length), along(&h[1]).clamp(0.0, length));
            BeamFlap {
                start,
                end,
                // From the local axis at the flap's ends ([`Beam::flap_arm`] between them).
                arm: [arm(&h[0]) - shift_at(start), arm(&h[1]) - shift_at(end)],
                unbalance: f.unbalance,
                gyration: f.gyration,
                frequency: f.frequency_ratio,
                hinge: h,
            }
        });
        // Table 1 units: M in m·b, I_p in m·b³ of the root's m (b = 1); the station η of the
        // exposed semispan lies at ηL along the straight axis.
        let masses = cfg
            .point_masses
            .iter()
            .map(|p| BeamMass {
                station: p.station * length,
                mass: p.mass * section.mass,
                offset: p.offset,
                inertia: p.inertia * section.mass,
            })
            .collect();
        // A spanwise table: the ratios of its rows times the root's (S_α follows m, its
        // arm x_α + Δx_α).
        let stations: Vec<(f64, Section)> = cfg
            .beam_table
            .iter()
            .map(|r| {
                let at = Section {
                    mass: section.mass * r.mass,
                    inertia: section.inertia * r.inertia,
                    unbalance: section.unbalance * r.mass + section.mass * r.mass * r.cg_shift,
                    ei: section.ei * r.ei,
                    gj: section.gj * r.gj,
                };
                (r.station * length, at)
            })
            .collect();
        let tip = stations.last().map_or(tip, |s| s.1);
        let elements = Elements::of_config(cfg, length);
        Beam { section, tip, root: plan.root_y, length, sweep, elements, flap, masses, stations, shifts }
    }

    /// The local elastic axis's distance d aft of the straight axis at station `s` (along
    /// ê_n, b): linear between the table's stations, a step's two rows as `section_at`
    /// takes them (the inboard row's value at the step itself), 0 without shifts. A point
    /// r at arm n from the straight axis is n − d(s) aft of the section's axis
    /// ([`crate::aeroelastic::coupling::point_motion`]).
    pub fn axis_shift(&self, s: f64) -> f64 {
        if self.shifts.is_empty() {
            return 0.0;
        }
        let at: Vec<f64> = self.stations.iter().map(|r| r.0).collect();
        axis_shift_of(&at, &self.shifts, s)
    }

    /// The hinge's distance aft of the local elastic axis at station `s` on `flap`: the
    /// hinge's arm from the straight axis (linear in s: both lines are straight) less
    /// d(s), exact where d is not linear over the flap (the ends' `arm` alone would take
    /// d linear between them).
    pub fn flap_arm(&self, flap: &BeamFlap, s: f64) -> f64 {
        let t = ((s - flap.start) / (flap.end - flap.start)).clamp(0.0, 1.0);
        let d = flap.arm[0] + t * (flap.arm[1] - flap.arm[0]);
        if self.shifts.is_empty() {
            return d;
        }
        let ends = self.axis_shift(flap.start) + t * (self.axis_shift(flap.end) - self.axis_shift(flap.start));
        d + ends - self.axis_shift(s)
    }

    /// The section at station `s`, a fraction `t` = s/L of the way to the tip (each
    /// caller's own t, so that a beam without stations is the linear one bit for bit).
    fn section_at(&self, t: f64, s: f64) -> Section {
        let rows = &self.stations;
        if rows.is_empty() {
            return self.section.lerp(&self.tip, t);
        }
        // The piece [s_i, s_{i+1}] holding s, of positive length (a step's two rows
        // share an s: the piece after it starts at the second).
        let i = rows.windows(2).position(|w| s <= w[1].0 && w[1].0 > w[0].0).unwrap_or(rows.len() - 2);
        let ((s0, a), (s1, b)) = (rows[i], rows[i + 1]);
        a.lerp(&b, ((s - s0) / (s1 - s0)).clamp(0.0, 1.0))
    }

    /// The parts [ξ_a, ξ_b] of element `e` between the stations inside it, where the
    /// properties are linear ([(0, 1)] without: the stations are nodes, but for one
    /// within [`NODE_SPACING`] of another): the Gauss rule on each is exact.
    fn pieces(&self, e: usize) -> Vec<(f64, f64)> {
        let h = self.elements.length(e);
        let (lo, hi) = (self.elements.node(e), self.elements.node(e + 1));
        let mut cuts = vec![0.0];
        for &(st, _) in &self.stations {
            let xi = (st - lo) / h;
            if st > lo && st < hi && xi > cuts[cuts.len() - 1] + 1e-12 && xi < 1.0 - 1e-12 {
                cuts.push(xi);
            }
        }
        cuts.push(1.0);
        cuts.windows(2).map(|w| (w[0], w[1])).collect()
    }

    /// The flap's inertia about its hinge, M_ββ = ∫ I_β ds (0 without a free flap).
    pub fn flap_inertia(&self) -> f64 {
        self.flap.as_ref().map_or(0.0, |f| f.inertia(self))
    }

    /// The hinge spring K_β = ω_β² M_ββ (0 without a free flap): the flap's hinge moment
    /// is K_β (β_c − β) with β_c the commanded angle (0 for a passive flap;
    /// docs/method.md §3.10).
    pub fn hinge_stiffness(&self) -> f64 {
        self.flap.as_ref().map_or(0.0, |f| f.frequency * f.frequency * f.inertia(self))
    }

    /// Degrees of freedom: 3 a free node, and β with a flap.
    pub fn dofs(&self) -> usize {
        3 * self.elements.count() + usize::from(self.flap.is_some())
    }

    /// Calls `f(section, weight, s)` at the 4-point Gauss points of every piece of every
    /// element between the table's stations ([`Beam::pieces`]), the weight the length it
    /// stands for, s the station: the whole span's integrals, exact for a linear property
    /// times a cubic on each piece.
    fn over_span(&self, mut f: impl FnMut(&Section, f64, f64)) {
        for e in 0..self.elements.count() {
            let h = self.elements.length(e);
            for (lo, hi) in self.pieces(e) {
                for &(g, gw) in &GAUSS4 {
                    let (xi, wt) = (lo + g * (hi - lo), gw * (hi - lo));
                    let st = self.elements.station(e, xi);
                    f(&self.section_at(st / self.length, st), wt * h, st);
                }
            }
        }
    }

    /// Calls `f(section, weight, element, ξ)` at the 4-point Gauss points of each
    /// element's part that the flap covers, the weight the length it stands for: exact
    /// for the flap's integrands (a linear property times a linear arm times a cubic).
    fn over_flap(&self, flap: &BeamFlap, mut f: impl FnMut(&Section, f64, usize, f64)) {
        let el = &self.elements;
        for e in 0..el.count() {
            let (lo, hi) = (el.node(e).max(flap.start), el.node(e + 1).min(flap.end));
            if hi <= lo {
                continue;
            }
            for &(g, wt) in &GAUSS4 {
                let st = lo + g * (hi - lo);
                let section = self.section_at(st / self.length, st);
                f(&section, wt * (hi - lo), e, el.local(e, st).clamp(0.0, 1.0));
            }
        }
    }

    /// The unit vector along the axis, ê_s = (sin Λ_ea, cos Λ_ea, 0), and the one normal
    /// to it in the wing plane, aft, ê_n = (cos Λ_ea, −sin Λ_ea, 0) (ê_n × ê_s = ẑ).
    pub fn axes(&self) -> ([f64; 3], [f64; 3]) {
        let (s, c) = self.sweep.sin_cos();
        ([s, c, 0.0], [c, -s, 0.0])
    }

    /// Checks the sizes.
    pub fn validate(&self) -> Result<()> {
        for s in [&self.section, &self.tip].into_iter().chain(self.stations.iter().map(|(_, s)| s)) {
            for (name, v) in [
                ("beam.mass", s.mass),
                ("beam.inertia", s.inertia),
                ("beam.ei", s.ei),
                ("beam.gj", s.gj),
                ("beam.length", self.length),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(Error::invalid(name, short(v), "a finite number > 0"));
                }
            }
            if !(s.unbalance.is_finite() && s.unbalance * s.unbalance < s.mass * s.inertia) {
                return Err(Error::invalid(
                    "beam.unbalance",
                    short(s.unbalance),
                    "|S_α| < √(m I_α): a positive inertia about the c.g.",
                ));
            }
        }
        if !(self.sweep.is_finite() && self.sweep.abs() < 1.5) {
            return Err(Error::invalid("beam.sweep", short(self.sweep), "an angle in (−1.5, 1.5) rad"));
        }
        // 1000 elements and a node at each station of a table of at most MAX_ROWS rows.
        let most = 1000 + crate::config::beam_table::MAX_ROWS;
        let n = self.elements.count();
        if !(1..=most).contains(&n) {
            return Err(Error::invalid("beam.elements", n, format!("an integer in [1, {most}]")));
        }
        let runs = &self.elements.runs;
        let end = runs[runs.len() - 1].end;
        if runs[0].start != 0.0 || (end - self.length).abs() > 1e-12 * self.length {
            return Err(Error::invalid("beam.elements", short(end), "nodes from 0 to the beam's length"));
        }
        Ok(())
    }

    /// Global mass and stiffness matrices at the free degrees of freedom (the root node
    /// is clamped): 3 per node, [w, w′, θ], and β last with a flap.
    pub fn matrices(&self) -> (Mat<f64>, Mat<f64>) {
        let n = self.dofs();
        let mut m = Mat::<f64>::zeros(n, n);
        let mut k = Mat::<f64>::zeros(n, n);
        let uniform = self.section == self.tip && self.stations.is_empty();
        for e in 0..self.elements.count() {
            let h = self.elements.length(e);
            // Element dofs [w₁, w′₁, θ₁, w₂, w′₂, θ₂] → global index (node·3 + local) − 3.
            let dofs = [3 * e, 3 * e + 1, 3 * e + 2, 3 * e + 3, 3 * e + 4, 3 * e + 5];
            let mut me = [[0.0; 6]; 6];
            let mut ke = [[0.0; 6]; 6];
            for (a, b) in self.pieces(e) {
                for &(g, gw) in &GAUSS4 {
                    let (xi, wt) = (a + g * (b - a), gw * (b - a));
                    // The properties at this point (the root's, unchanged, for a uniform beam).
                    let local;
                    let s = if uniform {
                        &self.section
                    } else {
                        local = self.section_at(self.elements.fraction(e, xi), self.elements.station(e, xi));
                        &local
                    };
                    let (nw, _, ddw) = hermite(xi, h);
                    let nt = [1.0 - xi, xi];
                    let dnt = [-1.0 / h, 1.0 / h];
                    // Interpolation vectors over the 6 element dofs.
                    let w = [nw[0], nw[1], 0.0, nw[2], nw[3], 0.0];
                    let wdd = [ddw[0], ddw[1], 0.0, ddw[2], ddw[3], 0.0];
                    let t = [0.0, 0.0, nt[0], 0.0, 0.0, nt[1]];
                    let dt = [0.0, 0.0, dnt[0], 0.0, 0.0, dnt[1]];
                    for i in 0..6 {
                        for j in 0..6 {
                            me[i][j] += wt
                                * h
                                * (s.mass * w[i] * w[j] - s.unbalance * (w[i] * t[j] + t[i] * w[j])
                                    + s.inertia * t[i] * t[j]);
                            ke[i][j] += wt * h * (s.ei * wdd[i] * wdd[j] + s.gj * dt[i] * dt[j]);
                        }
                    }
                }
            }
            for i in 0..6 {
                for j in 0..6 {
                    // The root node's dofs (global 0..3) are clamped: skip them.
                    if dofs[i] < 3 || dofs[j] < 3 {
                        continue;
                    }
                    m[(dofs[i] - 3, dofs[j] - 3)] += me[i][j];
                    k[(dofs[i] - 3, dofs[j] - 3)] += ke[i][j];
                }
            }
        }
        for p in &self.masses {
            self.add_mass(p, &mut m);
        }
        if let Some(flap) = &self.flap {
            self.add_flap(flap, &mut m, &mut k);
        }
        (m, k)
    }

    /// The element and the local ξ ∈ [0, 1] of station s (the last element's end at the
    /// tip).
    fn element_at(&self, s: f64) -> (usize, f64) {
        let (e, xi) = self.elements.locate(s);
        (e, xi.clamp(0.0, 1.0))
    }

    /// A point mass's terms ([`BeamMass`]) through the element's shape functions at its
    /// station (a mass at the clamped root adds nothing).
    fn add_mass(&self, p: &BeamMass, m: &mut Mat<f64>) {
        let (e, xi) = self.element_at(p.station);
        let (nw, _, _) = hermite(xi, self.elements.length(e));
        let nt = [1.0 - xi, xi];
        // [w₁, w′₁, θ₁, w₂, w′₂, θ₂] of the element: the motion w and θ at the station.
        let w = [nw[0], nw[1], 0.0, nw[2], nw[3], 0.0];
        let t = [0.0, 0.0, nt[0], 0.0, 0.0, nt[1]];
        let dofs = [3 * e, 3 * e + 1, 3 * e + 2, 3 * e + 3, 3 * e + 4, 3 * e + 5];
        let pitch = p.inertia + p.mass * p.offset * p.offset;
        for i in 0..6 {
            for j in 0..6 {
                if dofs[i] < 3 || dofs[j] < 3 {
                    continue;
                }
                let v = p.mass * w[i] * w[j] - p.mass * p.offset * (w[i] * t[j] + t[i] * w[j]) + pitch * t[i] * t[j];
                m[(dofs[i] - 3, dofs[j] - 3)] += v;
            }
        }
    }

    /// The flap's rows and columns (the [`BeamFlap`] doc): M_wβ = −∫S_β N_w, M_θβ =
    /// ∫(I_β + d S_β) N_θ, M_ββ = ∫I_β, K_ββ = ω_β² M_ββ.
    fn add_flap(&self, flap: &BeamFlap, m: &mut Mat<f64>, k: &mut Mat<f64>) {
        let b = 3 * self.elements.count();
        let (xb, rb2) = (flap.unbalance, flap.gyration * flap.gyration);
        self.over_flap(flap, |s, wt, e, xi| {
            let (st, h) = (self.elements.station(e, xi), self.elements.length(e));
            let d = self.flap_arm(flap, st);
            let (sb, ib) = (s.mass * xb, s.mass * rb2);
            let (nw, _, _) = hermite(xi, h);
            let nt = [1.0 - xi, xi];
            for (node, off) in [(e, 0), (e + 1, 2)] {
                if node == 0 {
                    continue; // the clamped root
                }
                let g = 3 * (node - 1);
                let (w, slope, theta) = (-sb * nw[off], -sb * nw[off + 1], (ib + d * sb) * nt[off / 2]);
                for (dof, v) in [(g, w), (g + 1, slope), (g + 2, theta)] {
                    m[(dof, b)] += wt * v;
                    m[(b, dof)] += wt * v;
                }
            }
            m[(b, b)] += wt * ib;
        });
        k[(b, b)] = self.hinge_stiffness();
    }

    /// The `count` lowest modes, mass-normalised.
    pub fn modes(&self, count: usize) -> Result<StructuralModes> {
        self.validate()?;
        let n = self.dofs();
        let b = 3 * self.elements.count();
        if count == 0 || count > n {
            return Err(Error::invalid(
                "struct_modes",
                count,
                format!("an integer in [1, {n}] for {} beam elements", self.elements.count()),
            ));
        }
        let (m, k) = self.matrices();
        let (values, vt) = match crate::structure::subspace::lowest(&k, &m, count) {
            Some(pairs) => pairs,
            None => dense_modes(&m, &k, count)?,
        };
        let mut frequencies = Vec::with_capacity(count);
        let mut shapes = Mat::<f64>::zeros(n, count);
        for c in 0..count {
            frequencies.push(values[c].max(0.0).sqrt());
            // Sign: positive tip deflection, or positive tip twist for a torsion mode.
            let (tw, tt) = (vt[(b - 3, c)], vt[(b - 1, c)]);
            let sign = if tw.abs() > 1e-8 * tt.abs() { tw.signum() } else { tt.signum() };
            for r in 0..n {
                shapes[(r, c)] = sign * vt[(r, c)];
            }
        }
        Ok(StructuralModes { beam: self.clone(), frequencies, modal_mass: vec![1.0; count], shapes })
    }
}

/// The `count` lowest eigenpairs of K v = ω² M v by the dense solver: (ω², v with
/// vᵀ M v = 1 as columns). For what [`crate::structure::subspace::lowest`] declines.
pub(crate) fn dense_modes(m: &Mat<f64>, k: &Mat<f64>, count: usize) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = m.nrows();
    // K v = ω² M v  ⇔  (L⁻¹ K L⁻ᵀ) u = ω² u with M = L Lᵀ, v = L⁻ᵀ u.
    let llt = m.llt(Side::Lower).map_err(|e| Error::Numerical { what: format!("beam mass matrix: {e:?}") })?;
    let l = llt.L().to_owned();
    let mut linv = Mat::<f64>::identity(n, n);
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), linv.as_mut(), faer::Par::Seq);
    let a = &linv * k * linv.transpose();
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let eig =
        sym.self_adjoint_eigen(Side::Lower).map_err(|e| Error::Numerical { what: format!("beam modes: {e:?}") })?;
    let values = eig.S().column_vector().iter().take(count).copied().collect();
    Ok((values, linv.transpose() * eig.U().subcols(0, count)))
}

impl StructuralModes {
    /// Number of modes n_q.
    pub fn count(&self) -> usize {
        self.frequencies.len()
    }

    /// The flap's rotation β in `mode` (0 without a free flap).
    pub fn flap_rotation(&self, mode: usize) -> f64 {
        match self.beam.flap {
            Some(_) => self.shapes[(3 * self.beam.elements.count(), mode)],
            None => 0.0,
        }
    }

    /// Each mode's share of the wing's mass in plunge and of its pitch inertia about the
    /// elastic axis, the modal effective masses over their totals: (rᵀMφ_i)²/(rᵀMr)
    /// for the rigid translation and twist r of [`StructuralModes::rigid_participation`]
    /// (the shapes are mass-normalised), rᵀMr = ∫m ds + ΣM_p and ∫I_α ds + Σ(I_p + M_p x_p²).
    /// Over every mode the shares add up to 1 but for the clamped root element's part
    /// (the rigid field is not in the elements' space there). With a shifted axis
    /// (`ea_shift`) the twist is θ = 1 about each section's own axis, a field of the
    /// elements' space (the rigid twist about the straight axis, w = −d(s), is not where
    /// d steps), and I_α is about that axis.
    pub fn mass_shares(&self) -> Vec<[f64; 2]> {
        let b = &self.beam;
        let (mut mass, mut inertia) = (0.0, 0.0);
        b.over_span(|sec, w, _| {
            mass += w * sec.mass;
            inertia += w * sec.inertia;
        });
        for p in &b.masses {
            mass += p.mass;
            inertia += p.inertia + p.mass * p.offset * p.offset;
        }
        (0..self.count())
            .map(|i| {
                let (r, _) = self.participation(i);
                [r[0] * r[0] / mass, r[2] * r[2] / inertia]
            })
            .collect()
    }

    /// The root's share of a unit acceleration of mode `mode`: rᵀ M φ for the three
    /// rigid motions of the clamped section, the translation w = 1, the rotation about ê_n
    /// (w = s, w′ = 1: tip up) and the twist about the straight axis ê_s through the root
    /// (θ = 1: nose up; w = −d(s) at a section whose axis is d aft of it), by the mass
    /// matrix's own terms and quadrature ([`Beam::matrices`]): [∫(m w − S_α θ − S_β β),
    /// ∫(m w − S_α θ − S_β β) s, ∫(I_α θ − S_α w + (I_β + d_h S_β) β) − ∫d (m w − S_α θ −
    /// S_β β)], the β terms over the flap (d_h the hinge aft of the local axis), point
    /// masses alike. The inertia force of q̈ on the root is then −(rᵀ M φ) q̈: the root's
    /// shear, bending moment and torque (about the root's axis line, as the air's) from
    /// the structure's motion.
    pub fn rigid_participation(&self, mode: usize) -> [f64; 3] {
        let (out, moment) = self.participation(mode);
        if self.beam.shifts.is_empty() {
            return out;
        }
        [out[0], out[1], out[2] - moment]
    }

    /// [`StructuralModes::rigid_participation`] with the twist about each section's own
    /// axis, and ∫d (m w − S_α θ − S_β β) (+ Σ d M_p (w − x_p θ)): the vertical inertia's
    /// moment about the straight axis from the local axes' shift (0 without one).
    fn participation(&self, mode: usize) -> ([f64; 3], f64) {
        let b = &self.beam;
        let shifted = !b.shifts.is_empty();
        let mut out = [0.0; 3];
        let mut moment = 0.0;
        b.over_span(|sec, w, st| {
            let m = self.at(mode, st);
            let vertical = sec.mass * m.w - sec.unbalance * m.theta;
            out[0] += w * vertical;
            out[1] += w * vertical * st;
            out[2] += w * (sec.inertia * m.theta - sec.unbalance * m.w);
            if shifted {
                moment += w * b.axis_shift(st) * vertical;
            }
        });
        for p in &b.masses {
            let m = self.at(mode, p.station);
            let vertical = p.mass * (m.w - p.offset * m.theta);
            out[0] += vertical;
            out[1] += vertical * p.station;
            out[2] += (p.inertia + p.mass * p.offset * p.offset) * m.theta - p.mass * p.offset * m.w;
            if shifted {
                moment += b.axis_shift(p.station) * vertical;
            }
        }
        if let Some(flap) = &b.flap {
            let beta = self.flap_rotation(mode);
            let (xb, rb2) = (flap.unbalance, flap.gyration * flap.gyration);
            b.over_flap(flap, |sec, wt, e, xi| {
                let st = b.elements.station(e, xi);
                let d = b.flap_arm(flap, st);
                let (sb, ib) = (sec.mass * xb, sec.mass * rb2);
                out[0] -= wt * sb * beta;
                out[1] -= wt * sb * beta * st;
                out[2] += wt * (ib + d * sb) * beta;
                if shifted {
                    moment -= wt * b.axis_shift(st) * sb * beta;
                }
            });
        }
        (out, moment)
    }

    /// w, w′ and θ of `mode` at station s along the beam from its root (s = y − y_root
    /// for an unswept beam), from the element shape functions (this is G of Eq. 21).
    /// Outside the beam (s ≤ 0) the section does not move; beyond the tip it moves with
    /// the tip section.
    pub fn at(&self, mode: usize, s: f64) -> SectionMotion {
        let b = &self.beam;
        let t = s / b.length;
        if t <= 0.0 {
            return SectionMotion::default();
        }
        let (e, xi) = b.elements.locate(s);
        let (nw, dw, _) = hermite(xi, b.elements.length(e));
        let dof = |node: usize, local: usize| -> f64 {
            if node == 0 {
                0.0
            } else {
                self.shapes[(3 * (node - 1) + local, mode)]
            }
        };
        let (w1, s1, t1) = (dof(e, 0), dof(e, 1), dof(e, 2));
        let (w2, s2, t2) = (dof(e + 1, 0), dof(e + 1, 1), dof(e + 1, 2));
        SectionMotion {
            w: nw[0] * w1 + nw[1] * s1 + nw[2] * w2 + nw[3] * s2,
            slope: dw[0] * w1 + dw[1] * s1 + dw[2] * w2 + dw[3] * s2,
            theta: (1.0 - xi) * t1 + xi * t2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default wing with the default flap (c_f 0.2 over the outer half), free.
    fn flapped() -> Config {
        let mut cfg = Config::default();
        cfg.flap.chord_fraction = 0.2;
        cfg
    }

    #[test]
    fn the_root_s_share_of_a_mode_is_its_effective_mass() {
        // A uniform cantilever with its c.g. on the elastic axis: bending and torsion
        // part. For mass-normalised modes L_i² is the mode's effective mass: the
        // Euler–Bernoulli beam's first two bending modes carry 0.6131 and 0.1883 of
        // m L, the uniform rod's first torsion mode 8/π² = 0.8106 of I_α L. 30 elements
        // reproduce them within 2e-4 (the modes' discretisation error, and the four
        // digits of the bending values).
        let cfg = Config { x_alpha: 0.0, beam_elements: 30, ..Config::default() };
        let beam = Beam::of_config(&cfg, crate::geometry::CHORD);
        let modes = beam.modes(6).unwrap();
        let (mass, inertia, l) = (beam.section.mass * beam.length, beam.section.inertia * beam.length, beam.length);
        let shares: Vec<[f64; 3]> = (0..6).map(|i| modes.rigid_participation(i)).collect();
        // The modes' order: bending 1 (σ = 0.4), torsion 1, bending 2, ...: identify them
        // by which share is nonzero.
        let bending: Vec<&[f64; 3]> = shares.iter().filter(|r| r[2].abs() < 1e-9 * r[0].abs().max(1.0)).collect();
        let torsion: Vec<&[f64; 3]> = shares.iter().filter(|r| r[0].abs() < 1e-9 * r[2].abs().max(1.0)).collect();
        assert!(bending.len() >= 2 && !torsion.is_empty(), "{shares:?}");
        let b1 = bending[0][0].powi(2) / mass;
        let b2 = bending[1][0].powi(2) / mass;
        let t1 = torsion[0][2].powi(2) / inertia;
        assert!((b1 - 0.613_1).abs() < 2e-4, "first bending mode's effective mass {b1}");
        assert!((b2 - 0.188_3).abs() < 2e-4, "second bending mode's effective mass {b2}");
        let exact = 8.0 / std::f64::consts::PI.powi(2);
        assert!((t1 - exact).abs() < 2e-4, "first torsion mode's effective inertia {t1} against {exact}");
        // The moment row is the force row's first moment: the bending modes' moment over
        // force lies within the span, (0, L).
        for r in &bending {
            assert!(r[1] / r[0] > 0.0 && r[1] / r[0] < l, "{r:?}");
        }
    }

    #[test]
    fn the_nodes_follow_the_stations() {
        // Without stations inside: the uniform nodes e · (L/n_e), bit for bit.
        let l = 7.3;
        let h = l / 50.0;
        for el in [Elements::uniform(l, 50), Elements::at_stations(l, &[0.0, 1.0, 1.0], 50)] {
            assert_eq!(el.count(), 50);
            for (e, x) in el.nodes().iter().enumerate() {
                assert_eq!(*x, e as f64 * h);
            }
        }
        // Stations at η = 0.2 (a step: twice), 0.53: nodes, ⌈50 Δη⌉ = 10, 17, 24 elements
        // between them, none longer than L/50.
        let el = Elements::at_stations(l, &[0.0, 0.2, 0.2, 0.53, 1.0], 50);
        assert_eq!(el.count(), 51);
        let nodes = el.nodes();
        assert_eq!((nodes[0], nodes[10], nodes[27]), (0.0, 0.2 * l, 0.53 * l));
        assert!((nodes[51] - l).abs() < 1e-12 * l);
        for (e, w) in nodes.windows(2).enumerate() {
            assert!(w[1] > w[0] && w[1] - w[0] <= h * (1.0 + 1e-12), "{e}: {w:?}");
            assert!((el.length(e) - (w[1] - w[0])).abs() < 1e-12 * l);
            // The lookup finds the element of a station inside it; a node is the end of
            // one of its two elements (round-off picks which), a station's node the start
            // of the run after it.
            let (f, xi) = el.locate(0.5 * (w[0] + w[1]));
            assert!(f == e && (xi - 0.5).abs() < 1e-9, "{e}: {f} {xi}");
            let (f, xi) = el.locate(w[0]);
            assert!((f == e || f + 1 == e) && (el.station(f, xi) - w[0]).abs() < 1e-12 * l, "{e}: {f} {xi}");
            if e == 10 || e == 27 {
                assert_eq!((f, xi), (e, 0.0));
            }
            assert!((el.station(e, 0.25) - (w[0] + 0.25 * (w[1] - w[0]))).abs() < 1e-12 * l);
        }
        assert_eq!(el.locate(-1.0).0, 0);
        assert_eq!(el.locate(2.0 * l), (50, 1.0));
        // Bounded: each interval at least one element, n_e + intervals − 1 at most (200
        // rows of 1000 elements); a station within 1e-3 L/n_e of the last node is not one.
        let many: Vec<f64> = (0..200).map(|i| i as f64 / 199.0).collect();
        assert_eq!(Elements::at_stations(l, &many, 2).count(), 199);
        let most = Elements::at_stations(l, &many, 1000).count();
        assert!((1000..1000 + 199).contains(&most), "{most}");
        assert_eq!(Elements::at_stations(l, &[0.0, 0.5, 0.5 + 1e-9, 1.0 - 1e-9, 1.0], 50).count(), 50);
    }

    #[test]
    fn the_flap_rows_are_its_inertia_in_rigid_motions() {
        // A uniform beam: under a unit rigid plunge (w = 1 at every node, no slope) the
        // flap's row sums to −∫S_β = −m x_β L_f; under a unit rigid twist to
        // ∫(I_β + d S_β) = m (r_β² + d x_β) L_f with d = (c − a) b; M_ββ = m r_β² L_f and
        // K_ββ = ω_β² M_ββ. Exact up to round-off (the Gauss rule is exact for these).
        let cfg = flapped();
        let beam = Beam::of_config(&cfg, crate::geometry::CHORD);
        let flap = beam.flap.clone().expect("a free flap");
        let (m, k) = beam.matrices();
        let b = 3 * beam.elements.count();
        assert_eq!(m.nrows(), b + 1);
        let mass = beam.section.mass;
        let span = flap.end - flap.start;
        assert!((span - 0.5 * beam.length).abs() < 1e-12);
        let d = (cfg.flap.hinge_position() - cfg.a) * 1.0;
        assert!((flap.arm[0] - d).abs() < 1e-12 && (flap.arm[1] - d).abs() < 1e-12);
        let plunge: f64 = (0..beam.elements.count()).map(|n| m[(b, 3 * n)]).sum();
        let twist: f64 = (0..beam.elements.count()).map(|n| m[(b, 3 * n + 2)]).sum();
        let (xb, rb2) = (cfg.flap.unbalance, cfg.flap.gyration * cfg.flap.gyration);
        assert!((plunge + mass * xb * span).abs() < 1e-12 * mass * span);
        assert!((twist - mass * (rb2 + d * xb) * span).abs() < 1e-12 * mass * span);
        assert!((m[(b, b)] - mass * rb2 * span).abs() < 1e-12 * mass * rb2 * span);
        let ratio = cfg.flap.frequency_ratio;
        assert!((k[(b, b)] / m[(b, b)] - ratio * ratio).abs() < 1e-12);
        // Symmetric, and the beam's own block untouched.
        let plain = Beam::of_config(&Config::default(), crate::geometry::CHORD).matrices();
        for i in 0..b {
            for j in 0..b {
                assert_eq!(m[(i, j)], plain.0[(i, j)]);
                assert_eq!(k[(i, j)], plain.1[(i, j)]);
            }
            assert_eq!(m[(i, b)], m[(b, i)]);
        }
    }

    #[test]
    fn a_massless_uncoupled_flap_has_its_own_frequency() {
        // With x_β = 0 and a vanishing coupling (the hinge on the elastic axis is not
        // allowed, so r_β small), the flap's mode is ω_β to O(r_β²) and the beam's are
        // the plain ones: with r_β = 1e-3 the beam's first four frequencies move by
        // less than 1e-5 (relative; the coupling term (I_β + d S_β)² / I_β = I_β).
        let mut cfg = flapped();
        cfg.flap.unbalance = 0.0;
        cfg.flap.gyration = 1e-3;
        cfg.flap.frequency_ratio = 3.3;
        let flapped = Beam::of_config(&cfg, crate::geometry::CHORD).modes(6).unwrap();
        let plain = Beam::of_config(&Config::default(), crate::geometry::CHORD).modes(5).unwrap();
        let flap_mode =
            (0..6).max_by(|&i, &j| flapped.flap_rotation(i).abs().total_cmp(&flapped.flap_rotation(j).abs())).unwrap();
        assert!((flapped.frequencies[flap_mode] / 3.3 - 1.0).abs() < 1e-3, "{:?}", flapped.frequencies);
        let others: Vec<f64> = (0..6).filter(|&i| i != flap_mode).map(|i| flapped.frequencies[i]).collect();
        for (a, b) in others.iter().zip(&plain.frequencies) {
            assert!((a / b - 1.0).abs() < 1e-5, "{a} {b}");
        }
    }
}
