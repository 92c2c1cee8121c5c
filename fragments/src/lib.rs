//! Fragments from a break-up, as the reference thesis defines them from an LS-DYNA run (§5.3,
//! eqs. 5.3–5.12): un-eroded elements joined across faces whose tied node pairs have not
//! separated by more than d_max, eroded elements grouped by erosion time and initial
//! connectivity; each fragment's mass, volume, centre, velocity, inertia and spin.
//!
//! One implementation, two sources: [`Breakup`] holds only arrays (initial and current node
//! coordinates, node velocities, connectivity, element masses, parts, alive flags, erosion
//! times), filled from an LS-DYNA d3plot by the CLI or from the in-process solver's state.

mod cells;
pub mod element;
pub mod lsdyna;
pub mod output;
mod pools;
pub mod properties;
pub mod soil;
pub mod ties;
mod union_find;

pub use properties::{Average, Properties};
pub use ties::FaceRule;

use rayon::prelude::*;

/// The break-up state at the hand-off time. SI units. Node arrays are indexed by node,
/// element arrays by element.
#[derive(Debug, Clone, Copy)]
pub struct Breakup<'a> {
    /// Node coordinates at t = 0 \[m\].
    pub initial: &'a [[f64; 3]],
    /// Node coordinates at the hand-off time \[m\].
    pub current: &'a [[f64; 3]],
    /// Node velocities at the hand-off time \[m/s\].
    pub velocity: &'a [[f64; 3]],
    /// 8-node connectivity (LS-DYNA order, degenerate forms by repetition), 0-based.
    pub elements: &'a [[u32; 8]],
    /// Element masses \[kg\] (ρ V at t = 0; see [`element::masses`]).
    pub mass: &'a [f64],
    /// Part id of each element.
    pub part: &'a [u32],
    /// Whether each element is still in the model (not eroded) at the hand-off time.
    pub alive: &'a [bool],
    /// Erosion time of each eroded element \[s\], where known.
    pub erosion_time: &'a [Option<f64>],
}

/// The thesis' parameters and our options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// d_max^cpp: separation above which a tied pair counts as split \[m\] (thesis: 2 mm).
    pub dmax: f64,
    pub rule: FaceRule,
    /// Δt^GE: erosion window \[s\] (thesis: 0.1 ms).
    pub dt_group: f64,
    pub average: Average,
    /// Distance within which nodes coincide at t = 0 \[m\]; `None`: 1e-6 of the model size.
    pub tolerance: Option<f64>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            dmax: 2e-3,
            rule: FaceRule::All,
            dt_group: 1e-4,
            average: Average::Mass,
            tolerance: None,
        }
    }
}

/// Which pool a fragment came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pool {
    Uneroded,
    /// Eroded, in the window starting at t_j^GE \[s\].
    Eroded {
        window: f64,
    },
}

/// One fragment.
#[derive(Debug, Clone, PartialEq)]
pub struct Fragment {
    /// 1, 2, … in order: un-eroded by smallest element, then eroded by window and element.
    pub id: u64,
    pub pool: Pool,
    /// Element indices, ascending.
    pub elements: Vec<u32>,
    /// The part holding most of the fragment's mass (smallest id on a tie).
    pub part: u32,
    pub properties: Properties,
}

impl Fragment {
    /// The value the throw takes.
    pub fn to_throw(&self) -> debris_throw::Fragment {
        debris_throw::Fragment {
            id: self.id,
            position: self.properties.centre,
            velocity: self.properties.velocity,
            mass: self.properties.mass,
            volume: self.properties.volume,
            cd: None,
            area: None,
            part: Some(self.part),
        }
    }
}

/// The fragments and the bookkeeping that closes the mass balance.
#[derive(Debug, Clone, PartialEq)]
pub struct Fragments {
    pub fragments: Vec<Fragment>,
    /// Mass of eroded elements without an erosion time (in no group) \[kg\].
    pub ungrouped_mass: f64,
    /// Elements in no fragment (eroded, time unknown).
    pub ungrouped: Vec<u32>,
    /// Σ m_e of the model \[kg\].
    pub model_mass: f64,
    /// Faces tied at t = 0, and those broken among alive neighbours.
    pub faces: usize,
    pub broken_faces: usize,
}

/// An input whose arrays disagree.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BreakupError {
    #[error("{what} has {got} entries, expected {expected}")]
    Length {
        what: &'static str,
        got: usize,
        expected: usize,
    },
    #[error("element {element}: node index {node} out of range ({nodes} nodes)")]
    Node {
        element: usize,
        node: u32,
        nodes: usize,
    },
    #[error("element {element}: mass {mass} is not a finite number ≥ 0")]
    Mass { element: usize, mass: f64 },
    #[error("option {0}")]
    Option(String),
}

impl Breakup<'_> {
    fn check(&self, o: &Options) -> Result<(), BreakupError> {
        let nn = self.initial.len();
        let ne = self.elements.len();
        for (what, got, expected) in [
            ("current", self.current.len(), nn),
            ("velocity", self.velocity.len(), nn),
            ("mass", self.mass.len(), ne),
            ("part", self.part.len(), ne),
            ("alive", self.alive.len(), ne),
            ("erosion_time", self.erosion_time.len(), ne),
        ] {
            if got != expected {
                return Err(BreakupError::Length {
                    what,
                    got,
                    expected,
                });
            }
        }
        for (element, c) in self.elements.iter().enumerate() {
            if let Some(&node) = c.iter().find(|&&n| n as usize >= nn) {
                return Err(BreakupError::Node {
                    element,
                    node,
                    nodes: nn,
                });
            }
        }
        if let Some((element, &mass)) = self
            .mass
            .iter()
            .enumerate()
            .find(|(_, m)| !(m.is_finite() && **m >= 0.0))
        {
            return Err(BreakupError::Mass { element, mass });
        }
        if !(o.dmax.is_finite() && o.dmax >= 0.0) {
            return Err(BreakupError::Option(format!(
                "dmax = {} m: expected a distance ≥ 0",
                o.dmax
            )));
        }
        if !(o.dt_group.is_finite() && o.dt_group >= 0.0) {
            return Err(BreakupError::Option(format!(
                "dt_group = {} s: expected a time ≥ 0",
                o.dt_group
            )));
        }
        if o.tolerance.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
            return Err(BreakupError::Option(
                "tolerance: expected a distance > 0".into(),
            ));
        }
        Ok(())
    }
}

/// Defines the fragments of a break-up (thesis §5.3.2).
pub fn define(b: &Breakup, o: &Options) -> Result<Fragments, BreakupError> {
    b.check(o)?;
    let n = b.elements.len();
    let bounds = ties::bounds(b.initial);
    let tol = o
        .tolerance
        .unwrap_or_else(|| ties::tolerance_within(bounds));
    let site = ties::sites_within(b.initial, tol, bounds, cells::chunks(b.initial.len()));
    let ties = ties::matched(b.elements, &site, |c| ties::Tie {
        a: c.a,
        b: c.b,
        broken: c.broken(b.current, o.dmax, o.rule),
    });
    drop(site);
    // The two pools and the element volumes are independent.
    let ((uneroded, broken_faces), (eroded, volume)) = rayon::join(
        || pools::uneroded(n, b.alive, &ties),
        || {
            rayon::join(
                || pools::eroded(n, b.erosion_time, b.alive, &ties, o.dt_group),
                || {
                    b.elements
                        .par_iter()
                        .map(|c| element::volume(b.initial, c))
                        .collect::<Vec<f64>>()
                },
            )
        },
    );
    let groups: Vec<(Pool, Vec<u32>)> = uneroded
        .into_iter()
        .map(|g| (Pool::Uneroded, g))
        .chain(
            eroded
                .into_iter()
                .map(|(w, g)| (Pool::Eroded { window: w }, g)),
        )
        .collect();
    let fragments: Vec<Fragment> = groups
        .into_par_iter()
        .enumerate()
        .map(|(i, (pool, elements))| {
            let properties = properties::properties(
                &elements, b.elements, b.mass, &volume, b.current, b.velocity, o.average,
            );
            Fragment {
                id: i as u64 + 1,
                pool,
                part: main_part(&elements, b.part, b.mass),
                elements,
                properties,
            }
        })
        .collect();
    let ungrouped: Vec<u32> = (0..n as u32)
        .filter(|&e| !b.alive[e as usize] && b.erosion_time[e as usize].is_none())
        .collect();
    Ok(Fragments {
        ungrouped_mass: ungrouped.iter().fold(0.0, |a, &e| a + b.mass[e as usize]),
        ungrouped,
        model_mass: b.mass.iter().fold(0.0, |a, m| a + m),
        faces: ties.len(),
        broken_faces,
        fragments,
    })
}

/// The part with the largest mass share among `elements` (smallest id on a tie).
fn main_part(elements: &[u32], part: &[u32], mass: &[f64]) -> u32 {
    let mut shares: Vec<(u32, f64)> = Vec::new();
    for &e in elements {
        let p = part[e as usize];
        match shares.iter_mut().find(|s| s.0 == p) {
            Some(s) => s.1 += mass[e as usize],
            None => shares.push((p, mass[e as usize])),
        }
    }
    shares.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    shares.first().map_or(0, |s| s.0)
}

#[cfg(test)]
mod tests;
