//! The blast load of `debris run`: the empirical tier's [`MagazineLoad`] (Kingery–Bulmash
//! reflected shock of every charge on each inner segment that faces it, then the Weibull
//! quasi-static gas pressure vented through the door and the eroded area;
//! `docs/theory/blast.md`) on the magazine's inner surface, through the solver's
//! `PressureLoad` interface; with the crack area of the walls ([`CrackVent`]) venting too.

use crate::crack_vent::CrackVent;
use crate::euler_load::Setup;
use crate::scene::Charge;
use debris_blast::{Burst, MagazineLoad};
use debris_solver::fsi::Coupling;
use debris_solver::{PressureLoad, Segments};
use std::sync::Arc;

/// How a run's structure is loaded.
#[derive(Debug)]
pub enum Loading {
    /// The `[pulse]` of a slab (no state of its own).
    Pulse,
    /// The empirical tier on a magazine's inner surface.
    Empirical(Blast),
    /// The euler tier: the structure coupled to a fluid grid.
    Euler(Box<Coupling>, Setup),
}

/// The load, shared between the solver that calls it and the run that checkpoints its gas
/// and measures the walls' crack area before every step (none: cracks do not vent).
#[derive(Debug, Clone)]
pub struct Blast(pub Arc<MagazineLoad>, pub Option<Arc<CrackVent>>);

impl Blast {
    /// Measures the crack area at the coordinates `x` with the elements' `alive` flags and
    /// hands it to the load for the next step; returns it \[m²\] (0 without crack venting).
    pub fn update_cracks(&self, x: &[[f64; 3]], alive: &[bool]) -> f64 {
        let Some(vent) = &self.1 else { return 0.0 };
        let area = vent.area(x, alive);
        self.0.set_crack_area(area);
        area
    }
}

impl PressureLoad for Blast {
    fn pressure(&self, t: f64, segment: usize, centroid: [f64; 3]) -> f64 {
        self.0.pressure(t, segment, centroid)
    }

    fn pressures(&self, segments: &Segments, out: &mut [f64]) {
        self.0.pressures(segments, out)
    }

    fn forces(&self, segments: &Segments, out: &mut [[f64; 3]]) -> bool {
        self.0.forces(segments, out)
    }
}

/// Centroid (mean of the four nodes) and area vector `½ (x₃ − x₁) × (x₄ − x₂)` of each
/// segment \[m, m²\] (the definitions of `debris_solver::loads::apply`).
pub fn geometry(x: &[[f64; 3]], segments: &[[u32; 4]]) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    segments
        .iter()
        .map(|s| {
            let p = s.map(|n| x[n as usize]);
            let c = std::array::from_fn(|i| 0.25 * (p[0][i] + p[1][i] + p[2][i] + p[3][i]));
            let (d1, d2) = (
                std::array::from_fn::<f64, 3, _>(|i| p[2][i] - p[0][i]),
                std::array::from_fn::<f64, 3, _>(|i| p[3][i] - p[1][i]),
            );
            let a = [
                0.5 * (d1[1] * d2[2] - d1[2] * d2[1]),
                0.5 * (d1[2] * d2[0] - d1[0] * d2[2]),
                0.5 * (d1[0] * d2[1] - d1[1] * d2[0]),
            ];
            (c, a)
        })
        .unzip()
}

/// The magazine load of `charges` (full model; each a surface burst, the stacks stand on the
/// floor) in `free_volume` m³ with `door_area` m² open, prepared on the segments `segments`
/// of the coordinates `x`; `half`: the segments are the y ≥ 0 half of a mirrored model;
/// `cracks`: the crack area that vents too.
pub fn magazine(
    charges: &[Charge],
    free_volume: f64,
    door_area: f64,
    half: bool,
    x: &[[f64; 3]],
    segments: &[[u32; 4]],
    cracks: Option<CrackVent>,
) -> Result<Blast, String> {
    let charges = charges
        .iter()
        .map(|c| debris_blast::Charge {
            position: c.position,
            mass: c.mass,
            burst: Burst::Surface,
        })
        .collect();
    let mut load = MagazineLoad::new(charges, free_volume, door_area).map_err(|e| e.to_string())?;
    if half {
        load = load.mirrored();
    }
    let (centroids, area_vectors) = geometry(x, segments);
    let n = segments.len();
    load.prepare(&Segments {
        time: 0.0,
        centroids: &centroids,
        area_vectors: &area_vectors,
        velocities: &vec![[0.0; 3]; n],
        alive: &vec![true; n],
    });
    Ok(Blast(Arc::new(load), cracks.map(Arc::new)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_of_a_unit_square_facing_up() {
        let x = [
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [0.0, 1.0, 1.0],
        ];
        let (c, a) = geometry(&x, &[[0, 1, 2, 3]]);
        assert_eq!(c[0], [0.5, 0.5, 1.0]);
        assert_eq!(a[0], [0.0, 0.0, 1.0]);
    }
}
