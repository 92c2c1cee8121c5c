//! A fragment's properties from its elements (thesis §5.3.2.5): mass (eq. 5.10), volume (eq.
//! 5.9), centre (eq. 5.8 with the displacement of eq. 5.12a), velocity (eq. 5.12b), and, beyond
//! the thesis, its inertia tensor and angular velocity.

use crate::element::centre;
use debris_materials::principal::{principal_direction, principal_values};
use nalgebra::{Matrix3, Vector3};

/// How element values are averaged into the fragment's centre and velocity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Average {
    /// Mass-weighted: the centre of mass and the velocity of the centre of mass (default).
    Mass,
    /// Plain arithmetic mean over the elements, as thesis eqs. 5.8 and 5.12.
    Plain,
}

/// What a fragment is made of and how it moves at the hand-off time.
#[derive(Debug, Clone, PartialEq)]
pub struct Properties {
    /// Σ m_e \[kg\] (eq. 5.10).
    pub mass: f64,
    /// Σ V_e of the initial elements \[m³\] (eq. 5.9).
    pub volume: f64,
    /// Current centre \[m\].
    pub centre: [f64; 3],
    /// Velocity \[m/s\].
    pub velocity: [f64; 3],
    /// Inertia tensor about the centre of mass \[kg m²\]: xx, yy, zz, xy, yz, xz.
    pub inertia: [f64; 6],
    /// Angular velocity \[rad/s\]: ω = I⁺ L, L the angular momentum about the centre of mass.
    pub angular_velocity: [f64; 3],
}

/// Properties of the fragment made of `elements`. Each element's mass is lumped in eighths on
/// its 8 listed nodes for the inertia and the angular momentum (the lumped-mass picture of the
/// explicit solver), so a rigidly spinning fragment gives back its spin exactly.
pub fn properties(
    elements: &[u32],
    conn: &[[u32; 8]],
    mass: &[f64],
    volume: &[f64],
    current: &[[f64; 3]],
    velocity: &[[f64; 3]],
    average: Average,
) -> Properties {
    let mut m = 0.0;
    let mut v = 0.0;
    let mut xm = Vector3::zeros();
    let mut vm = Vector3::zeros();
    let mut xp = Vector3::zeros();
    let mut vp = Vector3::zeros();
    for &e in elements {
        let e = e as usize;
        let me = mass[e];
        m += me;
        v += volume[e];
        let c = Vector3::from(centre(current, &conn[e]));
        let u = Vector3::from(centre(velocity, &conn[e]));
        xm += me * c;
        vm += me * u;
        xp += c;
        vp += u;
    }
    let n = elements.len().max(1) as f64;
    let (xm, vm) = if m > 0.0 {
        (xm / m, vm / m)
    } else {
        (xp / n, vp / n)
    };
    // Σ m_n (|r|² 1 − r rᵀ), accumulated on the six distinct entries (xx, yy, zz, xy, yz,
    // xz) in the operations of the full matrix form: the off-diagonal term 0·|r|² − r_i r_j.
    let mut inertia = [0.0; 6];
    let mut l = Vector3::zeros();
    for &e in elements {
        let e = e as usize;
        let mn = mass[e] / 8.0;
        for &node in &conn[e] {
            let r = Vector3::from(current[node as usize]) - xm;
            let w = Vector3::from(velocity[node as usize]) - vm;
            let d = r.dot(&r);
            let z = 0.0 * d;
            for (i, (a, b)) in [(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)]
                .into_iter()
                .enumerate()
            {
                inertia[i] += mn * (if a == b { d } else { z } - r[a] * r[b]);
            }
            l += mn * r.cross(&w);
        }
    }
    let inertia = Matrix3::new(
        inertia[0], inertia[3], inertia[5], inertia[3], inertia[1], inertia[4], inertia[5],
        inertia[4], inertia[2],
    );
    let omega = pseudo_inverse_apply(&inertia, &l);
    let (centre, velocity) = match average {
        Average::Mass => (xm, vm),
        Average::Plain => (xp / n, vp / n),
    };
    Properties {
        mass: m,
        volume: v,
        centre: centre.into(),
        velocity: velocity.into(),
        inertia: [
            inertia[(0, 0)],
            inertia[(1, 1)],
            inertia[(2, 2)],
            inertia[(0, 1)],
            inertia[(1, 2)],
            inertia[(0, 2)],
        ],
        angular_velocity: omega.into(),
    }
}

/// `I⁺ L`. The principal moments come from the closed form of
/// `debris_materials::principal` (Smith 1961). When the smallest is above 1e-12 of the largest,
/// `I` is inverted by its adjugate (`I⁻¹ = adj I / det I`): no eigenvectors are needed, so a
/// double or triple moment (a cube, a square slab) cannot pair a moment with the wrong axis, as
/// an iterative eigen-decomposition did (nalgebra issue #1109). Otherwise the fragment's nodes
/// are collinear (the smallest moment of point masses is zero only then, and the other two
/// are then equal, `λ₁ ≤ λ₂ + λ₃`): the axis `n` of that moment is a simple root's direction
/// (`principal_direction`), the spin about it is dropped and `I + λ₁ n nᵀ` is inverted on
/// `L − n (n·L)`, which gives `Σ_{k≠axis} q_k (q_k·L) / λ_k`.
fn pseudo_inverse_apply(i: &Matrix3<f64>, l: &Vector3<f64>) -> Vector3<f64> {
    let voigt = [
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(1, 2)],
        i[(0, 2)],
    ];
    let moments = principal_values(&voigt);
    let largest = moments[0];
    if largest.is_nan() || largest <= 0.0 {
        return Vector3::zeros();
    }
    if moments[2] > 1e-12 * largest {
        return adjugate_solve(i, l);
    }
    let Some(axis) = principal_direction(&voigt, moments[2]) else {
        return Vector3::zeros();
    };
    let n = Vector3::from(axis);
    let regular = i + largest * n * n.transpose();
    adjugate_solve(&regular, &(l - n * n.dot(l)))
}

/// `A⁻¹ b` by the adjugate and the determinant (Cramer's rule) for a symmetric 3 × 3 `A`.
fn adjugate_solve(a: &Matrix3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let c = |r: usize, s: usize, t: usize, u: usize| a[(r, s)] * a[(t, u)] - a[(r, u)] * a[(t, s)];
    let adj = Matrix3::new(
        c(1, 1, 2, 2),
        -c(0, 1, 2, 2),
        c(0, 1, 1, 2),
        -c(1, 0, 2, 2),
        c(0, 0, 2, 2),
        -c(0, 0, 1, 2),
        c(1, 0, 2, 1),
        -c(0, 0, 2, 1),
        c(0, 0, 1, 1),
    );
    let det = a[(0, 0)] * adj[(0, 0)] + a[(0, 1)] * adj[(1, 0)] + a[(0, 2)] * adj[(2, 0)];
    adj * b / det
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::volume;

    /// Two unit cubes side by side along x sharing a face (12 nodes), spinning rigidly.
    fn slab() -> (Vec<[f64; 3]>, Vec<[u32; 8]>) {
        let mut x = Vec::new();
        for z in [0.0, 1.0] {
            for y in [0.0, 1.0] {
                for xx in [0.0, 1.0, 2.0] {
                    x.push([xx, y, z]);
                }
            }
        }
        // Node index = ix + 3 iy + 6 iz.
        let id = |ix: u32, iy: u32, iz: u32| ix + 3 * iy + 6 * iz;
        let hex = |i: u32| {
            [
                id(i, 0, 0),
                id(i + 1, 0, 0),
                id(i + 1, 1, 0),
                id(i, 1, 0),
                id(i, 0, 1),
                id(i + 1, 0, 1),
                id(i + 1, 1, 1),
                id(i, 1, 1),
            ]
        };
        (x, vec![hex(0), hex(1)])
    }

    /// The velocities `ω × x` of a rigid spin about the origin \[m/s\].
    fn rigid(w: [f64; 3], x: &[[f64; 3]]) -> Vec<[f64; 3]> {
        x.iter()
            .map(|p| {
                [
                    w[1] * p[2] - w[2] * p[1],
                    w[2] * p[0] - w[0] * p[2],
                    w[0] * p[1] - w[1] * p[0],
                ]
            })
            .collect()
    }

    #[test]
    fn a_rigid_motion_gives_back_its_translation_and_spin() {
        let (x, e) = slab();
        let w = [0.3, -1.2, 2.5];
        let v0 = [4.0, -1.0, 7.0];
        let c = [1.0, 0.5, 0.5];
        let r: Vec<[f64; 3]> = x
            .iter()
            .map(|p| [p[0] - c[0], p[1] - c[1], p[2] - c[2]])
            .collect();
        let vel: Vec<[f64; 3]> = rigid(w, &r)
            .into_iter()
            .map(|u| [v0[0] + u[0], v0[1] + u[1], v0[2] + u[2]])
            .collect();
        let vols: Vec<f64> = e.iter().map(|c| volume(&x, c)).collect();
        let p = properties(&[0, 1], &e, &[2.0, 2.0], &vols, &x, &vel, Average::Mass);
        assert_eq!(p.mass, 4.0);
        assert!((p.volume - 2.0).abs() < 1e-14);
        for k in 0..3 {
            assert!((p.centre[k] - c[k]).abs() < 1e-14);
            assert!((p.velocity[k] - v0[k]).abs() < 1e-13);
            assert!(
                (p.angular_velocity[k] - w[k]).abs() < 1e-12,
                "{:?}",
                p.angular_velocity
            );
        }
        // Lumped inertia of 16 point masses of 0.25 kg at the listed nodes: Izz = Σ m (x²+y²)
        // about the centre; every node is at |x − 1| ∈ {0, 1}, |y − 0.5| = 0.5.
        // Element 0 nodes at x ∈ {0, 1}, element 1 at x ∈ {1, 2}: 8 nodes at |dx| = 1, 8 at 0.
        let izz = 0.25 * (8.0 * 1.0 + 16.0 * 0.25);
        assert!((p.inertia[2] - izz).abs() < 1e-13);
    }

    #[test]
    fn the_spin_of_a_rotated_slab_with_a_double_principal_moment() {
        // The slab's lumped inertia has a double principal moment (Iyy = Izz); turned by
        // pseudo-random rotations, a rigid spin must still come back exactly.
        let (x0, e) = slab();
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..200 {
            let q = [next(), next(), next(), next()];
            let nq = q.iter().map(|a| a * a).sum::<f64>().sqrt();
            let [a, b, c, d] = q.map(|v| v / nq);
            let r = [
                [
                    1.0 - 2.0 * (c * c + d * d),
                    2.0 * (b * c - a * d),
                    2.0 * (b * d + a * c),
                ],
                [
                    2.0 * (b * c + a * d),
                    1.0 - 2.0 * (b * b + d * d),
                    2.0 * (c * d - a * b),
                ],
                [
                    2.0 * (b * d - a * c),
                    2.0 * (c * d + a * b),
                    1.0 - 2.0 * (b * b + c * c),
                ],
            ];
            let x: Vec<[f64; 3]> = x0
                .iter()
                .map(|p| std::array::from_fn(|i| (0..3).map(|k| r[i][k] * p[k]).sum()))
                .collect();
            let w = [2.0 * next(), 2.0 * next(), 2.0 * next()];
            let vel = rigid(w, &x);
            let vols: Vec<f64> = e.iter().map(|c| volume(&x, c)).collect();
            let p = properties(&[0, 1], &e, &[2.0, 2.0], &vols, &x, &vel, Average::Mass);
            for k in 0..3 {
                assert!(
                    (p.angular_velocity[k] - w[k]).abs() < 1e-12,
                    "{:?} vs {w:?}",
                    p.angular_velocity
                );
            }
        }
    }

    #[test]
    fn a_rod_of_collinear_nodes_keeps_the_spin_across_its_axis_and_drops_the_one_about_it() {
        // One element collapsed onto a line along (1, 2, 2)/3 (8 distinct nodes), spinning
        // rigidly with ω about the origin: the spin about the rod's axis leaves no trace in
        // the velocities, so ω⁺ is ω minus its axial part.
        let axis = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
        let x: Vec<[f64; 3]> = (0..8).map(|k| axis.map(|a| a * (k as f64 - 3.5))).collect();
        let w = [0.7, -1.1, 0.4];
        let vel = rigid(w, &x);
        let e = [[0, 1, 2, 3, 4, 5, 6, 7]];
        let p = properties(&[0], &e, &[8.0], &[0.0], &x, &vel, Average::Mass);
        let along: f64 = (0..3).map(|k| w[k] * axis[k]).sum();
        for k in 0..3 {
            let want = w[k] - along * axis[k];
            assert!(
                (p.angular_velocity[k] - want).abs() < 1e-12,
                "{:?} vs {want}",
                p.angular_velocity
            );
        }
    }

    #[test]
    fn plain_and_mass_weighted_averages_differ_as_eqs_5_8_and_5_12_say() {
        let (x, e) = slab();
        let vel: Vec<[f64; 3]> = x.iter().map(|p| [p[0], 0.0, 0.0]).collect();
        let vols = [1.0, 1.0];
        // Masses 1 and 3: centres 0.5 and 1.5, centre velocities 0.5 and 1.5.
        let m = properties(&[0, 1], &e, &[1.0, 3.0], &vols, &x, &vel, Average::Mass);
        let p = properties(&[0, 1], &e, &[1.0, 3.0], &vols, &x, &vel, Average::Plain);
        assert!((m.centre[0] - 1.25).abs() < 1e-15 && (m.velocity[0] - 1.25).abs() < 1e-15);
        assert!((p.centre[0] - 1.0).abs() < 1e-15 && (p.velocity[0] - 1.0).abs() < 1e-15);
        assert_eq!(m.mass, 4.0);
    }
}
