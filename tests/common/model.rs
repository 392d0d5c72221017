//! A gear pair ready for direct LTCA solves: parameters, geometry and flank surfaces.
use gearwear::Params;
use gearwear::excitation::MeshTables;
use gearwear::geometry::PairGeometry;
use gearwear::ltca::Ltca;
use gearwear::surface::Surfaces;

/// A coarse grid of the yuan2025 preset for tests that run many table builds: 48 positions,
/// 12 load levels, 20 × 12 flank nodes.
pub const SMALL_GRID: [(&str, f64); 4] = [
    ("mesh_positions", 48.0),
    ("load_levels", 12.0),
    ("n_profile", 20.0),
    ("n_face", 12.0),
];

pub fn preset(name: &str) -> Params {
    Params::preset(name).unwrap()
}

/// `p` with the given parameters set by name, validated.
pub fn with(mut p: Params, sets: &[(&str, f64)]) -> Params {
    for (n, v) in sets {
        p.set(n, *v).unwrap_or_else(|e| panic!("{e}"));
    }
    p.validate().unwrap();
    p
}

pub struct Model {
    pub p: Params,
    pub geo: PairGeometry,
    pub surf: Surfaces,
}

impl Model {
    pub fn new(p: Params) -> Model {
        let geo = PairGeometry::new(&p).unwrap();
        let surf = Surfaces::new(&p, &geo).unwrap();
        Model { p, geo, surf }
    }
    pub fn ltca(&self) -> Ltca<'_> {
        Ltca::new(&self.p, &self.geo, &self.surf).unwrap()
    }
    /// Static mesh force of the input torque.
    pub fn nominal_force(&self) -> f64 {
        self.geo.mesh_force_from_torque(self.p.input_torque)
    }
    pub fn tables(&self) -> MeshTables {
        MeshTables::build(&self.p, &self.geo, &self.surf).unwrap()
    }
    /// The table phases of one mesh cycle.
    pub fn phases(&self) -> Vec<f64> {
        let n = self.p.mesh_positions as usize;
        (0..n).map(|i| i as f64 / n as f64).collect()
    }
}
