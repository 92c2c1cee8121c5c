//! The library entry point of a break-up: a structure, its loads and the run controls in,
//! fragments out (thesis §5.2–5.3), with the hand-off time chosen by a criterion
//! ([`Handoff`]) and the mass balance from the mesh to the fragment list checked to 1e-12.
//! `debris run` calls [`break_up`]; the fragments go to the throw as values
//! (`debris_fragments::Fragment::to_throw`).

use crate::boundary::{Dofs, GroundPlane};
use crate::controls::Controls;
use crate::energy::Energies;
use crate::erosion::{ErosionCause, ErosionCriteria};
use crate::error::SolverError;
use crate::loads::PressureLoad;
use crate::solver::Solver;
use crate::tied_nodes::unmerge;
use debris_fragments::{Fragments, Options};
use debris_materials::Material;
use debris_meshes::box_mesh::HEX_FACES;
use debris_meshes::HexMesh;

/// What is to break.
#[derive(Debug)]
pub struct Structure {
    /// The mesh with shared nodes (un-merged here when ties are asked for).
    pub mesh: HexMesh,
    pub materials: Vec<Box<dyn Material>>,
    /// Material index of each part.
    pub part_material: Vec<usize>,
    /// Erosion criteria by material index.
    pub erosion: Vec<(usize, ErosionCriteria)>,
    /// ε_max^p of the tied-node failure (thesis eq. 5.2, 0.05): every element gets its own
    /// nodes, tied where they coincide. `None`: shared nodes, no ties.
    pub tie_release_strain: Option<f64>,
    /// Fixed dofs on named node sets of the mesh.
    pub supports: Vec<(String, Dofs)>,
    /// Body acceleration \[m/s²\].
    pub gravity: [f64; 3],
    pub ground: Option<GroundPlane>,
}

/// A pressure load on element faces: `(element, face)` with `face` an index into
/// `debris_meshes::box_mesh::HEX_FACES` (outward orientation).
pub struct FaceLoad {
    pub faces: Vec<(u32, usize)>,
    pub load: Box<dyn PressureLoad>,
}

impl std::fmt::Debug for FaceLoad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FaceLoad")
            .field("faces", &self.faces.len())
            .finish()
    }
}

impl FaceLoad {
    /// The exterior element faces of `mesh` whose four nodes are all in the node set `set`.
    pub fn on_node_set(
        mesh: &HexMesh,
        set: &str,
        load: impl PressureLoad + 'static,
    ) -> Result<Self, SolverError> {
        let nodes = mesh
            .node_sets
            .get(set)
            .ok_or_else(|| SolverError::Model(format!("no node set '{set}'")))?;
        let mut inside = vec![false; mesh.nodes.len()];
        for &n in nodes {
            inside[n as usize] = true;
        }
        let exterior: std::collections::HashSet<[u32; 4]> =
            debris_meshes::exterior_faces(mesh).into_iter().collect();
        let mut faces = Vec::new();
        for (e, conn) in mesh.elements.iter().enumerate() {
            for (k, f) in HEX_FACES.iter().enumerate() {
                let seg = [conn[f[0]], conn[f[1]], conn[f[2]], conn[f[3]]];
                if seg.iter().all(|&n| inside[n as usize]) && exterior.contains(&seg) {
                    faces.push((e as u32, k));
                }
            }
        }
        Ok(Self {
            faces,
            load: Box::new(load),
        })
    }
}

impl PressureLoad for Box<dyn PressureLoad> {
    fn pressure(&self, t: f64, segment: usize, centroid: [f64; 3]) -> f64 {
        (**self).pressure(t, segment, centroid)
    }

    fn pressures(&self, segments: &crate::Segments, out: &mut [f64]) {
        (**self).pressures(segments, out)
    }

    fn forces(&self, segments: &crate::Segments, out: &mut [[f64; 3]]) -> bool {
        (**self).forces(segments, out)
    }
}

/// When the break-up hands its fragments to the throw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Handoff {
    /// The fragments are cut every `window` \[s\]; the run hands off once, over one window,
    /// the fragments' translational kinetic energy `Σ ½ m |v|²` changed by at most
    /// `tolerance` (relative) *and* the fragment structure held still: no tie group released,
    /// the mass eroded in the window at most `tolerance` of the structure's and the fragment
    /// count changed by at most `tolerance` of itself; not before `min_time`. The energy alone
    /// settles while ties are still separating (on demo-breakup 61 fragments at 2 ms, 115 at
    /// 3 ms); single elements of failed concrete keep eroding in free flight (a few kg per
    /// millisecond on demo-magazine's 4.2 t), which a zero-erosion condition would wait for
    /// to the set time.
    pub window: f64,
    pub tolerance: f64,
    pub min_time: f64,
    /// The set time at which the run hands off whatever the energy does \[s\].
    pub end_time: f64,
}

/// Which criterion ended the break-up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HandoffReason {
    /// Over one window the fragments' kinetic energy settled within the tolerance, no tie
    /// released, and the eroded mass and the fragment count changed by at most the tolerance.
    KineticEnergySettled,
    /// The set time was reached.
    EndTime,
}

impl HandoffReason {
    /// A sentence for the run's report.
    pub fn describe(self) -> &'static str {
        match self {
            HandoffReason::KineticEnergySettled => {
                "fragment kinetic energy settled within the tolerance over the window, with no tie \
                 released, and the eroded mass and the fragment count within the tolerance"
            }
            HandoffReason::EndTime => "the set hand-off time was reached",
        }
    }
}

/// What a break-up produced.
#[derive(Debug, Clone)]
pub struct BreakupOutcome {
    pub fragments: Fragments,
    pub reason: HandoffReason,
    /// Hand-off time \[s\] and cycles run.
    pub time: f64,
    pub cycles: u64,
    pub energy: Energies,
    pub eroded_elements: usize,
    /// Eroded elements by cause, in the order of [`ErosionCause::ALL`].
    pub eroded_by_cause: [usize; ErosionCause::ALL.len()],
    /// Tie groups, and how many released.
    pub tie_groups: usize,
    pub ties_released: usize,
    /// |Σ fragment masses + ungrouped mass − Σ ρ V₀| / Σ ρ V₀.
    pub mass_relative_error: f64,
    /// `(time, Σ ½ m |v|²)` of the fragments at every window \[s, J\].
    pub kinetic_history: Vec<(f64, f64)>,
}

/// Largest relative mass difference allowed from the mesh to the fragment list.
pub const MASS_TOLERANCE: f64 = 1e-12;

/// Translational kinetic energy of the fragments \[J\].
pub fn fragment_kinetic_energy(f: &Fragments) -> f64 {
    f.fragments
        .iter()
        .map(|f| {
            let v = f.properties.velocity;
            0.5 * f.properties.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
        })
        .sum()
}

fn cut(s: &Solver, options: &Options) -> Result<Fragments, SolverError> {
    s.view()
        .fragments(options)
        .map_err(|e| SolverError::Model(format!("fragments: {e}")))
}

/// The [`Handoff`] criterion followed step by step: the fragments are cut at the end of
/// every window and their kinetic energy compared with the last window's.
#[derive(Debug, Clone, PartialEq)]
pub struct HandoffWatch {
    pub handoff: Handoff,
    /// `(time, Σ ½ m |v|²)` of the fragments at every window so far \[s, J\].
    pub history: Vec<(f64, f64)>,
    /// Fragment count at the same windows.
    pub counts: Vec<usize>,
    /// Time of the next cut \[s\].
    pub next: f64,
}

impl HandoffWatch {
    /// Refuses a window or end time that is not positive and a negative tolerance.
    pub fn new(handoff: Handoff) -> Result<Self, SolverError> {
        if !(handoff.window > 0.0 && handoff.end_time > 0.0 && handoff.tolerance >= 0.0) {
            return Err(SolverError::Model(format!(
                "hand-off: window {} s, end time {} s, tolerance {}: expected window > 0, end time \
                 > 0, tolerance ≥ 0",
                handoff.window, handoff.end_time, handoff.tolerance
            )));
        }
        Ok(Self {
            handoff,
            history: Vec::new(),
            counts: Vec::new(),
            next: handoff.window.min(handoff.end_time),
        })
    }

    /// Called after each step of `s`: at the end of a window, cuts the fragments and says
    /// whether the run hands off now, and why.
    pub fn after_step(
        &mut self,
        s: &Solver,
        options: &Options,
    ) -> Result<Option<HandoffReason>, SolverError> {
        let h = &self.handoff;
        if s.time < self.next && s.time < h.end_time {
            return Ok(None);
        }
        let f = cut(s, options)?;
        let ke = fragment_kinetic_energy(&f);
        let n = f.fragments.len();
        let settled = self.history.last().is_some_and(|&(since, prev)| {
            let count_change = self.counts.last().map_or(n, |&c| c.abs_diff(n));
            (ke - prev).abs() <= h.tolerance * ke.abs().max(prev.abs())
                && count_change as f64 <= h.tolerance * n as f64
                && last_release(s) <= since
                && eroded_mass_since(s, since)
                    <= h.tolerance * s.domain.element_mass.iter().sum::<f64>()
        });
        self.history.push((s.time, ke));
        self.counts.push(n);
        if settled && s.time >= h.min_time {
            return Ok(Some(HandoffReason::KineticEnergySettled));
        }
        if s.time >= h.end_time {
            return Ok(Some(HandoffReason::EndTime));
        }
        self.next += h.window;
        Ok(None)
    }
}

/// The latest time a tie group released \[s\] (`-∞` if none has).
pub fn last_release(s: &Solver) -> f64 {
    s.ties()
        .into_iter()
        .flat_map(|t| t.release_time.iter().copied().filter(|t| t.is_finite()))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Mass of the elements eroded after `since` \[kg\].
pub fn eroded_mass_since(s: &Solver, since: f64) -> f64 {
    let d = &s.domain;
    d.alive
        .iter()
        .zip(&d.erosion_time)
        .zip(&d.element_mass)
        .filter(|((&alive, &t), _)| !alive && t.is_finite() && t > since)
        .map(|(_, m)| m)
        .sum()
}

/// Runs the structure under its loads until a [`Handoff`] criterion fires and returns its
/// fragments (thesis §5.3 definition, `options`): [`assemble`] then [`run_to_handoff`].
pub fn break_up(
    structure: Structure,
    loads: Vec<FaceLoad>,
    controls: Controls,
    handoff: &Handoff,
    options: &Options,
) -> Result<BreakupOutcome, SolverError> {
    HandoffWatch::new(*handoff)?;
    let s = assemble(structure, loads, controls)?;
    run_to_handoff(s, handoff, options)
}

/// The solver of a break-up before its first step: the mesh (un-merged and tied when the
/// structure asks for ties), materials, erosion, supports, gravity, ground and face loads.
/// A caller may change it (e.g. [`Solver::preload_static`]) before [`run_to_handoff`].
pub fn assemble(
    structure: Structure,
    loads: Vec<FaceLoad>,
    controls: Controls,
) -> Result<Solver, SolverError> {
    let Structure {
        mesh,
        materials,
        part_material,
        erosion,
        tie_release_strain,
        supports,
        gravity,
        ground,
    } = structure;
    let mesh = match tie_release_strain {
        Some(_) => unmerge(&mesh).0,
        None => mesh,
    };
    let mut s = Solver::new(&mesh, materials, &part_material, controls)?;
    for (m, c) in erosion {
        if m >= s.erosion.len() {
            return Err(SolverError::Model(format!(
                "erosion for material {m}: only {} materials",
                s.erosion.len()
            )));
        }
        s.set_erosion(m, c);
    }
    for (set, dofs) in &supports {
        let nodes = mesh
            .node_sets
            .get(set)
            .ok_or_else(|| SolverError::Model(format!("support on unknown node set '{set}'")))?;
        s.fix(nodes, *dofs);
    }
    s.set_gravity(gravity);
    if let Some(g) = ground {
        s.set_ground(g);
    }
    if let Some(eps) = tie_release_strain {
        let all: Vec<u32> = (0..mesh.nodes.len() as u32).collect();
        s.tie_coincident_nodes(&all, eps, None);
    }
    for l in loads {
        let mut segments = Vec::with_capacity(l.faces.len());
        let mut owners = Vec::with_capacity(l.faces.len());
        for &(e, k) in &l.faces {
            let conn = mesh.elements.get(e as usize).ok_or_else(|| {
                SolverError::Model(format!("load on element index {e}: out of range"))
            })?;
            let f = HEX_FACES.get(k).ok_or_else(|| {
                SolverError::Model(format!("load on face {k} of element {e}: faces are 0–5"))
            })?;
            segments.push([conn[f[0]], conn[f[1]], conn[f[2]], conn[f[3]]]);
            owners.push(e);
        }
        s.add_pressure_on_faces(segments, owners, l.load);
    }
    s.timing = false;
    Ok(s)
}

/// Steps `s` until a [`Handoff`] criterion fires, then cuts its fragments and checks the mass
/// from the mesh to the fragment list (to [`MASS_TOLERANCE`]) and that every fragment has a
/// positive mass.
pub fn run_to_handoff(
    s: Solver,
    handoff: &Handoff,
    options: &Options,
) -> Result<BreakupOutcome, SolverError> {
    run_to_handoff_observed(s, handoff, options, |_| {})
}

/// [`run_to_handoff`], calling `observe` after every step (to follow a quantity the run does
/// not book, e.g. the impulse of a load).
pub fn run_to_handoff_observed(
    mut s: Solver,
    handoff: &Handoff,
    options: &Options,
    mut observe: impl FnMut(&Solver),
) -> Result<BreakupOutcome, SolverError> {
    let mut watch = HandoffWatch::new(*handoff)?;
    let reason = loop {
        s.step()?;
        observe(&s);
        if let Some(reason) = watch.after_step(&s, options)? {
            break reason;
        }
    };
    let fragments = cut(&s, options)?;
    let mesh_mass: f64 = s.domain.element_mass.iter().sum();
    let listed: f64 = fragments
        .fragments
        .iter()
        .map(|f| f.properties.mass)
        .sum::<f64>()
        + fragments.ungrouped_mass;
    let mass_relative_error = (listed - mesh_mass).abs() / mesh_mass;
    if mass_relative_error.is_nan() || mass_relative_error > MASS_TOLERANCE {
        return Err(SolverError::Model(format!(
            "fragment masses sum to {listed} kg, the mesh has {mesh_mass} kg (relative \
             difference {mass_relative_error:e} > {MASS_TOLERANCE:e})"
        )));
    }
    if let Some(f) = fragments
        .fragments
        .iter()
        .find(|f| !(f.properties.mass > 0.0 && f.properties.mass.is_finite()))
    {
        return Err(SolverError::Model(format!(
            "fragment {} has mass {} kg",
            f.id, f.properties.mass
        )));
    }
    Ok(BreakupOutcome {
        reason,
        time: s.time,
        cycles: s.cycle,
        energy: s.energy,
        eroded_elements: s.domain.alive.iter().filter(|a| !**a).count(),
        eroded_by_cause: std::array::from_fn(|k| {
            let cause = Some(ErosionCause::ALL[k]);
            s.domain
                .erosion_cause
                .iter()
                .filter(|&&c| c == cause)
                .count()
        }),
        tie_groups: s.ties().map_or(0, |t| t.group_count()),
        ties_released: s.ties().map_or(0, |t| t.group_count() - t.active_count()),
        mass_relative_error,
        kinetic_history: watch.history,
        fragments,
    })
}
