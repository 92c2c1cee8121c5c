//! The structure's time loop of `debris run`: energy log and outputs at every interval, the
//! hand-off criterion after every step, and checkpoints (every few minutes of wall time, on
//! Ctrl-C, or at a set cycle) from which `--resume` continues with the same bits.

use crate::blast_load::Loading;
use crate::checkpoint;
use crate::cli::CliError;
use crate::probes::Probes;
use crate::structure_output::StructureOutput;
use debris_fragments::Options;
use debris_solver::checkpoint::{StateReader, StateWriter};
use debris_solver::{HandoffReason, HandoffWatch, Solver};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Set by the Ctrl-C handler; the loop checkpoints and stops at the next cycle.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

fn run_err(e: impl std::fmt::Display) -> CliError {
    CliError::Run(e.to_string())
}

/// Mass of the eroded elements \[kg\].
pub fn eroded_mass(s: &Solver) -> f64 {
    let d = &s.domain;
    d.alive
        .iter()
        .zip(&d.element_mass)
        .filter(|(a, _)| !**a)
        .fold(0.0, |acc, (_, m)| acc + m)
}

/// The live element with the smallest critical step: `(element id, part id)`.
fn limiting_element(s: &Solver) -> Option<(u64, u32)> {
    let d = &s.domain;
    (0..d.element_dt.len())
        .filter(|&e| d.alive[e])
        .min_by(|&a, &b| d.element_dt[a].total_cmp(&d.element_dt[b]))
        .map(|e| (d.element_ids[e], d.part_ids[d.element_part[e] as usize]))
}

/// Eroded elements by cause, in the order of `ErosionCause::ALL`, causes that eroded none left
/// out.
pub fn erosion_causes(s: &Solver) -> Vec<(&'static str, usize)> {
    debris_solver::ErosionCause::ALL
        .iter()
        .map(|&c| {
            let n = s
                .domain
                .erosion_cause
                .iter()
                .filter(|&&e| e == Some(c))
                .count();
            (c.name(), n)
        })
        .filter(|&(_, n)| n > 0)
        .collect()
}

/// One line of the energy log.
fn energy_line(s: &Solver) -> String {
    let e = &s.energy;
    let (id, part) = limiting_element(s).unwrap_or((0, 0));
    format!(
        "t = {:.4} ms  cycle {:>7}  dt {:.3e} s (element {id}, part {part})  kinetic {:.4e} J  internal {:.4e} J  hourglass {:.3e} J  external work {:.4e} J  imbalance {:.2e}  eroded {:.1} kg",
        1e3 * s.time,
        s.cycle,
        s.dt,
        e.kinetic,
        e.internal,
        e.hourglass,
        e.external_work,
        e.relative_imbalance(),
        eroded_mass(s)
    )
}

/// The euler tier's line of the energy log: the fluid's budget and the three residuals.
fn fluid_line(load: &Loading, s: &Solver) -> Option<String> {
    let Loading::Euler(c, _) = load else {
        return None;
    };
    let b = c.budget(s);
    Some(format!(
        "  fluid {:.4e} J of {:.4e} J  out of the grid {:.4e} J  work on the walls {:.4e} J  banked {:.3e} J  floors {:.2e} J  residuals: fluid {:.1e} interface {:.1e} total {:.1e}  fluid steps {}  rebuilds {}",
        b.fluid,
        b.fluid_initial,
        b.boundary,
        b.work_on_walls,
        b.banked,
        b.floors,
        b.relative(b.fluid_residual()),
        b.relative(b.interface_residual()),
        b.relative(b.total_residual()),
        c.exchange.fluid_steps,
        c.exchange.rebuilds
    ))
}

/// When and whether to checkpoint.
#[derive(Debug, Clone)]
pub struct Checkpoints {
    /// Continue from `out/checkpoint.bin`.
    pub resume: bool,
    /// Wall time between checkpoints \[s\].
    pub every_s: f64,
    /// Checkpoint at this cycle and stop, as Ctrl-C does.
    pub stop_at_cycle: Option<u64>,
    /// The scene file's bytes (the checkpoint is tied to them).
    pub scene: Vec<u8>,
    /// The command that resumes, for the messages.
    pub resume_command: String,
}

/// What the loop hands back.
#[derive(Debug)]
pub struct StructureRun {
    pub reason: HandoffReason,
    pub log: String,
    /// `(time [s], structure kinetic energy [J], eroded mass [kg])` per output interval.
    pub samples: Vec<(f64, f64, f64)>,
    pub watch: HandoffWatch,
    /// Wall time of the loop's stages besides the solver's step \[s\].
    pub stages: Stages,
    /// The pressure gauges (a magazine).
    pub probes: Option<Probes>,
}

/// Wall time of each stage of the structure's loop \[s\], for `timing.json`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Stages {
    /// `Solver::step` (its kernels are in the solver's own timers).
    pub step: f64,
    /// The hand-off watch: a fragment cut at every window.
    pub handoff: f64,
    /// The structure's outputs (VTK, d3plot, HDF5) and the energy log.
    pub output: f64,
    /// Checkpoints (encoding and writing).
    pub checkpoint: f64,
}

/// The loop's own state besides the solver's.
struct LoopState {
    next_output: f64,
    log: String,
    samples: Vec<(f64, f64, f64)>,
    watch: HandoffWatch,
    probes: Option<Probes>,
}

fn encode(
    s: &Solver,
    l: &LoopState,
    load: &Loading,
    series: &StructureOutput,
) -> Result<Vec<u8>, CliError> {
    let mut w = StateWriter::default();
    s.write_state(&mut w);
    if let Loading::Euler(c, _) = load {
        c.write_state(&mut w);
    }
    let gas = match load {
        Loading::Empirical(b) => b.0.gas_state(),
        _ => None,
    };
    let (log_ratio, gas_time) = gas.unwrap_or((0.0, 0.0));
    w.f64(log_ratio);
    w.f64(gas_time);
    w.f64(l.next_output);
    w.bytes_of(l.log.as_bytes());
    let samples: Vec<[f64; 3]> = l.samples.iter().map(|s| [s.0, s.1, s.2]).collect();
    w.rows(&samples);
    let history: Vec<[f64; 2]> = l.watch.history.iter().map(|h| [h.0, h.1]).collect();
    w.rows(&history);
    let counts: Vec<f64> = l.watch.counts.iter().map(|&c| c as f64).collect();
    w.f64s(&counts);
    w.f64(l.watch.next);
    w.f64s(&l.probes.as_ref().map(Probes::state).unwrap_or_default());
    match series.state() {
        Some((times, csv)) => {
            w.f64s(&times);
            w.bytes_of(csv.as_bytes());
        }
        None => {
            w.f64s(&[]);
            w.bytes_of(&[]);
        }
    }
    let d3plot: Vec<f64> = series.d3plot_position().iter().map(|&v| v as f64).collect();
    w.f64s(&d3plot);
    Ok(w.bytes)
}

fn decode(
    bytes: &[u8],
    s: &mut Solver,
    l: &mut LoopState,
    load: &mut Loading,
    series: &mut StructureOutput,
) -> Result<(), String> {
    let mut r = StateReader::new(bytes);
    let e = |e: debris_solver::checkpoint::StateError| e.to_string();
    s.read_state(&mut r).map_err(e)?;
    if let Loading::Euler(c, _) = load {
        c.read_state(&mut r, s).map_err(e)?;
    }
    let gas = (r.f64("gas").map_err(e)?, r.f64("gas time").map_err(e)?);
    if let Loading::Empirical(b) = load {
        if !b.0.set_gas_state(gas) {
            return Err("the blast load was not prepared".into());
        }
    }
    l.next_output = r.f64("next output").map_err(e)?;
    l.log = String::from_utf8(r.bytes_of("log").map_err(e)?.to_vec())
        .map_err(|_| "the energy log is not UTF-8".to_string())?;
    l.samples = r
        .rows::<3>(None, "history")
        .map_err(e)?
        .into_iter()
        .map(|s| (s[0], s[1], s[2]))
        .collect();
    l.watch.history = r
        .rows::<2>(None, "hand-off history")
        .map_err(e)?
        .into_iter()
        .map(|h| (h[0], h[1]))
        .collect();
    l.watch.counts = r
        .f64s(Some(l.watch.history.len()), "fragment counts")
        .map_err(e)?
        .into_iter()
        .map(|c| c as usize)
        .collect();
    l.watch.next = r.f64("next cut").map_err(e)?;
    let gauges = r.f64s(None, "pressure gauges").map_err(e)?;
    if let Some(p) = l.probes.as_mut() {
        if !p.set_state(&gauges) {
            return Err("the pressure gauges do not fit this scene".into());
        }
    }
    let times = r.f64s(None, "output times").map_err(e)?;
    let csv = String::from_utf8(r.bytes_of("energy history").map_err(e)?.to_vec())
        .map_err(|_| "the energy history is not UTF-8".to_string())?;
    let d3plot: Vec<u64> = r
        .f64s(None, "d3plot position")
        .map_err(e)?
        .iter()
        .map(|&v| v as u64)
        .collect();
    if !matches!(d3plot.len(), 0 | 3) {
        return Err(format!("a d3plot position of {} numbers", d3plot.len()));
    }
    series
        .resume(s, &times, csv, l.samples.len(), &d3plot)
        .map_err(|e| e.to_string())?;
    if !r.at_end() {
        return Err("bytes left after the state".into());
    }
    Ok(())
}

/// Runs `solver` until the hand-off, writing outputs and checkpoints into `out`.
#[allow(clippy::too_many_arguments)]
pub fn run(
    solver: &mut Solver,
    load: &mut Loading,
    probes: Option<Probes>,
    watch: HandoffWatch,
    options: &Options,
    interval: f64,
    cycles: u64,
    series: &mut StructureOutput,
    out: &Path,
    ck: &Checkpoints,
) -> Result<StructureRun, CliError> {
    let mut l = LoopState {
        next_output: 0.0,
        log: String::new(),
        samples: Vec::new(),
        watch,
        probes,
    };
    if ck.resume {
        let bytes = checkpoint::read(out, &ck.scene).map_err(CliError::Input)?;
        decode(&bytes, solver, &mut l, load, series).map_err(|e| {
            CliError::Input(format!(
                "{}: {e}; run without --resume to start afresh",
                checkpoint::path(out).display()
            ))
        })?;
        println!(
            "resumed from {} at t = {:.4} ms, cycle {}",
            checkpoint::path(out).display(),
            1e3 * solver.time,
            solver.cycle
        );
    }
    // A second handler cannot be installed (a second run in one process): Ctrl-C then stops.
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let bar = ProgressBar::new(cycles.max(1));
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} cycles  {msg}  ETA {eta}")
            .map_err(run_err)?
            .progress_chars("=> "),
    );
    bar.set_prefix("structure");
    bar.set_position(solver.cycle);
    let mut last_checkpoint = Instant::now();
    let mut stages = Stages::default();
    let say = |line: &str| {
        if bar.is_hidden() {
            println!("{line}");
        } else {
            bar.println(line);
        }
    };
    let reason = loop {
        let stop = INTERRUPTED.load(Ordering::SeqCst) || ck.stop_at_cycle == Some(solver.cycle);
        if stop || last_checkpoint.elapsed().as_secs_f64() >= ck.every_s {
            let clock = Instant::now();
            let bytes = encode(solver, &l, load, series)?;
            checkpoint::write(out, &ck.scene, &bytes).map_err(run_err)?;
            last_checkpoint = Instant::now();
            stages.checkpoint += clock.elapsed().as_secs_f64();
            let msg = format!(
                "checkpoint at t = {:.4} ms, cycle {}: {}",
                1e3 * solver.time,
                solver.cycle,
                checkpoint::path(out).display()
            );
            if stop {
                bar.abandon();
                return Err(CliError::Run(format!(
                    "stopped; {msg}. Resume with: {}",
                    ck.resume_command
                )));
            }
            say(&msg);
        }
        if solver.time >= l.next_output {
            let clock = Instant::now();
            let mut line = energy_line(solver);
            if let Loading::Empirical(b) = &*load {
                if b.1.is_some() {
                    line.push_str(&format!("  crack vent {:.4} m²", b.0.crack_area()));
                }
            }
            if let Some(f) = fluid_line(load, solver) {
                line = format!("{line}\n{f}");
            }
            say(&line);
            l.log.push_str(&line);
            l.log.push('\n');
            l.samples
                .push((solver.time, solver.energy.kinetic, eroded_mass(solver)));
            series.write(solver)?;
            l.next_output += interval;
            stages.output += clock.elapsed().as_secs_f64();
        }
        let clock = Instant::now();
        if let Loading::Empirical(b) = &*load {
            b.update_cracks(&solver.domain.x, &solver.domain.alive);
        }
        let t = solver.time;
        let stepped = match load {
            Loading::Euler(c, _) => c.step(solver).map_err(|e| e.to_string()),
            _ => solver.step().map(|_| ()).map_err(|e| e.to_string()),
        };
        stepped.map_err(|e| {
            bar.abandon();
            run_err(format!("the structure's run stopped: {e}"))
        })?;
        stages.step += clock.elapsed().as_secs_f64();
        if let Some(p) = l.probes.as_mut() {
            p.record(solver, t, solver.time - t);
        }
        if solver.cycle % 64 == 0 {
            bar.set_position(solver.cycle);
            bar.set_message(match load {
                Loading::Euler(c, _) => format!(
                    "t = {:.3} ms, {} fluid steps",
                    1e3 * solver.time,
                    c.exchange.fluid_steps
                ),
                _ => format!("t = {:.3} ms", 1e3 * solver.time),
            });
        }
        let clock = Instant::now();
        let handoff = l.watch.after_step(solver, options).map_err(run_err)?;
        stages.handoff += clock.elapsed().as_secs_f64();
        if let Some(reason) = handoff {
            break reason;
        }
    };
    bar.finish_and_clear();
    let mut line = energy_line(solver);
    if let Some(f) = fluid_line(load, solver) {
        line = format!("{line}\n{f}");
    }
    println!("{line}");
    l.log.push_str(&line);
    l.log.push('\n');
    l.samples
        .push((solver.time, solver.energy.kinetic, eroded_mass(solver)));
    let clock = Instant::now();
    series.write(solver)?;
    stages.output += clock.elapsed().as_secs_f64();
    Ok(StructureRun {
        reason,
        log: l.log,
        samples: l.samples,
        watch: l.watch,
        stages,
        probes: l.probes,
    })
}
