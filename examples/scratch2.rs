use bemrom::analysis::steady_wing;
use bemrom::config::*;
fn main() {
    for nc in [24usize, 48] {
        for (ar, wl, ns) in [(20.0, 400.0, 16usize), (40.0, 800.0, 16), (80.0, 1600.0, 16), (40.0, 800.0, 32)] {
            let cfg = Config {
                aspect_ratio: ar,
                mesh: MeshSpec::Custom { chordwise: nc, spanwise: ns },
                wake_length: wl,
                wake_rows: 1,
                wake_first_row: 1.0,
                ..Config::default()
            };
            let t = std::time::Instant::now();
            let r = steady_wing(&cfg, 0.0, &mut |_| {}).unwrap();
            // cp min over the root strip
            let root = &r.mesh.sections[0];
            let (mut cmin, mut xmin) = (1e9, 0.0);
            for &k in root {
                if r.cp0[k] < cmin {
                    cmin = r.cp0[k];
                    xmin = r.mesh.panels[k].centroid.x / 2.0;
                }
            }
            println!(
                "nc {nc} AR {ar} ns {ns}: root cla {:.4} circ {:.4} wing {:.4}  cpmin {:.4} at {:.3}  ({:.2}s)",
                r.slope.sections[0],
                r.slope.section_circulation[0],
                r.slope.wing,
                cmin,
                xmin,
                t.elapsed().as_secs_f64()
            );
        }
    }
}
