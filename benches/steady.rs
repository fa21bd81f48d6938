//! Criterion benchmarks of the steady pipeline: influence-matrix assembly (with the
//! z-symmetry, as the pipelines run it, and in full for comparison) and the solve.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

use bemrom::aero::influence::{assemble, assemble_with};
use bemrom::aero::steady::SteadySolver;
use bemrom::config::{Config, MeshSpec};
use bemrom::geometry::Vec3;

fn config(chordwise: usize, spanwise: usize) -> Config {
    Config { mesh: MeshSpec::Custom { chordwise, spanwise }, ..Config::default() }
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("steady");
    group.sample_size(10);
    for (nc, ns) in [(16, 10), (32, 10), (16, 50)] {
        let mesh = bemrom::Case::of(&config(nc, ns)).map(|c| c.wing().clone()).expect("valid mesh").mesh();
        let label = format!("{}x{}", nc, ns);
        let m = assemble(&mesh);
        group.throughput(Throughput::Elements(m.evaluations));
        group.bench_with_input(BenchmarkId::new("assemble", &label), &mesh, |b, mesh| b.iter(|| assemble(mesh)));
        // Every coefficient computed (no z-symmetry): the cost the symmetry halves.
        group.throughput(Throughput::Elements(assemble_with(&mesh, None).evaluations));
        group.bench_with_input(BenchmarkId::new("assemble_full", &label), &mesh, |b, mesh| {
            b.iter(|| assemble_with(mesh, None))
        });
        group.throughput(Throughput::Elements(1));
        group.bench_with_input(BenchmarkId::new("factorise+solve", &label), &mesh, |b, mesh| {
            b.iter(|| {
                let s = SteadySolver::new(mesh, &m).expect("factorises");
                s.solve(mesh, &m, &[Vec3::x(), Vec3::z()]).expect("solves")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
