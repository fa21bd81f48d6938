use bemrom::analysis::*;
use bemrom::config::*;
fn main() {
    let cfg = Config::default();
    let aero = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    for (i, m) in aero.modes.iter().enumerate() {
        let un: f64 = m.left.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        let rown: f64 = (0..aero.rom.input.ncols()).map(|k| aero.rom.input[(i, k)].powi(2)).sum::<f64>().sqrt();
        let coln: f64 = (0..aero.rom.x_bar.nrows()).map(|k| aero.rom.x_bar[(k, i)].powi(2)).sum::<f64>().sqrt();
        println!("{i}: z {:.5} |u| {un:.2e} row {rown:.2e} col {coln:.2e} res {:.1e}", m.z, m.residual);
    }
}
