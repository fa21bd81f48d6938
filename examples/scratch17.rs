use bemrom::analysis::*;
use bemrom::config::*;
use faer::c64;
fn main() {
    let k: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let mut reference: Option<Vec<c64>> = None;
    for na in [0usize, 20, 40, 60, 120, 200] {
        let cfg = Config { aero_modes: if na == 0 { 20 } else { na }, ..Config::default() };
        let mc: f64 = std::env::var("MC").map(|v| v.parse().unwrap()).unwrap_or(1e4);
        let aero =
            AeroModel::build(&cfg, AeroOptions { max_condition: mc, ..AeroOptions::default() }, &mut |_| {}).unwrap();
        let modes = beam_of(&cfg).modes(4).unwrap();
        let cpl = bemrom::coupling::Coupling::new(&aero.mesh, &modes, 0.8);
        let solver = if na == 0 { AeroSolver::FullOrder } else { AeroSolver::Rom };
        let mut q = Vec::new();
        for j in 0..4 {
            let r = aero.harmonic_response(&cpl.motions[j], 0.8, k, solver);
            for i in 0..4 {
                let mut s = c64::new(0.0, 0.0);
                for p in 0..aero.mesh.body_panels() {
                    s += r.cp[p] * cpl.s[(i, p)];
                }
                q.push(s);
            }
        }
        match &reference {
            None => {
                println!("full: {:?}", q.iter().map(|v| format!("{:.4}{:+.4}i", v.re, v.im)).collect::<Vec<_>>());
                reference = Some(q);
            }
            Some(r) => {
                let scale = r.iter().map(|v| v.norm()).fold(0.0, f64::max);
                println!(
                    "na {na} ({} kept): max err / max |Q| = {:.2e}; entries {:?}",
                    aero.modes.len(),
                    q.iter().zip(r).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max) / scale,
                    q.iter().zip(r).map(|(a, b)| format!("{:.1e}", (a - b).norm() / scale)).collect::<Vec<_>>()
                );
            }
        }
    }
}
