//! The peer: the `euc` crate (a Rust software rasteriser) drawing the same
//! mesh with the same camera, light and material, with a per-pixel
//! Blinn-Phong fragment shader in f32. Used for speed (benches) and for
//! accuracy against the same f64 reference (the report). euc interpolates
//! the normal perspective-correctly, the reference (like the core) in
//! screen space; on these scenes the difference is part of what is
//! measured.

use crate::scenes::Scene;
use euc::buffer::Buffer2d;
use euc::rasterizer::{BackfaceCullingEnabled, Triangles};
use euc::{Pipeline, Target};
use glam::{Mat4, Vec3, Vec4};

/// One frame's pipeline state.
struct Blinn<'a> {
    view_proj: Mat4,
    view: Mat4,
    positions: &'a [[f32; 3]],
    normals: &'a [[f32; 3]],
    light: Vec3,
    half: Vec3,
    k: [f32; 4],
}

impl Pipeline for Blinn<'_> {
    type Vertex = u32;
    type VsOut = (f32, f32, f32);
    type Pixel = u8;

    #[inline(always)]
    fn vert(&self, index: &u32) -> ([f32; 4], (f32, f32, f32)) {
        let i = *index as usize;
        let p = self.positions[i];
        let clip = self.view_proj * Vec4::new(p[0], p[1], p[2], 1.0);
        // Normals in the screen frame (x right, y down, z to the viewer).
        let n = self.view.transform_vector3(Vec3::from(self.normals[i]));
        (clip.to_array(), (n.x, -n.y, n.z))
    }

    #[inline(always)]
    fn frag(&self, n: &(f32, f32, f32)) -> u8 {
        let n = Vec3::new(n.0, n.1, n.2).normalize_or_zero();
        let nl = n.dot(self.light);
        let mut i = self.k[0];
        if nl > 0.0 {
            i += self.k[1] * nl + self.k[2] * n.dot(self.half).max(0.0).powf(self.k[3]);
        }
        (i.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
    }
}

/// A reusable peer renderer for one scene and target size.
pub struct EucFrame<'a> {
    pipeline: Blinn<'a>,
    indices: Vec<u32>,
    colour: Buffer2d<u8>,
    depth: Buffer2d<f32>,
    size: (u32, u32),
}

impl std::fmt::Debug for EucFrame<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EucFrame")
            .field("size", &self.size)
            .finish()
    }
}

impl<'a> EucFrame<'a> {
    /// The peer set up for `scene` at `width x height`.
    #[must_use]
    pub fn new(scene: &'a Scene, width: u32, height: u32) -> Self {
        let c = scene.camera_builder();
        let view = Mat4::look_at_rh(Vec3::from(c.eye), Vec3::from(c.target), Vec3::from(c.up));
        let proj = Mat4::perspective_rh_gl(c.fov_y, width as f32 / height as f32, c.near, c.far);
        let to_screen = |d: [f32; 3]| {
            let v = view.transform_vector3(Vec3::from(d));
            Vec3::new(v.x, -v.y, v.z).normalize()
        };
        let light = to_screen(scene.light);
        let half = (light + Vec3::Z).normalize();
        let [ka, kd, ks, n] = scene.coefficients;
        EucFrame {
            pipeline: Blinn {
                view_proj: proj * view,
                view,
                positions: &scene.mesh.positions,
                normals: &scene.mesh.normals,
                light,
                half,
                k: [ka, kd, ks, n.round()],
            },
            indices: scene
                .mesh
                .triangles
                .iter()
                .flat_map(|t| t.map(u32::from))
                .collect(),
            colour: Buffer2d::new([width as usize, height as usize], 0),
            depth: Buffer2d::new([width as usize, height as usize], 1.0),
            size: (width, height),
        }
    }

    /// Draws one frame (clearing first) and returns the 8-bit intensities,
    /// row-major; 0 where nothing is drawn.
    pub fn render(&mut self) -> &[u8] {
        self.colour.clear(0);
        self.depth.clear(1.0);
        self.pipeline
            .draw::<Triangles<Buffer2d<f32>, BackfaceCullingEnabled>, _>(
                &self.indices,
                &mut self.colour,
                Some(&mut self.depth),
            );
        self.colour.as_ref()
    }

    /// Which pixels the last frame drew (via the depth buffer).
    #[must_use]
    pub fn covered(&self) -> Vec<bool> {
        self.depth.as_ref().iter().map(|&d| d < 1.0).collect()
    }
}
