//! The validation table: our numbers beside the analytic and independent references.
//!
//! `bemrom validate` prints it (the README's table is its output) and the tests assert
//! its key rows, so the table cannot drift from what the code computes.

use serde::Serialize;

use crate::aero::influence::assemble;
use crate::aero::pressure::{pressure_coefficient, surface_velocity};
use crate::aero::steady::SteadySolver;
use crate::aero::surface_gradient::SurfaceGradient;
use crate::analysis::{steady_wing, SteadyResult};
use crate::case::{Case, Purpose};
use crate::config::{Config, MeshSpec};
use crate::error::{Error, Result};
use crate::geometry::body::BodySpec;
use crate::geometry::{Mesh, Vec3};
use crate::reference::analytic::{
    ellipsoid_cp, ellipsoid_potential_factor, DLM_FLUTTER_SPEED, LIFTING_LINE_DIVERGENCE, NACA0012_CL_ALPHA_2D,
    NACA0012_CP_MIN_2D, STRIP_THEORY_FLUTTER_SPEED, THICK_WING_CL_ALPHA, THIN_WING_CL_ALPHA,
};

/// One row of the validation table.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// Short key for tests, e.g. `sphere.cp_error.fine`.
    pub key: String,
    /// What is compared.
    pub quantity: String,
    /// Our value.
    pub ours: f64,
    /// The reference value (NaN where the row is an error measure against a field).
    pub reference: Option<f64>,
    /// Where the reference comes from.
    pub source: String,
}

/// Errors of a body-of-revolution solution against the analytic ellipsoid flow.
#[derive(Debug, Clone, Copy)]
pub struct BodyErrors {
    /// Largest |φ − kx| / (k·a) over the panels.
    pub potential: f64,
    /// Largest |C_p − C_p,exact| over panels away from the poles (|n_x| < 0.9).
    pub cp: f64,
    /// Least-squares fit of φ = k x over the panels.
    pub k_fit: f64,
    /// Minimum C_p over the panels.
    pub cp_min: f64,
}

/// Solves axial flow past an ellipsoid mesh and measures it against the exact solution.
pub fn body_errors(spec: &BodySpec) -> Result<BodyErrors> {
    ellipsoid_errors(&spec.mesh()?, spec.semi_axis, spec.radius)
}

/// Axial flow past any mesh of the ellipsoid with semi-axes `semi_axis` (along x,
/// centred at x = 0) and `radius`, against the exact solution.
pub fn ellipsoid_errors(mesh: &Mesh, semi_axis: f64, radius: f64) -> Result<BodyErrors> {
    let m = assemble(mesh);
    let sol = SteadySolver::new(mesh, &m)?.solve(mesh, &m, &[Vec3::x()])?.remove(0);
    let grad = SurfaceGradient::new(mesh);
    let cp = pressure_coefficient(&surface_velocity(mesh, &grad, &sol), &Vec3::x());
    let k = ellipsoid_potential_factor(semi_axis, radius);
    let (mut potential, mut cp_err, mut num, mut den, mut cp_min) = (0.0f64, 0.0f64, 0.0, 0.0, f64::INFINITY);
    for (i, p) in mesh.panels.iter().enumerate() {
        let x = p.centroid.x;
        potential = potential.max((sol.phi[i] - k * x).abs() / (k * semi_axis));
        if p.normal.x.abs() < 0.9 {
            cp_err = cp_err.max((cp[i] - ellipsoid_cp(k, p.normal.x)).abs());
        }
        num += sol.phi[i] * x;
        den += x * x;
        cp_min = cp_min.min(cp[i]);
    }
    Ok(BodyErrors { potential, cp: cp_err, k_fit: num / den, cp_min })
}

/// The thick 2-D limit: the root-section lift slope of long wings, extrapolated in
/// 1/AR (lifting-line: the induced loss at mid-span falls as 1/AR), and C_p,min at α = 0.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TwoDimensionalLimit {
    /// Root-section dc_l/dα at the two aspect ratios.
    pub cl_alpha: [f64; 2],
    /// The aspect ratios used.
    pub aspect_ratios: [f64; 2],
    /// Extrapolated to 1/AR → 0.
    pub extrapolated: f64,
    /// Minimum C_p on the root section at α = 0 (longer wing).
    pub cp_min: f64,
    /// x/c of that minimum.
    pub x_cp_min: f64,
}

/// Root-section lift slope and C_p,min of long wings with `chordwise` panels a surface.
pub fn two_dimensional_limit(chordwise: usize) -> Result<TwoDimensionalLimit> {
    let ars = [40.0, 80.0];
    let mut cla = [0.0; 2];
    let (mut cp_min, mut x_min) = (0.0, 0.0);
    for (n, &ar) in ars.iter().enumerate() {
        // A wake 10 spans long in one row: the steady wake needs no rows, and a short one
        // would cut off the far wake's lift.
        let cfg = Config {
            aspect_ratio: ar,
            mesh: MeshSpec::Custom { chordwise, spanwise: 16 },
            wake_length: 20.0 * ar,
            wake_rows: 1,
            wake_first_row: 1.0,
            wake_model: crate::config::WakeModel::Constant,
            ..Config::default()
        };
        let r = steady(&cfg)?;
        cla[n] = r.slope.sections[0];
        let root = &r.mesh.sections[0];
        let k = *root.iter().min_by(|a, b| r.cp0[**a].total_cmp(&r.cp0[**b])).expect("a section has panels");
        cp_min = r.cp0[k];
        x_min = r.mesh.panels[k].centroid.x / r.mesh.chord;
    }
    // c(AR) = c∞ − K/AR through the two points.
    let (i1, i2) = (1.0 / ars[0], 1.0 / ars[1]);
    let extrapolated = (cla[1] * i1 - cla[0] * i2) / (i1 - i2);
    Ok(TwoDimensionalLimit { cl_alpha: cla, aspect_ratios: ars, extrapolated, cp_min, x_cp_min: x_min })
}

/// The steady analysis at α = 0 of a configuration (any wake: a steady case).
fn steady(cfg: &Config) -> Result<SteadyResult> {
    let case = Case::for_purpose(cfg.clone(), Purpose::Steady).map_err(Error::first)?;
    steady_wing(&case, 0.0, &mut |_| {})
}

/// C_Lα (pressure integration and circulation) of a wing with the default wake.
pub fn wing_lift_slope(aspect_ratio: f64, chordwise: usize, spanwise: usize) -> Result<(f64, f64)> {
    let cfg = Config { aspect_ratio, mesh: MeshSpec::Custom { chordwise, spanwise }, ..Config::default() };
    let r = steady(&cfg)?;
    Ok((r.slope.wing, r.slope.circulation))
}

/// C_Lα from the wake circulation of a 1 % thick (NACA 0001) wing, 32 × 30 panels: the
/// thin-section limit the lifting-surface values are compared with.
pub fn thin_section_lift_slope(aspect_ratio: f64) -> Result<f64> {
    let cfg = Config {
        aspect_ratio,
        thickness_ratio: 0.01,
        mesh: MeshSpec::Custom { chordwise: 32, spanwise: 30 },
        ..Config::default()
    };
    Ok(steady(&cfg)?.slope.circulation)
}

/// Wing meshes of the convergence study (chordwise × spanwise per surface).
pub const WING_MESHES: [(usize, usize); 4] = [(16, 10), (16, 20), (24, 30), (32, 40)];

/// All rows of the steady validation table.
pub fn steady_table() -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    let mut push = |key: String, quantity: String, ours: f64, reference: Option<f64>, source: &str| {
        rows.push(Row { key, quantity, ours, reference, source: source.to_string() })
    };
    for (name, n) in [("coarse", 12usize), ("fine", 24)] {
        let e = body_errors(&BodySpec::sphere(1.0, n, n, true))?;
        push(
            format!("sphere.potential_error.{name}"),
            format!("sphere, {n}×{n} half mesh: max error of φ = ½Ux, over ½Ua"),
            e.potential,
            Some(0.0),
            "analytic",
        );
        push(
            format!("sphere.cp_error.{name}"),
            format!("sphere, {n}×{n} half mesh: max error of C_p = 1 − (9/4) sin²θ, off the poles"),
            e.cp,
            Some(0.0),
            "analytic",
        );
    }
    let e = body_errors(&BodySpec { semi_axis: 2.0, radius: 1.0, axial: 24, azimuthal: 24, half: true })?;
    push(
        "ellipsoid.k".into(),
        "prolate ellipsoid 2:1:1, 24×24: surface φ/(Ux)".into(),
        e.k_fit,
        Some(0.21002),
        "analytic (Lamb)",
    );
    push(
        "ellipsoid.cp_min".into(),
        "prolate ellipsoid 2:1:1, 24×24: C_p,min".into(),
        e.cp_min,
        Some(-0.46414),
        "analytic (Lamb)",
    );
    for nc in [24usize, 48] {
        let l = two_dimensional_limit(nc)?;
        push(
            format!("naca0012.2d.cl_alpha.{nc}"),
            format!("NACA 0012 2-D limit, {nc} panels/surface: c_lα per rad (AR 40, 80 → ∞)"),
            l.extrapolated,
            Some(NACA0012_CL_ALPHA_2D),
            "2-D Morino panels, extrapolated",
        );
        push(
            format!("naca0012.2d.cp_min.{nc}"),
            format!("NACA 0012 2-D limit, {nc} panels/surface: C_p,min at α = 0 (x/c = {:.3})", l.x_cp_min),
            l.cp_min,
            Some(NACA0012_CP_MIN_2D),
            "2-D Morino panels, extrapolated",
        );
    }
    for ar in [1.0, 2.0, 3.5, 7.0] {
        let reference = THIN_WING_CL_ALPHA.iter().find(|(a, _)| *a == ar).map(|r| r.1);
        for &(nc, ns) in &WING_MESHES {
            let (p, c) = wing_lift_slope(ar, nc, ns)?;
            push(
                format!("wing.cl_alpha.ar{ar}.{nc}x{ns}"),
                format!("NACA 0012 wing AR {ar}, {nc}×{ns}: C_Lα per rad (pressure; circulation {c:.3})"),
                p,
                reference,
                if reference.is_some() { "thin-wing lifting surface" } else { "—" },
            );
        }
    }
    for (ar, panel) in THICK_WING_CL_ALPHA {
        let (p, c) = wing_lift_slope(ar, 64, 30)?;
        push(
            format!("wing.thick_panel.ar{ar}"),
            format!("NACA 0012 wing AR {ar}, 64×30: C_Lα per rad, circulation (pressure {p:.3})"),
            c,
            Some(panel),
            "independent source–doublet panel code, extrapolated",
        );
    }
    for (ar, thin) in THIN_WING_CL_ALPHA {
        let slope = thin_section_lift_slope(ar)?;
        push(
            format!("wing.thin_limit.ar{ar}"),
            format!("NACA 0001 (t = 1 %) wing AR {ar}, 32×30: C_Lα per rad (circulation)"),
            slope,
            Some(thin),
            "thin-wing lifting surface",
        );
    }
    // The wake's length (docs/method.md §2: "show it"): the default 10 chords against 1000.
    for ar in [2.0, 20.0] {
        let slope = |length: f64| -> Result<f64> {
            let cfg = Config { aspect_ratio: ar, wake_length: length, ..Config::default() };
            Ok(steady(&cfg)?.slope.wing)
        };
        push(
            format!("wake_length.cl_alpha.ar{ar}"),
            format!("AR {ar}, auto mesh: C_Lα with the 10-chord wake over C_Lα with a 1000-chord wake (the steady tail to infinity)"),
            slope(10.0)? / slope(1000.0)?,
            Some(1.0),
            "the same, converged wake length",
        );
    }
    Ok(rows)
}

/// The rows as a Markdown table.
pub fn markdown(rows: &[Row]) -> String {
    let mut s =
        String::from("| quantity | bemrom | reference | difference | reference from |\n|---|---|---|---|---|\n");
    for r in rows {
        let (reference, diff) = match r.reference {
            Some(v) if v != 0.0 => (format!("{v:.4}"), format!("{:+.1} %", 100.0 * (r.ours - v) / v.abs())),
            Some(v) => (format!("{v}"), "—".to_string()),
            None => ("—".to_string(), "—".to_string()),
        };
        s.push_str(&format!("| {} | {:.4} | {} | {} | {} |\n", r.quantity, r.ours, reference, diff, r.source));
    }
    s
}

/// The lift deficiency of the root section of a wing, extracted from its harmonic
/// plunge and pitch (about mid-chord) with Theodorsen's non-circulatory terms and the
/// section's own steady lift slope a₀ (b = 1, U = 1, h up, θ nose-up):
///
///   plunge: c_l = π k² h − i k a₀ C(k) h,
///   pitch:  c_l = i π k θ + a₀ C(k) (1 + i k/2) θ.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct LiftDeficiency {
    /// Reduced frequency.
    pub k: f64,
    /// C(k) from plunge (re, im).
    pub plunge: [f64; 2],
    /// C(k) from pitch (re, im).
    pub pitch: [f64; 2],
    /// |C_plunge − C_Theodorsen| / |C_Theodorsen|.
    pub plunge_error: f64,
    /// |C_pitch − C_Theodorsen| / |C_Theodorsen|.
    pub pitch_error: f64,
}

/// C(k) of the root section at Theodorsen's tabulated k, by the chosen model.
pub fn lift_deficiency(
    model: &crate::aero::model::AeroModel,
    solver: crate::aero::model::AeroSolver,
) -> Vec<LiftDeficiency> {
    use crate::aero::model::AeroSolver;
    use crate::aero::motion::{pitch, plunge};
    use faer::c64;
    use std::f64::consts::PI;
    let mid = 0.5 * model.mesh.chord;
    let (pl, pi) = (plunge(&model.mesh), pitch(&model.mesh, mid));
    let a0 = model.harmonic_response(&pi, mid, 0.0, AeroSolver::FullOrder).section_cl[0].re;
    crate::reference::analytic::THEODORSEN
        .iter()
        .map(|&(k, f, g)| {
            let ct = c64::new(f, g);
            let lp = model.harmonic_response(&pl, mid, k, solver).section_cl[0];
            let lq = model.harmonic_response(&pi, mid, k, solver).section_cl[0];
            let cp = (lp - PI * k * k) / (c64::new(0.0, -k) * a0);
            let cq = (lq - c64::new(0.0, PI * k)) / (a0 * c64::new(1.0, 0.5 * k));
            LiftDeficiency {
                k,
                plunge: [cp.re, cp.im],
                pitch: [cq.re, cq.im],
                plunge_error: (cp - ct).norm() / ct.norm(),
                pitch_error: (cq - ct).norm() / ct.norm(),
            }
        })
        .collect()
}

/// The long wing of the unsteady checks: aspect ratio 100, 24 chordwise panels a
/// surface, 4 strips, with the given wake.
pub fn long_wing(
    wake_length: f64,
    wake_rows: usize,
    wake_model: crate::config::WakeModel,
    aero_modes: usize,
) -> Config {
    Config {
        aspect_ratio: 100.0,
        mesh: MeshSpec::Custom { chordwise: 24, spanwise: 4 },
        wake_length,
        wake_rows,
        wake_model,
        aero_modes,
        ..Config::default()
    }
}

/// The paper's wing-alone flutter cases (docs/method.md §6): (aspect ratio, case, paper's
/// ROM, NASTRAN), shown for information beside the physics references.
pub const PAPER_WING_CASES: [(f64, &str, f64, f64); 3] =
    [(2.0, "B", 2.93, 2.91), (1.0, "C", 3.38, 3.38), (7.0, "A (wing alone)", 2.23, 2.23)];

/// The mesh-convergence study of U_F (`scripts/convergence.py`; docs/validation.md).
const STUDY: &str = include_str!("converged.json");

/// One case of the mesh-convergence study: the wing and its mesh-converged U_F.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvergedCase {
    /// t/c.
    pub thickness_ratio: f64,
    /// Exposed semispan over chord.
    pub aspect_ratio: f64,
    /// D/c (0: the wing alone).
    pub body_diameter_ratio: f64,
    /// The mesh-converged flutter speed U_F/(bω_θ).
    pub converged: f64,
}

/// The cases of the mesh-convergence study (`src/reference/converged.json`), in its order.
pub fn converged_cases() -> Result<Vec<ConvergedCase>> {
    let bad = |what: &str| Error::Parse { message: format!("src/reference/converged.json: {what}") };
    let v: serde_json::Value = serde_json::from_str(STUDY).map_err(|e| bad(&e.to_string()))?;
    let cases = v["cases"].as_array().ok_or_else(|| bad("no cases"))?;
    cases
        .iter()
        .map(|c| {
            let f = |k: &str| c[k].as_f64().ok_or_else(|| bad(&format!("a case without {k}")));
            Ok(ConvergedCase {
                thickness_ratio: f("thickness_ratio")?,
                aspect_ratio: f("aspect_ratio")?,
                body_diameter_ratio: f("body_diameter_ratio")?,
                converged: f("converged")?,
            })
        })
        .collect()
}

/// The converged U_F of the study's case (t/c, AR, D/c) among `cases`, if it has it.
fn converged_speed(cases: &[ConvergedCase], thickness_ratio: f64, aspect_ratio: f64, body: f64) -> Option<f64> {
    cases
        .iter()
        .find(|c| (c.thickness_ratio, c.aspect_ratio, c.body_diameter_ratio) == (thickness_ratio, aspect_ratio, body))
        .map(|c| c.converged)
}

/// Flutter speed of a configuration (None when no flutter in its speed range).
pub fn flutter_speed(cfg: &Config) -> Result<Option<f64>> {
    Ok(flutter_point(cfg)?.map(|f| f.speed))
}

/// The flutter point of `cfg` (the full-order model's, with the ROM's crossing).
fn flutter_point(cfg: &Config) -> Result<Option<crate::aeroelastic::FlutterPoint>> {
    Ok(crate::analysis::flutter(&Case::of(cfg)?, false, &mut |_| {})?.sweep.flutter)
}

/// The flutter rows of the validation table: physics first (the independent doublet
/// lattice for the flat-plate limit, the mesh-converged values for the auto mesh's
/// error, strip theory for the long wing), then the paper's numbers for information.
pub fn flutter_table() -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    let speed = |cfg: &Config| -> Result<f64> { Ok(flutter_speed(cfg)?.unwrap_or(f64::NAN)) };
    let study = converged_cases()?;
    for &(ar, dlm) in DLM_FLUTTER_SPEED.iter().filter(|r| r.0 < 10.0) {
        let thin = Config { aspect_ratio: ar, thickness_ratio: 0.04, ..Config::default() };
        let (nc, ns) = thin.panels();
        rows.push(Row {
            key: format!("flutter.ar{ar}.thin"),
            quantity: format!("AR {ar}, 4 % thick (flat-plate limit), auto {nc}×{ns}: U_F/(bω_θ)"),
            ours: speed(&thin)?,
            reference: Some(dlm),
            source: "independent doublet lattice + P-K (docs/method.md §7)".into(),
        });
        if let Some(u) = converged_speed(&study, 0.04, ar, 0.0) {
            rows.push(Row {
                key: format!("flutter.ar{ar}.thin.converged"),
                quantity: format!("AR {ar}, 4 % thick, mesh-converged: U_F/(bω_θ)"),
                ours: u,
                reference: Some(dlm),
                source: "independent doublet lattice + P-K (docs/method.md §7)".into(),
            });
        }
    }
    for t in [0.04, 0.08, 0.12, 0.2] {
        for ar in [1.0, 2.0, 7.0] {
            let Some(converged) = converged_speed(&study, t, ar, 0.0) else { continue };
            let cfg = Config { aspect_ratio: ar, thickness_ratio: t, ..Config::default() };
            let (nc, ns) = cfg.panels();
            rows.push(Row {
                key: format!("flutter.auto.t{t}.ar{ar}"),
                quantity: format!("t/c {t}, AR {ar}, auto {nc}×{ns}: U_F/(bω_θ)"),
                ours: speed(&cfg)?,
                reference: Some(converged),
                source: "the mesh-converged value (src/reference/converged.json)".into(),
            });
        }
    }
    let long = Config { aspect_ratio: 100.0, ..Config::default() };
    rows.push(Row {
        key: "flutter.ar100".into(),
        quantity: "AR 100 wing, auto mesh: U_F/(bω_θ)".into(),
        ours: speed(&long)?,
        reference: Some(STRIP_THEORY_FLUTTER_SPEED),
        source: "strip theory with Theodorsen (AR → ∞)".into(),
    });
    let divergence = |cfg: &Config| -> Result<f64> {
        let case = Case::of(cfg)?;
        Ok(crate::analysis::flutter(&case, false, &mut |_| {})?.divergence.unwrap_or(f64::NAN))
    };
    rows.push(Row {
        key: "divergence.ar100".into(),
        quantity: "AR 100 wing, auto mesh: U_D/(bω_θ)".into(),
        ours: divergence(&long)?,
        reference: Some(LIFTING_LINE_DIVERGENCE[1].1),
        source: "lifting line with the NACA 0012 section (docs/method.md §7)".into(),
    });
    // The wake's length at the same δ (4 rows a chord): 40 chords the reference.
    for ar in [1.0, 2.0, 7.0, 20.0] {
        let wake = |chords: f64| Config {
            aspect_ratio: ar,
            wake_length: chords,
            wake_rows: (4.0 * chords) as usize,
            ..Config::default()
        };
        let reference = speed(&wake(40.0))?;
        for chords in [10.0, 20.0] {
            rows.push(Row {
                key: format!("flutter.wake_length.ar{ar}.{chords}"),
                quantity: format!("AR {ar}, a {chords}-chord wake ({} rows): U_F/(bω_θ)", 4.0 * chords),
                ours: speed(&wake(chords))?,
                reference: Some(reference),
                source: "a 40-chord wake (160 rows)".into(),
            });
        }
    }
    // The ROM's modes: U_F is the full-order model's whatever their number; the ROM's
    // own crossing beside it.
    let full = flutter_point(&Config::default())?;
    for modes in [20, 40, 80] {
        let p = flutter_point(&Config { aero_modes: modes, ..Config::default() })?;
        rows.push(Row {
            key: format!("flutter.modes.{modes}"),
            quantity: format!("default case, {modes} aerodynamic modes asked: U_F/(bω_θ)"),
            ours: p.map_or(f64::NAN, |p| p.speed),
            reference: full.map(|p| p.speed),
            source: "the full-order flutter point with 20 modes".into(),
        });
        rows.push(Row {
            key: format!("flutter.modes.{modes}.rom"),
            quantity: format!("default case, {modes} aerodynamic modes asked: the ROM's crossing"),
            ours: p.and_then(|p| p.rom_speed).unwrap_or(f64::NAN),
            reference: full.map(|p| p.speed),
            source: "the full-order flutter point".into(),
        });
    }
    for &(ar, case, paper, nastran) in &PAPER_WING_CASES {
        let base = Config { aspect_ratio: ar, ..Config::default() };
        for (label, cfg) in [
            ("auto mesh", base.clone()),
            (
                "16×50 (paper's mesh)",
                Config { mesh: MeshSpec::Preset(crate::config::MeshPreset::Paper), ..base.clone() },
            ),
            (
                "freestream C_p (paper's)",
                Config { pressure_linearisation: crate::config::Linearisation::Freestream, ..base.clone() },
            ),
        ] {
            rows.push(Row {
                key: format!("flutter.paper.ar{ar}.{label}"),
                quantity: format!("case {case}: AR {ar} wing, {label}: U_F/(bω_θ)"),
                ours: speed(&cfg)?,
                reference: Some(paper),
                source: format!("paper's ROM, NASTRAN {nastran} (for information)"),
            });
        }
    }
    Ok(rows)
}

/// The unsteady rows of the validation table.
pub fn unsteady_table() -> Result<Vec<Row>> {
    use crate::aero::model::{AeroModel, AeroOptions, AeroSolver};
    use crate::config::WakeModel;
    let mut rows = Vec::new();
    let build = |cfg: &Config| {
        let case = Case::for_purpose(cfg.clone(), Purpose::Aero).map_err(Error::first)?;
        AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {})
    };
    for (label, cfg) in [
        ("linear wake 15c/360 rows", long_wing(15.0, 360, WakeModel::Linear, 700)),
        ("default wake 10c/40 rows", long_wing(10.0, 40, WakeModel::Linear, 20)),
        ("constant wake 10c/40 rows, first row ¼δ", long_wing(10.0, 40, WakeModel::Constant, 20)),
    ] {
        let m = build(&cfg)?;
        for (solver, name) in [(AeroSolver::FullOrder, "full order"), (AeroSolver::Rom, "ROM")] {
            let d = lift_deficiency(&m, solver);
            let worst = d.iter().map(|r| r.plunge_error.max(r.pitch_error)).fold(0.0, f64::max);
            let at1 = d.last().map(|r| r.plunge_error.max(r.pitch_error)).unwrap_or(f64::NAN);
            rows.push(Row {
                key: format!("theodorsen.{label}.{name}"),
                quantity: format!(
                    "AR 100 section, {label}, {name}: max error of C(k), k ≤ 1 (at k = 1: {:.1} %)",
                    100.0 * at1
                ),
                ours: worst,
                reference: Some(0.0),
                source: "Theodorsen".into(),
            });
        }
    }
    Ok(rows)
}

/// The typical-section rows (docs/method.md §7, Table 1).
pub fn typical_section_table() -> Result<Vec<Row>> {
    use crate::reference::typical_section::{analyze, SectionAero};
    let cfg = Config::default();
    let case = Case::of_purpose(&cfg, Purpose::Steady)?;
    let speeds = cfg.speeds.values();
    let mut rows = Vec::new();
    for (aero, name, u, w) in [
        (SectionAero::Theodorsen, "Theodorsen (p-k, exact)", 2.2162, 0.6540),
        (SectionAero::Jones, "R.T. Jones two-lag, P-method", 2.2025, 0.6495),
        (SectionAero::Steady, "steady, P-method", 1.8791, 0.5567),
    ] {
        let r = analyze(&case, aero, &speeds)?;
        let f = r.flutter.ok_or_else(|| Error::Numerical { what: format!("no {name} flutter") })?;
        rows.push(Row {
            key: format!("section.{name}.speed"),
            quantity: format!("typical section, {name}: U_F/(bω_θ)"),
            ours: f.speed,
            reference: Some(u),
            source: "docs/method.md §7".into(),
        });
        rows.push(Row {
            key: format!("section.{name}.frequency"),
            quantity: format!("typical section, {name}: ω_F/ω_θ"),
            ours: f.frequency,
            reference: Some(w),
            source: "docs/method.md §7".into(),
        });
    }
    let d = analyze(&case, SectionAero::Steady, &speeds)?.divergence.unwrap_or(f64::NAN);
    rows.push(Row {
        key: "section.divergence".into(),
        quantity: "typical section: divergence r_α √(μ̃/(1 + 2a))".into(),
        ours: d,
        reference: Some(2.8868),
        source: "docs/method.md §7".into(),
    });
    Ok(rows)
}

/// The paper's wing-body cases (docs/method.md §6): body diameter D/c = 0.4 on the side of
/// which sits the wing of the given exposed aspect ratio.
pub const PAPER_BODY_DIAMETER: f64 = 0.4;

/// Slender-body theory's lift of a wing-body over that of its exposed wing panels
/// joined (the wing alone of equal exposed aspect ratio), K_W(B) + K_B(W) ≈ (1 + r/s_m)²
/// (Pitts, Nielsen & Kaattari), r the body radius and s_m the combination's semispan.
pub fn slender_body_factor(body_diameter_ratio: f64, aspect_ratio: f64) -> f64 {
    let r = 0.5 * body_diameter_ratio;
    (1.0 + r / (r + aspect_ratio)).powi(2)
}

/// The wing-body rows of the validation table: the fuselage alone against the exact
/// ellipsoid, the steady lift against slender-body theory, and the paper's cases A and
/// C′ with the wing-body minus wing-alone flutter speed.
pub fn wing_body_table() -> Result<Vec<Row>> {
    use crate::geometry::fuselage::FuselageSpec;
    let mut rows = Vec::new();
    let mesh = FuselageSpec::alone(1.0, 2.0, 0.0, 2.0, [12, 12, 0]).mesh_alone();
    let e = ellipsoid_errors(&mesh, 2.0, 1.0)?;
    rows.push(Row {
        key: "fuselage.ellipsoid.k".into(),
        quantity: "fuselage mesher, 2:1 spheroid (24 × 24): potential factor k".into(),
        ours: e.k_fit,
        reference: Some(ellipsoid_potential_factor(2.0, 1.0)),
        source: "exact (Lamb)".into(),
    });
    let d = PAPER_BODY_DIAMETER;
    for ar in [1.0, 2.0, 7.0] {
        let alone = steady(&Config { aspect_ratio: ar, ..Config::default() })?;
        let body = steady(&Config { aspect_ratio: ar, body_diameter_ratio: d, ..Config::default() })?;
        rows.push(Row {
            key: format!("wing_body.lift.ar{ar}"),
            quantity: format!("C_Lα wing-body / wing alone, D/c {d}, AR {ar}, auto mesh"),
            ours: body.slope.wing / alone.slope.wing,
            reference: Some(slender_body_factor(d, ar)),
            source: "slender-body theory (1 + r/s_m)² (exact as AR → 0)".into(),
        });
    }
    let speed = |cfg: &Config| -> Result<f64> { Ok(flutter_speed(cfg)?.unwrap_or(f64::NAN)) };
    let paper = MeshSpec::Preset(crate::config::MeshPreset::Paper);
    for (label, mesh) in [("auto", MeshSpec::Preset(crate::config::MeshPreset::Auto)), ("16×50 (paper's)", paper)] {
        let cfg = Config { aspect_ratio: 7.0, body_diameter_ratio: d, mesh, ..Config::default() };
        rows.push(Row {
            key: format!("flutter.case_a.{label}"),
            quantity: format!("case A: wing-body D/c {d}, AR 7, {label}: U_F/(bω_θ)"),
            ours: speed(&cfg)?,
            reference: Some(2.23),
            source: "paper's ROM and NASTRAN (both 2.23)".into(),
        });
    }
    for (ar, reference, source) in [
        (1.0, Some(8.1), "case C′: paper's ROM +8.1 % (NASTRAN +5.7 %)"),
        (2.0, None, "—"),
        (7.0, Some(0.0), "case A: paper \"the same\" (both 2.23)"),
    ] {
        let alone = speed(&Config { aspect_ratio: ar, ..Config::default() })?;
        let body = speed(&Config { aspect_ratio: ar, body_diameter_ratio: d, ..Config::default() })?;
        rows.push(Row {
            key: format!("flutter.wing_body_increment.ar{ar}"),
            quantity: format!("U_F wing-body over wing alone − 1, D/c {d}, AR {ar}, auto mesh, %"),
            ours: 100.0 * (body / alone - 1.0),
            reference,
            source: source.into(),
        });
    }
    Ok(rows)
}

/// The thickness of the planform lift-slope comparison: thin enough for the lifting-
/// surface references (the thick section's excess over the flat plate is ~2.5–3 % at
/// t/c 0.04, [`THICK_WING_CL_ALPHA`]'s 7–8 % at 0.12 scaled by t/c), on the auto mesh.
pub const PLANFORM_THICKNESS: f64 = 0.04;

/// `bemrom steady`'s C_Lα (pressure integration, on the exposed planform area) of a
/// t/c 0.04 wing of the given planform on the auto mesh.
pub fn planform_lift_slope(aspect_ratio: f64, taper_ratio: f64, sweep_deg: f64) -> Result<f64> {
    let cfg = Config { aspect_ratio, taper_ratio, sweep_deg, thickness_ratio: PLANFORM_THICKNESS, ..Config::default() };
    Ok(steady(&cfg)?.slope.wing)
}

/// The Helmbold–Diederich (DATCOM) C_Lα of a thin trapezoidal half wing of
/// `aspect_ratio` = semispan / root chord: full-span aspect ratio A = 2s²/S_half =
/// 4 AR/(1 + λ), mid-chord sweep from the quarter-chord line and the taper.
pub fn planform_datcom(aspect_ratio: f64, taper_ratio: f64, sweep_deg: f64) -> f64 {
    let full = 4.0 * aspect_ratio / (1.0 + taper_ratio);
    let plan = crate::geometry::planform::Planform {
        root_chord: 1.0,
        semispan: aspect_ratio,
        root_y: 0.0,
        taper_ratio,
        sweep_deg,
    };
    crate::reference::analytic::helmbold_diederich(full, plan.tan_sweep_at(0.5), 1.0)
}

/// The aspect ratio (semispan / chord) of the sweep-trend comparison: long enough for
/// strip theory to describe the trend (unswept, bemrom lies 8 % above the strip limit
/// there, DLM 7 %) and cheap on the auto mesh (~1 s a run).
pub const SWEEP_TREND_ASPECT_RATIO: f64 = 7.0;

/// The sweep angles of the sweep-trend comparison, degrees.
pub const SWEEP_TREND_ANGLES: [f64; 5] = [-30.0, -15.0, 15.0, 30.0, 45.0];

/// The flutter speed of the uniform Table 1 cantilever of [`SWEEP_TREND_ASPECT_RATIO`]
/// swept by `sweep_deg` (untapered, the wing alone), by bemrom (auto mesh) and by the
/// modified strip theory of [`crate::reference::swept_strip`] on the same beam.
pub fn sweep_trend_point(sweep_deg: f64) -> Result<(f64, f64)> {
    let cfg = Config { aspect_ratio: SWEEP_TREND_ASPECT_RATIO, sweep_deg, ..Config::default() };
    let ours = flutter_speed(&cfg)?.unwrap_or(f64::NAN);
    let modes = crate::analysis::beam_of(&cfg).modes(cfg.structural_modes())?;
    let strip = crate::reference::swept_strip::flutter(&modes, 1.0, cfg.a)?.speed;
    Ok((ours, strip))
}

/// The mesh-convergence case of the planform: a tapered (λ 0.5), swept (Λ 30°) wing on
/// the body (D/c 0.4), AR 2, Table 1, NACA 0012.
pub fn planform_convergence_case() -> Config {
    Config { taper_ratio: 0.5, sweep_deg: 30.0, body_diameter_ratio: PAPER_BODY_DIAMETER, ..Config::default() }
}

/// Meshes of the planform convergence study (chordwise × spanwise per surface), each
/// 1.5 times the one before in both directions.
pub const PLANFORM_MESHES: [(usize, usize); 3] = [(16, 8), (24, 12), (36, 18)];

/// U_F of [`planform_convergence_case`] on each of [`PLANFORM_MESHES`], and Richardson's
/// extrapolation from the last three (order from the two differences).
pub fn planform_convergence() -> Result<(Vec<f64>, f64)> {
    let mut speeds = Vec::new();
    for (chordwise, spanwise) in PLANFORM_MESHES {
        let cfg = Config { mesh: MeshSpec::Custom { chordwise, spanwise }, ..planform_convergence_case() };
        speeds.push(flutter_speed(&cfg)?.unwrap_or(f64::NAN));
    }
    let n = speeds.len();
    let (d1, d2) = (speeds[n - 2] - speeds[n - 3], speeds[n - 1] - speeds[n - 2]);
    // Geometric differences d2 = r d1: the remaining error is d2 r/(1 − r).
    let r = d2 / d1;
    let extrapolated = speeds[n - 1] + d2 * r / (1.0 - r);
    Ok((speeds, extrapolated))
}

/// The planform rows: the lift slope of swept and tapered thin wings against the
/// vortex lattice and the DATCOM formula, the sweep trend of the flutter speed against
/// modified strip theory, the straight-wing limit and the mesh convergence of a
/// tapered, swept wing-body.
pub fn planform_table() -> Result<Vec<Row>> {
    use crate::reference::analytic::PLANFORM_VLM_CL_ALPHA;
    let mut rows = Vec::new();
    for (ar, taper, sweep, vlm) in PLANFORM_VLM_CL_ALPHA {
        let ours = planform_lift_slope(ar, taper, sweep)?;
        let name = format!("AR {ar}, λ {taper}, Λ {sweep}°");
        rows.push(Row {
            key: format!("planform.cl_alpha.{taper}.{sweep}"),
            quantity: format!("C_Lα, {name}, t/c 0.04, auto mesh, per rad"),
            ours,
            reference: Some(vlm),
            source: "vortex lattice, thin (scripts/planform_vlm.py)".into(),
        });
        rows.push(Row {
            key: format!("planform.datcom.{taper}.{sweep}"),
            quantity: format!("C_Lα, {name}, t/c 0.04, auto mesh, per rad"),
            ours,
            reference: Some(planform_datcom(ar, taper, sweep)),
            source: "Helmbold–Diederich/Polhamus formula (DATCOM 4.1.3.2, ±5 %)".into(),
        });
    }
    let (zero, zero_strip) = sweep_trend_point(0.0)?;
    for sweep in SWEEP_TREND_ANGLES {
        let (ours, strip) = sweep_trend_point(sweep)?;
        rows.push(Row {
            key: format!("planform.sweep_trend.{sweep}"),
            quantity: format!("U_F(Λ {sweep}°)/U_F(0), uniform cantilever, AR 7, auto mesh"),
            ours: ours / zero,
            reference: Some(strip / zero_strip),
            source: "modified strip theory (Barmby, Cunningham & Garrick, NACA Rep. 1014)".into(),
        });
    }
    let small = flutter_speed(&Config { sweep_deg: 0.01, taper_ratio: 0.9999, ..Config::default() })?;
    let straight = flutter_speed(&Config::default())?;
    if let (Some(small), Some(straight)) = (small, straight) {
        rows.push(Row {
            key: "planform.straight_limit".into(),
            quantity: "U_F(λ 0.9999, Λ 0.01°)/U_F(rectangular), default case".into(),
            ours: small / straight,
            reference: Some(1.0),
            source: "continuity".into(),
        });
    }
    let (speeds, extrapolated) = planform_convergence()?;
    let auto = flutter_speed(&planform_convergence_case())?.unwrap_or(f64::NAN);
    let finest = PLANFORM_MESHES[PLANFORM_MESHES.len() - 1];
    rows.push(Row {
        key: "planform.convergence.finest".into(),
        quantity: format!(
            "U_F, λ 0.5, Λ 30°, D/c 0.4, AR 2, {}×{} (of {:?}), against the extrapolated",
            finest.0, finest.1, PLANFORM_MESHES
        ),
        ours: speeds[speeds.len() - 1],
        reference: Some(extrapolated),
        source: "Richardson extrapolation of the three meshes".into(),
    });
    rows.push(Row {
        key: "planform.convergence.auto".into(),
        quantity: "U_F, λ 0.5, Λ 30°, D/c 0.4, AR 2, auto mesh, against the extrapolated".into(),
        ours: auto,
        reference: Some(extrapolated),
        source: "Richardson extrapolation of the three meshes".into(),
    });
    Ok(rows)
}
