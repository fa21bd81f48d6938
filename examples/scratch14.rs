use bemrom::analysis::*;
use bemrom::config::*;
fn main() {
    let cfg = Config::default();
    let aero = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    let (modes, model) = aeroelastic_model(&aero, &mut |_| {}).unwrap();
    println!("freqs {:?}", modes.frequencies);
    for u in [0.0063, 0.1, 1.0, 2.0] {
        let a = model.state_matrix(u);
        let mut ev = a.eigenvalues().unwrap();
        ev.retain(|z| z.im > 1e-9);
        ev.sort_by(|a, b| a.im.total_cmp(&b.im));
        println!("U {u}: {:?}", ev.iter().map(|z| format!("{:.4}{:+.4}i", z.re, z.im)).collect::<Vec<_>>());
    }
    println!(
        "norms ma {:.3e} ca {:.3e} ka {:.3e} cbar {:.3e} kbar {:.3e} mhat {:.3e} chat {:.3e} khat {:.3e}",
        norm(&model.ma),
        norm(&model.ca),
        norm(&model.ka),
        norm(&model.cbar),
        norm(&model.kbar),
        norm(&model.m_hat),
        norm(&model.c_hat),
        norm(&model.k_hat)
    );
    println!("ca {:?}", model.ca);
    println!("ka {:?}", model.ka);
}
#[allow(dead_code)]
fn norm(m: &faer::Mat<f64>) -> f64 {
    let mut s = 0.0;
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            s += m[(i, j)] * m[(i, j)];
        }
    }
    s.sqrt()
}
