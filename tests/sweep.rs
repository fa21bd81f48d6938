//! The 3-D stability sweep (`aeroelastic::flutter::sweep`, docs/method.md §3.8) on the
//! default configuration (NACA 0012, AR 2, the auto mesh, 20 aerodynamic and 4
//! structural modes), swept on a fine grid of 200 speeds U = 0.025, 0.050, … 5.000
//! (step h = 0.025, a quarter of the default grid's 0.1), and checked against the state
//! matrix A(U) = −P⁻¹R itself rather than against the sweep's own bookkeeping:
//!
//! * no root of A(U) of any kind has Re λ ≥ 0 at a grid speed below U_F, and no tracked
//!   branch either; the fine sweep finds the default grid's U_F;
//! * each branch moves from speed to speed by no more than the step times its local
//!   slope |dλ/dU| (measured separately at each speed), and that bound is below half the
//!   distance to the nearest other root, so a jump to another root would fail it;
//! * the reported branch number is the branch whose damping changes sign at U_F, the
//!   root of A(U_F) on the imaginary axis continues it, and it starts from that in-vacuo
//!   mode;
//! * the divergence speed (`divergence_speed`: the static K_s + ρU²K_a singular) is the
//!   speed where a real eigenvalue of the full state matrix, aerodynamic states
//!   included, crosses zero, found here by bisection.
//!
//! Each tolerance is stated where it is used, with its source.

use std::sync::OnceLock;

use bemrom::aeroelastic::flutter::{branch_roots_at, sweep, StateSystem, Sweep};
use bemrom::aeroelastic::state_space::AeroelasticModel;
use bemrom::analysis::{aeroelastic_model, flutter, AeroModel, AeroOptions};
use bemrom::Config;
use faer::c64;

/// The fine grid's step.
const H: f64 = 0.025;

struct Setup {
    model: AeroelasticModel,
    speeds: Vec<f64>,
    fine: Sweep,
    /// The ROM's crossing in the default analysis (50 speeds, 0.1 … 5): its U_F is the
    /// full-order model's, found from this crossing (docs/method.md §3.11).
    default_speed: f64,
}

/// The model is built once for all tests (about 0.3 s), the fine sweep run on it.
fn setup() -> &'static Setup {
    static SETUP: OnceLock<Setup> = OnceLock::new();
    SETUP.get_or_init(|| {
        let cfg = Config::default();
        let case = bemrom::Case::of(&cfg).expect("the default is valid");
        let aero = AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {})
            .expect("the default builds");
        let (_, model) = aeroelastic_model(&case, &aero, &mut |_| {}).expect("the default couples");
        let speeds: Vec<f64> = (1..=200).map(|i| H * i as f64).collect();
        let fine = sweep(&model, &speeds, false).expect("the fine sweep runs");
        let default =
            bemrom::Case::of(&cfg).and_then(|case| flutter(&case, false, &mut |_| {})).expect("the default runs");
        let f = default.sweep.flutter.expect("the default flutters");
        let default_speed = f.rom_speed.expect("the full-order point from the ROM's crossing");
        Setup { model, speeds, fine, default_speed }
    })
}

/// Every eigenvalue of A(U).
fn eigenvalues(model: &AeroelasticModel, u: f64) -> Vec<c64> {
    model.state_matrix(u).eigenvalues().expect("eigenvalues of A(U)")
}

/// The eigenvalue of A(U) nearest `z`.
fn nearest(model: &AeroelasticModel, u: f64, z: c64) -> c64 {
    eigenvalues(model, u).into_iter().min_by(|a, b| (*a - z).norm().total_cmp(&(*b - z).norm())).expect("roots")
}

/// Branch `b`'s λ = g + iω at each grid speed.
fn lambdas(s: &Sweep, b: usize) -> Vec<c64> {
    let br = &s.branches[b];
    br.damping.iter().zip(&br.frequency).map(|(g, w)| c64::new(*g, *w)).collect()
}

#[test]
fn nothing_is_unstable_below_the_flutter_speed() {
    let s = setup();
    let f = s.fine.flutter.expect("flutter on the fine grid");
    // The same crossing as the default grid's: both are refined by bisection along the
    // branch to 1e-10 relative (refine_crossing), so 1e-9 is round-off on top of that.
    assert!((f.speed - s.default_speed).abs() <= 1e-9 * f.speed, "fine {} vs default {}", f.speed, s.default_speed);
    let below: Vec<(usize, f64)> = s.speeds.iter().copied().enumerate().filter(|(_, u)| *u < f.speed).collect();
    assert!(below.len() >= 100, "U_F = {} leaves {} grid speeds below it", f.speed, below.len());
    // Every root of A(U), structural and aerodynamic, in the left half-plane: strictly
    // (Re λ < 0, no tolerance; the largest is −4.3e-4, the flutter branch one step
    // below U_F, well above round-off of ~1e-13).
    let mut worst = (f64::NEG_INFINITY, 0.0);
    for &(_, u) in &below {
        let re = eigenvalues(&s.model, u).iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        if re > worst.0 {
            worst = (re, u);
        }
    }
    println!("largest Re λ of A(U) below U_F = {:.6}: {:.3e} at U = {}", f.speed, worst.0, worst.1);
    assert!(worst.0 < 0.0, "a root with Re λ = {} at U = {} < U_F", worst.0, worst.1);
    // And every tracked structural branch is damped there.
    for br in &s.fine.branches {
        for &(k, u) in &below {
            assert!(br.damping[k] < 0.0, "branch {} has g = {} at U = {u} < U_F = {}", br.mode, br.damping[k], f.speed);
        }
    }
    // The first crossing is the flutter point: no other crossing below it.
    assert_eq!(s.fine.crossings.first().map(|c| c.speed), Some(f.speed));
}

#[test]
fn branches_are_continuous_from_speed_to_speed() {
    let s = setup();
    let m = &s.model;
    // The local slope |dλ/dU| of branch b at each grid speed: central difference of the
    // roots of A(U ± δ) nearest λ_b(U). δ = 1e-6 moves a root by ~1e-6, far below the
    // ≥ 0.1 distance between roots (so "nearest" is unambiguous) and far above the
    // eigenvalues' round-off (~1e-13, an error of ~1e-7 in the slope).
    const DELTA: f64 = 1e-6;
    let mut report = Vec::new();
    for b in 0..s.fine.branches.len() {
        let lam = lambdas(&s.fine, b);
        let slope: Vec<f64> = s
            .speeds
            .iter()
            .zip(&lam)
            .map(|(&u, &l)| ((nearest(m, u + DELTA, l) - nearest(m, u - DELTA, l)) / (2.0 * DELTA)).norm())
            .collect();
        let (mut worst_ratio, mut worst_gap) = (0.0f64, f64::INFINITY);
        for k in 0..lam.len() - 1 {
            let step = (lam[k + 1] - lam[k]).norm();
            // The bound: |λ(U + h) − λ(U)| ≤ h · max |dλ/dU| over the step (the mean-value
            // inequality). The step's largest slope is taken as 1.5 × the larger of its
            // ends': the factor allows a slope peak of 50 % between two grid speeds
            // (measured: the steps are at most 1.0013 × h × the ends' larger slope).
            let bound = 1.5 * H * slope[k].max(slope[k + 1]);
            assert!(
                step <= bound,
                "branch {}: λ moves by {step:.3e} from U = {} to {} (bound {bound:.3e}; ω {} → {})",
                b + 1,
                s.speeds[k],
                s.speeds[k + 1],
                lam[k].im,
                lam[k + 1].im
            );
            // The bound excludes a jump: it is below half the distance from λ_b(U) to the
            // nearest other root of A(U), the least a jump to another root would move.
            let gap = eigenvalues(m, s.speeds[k])
                .into_iter()
                .map(|z| (z - lam[k]).norm())
                .filter(|d| *d > 1e-9)
                .fold(f64::INFINITY, f64::min);
            assert!(bound < 0.5 * gap, "branch {} at U = {}: bound {bound:.3e}, gap {gap:.3e}", b + 1, s.speeds[k]);
            // Hence the frequency, the U-ω graph: |Δω| ≤ |Δλ|.
            assert!((lam[k + 1].im - lam[k].im).abs() <= bound);
            worst_ratio = worst_ratio.max(step / (H * slope[k].max(slope[k + 1])));
            worst_gap = worst_gap.min(0.5 * gap / bound);
        }
        report.push(format!("branch {}: step/(h·slope) ≤ {worst_ratio:.4}, ½gap/bound ≥ {worst_gap:.2}", b + 1));
    }
    println!("{}", report.join("\n"));
}

#[test]
fn the_reported_branch_is_the_one_whose_damping_crosses_zero() {
    let s = setup();
    let m = &s.model;
    let f = s.fine.flutter.expect("flutter on the fine grid");
    let b = f.branch - 1;
    assert_eq!(s.fine.branches[b].mode, f.branch, "branch numbers are in-vacuo mode numbers");
    // The grid speeds either side of U_F: branch b goes from damped to undamped there,
    // every other branch stays damped.
    let k = s.speeds.iter().position(|u| *u > f.speed).expect("U_F inside the grid");
    for br in &s.fine.branches {
        let (before, after) = (br.damping[k - 1], br.damping[k]);
        if br.mode == f.branch {
            assert!(before < 0.0 && after >= 0.0, "branch {}: g {before} → {after} across U_F", br.mode);
        } else {
            assert!(before < 0.0 && after < 0.0, "branch {} also crosses: g {before} → {after}", br.mode);
        }
    }
    // At U_F itself A has a root on the imaginary axis at ω_F, and it is branch b's:
    // the root nearest the branch's value interpolated to U_F. |Re λ| ≤ 1e-8: the
    // bisection stops at 1e-10 relative in U, and |dg/dU| is below 1 (0.43 at most on
    // this branch, see the continuity test); ω_F is the mean of the bracket's two
    // frequencies, so within 1e-8 as well.
    let t = (f.speed - s.speeds[k - 1]) / H;
    let lam = lambdas(&s.fine, b);
    let guess = lam[k - 1] + (lam[k] - lam[k - 1]) * t;
    let root = nearest(m, f.speed, guess);
    assert!(root.re.abs() <= 1e-8, "Re λ = {} at U_F", root.re);
    assert!((root.im - f.frequency).abs() <= 1e-8, "Im λ = {} vs ω_F = {}", root.im, f.frequency);
    for (c, other) in s.fine.branches.iter().enumerate().filter(|(c, _)| *c != b) {
        let l = c64::new(other.damping[k], other.frequency[k]);
        assert!((nearest(m, f.speed, l) - root).norm() > 1e-3, "branch {} meets the flutter root", c + 1);
    }
    // The branch starts from in-vacuo mode b: at the first speed its root's structural
    // displacement (entries n_q … 2n_q of the state [q̇; q; c]) is mostly mode b.
    let nq = m.nq();
    let a = m.state_matrix(s.speeds[0]);
    let e = a.eigen().expect("eigenvectors of A(U)");
    let roots = e.S().column_vector();
    let j = (0..a.nrows())
        .min_by(|&i, &j| (roots[i] - lam[0]).norm().total_cmp(&(roots[j] - lam[0]).norm()))
        .expect("roots");
    let q: Vec<f64> = (nq..2 * nq).map(|i| e.U()[(i, j)].norm()).collect();
    let largest = (0..nq).max_by(|&x, &y| q[x].total_cmp(&q[y])).expect("modes");
    println!("flutter branch {} at U = {}: |q| = {q:.3?}", f.branch, s.speeds[0]);
    assert_eq!(largest, b, "the flutter branch's root at U = {} is mostly mode {}", s.speeds[0], largest + 1);
    // Its frequency there is nearest in-vacuo ω_b (lowered by the apparent mass).
    let w0 = lam[0].im;
    let closest = (0..nq)
        .min_by(|&x, &y| (m.frequencies[x] - w0).abs().total_cmp(&(m.frequencies[y] - w0).abs()))
        .expect("modes");
    assert_eq!(closest, b, "ω = {w0} at U = {} is nearest ω_{}", s.speeds[0], closest + 1);
}

#[test]
fn divergence_is_where_a_real_root_of_the_state_matrix_crosses_zero() {
    let s = setup();
    let m = &s.model;
    // The ROM's static problem (the truncated wake's K_a; the reported U_D is the
    // infinite wake's, below it).
    let reported = m.state_divergence_speed().expect("the default wing diverges");
    // The largest real eigenvalue of A(U) (the aerodynamic states' included): negative
    // while the static stiffness is positive, zero where K_s + ρU²K_a is singular (det R
    // = ±det(K_s + ρU²K_a) det(U K̂), so A = −P⁻¹R is singular there). Real roots of the
    // real Schur form have Im exactly 0; 1e-12 relative allows for a back end that
    // rounds.
    let top_real = |u: f64| {
        eigenvalues(m, u)
            .into_iter()
            .filter(|z| z.im.abs() <= 1e-12 * z.norm().max(1.0))
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    // Bracketed by a scan of its own, 0.05 … 10 in steps of 0.05, not by the reported
    // value.
    let grid: Vec<f64> = (1..=200).map(|i| 0.05 * i as f64).collect();
    let first = grid.iter().position(|&u| top_real(u) > 0.0).expect("a positive real root below U = 10");
    assert!(first > 0, "a positive real root already at U = {}", grid[0]);
    let (mut lo, mut hi) = (grid[first - 1], grid[first]);
    assert!(top_real(lo) < 0.0);
    while hi - lo > 1e-13 * hi {
        let mid = 0.5 * (lo + hi);
        if top_real(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let root = 0.5 * (lo + hi);
    println!(
        "U_D: divergence_speed {reported:.12}, the state matrix's real root {root:.12} (relative difference {:.1e})",
        (root - reported).abs() / reported
    );
    // 1e-9 relative: the bisection stops at 1e-13 relative, and the two come from
    // different computations (the 4 × 4 static eigenproblem K_s⁻¹K_a against the root
    // near zero of the 28 × 28 state matrix, which moves at dλ/dU ≈ 0.37 there), both
    // backward stable: measured 4e-14 apart. An error in the static model (a dropped
    // aerodynamic stiffness term, c ≠ 0 at rest) would move U_D by orders more.
    assert!((root - reported).abs() <= 1e-9 * reported, "state matrix {root} vs divergence_speed {reported}");
    // And the analysis reports the same.
    let analysis = bemrom::Case::of(&Config::default())
        .and_then(|case| flutter(&case, false, &mut |_| {}))
        .expect("the default runs");
    let infinite = m.divergence_speed().expect("diverges");
    assert_eq!(analysis.divergence, Some(infinite));
    // The truncated wake's steady lift loss raises U_D (0.1 % for 10 chords at AR 2).
    assert!(infinite < reported && reported < 1.01 * infinite, "{infinite} {reported}");
}

/// The model without [`StateSystem::shared`]: every root on the sweep's own thread.
struct OneThread<'a>(&'a AeroelasticModel);

impl StateSystem for OneThread<'_> {
    fn state_matrix(&self, u: f64) -> faer::Mat<f64> {
        self.0.state_matrix(u)
    }
    fn structural_entries(&self) -> Vec<usize> {
        self.0.structural_entries()
    }
    fn vacuum_frequencies(&self) -> Vec<f64> {
        self.0.vacuum_frequencies()
    }
}

/// With a second core the grid's roots are computed ahead, from the last speed down,
/// while the sweep follows the branches up (`flutter.rs`' `Ahead`): the same sweep to
/// the bit as on one thread (the roots at a speed are a function of the speed alone),
/// for the fine grid, the default one with every root kept, and the branches followed
/// to a speed between the grid's. On a one-core machine both sides run on one thread
/// and the comparison still holds.
#[test]
fn the_roots_computed_ahead_on_a_second_core_give_the_same_sweep() {
    let s = setup();
    let json = |sw: &Sweep| serde_json::to_string(sw).expect("a sweep serialises");
    let one = sweep(&OneThread(&s.model), &s.speeds, false).expect("the fine sweep runs on one thread");
    assert_eq!(json(&one), json(&s.fine));
    let default: Vec<f64> = Config::default().speeds.values();
    let (ahead, alone) = (sweep(&s.model, &default, true), sweep(&OneThread(&s.model), &default, true));
    assert_eq!(json(&ahead.expect("runs")), json(&alone.expect("runs")));
    let (ahead, alone) =
        (branch_roots_at(&s.model, &default, 2.345), branch_roots_at(&OneThread(&s.model), &default, 2.345));
    let bits = |r: Vec<c64>| r.iter().map(|z| (z.re.to_bits(), z.im.to_bits())).collect::<Vec<_>>();
    assert_eq!(bits(ahead.expect("follows")), bits(alone.expect("follows")));
}

/// The model, shared with the sweep's second core, whose state matrix panics above
/// U = 1 on the thread that calls the sweep only.
struct PanicsHere<'a> {
    model: &'a AeroelasticModel,
    here: std::thread::ThreadId,
}

impl StateSystem for PanicsHere<'_> {
    fn state_matrix(&self, u: f64) -> faer::Mat<f64> {
        assert!(u <= 1.0 || std::thread::current().id() != self.here, "the sweep's own thread at U = {u}");
        self.model.state_matrix(u)
    }
    fn structural_entries(&self) -> Vec<usize> {
        self.model.structural_entries()
    }
    fn vacuum_frequencies(&self) -> Vec<f64> {
        self.model.vacuum_frequencies()
    }
    fn shared(&self) -> Option<&(dyn StateSystem + Sync)> {
        Some(self)
    }
}

/// A panic in the sweep reaches its caller, and the second core's side stops rather
/// than wait for the sweep to move on (a side that waited would hang this test).
#[test]
fn a_panic_in_the_sweep_reaches_the_caller_with_the_roots_ahead() {
    let s = setup();
    let system = PanicsHere { model: &s.model, here: std::thread::current().id() };
    let speeds = Config::default().speeds.values();
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| sweep(&system, &speeds, false)));
    assert!(caught.is_err(), "the sweep's panic is resumed on the caller");
}
