use bemrom::analysis::*;
use bemrom::config::*;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let cfg = Config {
        aspect_ratio: a[0],
        mesh: MeshSpec::Custom { chordwise: a[1] as usize, spanwise: a[2] as usize },
        aero_modes: a[3] as usize,
        speeds: SpeedRange { min: 0.25, max: 5.0, count: 20 },
        struct_modes: a.get(4).map(|v| *v as usize).unwrap_or(4),
        pressure_linearisation: if std::env::var("FS").is_ok() {
            Linearisation::Freestream
        } else {
            Linearisation::Steady
        },
        thickness_ratio: std::env::var("T").map(|s| s.parse().unwrap()).unwrap_or(0.12),
        ..Config::default()
    };
    let r = flutter(&cfg, false, &mut |_| {}).unwrap();
    println!(
        "crossings {:?}",
        r.sweep
            .crossings
            .iter()
            .map(|c| format!("b{} U {:.4} w {:.4}", c.branch, c.speed, c.frequency))
            .collect::<Vec<_>>()
    );
    for b in &r.sweep.branches {
        println!(
            "  b{}: {:?}",
            b.mode,
            b.speed
                .iter()
                .zip(&b.damping)
                .zip(&b.frequency)
                .map(|((u, g), w)| format!("{u:.2}:{g:+.4}/{w:.3}"))
                .collect::<Vec<_>>()
        );
    }
}
