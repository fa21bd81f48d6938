//! The trailing-edge flap (docs/method.md §2.3): a locked or absent flap is the plain
//! wing, the flap's steady derivatives in the strip limit against thin-aerofoil theory,
//! the flap branch, and the mass-balance trend.

use bemrom::aeroelastic::control::{derivatives, FlapDerivatives};
use bemrom::analysis::{beam_of, flutter, AeroModel, AeroOptions, FlutterResult};
use bemrom::case::Case;
use bemrom::config::{Actuator, ActuatorModel, Config, FlapHinge, MeshSpec};

fn flapped(aspect_ratio: f64, chord_fraction: f64, span: [f64; 2]) -> Config {
    let mut cfg = Config { aspect_ratio, ..Config::default() };
    cfg.flap.chord_fraction = chord_fraction;
    (cfg.flap.span_start, cfg.flap.span_end) = (span[0], span[1]);
    cfg
}

fn steady(cfg: &Config) -> FlapDerivatives {
    let case = Case::of(cfg).unwrap();
    let aero = AeroModel::build(case.wing(), cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    derivatives(&aero, beam_of(cfg).flap.as_ref().unwrap(), 1.0 + cfg.a)
}

fn run(cfg: &Config) -> FlutterResult {
    flutter(&Case::of(cfg).unwrap(), false, &mut |_| {}).unwrap()
}

#[test]
fn a_locked_or_absent_flap_is_the_plain_wing_bit_for_bit() {
    let plain = run(&Config::default());
    let mut locked = flapped(2.0, 0.2, [0.3, 0.9]);
    locked.flap.hinge = FlapHinge::Locked;
    let mut absent = flapped(2.0, 0.0, [0.1, 0.4]);
    absent.flap.frequency_ratio = 7.0;
    for cfg in [locked, absent] {
        let r = run(&cfg);
        assert_eq!(r.sweep.flutter, plain.sweep.flutter);
        assert_eq!(r.divergence, plain.divergence);
        assert_eq!(r.frequencies, plain.frequencies);
        assert_eq!(r.sweep.branches, plain.sweep.branches);
        assert!(r.flap.is_none());
    }
}

#[test]
fn a_full_span_flap_s_lift_in_the_strip_limit_is_thin_aerofoil_theory_s() {
    // Thin-aerofoil theory (Glauert; Theodorsen's 2 T10): dc_l/dβ = 2(√(1 − c²) + arccos c)
    // with the hinge at c = 1 − 2c_f semichords aft of mid-chord, 3.4546 for c_f = 0.2,
    // and dc_l/dα = 2π: their ratio 0.5498 is what a full-span flap keeps on a long wing,
    // where the lift of either is the section's times the same spanwise factor. Measured
    // on a 2 % section at AR 50 (48 × 40 panels): 0.5430, −1.2 %; at AR 2 0.5738, the
    // ratio rising as the span shrinks (the flap's lift sits aft, nearer the wake, whose
    // downwash a short span concentrates). The tolerance, 2 %, is the thin section's
    // own: thickness lowers a flap's effectiveness relative to its lift slope (12 %:
    // 0.5800 at AR 2, against 0.5738 at 2 %).
    let c: f64 = 0.6;
    let theory = 2.0 * ((1.0 - c * c).sqrt() + c.acos()) / (2.0 * std::f64::consts::PI);
    let mut cfg = flapped(50.0, 0.2, [0.0, 1.0]);
    cfg.thickness_ratio = 0.02;
    cfg.mesh = MeshSpec::Custom { chordwise: 48, spanwise: 40 };
    let d = steady(&cfg);
    let ratio = d.lift / d.lift_alpha;
    assert!((ratio / theory - 1.0).abs() < 0.02, "ratio {ratio}, theory {theory}");
    assert!(d.hinge < 0.0 && d.hinge_alpha < 0.0, "{d:?}");
}

#[test]
fn the_flap_branch_is_labelled_and_an_under_balanced_flap_flutters_lower() {
    // On a soft hinge (ω_β = ω_θ) a flap whose c.g. is aft of its hinge (x_β > 0) is
    // driven by the wing's motion through the inertia coupling −S_β ẅ + (I_β + d S_β) θ̈
    // and here flutters well below the mass-balanced flap (x_β < 0). Measured on the
    // default wing, the flap over the outer half, r_β = 0.04: U_F 1.8803 at x_β = 0.0125
    // against 2.4125 at x_β = −0.01; the test asks for 10 % lower. The trend is this
    // case's, not a law: with ω_β/ω_θ = 1.5, or with a full-span flap in strip theory, it
    // reverses (docs/validation.md, mass balance).
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    (cfg.flap.frequency_ratio, cfg.flap.gyration) = (1.0, 0.04);
    cfg.flap.unbalance = 0.0125;
    let under = run(&cfg);
    cfg.flap.unbalance = -0.01;
    let balanced = run(&cfg);
    let (u, b) = (under.sweep.flutter.unwrap(), balanced.sweep.flutter.unwrap());
    assert!(u.speed < 0.9 * b.speed, "{} {}", u.speed, b.speed);
    // The flap's mode is the one near ω_β whose energy is mostly in β.
    let f = under.flap.unwrap();
    assert!(f.share > 0.5, "{f:?}");
    assert!(under.frequencies.len() >= 8, "a free flap keeps at least 8 modes");
}

fn solve(a: &faer::Mat<f64>, b: &faer::Mat<f64>) -> faer::Mat<f64> {
    use faer::linalg::solvers::Solve;
    a.partial_piv_lu().solve(b)
}

#[test]
fn the_flap_command_turns_the_flap_alone_at_rest() {
    // In vacuo a commanded β_c offsets the hinge spring, K x = K_β e_β β_c, and since K
    // couples β to nothing else (the flap's coupling is inertial) x = e_β: the flap turns
    // by β_c and the beam stays. With every mode kept (4 elements, 13 degrees of
    // freedom) the modal sum Σ K_β φ_β,i²/ω_i² is that 1 to round-off; the exported
    // system's static gain from flap_command to flap_angle at U = 1e-4 equals it to the
    // air's O(ρU²K_a/K_s) ≈ 1e-7, and the hinge moment K_β(β_c − β) is then nil; so too
    // through a lagged actuator, whose static gain a(0) is 1.
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    (cfg.beam_elements, cfg.struct_modes) = (4, 13);
    let case = Case::of(&cfg).unwrap();
    let modes = case.beam().modes(13).unwrap();
    let kb = modes.beam.hinge_stiffness();
    let sum: f64 = (0..13).map(|i| kb * modes.flap_rotation(i).powi(2) / modes.frequencies[i].powi(2)).sum();
    assert!((sum - 1.0).abs() < 1e-10, "{sum}");
    for actuator in actuators() {
        cfg.actuator = actuator;
        static_gain_is_one(&Case::of(&cfg).unwrap(), kb);
    }
}

/// The ideal actuator, a first-order lag and a second-order one, bandwidth 3 ω_θ.
fn actuators() -> [Actuator; 3] {
    [
        Actuator::default(),
        Actuator { model: ActuatorModel::FirstOrder, bandwidth: 3.0, damping: 0.7 },
        Actuator { model: ActuatorModel::SecondOrder, bandwidth: 3.0, damping: 0.5 },
    ]
}

fn static_gain_is_one(case: &Case, kb: f64) {
    let ss = bemrom::analysis::state_space(case, Some(1e-4), &mut |_| {}).unwrap();
    let lagged = case.config().actuator.states();
    assert_eq!(ss.states.len(), 2 * 13 + ss.states.iter().filter(|s| s.starts_with("c_")).count() + lagged);
    let m = |rows: &Vec<Vec<f64>>| faer::Mat::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j]);
    let (a, b, c, d) = (m(&ss.a), m(&ss.b), m(&ss.c), m(&ss.d));
    let input = ss.inputs.iter().position(|n| n == "flap_command").unwrap();
    let angle = ss.outputs.iter().position(|n| n == "flap_angle").unwrap();
    let hinge = ss.outputs.iter().position(|n| n == "hinge_moment").unwrap();
    let x = solve(&a, &b.subcols(input, 1).to_owned()); // x_dc = −A⁻¹ B
    let gain = |row: usize| -(0..a.nrows()).map(|k| c[(row, k)] * x[(k, 0)]).sum::<f64>() + d[(row, input)];
    assert!((gain(angle) - 1.0).abs() < 1e-6, "{}", gain(angle));
    assert!(gain(hinge).abs() < 1e-6 * kb, "{}", gain(hinge));
}

#[test]
fn the_closed_loop_is_the_exported_plant_with_its_gains() {
    // β_c = K y through the flap command's column b: the sweep's closed-loop state
    // matrix equals A + b K C of the exported open-loop plant (D is zero on the sensor
    // outputs), at three speeds, to round-off of the two routes (the polynomial form
    // against the LU of P: 1e-12 of the largest entry).
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    cfg.feedback.tip_twist = 1.5;
    cfg.feedback.tip_deflection = -0.4;
    cfg.feedback.tip_twist_rate = 0.7;
    cfg.feedback.tip_deflection_rate = 0.2;
    for actuator in actuators() {
        cfg.actuator = actuator;
        closed_loop_is_a_plus_bkc(&cfg);
    }
}

fn closed_loop_is_a_plus_bkc(cfg: &Config) {
    let case = Case::of(cfg).unwrap();
    let model = bemrom::model::Model::build(&case, &mut |_| {}).unwrap();
    let closed = model.closed_loop().expect("a closed loop");
    for u in [0.5, 2.0, 3.5] {
        let ss = bemrom::analysis::state_space_of(&model, Some(u), &mut |_| {}).unwrap();
        let m = |rows: &Vec<Vec<f64>>| faer::Mat::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j]);
        let (a, b, c, d) = (m(&ss.a), m(&ss.b), m(&ss.c), m(&ss.d));
        let k = ss.feedback.as_ref().expect("the gains");
        let input = ss.inputs.iter().position(|n| n == "flap_command").unwrap();
        for (o, g) in k.iter().enumerate() {
            assert!(*g == 0.0 || d[(o, input)] == 0.0, "a gain on an output with feedthrough");
        }
        let n = a.nrows();
        let kc: Vec<f64> = (0..n).map(|j| k.iter().enumerate().map(|(o, g)| g * c[(o, j)]).sum()).collect();
        let cl = faer::Mat::from_fn(n, n, |i, j| a[(i, j)] + b[(i, input)] * kc[j]);
        let reference = closed.state_matrix(u);
        let scale =
            (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).map(|(i, j)| reference[(i, j)].abs()).fold(0.0, f64::max);
        let err = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .map(|(i, j)| (cl[(i, j)] - reference[(i, j)]).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-12 * scale, "U = {u}: {err} of {scale}");
    }
}

#[test]
fn a_thin_wing_s_flap_derivatives_match_an_independent_vortex_lattice() {
    // An independent vortex lattice (flat plate, the flap's boxes deflected, a box edge
    // on the hinge and on the flap's ends; converged in both directions and Richardson-
    // extrapolated, ±3e-4 on the lift, ±7e-4 on the hinge moments), c_f 0.2, for the
    // flap over the whole span and over its outer half. A 2 % section on 48 × 24 panels:
    // dC_L/dβ within 1.1 % (measured −0.9 … +0.4 %), dC_h/dβ within 3 % (measured −3.0 …
    // +0.9 %: the hinge moment, where the flap's pressure is singular, converges more
    // slowly in the mesh). Bounds 1.5 % and 4 %. (dC_L/dα of the 2 % section is 0.3–1.4 %
    // above the flat plate's, as a thick section's lift slope is.)
    let vlm = [
        (1.0, [0.0, 1.0], 1.5419, -0.6492),
        (1.0, [0.5, 1.0], 0.6364, -0.4269),
        (2.0, [0.0, 1.0], 2.1024, -0.7489),
        (2.0, [0.5, 1.0], 0.8914, -0.5720),
        (7.0, [0.0, 1.0], 2.8764, -0.8567),
        (7.0, [0.5, 1.0], 1.3052, -0.7598),
        (20.0, [0.0, 1.0], 3.2023, -0.8957),
        (20.0, [0.5, 1.0], 1.5260, -0.8481),
    ];
    for (ar, span, lift, hinge) in vlm {
        let mut cfg = flapped(ar, 0.2, span);
        cfg.thickness_ratio = 0.02;
        cfg.mesh = MeshSpec::Custom { chordwise: 48, spanwise: 24 };
        let d = steady(&cfg);
        assert!((d.lift / lift - 1.0).abs() < 0.015, "AR {ar} {span:?}: dC_L/dβ {} against {lift}", d.lift);
        assert!((d.hinge / hinge - 1.0).abs() < 0.04, "AR {ar} {span:?}: dC_h/dβ {} against {hinge}", d.hinge);
    }
}

#[test]
fn the_flap_s_reach_is_the_first_order_shift_a_gain_gives_each_root() {
    // A small tip-twist gain ε moves root j of the plant by ε (V⁻¹b)_j (c_θ v_j) to
    // first order (c_θ the tip twist's row of C), and the report's reach is
    // r_j = |(V⁻¹b)_j| ‖v_j‖/‖b‖: so |Δλ_j|/ε = r_j ‖b‖ |c_θ v_j|/‖v_j‖, checked with
    // ε = 1e-5 for the three lowest branches at the plant's crossing (second-order
    // terms: relative error ~ε·|dλ/dg|/gap ≈ 1e-4; bound 1e-3).
    let cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    let r = run(&cfg);
    let f = r.flap.as_ref().unwrap();
    let u = f.reach_speed.unwrap();
    let case = Case::of(&cfg).unwrap();
    let model = bemrom::model::Model::build(&case, &mut |_| {}).unwrap();
    let roots = model.branch_roots(u).unwrap();
    let mut pert = cfg.clone();
    pert.feedback.tip_twist = 1e-5;
    let pmodel = bemrom::model::Model::build(&Case::of(&pert).unwrap(), &mut |_| {}).unwrap();
    let closed = pmodel.closed_loop().unwrap().state_matrix(u);
    let ss = bemrom::analysis::state_space_of(&model, Some(u), &mut |_| {}).unwrap();
    let input = ss.inputs.iter().position(|n| n == "flap_command").unwrap();
    let twist = ss.outputs.iter().position(|n| n == "tip_twist").unwrap();
    let n = ss.a.len();
    let bnorm = (0..n).map(|i| ss.b[i][input].powi(2)).sum::<f64>().sqrt();
    let a = faer::Mat::from_fn(n, n, |i, j| ss.a[i][j]);
    let evd = a.eigen().unwrap();
    let closed_values = closed.eigenvalues().unwrap();
    for j in 0..3 {
        let lambda = roots[j];
        let k = (0..n).min_by(|&x, &y| (evd.S()[x] - lambda).norm().total_cmp(&(evd.S()[y] - lambda).norm())).unwrap();
        let v: Vec<faer::c64> = (0..n).map(|i| evd.U()[(i, k)]).collect();
        let vnorm = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        let cv: faer::c64 = (0..n).map(|i| v[i] * ss.c[twist][i]).sum();
        let predicted = f.reach[j] * bnorm * cv.norm() / vnorm;
        let moved = closed_values.iter().map(|z| (*z - evd.S()[k]).norm()).fold(f64::INFINITY, f64::min) / 1e-5;
        assert!((moved / predicted - 1.0).abs() < 1e-3, "branch {}: moved {moved}, predicted {predicted}", j + 1);
    }
}

#[test]
fn a_long_wing_with_a_full_span_flap_tends_to_strip_theory_open_and_closed_loop() {
    // An independent strip theory (the same beam with the flap's degree of freedom,
    // Theodorsen's loads with the flap on every strip, the command through the hinge
    // spring, U-g with g = 0; converged in the modes to 1e-5) for the default wing with
    // c_f 0.2 over the whole span, ω_β/ω_θ 1.5, x_β 0.0125, r_β 0.0346: U_F = 2.3575 open
    // loop, 2.4210 with β_c = +1·θ(L), 2.2982 with −1·θ(L). AR 100 within 1 % (measured
    // +0.08 %, +0.35 %, −0.07 %; the plain wing's own strip limit is within 0.5 %,
    // tests/flutter.rs), and the law moves U_F the way strip theory says.
    let mut cfg = flapped(100.0, 0.2, [0.0, 1.0]);
    cfg.speeds = bemrom::config::SpeedRange { min: 0.5, max: 5.0, count: 46 };
    let mut last = None;
    for (gain, strip) in [(-1.0, 2.2982), (0.0, 2.3575), (1.0, 2.4210)] {
        cfg.feedback.tip_twist = gain;
        let r = run(&cfg);
        let u = r.sweep.flutter.as_ref().unwrap().speed;
        assert!((u / strip - 1.0).abs() < 0.01, "g_θ {gain}: U_F {u} against strip theory's {strip}");
        if let Some(previous) = last {
            assert!(u > previous, "U_F rises with the twist gain: {u} after {previous}");
        }
        assert_eq!(r.open_loop.is_some(), gain != 0.0);
        last = Some(u);
    }
}

/// The tip-twist loop β_c = g θ(L) at speed `u`: the closed loop's structural roots,
/// and the ideal plant's A, the flap command's column b and the tip twist's row c.
fn twist_loop(cfg: &Config, u: f64) -> (Vec<faer::c64>, faer::Mat<f64>, Vec<f64>, Vec<f64>) {
    let model = bemrom::model::Model::build(&Case::of(cfg).unwrap(), &mut |_| {}).unwrap();
    let roots = model.branch_roots(u).unwrap();
    let mut ideal = cfg.clone();
    ideal.actuator = Actuator::default();
    let ss = bemrom::analysis::state_space(&Case::of(&ideal).unwrap(), Some(u), &mut |_| {}).unwrap();
    let input = ss.inputs.iter().position(|n| n == "flap_command").unwrap();
    let twist = ss.outputs.iter().position(|n| n == "tip_twist").unwrap();
    let n = ss.a.len();
    let a = faer::Mat::from_fn(n, n, |i, j| ss.a[i][j]);
    (roots, a, (0..n).map(|i| ss.b[i][input]).collect(), ss.c[twist].clone())
}

#[test]
fn a_lagged_actuator_s_closed_loop_roots_solve_the_loop_s_characteristic_equation() {
    // Closing β_c = g θ(L) through an actuator a(p) around the ideal plant (A, b, c)
    // puts the closed loop's roots where 1 − g a(λ) c (λI − A)⁻¹ b = 0. With a(p) in its
    // closed forms (ω_a/(p + ω_a); ω_a²/(p² + 2ζω_a p + ω_a²)) and the plant's transfer
    // by a complex solve, this checks the state augmentation (the actuator's rows and
    // the q̈ rows' β_a column) against the frequency-domain loop; the residual is
    // round-off of an n ≈ 36 eigen-decomposition and solve near a root (measured
    // 3e-13 of the loop's unit gain; bound 1e-9).
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    cfg.feedback.tip_twist = 2.0;
    let u = 2.5;
    for actuator in &actuators()[1..] {
        cfg.actuator = *actuator;
        let (roots, a, b, c) = twist_loop(&cfg, u);
        let n = a.nrows();
        let (w, z) = (actuator.bandwidth, actuator.damping);
        for (j, lambda) in roots.iter().enumerate().take(4) {
            let act = match actuator.model {
                ActuatorModel::FirstOrder => w / (*lambda + w),
                _ => faer::c64::new(w * w, 0.0) / (*lambda * *lambda + *lambda * (2.0 * z * w) + w * w),
            };
            let zero = faer::c64::new(0.0, 0.0);
            let m = faer::Mat::from_fn(n, n, |i, k| if i == k { *lambda } else { zero } - a[(i, k)]);
            let rhs = faer::Mat::from_fn(n, 1, |i, _| faer::c64::new(b[i], 0.0));
            use faer::linalg::solvers::Solve;
            let x = m.partial_piv_lu().solve(&rhs);
            let transfer: faer::c64 = (0..n).map(|i| x[(i, 0)] * c[i]).sum();
            let residual = (faer::c64::new(1.0, 0.0) - act * transfer * cfg.feedback.tip_twist).norm();
            assert!(
                residual < 1e-9,
                "{:?} branch {}: λ = {lambda}, |1 − g a c(λI − A)⁻¹b| = {residual}",
                actuator.model,
                j + 1
            );
        }
    }
}

#[test]
fn a_fast_actuator_tends_to_the_ideal_one() {
    // A first-order lag's phase at the flutter frequency is −ω_F/ω_a to first order, so
    // U_F approaches the ideal actuator's as 1/ω_a: the gap at ω_a = 1000 is a tenth of
    // that at 100 (measured 0.100 for the first order; bound 0.12, room for the
    // O(1/ω_a²) terms), and a second-order lag's phase −2ζω_F/ω_a gives the same order.
    // The first order's gaps are −0.0078 (ω_a 100) and −0.00078 (1000) with g_θ = 2.
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    cfg.feedback.tip_twist = 2.0;
    let ideal = run(&cfg).sweep.flutter.unwrap().speed;
    for model in [ActuatorModel::FirstOrder, ActuatorModel::SecondOrder] {
        let gap = |bandwidth: f64| {
            let mut c = cfg.clone();
            c.actuator = Actuator { model, bandwidth, damping: 0.7 };
            run(&c).sweep.flutter.unwrap().speed - ideal
        };
        let (slow, fast) = (gap(100.0), gap(1000.0));
        assert!(slow.abs() > 1e-5 * ideal, "{model:?}: the lag moves U_F: {slow}");
        assert!(fast.abs() < 0.12 * slow.abs(), "{model:?}: gaps {slow} (ω_a 100) and {fast} (1000)");
    }
}

#[test]
fn a_long_wing_s_actuator_lag_moves_u_f_as_strip_theory_says() {
    // The strip theory of the test above with the actuator in its flutter determinant,
    // a(iω)(K_fb + iω C_fb) at p = iω solved for (U, ω) from the ideal actuator's point,
    // continued in 1/ω_a (frequency domain: no states; computed outside the repository),
    // β_c = +1·θ(L): ideal 2.4210; first order ω_a 1 and 2: 2.3859,
    // 2.4050; second order ζ_a 0.5, ω_a 1 and 2: 2.3735, 2.4089. U_F within 1 % as above
    // (measured +0.23 … +0.41 %), and the lag's shift from the ideal actuator within
    // 20 % of strip theory's (measured 0.88 … 1.06 of it): the law's own effect, closed
    // against open loop, differs by 10 % between the two (0.0700 against 0.0635), and a
    // lead in place of a lag (a(−iω)) would reverse the shift's sign.
    let mut cfg = flapped(100.0, 0.2, [0.0, 1.0]);
    cfg.speeds = bemrom::config::SpeedRange { min: 0.5, max: 5.0, count: 46 };
    cfg.feedback.tip_twist = 1.0;
    let (ideal, strip_ideal) = (run(&cfg).sweep.flutter.unwrap().speed, 2.4210);
    for (model, bandwidth, damping, strip) in [
        (ActuatorModel::FirstOrder, 1.0, 0.7, 2.3859),
        (ActuatorModel::FirstOrder, 2.0, 0.7, 2.4050),
        (ActuatorModel::SecondOrder, 1.0, 0.5, 2.3735),
        (ActuatorModel::SecondOrder, 2.0, 0.5, 2.4089),
    ] {
        cfg.actuator = Actuator { model, bandwidth, damping };
        let u = run(&cfg).sweep.flutter.unwrap().speed;
        let case = format!("{model:?} ω_a {bandwidth}");
        assert!((u / strip - 1.0).abs() < 0.01, "{case}: U_F {u} against strip theory's {strip}");
        let (shift, strip_shift) = (u - ideal, strip - strip_ideal);
        assert!((shift / strip_shift - 1.0).abs() < 0.2, "{case}: shift {shift} against {strip_shift}");
    }
}

#[test]
fn a_rate_law_without_structural_damping_is_explained() {
    // C_fb = −K_β φ_β g_rᵀ is a rank-one non-symmetric damping: for either sign of the
    // twist-rate gain some in-vacuo modes gain energy (the strip theory of the test above
    // finds 11–13 of 24 branches unstable at U → 0 for g_θ̇ = ±1), so the sweep starts
    // unstable and the report says why; structural damping γ = 0.05 steadies the default
    // wing under g_θ̇ = 1 (U_F 3.2605).
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    for gain in [1.0, -1.0] {
        cfg.feedback.tip_twist_rate = gain;
        let report = bemrom::Report::new(run(&cfg), &Case::of(&cfg).unwrap(), Vec::new());
        assert!(report.flutter.is_none(), "g {gain}: unstable from the first speed");
        assert!(report.warnings.iter().any(|w| w.contains("feedback.tip_twist_rate")), "{:?}", report.warnings);
    }
    cfg.feedback.tip_twist_rate = 1.0;
    cfg.structural_damping = 0.05;
    let r = run(&cfg);
    assert!(r.sweep.flutter.is_some() && r.sweep.unstable_at_start.is_empty());
}
