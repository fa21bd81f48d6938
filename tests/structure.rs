//! The beam finite-element model (docs/method.md §3.1, §5.6, §7).

use bemrom::analysis::beam_of;
use bemrom::config::Config;
use bemrom::structure::beam::{Beam, Section, BETA1};

fn beam(cfg: &Config, elements: usize) -> Beam {
    beam_of(&Config { beam_elements: elements, ..cfg.clone() })
}

#[test]
fn uncoupled_cantilever_frequencies() {
    // x_α = 0 decouples bending and torsion. Bending: β_n² √(EI/mL⁴) with β L = 1.8751,
    // 4.6941, 7.8548; torsion: (2n − 1)π/2 · √(GJ/(I_α L²)). Within 0.1 % with the
    // default 50 elements, so that the beam's share of U_F's error stays far below the
    // panel mesh's (0.2–1.2 %, docs/validation.md): Hermite bending converges as h⁴,
    // linear torsion as h² (measured 0.1 % at the third torsion mode, less below).
    let cfg = Config { x_alpha: 0.0, ..Config::default() };
    let b = beam_of(&cfg);
    let s = b.section;
    let l = b.length;
    let bend = |beta: f64| beta * beta * (s.ei / (s.mass * l.powi(4))).sqrt();
    let tors = |n: f64| (2.0 * n - 1.0) * std::f64::consts::PI / 2.0 * (s.gj / (s.inertia * l * l)).sqrt();
    let mut expected =
        vec![bend(BETA1), bend(4.694_091_132_974_175), bend(7.854_757_438_237_613), tors(1.0), tors(2.0)];
    expected.sort_by(|a, b| a.total_cmp(b));
    let modes = b.modes(6).unwrap();
    let mut matched = 0;
    for w in &expected {
        let got = modes.frequencies.iter().map(|f| (f - w).abs() / w).fold(f64::INFINITY, f64::min);
        assert!(got < 1e-3, "frequency {w}: nearest computed off by {got}; {:?}", modes.frequencies);
        matched += 1;
    }
    assert_eq!(matched, 5);
    // The parameters are set so that ω_h = σ ω_θ and ω_θ = 1 (docs/method.md §2).
    assert!((bend(BETA1) - cfg.sigma).abs() < 1e-12);
    assert!((tors(1.0) - 1.0).abs() < 1e-12);
}

#[test]
fn coupled_table1_frequencies() {
    // docs/method.md §7: 0.398607, 1.02210, 2.43949, 3.13416 ω_θ, within 0.2 %.
    let reference = [0.398607, 1.02210, 2.43949, 3.13416];
    for ar in [1.0, 2.0, 7.0] {
        // The dimensionless frequencies do not depend on the length.
        let modes = beam_of(&Config { aspect_ratio: ar, ..Config::default() }).modes(4).unwrap();
        for (w, r) in modes.frequencies.iter().zip(reference) {
            assert!((w - r).abs() / r < 2e-3, "AR {ar}: {w} vs {r}");
        }
    }
}

#[test]
fn frequencies_converge_from_above_with_elements() {
    // A consistent-mass Rayleigh–Ritz model overestimates every frequency and
    // converges monotonically from above.
    let cfg = Config::default();
    let coarse = beam(&cfg, 10).modes(4).unwrap().frequencies;
    let fine = beam(&cfg, 40).modes(4).unwrap().frequencies;
    let finer = beam(&cfg, 160).modes(4).unwrap().frequencies;
    for i in 0..4 {
        assert!(coarse[i] >= fine[i] - 1e-12 && fine[i] >= finer[i] - 1e-12, "mode {i}: {coarse:?} {fine:?} {finer:?}");
    }
}

#[test]
fn modes_are_mass_orthonormal() {
    let b = beam_of(&Config::default());
    let (m, k) = b.matrices();
    let modes = b.modes(4).unwrap();
    let v = &modes.shapes;
    let mm = v.transpose() * &m * v;
    let kk = v.transpose() * &k * v;
    for i in 0..4 {
        for j in 0..4 {
            let d = if i == j { 1.0 } else { 0.0 };
            assert!((mm[(i, j)] - d).abs() < 1e-10, "M[{i},{j}] = {}", mm[(i, j)]);
            let kd = if i == j { modes.frequencies[i].powi(2) } else { 0.0 };
            // K's entries are ~EI/h³ ~ 10⁶ times the modal stiffness: round-off ~1e-9.
            let scale = 1.0 + modes.frequencies[i] * modes.frequencies[j];
            assert!((kk[(i, j)] - kd).abs() < 1e-8 * scale, "K[{i},{j}] = {}", kk[(i, j)]);
        }
    }
}

#[test]
fn shape_interpolation_is_continuous_and_clamped() {
    let b = beam_of(&Config::default());
    let modes = b.modes(4).unwrap();
    for mode in 0..4 {
        let root = modes.at(mode, 0.0);
        assert_eq!((root.w, root.slope, root.theta), (0.0, 0.0, 0.0));
        // Continuity across an element boundary.
        let h = b.length / b.elements.count() as f64;
        let (l, r) = (modes.at(mode, 5.0 * h - 1e-9), modes.at(mode, 5.0 * h + 1e-9));
        assert!((l.w - r.w).abs() < 1e-8 && (l.slope - r.slope).abs() < 1e-6 && (l.theta - r.theta).abs() < 1e-6);
        // The slope is the derivative of the deflection.
        let y = 0.37 * b.length;
        let d = 1e-6;
        let fd = (modes.at(mode, y + d).w - modes.at(mode, y - d).w) / (2.0 * d);
        assert!(
            (fd - modes.at(mode, y).slope).abs() < 1e-6 * (1.0 + fd.abs()),
            "mode {mode}: {fd} vs {}",
            modes.at(mode, y).slope
        );
    }
}

#[test]
fn bad_structures_are_refused() {
    let good = beam_of(&Config::default());
    let bad = Beam { section: Section { unbalance: 1e6, ..good.section }, ..good.clone() };
    assert!(bad.modes(4).is_err());
    assert!(good.modes(0).is_err());
    assert!(good.modes(10_000).is_err());
    let e = Config { r_alpha: 0.05, ..Config::default() }.validate().unwrap_err();
    assert_eq!(e.parameter(), Some("r_alpha"));
}

#[test]
fn dimensional_input_converts_to_table1() {
    use bemrom::structure::dimensional::Dimensional;
    // A 0.3 m chord, ω_θ = 60 rad/s, sea-level air: built from Table 1 and back.
    let table1 = Config::default();
    let d = Dimensional::from_config(&table1, 0.3, 60.0, 1.225);
    let (cfg, scales) = d.apply(&Config::default()).unwrap();
    for (a, b) in [
        (cfg.sigma, table1.sigma),
        (cfg.a, table1.a),
        (cfg.x_alpha, table1.x_alpha),
        (cfg.mass_ratio, table1.mass_ratio),
        (cfg.r_alpha, table1.r_alpha),
        (cfg.aspect_ratio, table1.aspect_ratio),
    ] {
        assert!((a - b).abs() < 1e-12 * (1.0 + b.abs()), "{a} vs {b}");
    }
    assert!((scales.omega_theta - 60.0).abs() < 1e-9 && (scales.speed - 9.0).abs() < 1e-9);
    // The same beam: identical dimensionless frequencies.
    let f1 = beam_of(&cfg).modes(4).unwrap().frequencies;
    let f2 = beam_of(&table1).modes(4).unwrap().frequencies;
    for (a, b) in f1.iter().zip(&f2) {
        // The dense eigensolver is accurate to ε·λ_max ≈ 1e-16 × 10⁸ on ω²: 1e-6 relative.
        assert!((a - b).abs() < 1e-6 * b, "{a} vs {b}");
    }
    // Bad physical input names the field.
    let bad = Dimensional { gj: -1.0, ..d };
    assert_eq!(bad.apply(&Config::default()).unwrap_err().parameter(), Some("structure.gj"));
}

/// A point mass row of a configuration.
fn point_mass(station: f64, mass: f64, offset: f64, inertia: f64) -> bemrom::config::point_masses::PointMass {
    bemrom::config::point_masses::PointMass { station, mass, offset, inertia }
}

#[test]
fn a_tip_mass_lowers_the_first_bending_frequency_as_the_exact_equation_says() {
    // A uniform cantilever (x_α = 0: bending alone) with a tip mass M = 0.5 m L: its first
    // bending mode is λ² √(EI/mL⁴) with λ the first root of
    // 1 + cos λ cosh λ + (M/mL) λ (cos λ sinh λ − sin λ cosh λ) = 0 (λ = 1.4200…).
    // Hermite cubics converge as h⁴ in the frequency (measured 9e-8 with 10 elements,
    // 4e-10 with 40): bound 1e-6 with 10.
    let ratio = 0.5;
    let f = |l: f64| 1.0 + l.cos() * l.cosh() + ratio * l * (l.cos() * l.sinh() - l.sin() * l.cosh());
    let (mut lo, mut hi) = (1.0, BETA1);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(lo) * f(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let lambda = 0.5 * (lo + hi);
    let mut cfg = Config { x_alpha: 0.0, beam_elements: 10, ..Config::default() };
    let plain = beam_of(&cfg);
    // M = ratio · m L in the table's units of m·b (b = 1).
    cfg.point_masses = vec![point_mass(1.0, ratio * plain.length, 0.0, 0.0)];
    let b = beam_of(&cfg);
    let s = b.section;
    let exact = lambda * lambda * (s.ei / (s.mass * b.length.powi(4))).sqrt();
    let w = b.modes(1).unwrap().frequencies[0];
    assert!((w / exact - 1.0).abs() < 1e-6, "ω₁ = {w} against {exact} (λ = {lambda})");
    assert!(w < plain.modes(1).unwrap().frequencies[0]);
}

#[test]
fn a_mass_off_the_elastic_axis_couples_the_modes_as_an_independent_element_model_does() {
    // Table 1's beam (x_α 0.1) on 8 elements with a mass of 2 m·b at η = 0.6 (inside an
    // element), 0.5 b ahead of the elastic axis, its own inertia 0.3 m·b³: the first six
    // frequencies of an independent element model (the same Hermite and linear shape
    // functions, the element integrals exact by polynomial algebra, scipy's eigh),
    // 0.33195360368844, 0.70695139347025, 2.1344946104738, 2.9439231693840,
    // 4.1315087104308, 6.5597439312170. The same discretisation: only round-off apart,
    // bound 1e-9.
    let mut cfg = Config { beam_elements: 8, ..Config::default() };
    cfg.point_masses = vec![point_mass(0.6, 2.0, -0.5, 0.3)];
    let w = beam_of(&cfg).modes(6).unwrap().frequencies;
    let reference = [
        0.3319536036884377,
        0.7069513934702539,
        2.134494610473793,
        2.9439231693839534,
        4.1315087104308,
        6.559743931217001,
    ];
    for (a, b) in w.iter().zip(reference) {
        assert!((a / b - 1.0).abs() < 1e-9, "{w:?} against {reference:?}");
    }
}

#[test]
fn a_mass_forward_of_the_elastic_axis_raises_the_flutter_speed() {
    // Mass balance: a tip store of 0.4 m·b one semichord ahead of the elastic axis moves
    // the torsion mode's c.g. forward and raises U_F above the bare wing's (6.495 against
    // 2.786); one semichord aft lowers it (2.283). A sweep to 10 bω_θ holds all three.
    let u_f = |offset: Option<f64>| {
        let mut cfg = Config::default();
        cfg.speeds.max = 10.0;
        cfg.speeds.count = 120;
        if let Some(x) = offset {
            cfg.point_masses = vec![point_mass(1.0, 0.4, x, 0.0)];
        }
        let case = bemrom::Case::of(&cfg).unwrap();
        bemrom::analysis::flutter(&case, false, &mut |_| {}).unwrap().sweep.flutter.map(|f| f.speed)
    };
    let bare = u_f(None).unwrap();
    let aft = u_f(Some(1.0)).unwrap();
    assert!(aft < 0.9 * bare, "aft {aft} against {bare}");
    let forward = u_f(Some(-1.0)).unwrap();
    assert!(forward > 1.1 * bare, "forward {forward} against {bare}");
}

/// A beam_table row.
fn station(station: f64, ei: f64, gj: f64, mass: f64, inertia: f64) -> bemrom::config::beam_table::BeamStation {
    bemrom::config::beam_table::BeamStation { station, ei, gj, mass, inertia, cg_shift: 0.0, ea_shift: 0.0 }
}

#[test]
fn a_uniform_table_is_the_uniform_beam_and_a_linear_one_the_taper() {
    // Equal rows at η = 0, 0.5, 1 of 50 elements: the same matrices bit for bit (the
    // station 0.5 is the uniform beam's node 25, each half's 25 elements have its length
    // L/50, and each lerp of equal sections is the section).
    let base = Config::default();
    let mut uniform = base.clone();
    uniform.beam_table =
        vec![station(0.0, 1.0, 1.0, 1.0, 1.0), station(0.5, 1.0, 1.0, 1.0, 1.0), station(1.0, 1.0, 1.0, 1.0, 1.0)];
    assert_eq!(beam_of(&uniform).elements.count(), 50);
    assert_eq!(beam_of(&uniform).modes(6).unwrap().frequencies, beam_of(&base).modes(6).unwrap().frequencies);
    // Rows linear in η, one at η = 0.37, off the uniform nodes: it becomes a node, with
    // ⌈18.5⌉ + ⌈31.5⌉ = 51 elements. On those same nodes the root-to-tip taper's
    // frequencies agree to 1e-9: the Gauss rule is exact on each element, so the
    // matrices agree to round-off, and the subspace iteration's stopping test (1024ε of
    // the Ritz values) leaves 1.2e-10 (measured). Against the taper's own 50 uniform
    // elements they differ by the discretisation error's change, the 51 elements'
    // frequencies lower (converging from above) by at most 3.5e-5 (measured, mode 5).
    let mut tapered = base.clone();
    tapered.beam_taper = bemrom::config::BeamTaper { ei: 0.4, gj: 0.5, mass: 0.6, inertia: 0.3 };
    let at = |eta: f64| {
        let l = |tip: f64| 1.0 + (tip - 1.0) * eta;
        station(eta, l(0.4), l(0.5), l(0.6), l(0.3))
    };
    let mut table = base.clone();
    table.beam_table = vec![at(0.0), at(0.37), at(1.0)];
    let tb = beam_of(&table);
    let nodes = tb.elements.nodes();
    assert_eq!(nodes.len(), 52);
    assert_eq!(nodes[19], 0.37 * tb.length);
    let same = Beam { elements: tb.elements.clone(), ..beam_of(&tapered) };
    let a = tb.modes(6).unwrap().frequencies;
    let b = same.modes(6).unwrap().frequencies;
    for (x, y) in a.iter().zip(&b) {
        assert!((x / y - 1.0).abs() < 1e-9, "{a:?} against {b:?}");
    }
    let c = beam_of(&tapered).modes(6).unwrap().frequencies;
    for (x, y) in a.iter().zip(&c) {
        assert!(x < y && (x / y - 1.0).abs() < 5e-5, "{a:?} against {c:?}");
    }
}

#[test]
fn a_step_in_the_table_converges_at_the_elements_order() {
    // EI, GJ, m and I_α step down at η (to 0.3, 0.4, 0.6, 0.5 of the root's). The step is
    // a node wherever it lies, so the frequencies converge as the torsion's linear
    // elements do, h²: successive changes from 10 to 80 elements fall by 3.5–4.5 in the
    // torsion-led modes 2–4. Measured: 4.00–4.02 with the step at η = 0.5 (10, 20, 40, 80
    // uniform elements), 3.55–3.89 at η = 0.53 (11, 21, 41, 81 elements, ⌈n_e Δη⌉ on each
    // side: the halvings are not exact). Before the nodes followed the stations the
    // step at η = 0.53 sat inside an element and the changes fell by only 1.6–2.4×.
    let freqs = |eta: f64, n: usize| {
        let mut cfg = Config { beam_elements: n, ..Config::default() };
        let (root, tip) = (station(0.0, 1.0, 1.0, 1.0, 1.0), station(1.0, 0.3, 0.4, 0.6, 0.5));
        cfg.beam_table = vec![root, station(eta, 1.0, 1.0, 1.0, 1.0), station(eta, 0.3, 0.4, 0.6, 0.5), tip];
        beam_of(&cfg).modes(4).unwrap().frequencies
    };
    for eta in [0.5, 0.53] {
        let w: Vec<Vec<f64>> = [10, 20, 40, 80].iter().map(|&n| freqs(eta, n)).collect();
        for mode in 1..4 {
            for k in 0..2 {
                let ratio = (w[k][mode] - w[k + 1][mode]) / (w[k + 1][mode] - w[k + 2][mode]);
                assert!((3.5..=4.5).contains(&ratio), "η {eta}, mode {mode}, step {k}: ratio {ratio}");
            }
        }
        // A lighter outer part raises the first (bending) frequency above the uniform
        // beam's (0.4791 at η = 0.5 against 0.3986).
        let plain = beam_of(&Config::default()).modes(4).unwrap().frequencies;
        assert!(w[3][0] > plain[0], "{:?} against {plain:?}", w[3]);
    }
}

#[test]
fn a_table_s_c_g_shift_is_the_c_g_offset_where_it_is_uniform() {
    // Every row's c.g. 0.15 b further aft is the beam of x_α + 0.15 (S_α = m(x_α + Δx_α)):
    // the matrices agree to round-off, the frequencies to the eigensolver's stopping
    // test (1e-9, as above). A shift on the outer half alone moves the coupled
    // frequencies part of the way (each between the two uniform beams').
    let base = Config { x_alpha: 0.1, ..Config::default() };
    let moved = Config { x_alpha: 0.25, ..base.clone() };
    let shifted =
        |eta: f64, d: f64| bemrom::config::beam_table::BeamStation { cg_shift: d, ..station(eta, 1.0, 1.0, 1.0, 1.0) };
    let mut table = base.clone();
    table.beam_table = vec![station(0.0, 1.0, 1.0, 1.0, 1.0), shifted(0.0, 0.15), shifted(1.0, 0.15)];
    let (a, b) = (beam_of(&table).modes(6).unwrap().frequencies, beam_of(&moved).modes(6).unwrap().frequencies);
    for (x, y) in a.iter().zip(&b) {
        assert!((x / y - 1.0).abs() < 1e-9, "{a:?} against {b:?}");
    }
    let mut outer = base.clone();
    outer.beam_table = vec![
        station(0.0, 1.0, 1.0, 1.0, 1.0),
        station(0.5, 1.0, 1.0, 1.0, 1.0),
        shifted(0.5, 0.15),
        shifted(1.0, 0.15),
    ];
    let plain = beam_of(&base).modes(2).unwrap().frequencies;
    let half = beam_of(&outer).modes(2).unwrap().frequencies;
    for m in 0..2 {
        let (lo, hi) = (plain[m].min(b[m]), plain[m].max(b[m]));
        assert!(half[m] > lo && half[m] < hi, "mode {m}: {} outside [{lo}, {hi}]", half[m]);
    }
}

#[test]
fn modal_damping_damps_its_own_mode() {
    // Rows equal to γ are the uniform γ bit for bit. A row of 0.05 on mode 2 alone adds
    // 2γω₂ to that mode's modal damping; in still air the mode also carries the air's
    // added mass, which lowers its frequency to ω_a (the branch's at U = 0.01, where the
    // air's own damping is 1e-3 of ω), so for one degree of freedom its Re λ moves by
    // −γω₂ (m/(m + m_a)) = −γω_a²/ω₂: bound 1 % of the shift (the other modes' coupling
    // through the air), and the other branches by less than 1e-3 of their frequency.
    let sweep = |cfg: &Config| {
        let case = bemrom::case::Case::of(cfg).unwrap();
        bemrom::analysis::flutter(&case, false, &mut |_| {}).unwrap().sweep
    };
    let base = Config { speeds: bemrom::config::SpeedRange { min: 0.01, max: 5.0, count: 50 }, ..Config::default() };
    let uniform = Config { structural_damping: 0.02, ..base.clone() };
    let rows = Config {
        modal_damping: vec![bemrom::config::modal_damping::ModeDamping { damping: 0.02 }; 4],
        ..uniform.clone()
    };
    let (a, b) = (sweep(&uniform), sweep(&rows));
    assert_eq!(a.flutter.map(|f| f.speed), b.flutter.map(|f| f.speed));
    let one = Config {
        modal_damping: vec![
            bemrom::config::modal_damping::ModeDamping { damping: 0.0 },
            bemrom::config::modal_damping::ModeDamping { damping: 0.05 },
        ],
        ..base.clone()
    };
    let (plain, damped) = (sweep(&base), sweep(&one));
    let omega2 = beam_of(&base).modes(4).unwrap().frequencies[1];
    for (p, d) in plain.branches.iter().zip(&damped.branches) {
        let shift = d.damping[0] - p.damping[0];
        if p.mode == 2 {
            let want = -0.05 * p.frequency[0].powi(2) / omega2;
            assert!((shift - want).abs() < 0.01 * want.abs(), "mode 2: {shift} against {want}");
        } else {
            assert!(shift.abs() < 1e-3 * p.frequency[0].abs(), "mode {}: {shift}", p.mode);
        }
    }
}

#[test]
fn a_uniform_cantilever_s_mass_shares_are_the_exact_effective_masses() {
    // x_α = 0: bending and torsion apart. The clamped–free bending modes' effective mass
    // over the beam's is (∫φ)²/∫φ² = 4σ_n²/β_n² (σ_n the mode's (cosh + cos)/(sinh + sin)
    // ratio at β_n): 0.61308, 0.18830; the linear torsion modes' sin((2n − 1)πs/2L) give
    // 8/((2n − 1)π²): 0.81057, 0.09006. With 50 elements within 1e-6 (measured 8e-9 in
    // torsion, the linear elements' h², and below 1e-9 in bending);
    // the coupled default wing's four modes then hold 60–80 % of each.
    let cfg = Config { x_alpha: 0.0, ..Config::default() };
    let modes = beam_of(&cfg).modes(6).unwrap();
    let shares = modes.mass_shares();
    let bending = |beta: f64| {
        let sigma = (beta.cosh() + beta.cos()) / (beta.sinh() + beta.sin());
        4.0 * sigma * sigma / (beta * beta)
    };
    let pi = std::f64::consts::PI;
    let mut plunge: Vec<f64> = shares.iter().map(|s| s[0]).filter(|&s| s > 1e-9).collect();
    let mut pitch: Vec<f64> = shares.iter().map(|s| s[1]).filter(|&s| s > 1e-9).collect();
    plunge.sort_by(|a, b| b.total_cmp(a));
    pitch.sort_by(|a, b| b.total_cmp(a));
    for (got, want) in plunge.iter().zip([bending(BETA1), bending(4.694_091_132_974_175)]) {
        assert!((got - want).abs() < 1e-6, "bending {got} against {want} ({plunge:?})");
    }
    for (got, want) in pitch.iter().zip([8.0 / (pi * pi), 8.0 / (9.0 * pi * pi)]) {
        assert!((got - want).abs() < 1e-6, "torsion {got} against {want} ({pitch:?})");
    }
    let coupled = beam_of(&Config::default()).modes(4).unwrap().mass_shares();
    let total = |k: usize| coupled.iter().map(|s| s[k]).sum::<f64>();
    assert!((0.6..0.9).contains(&total(0)) && (0.6..0.95).contains(&total(1)), "{coupled:?}");
}
