//! The built-in scenes: icospheres, a torus, the Stanford bunny; and the
//! scene setup (camera, light, material) shared by every command.

use crate::fixed_hash::FixedHashMap;
use crate::mesh::HostMesh;
use crate::obj;
use quadshade::camera::{Camera, CameraBuilder};
use quadshade::error::CameraError;
use quadshade::light::{Material, ReflectionModel};

/// The bunny, from the project's assets.
const BUNNY_OBJ: &str = include_str!("../../assets/bunny.obj");

/// Names of the built-in scenes.
pub const BUILT_IN: [&str; 5] = [
    "icosphere-1",
    "icosphere-2",
    "icosphere-3",
    "torus",
    "bunny",
];

/// A scene: a mesh and how it is seen and lit.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The mesh.
    pub mesh: HostMesh,
    /// Direction towards the light, world space.
    pub light: [f32; 3],
    /// Reflection model.
    pub model: ReflectionModel,
    /// ka, kd, ks, shininess.
    pub coefficients: [f32; 4],
    /// Colour of the material.
    pub colour: [u8; 3],
    /// Where it is seen from, its viewport not yet set; `None` frames the
    /// mesh from +z ([`Scene::camera_builder`]).
    pub view: Option<CameraBuilder>,
}

impl Scene {
    /// The standard setup around a mesh: Blinn, ka 0.1, kd 0.6, ks 0.3,
    /// n 40, light from upper right front.
    #[must_use]
    pub fn standard(mesh: HostMesh) -> Scene {
        Scene {
            mesh,
            light: [0.5, 0.6, 1.0],
            model: ReflectionModel::Blinn,
            coefficients: [0.1, 0.6, 0.3, 40.0],
            colour: [255, 196, 128],
            view: None,
        }
    }

    /// The material.
    ///
    /// # Panics
    /// Never for the built-in coefficients; user coefficients are checked
    /// where they are read.
    #[must_use]
    pub fn material(&self) -> Material {
        let [ka, kd, ks, n] = self.coefficients;
        Material::new(ka, kd, ks, n, self.colour).expect("scene coefficients are validated")
    }

    /// The camera, its viewport not yet set: the scene's own view, else
    /// one that frames the mesh looking from +z (and a little above).
    #[must_use]
    pub fn camera_builder(&self) -> CameraBuilder {
        if let Some(view) = self.view {
            return view;
        }
        let (c, r) = self.mesh.bounds();
        let fov: f32 = 0.8;
        let dist = r / (fov / 2.0).sin() * 0.9;
        Camera::builder()
            .eye([c[0], c[1] + 0.25 * dist, c[2] + dist])
            .target(c)
            .up([0.0, 1.0, 0.0])
            .fov_y(fov)
            .depth_range(dist * 0.2, dist * 3.0)
    }

    /// The camera for a `width x height` target.
    ///
    /// # Errors
    /// A camera the core refuses: a mesh of no extent, a viewport of 0.
    pub fn camera(&self, width: u32, height: u32) -> Result<Camera, CameraError> {
        self.camera_builder().viewport(width, height).build()
    }
}

/// A built-in scene by name.
///
/// # Errors
/// An unknown name.
pub fn built_in(name: &str) -> Result<Scene, String> {
    if name == TORUS_INSIDE {
        return Ok(torus_inside());
    }
    let mesh = match name {
        "torus" => torus(48, 24, 1.0, 0.4),
        // `torus-RxT`: the torus with R segments around and T around the
        // tube (what the RP2040 example draws is `torus-32x16`).
        _ if name.starts_with("torus-") => {
            let sizes = name["torus-".len()..]
                .split_once('x')
                .and_then(|(r, t)| Some((r.parse::<usize>().ok()?, t.parse::<usize>().ok()?)))
                .filter(|&(r, t)| (3..=128).contains(&r) && (3..=128).contains(&t));
            let Some((ring, tube)) = sizes else {
                return Err(format!(
                    "unknown scene '{name}' (a torus is torus-RxT, 3 to 128 segments each)"
                ));
            };
            torus(ring, tube, 1.0, 0.4)
        }
        "bunny" => {
            let obj = obj::parse(BUNNY_OBJ, "assets/bunny.obj").map_err(|e| e.to_string())?;
            HostMesh::from_obj("bunny", &obj)?
        }
        _ => match name
            .strip_prefix("icosphere-")
            .and_then(|l| l.parse::<u32>().ok())
        {
            Some(level) if level <= MAX_ICOSPHERE_LEVEL => icosphere(level),
            Some(level) => {
                return Err(format!(
                    "scene '{name}': icosphere-{level} has more triangles than a mesh holds; \
                     icosphere-0 to icosphere-{MAX_ICOSPHERE_LEVEL} fit"
                ))
            }
            _ => {
                return Err(format!(
                    "unknown scene '{name}' (built in: {})",
                    BUILT_IN.join(", ")
                ))
            }
        },
    };
    Ok(Scene::standard(mesh))
}

/// The scene seen from inside a torus's tube ([`torus_inside`]): not one
/// of [`BUILT_IN`], whose scenes are seen from outside.
pub const TORUS_INSIDE: &str = "torus-inside";

/// A camera inside the tube of `torus-32x16` turned inside out (faces and
/// normals into the tube), near its outer wall, looking along the ring
/// with a 90-degree square view: the tube's walls fill the view (every
/// wall a ray of a square picture meets lies beyond the near plane at
/// 0.1), and the outer wall beside the camera crosses that plane,
/// clipped there, on the picture's right.
#[must_use]
pub fn torus_inside() -> Scene {
    let t = torus(32, 16, 1.0, 0.4);
    let normals = t.normals.iter().map(|n| n.map(|c| -c)).collect();
    let triangles = t
        .triangles
        .iter()
        .map(|&[a, b, c]| [a, c, b].map(usize::from))
        .collect();
    let mesh = HostMesh::new(TORUS_INSIDE, t.positions.clone(), normals, triangles)
        .expect("a torus turned inside out is a valid mesh");
    Scene {
        view: Some(
            Camera::builder()
                .eye([1.25, 0.0, 0.0])
                .target([1.25, 0.0, -1.0])
                .up([0.0, 1.0, 0.0])
                .fov_y_deg(90.0)
                .depth_range(0.1, 10.0),
        ),
        light: [0.3, 0.4, 1.0],
        ..Scene::standard(mesh)
    }
}

/// The finest icosphere a mesh holds: level 5 has 20,480 triangles, level
/// 6 would have 81,920 (a mesh has fewer than 65,535).
pub const MAX_ICOSPHERE_LEVEL: u32 = 5;

/// An icosahedron subdivided `level` times (at most
/// [`MAX_ICOSPHERE_LEVEL`]) onto the unit sphere; normals are the exact
/// sphere normals.
#[must_use]
pub fn icosphere(level: u32) -> HostMesh {
    let t = (1.0 + 5f32.sqrt()) / 2.0;
    let mut pos: Vec<[f32; 3]> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .map(unit)
    .to_vec();
    let mut tris: Vec<[usize; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid: FixedHashMap<(usize, usize), usize> = FixedHashMap::default();
        let mut midpoint = |a: usize, b: usize, pos: &mut Vec<[f32; 3]>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (pos[a], pos[b]);
                pos.push(unit([p[0] + q[0], p[1] + q[1], p[2] + q[2]]));
                pos.len() - 1
            })
        };
        let mut next = Vec::with_capacity(tris.len() * 4);
        for [a, b, c] in tris {
            let ab = midpoint(a, b, &mut pos);
            let bc = midpoint(b, c, &mut pos);
            let ca = midpoint(c, a, &mut pos);
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        tris = next;
    }
    let normals = pos.clone();
    HostMesh::new(&format!("icosphere-{level}"), pos, normals, tris)
        .expect("an icosphere is a valid mesh")
}

fn unit(p: [f32; 3]) -> [f32; 3] {
    let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    p.map(|c| c / l)
}

/// A torus around the y axis: ring radius `big`, tube radius `small`,
/// analytic normals.
#[must_use]
pub fn torus(ring: usize, tube: usize, big: f32, small: f32) -> HostMesh {
    let mut pos = Vec::new();
    let mut nrm = Vec::new();
    for i in 0..ring {
        let u = i as f32 / ring as f32 * std::f32::consts::TAU;
        for j in 0..tube {
            let v = j as f32 / tube as f32 * std::f32::consts::TAU;
            let n = [u.cos() * v.cos(), v.sin(), u.sin() * v.cos()];
            pos.push([
                u.cos() * big + small * n[0],
                small * n[1],
                u.sin() * big + small * n[2],
            ]);
            nrm.push(n);
        }
    }
    let id = |i: usize, j: usize| (i % ring) * tube + (j % tube);
    let mut tris = Vec::new();
    for i in 0..ring {
        for j in 0..tube {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            tris.push([a, c, b]);
            tris.push([a, d, c]);
        }
    }
    HostMesh::new("torus", pos, nrm, tris).expect("a torus is a valid mesh")
}

#[cfg(test)]
mod tests {
    use super::built_in;

    #[test]
    fn a_torus_by_its_segments() {
        let t = built_in("torus-32x16").unwrap();
        assert_eq!(
            (t.mesh.positions.len(), t.mesh.triangles.len()),
            (512, 1024)
        );
        assert_eq!(t.mesh.edges, 1536, "closed: three edges per vertex");
        for bad in [
            "torus-",
            "torus-32",
            "torus-2x16",
            "torus-32x129",
            "torus-axb",
        ] {
            assert!(built_in(bad).is_err(), "{bad}");
        }
    }
}
