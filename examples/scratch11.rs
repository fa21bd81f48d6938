use bemrom::analysis::*;
use bemrom::config::*;
use bemrom::motion::*;
fn main() {
    let run = |model: WakeModel, wl: f64, rows: usize, nc: usize| {
        let cfg = Config {
            wake_model: model,
            wake_length: wl,
            wake_rows: rows,
            mesh: MeshSpec::Custom { chordwise: nc, spanwise: 10 },
            aero_modes: 4,
            ..Config::default()
        };
        let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
        [0.1, 0.3, 0.6].map(|k| {
            (
                m.harmonic_response(&pitch(&m.mesh, 0.8), 0.8, k, AeroSolver::FullOrder).cl,
                m.harmonic_response(&plunge(&m.mesh), 0.8, k, AeroSolver::FullOrder).cl,
            )
        })
    };
    for nc in [16usize, 32] {
        let r = run(WakeModel::Linear, 20.0, 320, nc);
        for (name, model, wl, rows) in [
            ("constant 10c/40", WakeModel::Constant, 10.0, 40),
            ("linear 10c/40", WakeModel::Linear, 10.0, 40),
            ("constant 20c/160", WakeModel::Constant, 20.0, 160),
            ("linear 20c/160", WakeModel::Linear, 20.0, 160),
        ] {
            let x = run(model, wl, rows, nc);
            let e: Vec<String> = x
                .iter()
                .zip(&r)
                .map(|(a, b)| {
                    format!(
                        "{:.1}%/{:.1}%",
                        100.0 * (a.0 - b.0).norm() / b.0.norm(),
                        100.0 * (a.1 - b.1).norm() / b.1.norm()
                    )
                })
                .collect();
            println!("nc {nc} {name}: pitch/plunge error vs linear 20c/320 at k 0.1,0.3,0.6: {:?}", e);
        }
    }
}
