//! Criterion benchmarks of what a structural change costs with the aerodynamic ROM kept
//! (docs/performance.md, "A structural change"): the beam's modes, the update of the
//! model handle (beam, coupling, state space), the stability sweep alone, the two
//! together, and one root's branches (the mode view's question). The default case:
//! wing alone, the auto mesh, 50 speeds.
use criterion::{criterion_group, criterion_main, Criterion};

use bemrom::{Config, Model};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("structural");
    group.sample_size(20);
    let cfg = Config::default();
    let moved = Config { x_alpha: cfg.x_alpha + 0.01, ..cfg.clone() };
    let mut model = bemrom::Case::of(&cfg).and_then(|case| Model::build(&case, &mut |_| {})).expect("builds");
    group.bench_function("beam_modes", |b| {
        let beam = bemrom::model::beam_of(&cfg);
        b.iter(|| beam.modes(cfg.struct_modes).expect("modes"))
    });
    group.bench_function("update", |b| {
        let mut flip = false;
        b.iter(|| {
            flip = !flip;
            bemrom::Case::of(if flip { &moved } else { &cfg })
                .and_then(|case| model.update(&case, &mut |_| {}))
                .expect("updates")
        })
    });
    bemrom::Case::of(&cfg).and_then(|case| model.update(&case, &mut |_| {})).expect("updates");
    group.bench_function("sweep", |b| b.iter(|| model.analyze(false, &mut |_| {}).expect("sweeps")));
    group.bench_function("update_and_sweep", |b| {
        let mut flip = false;
        b.iter(|| {
            flip = !flip;
            bemrom::Case::of(if flip { &moved } else { &cfg })
                .and_then(|case| model.update(&case, &mut |_| {}))
                .expect("updates");
            model.analyze(false, &mut |_| {}).expect("sweeps")
        })
    });
    bemrom::Case::of(&cfg).and_then(|case| model.update(&case, &mut |_| {})).expect("updates");
    group.bench_function("branch_roots", |b| b.iter(|| model.branch_roots(2.5).expect("roots")));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
