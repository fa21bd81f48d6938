use bemrom::analysis::*;
use bemrom::config::*;
use bemrom::discrete::DiscreteModel;
use bemrom::motion::*;
use bemrom::unsteady_loads::*;
use faer::c64;
fn main() {
    let na: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(20);
    let cfg = Config { aero_modes: na, ..Config::default() };
    let t = std::time::Instant::now();
    let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |s| println!("{s} {:.3}", t.elapsed().as_secs_f64()))
        .unwrap();
    println!("built {:.3}s, modes {}", t.elapsed().as_secs_f64(), m.modes.len());
    for md in m.modes.iter().take(3) {
        println!("  z {:.6} |z| {:.4} res {:.2e}", md.z, md.z.norm(), md.residual);
    }
    let all = bemrom::aero_modes::dense_eigenvalues(&m.pencil).unwrap();
    let maxabs = all.iter().map(|z| z.norm()).fold(0.0, f64::max);
    println!("max |z| all: {maxabs}");
    let full = DiscreteModel::new(&m.mesh, &m.matrices);
    let mo = pitch(&m.mesh, 1.0);
    let (e, f) = downwash(&m.mesh, &mo);
    let ns = m.mesh.strips();
    let _ = ns;
    for k in [0.0, 0.05, 0.1, 0.2, 0.5, 1.0] {
        let w: Vec<c64> = e.iter().zip(&f).map(|(e, f)| c64::new(*e, k * f)).collect();
        let z0 = c64::new(0.0, k * m.delta).exp();
        let mu_full = full.harmonic(z0, &w);
        let mu_rom = m.rom.harmonic_potential(&m.matrices, &m.steady, &w, k, false);
        let mu_drom = m.rom.harmonic_potential(&m.matrices, &m.steady, &w, k, true);
        let cl =
            |mu: &[c64]| lift_and_moment(&m.mesh, &harmonic_cp(&m.pressure, mu, k), None, m.mesh.reference_area, 1.0).0;
        let (a, b, c) = (cl(&mu_full), cl(&mu_rom), cl(&mu_drom));
        println!(
            "k {k}: full {a:.4} rom {b:.4} ({:.2e}) drom {c:.4} ({:.2e})",
            (b - a).norm() / a.norm(),
            (c - a).norm() / a.norm()
        );
    }
}
