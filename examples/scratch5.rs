use bemrom::analysis::*;
use bemrom::config::*;
use faer::c64;
fn main() {
    let cfg = Config { aero_modes: 390, ..Config::default() };
    let m = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    let all = bemrom::aero_modes::dense_eigenvalues(&m.pencil).unwrap();
    let mut worst: f64 = 0.0;
    let mut dup = 0;
    let mut maxres: f64 = 0.0;
    for (i, md) in m.modes.iter().enumerate() {
        let d = all.iter().map(|z| (z - md.z).norm()).fold(f64::INFINITY, f64::min);
        worst = worst.max(d);
        maxres = maxres.max(md.residual);
        for other in m.modes.iter().skip(i + 1) {
            if (other.z - md.z).norm() < 1e-9 {
                dup += 1;
            }
        }
    }
    println!("worst dist to dense {worst:.2e}, duplicates {dup}, max residual {maxres:.2e}");
    // biorthogonality
    let n = m.modes.len();
    let mut off: f64 = 0.0;
    for i in 0..n {
        for j in 0..n {
            let s: c64 = m.modes[i].left.iter().zip(&m.modes[j].right).map(|(a, b)| a * b).sum();
            let t = if i == j { (s - 1.0).norm() } else { s.norm() };
            off = off.max(t);
        }
    }
    println!("max |u_i^T g_j - delta| = {off:.2e}");
    let mut zs: Vec<c64> = all.clone();
    zs.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    println!("smallest |z|: {:?}", &zs[..12].iter().map(|z| z.norm()).collect::<Vec<_>>());
}
