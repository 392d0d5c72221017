//! Helpers shared by the integration tests.
#![allow(dead_code)]
pub mod fmi3;
pub mod iso6336;
pub mod log;
pub mod model;
use gearwear::Simulation;
use gearwear::surface::Gear;

/// Largest wear depth across the face at each profile node of gear `g`.
pub fn profile_max(sim: &Simulation, g: Gear) -> Vec<f64> {
    let (np, nf) = (sim.n_profile(), sim.n_face());
    let w = sim.wear_depth(g);
    (0..np)
        .map(|i| (0..nf).map(|k| w[i * nf + k]).fold(0.0, f64::max))
        .collect()
}

/// Every bit of the scalar outputs and of the flank and tip edge arc maps (wear, stress; flank
/// sliding distance and wear coefficient): equal fingerprints are the same simulation results.
pub fn fingerprint(sim: &Simulation) -> Vec<u64> {
    let o = serde_json::to_value(sim.outputs()).unwrap();
    let mut v: Vec<u64> = o
        .as_object()
        .unwrap()
        .values()
        .map(|x| x.as_f64().unwrap().to_bits())
        .collect();
    for g in [Gear::Pinion, Gear::Wheel] {
        for m in [
            sim.wear_depth(g),
            sim.contact_stress(g),
            sim.sliding_distance(g),
            sim.wear_coefficient(g),
            sim.arc_wear_depth(g),
            sim.arc_contact_stress(g),
        ] {
            v.extend(m.iter().map(|x| x.to_bits()));
        }
    }
    v
}
