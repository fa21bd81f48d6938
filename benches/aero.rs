//! Criterion benchmarks of the unsteady aerodynamic model: the wake pencil, the
//! eigenanalysis (with and without the outer path, docs/method.md §3.3) and the whole
//! build up to the ROM, for the coarse mesh (16 × 10 a surface), the default wing's auto
//! mesh (32 × 10) and the paper's (16 × 50; 40 wake rows throughout), each labelled by its
//! counts; the whole default flutter analysis of the wing alone and of the wing-body.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

use bemrom::aero::model::MAX_MODE_CONDITION;
use bemrom::aero::modes::{compute_modes_conditioned, EigenMethod};
use bemrom::aero::wake_pencil::WakePencil;
use bemrom::analysis::{AeroModel, AeroOptions};
use bemrom::config::{Config, MeshPreset, MeshSpec};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("aero");
    group.sample_size(10);
    for preset in [MeshPreset::Coarse, MeshPreset::Auto, MeshPreset::Paper] {
        let cfg = Config { mesh: MeshSpec::Preset(preset), ..Config::default() };
        let (nc, ns) = cfg.panels();
        let label = format!("{nc}x{ns}");
        let model = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Aero)
            .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
            .expect("builds");
        group.bench_function(BenchmarkId::new("wake_pencil", &label), |b| {
            b.iter(|| WakePencil::new(&model.steady, &model.matrices.wake, model.mesh.wake_rows))
        });
        // As the model builds them (the outer path where it confirms its set), and by the
        // dense eigenvalues (the 10-strip meshes) or Arnoldi (the paper's) alone.
        let modes = |method| compute_modes_conditioned(&model.pencil, cfg.aero_modes, method, MAX_MODE_CONDITION);
        group.bench_function(BenchmarkId::new("eigenmodes", &label), |b| {
            b.iter(|| modes(EigenMethod::Auto).expect("modes"))
        });
        let fallback = if preset == MeshPreset::Paper { EigenMethod::Arnoldi } else { EigenMethod::Dense };
        group.bench_function(BenchmarkId::new("eigenmodes_without_outer_path", &label), |b| {
            b.iter(|| modes(fallback).expect("modes"))
        });
        group.bench_function(BenchmarkId::new("build_to_rom", &label), |b| {
            b.iter(|| {
                bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Aero)
                    .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
                    .expect("builds")
            })
        });
    }
    // The whole default flutter analysis (the auto mesh), wing alone and wing-body (D/c 0.4).
    for (label, d) in [("wing_alone", 0.0), ("wing_body", 0.4)] {
        let cfg = Config { body_diameter_ratio: d, ..Config::default() };
        group.bench_function(BenchmarkId::new("flutter_default", label), |b| {
            b.iter(|| {
                bemrom::Case::of(&cfg)
                    .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
                    .expect("flutter")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
