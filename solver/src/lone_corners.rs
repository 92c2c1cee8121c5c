//! The corners of an element whose node carries only that element's mass, and the critical
//! length they impose.
//!
//! LS-DYNA's solid-element step `Δt = L / c` with `L = V / A_max` is the highest frequency of a
//! *continuum* of elements: a node shared by its neighbours (or tied to their copies) moves
//! against the stiffness and the mass of all of them. A node that belongs to one element only
//! (a free corner of a shared-node mesh, or the copy of a released tie group of the thesis'
//! own-node representation, §5.2.2) carries the element's eighth `ρ V / 8`, and an element
//! with many such corners has a breathing mode the continuum estimate does not bound. For a
//! free cube of edge `h` the uniform-strain hexahedron (one-point quadrature) breathes at
//! `ω² = 12 K / (ρ h²)`, so its critical step `2/ω = h / √(3K/ρ)` is the continuum's
//! `h / c = h / √((K + 4G/3)/ρ)` times `√((K + 4G/3) / 3K)`, below 1 for every ν > 0: 0.82 at
//! ν = 0.2, 0.62 at ν = 0.45, 0.58 as `G/K → 0` (crushed concrete on the steep part of its
//! compaction curve). At `time_step_scale = 0.67` such an element is unstable
//! (`docs/theory/hex.md`, "Critical step of elements on their own nodes").
//!
//! The bound used instead comes from the Rayleigh quotient of the element with its other
//! corners and every held dof (fixed, prescribed) kept still; `𝓛_i` are the lone corners free
//! along axis `i`, `u_Ii` their displacements, `∇u = Σ_i Σ_{I∈𝓛_i} u_Ii e_i ⊗ b_I / V`:
//!
//! ```text
//! u·K_e u = V (λ (tr ε)² + 2μ ε:ε),   (tr ε)² ≤ |u|² S_tr / V²,   ε:ε ≤ |∇u|² ≤ |u|² max_i λ_max(M_i) / V²
//! S_tr = Σ_i Σ_{I∈𝓛_i} b_Ii²,   M_i = Σ_{I∈𝓛_i} b_I b_Iᵀ       (Cauchy–Schwarz; the Gram matrix of the b_I)
//! ω² ≤ 8 c² max(S_tr, max_i λ_max(M_i)) / V²,   c² = (λ + 2μ)/ρ   ⇒   L_lone = V / √(2 max(…))
//! ```
//!
//! with the corner masses `ρV/8` (the eigenvalue bound of Flanagan & Belytschko 1981,
//! IJNME 17:679, §5, restricted to the lone corners and split into its volumetric and
//! deviatoric parts). For the free cube `S_tr = 3h⁴/2 ≥ λ_max(M) = h⁴/2` and `L_lone = h/√3`,
//! exact as `G → 0`; four lone corners on one face give `h √(2/3)`; a cube free along z only
//! (a column in uniaxial strain) gives `h`, the continuum's; one or two lone corners give
//! more than `V/A_max`. The element's critical length is the smaller of the two. The bulk
//! viscosity damps the same volumetric motion, and its term in the step is amplified likewise
//! ([`crate::viscosity::BulkViscosity::critical_step_lone`]).

use crate::boundary::Boundary;
use crate::domain::Domain;
use crate::hex::{characteristic_length, gradient, Nodal};
use crate::solver::Solver;
use crate::viscosity::BulkViscosity;
use debris_materials::principal::principal_values;

impl Solver {
    /// Recomputes the masks when supports or ties changed since the last step.
    pub(crate) fn refresh_lone_corners(&mut self) {
        if !self.lone_stale {
            return;
        }
        let (b, p) = (&self.boundary, &self.prescribed_of);
        let ties = self.ties.as_ref();
        self.domain.lone_corners = masks(
            &self.domain,
            |n| ties.is_some_and(|t| t.holds(n)),
            |n| free_dofs(b, p, n),
        );
        self.lone_stale = false;
    }

    /// The tie-release stage: releases the failing groups (`TiedNodes::release`) and marks
    /// their copies as lone corners. Returns how many groups released.
    pub(crate) fn release_ties(&mut self) -> usize {
        let Some(t) = self.ties.as_mut() else {
            return 0;
        };
        let groups = t.release(&self.domain, self.time);
        let (b, p) = (&self.boundary, &self.prescribed_of);
        let nodes = groups.iter().map(|&g| t.group_nodes(g));
        let bv = self.controls.bulk_viscosity;
        release(&mut self.domain, nodes, |n| free_dofs(b, p, n), &bv);
        groups.len()
    }
}

/// The dofs of node `n` neither fixed nor prescribed (bits x = 1, y = 2, z = 4).
fn free_dofs(b: &Boundary, prescribed_of: &[u32], n: usize) -> u8 {
    let prescribed = match prescribed_of[n] {
        u32::MAX => 0,
        k => b.prescribed[k as usize].dofs.0,
    };
    7 & !(b.fixed[n].0 | prescribed)
}

/// Per element and axis, the bit mask of its lone corners (bit `k` for corner `k`) whose dof
/// along that axis is free: nodes used by no other element, not `tied`, and `free_dofs(n)`
/// (bits x = 1, y = 2, z = 4) not fixed or prescribed. A held dof has no mode to bound.
pub(crate) fn masks(
    d: &Domain,
    tied: impl Fn(usize) -> bool,
    free_dofs: impl Fn(usize) -> u8,
) -> Vec<[u8; 3]> {
    let mut out = vec![[0u8; 3]; d.element_count()];
    for n in 0..d.node_count() {
        if let Some(c) = lone_corner(d, n) {
            if !tied(n) {
                mark(&mut out[c / 8], c % 8, free_dofs(n));
            }
        }
    }
    out
}

/// Marks the corners of the released tie groups' `nodes` that have become lone, and
/// recomputes the critical steps of their elements at once (the element pass's step with the
/// new masks, from the same geometry, sound speed and rate), so that the step chosen after
/// the release stage already bounds the freed modes. Each element is recomputed once, so the
/// bits do not depend on the order of the groups or of their nodes.
pub(crate) fn release<'a>(
    d: &mut Domain,
    groups: impl Iterator<Item = &'a [u32]>,
    free_dofs: impl Fn(usize) -> u8,
    bv: &BulkViscosity,
) {
    let mut touched: Vec<(usize, [u8; 3])> = Vec::new();
    for nodes in groups {
        for &n in nodes {
            let Some(c) = lone_corner(d, n as usize) else {
                continue;
            };
            let e = c / 8;
            touched.push((e, d.lone_corners[e]));
            mark(&mut d.lone_corners[e], c % 8, free_dofs(n as usize));
        }
    }
    touched.sort_by_key(|t| t.0);
    touched.dedup_by_key(|t| t.0);
    for (e, old) in touched {
        let new = d.lone_corners[e];
        if new == old || !d.alive[e] || !d.element_dt[e].is_finite() {
            continue;
        }
        let x: Nodal = std::array::from_fn(|k| d.x[d.conn[e][k] as usize]);
        let (b, vol) = gradient(&x);
        if vol > 0.0 {
            let l = characteristic_length(&x, vol);
            let ll = lengths(&b, vol, new);
            let (c, rate) = (d.sound_speed[e], d.vol_rate[e]);
            let dt = bv.critical_step_lone(l.min(ll.all), vol.cbrt(), ll.volumetric, c, rate);
            d.element_dt[e] = d.element_dt[e].min(dt);
        }
    }
}

/// Sets corner `k`'s bit in the masks of the axes free in `dofs`.
fn mark(mask: &mut [u8; 3], k: usize, dofs: u8) {
    for (axis, m) in mask.iter_mut().enumerate() {
        if dofs & (1 << axis) != 0 {
            *m |= 1 << k;
        }
    }
}

/// The one corner `8 e + k` of node `n` when no other element uses it.
fn lone_corner(d: &Domain, n: usize) -> Option<usize> {
    let (a, b) = (d.corner_start[n] as usize, d.corner_start[n + 1] as usize);
    (b == a + 1).then(|| d.corners[a] as usize)
}

/// The critical lengths of an element's lone corners (module doc) \[m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LoneLengths {
    /// `L_lone = V / √(2 max(S_tr, max_i λ_max(M_i)))`.
    pub all: f64,
    /// Its volumetric part `L_tr = V / √(2 S_tr)`, which bounds the bulk viscosity's damping
    /// rate ([`crate::viscosity::BulkViscosity::critical_step_lone`]).
    pub volumetric: f64,
}

/// The lone lengths over the corners free along each axis; infinite when no corner is. `b`
/// is the volume gradient `∂V/∂x_I` of [`crate::hex::gradient`].
#[inline]
pub(crate) fn lengths(b: &Nodal, volume: f64, masks: [u8; 3]) -> LoneLengths {
    let mut s_tr = 0.0;
    let mut gram: f64 = 0.0;
    // With one mask on all three axes every `M_i` is the same positive semi-definite `M`, and
    // `S_tr = tr M ≥ λ_max(M)`: the eigenvalues cannot raise the bound (every free element
    // without supports takes this branch).
    if masks[0] == masks[1] && masks[1] == masks[2] {
        let mask = masks[0];
        for (k, bk) in b.iter().enumerate() {
            if mask & (1 << k) != 0 {
                s_tr += bk[0] * bk[0] + bk[1] * bk[1] + bk[2] * bk[2];
            }
        }
        let l = len_of(volume, s_tr);
        return LoneLengths {
            all: l,
            volumetric: l,
        };
    }
    for (axis, mask) in masks.into_iter().enumerate() {
        if mask == 0 {
            continue;
        }
        let mut m = [0.0; 6];
        for (k, bk) in b.iter().enumerate() {
            if mask & (1 << k) != 0 {
                s_tr += bk[axis] * bk[axis];
                m[0] += bk[0] * bk[0];
                m[1] += bk[1] * bk[1];
                m[2] += bk[2] * bk[2];
                m[3] += bk[0] * bk[1];
                m[4] += bk[1] * bk[2];
                m[5] += bk[2] * bk[0];
            }
        }
        gram = gram.max(principal_values(&m)[0]);
    }
    LoneLengths {
        all: len_of(volume, s_tr.max(gram)),
        volumetric: len_of(volume, s_tr),
    }
}

/// `V / √(2 s)`, infinite when `s` is not positive \[m\].
#[inline]
fn len_of(volume: f64, s: f64) -> f64 {
    if s > 0.0 {
        volume / (2.0 * s).sqrt()
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hex::tests::{cube, distorted};

    /// The free cube's length is `h/√3` (its breathing mode `ω² = 12K/ρh²` at G = 0); a
    /// face of lone corners gives `h √(2/3)`; free along one axis only, `h`; no free dof, no
    /// bound.
    #[test]
    fn free_cube_and_one_lone_face() {
        let h = 0.04;
        let (b, v) = gradient(&cube(h));
        assert!((lengths(&b, v, [0xff; 3]).all - h / 3f64.sqrt()).abs() < 1e-15);
        assert!((lengths(&b, v, [0xf0; 3]).all - h * (2.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(lengths(&b, v, [0; 3]).all, f64::INFINITY);
        // Free along z only (uniaxial strain): the continuum's h.
        assert!((lengths(&b, v, [0, 0, 0xff]).all - h).abs() < 1e-15);
    }

    /// One mask on all three axes takes the short branch; the Gram eigenvalues it skips do
    /// not raise the bound (`λ_max(M) ≤ tr M`) on a distorted element, for any mask.
    #[test]
    fn equal_masks_need_no_eigenvalues() {
        let (b, v) = gradient(&distorted());
        for mask in 1..=255u8 {
            let mut m = [0.0; 6];
            let mut tr = 0.0;
            for (k, bk) in b.iter().enumerate() {
                if mask & (1 << k) != 0 {
                    m[0] += bk[0] * bk[0];
                    m[1] += bk[1] * bk[1];
                    m[2] += bk[2] * bk[2];
                    m[3] += bk[0] * bk[1];
                    m[4] += bk[1] * bk[2];
                    m[5] += bk[2] * bk[0];
                    tr += bk[0] * bk[0] + bk[1] * bk[1] + bk[2] * bk[2];
                }
            }
            assert!(principal_values(&m)[0] <= tr * (1.0 + 1e-15));
            let want = v / (2.0 * tr).sqrt();
            let got = lengths(&b, v, [mask; 3]);
            assert!((got.all - want).abs() <= 1e-15 * want, "{mask:#x}");
            assert_eq!(got.all, got.volumetric);
        }
    }
}
