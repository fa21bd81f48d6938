use bemrom::aero_modes::*;
use bemrom::analysis::*;
use bemrom::config::*;
fn main() {
    let cfg = Config { mesh: MeshSpec::Preset(MeshPreset::Paper), aero_modes: 1, ..Config::default() };
    let aero = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    let t = std::time::Instant::now();
    let c = arnoldi_eigenvalues(&aero.pencil, 88, 200).unwrap();
    println!("arnoldi {:.3}s {}", t.elapsed().as_secs_f64(), c.len());
    let t = std::time::Instant::now();
    let m = refine(&aero.pencil, c[5]);
    println!("refine {:.4}s cond {:.1e}", t.elapsed().as_secs_f64(), condition(&m));
    let t = std::time::Instant::now();
    let s = aero.pencil.shifted(c[5]);
    println!("shifted {:.4}s", t.elapsed().as_secs_f64());
    let x = vec![faer::c64::new(1.0, 0.0); aero.pencil.dim()];
    let t = std::time::Instant::now();
    let _ = s.solve(&x);
    println!("solve {:.4}s", t.elapsed().as_secs_f64());
    let t = std::time::Instant::now();
    let _ = s.solve_transpose(&x);
    println!("solve_t {:.4}s", t.elapsed().as_secs_f64());
    let t = std::time::Instant::now();
    let kutta = bemrom::kutta::KuttaJump::new(&aero.mesh.trailing_edges, aero.mesh.body_panels());
    let p = bemrom::wake_pencil::WakePencil::new(&aero.lu_c, &aero.matrices.wake, &kutta, aero.mesh.wake_rows);
    println!("pencil {:.3}s", t.elapsed().as_secs_f64());
    let t = std::time::Instant::now();
    let m = compute_modes_conditioned(&p, 20, EigenMethod::Auto, 1e6).unwrap();
    println!("modes {:.3}s {}", t.elapsed().as_secs_f64(), m.len());
}
#[allow(dead_code)]
fn extra() {}
