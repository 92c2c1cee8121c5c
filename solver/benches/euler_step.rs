//! The Eulerian step (dimensionally split MUSCL–Hancock, HLLC, two materials: air and TNT
//! products) on a 200³ grid, on one and two threads (local rayon pools), against pyclaw's
//! figure (clawpack 5.14, 3-D Euler, one ideal gas, Roe + MC limiter, dimensionally split:
//! 1.83 M cell-updates/s on one core, issue #10). A cell-update is one cell advanced by one
//! whole step (its three sweeps), as pyclaw counts it. Besides criterion's time per step it
//! prints cell-updates per second by wall clock and by process CPU time, the speed-up on two
//! threads (both timing the same steps) and the bytes per cell, then the one- and two-thread
//! rates of the same problem with a disturbed ambient (no two cells alike: the general path
//! of every cell, see [`disturbed`]).

mod common;

use common::{pool, process_cpu_seconds};
use criterion::{criterion_group, criterion_main, Criterion};
use debris_solver::euler::{Axis, Boundary, Euler, Grid, Mixture, Primitive};
use std::time::Instant;

/// Cells per axis (`DEBRIS_EULER_BENCH_N` overrides it for a quick look).
fn cells_per_axis() -> usize {
    std::env::var("DEBRIS_EULER_BENCH_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200)
}

/// An eighth of a ball of expanded TNT products (radius 0.3 m, 20 kg/m³ at 20 MPa) in still
/// air on `[0, 1]³`, three symmetry planes, transmissive outer faces: both materials, the
/// mixture cells of the interface and a strong shock in the grid.
fn euler(n: usize) -> Euler {
    ball(n, |_| 1.0)
}

/// [`euler`] with the ambient air density scaled by `1 + 10⁻³ ξ`, `ξ ∈ [0, 1)` a hash of the
/// cell centre: no two cells alike, so that the sweeps' reuse of results on uniform runs of
/// cells never applies and every cell takes the general path.
fn disturbed(n: usize) -> Euler {
    ball(n, |x| {
        let h = (x[0] * 12.9898 + x[1] * 78.233 + x[2] * 37.719).sin() * 43758.5453;
        1.0 + 1e-3 * (h - h.floor())
    })
}

/// The ball of [`euler`] in air of density `1.225 scale(x)` kg/m³ at 100 kPa.
fn ball(n: usize, scale: impl Fn([f64; 3]) -> f64) -> Euler {
    let axis = || Axis::uniform(0.0, 1.0, n);
    let grid = Grid::cartesian(axis(), axis(), axis());
    let mut e = Euler::new(grid, Mixture::tnt_in_air(), Primitive::air(1.225, 1.0e5));
    for a in 0..3 {
        e.boundaries[a] = [Boundary::Reflective, Boundary::Transmissive];
    }
    e.set_state(|x| {
        let r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        Some(if r2 < 0.09 {
            Primitive {
                products_density: 20.0,
                products_fraction: 1.0,
                pressure: 2.0e7,
                ..Primitive::air(1.225, 2.0e7)
            }
        } else {
            Primitive::air(1.225 * scale(x), 1.0e5)
        })
    });
    for _ in 0..2 {
        e.step(f64::INFINITY).unwrap();
    }
    e
}

/// Wall and CPU cell-updates per second over `steps` steps on `threads` threads.
fn rates(e: &mut Euler, threads: usize, steps: usize) -> (f64, f64) {
    pool(threads).install(|| {
        let cpu = process_cpu_seconds();
        let start = Instant::now();
        for _ in 0..steps {
            e.step(f64::INFINITY).unwrap();
        }
        let t = start.elapsed().as_secs_f64();
        let c = process_cpu_seconds() - cpu;
        let n = (steps * e.grid.len()) as f64;
        (n / t, n / c)
    })
}

/// The one- and two-thread rates of the same steps: each thread count advances its own copy
/// of the problem from the same state (`make` is deterministic), so that both time the same
/// work (the blast disturbs more cells with every step).
fn paired_rates(make: impl Fn() -> Euler, steps: usize) -> [(f64, f64); 2] {
    [1, 2].map(|threads| rates(&mut make(), threads, steps))
}

fn summary(n: usize) -> Euler {
    let steps = 3;
    let [(w1, c1), (w2, c2)] = paired_rates(|| euler(n), steps);
    let e = euler(n);
    let cells = e.grid.len();
    println!("euler step, {cells} cells, {steps} steps, air + TNT products, MC limiter, HLLC");
    println!("  1 thread : {w1:.3e} cell-updates/s wall, {c1:.3e} per CPU-second");
    println!(
        "  2 threads: {w2:.3e} cell-updates/s wall, {c2:.3e} per CPU-second; speed-up {:.2}",
        w2 / w1
    );
    println!(
        "  vs pyclaw's 1.83e6 per core: {:.2} (1 thread wall), {:.2} (CPU)",
        w1 / 1.83e6,
        c1 / 1.83e6
    );
    println!(
        "  memory: {:.1} bytes/cell",
        e.memory_bytes() as f64 / cells as f64
    );
    e
}

/// The rates of [`disturbed`], every cell on the general path, on the same steps.
fn summary_disturbed(n: usize) {
    let [(w1, c1), (w2, _)] = paired_rates(|| disturbed(n), 3);
    println!(
        "  disturbed ambient (no two cells alike), 1 thread: {w1:.3e} cell-updates/s wall, \
         {c1:.3e} per CPU-second; vs 1.83e6: {:.2}",
        w1 / 1.83e6
    );
    println!(
        "  disturbed ambient, 2 threads: {w2:.3e} cell-updates/s wall; speed-up {:.2}",
        w2 / w1
    );
}

fn bench(c: &mut Criterion) {
    let n = cells_per_axis();
    let mut e = summary(n);
    summary_disturbed(n);
    let mut g = c.benchmark_group(format!("euler_step_{n}"));
    g.sample_size(10);
    for threads in [1, 2] {
        let p = pool(threads);
        g.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| p.install(|| e.step(f64::INFINITY).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
