//! One frame of one mesh: every vertex projected once, and the nodes a
//! render draws lit once, on demand.
//!
//! [`Frame::prepare`] projects every vertex ([`crate::projection`]). A
//! render then lights only what it draws: the vertices of the triangles
//! that survive culling and clipping ([`Frame::light_vertices`]), and the
//! edge midpoints of the triangles whose surface needs them
//! ([`Frame::light_midpoints`]). A node shared by several triangles is lit
//! once per render. Storage is the caller's:
//!
//! | what                     | per        | bytes                       |
//! |--------------------------|------------|-----------------------------|
//! | [`VertexNode`]           | vertex     | `size_of::<VertexNode>()` (28) |
//! | midpoint intensities     | edge       | 4                           |
//!
//! Without an [`EdgeCache`] the midpoints are lit per triangle instead
//! (3 lightings per triangle, no storage).

use crate::camera::Camera;
use crate::error::{FrameError, LightError, Storage, StorageTooSmall};
use crate::intensity::Intensity;
use crate::light::{Light, Lighting, Lit, Material, ReflectionModel};
use crate::mesh::Mesh;
use crate::placement::Placement;
use crate::point::{GridTriangle, SubpixelPoint};
use crate::projection::{DepthRange, ProjectedVertex, Projection};
use crate::raster::{self, Bounds, Cull, Reject};
use crate::vector::Vec3q;

/// The midpoint cache: the mesh's edge map and one intensity per edge.
#[derive(Debug)]
pub struct EdgeCache<'m, 's> {
    /// The edge map of [`crate::mesh::build_edge_map`], one entry per triangle.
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

/// A vertex as the frame sees it: 28 bytes, invalid and unlit states kept
/// in sentinels rather than tags.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexNode {
    /// Snapped screen position (meaningful when the depth is valid).
    position: SubpixelPoint,
    /// Depth, Q15.15, or [`INVALID_DEPTH`] when the vertex is invalid,
    /// nearer than the near plane or outside the guard band.
    depth: i32,
    /// Unit normal in the screen frame, once lit.
    normal: Vec3q,
    /// Light at the vertex, or [`UNLIT`] until this render lights it.
    intensity: Intensity,
}

/// The depth of a vertex that projects nowhere: depths are never negative.
const INVALID_DEPTH: i32 = -1;

impl VertexNode {
    /// A node not projected yet (for static storage).
    pub const EMPTY: VertexNode = VertexNode {
        position: SubpixelPoint::new(0, 0),
        depth: INVALID_DEPTH,
        normal: Vec3q::ZERO,
        intensity: UNLIT,
    };

    /// The node of a projection, not lit.
    const fn of(projected: Option<ProjectedVertex>) -> VertexNode {
        match projected {
            Some(p) => VertexNode {
                position: p.position,
                depth: p.depth,
                ..VertexNode::EMPTY
            },
            None => VertexNode::EMPTY,
        }
    }

    /// Where the vertex projects, or `None` when it is invalid.
    #[must_use]
    #[inline]
    pub const fn projected(&self) -> Option<ProjectedVertex> {
        if self.depth == INVALID_DEPTH {
            None
        } else {
            Some(ProjectedVertex {
                position: self.position,
                depth: self.depth,
            })
        }
    }

    /// The unit normal and the light, once lit in this render.
    #[must_use]
    pub fn lit(&self) -> Option<(Vec3q, Intensity)> {
        (self.intensity != UNLIT).then_some((self.normal, self.intensity))
    }
}

impl Default for VertexNode {
    fn default() -> VertexNode {
        VertexNode::EMPTY
    }
}

/// A node not lit yet in this render: lighting is never negative.
const UNLIT: Intensity = Intensity::from_bits(i32::MIN);

/// One frame: the projected nodes of a mesh seen by a camera.
#[derive(Debug)]
pub struct Frame<'m, 's> {
    mesh: Mesh<'m>,
    projection: Projection,
    /// The edge map and its midpoints.
    edges: Option<(&'m [[u32; 3]], &'s mut [Intensity])>,
    vertices: &'s mut [VertexNode],
    lighting: Lighting,
    width: u32,
    height: u32,
}

/// A frame's edge midpoints, lit on demand while its lighting is
/// borrowed ([`Frame::split_lighting`]).
#[derive(Debug)]
pub struct MidpointLight<'a> {
    lighting: &'a Lighting,
    edges: Option<(&'a [[u32; 3]], &'a mut [Intensity])>,
}

impl MidpointLight<'_> {
    /// The three midpoint intensities of triangle `t` (edges 01, 12, 20),
    /// each lit once per render: those of the cache lit now if they are
    /// not yet (without a cache, lit now).
    pub fn lit(&mut self, t: usize, nodes: &TriangleNodes) -> [Intensity; 3] {
        let lighting = self.lighting;
        let light = |k: usize| nodes.midpoint_light(lighting, k);
        let Some((map, mid)) = &mut self.edges else {
            return [0, 1, 2].map(light);
        };
        let Some(edges) = map.get(t) else {
            return [Intensity::ZERO; 3];
        };
        [0, 1, 2].map(|k| {
            let slot = &mut mid[edges[k] as usize];
            if *slot == UNLIT {
                *slot = light(k);
            }
            *slot
        })
    }
}

/// How the camera sees one object: the camera, where the object stands,
/// and the depth range its keys share with the other objects of the
/// frame (`None`: its own).
#[derive(Clone, Copy, Debug)]
pub struct ObjectView<'c> {
    /// The camera.
    pub camera: &'c Camera,
    /// The object's model transform.
    pub placement: Placement,
    /// The shared depth range.
    pub depth: Option<DepthRange>,
}

/// The nodes of one triangle, ready for setup.
#[derive(Clone, Copy, Debug)]
pub struct TriangleNodes {
    /// Snapped positions.
    pub position: [SubpixelPoint; 3],
    /// Vertex depths, Q15.15 (see [`ProjectedVertex::depth`]).
    pub depth: [i32; 3],
    /// Unit vertex normals.
    pub normal: [Vec3q; 3],
    /// Vertex intensities.
    pub vertex: [Intensity; 3],
}

impl TriangleNodes {
    /// The light at the midpoint of edge `k` (from vertex `k` to `k + 1`)
    /// under `lighting`, from the two vertex normals.
    #[inline]
    fn midpoint_light(&self, lighting: &Lighting, k: usize) -> Intensity {
        lighting.midpoint_intensity(self.normal[k], self.normal[(k + 1) % 3])
    }
}

impl<'m, 's> Frame<'m, 's> {
    /// Projects every vertex of `mesh`. `light` is the direction towards
    /// the light in world space.
    ///
    /// # Errors
    /// [`FrameError`]: the storage or the light.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn prepare(
        mesh: Mesh<'m>,
        camera: &Camera,
        light: [f32; 3],
        model: ReflectionModel,
        material: Material,
        storage: FrameStorage<'m, 's>,
    ) -> Result<Frame<'m, 's>, FrameError> {
        let view = ObjectView {
            camera,
            placement: Placement::IDENTITY,
            depth: None,
        };
        Frame::prepare_placed(mesh, &view, light, model, material, storage)
    }

    /// As [`Frame::prepare`], for a mesh placed in the world and seen as
    /// `view` says: the light stays in world space, the normals turn with
    /// the placement, and the depth keys span `view.depth`.
    ///
    /// # Errors
    /// [`FrameError`]: the storage or the light.
    pub fn prepare_placed(
        mesh: Mesh<'m>,
        view: &ObjectView<'_>,
        light: [f32; 3],
        model: ReflectionModel,
        material: Material,
        storage: FrameStorage<'m, 's>,
    ) -> Result<Frame<'m, 's>, FrameError> {
        let light = Light::directional(light).with_model(model);
        let lighting = screen_lighting(view.camera, &light, material)?;
        Ok(Frame::prepare_lit(mesh, view, lighting, storage)?)
    }

    /// As [`Frame::prepare_placed`], lit by `lighting` (in the screen frame
    /// of `view`'s camera, [`screen_lighting`]).
    ///
    /// # Errors
    /// [`StorageTooSmall`] naming the vertices, the edge map or the
    /// midpoints.
    pub fn prepare_lit(
        mesh: Mesh<'m>,
        view: &ObjectView<'_>,
        lighting: Lighting,
        storage: FrameStorage<'m, 's>,
    ) -> Result<Frame<'m, 's>, StorageTooSmall> {
        let camera = view.camera;
        let (nv, nt) = (mesh.positions().len(), mesh.triangles().len());
        StorageTooSmall::check(Storage::Vertices, nv, storage.vertices.len())?;
        if let Some(e) = &storage.edges {
            StorageTooSmall::check(Storage::Triangles, nt, e.map.len())?;
        }
        let projection = Projection::placed(camera, mesh.bounds(), &view.placement, view.depth);
        let vertices = &mut storage.vertices[..nv];
        for (node, &q) in vertices.iter_mut().zip(mesh.positions()) {
            *node = VertexNode::of(projection.vertex(q));
        }
        let edges = match storage.edges {
            Some(EdgeCache { map, midpoints }) => {
                let count = map[..nt]
                    .iter()
                    .flatten()
                    .map(|&e| e as usize + 1)
                    .max()
                    .unwrap_or(0);
                StorageTooSmall::check(Storage::Edges, count, midpoints.len())?;
                Some((&map[..nt], &mut midpoints[..count]))
            }
            None => None,
        };
        Ok(Frame {
            mesh,
            projection,
            edges,
            vertices,
            lighting,
            width: camera.width(),
            height: camera.height(),
        })
    }

    /// Another layer of `first`: the same mesh seen the same way, lit
    /// with `material`. Its nodes are copied from `first`'s, not projected
    /// again; [`Frame::light_vertices_as`] takes their normals from
    /// `first` too. The same bits as [`Frame::prepare_placed`] with
    /// `first`'s view and light.
    ///
    /// # Errors
    /// [`StorageTooSmall`] naming the vertices, the edge map or the
    /// midpoints.
    pub fn layer_of(
        first: &Frame<'m, '_>,
        material: Material,
        storage: FrameStorage<'m, 's>,
    ) -> Result<Frame<'m, 's>, StorageTooSmall> {
        Frame::layer_lit(first, first.lighting.with_material(material), storage)
    }

    /// Another layer of `first`, as [`Frame::layer_of`], lit by
    /// `lighting` (in `first`'s screen frame, [`screen_lighting`]): a
    /// further light's diffuse term, say.
    ///
    /// # Errors
    /// [`StorageTooSmall`] naming the vertices, the edge map or the
    /// midpoints.
    pub fn layer_lit(
        first: &Frame<'m, '_>,
        lighting: Lighting,
        storage: FrameStorage<'m, 's>,
    ) -> Result<Frame<'m, 's>, StorageTooSmall> {
        let (nv, nt) = (first.vertices.len(), first.mesh.triangles().len());
        let edges = match storage.edges {
            Some(EdgeCache { map, midpoints }) => {
                let count = first.edges.as_ref().map_or(0, |(_, m)| m.len());
                StorageTooSmall::check(Storage::Triangles, nt, map.len())?;
                StorageTooSmall::check(Storage::Edges, count, midpoints.len())?;
                Some((&map[..nt], &mut midpoints[..count]))
            }
            None => None,
        };
        StorageTooSmall::check(Storage::Vertices, nv, storage.vertices.len())?;
        let vertices = &mut storage.vertices[..nv];
        for (node, from) in vertices.iter_mut().zip(first.vertices.iter()) {
            *node = VertexNode::of(from.projected());
        }
        Ok(Frame {
            mesh: first.mesh,
            projection: first.projection,
            edges,
            vertices,
            lighting,
            width: first.width,
            height: first.height,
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

    /// The vertex nodes.
    #[must_use]
    pub fn vertices(&self) -> &[VertexNode] {
        self.vertices
    }

    /// Starts a render: nothing is lit yet (a store per node).
    pub fn begin_render(&mut self) {
        self.vertices.iter_mut().for_each(|v| v.intensity = UNLIT);
        if let Some((_, mid)) = &mut self.edges {
            mid.fill(UNLIT);
        }
    }

    /// The projected corners of triangle `t`, or `None` when one is invalid.
    #[must_use]
    #[inline]
    pub fn positions(&self, t: usize) -> Option<[SubpixelPoint; 3]> {
        let tri = self.mesh.triangles().get(t)?;
        let p = |k: usize| {
            let v = &self.vertices[usize::from(tri[k])];
            (v.depth != INVALID_DEPTH).then_some(v.position)
        };
        Some([p(0)?, p(1)?, p(2)?])
    }

    /// Culls triangle `t` for the frame's target ([`raster::cull`]); its
    /// corners are projected, so within the guard band, unchecked.
    ///
    /// # Errors
    /// [`Reject`] says why the triangle has no pixels; an invalid corner
    /// is [`Reject::Outside`].
    #[inline]
    pub fn cull(&self, t: usize, cull: Cull) -> Result<Bounds, Reject> {
        match self.positions(t) {
            Some(p) => {
                raster::cull_within_band(&GridTriangle::new(p), self.width, self.height, cull)
            }
            None => Err(Reject::Outside),
        }
    }

    /// Lights the vertices of triangle `t` that this render has not lit.
    pub fn light_vertices(&mut self, t: usize) {
        self.light_vertices_from(t, None);
    }

    /// Lights the vertices of triangle `t` that this render has not lit,
    /// as [`Frame::light_vertices`] does, taking the normals `first` (the
    /// frame this one is a layer of, [`Frame::layer_of`]) has lit.
    pub fn light_vertices_as(&mut self, t: usize, first: &Frame<'_, '_>) {
        self.light_vertices_from(t, Some(first.vertices));
    }

    /// Lights the vertices of triangle `t` not lit yet, each with the unit
    /// normal `lit` holds for it once lit there, else its own projected
    /// normal.
    #[inline(always)]
    fn light_vertices_from(&mut self, t: usize, lit: Option<&[VertexNode]>) {
        let Some(&tri) = self.mesh.triangles().get(t) else {
            return;
        };
        for i in tri.map(usize::from) {
            let from = match lit {
                // A first frame of fewer vertices: nothing more is lit.
                Some(l) => match l.get(i) {
                    Some(v) => Some(v),
                    None => return,
                },
                None => None,
            };
            if self.vertices[i].intensity != UNLIT {
                continue;
            }
            let unit = match from.and_then(VertexNode::lit) {
                Some((n, _)) => n,
                None => self
                    .projection
                    .normal(self.mesh.normals()[i])
                    .normalised()
                    .unwrap_or(Vec3q::ZERO),
            };
            let node = &mut self.vertices[i];
            node.normal = unit;
            node.intensity = self.lighting.intensity(unit);
        }
    }

    /// Lights the edge midpoints of triangle `t` not lit in this render,
    /// into the cache (without one, [`Frame::midpoints`] lights them).
    /// Its vertices must be lit.
    pub fn light_midpoints(&mut self, t: usize) {
        let Some(&tri) = self.mesh.triangles().get(t) else {
            return;
        };
        let Some((map, mid)) = &mut self.edges else {
            return;
        };
        for k in 0..3 {
            let e = map[t][k] as usize;
            if mid[e] == UNLIT {
                let (a, b) = (usize::from(tri[k]), usize::from(tri[(k + 1) % 3]));
                mid[e] = self
                    .lighting
                    .midpoint_intensity(self.vertices[a].normal, self.vertices[b].normal);
            }
        }
    }

    /// The nodes of triangle `t`, or `None` when a vertex is invalid or not
    /// lit in this render.
    #[must_use]
    pub fn triangle(&self, t: usize) -> Option<TriangleNodes> {
        let tri = self.mesh.triangles().get(t)?;
        let [a, b, c] = tri.map(|i| &self.vertices[usize::from(i)]);
        let valid = |n: &VertexNode| n.depth != INVALID_DEPTH && n.intensity != UNLIT;
        if !(valid(a) && valid(b) && valid(c)) {
            return None;
        }
        Some(TriangleNodes {
            position: [a.position, b.position, c.position],
            depth: [a.depth, b.depth, c.depth],
            normal: [a.normal, b.normal, c.normal],
            vertex: [a.intensity, b.intensity, c.intensity],
        })
    }

    /// The three midpoint intensities of triangle `t` (edges 01, 12, 20),
    /// each lit once per render: those of the cache lit now if they are
    /// not yet (without a cache, lit now).
    pub fn lit_midpoints(&mut self, t: usize, nodes: &TriangleNodes) -> [Intensity; 3] {
        self.split_lighting().1.lit(t, nodes)
    }

    /// The frame's lighting, and its midpoints to light as
    /// [`Frame::lit_midpoints`] does, both at once: a setup reads the one
    /// while it lights the other, without a copy of the lighting.
    pub fn split_lighting(&mut self) -> (&Lighting, MidpointLight<'_>) {
        let edges = self.edges.as_mut().map(|(map, mid)| (&**map, &mut **mid));
        let lighting = &self.lighting;
        (lighting, MidpointLight { lighting, edges })
    }

    /// The three midpoint intensities of triangle `t` (edges 01, 12, 20):
    /// from the cache (lit by [`Frame::light_midpoints`]), or lit now when
    /// there is no edge map.
    #[must_use]
    pub fn midpoints(&self, t: usize, nodes: &TriangleNodes) -> [Intensity; 3] {
        match &self.edges {
            Some((map, mid)) => [0, 1, 2].map(|k| {
                let i = mid[map[t][k] as usize];
                if i == UNLIT {
                    // Not asked for: light it now, with the same bits.
                    nodes.midpoint_light(&self.lighting, k)
                } else {
                    i
                }
            }),
            None => [0, 1, 2].map(|k| nodes.midpoint_light(&self.lighting, k)),
        }
    }
}

/// The lighting of `lit` on `material` as `camera` sees it: every light's
/// direction turned into the screen frame ([`Lighting::of_lit`]).
///
/// # Errors
/// [`LightError`], as [`Lighting::of_lit`].
pub fn screen_lighting(
    camera: &Camera,
    lit: &(impl Lit + ?Sized),
    material: Material,
) -> Result<Lighting, LightError> {
    let screen =
        |d: [f32; 3]| normalise_f32(camera.direction_to_screen(d)).and_then(Vec3q::from_f32);
    Lighting::of_lit(lit, screen, material)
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
        assert_eq!(core::mem::size_of::<VertexNode>(), 28);
        assert_eq!(core::mem::size_of::<Intensity>(), 4);
    }
}
