//! Time of LTCA mesh-cycle table builds (a benchmark, not a test): yuan2025 preset
//! (mesh_positions × load_levels, its edge geometry), `MeshTables::build` run COUNT times; prints
//! every build's wall time and the median. One core: `RAYON_NUM_THREADS=1`. Each build makes its
//! own surface-independent LTCA model (`LtcaModel`), as the first build of a simulation does;
//! `--shared-model` builds it once, before the timed builds, and every build uses it, as a
//! simulation's surface updates do (its cached flexibility blocks are filled by the first build).
//! Run: `RAYON_NUM_THREADS=1 cargo run --release --example table_build -- [COUNT] [--shared-model] [--set NAME=VALUE]...`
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
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--shared-model" {
            shared = true;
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
    let mut ms = Vec::new();
    let mut check = 0.0;
    for _ in 0..count {
        let t = Instant::now();
        let tab = match &model {
            Some(m) => MeshTables::build_with_model(&p, &geo, &s, m.clone(), true).unwrap(),
            None => MeshTables::build(&p, &geo, &s).unwrap(),
        };
        ms.push(t.elapsed().as_secs_f64() * 1e3);
        check += tab.te.iter().sum::<f64>();
    }
    let mut sorted = ms.clone();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "{} x {} table{}: builds {:?} ms, median {:.1} ms, min {:.1} ms (checksum {check:e})",
        p.mesh_positions,
        p.load_levels,
        if shared { " (shared model)" } else { "" },
        ms.iter()
            .map(|v| (v * 10.0).round() / 10.0)
            .collect::<Vec<_>>(),
        sorted[sorted.len() / 2],
        sorted[0]
    );
}
