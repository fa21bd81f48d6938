use bemrom::analysis::*;
use bemrom::config::*;
use bemrom::discrete::DiscreteModel;
use bemrom::motion::*;
use bemrom::unsteady_loads::*;
use faer::c64;
fn main() {
    let a: Vec<usize> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (ns, rows) = (a[0], a[1]);
    let cfg = Config {
        mesh: MeshSpec::Custom { chordwise: 8, spanwise: ns },
        wake_rows: rows,
        wake_length: rows as f64 / 4.0,
        aero_modes: a[2],
        ..Config::default()
    };
    let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    let all = bemrom::aero_modes::dense_eigenvalues(&m.pencil).unwrap();
    let mut zs: Vec<c64> = all.clone();
    zs.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    println!(
        "modes {} smallest |z|: {:?}",
        m.modes.len(),
        &zs[..(2 * ns).min(zs.len())].iter().map(|z| format!("{:.1e}", z.norm())).collect::<Vec<_>>()
    );
    let maxres = m.modes.iter().map(|x| x.residual).fold(0.0, f64::max);
    println!("max residual {maxres:.2e}");
    let full = DiscreteModel::new(&m.mesh, &m.matrices);
    let (e, f) = downwash(&m.mesh, &pitch(&m.mesh, 1.0));
    for k in [0.0, 0.05, 0.2, 1.0] {
        let w: Vec<c64> = e.iter().zip(&f).map(|(e, f)| c64::new(*e, k * f)).collect();
        let z0 = c64::new(0.0, k * m.delta).exp();
        let cl =
            |mu: &[c64]| lift_and_moment(&m.mesh, &harmonic_cp(&m.pressure, mu, k), None, m.mesh.reference_area, 1.0).0;
        let a = cl(&full.harmonic(z0, &w));
        let b = cl(&m.rom.harmonic_potential(&m.matrices, &m.steady, &w, k, false));
        let c = cl(&m.rom.harmonic_potential(&m.matrices, &m.steady, &w, k, true));
        println!("k {k}: full {a:.5} rom {:.2e} drom {:.2e}", (b - a).norm() / a.norm(), (c - a).norm() / a.norm());
    }
}
