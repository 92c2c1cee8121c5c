//! The fluid's load on the structure's segments, as a [`PressureLoad`] the solver's load
//! stage evaluates: a force per segment ([`PressureLoad::forces`]), the wall impulses of the
//! fluid along the grid's axes spread over the coming structure steps, and no pressure. The
//! coupling driver sets the forces between steps; the load records the area vectors and
//! liveness the solver used, so that the driver books the impulse actually applied.

use crate::loads::{PressureLoad, Segments};
use std::sync::{Arc, Mutex, MutexGuard};

/// What the driver and the load share.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Shared {
    /// Force on each segment for the coming structure step \[N\].
    pub force: Vec<[f64; 3]>,
    /// The area vectors the last load evaluation used \[m²\].
    pub area: Vec<[f64; 3]>,
    /// Whether the owner of each segment was alive at the last load evaluation.
    pub alive: Vec<bool>,
}

impl Shared {
    /// Sized for `n` segments, unloaded.
    pub fn resize(&mut self, n: usize) {
        self.force.clear();
        self.force.resize(n, [0.0; 3]);
        self.area.clear();
        self.area.resize(n, [0.0; 3]);
        self.alive.clear();
        self.alive.resize(n, false);
    }
}

/// The coupling's load on the structure.
#[derive(Debug, Clone, Default)]
pub struct FluidLoad(pub Arc<Mutex<Shared>>);

impl FluidLoad {
    /// The shared state (a poisoned lock still holds valid numbers: plain values only).
    pub fn lock(&self) -> MutexGuard<'_, Shared> {
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl PressureLoad for FluidLoad {
    fn pressure(&self, _t: f64, _segment: usize, _centroid: [f64; 3]) -> f64 {
        0.0
    }

    fn pressures(&self, segments: &Segments, out: &mut [f64]) {
        let mut s = self.lock();
        out.fill(0.0);
        s.area.copy_from_slice(segments.area_vectors);
        s.alive.copy_from_slice(segments.alive);
    }

    fn forces(&self, segments: &Segments, out: &mut [[f64; 3]]) -> bool {
        let s = self.lock();
        for (k, o) in out.iter_mut().enumerate() {
            *o = if segments.alive[k] {
                s.force[k]
            } else {
                [0.0; 3]
            };
        }
        true
    }
}
