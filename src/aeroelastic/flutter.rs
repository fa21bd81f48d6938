//! The stability sweep: P-method eigenvalues over the speed, branch tracking, and the
//! flutter crossing (docs/method.md §3.8).
//!
//! At each speed U the eigenvalues of the real state matrix A(U) = −P⁻¹R are the true
//! (P-method) roots: no frequency matching. The structural branches start at ±iω_i near
//! U → 0 and are followed by continuity of the eigenvector (the modal assurance criterion
//! on the structural part of the state) and of the eigenvalue (against a linear
//! prediction), never by sorting; where the match is ambiguous the step is halved.
//! Flutter is a structural branch's Re λ crossing zero upward, refined by bisection on U
//! along the tracked branch. The U-g and U-ω graphs are Re λ/ω_θ and Im λ/ω_θ (ω_θ = 1).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};

use faer::{c64, Mat};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// One eigenvalue with the structural part of its eigenvector.
#[derive(Debug, Clone)]
struct Root {
    lambda: c64,
    shape: Vec<c64>,
}

/// A structural branch over the speeds of the sweep: of the 3-D model, or of the 2-D
/// typical section ([`crate::reference::typical_section`]), numbered alike.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Branch {
    /// The in-vacuo mode the branch starts from (1 = the lowest).
    pub mode: usize,
    /// Speeds U/(bω_θ).
    pub speed: Vec<f64>,
    /// Re λ/ω_θ (the U-g graph).
    pub damping: Vec<f64>,
    /// Im λ/ω_θ (the U-ω graph).
    pub frequency: Vec<f64>,
    /// Empty for a P-method sweep (every value is a root). The typical section's p-k
    /// solution (Theodorsen) flags each speed: false where the p-k equations have no
    /// solution near the branch, and the values there are only indicative.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub converged: Vec<bool>,
}

/// A crossing of the imaginary axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlutterPoint {
    /// U_F/(bω_θ).
    pub speed: f64,
    /// ω_F/ω_θ.
    pub frequency: f64,
    /// k_F = ω_F b / U_F.
    pub reduced_frequency: f64,
    /// The branch (its in-vacuo mode, 1 = the lowest).
    pub branch: usize,
    /// Estimated discretisation error of `speed` (absolute, in bω_θ) from a second run
    /// on a refined mesh ([`crate::mesh_error`]); `None` when not computed.
    #[serde(default)]
    pub speed_error: Option<f64>,
    /// The ROM's crossing U/(bω_θ) when `speed` is the full-order model's flutter point
    /// found from it ([`crate::aeroelastic::harmonic`]); `None` when `speed` is the
    /// crossing itself.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rom_speed: Option<f64>,
    /// ω/ω_θ of the ROM's crossing, beside `rom_speed`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rom_frequency: Option<f64>,
}

impl FlutterPoint {
    /// A crossing of `branch` (1 = the lowest in-vacuo mode) at `speed` and `frequency`,
    /// its own point (no error estimate, no full-order refinement yet).
    pub fn crossing(speed: f64, frequency: f64, branch: usize) -> Self {
        FlutterPoint {
            speed,
            frequency,
            reduced_frequency: frequency / speed,
            branch,
            speed_error: None,
            rom_speed: None,
            rom_frequency: None,
        }
    }

    /// The speed at which the ROM's flutter root is neutral: its crossing (`rom_speed`)
    /// when `speed` is the full-order point, else `speed`. The roots, the mode view, the
    /// free response and the exported state space are the ROM's, and are taken there.
    pub fn neutral_speed(&self) -> f64 {
        self.rom_speed.unwrap_or(self.speed)
    }
}

/// The result of a sweep.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Sweep {
    /// Structural branches.
    pub branches: Vec<Branch>,
    /// The flutter point: the lowest-speed oscillatory crossing (ω > 0; a real root's
    /// crossing is divergence) between the first and the last speed when every branch is
    /// stable at the first; `None` when there is none, or when a
    /// branch is already unstable at the first speed (the flutter speed is below the
    /// range: [`Sweep::unstable_at_start`]).
    pub flutter: Option<FlutterPoint>,
    /// Every upward crossing found, by speed.
    pub crossings: Vec<FlutterPoint>,
    /// The branches (their in-vacuo modes) already unstable at the first speed: they
    /// crossed below the swept range, which is not searched.
    #[serde(default)]
    pub unstable_at_start: Vec<usize>,
    /// Every root at every speed of the grid (re, im), when asked for.
    pub roots: Option<Vec<Vec<[f64; 2]>>>,
}

/// The system to sweep: its state matrix at a speed and where its structural
/// coordinates sit in the state vector.
pub trait StateSystem {
    /// A(U), real square.
    fn state_matrix(&self, u: f64) -> Mat<f64>;
    /// Indices of the entries of the state vector used to compare eigenvectors (the
    /// structural displacements and velocities).
    fn structural_entries(&self) -> Vec<usize>;
    /// The in-vacuo frequencies the branches start from.
    fn vacuum_frequencies(&self) -> Vec<f64>;
    /// Whether the sweep has used up its eigen decompositions ([`evaluation_budget`]).
    fn exhausted(&self) -> bool {
        false
    }
    /// The same system as one that other threads may use, when it can be shared: the
    /// sweep then computes the grid's roots ahead on a second core (`Ahead`). `None`
    /// (the default): every root on the caller's thread.
    fn shared(&self) -> Option<&(dyn StateSystem + Sync)> {
        None
    }
}

/// Below this fraction of the highest in-vacuo frequency a crossing's ω is zero: a real
/// root crossed (divergence), not a flutter mode. A real root's Im λ is exactly 0 from
/// the Schur form's 1 × 1 blocks, so any threshold above round-off separates them.
pub const ZERO_FREQUENCY: f64 = 1e-9;

/// Most steps of the march from U ≈ 0 up to the first speed of the grid.
pub const MARCH_STEPS: usize = 200;
/// Most refinement steps of a crossing ([`refine_crossing`]).
pub const BISECTIONS: usize = 60;

/// The eigen decompositions of a sweep of `count` speeds from `min` to `max` when every
/// step is clear: each speed, the march from U ≈ 0 to the first (steps no longer than
/// the grid's, at most [`MARCH_STEPS`]) and the bisections of two crossings.
pub fn planned_evaluations(count: usize, min: f64, max: f64) -> usize {
    let step = (max - min) / count.saturating_sub(1).max(1) as f64;
    let march = if step > 0.0 { (min / step).ceil().min(MARCH_STEPS as f64) as usize } else { MARCH_STEPS };
    count.saturating_add(march + 2 * BISECTIONS)
}

/// The eigen decompositions a sweep may take: three times the planned ones, and one
/// more a speed for the roots kept. The step halving where the branches are not clear
/// takes the rest; a sweep that needs more stops with an error of `speeds.count` (a
/// denser grid is what helps), so that its time stays within three times
/// [`crate::resources`]' estimate.
pub fn evaluation_budget(count: usize, min: f64, max: f64) -> usize {
    planned_evaluations(count, min, max).saturating_mul(3).saturating_add(count)
}

/// A system that counts the state matrices asked of it against a budget, with the
/// grid's roots computed ahead when there are.
struct Counted<'a> {
    system: &'a dyn StateSystem,
    left: std::cell::Cell<usize>,
    ahead: Option<&'a Ahead<'a>>,
}

impl Counted<'_> {
    /// The roots at `u`, counted against the budget as a state matrix asked for (so the
    /// budget means the same whether they were computed ahead or here).
    fn roots(&self, u: f64, entries: &[usize]) -> Result<Vec<Root>> {
        if self.exhausted() {
            return Err(Error::Numerical {
                what: format!(
                    "{LOST} within the sweep's budget of eigen decompositions (halving the steps near U = {})",
                    crate::error::short(u)
                ),
            });
        }
        self.left.set(self.left.get().saturating_sub(1));
        match self.ahead.and_then(|a| a.take(u)) {
            Some(found) => found,
            None => roots_at(self.system, u, entries),
        }
    }
}

impl StateSystem for Counted<'_> {
    fn state_matrix(&self, u: f64) -> Mat<f64> {
        self.left.set(self.left.get().saturating_sub(1));
        self.system.state_matrix(u)
    }
    fn structural_entries(&self) -> Vec<usize> {
        self.system.structural_entries()
    }
    fn vacuum_frequencies(&self) -> Vec<f64> {
        self.system.vacuum_frequencies()
    }
    fn exhausted(&self) -> bool {
        self.left.get() == 0
    }
}

/// The roots at the grid's speeds computed on a second core while the sweep follows the
/// branches up from the first speed: the other side takes the [`AHEAD`] speeds above the
/// highest the sweep has asked for and computes them from the top down, so that the two
/// meet in the middle, each speed claimed by one side; then the next block. None is
/// computed twice but the one where they meet (the sweep does not wait for it: it
/// computes it too). The roots at a speed are a function of the speed alone
/// ([`roots_at`]), so the sweep's result is the same to the bit whichever side computed
/// them.
struct Ahead<'a> {
    speeds: &'a [f64],
    slots: Vec<Slot>,
    /// The highest index of `speeds` the sweep has asked for.
    reached: AtomicUsize,
    /// Set when the sweep is over (or failed): the other side stops.
    over: AtomicBool,
}

/// How many speeds above the sweep's the other side of `Ahead` may compute: a bound
/// on the roots held (each speed's n eigenvalues with their structural entries,
/// [`crate::resources`]).
pub const AHEAD: usize = 32;

/// One speed of [`Ahead`]: whether a side has claimed it, and its roots once the other
/// side has computed them (taken when used).
#[derive(Default)]
struct Slot {
    claimed: AtomicBool,
    roots: Mutex<Option<Result<Vec<Root>>>>,
}

impl<'a> Ahead<'a> {
    fn new(speeds: &'a [f64]) -> Self {
        Ahead {
            speeds,
            slots: speeds.iter().map(|_| Slot::default()).collect(),
            reached: AtomicUsize::new(0),
            over: AtomicBool::new(false),
        }
    }

    /// The other side: block by block, the unclaimed speeds below [`AHEAD`] above the
    /// sweep's, from the top down to the first claimed one; waiting (a short sleep) while
    /// the sweep has not moved on; done when every speed is claimed or the sweep is over.
    fn fill(&self, system: &(dyn StateSystem + Sync), entries: &[usize]) {
        let n = self.speeds.len();
        while !self.over.load(Ordering::Acquire) {
            let top = (self.reached.load(Ordering::Acquire) + AHEAD).min(n);
            let mut computed = false;
            for (slot, &u) in self.slots[..top].iter().zip(&self.speeds[..top]).rev() {
                if self.over.load(Ordering::Acquire) || slot.claimed.swap(true, Ordering::AcqRel) {
                    break;
                }
                let roots = roots_at(system, u, entries);
                *slot.roots.lock().unwrap_or_else(PoisonError::into_inner) = Some(roots);
                computed = true;
            }
            if !computed {
                if top == n {
                    return;
                }
                std::thread::sleep(std::time::Duration::from_micros(50));
            }
        }
    }

    /// The sweep's side at `u`: the roots computed ahead, if `u` is a speed of the grid
    /// and they are ready; else `None` (the speed claimed, if it was not), for the
    /// caller to compute. Ready roots are taken: asked for again (a halved step returns
    /// to its end), they are computed again, as without this.
    fn take(&self, u: f64) -> Option<Result<Vec<Root>>> {
        let i = self.speeds.binary_search_by(|s| s.total_cmp(&u)).ok()?;
        self.reached.fetch_max(i, Ordering::AcqRel);
        let slot = &self.slots[i];
        if !slot.claimed.swap(true, Ordering::AcqRel) {
            return None;
        }
        slot.roots.lock().unwrap_or_else(PoisonError::into_inner).take()
    }
}

/// Sets its flag when dropped.
struct Over<'a>(&'a AtomicBool);

impl Drop for Over<'_> {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Release);
    }
}

/// [`sweep_grid`] on a checked grid, within its [`evaluation_budget`], with the grid's
/// roots computed ahead on a second core when the system can be shared and there is one.
fn sweep_counted(system: &dyn StateSystem, speeds: &[f64], keep_roots: bool, crossings_too: bool) -> Result<Sweep> {
    let (n, first, last) = (speeds.len(), speeds[0], speeds[speeds.len() - 1]);
    let left = std::cell::Cell::new(evaluation_budget(n, first, last));
    let Some(shared) = system.shared().filter(|_| crate::parallel::threads() > 1) else {
        return sweep_grid(&Counted { system, left, ahead: None }, speeds, keep_roots, crossings_too);
    };
    let ahead = Ahead::new(speeds);
    let entries = system.structural_entries();
    let (swept, ()) = crate::parallel::join(
        || {
            // `over` is set however the sweep ends, a panic included: the other side
            // would otherwise wait for it to move on, and the join for the other side.
            let _over = Over(&ahead.over);
            sweep_grid(&Counted { system, left, ahead: Some(&ahead) }, speeds, keep_roots, crossings_too)
        },
        || ahead.fill(shared, &entries),
    );
    swept
}

/// The roots at `u`: the eigenvalues of A(U) with the structural entries of their
/// eigenvectors (`crate::linalg::roots`), a function of `u` alone.
fn roots_at(system: &dyn StateSystem, u: f64, entries: &[usize]) -> Result<Vec<Root>> {
    let a = system.state_matrix(u);
    // upper_roots refuses a matrix with any entry not finite; the speed is added here.
    let roots = crate::linalg::roots::upper_roots(&a, entries).map_err(|e| match e {
        Error::Numerical { what } => Error::Numerical { what: format!("the state matrix at U = {u}: {what}") },
        e => e,
    })?;
    Ok(roots.into_iter().map(|r| Root { lambda: r.lambda, shape: r.entries }).collect())
}

/// |aᴴb|² / (|a|²|b|²).
fn mac(a: &[c64], b: &[c64]) -> f64 {
    let dot = a.iter().zip(b).fold(c64::new(0.0, 0.0), |s, (x, y)| s + x.conj() * y);
    let na: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let nb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if na == 0.0 || nb == 0.0 {
        0.0
    } else {
        dot.norm_sqr() / (na * nb)
    }
}

/// Matches each tracked root to a candidate: highest MAC among candidates near the
/// predicted eigenvalue. Returns None when a match is ambiguous or poor.
fn assign(prev: &[Root], predicted: &[c64], cands: &[Root]) -> Option<Vec<usize>> {
    let mut taken = vec![false; cands.len()];
    let mut out = Vec::with_capacity(prev.len());
    for (b, root) in prev.iter().enumerate() {
        let scale = root.lambda.norm() + 0.05;
        let mut best: Option<(usize, f64)> = None;
        for (j, c) in cands.iter().enumerate() {
            if taken[j] {
                continue;
            }
            let d = (c.lambda - predicted[b]).norm() / scale;
            if d > 0.3 {
                continue;
            }
            let score = mac(&root.shape, &c.shape) - d;
            if best.is_none_or(|(_, s)| score > s) {
                best = Some((j, score));
            }
        }
        let (j, score) = best?;
        if score < 0.8 {
            return None;
        }
        taken[j] = true;
        out.push(j);
    }
    Some(out)
}

/// Follows the branches from speed `u0` (roots `at0`, previous eigenvalues `before` for
/// the prediction) to `u1`, halving the step where the match is not clear.
fn advance(
    system: &Counted<'_>,
    entries: &[usize],
    u0: f64,
    at0: &[Root],
    before: Option<(f64, &[c64])>,
    u1: f64,
    depth: usize,
) -> Result<Vec<Root>> {
    let cands = system.roots(u1, entries)?;
    let predicted: Vec<c64> = match before {
        Some((ub, lb)) if (u0 - ub).abs() > 0.0 => {
            let t = (u1 - u0) / (u0 - ub);
            at0.iter().zip(lb).map(|(r, l)| r.lambda + (r.lambda - l) * t).collect()
        }
        _ => at0.iter().map(|r| r.lambda).collect(),
    };
    if let Some(idx) = assign(at0, &predicted, &cands) {
        return Ok(idx.into_iter().map(|j| cands[j].clone()).collect());
    }
    if depth >= 12 {
        return Err(Error::Numerical {
            what: format!(
                "{LOST} between U = {} and U = {} (roots too close)",
                crate::error::short(u0),
                crate::error::short(u1)
            ),
        });
    }
    let um = 0.5 * (u0 + u1);
    let mid = advance(system, entries, u0, at0, before, um, depth + 1)?;
    let lam0: Vec<c64> = at0.iter().map(|r| r.lambda).collect();
    advance(system, entries, um, &mid, Some((u0, &lam0)), u1, depth + 1)
}

/// The branches at the first speed: for each in-vacuo mode, the upper-half-plane root
/// whose structural displacement is most that mode (and nearest its frequency).
fn identify(roots: &[Root], frequencies: &[f64]) -> Result<Vec<Root>> {
    let nq = frequencies.len();
    let mut taken = vec![false; roots.len()];
    let mut out = Vec::with_capacity(nq);
    for (i, &w) in frequencies.iter().enumerate() {
        let mut best: Option<(usize, f64)> = None;
        for (j, r) in roots.iter().enumerate() {
            if taken[j] || r.lambda.im <= 0.0 {
                continue;
            }
            // Displacement entries are the second half of the structural shape [q̇; q].
            let q = &r.shape[nq..2 * nq];
            let total: f64 = q.iter().map(|x| x.norm_sqr()).sum();
            let part = if total > 0.0 { q[i].norm_sqr() / total } else { 0.0 };
            let score = part - (r.lambda.im - w).abs() / w.max(1e-6);
            if best.is_none_or(|(_, s)| score > s) {
                best = Some((j, score));
            }
        }
        let (j, _) =
            best.ok_or_else(|| Error::Numerical { what: format!("no root near structural mode {}", i + 1) })?;
        taken[j] = true;
        out.push(roots[j].clone());
    }
    Ok(out)
}

/// The start of the message when the branches cannot be followed.
const LOST: &str = "could not follow the structural branches";

/// A lost branch as an error of the field that helps: a denser sweep predicts the roots
/// better (`0.1:1000:2` fails, `0.1:1000:201` runs).
fn lost_as_count(e: Error, speeds: &[f64]) -> Error {
    match e {
        Error::Numerical { what } if what.starts_with(LOST) => {
            let n = speeds.len();
            let range = speeds[n - 1] - speeds[0];
            let denser = (2 * n).max((range / 5.0).ceil() as usize + 1).min(5000);
            let advice = if denser > n {
                format!(
                    "a denser sweep, e.g. {denser} speeds (a step of {:.3} bω_θ), or a smaller speeds.max",
                    range / (denser - 1) as f64
                )
            } else {
                "a smaller speeds.max or another speeds.min".to_string()
            };
            Error::invalid("speeds.count", n, format!("{advice}: {what}"))
        }
        e => e,
    }
}

/// Checks a speed grid: finite, positive, strictly increasing, at least two points.
pub fn check_speeds(speeds: &[f64]) -> Result<()> {
    if speeds.len() < 2 {
        return Err(Error::invalid("speeds", speeds.len(), "at least two speeds"));
    }
    if speeds.iter().any(|u| !u.is_finite() || *u <= 0.0) {
        return Err(Error::invalid("speeds", format!("{speeds:?}"), "finite speeds > 0"));
    }
    if speeds.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Error::invalid(
            "speeds",
            format!("{} … {}", speeds[0], speeds[speeds.len() - 1]),
            "a strictly increasing range (min < max)",
        ));
    }
    Ok(())
}

/// Sweeps the system over `speeds` (strictly increasing) and finds the flutter crossing.
/// A failure to follow the branches is an error of `speeds.count` (a denser sweep).
pub fn sweep(system: &dyn StateSystem, speeds: &[f64], keep_roots: bool) -> Result<Sweep> {
    check_speeds(speeds)?;
    sweep_counted(system, speeds, keep_roots, true).map_err(|e| lost_as_count(e, speeds))
}

/// The roots of every branch at one speed `u` > 0, followed as the sweep follows them:
/// over the speeds of `speeds` below `u`, then on with its step (at most 200 more
/// steps) up to `u`. The eigenvalue of branch b (mode b + 1) is entry b.
pub fn branch_roots_at(system: &dyn StateSystem, speeds: &[f64], u: f64) -> Result<Vec<c64>> {
    if !(u.is_finite() && u > 0.0) {
        return Err(Error::invalid("speed", crate::error::short(u), "a finite speed > 0"));
    }
    let mut grid: Vec<f64> = speeds.iter().copied().filter(|&s| s < u * (1.0 - 1e-12)).collect();
    if let Some(&last) = grid.last() {
        let step = match speeds {
            [a, b, ..] => (b - a).max((u - last) / 200.0),
            _ => (u - last) / 200.0,
        };
        let mut next = last + step;
        while next < u - 0.5 * step {
            grid.push(next);
            next += step;
        }
    }
    grid.push(u);
    if grid.len() < 2 {
        grid.insert(0, 0.5 * u);
    }
    // The branches only: no crossing is refined (that was most of a root's cost).
    check_speeds(&grid)?;
    let swept = sweep_counted(system, &grid, false, false).map_err(|e| lost_as_count(e, &grid))?;
    Ok(swept
        .branches
        .iter()
        .map(|b| c64::new(*b.damping.last().unwrap_or(&f64::NAN), *b.frequency.last().unwrap_or(&f64::NAN)))
        .collect())
}

/// [`sweep`] on a checked grid (`crossings` false: the branches only, no crossing
/// refined). Crossings are looked for between the grid's speeds only:
/// a branch already unstable at the first speed crossed below the range (it is listed in
/// [`Sweep::unstable_at_start`], and the flutter point is `None`). So the flutter point
/// lies in the swept range or is `None`.
fn sweep_grid(system: &Counted<'_>, speeds: &[f64], keep_roots: bool, crossings_too: bool) -> Result<Sweep> {
    let entries = system.structural_entries();
    let freqs = system.vacuum_frequencies();
    let nq = freqs.len();
    // Start near U = 0, where the structural roots are the in-vacuo modes, and march to
    // the first speed of the grid.
    let u_start = (0.01 * freqs.iter().cloned().fold(f64::INFINITY, f64::min)).min(0.5 * speeds[0]);
    let mut current = identify(&system.roots(u_start, &entries)?, &freqs)?;
    let mut u_prev = u_start;
    let mut before: Option<(f64, Vec<c64>)> = None;
    // The march up to the first speed in steps no longer than the grid's (at most 200
    // of them): one step from U ≈ 0 to `999` loses the branches where the grid's step
    // would not.
    let step = (speeds[1] - speeds[0]).max((speeds[0] - u_start) / MARCH_STEPS as f64);
    let mut u = u_start + step;
    while u < speeds[0] - 0.5 * step {
        let next =
            advance(system, &entries, u_prev, &current, before.as_ref().map(|(ub, l)| (*ub, l.as_slice())), u, 0)?;
        before = Some((u_prev, current.iter().map(|r| r.lambda).collect()));
        current = next;
        u_prev = u;
        u += step;
    }
    let mut branches: Vec<Branch> = (0..nq)
        .map(|i| Branch {
            mode: i + 1,
            speed: Vec::new(),
            damping: Vec::new(),
            frequency: Vec::new(),
            converged: Vec::new(),
        })
        .collect();
    let mut crossings = Vec::new();
    let mut unstable_at_start = Vec::new();
    let mut roots = keep_roots.then(Vec::new);
    for (i, &u) in speeds.iter().enumerate() {
        let next =
            advance(system, &entries, u_prev, &current, before.as_ref().map(|(ub, l)| (*ub, l.as_slice())), u, 0)?;
        for b in 0..nq {
            let (l0, l1) = (current[b].lambda, next[b].lambda);
            if i == 0 {
                // The march from U ≈ 0 up to the grid is not part of the range.
                // Above round-off: at U → 0 a branch's damping is ~1e-16 |λ| either way.
                if l1.re > 1e-12 * l1.norm() {
                    unstable_at_start.push(b + 1);
                }
            } else if crossings_too && l0.re < 0.0 && l1.re >= 0.0 {
                crossings.push(refine_crossing(system, &entries, b, u_prev, &current, u, l1)?);
            }
        }
        for (b, r) in next.iter().enumerate() {
            branches[b].speed.push(u);
            branches[b].damping.push(r.lambda.re);
            branches[b].frequency.push(r.lambda.im);
        }
        if let Some(all) = roots.as_mut() {
            let a = system.state_matrix(u);
            let ev = a.eigenvalues().map_err(|e| Error::Numerical { what: format!("{e:?}") })?;
            all.push(ev.iter().map(|z| [z.re, z.im]).collect());
        }
        before = Some((u_prev, current.iter().map(|r| r.lambda).collect()));
        current = next;
        u_prev = u;
    }
    crossings.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    // Flutter is an oscillatory instability: a branch that crosses on the real axis
    // (ω = 0, a real root through zero) is the static divergence seen in the sweep, listed
    // among the crossings but not the flutter point. Unstable at the first speed: the
    // flutter speed lies below the range.
    let oscillatory = |c: &&FlutterPoint| c.frequency > ZERO_FREQUENCY * freqs.iter().cloned().fold(0.0, f64::max);
    let flutter = if unstable_at_start.is_empty() { crossings.iter().find(oscillatory).copied() } else { None };
    Ok(Sweep { branches, flutter, crossings, unstable_at_start, roots })
}

/// The crossing of branch `b` between a stable speed `ua` and an unstable `ub`: the root
/// of Re λ_b(U), followed along the tracked branch, by false position with the Illinois
/// modification (Dowell & Jarratt 1971): the endpoint kept twice in a row has its value
/// halved, so both ends close in superlinearly (about 8 state matrices instead of the
/// 34 of bisection for the default case). It stops, like bisection, when the bracket is
/// narrower than 1e-10 U, so the speed is the same to that width.
fn refine_crossing(
    system: &Counted<'_>,
    entries: &[usize],
    b: usize,
    ua: f64,
    at_a: &[Root],
    ub: f64,
    lambda_b: c64,
) -> Result<FlutterPoint> {
    let (mut lo, mut hi) = (ua, ub);
    let mut root_lo = at_a.to_vec();
    let mut lam = lambda_b;
    // Re λ at the ends, the kept end's possibly halved (Illinois); `kept` is +1 when the
    // upper end was kept by the last step, −1 the lower.
    let (mut f_lo, mut f_hi) = (root_lo[b].lambda.re, lam.re);
    let mut kept = 0i8;
    for _ in 0..BISECTIONS {
        let tol = 1e-10 * hi;
        if hi - lo <= tol {
            break;
        }
        let secant = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        // Inside the bracket by a quarter of the tolerance, so that every step cuts it.
        let mid = if secant.is_finite() { secant.clamp(lo + 0.25 * tol, hi - 0.25 * tol) } else { 0.5 * (lo + hi) };
        let at_mid = advance(system, entries, lo, &root_lo, None, mid, 0)?;
        let f = at_mid[b].lambda.re;
        if f < 0.0 {
            lo = mid;
            f_lo = f;
            root_lo = at_mid;
            if kept == 1 {
                f_hi *= 0.5;
            }
            kept = 1;
        } else {
            hi = mid;
            f_hi = f;
            lam = at_mid[b].lambda;
            if kept == -1 {
                f_lo *= 0.5;
            }
            kept = -1;
        }
    }
    let speed = 0.5 * (lo + hi);
    let frequency = 0.5 * (lam.im + root_lo[b].lambda.im);
    Ok(FlutterPoint::crossing(speed, frequency, b + 1))
}
