//! Shared by the benchmarks: one lit triangle.

use quadshade::light::{Lighting, Material, ReflectionModel};
use quadshade::vector::{Vec3q, VEC_ONE};

/// The lighting of the bench triangles and their three unit normals.
pub fn lit_normals() -> (Lighting, [Vec3q; 3]) {
    let m = Material::new(0.1, 0.6, 0.3, 40.0, [255; 3]).unwrap();
    let l = Lighting::new(
        Vec3q([VEC_ONE / 2, VEC_ONE / 2, VEC_ONE]),
        ReflectionModel::Blinn,
        m,
    )
    .unwrap();
    let unit = |v: [f32; 3]| Vec3q::from_f32(v).unwrap().normalised().unwrap();
    (
        l,
        [
            unit([-0.4, -0.3, 0.8]),
            unit([0.5, -0.2, 0.8]),
            unit([0.1, 0.6, 0.8]),
        ],
    )
}
