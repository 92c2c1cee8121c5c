//! The structure inside the fluid grid: which cells it occupies, how fast it moves there, the
//! impulse the fluid gives it through each wall face, and what each wall face convected into
//! the volume its wall swept (a bank per solid cell). Filled and read by the coupling driver
//! ([`crate::fsi`]); the sweeps ([`super::sweep`]) treat a face between a fluid cell and a
//! solid cell as a wall moving with the solid (`docs/theory/euler.md`, "Coupling").

use super::sweep::Line;

/// Components of a bank: air mass, products mass \[kg\], momentum x, y, z \[N·s\], energy \[J\],
/// α-volume (products volume fraction × volume) and gas volume \[m³\].
pub const BANK: usize = 8;
/// Index of the α-volume in a bank.
pub const BANK_ALPHA: usize = 6;
/// Index of the gas volume in a bank.
pub const BANK_VOLUME: usize = 7;

/// The solid cells of a coupled grid, the wall impulses of the steps since the last
/// [`Walls::take`], and the banks of the solid cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Walls {
    /// Per cell: occupied by the structure.
    pub solid: Vec<bool>,
    /// Per cell: the velocity of the structure occupying it \[m/s\] (read where the cell has a
    /// wall face).
    pub velocity: Vec<[f64; 3]>,
    /// `impulse[a][c]`: the impulse on the structure through the low face of cell `c` along
    /// axis `a` (the face between `c − stride_a` and `c`), signed along `+a` \[N·s\].
    pub impulse: [Vec<f64>; 3],
    /// Per cell: the gas the cell holds while solid (components [`BANK`]): what its wall faces
    /// convected out of the fluid into the volume their walls swept (the transpiration
    /// condition keeps a wall at its face), and the content of the cell when it turned solid.
    /// Zero in fluid cells.
    pub bank: Vec<[f64; BANK]>,
}

/// The wall results of one swept line, or of all lines of a sweep.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LineWalls {
    /// `(cell, impulse [N·s])`, the cell on the high side of the face.
    pub impulses: Vec<(usize, f64)>,
    /// `(solid cell, amounts)`: what one wall face convected into the bank of its solid cell
    /// (momentum in sweep order: normal, then the two transverse components).
    pub banked: Vec<(usize, [f64; BANK])>,
}

impl Walls {
    /// No solid cell among `cells`.
    pub fn new(cells: usize) -> Self {
        Self {
            solid: vec![false; cells],
            velocity: vec![[0.0; 3]; cells],
            impulse: std::array::from_fn(|_| vec![0.0; cells]),
            bank: vec![[0.0; BANK]; cells],
        }
    }

    /// Copies the solid flags and normal wall velocities of the `n` cells `cells(0..n)` of a
    /// grid line along `axis` into `line`. Returns false (and leaves the line uncoupled) when
    /// none of them is solid.
    pub(crate) fn load_line(
        &self,
        line: &mut Line,
        n: usize,
        axis: usize,
        cells: impl Fn(usize) -> usize,
    ) -> bool {
        if !(0..n).any(|m| self.solid[cells(m)]) {
            line.solid.clear();
            return false;
        }
        line.resize_walls(n);
        for m in 0..n {
            let c = cells(m);
            line.solid[m + 2] = self.solid[c];
            line.wall_velocity[m + 2] = self.velocity[c][axis];
        }
        true
    }

    /// The wall results of a swept line (`area` its transverse face area \[m²\]).
    pub(crate) fn take_line(
        line: &Line,
        n: usize,
        area: f64,
        cells: impl Fn(usize) -> usize,
        out: &mut LineWalls,
    ) {
        for f in 1..n {
            let (sl, sr) = (line.solid[f + 1], line.solid[f + 2]);
            if sl == sr {
                continue;
            }
            let j = line.wall_impulse[f];
            if j != 0.0 {
                out.impulses.push((cells(f), j * area));
            }
            let solid = if sr { cells(f) } else { cells(f - 1) };
            out.banked
                .push((solid, line.wall_bank[f].map(|x| x * area)));
        }
    }

    /// Adds the results of one sweep along `axis` (in line order: a fixed order).
    pub(crate) fn add(&mut self, axis: usize, lines: &LineWalls) {
        for &(c, j) in &lines.impulses {
            self.impulse[axis][c] += j;
        }
        for (c, o) in &lines.banked {
            let b = &mut self.bank[*c];
            b[0] += o[0];
            b[1] += o[1];
            for t in 0..3 {
                b[2 + (axis + t) % 3] += o[2 + t];
            }
            for v in 5..BANK {
                b[v] += o[v];
            }
        }
    }

    /// The accumulated impulse through the low face of `cell` along `axis`, reset to zero.
    pub fn take(&mut self, axis: usize, cell: usize) -> f64 {
        std::mem::take(&mut self.impulse[axis][cell])
    }

    /// The sum of the banks, in cell order.
    pub fn banked(&self) -> [f64; BANK] {
        let mut t = [0.0; BANK];
        for b in &self.bank {
            for (s, x) in t.iter_mut().zip(b) {
                *s += x;
            }
        }
        t
    }
}
