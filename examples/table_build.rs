//! Time of LTCA mesh-cycle table builds (a benchmark, not a test): yuan2025 preset
//! (mesh_positions × load_levels, its edge geometry), `MeshTables::build` run COUNT times; prints
//! every build's wall time and the median. One core: `RAYON_NUM_THREADS=1`. Each build makes its
//! own surface-independent LTCA model (`LtcaModel`), as the first build of a simulation does;
//! `--shared-model` builds it once, before the timed builds, and every build uses it, as a
//! simulation's surface updates do (its cached flexibility blocks are filled by the first build).
//! `--levels rig` builds the lowest load levels a rig simulation holds (those covering
//! `simulation::TABLE_FORCE_MARGIN` × the static force, `MeshTables::build_levels`), `--levels N`
//! the lowest N.
//! Run: `RAYON_NUM_THREADS=1 cargo run --release --example table_build -- [COUNT] [--shared-model] [--levels rig|N] [--set NAME=VALUE]...`
use gearwear::{
    Params, excitation::MeshTables, geometry::PairGeometry, ltca::LtcaModel, surface::Surfaces,
};
use std::sync::Arc;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut p = Params::preset("yuan2025").unwrap();
    let mut count = 5usize;
    let mut shared = false;
    let mut levels_arg: Option<String> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--shared-model" {
            shared = true;
        } else if a == "--levels" {
            levels_arg = Some(it.next().expect("--levels rig|N").clone());
        } else if a == "--set" {
            let kv = it.next().expect("--set NAME=VALUE");
            let (k, v) = kv.split_once('=').expect("--set NAME=VALUE");
            p.set(k, v.parse().expect("number")).unwrap();
        } else {
            count = a.parse().expect("COUNT");
        }
    }
    let geo = PairGeometry::new(&p).unwrap();
    let s = Surfaces::new(&p, &geo).unwrap();
    let model = shared.then(|| Arc::new(LtcaModel::new(&p, &geo)));
    let levels = match levels_arg.as_deref() {
        None => usize::MAX,
        Some("rig") => gearwear::excitation::levels_covering(
            &p,
            &geo,
            gearwear::simulation::TABLE_FORCE_MARGIN * geo.mesh_force_from_torque(p.input_torque),
        ),
        Some(n) => n.parse().expect("--levels rig|N"),
    };
    let mut ms = Vec::new();
    let mut check = 0.0;
    for _ in 0..count {
        let t = Instant::now();
        let m = match &model {
            Some(m) => m.clone(),
            None => Arc::new(LtcaModel::new(&p, &geo)),
        };
        let tab = MeshTables::build_levels(&p, &geo, &s, m, true, levels).unwrap();
        ms.push(t.elapsed().as_secs_f64() * 1e3);
        check += tab.te.iter().sum::<f64>();
    }
    let mut sorted = ms.clone();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "{} x {} table{}: builds {:?} ms, median {:.1} ms, min {:.1} ms (checksum {check:e})",
        p.mesh_positions,
        levels.min(p.load_levels as usize),
        if shared { " (shared model)" } else { "" },
        ms.iter()
            .map(|v| (v * 10.0).round() / 10.0)
            .collect::<Vec<_>>(),
        sorted[sorted.len() / 2],
        sorted[0]
    );
}
