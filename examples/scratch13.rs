use bemrom::analysis::*;
use bemrom::config::*;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let cfg = Config {
        aspect_ratio: a[0],
        mesh: MeshSpec::Custom { chordwise: a[1] as usize, spanwise: a[2] as usize },
        aero_modes: a[3] as usize,
        speeds: SpeedRange { min: 0.2, max: 6.0, count: 59 },
        ..Config::default()
    };
    let t = std::time::Instant::now();
    let r = flutter(&cfg, false, &mut |s| eprintln!("  {s} {:.3}", t.elapsed().as_secs_f64())).unwrap();
    println!("AR {} mesh {}x{} na {}: freqs {:?}", a[0], a[1], a[2], r.aero_states, r.frequencies);
    println!("  flutter {:?}  divergence {:?}  ({:.2}s)", r.sweep.flutter, r.divergence, t.elapsed().as_secs_f64());
    for b in &r.sweep.branches {
        let i = b.speed.iter().position(|&u| u >= 2.0).unwrap_or(0);
        println!("  branch {}: at U={:.2} g={:.4} w={:.4}", b.mode, b.speed[i], b.damping[i], b.frequency[i]);
    }
}
