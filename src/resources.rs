//! The resource model: the peak memory and the time of a flutter analysis, estimated
//! from the configuration's sizes before anything is allocated (docs/limits.md).
//!
//! Every dense array of the pipeline is counted, stage by stage, as the code allocates
//! it (8 bytes an f64, 16 a complex), with what stays alive from the stages before:
//!
//! | stage | live at its peak (f64 words; n_B body, n_W wake panels, n_e wake elements) |
//! |---|---|
//! | influence | 2 n_B² + n_B (n_W + n_e): C, B_σ, D and the wake elements' columns |
//! | factorise | + 2 n_B² (faer's LU of C keeps L and U; with the z-reflection less: ¾ n_B² for the blocks' LUs and B_σ's odd block) + 3 n_B n_s (the buffer freed) |
//! | eigenanalysis | + 2 n_s n_W (H and the blocks F_r); then the dense G and its Hessenberg form (2 n_W²) or the largest Arnoldi basis ((m + 1) n_W, m ≤ 800), or the kept modes (4 n_a n_W: two complex vectors each) |
//! | rom | + the modes and 2 n_a n_W + 12 n_a n_B + 3 n_a² of ROM arrays |
//! | structure | + 11 (3 n_e,beam)² (the beam's dense M, K, their factors and eigenvectors) |
//! | sweep | + 12 n² for n = 2 n_q + n_a + 1 (P, R, A(U), its Schur form and complex eigenvectors), + the stored roots, + the roots of up to [`AHEAD`] speeds computed ahead on a second core |
//!
//! and 3 % and [`BASE_BYTES`] on top, for what the process holds besides (measured:
//! docs/limits.md).
//!
//! The time is the CPU time of one core: each stage's operation count over a rate
//! measured on the development machine (the `RATE_*`, `*_SECONDS` constants;
//! docs/limits.md has the calibration, measured against estimated). Natively the
//! influence matrices are filled on every core, so the wall time is shorter there.
//!
//! [`Config::validate_all`](crate::config::Config::validate_all) refuses a configuration whose
//! estimate exceeds [`MEMORY_LIMIT`] or [`TIME_LIMIT`], naming the field that brings it
//! within them ([`check`]); the aerodynamic model alone ([`crate::aero::AeroModel::build`]:
//! its modes and responses) is held to the estimate of its own stages ([`Scope::Aero`]).

use crate::aero::modes::{DENSE_LIMIT, KRYLOV_LIMIT};
use crate::aeroelastic::flutter::{planned_evaluations, AHEAD};
use crate::config::{Config, MeshSpec};
use crate::error::{Error, Result};

/// Largest estimated peak memory of a run, in bytes. Natively 1.5 GiB: a run beside a
/// browser and an editor on an 8 GB machine, and about what the earlier influence-matrix
/// limit allowed. In wasm 1 GiB: wasm32 addresses 4 GiB, but linear memory only grows
/// (its peak is what the tab keeps), the allocator's fragmentation adds to the live
/// bytes, and browsers kill a tab well before 4 GiB on machines with less memory
/// (docs/limits.md).
#[cfg(not(target_arch = "wasm32"))]
pub const MEMORY_LIMIT: u64 = 1536 << 20;
/// Largest estimated peak memory of a run, in bytes (wasm: 1 GiB; see the native one).
#[cfg(target_arch = "wasm32")]
pub const MEMORY_LIMIT: u64 = 1024 << 20;

/// Largest estimated CPU time of a run on one core of the development machine, in
/// seconds: a minute, six times the slowest run of the convergence study (128 × 20 with
/// a body, 10.7 s). A longer run is almost always a mistake in a count (docs/limits.md).
pub const TIME_LIMIT: f64 = 60.0;

/// Seconds of one influence-coefficient evaluation (a doublet, and a source for a body
/// panel, at one point with its mirror image): 1.0e-8 (wake) to 2.9e-8 (paper mesh)
/// measured.
pub const KERNEL_SECONDS: f64 = 3.0e-8;
/// Flop rate of faer's blocked dense kernels (products, LU, the symmetric eigen
/// decomposition) on one core: 38e9 measured for the LU of 4860 panels, 30e9 for the
/// beam's 3000 degrees of freedom.
pub const RATE_DENSE: f64 = 30.0e9;
/// Seconds per n³ of faer's dense nonsymmetric eigenvalues (no vectors): 6.3e-10 to
/// 6.5e-10 measured for n = 2000 and 4000 (the wake's G).
pub const EIGENVALUES_SECONDS: f64 = 7.0e-10;
/// Seconds per n² of one sweep speed (the state matrix, its LU, its eigen decomposition
/// with vectors and the branch matching) for n = 2 n_q + n_a: 3.3e-7 to 3.8e-7 measured
/// for n = 29 to 409 (the QR iteration converges in few sweeps on these matrices).
pub const SPEED_SECONDS: f64 = 4.0e-7;
/// Seconds per n³ of one sweep speed added for safety at larger n, where the O(n³)
/// reductions take over (not reached by the measured cases).
pub const EIGEN_SECONDS: f64 = 1.0e-9;
/// Flop rate of the plain loops (the wake pencil's solves, Gram–Schmidt): about 1e9
/// (1.0e9 to 1.2e9 for 2000 to 90000 wake panels).
pub const RATE_LOOPS: f64 = 1.0e9;
/// The program, its libraries and what the allocator keeps of freed blocks (below
/// glibc's 32 MiB mmap threshold): 4 MiB resident at the start, up to ~25 MiB kept.
pub const BASE_BYTES: u64 = 16 << 20;

/// The sizes that drive the cost of an analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sizes {
    /// Body panels n_B (unknown potentials).
    pub body: usize,
    /// Wake panels n_W = strips × rows (wake unknowns).
    pub wake: usize,
    /// Constant-strength wake elements n_e (≥ n_W with the linear wake's graded rows).
    pub wake_elements: usize,
    /// Wake strips n_s.
    pub strips: usize,
    /// Aerodynamic modes n_a asked for.
    pub aero_modes: usize,
    /// Structural modes n_q.
    pub struct_modes: usize,
    /// Beam degrees of freedom (3 a node).
    pub beam_dofs: usize,
    /// Speeds of the sweep.
    pub speeds: usize,
    /// Lowest speed of the sweep.
    pub speed_min: f64,
    /// Highest speed of the sweep.
    pub speed_max: f64,
}

impl Sizes {
    /// The sizes of a configuration whose fields lie in their ranges.
    pub fn of(cfg: &Config) -> Sizes {
        let spec = crate::geometry::wing::WingSpec::resolve(cfg);
        let strips = cfg.panels().1;
        Sizes {
            body: cfg.body_panels(),
            wake: cfg.wake_panels(),
            wake_elements: strips
                * (spec.wake_layout().elements_per_strip() + spec.wake_layout().tail_elements_per_strip()),
            strips,
            aero_modes: cfg.aero_modes,
            struct_modes: cfg.structural_modes(),
            // The beam's own count: a node at each station of its table.
            beam_dofs: 3 * crate::structure::beam::Elements::of_config(cfg, 1.0).count(),
            speeds: cfg.speeds.count,
            speed_min: cfg.speeds.min,
            speed_max: cfg.speeds.max,
        }
    }

    /// Whether the wake's eigenvalues come from the dense solver (the rule of
    /// [`crate::aero::modes::compute_modes_conditioned`] with the default method).
    pub fn dense_eigen(&self) -> bool {
        self.wake <= DENSE_LIMIT || self.aero_modes.saturating_add(2).saturating_mul(16) >= self.wake
    }

    /// Dimension of the state space, 2 n_q + n_a (a conjugate pair split by the cut
    /// adds one mode).
    pub fn states(&self) -> usize {
        self.struct_modes.saturating_mul(2).saturating_add(self.aero_modes).saturating_add(1)
    }
}

/// One stage's estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stage {
    /// The stage's name, as [`crate::analysis::FLUTTER_STAGES`] has it.
    pub name: &'static str,
    /// Bytes alive at the stage's peak (what the earlier stages keep included).
    pub bytes: u64,
    /// CPU seconds of the stage on one core.
    pub seconds: f64,
}

/// The estimate of a whole flutter analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// Every stage, in the pipeline's order.
    pub stages: Vec<Stage>,
}

impl Estimate {
    /// The stage with the largest memory.
    pub fn peak(&self) -> Stage {
        *self.stages.iter().max_by_key(|s| s.bytes).expect("stages")
    }

    /// The peak memory in bytes.
    pub fn bytes(&self) -> u64 {
        self.peak().bytes
    }

    /// The total CPU seconds.
    pub fn seconds(&self) -> f64 {
        self.stages.iter().map(|s| s.seconds).sum()
    }

    /// The stage that takes the longest.
    pub fn slowest(&self) -> Stage {
        *self.stages.iter().max_by(|a, b| a.seconds.total_cmp(&b.seconds)).expect("stages")
    }

    /// Whether it fits [`MEMORY_LIMIT`] and [`TIME_LIMIT`].
    pub fn fits(&self) -> bool {
        self.bytes() <= MEMORY_LIMIT && self.seconds() <= TIME_LIMIT
    }
}

/// The estimate of a flutter analysis of these sizes. Counts are kept in f64: a
/// hostile configuration's products overflow no integer.
pub fn estimate(s: &Sizes) -> Estimate {
    let f = |words: f64| (8.0 * words).min(u64::MAX as f64) as u64;
    let nb = s.body as f64;
    let nw = s.wake as f64;
    let ne = s.wake_elements as f64;
    let ns = s.strips as f64;
    let rows = nw / ns.max(1.0);
    let na = s.aero_modes as f64 + 1.0;
    let nd = s.beam_dofs as f64;
    let nq = s.struct_modes as f64;
    let n = s.states() as f64;
    let speeds = s.speeds as f64;

    // The mesh: panels and wake elements, ~600 bytes each with their corners, normals
    // and weights (measured 570).
    let mesh = 75.0 * (nb + ne);
    let influence_kept = 2.0 * nb * nb + nb * nw;
    let influence = mesh + influence_kept + nb * ne;
    // faer's LU keeps L and U as two n_B × n_B matrices. A mesh with the z-reflection
    // keeps less: the LUs of the even and odd blocks (n_B²/2) and B_σ's odd block
    // (n_B²/4, crate::aero::reflected_lu).
    let steady_kept = 2.0 * nb * nb + 3.0 * nb * ns;
    let before_eigen = mesh + influence_kept + steady_kept;
    let factorise = before_eigen;

    // The pencil: H (n_s × n_W) while the blocks F_r (n_s × n_W) are solved from it.
    let pencil = ns * nw;
    let modes = 4.0 * na * nw;
    let (eigen_work, eigen_seconds) = if s.dense_eigen() {
        // G dense and its Hessenberg form; then the eigenvalues.
        (2.0 * nw * nw + 4.0 * nw, EIGENVALUES_SECONDS * nw.powi(3))
    } else {
        // m steps of a Krylov space: a pencil solve (4 n_W n_s) and Gram–Schmidt twice
        // (4 j n_W at step j). The space is doubled, up to its limit, when the
        // ill-conditioned modes crowd the well-conditioned ones out (long wakes): the
        // memory counts the largest space, the time the first, as measured on the
        // default and the paper's wakes (a doubled space takes up to 4× the time).
        let wanted = na + 2.0;
        let start = (8.0 * wanted).max(200.0).min(nw);
        let limit = nw.min((KRYLOV_LIMIT as f64).max(8.0 * wanted));
        let flops = start * 4.0 * nw * ns + 2.0 * start * start * nw + 10.0 * start.powi(3);
        ((limit + 1.0) * nw + limit * limit, flops / RATE_LOOPS)
    };
    // Refinement: two-sided inverse iteration for each kept mode and the candidates
    // skipped, O(n_W n_s) a step (~50 n_W n_s a mode measured), and about eight LUs of
    // the complex n_s × n_s Schur complement (8 × 8/3 n_s³ real flops each).
    let refine_seconds = na * (50.0 * nw * ns / RATE_LOOPS + 8.0 * 32.0 / 3.0 * ns.powi(3) / RATE_DENSE);
    let pencil_seconds = (2.0 * ns * nb * nw + 2.0 * rows * ns.powi(3)) / RATE_DENSE;
    let eigen = before_eigen + 2.0 * pencil + eigen_work.max(modes);

    let rom_work = 2.0 * na * nw + 12.0 * na * nb + 3.0 * na * na;
    let rom = before_eigen + pencil + modes + rom_work;
    let rom_kept = 3.0 * na * nb + 2.0 * na * na;
    let after_rom = before_eigen + pencil + modes + rom_kept;
    let rom_seconds = (2.0 * nb * nw * na + 4.0 * nb * nb * na + 2.0 * na * na * nb + 2.0 * nb * nb) / RATE_DENSE;

    // The beam: dense M and K, the Cholesky factor, L⁻¹, L⁻¹ K L⁻ᵀ and the symmetric
    // eigen decomposition (11 n² live measured; ~15 n³ flops).
    let structure = after_rom + 11.0 * nd * nd;
    let structure_seconds = 15.0 * nd.powi(3) / RATE_DENSE;
    let coupling = after_rom + 16.0 * nq * nb + 2.0 * nq * na;
    let coupling_seconds = (6.0 * nb * nb * nq + 4.0 * nq * nb * na) / RATE_DENSE;

    // The sweep: its planned eigen decompositions (every speed, the march from U ≈ 0,
    // two crossings' bisections), each a state matrix and its eigen decomposition. The
    // step halving where branches are unclear is not counted: it may take the sweep to
    // its budget, three times this ([`crate::aeroelastic::flutter::evaluation_budget`]).
    // The ROM may keep fewer modes than asked (the ill-conditioned are left out): n
    // counts all. Each speed keeps its roots; natively, up to AHEAD speeds' roots are
    // computed ahead of the sweep, each n eigenvalues with their 2 n_q structural
    // entries (complex, and a vector's three words).
    let solves = planned_evaluations(s.speeds, s.speed_min, s.speed_max) as f64;
    let ahead = speeds.min(AHEAD as f64) * n * (5.0 + 4.0 * nq);
    let sweep = coupling + 12.0 * n * n + 2.0 * speeds * n + ahead;
    let sweep_seconds = solves * (SPEED_SECONDS * n * n + EIGEN_SECONDS * n.powi(3));

    // What the system sees: the live bytes, 3 % for the arrays not counted (measured:
    // 0.5 % at 1.4 GiB), and the base.
    let stage =
        |name, words: f64, seconds: f64| Stage { name, bytes: f(1.03 * words).saturating_add(BASE_BYTES), seconds };
    Estimate {
        stages: vec![
            stage("mesh", mesh, 0.0),
            stage("influence", influence, 2.0 * nb * (nb + ne) * KERNEL_SECONDS),
            stage("factorise", factorise, (2.0 / 3.0 * nb.powi(3) + 4.0 * nb * nb * ns + 2.0 * nb * nb) / RATE_DENSE),
            stage("eigenanalysis", eigen, pencil_seconds + eigen_seconds + refine_seconds),
            stage("rom", rom, rom_seconds),
            stage("structure", structure, structure_seconds),
            stage("coupling", coupling, coupling_seconds),
            stage("sweep", sweep, sweep_seconds),
        ],
    }
}

/// The estimate of a configuration whose fields lie in their ranges.
pub fn estimate_config(cfg: &Config) -> Estimate {
    estimate(&Sizes::of(cfg))
}

/// What a run computes, for its estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// The aerodynamic model alone (mesh to ROM): its modes, responses, the steady lift.
    Aero,
    /// The whole flutter analysis, the beam and the sweep included.
    Flutter,
}

/// The estimate of the stages `scope` runs.
pub fn estimate_scoped(cfg: &Config, scope: Scope) -> Estimate {
    let mut e = estimate_config(cfg);
    if scope == Scope::Aero {
        e.stages.truncate(crate::aero::model::AERO_STAGES.len());
    }
    e
}

/// A byte count as a message shows it: MiB below a GiB, else GiB with one decimal.
pub fn bytes_text(bytes: u64) -> String {
    let mib = bytes as f64 / 1048576.0;
    if mib < 1024.0 {
        format!("{mib:.0} MiB")
    } else {
        format!("{:.1} GiB", mib / 1024.0)
    }
}

/// A time as a message shows it.
pub fn seconds_text(s: f64) -> String {
    if s < 10.0 {
        format!("{s:.1} s")
    } else if s < 3600.0 {
        format!("{s:.0} s")
    } else {
        format!("{:.0} h", s / 3600.0)
    }
}

/// A count a configuration can lower to cut the cost: its name in errors, its current
/// value, its lowest valid value and how to set it.
struct Knob {
    name: &'static str,
    get: fn(&Config) -> usize,
    set: fn(&mut Config, usize),
    lowest: fn(&Config) -> usize,
    what: &'static str,
}

const KNOBS: [Knob; 7] = [
    Knob {
        name: "mesh",
        get: |c| c.panels().0,
        set: |c, v| c.mesh = MeshSpec::Custom { chordwise: v, spanwise: c.panels().1 },
        lowest: |_| 2,
        what: "chordwise panels",
    },
    Knob {
        name: "mesh",
        get: |c| c.panels().1,
        set: |c, v| c.mesh = MeshSpec::Custom { chordwise: c.panels().0, spanwise: v },
        // Enough strips for the aerodynamic modes asked for (≤ strips × (rows − 1)).
        lowest: |c| c.aero_modes.div_ceil(c.wake_rows.saturating_sub(1).max(1)).max(1),
        what: "spanwise panels",
    },
    Knob {
        name: "wake_rows",
        get: |c| c.wake_rows,
        set: |c, v| c.wake_rows = v,
        lowest: |c| (c.aero_modes.div_ceil(c.panels().1.max(1)) + 1).max(2),
        what: "wake rows",
    },
    Knob {
        name: "aero_modes",
        get: |c| c.aero_modes,
        set: |c, v| c.aero_modes = v,
        lowest: |_| 1,
        what: "aerodynamic modes",
    },
    Knob {
        name: "speeds.count",
        get: |c| c.speeds.count,
        set: |c, v| c.speeds.count = v,
        lowest: |_| 2,
        what: "speeds",
    },
    Knob {
        name: "beam_elements",
        get: |c| c.beam_elements,
        set: |c, v| c.beam_elements = v,
        lowest: |c| c.struct_modes.div_ceil(3).max(2),
        what: "beam elements",
    },
    Knob {
        name: "struct_modes",
        get: |c| c.struct_modes,
        set: |c, v| c.struct_modes = v,
        lowest: |_| 1,
        what: "structural modes",
    },
];

/// The largest value of a knob, below its current one, with which the configuration
/// fits (bisection: the estimate grows with every count), or `None`.
fn largest_fitting(cfg: &Config, knob: &Knob, scope: Scope) -> Option<usize> {
    let fits = |v: usize| {
        let mut c = cfg.clone();
        (knob.set)(&mut c, v);
        estimate_scoped(&c, scope).fits()
    };
    let (mut lo, mut hi) = ((knob.lowest)(cfg), (knob.get)(cfg));
    if lo >= hi || !fits(lo) {
        return None;
    }
    // Invariant: fits(lo), and hi does not fit.
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if fits(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// Refuses a configuration (fields in their ranges) whose estimate for `scope` exceeds
/// the limits. The error names the count whose reduction alone brings the run within
/// them with the smallest change (`mesh` for the panel counts), and lists the others that
/// would.
pub fn check(cfg: &Config, scope: Scope) -> Result<()> {
    let est = estimate_scoped(cfg, scope);
    if est.fits() {
        return Ok(());
    }
    let mut options: Vec<(f64, &Knob, usize)> = KNOBS
        .iter()
        .filter_map(|k| largest_fitting(cfg, k, scope).map(|v| (v as f64 / (k.get)(cfg) as f64, k, v)))
        .collect();
    options.sort_by(|a, b| b.0.total_cmp(&a.0));
    let (peak, slowest) = (est.peak(), est.slowest());
    let cost = format!(
        "about {} at its peak (the {} stage) and {} of CPU time (mostly the {} stage), over the limits of {} and {}",
        bytes_text(peak.bytes),
        peak.name,
        seconds_text(est.seconds()),
        slowest.name,
        bytes_text(MEMORY_LIMIT),
        seconds_text(TIME_LIMIT)
    );
    let fits: Vec<String> = options.iter().map(|(_, k, v)| format!("at most {v} {}", k.what)).collect();
    let (name, value) = match options.first() {
        Some((_, k, _)) => (k.name, (k.get)(cfg)),
        // Nothing alone fits: blame the mesh, the first of the counts.
        None => ("mesh", cfg.panels().0),
    };
    let value = if name == "mesh" {
        let (nc, ns) = cfg.panels();
        format!("{nc} × {ns} panels")
    } else {
        value.to_string()
    };
    let advice = if fits.is_empty() {
        "fewer panels, wake rows, aerodynamic modes and speeds together".to_string()
    } else {
        fits.join(", or ")
    };
    Err(Error::TooCostly { parameter: name, value, cost, advice })
}

/// Refuses the error estimate's three analyses (`cfg` and its refinements `fine`, each
/// valid) when together they exceed the limits: natively they run side by side, so
/// their memory adds up; in wasm one after the other, so the largest counts. Their CPU
/// times add up either way.
pub fn check_together(cfg: &Config, fine: &[Config]) -> Result<()> {
    let all: Vec<Estimate> = std::iter::once(cfg).chain(fine).map(estimate_config).collect();
    let bytes: u64 = if cfg!(target_arch = "wasm32") {
        all.iter().map(Estimate::bytes).max().unwrap_or(0)
    } else {
        all.iter().map(Estimate::bytes).sum()
    };
    let seconds: f64 = all.iter().map(Estimate::seconds).sum();
    if bytes <= MEMORY_LIMIT && seconds <= TIME_LIMIT {
        return Ok(());
    }
    let (nc, ns) = cfg.panels();
    Err(Error::TooCostly {
        parameter: "mesh",
        value: format!("{nc} × {ns} panels with the error estimate"),
        cost: format!(
            "about {} and {} of CPU time for its three runs, over the limits of {} and {}",
            bytes_text(bytes),
            seconds_text(seconds),
            bytes_text(MEMORY_LIMIT),
            seconds_text(TIME_LIMIT)
        ),
        advice: "fewer panels, or no error estimate".into(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_influence_stage_counts_the_matrices_and_the_elements_columns() {
        // 1000 body and 2000 wake panels and elements: C and B_σ (10⁶ words each), D and
        // the wake elements' columns (2·10⁶ each), the mesh's 75 words a panel, 3 % and
        // the base.
        let s = Sizes {
            body: 1000,
            wake: 2000,
            wake_elements: 2000,
            strips: 10,
            aero_modes: 20,
            struct_modes: 4,
            beam_dofs: 150,
            speeds: 50,
            speed_min: 0.1,
            speed_max: 5.0,
        };
        let influence = estimate(&s).stages[1];
        assert_eq!(influence.name, "influence");
        let words = 6.0e6 + 75.0 * 3000.0;
        assert_eq!(influence.bytes, (8.0 * 1.03 * words) as u64 + BASE_BYTES);
    }

    #[test]
    fn absurd_sizes_saturate_instead_of_overflowing() {
        let s = Sizes {
            body: usize::MAX,
            wake: usize::MAX,
            wake_elements: usize::MAX,
            strips: usize::MAX,
            aero_modes: usize::MAX - 1,
            struct_modes: 1,
            beam_dofs: usize::MAX,
            speeds: usize::MAX,
            speed_min: 0.1,
            speed_max: 5.0,
        };
        let e = estimate(&s);
        assert_eq!(e.bytes(), u64::MAX);
        assert!(!e.fits());
    }
}
