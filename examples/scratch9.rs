use bemrom::analysis::*;
use bemrom::config::*;
use bemrom::motion::*;
use faer::c64;
use std::f64::consts::PI;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (ar, nc, ns, wl, rows, na) = (a[0], a[1] as usize, a[2] as usize, a[3], a[4] as usize, a[5] as usize);
    let cfg = Config {
        aspect_ratio: ar,
        mesh: MeshSpec::Custom { chordwise: nc, spanwise: ns },
        wake_length: wl,
        wake_rows: rows,
        aero_modes: na,
        wake_model: WakeModel::Linear,
        ..Config::default()
    };
    let t = std::time::Instant::now();
    let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |s| println!("  {s} {:.2}", t.elapsed().as_secs_f64()))
        .unwrap();
    println!(
        "built in {:.2}s, n_B {} n_W {}, modes {} max res {:.1e}",
        t.elapsed().as_secs_f64(),
        m.mesh.body_panels(),
        m.mesh.wake_panels(),
        m.modes.len(),
        m.modes.iter().map(|m| m.residual).fold(0.0, f64::max)
    );
    let th = [
        (0.05, 0.909009, -0.130644),
        (0.1, 0.831924, -0.172302),
        (0.2, 0.727580, -0.188624),
        (0.5, 0.597936, -0.150710),
        (1.0, 0.539435, -0.100273),
    ];
    let pl = plunge(&m.mesh);
    let pi = pitch(&m.mesh, 1.0);
    let a0 = m.harmonic_response(&pi, 1.0, 0.0, AeroSolver::FullOrder).section_cl[0].re;
    for (k, f, g) in th {
        let ct = c64::new(f, g);
        for s in [AeroSolver::FullOrder, AeroSolver::Rom] {
            let lp = m.harmonic_response(&pl, 1.0, k, s).section_cl[0];
            let lq = m.harmonic_response(&pi, 1.0, k, s).section_cl[0];
            let cp_ = (lp - PI * k * k) / (c64::new(0.0, -k) * a0);
            let cq = (lq - c64::new(0.0, PI * k)) / (a0 * c64::new(1.0, k / 2.0));
            println!(
                "k {k} {:?}: plunge ({:.1}%)  pitch ({:.1}%)",
                s,
                100.0 * (cp_ - ct).norm() / ct.norm(),
                100.0 * (cq - ct).norm() / ct.norm()
            );
        }
    }
}
