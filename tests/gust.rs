//! Frequency responses to a gust and to the flap's command (docs/method.md §3.12).

use bemrom::aeroelastic::gust::{GustProfile, GustSpec};
use bemrom::aeroelastic::response::ResponseInput;
use bemrom::case::Case;
use bemrom::config::Config;
use bemrom::model::Model;
use faer::c64;

fn model(cfg: &Config) -> Model {
    Model::build(&Case::of(cfg).unwrap(), &mut |_| {}).unwrap()
}

fn output(m: &Model, name: &str) -> usize {
    m.response_model().outputs().iter().position(|o| o.name == name).unwrap()
}

#[test]
fn a_slow_gust_on_the_held_wing_is_the_steady_lift_slope() {
    // As k → 0 a gust w_g is an angle of attack w_g/U: its normal-wash −ẑ·n is a rigid
    // pitch's E, its direct pressure −V̂_s·ẑ the pitch's P_m (docs/method.md §3.12), so
    // C_L per unit w_g tends to dC_L/dα / U. The steady derivative comes from the other
    // route (the steady operator with the wake's tail to infinity, control::derivatives);
    // a wake of 80 chords leaves the truncated harmonic model 0.005 % below it at
    // k = 1e-4 (the far wake's steady lift loss; 0.3 % at 10 chords), bound 0.05 %.
    let mut cfg = Config { wake_length: 80.0, wake_rows: 160, ..Config::default() };
    cfg.flap.chord_fraction = 0.2; // the derivatives' route needs a flap; locked or free, the lift slope is the wing's
    let m = model(&cfg);
    let u = 1.7;
    let cl = m.response_model().at(ResponseInput::Gust, u, 1e-4, true)[output(&m, "lift_coefficient")];
    let aero = m.aero();
    let slope = bemrom::aeroelastic::control::derivatives(aero, m.modes().beam.flap.as_ref().unwrap(), 1.0 + cfg.a);
    let ratio = cl.re * u / slope.lift_alpha;
    assert!((ratio - 1.0).abs() < 5e-4, "C_L U/w_g = {} against dC_L/dα = {}: {ratio}", cl.re * u, slope.lift_alpha);
    assert!(cl.im.abs() < 1e-2 * cl.re, "in phase as k → 0: {cl}");
}

/// The relative gap between the exported ROM's transfer function C(iωI − A)⁻¹B + D from
/// the flap command and the full-order response, per output, at (U, k).
fn rom_gaps(m: &Model, u: f64, ks: &[f64], names: &[&str]) -> Vec<f64> {
    use faer::linalg::solvers::Solve;
    let ss = bemrom::analysis::state_space_of(m, Some(u), &mut |_| {}).unwrap();
    let n = ss.a.len();
    let input = ss.inputs.iter().position(|x| x == "flap_command").unwrap();
    let mut gaps = Vec::new();
    for &k in ks {
        let w = k * u;
        let zero = c64::new(0.0, 0.0);
        let a = faer::Mat::from_fn(n, n, |i, j| if i == j { c64::new(0.0, w) } else { zero } - ss.a[i][j]);
        let x = a.partial_piv_lu().solve(&faer::Mat::from_fn(n, 1, |i, _| c64::new(ss.b[i][input], 0.0)));
        let full = m.response_model().at(ResponseInput::FlapCommand, u, k, false);
        for name in names {
            let o = ss.outputs.iter().position(|x| x == name).unwrap();
            let rom: c64 = (0..n).map(|i| x[(i, 0)] * ss.c[o][i]).sum::<c64>() + ss.d[o][input];
            let f = full[output(m, name)];
            gaps.push((rom - f).norm() / f.norm());
        }
    }
    gaps
}

#[test]
fn the_rom_s_flap_response_tends_to_the_full_order_one_as_its_modes_grow() {
    // The export is the ROM; the response is the full-order model's (the ROM's limit as
    // n_a grows). With a flap the ROM converges slowly (docs/validation.md): from 20 to 52
    // kept modes its gap to the full-order response about halves at k = 0.05 and 0.3
    // (measured ratios 0.45–0.57; bound 0.7; at k = 1 the flap angle's 2 % gap does not
    // fall), and at k = 0.05 it is below 1 % with 52 (measured 0.35–0.93 %; bound 1.5 %). The outputs cover the modes (tip), β and the hinge
    // moment's K_β(β_c − β) with its feedthrough.
    let names = ["tip_deflection", "tip_twist", "flap_angle", "hinge_moment"];
    let ks = [0.05, 0.3];
    let mut cfg = Config::default();
    cfg.flap.chord_fraction = 0.2;
    let coarse = rom_gaps(&model(&cfg), 1.5, &ks, &names);
    cfg.aero_modes = 60;
    let fine = rom_gaps(&model(&cfg), 1.5, &ks, &names);
    for (i, (c, f)) in coarse.iter().zip(&fine).enumerate() {
        let (k, name) = (ks[i / names.len()], names[i % names.len()]);
        assert!(f < &(0.7 * c), "k {k} {name}: gap {f:.3e} with more modes against {c:.3e}");
        if k == 0.05 {
            assert!(*f < 0.015, "k {k} {name}: gap {f:.3e}");
        }
    }
}

#[test]
fn a_long_1_cos_gust_loads_the_wing_as_its_static_response_says() {
    // Over H = 5000 b the gust changes far more slowly than any root: each output's peak
    // is W times the static response H(0) (the FFT's scaling and the record's grid, end
    // to end). The quasi-static error is of order (U/(H ω_1))² ≈ 1e-6; bound 1e-3 for the
    // sampled peak (the grid puts a sample within 0.1 % of the crest's time).
    let m = model(&Config::default());
    let spec = GustSpec {
        profile: GustProfile::OneMinusCosine,
        length: 5000.0,
        amplitude: 1.0,
        held: false,
        design: None,
        length_m: None,
        amplitude_eas: None,
    };
    let u = 2.0;
    let r = bemrom::analysis::gust(&m, &spec, Some(u), &mut |_| {}).unwrap();
    let static_response = m.response_model().at(ResponseInput::Gust, u, 0.0, false);
    for name in ["lift_coefficient", "root_bending_moment", "root_torque", "tip_deflection"] {
        let o = output(&m, name);
        let peak = r.peaks[o].max;
        let want = static_response[o].re;
        assert!((peak / want - 1.0).abs() < 1e-3, "{name}: peak {peak} against W·H(0) = {want}");
    }
}

#[test]
fn a_step_gust_s_lift_on_a_long_held_wing_follows_kussner_s_function() {
    // The held wing of AR 100 (4 % section, 64 chordwise panels, a 20-chord wake of 16
    // rows a chord so that the wake resolves the edge) in a step gust rising over
    // H = 0.5 b: C_L(s)/C_L(∞) against Küssner's ψ(s) = 0.5508, 0.6945, 0.8226 at
    // s = Ut/b = 2, 4, 8 (the 2-D flat plate, the gust's front at the leading edge).
    // Measured +0.3 %, +1.2 %, +2.2 %: the 3-D wing settles to its own, lower steady
    // lift, so normalised by it the late ψ is high by about the finite span's steady
    // deficit (2 %); the rise's half-length (0.25 b) delays the early values. Bound 3 %.
    let cfg = Config {
        aspect_ratio: 100.0,
        thickness_ratio: 0.04,
        wake_length: 20.0,
        wake_rows: 320,
        mesh: bemrom::config::MeshSpec::Custom { chordwise: 64, spanwise: 10 },
        ..Config::default()
    };
    let m = model(&cfg);
    let u = 1.0;
    let spec = GustSpec {
        profile: GustProfile::Step,
        length: 0.5,
        amplitude: 1.0,
        held: true,
        design: None,
        length_m: None,
        amplitude_eas: None,
    };
    let r = bemrom::analysis::gust(&m, &spec, Some(u), &mut |_| {}).unwrap();
    let cl = &r.outputs[output(&m, "lift_coefficient")].values;
    let settled = m.response_model().at(ResponseInput::Gust, u, 0.0, true)[0].re;
    let psi = |s: f64| {
        let i = r.time.iter().position(|&t| t * u >= s).unwrap();
        let f = (s - r.time[i - 1] * u) / ((r.time[i] - r.time[i - 1]) * u);
        (cl[i - 1] + f * (cl[i] - cl[i - 1])) / settled
    };
    for (s, kussner) in [(2.0, 0.5508), (4.0, 0.6945), (8.0, 0.8226)] {
        let got = psi(s);
        assert!((got / kussner - 1.0).abs() < 0.03, "ψ({s}) = {got} against Küssner's {kussner}");
    }
    // The record ends settled: the last reported values are the steady lift's.
    let last = cl[cl.len() * 9 / 10] / settled;
    assert!((last - 1.0).abs() < 2e-3, "settled to {last}");
}

#[test]
fn turbulence_of_a_long_scale_loads_the_wing_quasi_statically() {
    // With L = 10⁵ b nearly all of σ_w² lies at LΩ < 10³, Ω < 0.01, far below the wing's
    // lowest k (ω_1/U ≈ 0.2): every output's RMS is σ_w |H(0)|. The energy above Ω = 0.01
    // is ~0.5 % of σ_w² and is nearly as static; measured within 0.05 %, bound 0.5 %.
    let m = model(&Config::default());
    let spec = bemrom::aeroelastic::turbulence::TurbulenceSpec {
        spectrum: bemrom::aeroelastic::turbulence::Spectrum::VonKarman,
        intensity: 1.3,
        scale: 1e5,
    };
    let u = 2.0;
    let r = bemrom::analysis::turbulence(&m, &spec, Some(u), false, &mut |_| {}).unwrap();
    assert!(r.covered > 0.999, "the grid holds {} of σ_w²", r.covered);
    let h0 = m.response_model().at(ResponseInput::Gust, u, 0.0, false);
    for name in ["lift_coefficient", "root_bending_moment", "tip_deflection"] {
        let o = output(&m, name);
        let ratio = r.outputs[o].rms / (spec.intensity * h0[o].norm());
        assert!((ratio - 1.0).abs() < 5e-3, "{name}: RMS / (σ_w |H(0)|) = {ratio}");
    }
    // Above the flutter speed there is no stationary response.
    let e = bemrom::analysis::turbulence(&m, &spec, Some(3.5), false, &mut |_| {}).unwrap_err();
    assert_eq!(e[0].parameter(), Some("speed"));
}

#[test]
fn an_ar_2_wing_s_gust_lift_matches_an_independent_doublet_lattice() {
    // An independent doublet lattice (flat plate, the same convected normal-wash
    // e^{−ik(x − x₀)} from the leading edge, panelaero's quartic kernel corrected to
    // Sears in 2-D, converged in boxes and strips: ±0.05 %) for the held AR 2 wing:
    // C_L per unit w_g/U = 3.6121 (k = 0), 3.4503 − 0.5253i (0.1), 3.1624 − 0.8536i
    // (0.2), 2.4015 − 1.1767i (0.5). bemrom's 2 % section on 64 × 24 panels with a
    // 20-chord wake of 16 rows a chord: |C_L| +1.4 % (the section's thickness: 2-D
    // theory gives +0.77 t/c ≈ +1.5 %), +1.6 %, +1.9 %, +3.3 %, phase within 1°. Bound
    // 4 % and 1.5°. (At k = 1 the gap is +6 %: docs/validation.md.)
    let cfg = Config {
        aspect_ratio: 2.0,
        thickness_ratio: 0.02,
        wake_length: 20.0,
        wake_rows: 320,
        mesh: bemrom::config::MeshSpec::Custom { chordwise: 64, spanwise: 24 },
        ..Config::default()
    };
    let m = model(&cfg);
    let u = 1.0;
    for (k, re, im) in [(0.0, 3.6121, 0.0), (0.1, 3.4503, -0.5253), (0.2, 3.1624, -0.8536), (0.5, 2.4015, -1.1767)] {
        let got = m.response_model().at(ResponseInput::Gust, u, k, true)[output(&m, "lift_coefficient")] * u;
        let want = c64::new(re, im);
        let ratio = got / want;
        let phase = ratio.im.atan2(ratio.re).to_degrees();
        assert!((ratio.norm() - 1.0).abs() < 0.04, "k {k}: C_L {got} against {want}");
        assert!(phase.abs() < 1.5, "k {k}: phase {phase}°");
    }
}

#[test]
fn the_tuned_sweep_s_peaks_are_those_of_each_gust_alone() {
    // The sweep shares one frequency grid (the longest record, the finest step) where a
    // single gust has its own: the same convolution sampled differently, so a peak may
    // move by the sampling of its maximum, (πΔt/T)²/2 of a sinusoid's of period T —
    // under 0.3 % at 40 samples over the gust, bound 0.5 %.
    use bemrom::aeroelastic::gust::TunedSpec;
    let m = model(&Config::default());
    let spec = TunedSpec { length_min: Some(5.0), length_max: Some(60.0), count: 4, ..TunedSpec::default() };
    let tuned = bemrom::analysis::tuned_gust(&m, &spec, Some(2.0), &mut |_| {}).unwrap();
    let evenly = [5.0, 5.0 + 55.0 / 3.0, 5.0 + 110.0 / 3.0, 60.0];
    assert!(tuned.lengths.iter().zip(evenly).all(|(a, b)| (a - b).abs() < 1e-12), "{:?}", tuned.lengths);
    for (i, &h) in tuned.lengths.iter().enumerate() {
        let one = GustSpec { length: h, ..GustSpec::default() };
        let alone = bemrom::analysis::gust(&m, &one, Some(2.0), &mut |_| {}).unwrap();
        for (c, p) in tuned.outputs.iter().zip(&alone.peaks) {
            let scale = p.max.abs().max(p.min.abs());
            assert!((c.max[i] - p.max).abs() < 5e-3 * scale, "{} at H = {h}: {} vs {}", c.name, c.max[i], p.max);
            assert!((c.min[i] - p.min).abs() < 5e-3 * scale, "{} at H = {h}: {} vs {}", c.name, c.min[i], p.min);
        }
    }
    // The critical length is the sweep's largest |peak|.
    let shear = &tuned.outputs[2];
    let worst = (0..4).max_by(|&i, &j| {
        shear.max[i].abs().max(shear.min[i].abs()).total_cmp(&shear.max[j].abs().max(shear.min[j].abs()))
    });
    assert_eq!(shear.critical_length, tuned.lengths[worst.unwrap()]);
}

/// The default wing as a structure in SI units at `km` of the standard atmosphere.
fn si_model(km: f64) -> Model {
    use bemrom::structure::air::{structure_in_air, Air};
    let text = r#"{"ei": 84, "gj": 41, "mass": 5, "inertia": 0.028, "elastic_axis": 0.4, "centre_of_gravity": 0.45, "chord": 0.3, "semispan": 0.6, "density": 1.225}"#;
    let (structure, atmosphere) = structure_in_air(text, Air::from_fields(Some(km), None).unwrap()).unwrap();
    let sources = bemrom::Sources {
        config: Config::default(),
        fields: Vec::new(),
        pairs: Vec::new(),
        speeds: None,
        structure: Some(bemrom::case::SiStructure { structure, atmosphere, dive_speed_eas: None }),
        purpose: bemrom::Purpose::Flutter,
    };
    Model::build(&Case::from_sources(&sources).unwrap(), &mut |_| {}).unwrap()
}

#[test]
fn a_cs_25_design_gust_has_the_rule_s_velocity_at_every_length() {
    // CS-25.341(a): U_ds = U_ref F_g (H/107 m)^{1/6} EAS; at 3 km U_ref = 17.07 − 3.66·3000/4572
    // m/s, as TAS U_ds/√σ. Exact arithmetic through the SI reference: bound 1e-12.
    use bemrom::aeroelastic::design_gust::DesignGust;
    use bemrom::aeroelastic::gust::TunedSpec;
    let m = si_model(3.0);
    let r = *m.case().si().unwrap();
    let design = DesignGust { flight_profile_factor: 0.9, ..DesignGust::default() };
    let spec =
        TunedSpec { gust: GustSpec { design: Some(design), ..GustSpec::default() }, count: 5, ..TunedSpec::default() };
    let tuned = bemrom::analysis::tuned_gust(&m, &spec, Some(3.0), &mut |_| {}).unwrap();
    let sigma = r.density / bemrom::structure::atmosphere::RHO0;
    let u_ref = 17.07 - (17.07 - 13.41) * r.atmosphere.as_ref().unwrap().altitude / 4572.0;
    for (h, w) in tuned.lengths.iter().zip(&tuned.amplitudes) {
        let metres = h * r.semichord;
        let expected = u_ref * 0.9 * (metres / 107.0).powf(1.0 / 6.0) / sigma.sqrt() / r.speed_scale();
        assert!((w / expected - 1.0).abs() < 1e-12, "H = {metres} m: W = {w} against {expected}");
    }
    assert!(
        (tuned.lengths[0] * r.semichord - 9.0).abs() < 1e-9 && (tuned.lengths[4] * r.semichord - 107.0).abs() < 1e-9
    );
    // Without an altitude the rule has no velocity: an error of `design`.
    let plain = model(&Config::default());
    let e = bemrom::analysis::tuned_gust(&plain, &spec, Some(3.0), &mut |_| {}).unwrap_err();
    assert!(e[0].to_string().contains("`design`"), "{}", e[0]);
}

#[test]
fn a_cs_23_design_gust_is_pratt_s_alleviated_velocity_over_25_chords() {
    // CS-23.341: H = 12.5 c̄ and K_g U_de, K_g = 0.88 μ_g/(5.3 + μ_g), μ_g = 2(W/S)/(ρ c̄ a g),
    // a = dC_L/dα. The lift slope is computed here by the other route, the held wing's
    // steady derivative (control::derivatives, the wake's tail to infinity), 0.3 % from
    // the harmonic model's k → 0 lift at 10 chords of wake (the far wake's loss, §3.12):
    // K_g moves by 5.3/(5.3 + μ_g) of that, bound 0.3 %.
    use bemrom::aeroelastic::design_gust::{pratt_factor, DesignGust, Rule};
    let m = si_model(1.0);
    let r = *m.case().si().unwrap();
    let design = DesignGust { rule: Rule::Cs23, wing_loading: 600.0, ..DesignGust::default() };
    let spec = GustSpec { design: Some(design), ..GustSpec::default() };
    let g = bemrom::analysis::gust(&m, &spec, Some(3.0), &mut |_| {}).unwrap();
    let chord = 2.0 * r.semichord; // the untapered wing's c̄
    assert!((g.gust.length * r.semichord - 12.5 * chord).abs() < 1e-9, "H = {} b", g.gust.length);
    let mut cfg = Config::default();
    cfg.flap.chord_fraction = 0.2;
    let f = model(&cfg);
    let slope = bemrom::aeroelastic::control::derivatives(f.aero(), f.modes().beam.flap.as_ref().unwrap(), 1.0 + cfg.a)
        .lift_alpha;
    let mu = 2.0 * 600.0 / (r.density * chord * slope * 9.80665);
    let sigma = r.density / bemrom::structure::atmosphere::RHO0;
    let expected = pratt_factor(mu) * 15.24 / sigma.sqrt() / r.speed_scale();
    assert!((g.gust.amplitude / expected - 1.0).abs() < 3e-3, "W = {} against {expected} (μ_g {mu})", g.gust.amplitude);
}

/// The exported system's response to a harmonic gust, C(iωI − A)⁻¹(b_w + iω b_ẇ), on
/// the outputs `names`, at each k.
fn lti_gust(ss: &bemrom::aeroelastic::export::StateSpace, ks: &[f64], names: &[&str]) -> Vec<Vec<c64>> {
    use faer::linalg::solvers::Solve;
    let n = ss.a.len();
    let u = ss.speed;
    let wv = ss.inputs.iter().position(|x| x == "gust_velocity").unwrap();
    let wa = ss.inputs.iter().position(|x| x == "gust_acceleration").unwrap();
    ks.iter()
        .map(|&k| {
            let w = k * u;
            let zero = c64::new(0.0, 0.0);
            let a = faer::Mat::from_fn(n, n, |i, j| if i == j { c64::new(0.0, w) } else { zero } - ss.a[i][j]);
            let b = faer::Mat::from_fn(n, 1, |i, _| c64::new(ss.b[i][wv], w * ss.b[i][wa]));
            let x = a.partial_piv_lu().solve(&b);
            names
                .iter()
                .map(|name| {
                    let o = ss.outputs.iter().position(|x| x == name).unwrap();
                    (0..n).map(|i| x[(i, 0)] * ss.c[o][i]).sum::<c64>()
                })
                .collect()
        })
        .collect()
}

#[test]
fn the_exported_gust_input_s_delay_chain_errs_within_its_bound() {
    // The same ROM with taps 4× closer (its delay error 16× smaller) is the reference;
    // the default chain's gap to it is within its bound e(k) = (kΔx)²(1/8 + kX/12)
    // (gust_input's module docs) over k ≤ 1, with a factor 2 for an output that sums
    // panels of opposite sign.
    let m = model(&Config::default());
    let u = 2.0;
    let ks = [0.05, 0.1, 0.3, 0.5, 1.0];
    let names = ["tip_deflection", "tip_twist"];
    let ss = bemrom::analysis::gust_state_space(&m, Some(u), &mut |_| {}).unwrap();
    let gust = m.gust_input();
    let fine_rows = bemrom::aeroelastic::gust_input::GustInput::new(m.aero(), m.coupling(), Some(gust.spacing / 4.0));
    let plant = m.plant();
    let fine = bemrom::analysis::state_space_of(&m, Some(u), &mut |_| {})
        .unwrap()
        .with_gust(&fine_rows, plant.rho, plant.nq(), plant.na())
        .unwrap();
    let (a, b) = (lti_gust(&ss, &ks, &names), lti_gust(&fine, &ks, &names));
    for (i, &k) in ks.iter().enumerate() {
        for (o, name) in names.iter().enumerate() {
            let gap = (a[i][o] - b[i][o]).norm() / b[i][o].norm();
            let bound = 2.0 * (gust.bound(k) + fine_rows.bound(k));
            assert!(gap <= bound, "{name} at k = {k}: {gap} > {bound}");
        }
    }
}

#[test]
fn the_exported_gust_response_tends_to_the_full_order_one_as_its_modes_grow() {
    // The exported system's error beside its delay chain's is the ROM's: with 20
    // aerodynamic modes the tip's response to a gust is 1e-4 off at k = 0.001 (the static
    // correction makes the ROM's static answer the steady one), 8–13 % at k = 0.3 and
    // 18–54 % at k = 1 (the ROM's poles do not reach the gust's fast phase); with 80
    // modes 1.2e-5, 1.8–3.0 % and 1.9–4.9 % (measured). Asserted: under 5e-4 statically,
    // and each gap at k ≥ 0.3 at least halved from 20 to 80 modes.
    let u = 2.0;
    let ks = [0.001, 0.3, 1.0];
    let names = ["tip_deflection", "tip_twist"];
    let gaps = |modes: usize| -> Vec<f64> {
        let m = model(&Config { aero_modes: modes, ..Config::default() });
        let ss = bemrom::analysis::gust_state_space(&m, Some(u), &mut |_| {}).unwrap();
        let a = lti_gust(&ss, &ks, &names);
        let r = m.response_model();
        let mut out = Vec::new();
        for (i, &k) in ks.iter().enumerate() {
            let full = r.at(ResponseInput::Gust, u, k, false);
            for (o, name) in names.iter().enumerate() {
                let f = full[output(&m, name)];
                out.push((a[i][o] - f).norm() / f.norm());
            }
        }
        out
    };
    let (coarse, fine) = (gaps(20), gaps(80));
    assert!(coarse[0] < 5e-4 && coarse[1] < 5e-4, "static: {coarse:?}");
    for i in 2..coarse.len() {
        assert!(fine[i] < 0.5 * coarse[i], "gap {i}: {} with 80 modes, {} with 20", fine[i], coarse[i]);
    }
}

#[test]
fn a_long_held_wing_s_gust_lift_follows_sears_function() {
    // The 2-D limit: the held wing of AR 100 (classical aspect ratio 200; 4 % section, 10
    // strips, a 20-chord wake of 320 rows, kδ ≤ 0.125) in a harmonic gust, its lift
    // normalised by its own steady lift, against Sears's |S(k)| = 0.83735, 0.52648,
    // 0.38957 at k = 0.1, 0.5, 1. The gust lift converges at first order in the chordwise
    // panels at k > 0 (as a doublet lattice's does), slowly: 32, 64, 128 panels give
    // 0.43614, 0.40997, 0.39590 at k = 1. Asserted: the successive changes fall by
    // 1.6–2.4 (first order), and the Richardson limit 2R₁₂₈ − R₆₄ (0.8547, 0.5274, 0.3818)
    // within 2.5 % of |S|: an independent doublet lattice of the same flat AR 100 wing
    // lies 1.2–1.7 % above |S| (the finite span), and its phase (−16.77°, −33.31°,
    // −38.34° from the leading edge) within 1.5° of the limit's.
    let ratios = |nc: usize| -> Vec<(f64, f64)> {
        let cfg = Config {
            aspect_ratio: 100.0,
            thickness_ratio: 0.04,
            wake_length: 20.0,
            wake_rows: 320,
            mesh: bemrom::config::MeshSpec::Custom { chordwise: nc, spanwise: 10 },
            ..Config::default()
        };
        let m = model(&cfg);
        let r = m.response_model();
        let cl0 = r.at(ResponseInput::Gust, 1.0, 0.0, true)[0].re;
        [0.1, 0.5, 1.0]
            .iter()
            .map(|&k| {
                let c = r.at(ResponseInput::Gust, 1.0, k, true)[0];
                (c.norm() / cl0, c.arg().to_degrees())
            })
            .collect()
    };
    let (r32, r64, r128) = (ratios(32), ratios(64), ratios(128));
    let reference = [(0.83735, -16.77), (0.52648, -33.31), (0.38957, -38.34)];
    for (i, (sears, phase)) in reference.into_iter().enumerate() {
        let order = (r32[i].0 - r64[i].0) / (r64[i].0 - r128[i].0);
        assert!((1.6..=2.4).contains(&order), "k #{i}: successive changes fall by {order}");
        let limit = 2.0 * r128[i].0 - r64[i].0;
        assert!((limit / sears - 1.0).abs() < 0.025, "k #{i}: {limit} against Sears {sears}");
        let limit_phase = 2.0 * r128[i].1 - r64[i].1;
        assert!((limit_phase - phase).abs() < 1.5, "k #{i}: phase {limit_phase} against {phase}");
    }
}

#[test]
fn a_rigid_wing_free_in_plunge_alleviates_a_gust_as_pratt_s_factor_says() {
    // The rigid wing free in plunge (the one degree of freedom a unit plunge of every
    // panel, modal mass M, no spring) in CS-23's 1-cos gust of 25 chords (H = 12.5 c̄):
    // M z̈ is the whole lift, so the peak load over the quasi-static sharp-edged one is
    // max C_L(t) / (a W/U), a the wing's own lift slope, and μ_g = 2M/(ρ S c̄ a). The held
    // AR 100 wing of the Sears check (4 %, 64 × 10, a 20-chord wake of 320 rows) against:
    // - the exact 2-D ratio of the same problem (Sears's and Theodorsen's functions, by FFT
    //   outside the repository): 0.56663, 0.74403, 0.83468 at μ_g = 10, 30, 100;
    // - Pratt's K_g = 0.88 μ_g/(5.3 + μ_g): 0.57516, 0.74788, 0.83571 (its fit of the
    //   exact ratio, 1.5 % high at μ_g = 10).
    // Measured 0.57607, 0.76077, 0.85593: 1.7, 2.2 and 2.5 % above the exact 2-D ratio.
    // The long wing's lift over its own steady lift rises faster than the 2-D wing's (the
    // Küssner check: +2.2 % at s = 8; the lattice's Sears ratio, +1.7 % at k = 1), and a
    // heavier wing's load is more of the held wing's late lift: bound 3 % of both.
    use bemrom::aero::motion::Motion;
    use bemrom::aeroelastic::coupling::Coupling;
    use bemrom::aeroelastic::response::ResponseModel;
    use bemrom::aeroelastic::state_space::{AeroelasticModel, PanelLoads, SteadyLoads};
    use bemrom::geometry::Vec3;
    let cfg = Config {
        aspect_ratio: 100.0,
        thickness_ratio: 0.04,
        wake_length: 20.0,
        wake_rows: 320,
        mesh: bemrom::config::MeshSpec::Custom { chordwise: 64, spanwise: 10 },
        ..Config::default()
    };
    let m = model(&cfg);
    let aero = m.aero();
    let nb = aero.mesh.body_panels();
    let plunge = Motion { displacement: vec![Vec3::z(); nb], rotation: vec![Vec3::zeros(); nb] };
    let coupling = Coupling::of_motions(&aero.mesh, vec![plunge]);
    let loads = PanelLoads::new(aero, &coupling);
    let steady = SteadyLoads::new(aero);
    let u = 1.0;
    let held = m.response_model();
    let lift_slope = held.at(ResponseInput::Gust, u, 0.0, true)[0].re * u;
    let (area, chord) = (aero.mesh.reference_area, held.mean_chord());
    let h = 12.5 * chord;
    // A periodic record of T = 3277 (the plunge's decay time μ_g c̄/U is at most 200) on
    // which C_L(t) = (1/T) Σ H(ω_j) W(ω_j) e^{iω_j t}, W the 1-cos gust's own transform,
    // (i/2)(1 − e^{−iωT₀}) Ω²/(ω(ω² − Ω²)) with T₀ = 2H/U and Ω = πU/H.
    let (count, period) = (8192usize, 3276.8);
    let omega = |j: usize| 2.0 * std::f64::consts::PI * j as f64 / period;
    let (t0, big) = (2.0 * h / u, std::f64::consts::PI * u / h);
    let gust = |w: f64| -> c64 {
        let edge = c64::new(1.0, 0.0) - c64::new(0.0, -w * t0).exp();
        edge * c64::new(0.0, 0.5) * (big * big / (w * (w * w - big * big)))
    };
    for (mu, exact, pratt) in [(10.0, 0.56663, 0.57516), (30.0, 0.74403, 0.74788), (100.0, 0.83468, 0.83571)] {
        let mass = 0.5 * mu * area * chord * lift_slope;
        let modes = bemrom::structure::beam::StructuralModes {
            beam: m.modes().beam.clone(),
            frequencies: vec![0.0],
            modal_mass: vec![mass],
            shapes: faer::Mat::zeros(m.modes().shapes.nrows(), 1),
        };
        let system = AeroelasticModel::with_parts(aero, &steady, &modes, &coupling, &loads, &[0.0], 1.0);
        let r = ResponseModel::new(aero, &steady.kutta_wake, &coupling, &loads, &system, &modes, 1.0 + cfg.a);
        // A free plunge carries no lift at ω = 0 (∫M z̈ dt = 0): no mean term.
        let terms: Vec<(f64, c64)> = (1..count)
            .map(|j| (omega(j), r.at(ResponseInput::Gust, u, omega(j) / u, false)[0] * gust(omega(j))))
            .collect();
        // The peak lies within the gust or just after it: t ≤ 2T₀ at steps of 0.1.
        let peak = (0..(20.0 * t0) as usize)
            .map(|i| {
                let t = 0.1 * i as f64;
                terms.iter().map(|(w, v)| 2.0 * (v * c64::new(0.0, w * t).exp()).re).sum::<f64>() / period
            })
            .fold(f64::NEG_INFINITY, f64::max);
        let ratio = peak / (lift_slope / u);
        assert!((ratio / exact - 1.0).abs() < 0.03, "μ_g {mu}: {ratio} against the exact 2-D {exact}");
        assert!((ratio / pratt - 1.0).abs() < 0.03, "μ_g {mu}: {ratio} against Pratt's {pratt}");
    }
}
