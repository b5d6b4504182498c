//! The scene: a mesh given as slices, and the per-frame node cache.
//!
//! Each frame, [`Frame::prepare`] projects every vertex, snaps it, lights it
//! once, and lights every edge midpoint once, so triangles that share a
//! vertex or an edge share its node. Storage is the caller's:
//!
//! | what                     | per        | bytes                       |
//! |--------------------------|------------|-----------------------------|
//! | [`VertexNode`]           | vertex     | `size_of::<VertexNode>()` (32) |
//! | midpoint intensities     | edge       | 4                           |
//! | edge map (`[u32; 3]`)    | triangle   | 12, built once per mesh     |
//!
//! A closed mesh of V vertices has about 3V edges and 2V triangles: about
//! 32 V + 12 V = 44 V bytes per frame plus 24 V for the edge map, which
//! does not change and can live in flash. Without an [`EdgeCache`] the
//! midpoints are lit per triangle instead (3 lightings per triangle, no
//! storage). Adaptive plans are render state, one byte per triangle
//! ([`crate::render::RenderStorage`]).

use crate::camera::Camera;
use crate::intensity::Intensity;
use crate::light::{Lighting, Material, ReflectionModel};
use crate::point::SubpixelPoint;
use crate::vector::Vec3q;

/// Why a mesh or a frame was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneError {
    /// `normals.len() != positions.len()`.
    NormalCount,
    /// A triangle names a vertex that does not exist.
    IndexOutOfRange,
    /// Caller storage is shorter than the mesh needs.
    StorageTooSmall,
    /// The light direction is zero or not finite.
    BadLight,
}

/// A triangle mesh with one normal per vertex, borrowed.
#[derive(Clone, Copy, Debug)]
pub struct Mesh<'a> {
    positions: &'a [[f32; 3]],
    normals: &'a [[f32; 3]],
    triangles: &'a [[u16; 3]],
}

impl<'a> Mesh<'a> {
    /// A mesh, validated: one normal per position, every index in range.
    ///
    /// # Errors
    /// [`SceneError::NormalCount`], [`SceneError::IndexOutOfRange`].
    pub fn new(
        positions: &'a [[f32; 3]],
        normals: &'a [[f32; 3]],
        triangles: &'a [[u16; 3]],
    ) -> Result<Mesh<'a>, SceneError> {
        if normals.len() != positions.len() {
            return Err(SceneError::NormalCount);
        }
        if triangles
            .iter()
            .flatten()
            .any(|&i| usize::from(i) >= positions.len())
        {
            return Err(SceneError::IndexOutOfRange);
        }
        Ok(Mesh {
            positions,
            normals,
            triangles,
        })
    }

    /// Vertex positions.
    #[must_use]
    pub const fn positions(&self) -> &'a [[f32; 3]] {
        self.positions
    }

    /// Triangles as vertex indices.
    #[must_use]
    pub const fn triangles(&self) -> &'a [[u16; 3]] {
        self.triangles
    }
}

/// One half-edge while the edge map is built: its vertices (low, high)
/// and its slot `3 * triangle + k`.
pub type EdgeKey = (u16, u16, u32);

/// Builds the edge map: for triangle `t`, `map[t][k]` is the index of its
/// edge from vertex `k` to vertex `k + 1`, shared by every triangle with
/// that edge. Returns the number of edges. `scratch` needs `3 T` entries,
/// `map` `T`. `O(T log T)`, no allocation.
///
/// # Errors
/// [`SceneError::StorageTooSmall`].
pub fn build_edge_map(
    triangles: &[[u16; 3]],
    scratch: &mut [EdgeKey],
    map: &mut [[u32; 3]],
) -> Result<usize, SceneError> {
    let n = triangles.len();
    if scratch.len() < 3 * n || map.len() < n {
        return Err(SceneError::StorageTooSmall);
    }
    let scratch = &mut scratch[..3 * n];
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            scratch[3 * t + k] = (a.min(b), a.max(b), (3 * t + k) as u32);
        }
    }
    scratch.sort_unstable();
    let mut edges = 0usize;
    for i in 0..scratch.len() {
        if i > 0 && (scratch[i].0, scratch[i].1) != (scratch[i - 1].0, scratch[i - 1].1) {
            edges += 1;
        }
        let slot = scratch[i].2 as usize;
        map[slot / 3][slot % 3] = edges as u32;
    }
    Ok(if n == 0 { 0 } else { edges + 1 })
}

/// A vertex as the frame sees it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct VertexNode {
    /// Snapped screen position; `None` when the vertex is behind the
    /// camera, outside the guard band or not finite.
    pub position: Option<SubpixelPoint>,
    /// Depth, Q15.16 in `0 ..= 32767` units, 0 nearest (`1/w` mapped
    /// linearly over the frame's vertices, so it is affine on screen).
    pub depth: i32,
    /// Unit normal in the screen frame.
    pub normal: Vec3q,
    /// Light at the vertex.
    pub intensity: Intensity,
}

/// The midpoint cache: the mesh's edge map and one intensity per edge.
#[derive(Debug)]
pub struct EdgeCache<'m, 's> {
    /// The edge map of [`build_edge_map`], one entry per triangle.
    pub map: &'m [[u32; 3]],
    /// One intensity per edge of the map.
    pub midpoints: &'s mut [Intensity],
}

/// The caller's per-frame storage.
#[derive(Debug)]
pub struct FrameStorage<'m, 's> {
    /// One per mesh vertex.
    pub vertices: &'s mut [VertexNode],
    /// The midpoint cache, or `None` to light midpoints per triangle.
    pub edges: Option<EdgeCache<'m, 's>>,
}

/// Largest depth value, in whole units.
pub const DEPTH_MAX: i32 = 32767;

/// One frame: the lit nodes of a mesh seen by a camera.
#[derive(Debug)]
pub struct Frame<'m, 's> {
    mesh: Mesh<'m>,
    /// The edge map and its lit midpoints.
    edges: Option<(&'m [[u32; 3]], &'s [Intensity])>,
    vertices: &'s [VertexNode],
    lighting: Lighting,
    width: u32,
    height: u32,
}

/// The nodes of one triangle, ready for setup.
#[derive(Clone, Copy, Debug)]
pub struct TriangleNodes {
    /// Snapped positions.
    pub position: [SubpixelPoint; 3],
    /// Vertex depths (see [`VertexNode::depth`]).
    pub depth: [i32; 3],
    /// Unit vertex normals.
    pub normal: [Vec3q; 3],
    /// Vertex intensities.
    pub vertex: [Intensity; 3],
}

impl<'m, 's> Frame<'m, 's> {
    /// Projects, snaps and lights every node of `mesh`. `light` is the
    /// direction towards the light in world space.
    ///
    /// # Errors
    /// [`SceneError::StorageTooSmall`], [`SceneError::BadLight`].
    pub fn prepare(
        mesh: Mesh<'m>,
        camera: &Camera,
        light: [f32; 3],
        model: ReflectionModel,
        material: Material,
        storage: FrameStorage<'m, 's>,
    ) -> Result<Frame<'m, 's>, SceneError> {
        let (nv, nt) = (mesh.positions.len(), mesh.triangles.len());
        if storage.vertices.len() < nv || storage.edges.as_ref().is_some_and(|e| e.map.len() < nt) {
            return Err(SceneError::StorageTooSmall);
        }
        let light_q = normalise_f32(camera.direction_to_screen(light))
            .and_then(Vec3q::from_f32)
            .ok_or(SceneError::BadLight)?;
        let lighting = Lighting::new(light_q, model, material).ok_or(SceneError::BadLight)?;
        let vertices = &mut storage.vertices[..nv];

        // Pass 1: project, keep 1/w range.
        let mut inv_w_range = (f32::INFINITY, f32::NEG_INFINITY);
        let mut inv_w = |node: &mut VertexNode, p: [f32; 3]| -> f32 {
            let s = camera.project(p);
            node.position = s.and_then(|s| SubpixelPoint::snap(s.x, s.y));
            match (s, node.position) {
                (Some(s), Some(_)) => {
                    let r = 1.0 / s.w;
                    inv_w_range = (inv_w_range.0.min(r), inv_w_range.1.max(r));
                    r
                }
                _ => 0.0,
            }
        };
        for (node, (&p, &n)) in vertices
            .iter_mut()
            .zip(mesh.positions.iter().zip(mesh.normals))
        {
            let r = inv_w(node, p);
            // 1/w is parked in the depth field until the range is known.
            node.depth = r.to_bits() as i32;
            node.normal = Vec3q::from_f32(camera.direction_to_screen(n))
                .and_then(Vec3q::normalised)
                .unwrap_or(Vec3q::ZERO);
            node.intensity = lighting.intensity(node.normal);
        }
        // Pass 2: depth = (1/w_near - 1/w) / (1/w_near - 1/w_far) in 0..=DEPTH_MAX.
        let (far, near) = inv_w_range;
        let span = near - far;
        for node in vertices.iter_mut() {
            let r = f32::from_bits(node.depth as u32);
            let t = if span > 0.0 { (near - r) / span } else { 0.0 };
            let units = libm::roundf(t.clamp(0.0, 1.0) * DEPTH_MAX as f32) as i32;
            node.depth = units << 16;
        }

        let edges = match storage.edges {
            Some(EdgeCache { map, midpoints }) => {
                let edges = map
                    .iter()
                    .flatten()
                    .map(|&e| e as usize + 1)
                    .max()
                    .unwrap_or(0);
                if midpoints.len() < edges {
                    return Err(SceneError::StorageTooSmall);
                }
                let mid = &mut midpoints[..edges];
                for (tri, ids) in mesh.triangles.iter().zip(map) {
                    for k in 0..3 {
                        let (a, b) = (tri[k], tri[(k + 1) % 3]);
                        mid[ids[k] as usize] = lighting.midpoint_intensity(
                            vertices[usize::from(a)].normal,
                            vertices[usize::from(b)].normal,
                        );
                    }
                }
                Some((map, &*mid))
            }
            None => None,
        };
        Ok(Frame {
            mesh,
            edges,
            vertices,
            lighting,
            width: camera.width(),
            height: camera.height(),
        })
    }

    /// The mesh.
    #[must_use]
    pub const fn mesh(&self) -> &Mesh<'m> {
        &self.mesh
    }

    /// The frame's lighting.
    #[must_use]
    pub const fn lighting(&self) -> &Lighting {
        &self.lighting
    }

    /// Target width.
    #[must_use]
    pub const fn width(&self) -> u32 {
        self.width
    }

    /// Target height.
    #[must_use]
    pub const fn height(&self) -> u32 {
        self.height
    }

    /// The prepared vertex nodes.
    #[must_use]
    pub const fn vertices(&self) -> &[VertexNode] {
        self.vertices
    }

    /// The nodes of triangle `t`, or `None` when a vertex is invalid.
    #[must_use]
    pub fn triangle(&self, t: usize) -> Option<TriangleNodes> {
        let tri = self.mesh.triangles.get(t)?;
        let nodes = tri.map(|i| self.vertices[usize::from(i)]);
        Some(TriangleNodes {
            position: [nodes[0].position?, nodes[1].position?, nodes[2].position?],
            depth: nodes.map(|n| n.depth),
            normal: nodes.map(|n| n.normal),
            vertex: nodes.map(|n| n.intensity),
        })
    }

    /// The three midpoint intensities of triangle `t` (edges 01, 12, 20):
    /// from the cache, or lit now when there is no edge map.
    #[must_use]
    pub fn midpoints(&self, t: usize, nodes: &TriangleNodes) -> [Intensity; 3] {
        match self.edges {
            Some((map, midpoints)) => map[t].map(|e| midpoints[e as usize]),
            None => [0, 1, 2].map(|k| {
                self.lighting
                    .midpoint_intensity(nodes.normal[k], nodes.normal[(k + 1) % 3])
            }),
        }
    }
}

/// `v / |v|` in f32; `None` for zero or non-finite vectors.
fn normalise_f32(v: [f32; 3]) -> Option<[f32; 3]> {
    let len = libm::sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    (len > 0.0 && len.is_finite()).then(|| v.map(|c| c / len))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_memory_table_is_true() {
        assert_eq!(core::mem::size_of::<VertexNode>(), 32);
        assert_eq!(core::mem::size_of::<Intensity>(), 4);
    }

    #[test]
    fn shared_edges_get_one_index() {
        let tris = [[0u16, 1, 2], [2, 1, 3]];
        let mut scratch = [(0, 0, 0); 6];
        let mut map = [[0u32; 3]; 2];
        assert_eq!(build_edge_map(&tris, &mut scratch, &mut map), Ok(5));
        // Edge 1-2 is edge 1 of the first triangle and edge 0 of the second.
        assert_eq!(map[0][1], map[1][0]);
        let mut all: heapless::Vec<u32, 6> = map.iter().flatten().copied().collect();
        all.sort_unstable();
        assert_eq!(&all[..], &[0, 1, 2, 2, 3, 4]);
        assert_eq!(
            build_edge_map(&tris, &mut scratch[..5], &mut map),
            Err(SceneError::StorageTooSmall)
        );
    }

    #[test]
    fn bad_meshes_are_refused() {
        let p = [[0.0f32; 3]; 3];
        assert_eq!(
            Mesh::new(&p, &p[..2], &[[0, 1, 2]]).err(),
            Some(SceneError::NormalCount)
        );
        assert_eq!(
            Mesh::new(&p, &p, &[[0, 1, 3]]).err(),
            Some(SceneError::IndexOutOfRange)
        );
        assert!(Mesh::new(&[], &[], &[]).is_ok());
    }
}
