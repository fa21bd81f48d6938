use bemrom::analysis::*;
use bemrom::config::*;
use bemrom::motion::*;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (ar, nc, ns, wl, rows) = (a[0], a[1] as usize, a[2] as usize, a[3], a[4] as usize);
    let lin = std::env::var("CONST").is_err();
    let cfg = Config {
        aspect_ratio: ar,
        mesh: MeshSpec::Custom { chordwise: nc, spanwise: ns },
        wake_length: wl,
        wake_rows: rows,
        aero_modes: 4,
        wake_model: if lin { WakeModel::Linear } else { WakeModel::Constant },
        ..Config::default()
    };
    let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    // steady reference with a very long wake
    let scfg = Config {
        wake_length: 20.0 * ar,
        wake_rows: 1,
        wake_first_row: 1.0,
        wake_model: WakeModel::Constant,
        ..cfg.clone()
    };
    let st = steady_wing(&scfg, 0.0, &mut |_| {}).unwrap();
    let a0 = st.slope.sections[0];
    let steps = (55.0 / m.delta) as usize;
    let r = step_response(&m, &pitch(&m.mesh, 1.0), steps);
    let wag = [(1.0, 0.6006), (2.0, 0.6693), (5.0, 0.7882), (10.0, 0.8750), (20.0, 0.9366), (50.0, 0.9768)];
    for (s, phi) in wag {
        let (ss, _, sec) = r.iter().min_by(|x, y| (x.0 - s).abs().total_cmp(&(y.0 - s).abs())).unwrap();
        println!("s {s} ({ss:.3}): ours {:.4} wagner {phi} ({:+.1}%)", sec[0] / a0, 100.0 * (sec[0] / a0 - phi) / phi);
    }
    println!("first steps: {:?}", r.iter().take(4).map(|x| x.2[0] / a0).collect::<Vec<_>>());
}
