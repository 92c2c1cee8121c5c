//! The structure seen by the fluid grid: a staircase of solid cells, the wall faces between
//! solid and fluid cells, and the element face (segment) each wall face loads.
//!
//! The staircase follows the structure: it is built from the nodal positions at its last
//! rebuild (the coupling driver rebuilds it when a node has moved a fraction of a cell, or an
//! owning element eroded). A cell is solid when its centre lies inside a live element — on the
//! inner side of the element's six face planes, each through the face's centroid with the
//! normal `(x₂ − x₀) × (x₃ − x₁)` of its diagonals (exact for parallelepipeds, and for any hex
//! whose faces are planar; a warped face is replaced by that plane) — or when it holds the
//! centroid of a live element that covers no cell centre (a wall thinner than a cell stays
//! closed). The lowest element index wins a cell claimed by several.

use crate::domain::Domain;
use crate::euler::Grid;
use debris_meshes::box_mesh::HEX_FACES;
use std::collections::BTreeMap;

/// No element.
pub const NONE: u32 = u32::MAX;

/// A face between a fluid cell and a solid cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallFace {
    /// The grid axis normal to the face.
    pub axis: usize,
    /// The cell on the face's high side (the face is its low face along `axis`).
    pub cell: usize,
    /// The solid cell of the two.
    pub solid: usize,
    /// Index of the loaded segment.
    pub segment: usize,
}

/// The staircase of a structure in a grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Staircase {
    /// Per cell: the element occupying it, or [`NONE`].
    pub owner: Vec<u32>,
    pub faces: Vec<WallFace>,
    /// The loaded element faces, outward-oriented node quadruples.
    pub segments: Vec<[u32; 4]>,
    /// `(element, local face)` of each segment.
    pub keys: Vec<(u32, u8)>,
    /// The elements that own a cell, ascending.
    pub elements: Vec<u32>,
}

impl Staircase {
    /// The staircase of the live elements of `d` in `grid`, their nodes at `x` \[m\].
    pub fn new(grid: &Grid, d: &Domain, x: &[[f64; 3]]) -> Self {
        let n = grid.len();
        let [nx, ny, _] = grid.shape();
        let mut owner = vec![NONE; n];
        let centres: Vec<Vec<f64>> = (0..3)
            .map(|a| {
                (0..grid.axes[a].cells())
                    .map(|i| grid.axes[a].centre(i))
                    .collect()
            })
            .collect();
        for (e, nodes) in d.conn.iter().enumerate() {
            if !d.alive[e] {
                continue;
            }
            let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            let mut centroid = [0.0; 3];
            for &k in nodes {
                let x = x[k as usize];
                for a in 0..3 {
                    lo[a] = lo[a].min(x[a]);
                    hi[a] = hi[a].max(x[a]);
                    centroid[a] += 0.125 * x[a];
                }
            }
            let planes = face_planes(nodes, x);
            let range: [(usize, usize); 3] = std::array::from_fn(|a| {
                let c = &centres[a];
                (
                    c.partition_point(|&x| x < lo[a]),
                    c.partition_point(|&x| x <= hi[a]),
                )
            });
            let mut covered = false;
            for k in range[2].0..range[2].1 {
                for j in range[1].0..range[1].1 {
                    for i in range[0].0..range[0].1 {
                        let p = [centres[0][i], centres[1][j], centres[2][k]];
                        if !inside(&planes, &p) {
                            continue;
                        }
                        let c = grid.index(i, j, k);
                        if owner[c] == NONE {
                            owner[c] = e as u32;
                        }
                        covered = true;
                    }
                }
            }
            if !covered {
                let ijk: Option<Vec<usize>> =
                    (0..3).map(|a| grid.axes[a].locate(centroid[a])).collect();
                if let Some(ijk) = ijk {
                    let c = grid.index(ijk[0], ijk[1], ijk[2]);
                    if owner[c] == NONE {
                        owner[c] = e as u32;
                    }
                }
            }
        }
        let stride = [1, nx, nx * ny];
        let mut faces = Vec::new();
        let mut segments = Vec::new();
        let mut keys = Vec::new();
        let mut index: BTreeMap<(u32, u8), usize> = BTreeMap::new();
        for c in 0..n {
            let ijk = grid.ijk(c);
            for a in 0..3 {
                if ijk[a] == 0 {
                    continue;
                }
                let below = c - stride[a];
                let (sc, sb) = (owner[c] != NONE, owner[below] != NONE);
                if sc == sb {
                    continue;
                }
                let (solid, direction) = if sc { (c, -1.0) } else { (below, 1.0) };
                let e = owner[solid];
                let f = facing(d, x, e as usize, a, direction);
                let segment = *index.entry((e, f as u8)).or_insert_with(|| {
                    let nodes = d.conn[e as usize];
                    segments.push(HEX_FACES[f].map(|l| nodes[l]));
                    keys.push((e, f as u8));
                    segments.len() - 1
                });
                faces.push(WallFace {
                    axis: a,
                    cell: c,
                    solid,
                    segment,
                });
            }
        }
        let mut elements: Vec<u32> = owner.iter().copied().filter(|&e| e != NONE).collect();
        elements.sort_unstable();
        elements.dedup();
        Self {
            owner,
            faces,
            segments,
            keys,
            elements,
        }
    }
}

/// The six face planes of the hexahedron `nodes` at `x`: the centroid of each face and its
/// outward normal `(x₂ − x₀) × (x₃ − x₁)` (the order of [`HEX_FACES`]).
fn face_planes(nodes: &[u32; 8], x: &[[f64; 3]]) -> [([f64; 3], [f64; 3]); 6] {
    std::array::from_fn(|f| {
        let p = HEX_FACES[f].map(|l| x[nodes[l] as usize]);
        let centroid = std::array::from_fn(|a| 0.25 * (p[0][a] + p[1][a] + p[2][a] + p[3][a]));
        let normal = crate::hex::cross(
            &crate::hex::sub(&p[2], &p[0]),
            &crate::hex::sub(&p[3], &p[1]),
        );
        (centroid, normal)
    })
}

/// Whether `p` lies on the inner side of (or on) every plane.
fn inside(planes: &[([f64; 3], [f64; 3]); 6], p: &[f64; 3]) -> bool {
    planes
        .iter()
        .all(|(c, n)| (p[0] - c[0]) * n[0] + (p[1] - c[1]) * n[1] + (p[2] - c[2]) * n[2] <= 0.0)
}

/// The local face of element `e` whose outward normal at `x` points most along
/// `direction · e_axis`.
fn facing(d: &Domain, x: &[[f64; 3]], e: usize, axis: usize, direction: f64) -> usize {
    let nodes = d.conn[e];
    let mut best = (f64::NEG_INFINITY, 0);
    for (f, local) in HEX_FACES.iter().enumerate() {
        let x = local.map(|l| x[nodes[l] as usize]);
        let d1 = crate::hex::sub(&x[2], &x[0]);
        let d2 = crate::hex::sub(&x[3], &x[1]);
        let a = crate::hex::cross(&d1, &d2);
        let along = direction * a[axis];
        if along > best.0 {
            best = (along, f);
        }
    }
    best.1
}
