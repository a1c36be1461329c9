//! `cargo bench -p oddswim-bench`: the engine's hot paths. Baselines (NumPy, mpmath) are in benches/bench.py.

use criterion::{criterion_group, criterion_main, Criterion};
use oddswim_core::centroid::Frame;
use oddswim_core::{certify, Swimmer};
use std::f64::consts::PI;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let s = Swimmer::new(2.0, 1.0, 0.6).expect("valid parameters");
    let a_sigma = [1.053_464_935_557_32, -1.053_464_935_557_32];
    c.bench_function("det_l one point", |b| {
        b.iter(|| s.det_l(black_box([0.4, -0.9])))
    });
    c.bench_function("singular_values degree 4 one point", |b| {
        b.iter(|| s.singular_values(black_box(a_sigma), 4))
    });
    c.bench_function("bracket_matrix degree 4 fd order 8 one point", |b| {
        b.iter(|| {
            s.bracket_matrix(
                black_box(a_sigma),
                4,
                oddswim_core::Method::FiniteDifference {
                    order: 8,
                    step: 3e-2,
                },
            )
        })
    });
    let recip = oddswim_core::gait::Gait::reciprocal(0.3, 4.0, [1.0, -1.0]).expect("valid gait");
    let dopri = oddswim_core::ode::Integrator::Dopri {
        rtol: 1e-12,
        atol: 1e-14,
    };
    c.bench_function("steady_cycle chi=0.6 dopri", |b| {
        b.iter(|| oddswim_core::simulate::steady_cycle(&s.params, black_box(&recip), dopri))
    });
    let rk4 = oddswim_core::ode::Integrator::Rk4 { steps: 2000 };
    c.bench_function("steady_cycle chi=0.6 spectral", |b| {
        b.iter(|| oddswim_core::periodic::steady_cycle(&s.params, black_box(&recip)))
    });
    c.bench_function("steady_cycle chi=0.6 rk4 2000", |b| {
        b.iter(|| oddswim_core::simulate::steady_cycle(&s.params, black_box(&recip), rk4))
    });
    let axis: Vec<f64> = (0..1024)
        .map(|i| -PI + 2.0 * PI * i as f64 / 1024.0)
        .collect();
    let mut g = c.benchmark_group("grid");
    g.sample_size(10);
    g.bench_function("det_l_grid 1024x1024", |b| {
        b.iter(|| s.det_l_grid(black_box(&axis), &axis))
    });
    let half: Vec<f64> = axis.iter().step_by(2).copied().collect();
    g.bench_function("connection_grid 512x512", |b| {
        b.iter(|| oddswim_core::connection::connection_grid(&s.params, black_box(&half), &half))
    });
    g.bench_function("trace_sigma grid 512", |b| {
        b.iter(|| oddswim_core::sigma::trace(&s.params, 512, &|_, _| {}))
    });
    g.finish();
    // One enclosure of det L and one of a degree-4 minor over a level-7 box of the nu = 2
    // certificate (Taylor-model degree 4), in both arithmetics.
    let two = num_rational::BigRational::from_integer(2.into());
    let one = num_rational::BigRational::from_integer(1.into());
    let p =
        certify::enclose(&oddswim_core::ParamsS::rational(two, one.clone(), one).expect("valid"));
    let x = certify::Cell::new(7, 70, 90).expect("valid").sides();
    let mut g = c.benchmark_group("certificate box");
    g.sample_size(20);
    for (name, a) in [
        ("fast", certify::Arithmetic::Fast),
        ("reference", certify::Arithmetic::Reference),
    ] {
        g.bench_function(format!("det L level 7 {name}"), |b| {
            b.iter(|| certify::minor_enclosure(&p, black_box(&x), &certify::DET_L, a, Frame::Body))
        });
        g.bench_function(format!("degree-4 minor level 7 {name}"), |b| {
            b.iter(|| certify::minor_enclosure(&p, black_box(&x), &[0, 1, 2, 5, 6], a, Frame::Body))
        });
    }
    g.finish();
    // The Cartan exponential map at one (covector, time): an oscillation and a rotation in closed
    // form, and a short phase that falls back to the integrated flow.
    use oddswim_core::synthesis::{cartan::Covector, exponential};
    let mut g = c.benchmark_group("cartan exponential");
    for (name, cov, t) in [
        (
            "oscillation closed form",
            Covector::new(0.3, 0.5, 1.0, -0.4),
            2.5,
        ),
        (
            "rotation closed form",
            Covector::new(-1.0, -3.0, 0.3, 2.0),
            2.5,
        ),
        (
            "short phase integrated",
            Covector::new(0.3, 0.5, 1e-4, -0.4),
            2.5,
        ),
    ] {
        let cov = cov.expect("valid covector");
        g.bench_function(name, |b| {
            b.iter(|| exponential::exponential(black_box(&cov), t))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
