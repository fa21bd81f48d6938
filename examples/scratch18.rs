use bemrom::aero_modes::*;
use bemrom::analysis::*;
use bemrom::config::*;
fn main() {
    let cfg = Config { mesh: MeshSpec::Preset(MeshPreset::Paper), aero_modes: 1, ..Config::default() };
    let t = std::time::Instant::now();
    let aero = AeroModel::build(&cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    println!("built {:.2}", t.elapsed().as_secs_f64());
    let ev = dense_eigenvalues(&aero.pencil).unwrap();
    println!("dense {:.2}", t.elapsed().as_secs_f64());
    let mut ord = select(&ev, ev.len());
    ord.sort_by(|a, b| a.ln().norm().total_cmp(&b.ln().norm()));
    let ord: Vec<_> = {
        let mut o = Vec::new();
        for z in ord {
            if z.im >= 0.0 {
                o.push(z);
                if z.im > 0.0 {
                    o.push(z.conj());
                }
            }
        }
        o
    };
    let mut good = 0;
    for (i, z) in ord.iter().enumerate() {
        if z.im < 0.0 {
            continue;
        }
        let m = refine(&aero.pencil, *z);
        let c = condition(&m);
        if c <= 1e4 {
            good += if z.im > 0.0 { 2 } else { 1 };
        }
        if i < 80 {
            if i % 1 == 0 {
                println!("{i}: z {:.4} cond {:.1e} good {good}", z, c);
            }
        }
        if good >= 22 {
            println!("index {i}");
            break;
        }
    }
    println!("t {:.2}", t.elapsed().as_secs_f64());
}
