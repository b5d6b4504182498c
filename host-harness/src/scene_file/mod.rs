//! Scene files: a camera, an ambient level, lights and several objects in
//! JSON, rendered with the core through one depth test.
//!
//! World space is right-handed, y up. `mesh` is a path relative to the
//! file or `builtin:NAME`; `fit: true` centres the mesh's bounding box and
//! scales it into the unit sphere, then come `scale`, rotations about x,
//! y, z (degrees) and `translate`. Every field but `mesh` has a default.
//!
//! Lights are directional, any number, each with a colour; the ambient
//! has a colour. Each object is drawn in layers through one depth test
//! ([`frames_of`]): with one grey light under a grey ambient, its
//! diffuse layer and, if shiny and coloured, a white specular layer;
//! otherwise the ambient and the first light's diffuse term in one layer,
//! and one more additive layer for every further light's diffuse term and
//! for every light's highlight. Point lights are refused with the
//! field's name.

use crate::mesh::HostMesh;
use crate::scenes;
use quadshade::camera::Camera;
use quadshade::camera::CameraBuilder;
use quadshade::light::{Material, ReflectionModel};
use quadshade::mesh::Bounds;
use quadshade::placement::Placement;
use quadshade::projection::DepthRange;
use serde::Deserialize;
use std::path::Path;

mod draw;
pub mod fine_maps;
mod plan;

pub use draw::{hash, render, render_mapped, render_rgba, with_renderers};
pub use plan::{drawn_over, frames_of, renderer_plans, Colouring, FrameOf, FramePlan};

/// The camera of a scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraSpec {
    /// Where it is.
    pub eye: [f32; 3],
    /// What it looks at.
    pub target: [f32; 3],
    /// Roughly up.
    pub up: [f32; 3],
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
}

impl Default for CameraSpec {
    fn default() -> Self {
        CameraSpec {
            eye: [0.0, 0.0, 3.0],
            target: [0.0; 3],
            up: [0.0, 1.0, 0.0],
            fov_y_deg: 45.0,
        }
    }
}

/// A light of a scene file: `directional` (towards the light) or `point`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightSpec {
    /// Direction towards a directional light.
    #[serde(default)]
    pub directional: Option<[f32; 3]>,
    /// Position of a point light.
    #[serde(default)]
    pub point: Option<[f32; 3]>,
    /// Its colour, 0 to 1 per channel.
    #[serde(default = "white")]
    pub colour: [f32; 3],
}

fn white() -> [f32; 3] {
    [1.0; 3]
}

/// A material of a scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialSpec {
    /// Colour, 0 to 1 per channel.
    pub colour: [f32; 3],
    /// Ambient coefficient.
    pub ka: f32,
    /// Diffuse coefficient.
    pub kd: f32,
    /// Specular coefficient.
    pub ks: f32,
    /// Specular exponent.
    pub shininess: f32,
}

impl Default for MaterialSpec {
    fn default() -> Self {
        MaterialSpec {
            colour: [0.8; 3],
            ka: 1.0,
            kd: 0.7,
            ks: 0.2,
            shininess: 32.0,
        }
    }
}

/// An object of a scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// A path relative to the file, or `builtin:NAME`.
    pub mesh: String,
    /// Centre the bounding box and scale it into the unit sphere first.
    #[serde(default)]
    pub fit: bool,
    /// Uniform scale.
    #[serde(default = "one")]
    pub scale: f32,
    /// Rotations about x, then y, then z, degrees.
    #[serde(default)]
    pub rotate_deg: [f32; 3],
    /// Translation.
    #[serde(default)]
    pub translate: [f32; 3],
    /// Material.
    #[serde(default)]
    pub material: MaterialSpec,
}

fn one() -> f32 {
    1.0
}

/// A scene file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// The camera.
    #[serde(default)]
    pub camera: CameraSpec,
    /// Ambient light, 0 to 1 per channel.
    #[serde(default = "default_ambient")]
    pub ambient: [f32; 3],
    /// `blinn` or `phong`.
    #[serde(default = "default_model")]
    pub model: String,
    /// The lights.
    #[serde(default = "default_lights")]
    pub lights: Vec<LightSpec>,
    /// The objects.
    #[serde(default)]
    pub objects: Vec<ObjectSpec>,
}

fn default_ambient() -> [f32; 3] {
    [0.1; 3]
}

fn default_model() -> String {
    "blinn".into()
}

fn default_lights() -> Vec<LightSpec> {
    vec![LightSpec {
        directional: Some([0.5, 0.6, 1.0]),
        point: None,
        colour: white(),
    }]
}

/// One object, loaded and placed.
#[derive(Debug)]
pub struct SceneObject {
    /// The mesh.
    pub mesh: HostMesh,
    /// Its material, as the file gives it.
    pub material: Material,
    /// The material as the file gives it, for the f64 reference and the
    /// layers: colour 0 to 1 per channel, and ka, kd, ks and shininess.
    pub exact: ([f32; 3], [f32; 4]),
    /// Where it stands.
    pub placement: Placement,
    /// The coefficients its material is made of (ka, kd, ks and n): what
    /// firmware passes to
    /// [`Material::new`] for the same bits.
    pub coefficients: [f32; 4],
}

/// A scene file, loaded: what the core can draw of it.
#[derive(Debug)]
pub struct FileScene {
    /// The camera's parameters.
    pub camera: CameraSpec,
    /// The ambient light, 0 to 1 per channel.
    pub ambient: [f32; 3],
    /// The lights: direction towards each, and its colour.
    pub lights: Vec<([f32; 3], [f32; 3])>,
    /// The specular model.
    pub model: ReflectionModel,
    /// The objects.
    pub objects: Vec<SceneObject>,
}

/// Largest scene file read, bytes: a scene names its meshes, it does not
/// hold them.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Most lights a scene file may have: each further one is a layer drawn.
pub const MAX_FILE_LIGHTS: usize = 8;

/// Most objects a scene file may have.
pub const MAX_FILE_OBJECTS: usize = 64;

/// Largest absolute value of a position, translation or scale: a scene
/// beyond it is out of any camera's reach in `f32`.
pub const MAX_COORDINATE: f32 = 1e6;

/// `values` are finite and within [`MAX_COORDINATE`].
fn coordinates(field: &str, values: &[f32]) -> Result<(), String> {
    match values
        .iter()
        .find(|v| !(v.is_finite() && v.abs() <= MAX_COORDINATE))
    {
        Some(v) => Err(format!(
            "{field}: {v}: each value finite and within {MAX_COORDINATE:e}"
        )),
        None => Ok(()),
    }
}

/// `values` are each in 0..=1.
fn unit(field: &str, values: &[f32]) -> Result<(), String> {
    match values.iter().find(|v| !(0.0..=1.0).contains(*v)) {
        Some(v) => Err(format!("{field}: {v}: each value in 0..=1")),
        None => Ok(()),
    }
}

/// A direction: finite and not zero.
fn direction(field: &str, v: [f32; 3]) -> Result<(), String> {
    coordinates(field, &v)?;
    if v.iter().all(|x| x.abs() < 1e-12) {
        return Err(format!("{field}: zero length: a direction needs one"));
    }
    Ok(())
}

/// The mesh file `name` of a scene in `dir`: a relative path that stays
/// inside the scene's folder (no root, no `..`).
fn mesh_path(dir: &Path, name: &str) -> Result<std::path::PathBuf, String> {
    use std::path::Component;
    let path = Path::new(name);
    if name.is_empty() {
        return Err("empty: a path relative to the scene file or builtin:NAME".into());
    }
    if !path
        .components()
        .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(format!(
            "'{name}': a mesh path stays inside the scene file's folder (relative, no ..)"
        ));
    }
    Ok(dir.join(path))
}

/// The built-in scene files, by name: `--scene-file builtin:NAME`.
pub const BUILT_IN: [&str; 1] = ["two-objects"];

/// The built-in scene file `name`: a red bunny and a blue torus under a
/// white key light and a grey fill light, with white highlights
/// (`assets/scenes/two-objects.json`).
///
/// # Errors
/// An unknown name, with the list.
pub fn built_in(name: &str) -> Result<FileScene, String> {
    let text = match name {
        "two-objects" => include_str!("../../../assets/scenes/two-objects.json"),
        _ => {
            return Err(format!(
                "unknown built-in scene file '{name}' (known: {})",
                BUILT_IN.join(", ")
            ))
        }
    };
    let spec = parse(text).map_err(|e| format!("builtin:{name}: {e}"))?;
    from_spec(&spec, Path::new(".")).map_err(|e| format!("builtin:{name}: {e}"))
}

/// Loads and checks a scene file, or a built-in one (`builtin:NAME`).
///
/// # Errors
/// One line naming the file and the field: bad JSON, a wrong type, an
/// unknown field, a value out of range, a mesh that does not load, or
/// what the core cannot draw yet.
pub fn load(path: &str) -> Result<FileScene, String> {
    if let Some(name) = path.strip_prefix("builtin:") {
        return built_in(name);
    }
    let size = std::fs::metadata(path)
        .map_err(|e| format!("{path}: {e}"))?
        .len();
    if size > MAX_FILE_BYTES {
        return Err(format!(
            "{path}: {size} bytes; a scene file has at most {MAX_FILE_BYTES}"
        ));
    }
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let spec = parse(&text).map_err(|e| format!("{path}: {e}"))?;
    from_spec(&spec, Path::new(path).parent().unwrap_or(Path::new(".")))
        .map_err(|e| format!("{path}: {e}"))
}

/// Parses a scene file's text.
///
/// # Errors
/// One line naming the field (`objects[0].material.ks: invalid type ...`).
pub fn parse(json: &str) -> Result<SceneSpec, String> {
    let de = &mut serde_json::Deserializer::from_str(json);
    let spec = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        let field = e.path().to_string();
        // Field names come from the file: a key may hold a line break.
        printable(&format!("{field}: {}", e.inner()))
    })?;
    // Nothing but white space after the scene.
    de.end().map_err(|e| format!("after the scene: {e}"))?;
    Ok(spec)
}

/// `text` on one line: control characters (a line break inside a key the
/// file gave, say) written as escapes.
fn printable(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// What the core can draw of `spec`; meshes load relative to `dir`.
///
/// # Errors
/// As [`load`], without the file's name; on one line, whatever text the
/// file put into it.
pub fn from_spec(spec: &SceneSpec, dir: &Path) -> Result<FileScene, String> {
    check_spec(spec, dir).map_err(|e| printable(&e))
}

/// [`from_spec`], its errors as they come.
fn check_spec(spec: &SceneSpec, dir: &Path) -> Result<FileScene, String> {
    let model = match spec.model.as_str() {
        "blinn" => ReflectionModel::Blinn,
        "phong" => ReflectionModel::Phong,
        other => return Err(format!("model: '{other}': expected blinn or phong")),
    };
    let c = &spec.camera;
    coordinates("camera.eye", &c.eye)?;
    coordinates("camera.target", &c.target)?;
    direction("camera.up", c.up)?;
    if !(c.fov_y_deg > 0.0 && c.fov_y_deg < 180.0) {
        return Err(format!(
            "camera.fov_y_deg: {}: between 0 and 180 degrees",
            c.fov_y_deg
        ));
    }
    unit("ambient", &spec.ambient)?;
    if spec.lights.is_empty() {
        return Err("lights: at least one directional light".into());
    }
    if spec.lights.len() > MAX_FILE_LIGHTS {
        return Err(format!(
            "lights: {} lights; at most {MAX_FILE_LIGHTS}",
            spec.lights.len()
        ));
    }
    if spec.objects.len() > MAX_FILE_OBJECTS {
        return Err(format!(
            "objects: {} objects; at most {MAX_FILE_OBJECTS}",
            spec.objects.len()
        ));
    }
    let mut lights = Vec::new();
    for (i, light) in spec.lights.iter().enumerate() {
        if light.point.is_some() {
            return Err(format!("lights[{i}].point: point lights are not drawn yet"));
        }
        let towards = light
            .directional
            .ok_or_else(|| format!("lights[{i}]: needs `directional`"))?;
        direction(&format!("lights[{i}].directional"), towards)?;
        unit(&format!("lights[{i}].colour"), &light.colour)?;
        lights.push((towards, light.colour));
    }
    let mut objects = Vec::new();
    for (i, o) in spec.objects.iter().enumerate() {
        let field = |f: &str| format!("objects[{i}].{f}");
        let m = &o.material;
        unit(&field("material.colour"), &m.colour)?;
        for (name, k) in [("ka", m.ka), ("kd", m.kd), ("ks", m.ks)] {
            unit(&field(&format!("material.{name}")), &[k])?;
        }
        let most = f32::from(quadshade::light::MAX_SHININESS);
        if !(0.0..=most).contains(&m.shininess) {
            return Err(format!(
                "{}: {}: between 0 and {most}",
                field("material.shininess"),
                m.shininess
            ));
        }
        if !(o.scale > 0.0 && o.scale <= MAX_COORDINATE) {
            return Err(format!(
                "{}: {}: positive and at most {MAX_COORDINATE:e}",
                field("scale"),
                o.scale
            ));
        }
        coordinates(&field("rotate_deg"), &o.rotate_deg)?;
        coordinates(&field("translate"), &o.translate)?;
        let mesh = match o.mesh.strip_prefix("builtin:") {
            Some(name) => {
                scenes::built_in(name)
                    .map_err(|e| format!("{}: {e}", field("mesh")))?
                    .mesh
            }
            None => {
                let p = mesh_path(dir, &o.mesh).map_err(|e| format!("{}: {e}", field("mesh")))?;
                HostMesh::load(&p.to_string_lossy())
                    .map_err(|e| format!("{}: {e}", field("mesh")))?
            }
        };
        let colour = m.colour.map(|c| (c * 255.0).round() as u8);
        let coefficients = [m.ka, m.kd, m.ks, m.shininess];
        let [ka, kd, ks, n] = coefficients;
        let material = Material::new(ka, kd, ks, n, colour)
            .map_err(|e| format!("{}: {e:?}", field("material")))?;
        let mut placement = Placement::IDENTITY;
        if o.fit {
            let (c, r) = mesh.bounds();
            placement = placement.translated(c.map(|x| -x)).scaled(1.0 / r);
        }
        let placement = placement
            .scaled(o.scale)
            .rotated_deg(o.rotate_deg)
            .translated(o.translate);
        if !placement.is_valid() {
            return Err(format!("{}: not finite", field("rotate_deg or translate")));
        }
        objects.push(SceneObject {
            mesh,
            material,
            exact: (m.colour, [m.ka, m.kd, m.ks, m.shininess]),
            placement,
            coefficients,
        });
    }
    Ok(FileScene {
        camera: spec.camera.clone(),
        ambient: spec.ambient,
        lights,
        model,
        objects,
    })
}

impl SceneObject {
    /// The placed mesh's bounding sphere in world space.
    #[must_use]
    /// The same sphere as the core's [`quadshade::object::SceneObject::reach`]:
    /// around the packed mesh's box, so that a scene drawn here and by
    /// [`quadshade::renderer::Renderer::draw_scene`] shares its depth keys.
    pub fn reach(&self) -> ([f32; 3], f32) {
        let Bounds { centre, half } = self.mesh.packing;
        let radius = libm::sqrtf(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
        (
            self.placement.apply(centre),
            radius * self.placement.scale(),
        )
    }
}

impl FileScene {
    /// The camera for a `width x height` target, its depth range around
    /// the objects.
    ///
    /// # Errors
    /// A camera the core refuses (the eye on the target, say).
    pub fn camera(&self, width: u32, height: u32) -> Result<Camera, String> {
        self.camera_seen_from(&self.camera, width, height)?
            .build()
            .map_err(|e| format!("camera: {e}"))
    }

    /// The camera `spec` (the file's, or one turned about its target) on
    /// a `width x height` target, its depth range around the objects: what
    /// firmware needs to build the same camera.
    ///
    /// # Errors
    /// A camera the core refuses (the eye on the target, say).
    pub fn camera_seen_from(
        &self,
        spec: &CameraSpec,
        width: u32,
        height: u32,
    ) -> Result<CameraBuilder, String> {
        let c = spec;
        let builder = |near: f32, far: f32| {
            Camera::builder()
                .eye(c.eye)
                .target(c.target)
                .up(c.up)
                .fov_y_deg(c.fov_y_deg)
                .viewport(width, height)
                .depth_range(near, far)
        };
        let build = |b: CameraBuilder| b.build().map_err(|e| format!("camera: {e:?}"));
        let probe = build(builder(1e-3, 1e6))?;
        let (near, far) = DepthRange::around(&probe, self.objects.iter().map(SceneObject::reach))
            .map_or((0.1, 100.0), |d| {
                ((d.near * 0.9).max(1e-3), d.far * 1.1 + 1e-3)
            });
        let chosen = builder(near, far);
        build(chosen)?;
        Ok(chosen)
    }
}
