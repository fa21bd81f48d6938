use faer::Mat;
fn main() {
    for n in [200usize, 400, 800, 1600] {
        let a = Mat::<f64>::from_fn(n, n, |i, j| {
            ((i * 7 + j * 13) % 17) as f64 / 17.0 - 0.5 + if i == j { 1.0 } else { 0.0 }
        });
        let t = std::time::Instant::now();
        let ev = a.eigenvalues().unwrap();
        let t1 = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        let e = a.eigen().unwrap();
        println!("n {n}: eigenvalues {t1:.3}s, eigen {:.3}s ({} {})", t.elapsed().as_secs_f64(), ev.len(), e.S().dim());
    }
}
