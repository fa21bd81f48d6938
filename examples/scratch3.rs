use bemrom::analysis::steady_wing;
use bemrom::config::*;
fn main() {
    for nc in [8usize, 32] {
        let cfg =
            Config { aspect_ratio: 2.0, mesh: MeshSpec::Custom { chordwise: nc, spanwise: 10 }, ..Config::default() };
        let r = steady_wing(&cfg, 5.0, &mut |_| {}).unwrap();
        let sec = &r.mesh.sections[2];
        println!("nc {nc}: section cla {:.4} circ {:.4}", r.slope.sections[2], r.slope.section_circulation[2]);
        for &k in sec {
            let p = &r.mesh.panels[k];
            println!("  x {:.4} nz {:+.3} cp {:+.4}", p.centroid.x / 2.0, p.normal.z, r.cp[k]);
        }
    }
}
