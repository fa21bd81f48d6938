use bemrom::beam::*;
use bemrom::config::Config;
fn main() {
    for ne in [10usize, 20, 40] {
        let cfg = Config::default();
        let l = 4.0;
        let b = Beam { section: Section::from_table1(&cfg, l), root: 0.0, length: l, elements: ne };
        let m = b.modes(6).unwrap();
        let ref_ = [0.398607, 1.02210, 2.43949, 3.13416];
        println!(
            "ne {ne}: {:?}",
            m.frequencies
                .iter()
                .zip(ref_)
                .map(|(a, r)| format!("{a:.6} ({:+.3}%)", 100.0 * (a - r) / r))
                .collect::<Vec<_>>()
        );
        let cfg0 = Config { x_alpha: 0.0, ..Config::default() };
        let b0 = Beam { section: Section::from_table1(&cfg0, l), root: 0.0, length: l, elements: ne };
        let m0 = b0.modes(6).unwrap();
        println!("   uncoupled: {:?}", m0.frequencies);
    }
}
