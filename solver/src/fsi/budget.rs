//! The energy budget of a coupled run (`docs/theory/euler.md`, "Energy and momentum budget"):
//! the fluid's own balance, which closes to round-off, the structure's (its
//! [`Energies`](crate::Energies)), and the interface between them.

use super::{Coupling, FluidTotals};
use crate::euler::state::ENERGY;
use crate::solver::Solver;

/// Where the energy of a coupled run is \[J\].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Budget {
    /// Total energy of the fluid cells now and at the coupling's start (air and the
    /// explosive's detonation energy).
    pub fluid: f64,
    pub fluid_initial: f64,
    /// Left through the grid's boundary faces (transmissive sides; inflow negative).
    pub boundary: f64,
    /// Held by the solid cells' banks: what the wall faces convected into the volume their
    /// walls swept and the content of cells the structure covered, not given back yet.
    pub banked: f64,
    /// Work of the fluid on the walls `Σ J·w`.
    pub work_on_walls: f64,
    /// Added by the fluid's positivity floors.
    pub floors: f64,
    /// The structure's `E_kin + E_int + E_hg + E_eroded` now and at its first cycle.
    pub structure: f64,
    pub structure_initial: f64,
    /// The structure's external work (the fluid's load, gravity, the ground's reaction).
    pub structure_external_work: f64,
}

impl Budget {
    /// `fluid + banked − fluid₀ + boundary + work on walls − floors`: zero to round-off.
    pub fn fluid_residual(&self) -> f64 {
        self.fluid + self.banked - self.fluid_initial + self.boundary + self.work_on_walls
            - self.floors
    }

    /// The structure's balance `E − E₀ − W_ext`.
    pub fn structure_residual(&self) -> f64 {
        self.structure - self.structure_initial - self.structure_external_work
    }

    /// `W_ext − work on walls`: the work of gravity and the ground, and the half-step lag of
    /// the load (the pressure of a fluid interval acts one structure step later).
    pub fn interface_residual(&self) -> f64 {
        self.structure_external_work - self.work_on_walls
    }

    /// The whole run: `fluid + banked + structure + boundary − floors` against the start, the
    /// sum of the three residuals.
    pub fn total_residual(&self) -> f64 {
        self.fluid_residual() + self.structure_residual() + self.interface_residual()
    }

    /// A residual relative to the energy in play (the fluid's initial energy, or the
    /// structure's external work if larger).
    pub fn relative(&self, residual: f64) -> f64 {
        let scale = self
            .fluid_initial
            .abs()
            .max(self.structure_external_work.abs())
            .max(f64::MIN_POSITIVE);
        residual.abs() / scale
    }
}

impl Coupling {
    /// The budget now.
    pub fn budget(&self, solver: &Solver) -> Budget {
        let stats = &self.euler.stats;
        let e = &solver.energy;
        Budget {
            fluid: self.fluid_totals().energy,
            fluid_initial: self.initial.energy,
            boundary: stats.boundary_energy,
            banked: self.banked()[ENERGY],
            work_on_walls: self.exchange.work_on_walls,
            floors: stats.floor_energy,
            structure: e.total(),
            structure_initial: e.initial,
            structure_external_work: e.external_work,
        }
    }

    /// The fluid cells' totals at the start of the coupling.
    pub fn initial_totals(&self) -> FluidTotals {
        self.initial
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use crate::controls::Controls;
    use crate::euler::{Axis, Charge, Euler, Grid, Mixture, Primitive};
    use crate::fsi::Coupling;
    use crate::solver::Solver;
    use debris_materials::{Elastic, Jwl};
    use debris_meshes::box_mesh;

    /// A 0.2 m steel block in a 1.2 m box of air with open (transmissive) sides, 0.1 m cells,
    /// and 20 g of TNT 0.3 m from it: the blast loads the block and leaves the grid.
    pub(crate) fn blast_on_a_block() -> (Solver, Coupling) {
        let mesh = box_mesh([0.6, 0.5, 0.5], [0.2; 3], [2, 2, 2]);
        let s = Solver::new(
            &mesh,
            vec![Box::new(Elastic::steel())],
            &[0],
            Controls::default(),
        )
        .unwrap();
        let axis = || Axis::uniform(0.0, 1.2, 12);
        let grid = Grid::cartesian(axis(), axis(), axis());
        let mut e = Euler::new(grid, Mixture::tnt_in_air(), Primitive::air(1.225, 1.0e5));
        let tnt = Jwl::tnt();
        e.add_charges(&[Charge::sphere([0.35, 0.6, 0.6], 0.02, tnt.rho0)], &tnt)
            .unwrap();
        let mut s = s;
        let c = Coupling::new(&mut s, e);
        (s, c)
    }

    #[test]
    fn the_fluid_budget_closes_to_round_off_while_the_blast_leaves_the_grid() {
        let (mut s, mut c) = blast_on_a_block();
        let b0 = c.budget(&s);
        assert!(b0.fluid_residual() == 0.0);
        while s.time < 1.5e-3 {
            c.step(&mut s).unwrap();
        }
        let b = c.budget(&s);
        // The charge's 20 g × 4.2 MJ/kg plus the air's p V/(γ − 1): the shock has left
        // through the open sides (a 1.2 m box at > 340 m/s in 1.5 ms).
        assert!(b.boundary > 0.0, "{b:?}");
        assert!(
            b.work_on_walls != 0.0 && b.structure_external_work != 0.0,
            "{b:?}"
        );
        assert!(b.relative(b.fluid_residual()) < 1e-12, "{b:?}");
        assert!(b.relative(b.structure_residual()) < 1e-3, "{b:?}");
    }
}
