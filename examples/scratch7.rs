use bemrom::analysis::*;
use bemrom::config::*;
use bemrom::motion::*;
use bemrom::unsteady_loads::*;
use faer::c64;
fn main() {
    let cfg = Config { aspect_ratio: 2.0, mesh: MeshSpec::Custom { chordwise: 16, spanwise: 10 }, ..Config::default() };
    let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    let st = steady_wing(&cfg, 0.0, &mut |_| {}).unwrap();
    println!("steady CLa {:.5}", st.slope.wing);
    for (name, mo) in [("pitch", pitch(&m.mesh, 1.0)), ("plunge", plunge(&m.mesh))] {
        let (e, f) = downwash(&m.mesh, &mo);
        let k = 1e-4;
        let w: Vec<c64> = e.iter().zip(&f).map(|(e, f)| c64::new(*e, k * f)).collect();
        let mu = m.rom.harmonic_potential(&m.matrices, &m.steady, &w, k, false);
        let cp = harmonic_cp(&m.pressure, &mu, k);
        let dcp = motion_cp(&m.steady_velocity, &mo.displacement, &mo.rotation, k, Linearisation::Steady);
        let tot: Vec<c64> = cp.iter().zip(&dcp).map(|(a, b)| a + b).collect();
        let a = lift_and_moment(&m.mesh, &cp, None, m.mesh.reference_area, 1.0).0;
        let b = lift_and_moment(&m.mesh, &tot, None, m.mesh.reference_area, 1.0).0;
        // pitch: CL/theta ; plunge: CL/(-ik h)
        let norm = if name == "pitch" { c64::new(1.0, 0.0) } else { c64::new(0.0, -k) };
        println!("{name}: without {:.5} with {:.5}", a / norm, b / norm);
    }
}
