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
use crate::light::{Light, Lighting, Lit, Material, ReflectionModel, Tint};
use crate::mesh::Mesh;
use crate::num::mul_full;
use crate::placement::Placement;
use crate::point::{GridTriangle, SubpixelPoint};
use crate::projection::{DepthRange, ProjectedVertex, Projection, Unprojected};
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
    /// Depth, Q15.15, or [`INVALID_DEPTH`] when the vertex is invalid or
    /// outside the guard band, [`BEHIND_DEPTH`] when it is nearer than
    /// the near plane.
    depth: i32,
    /// Unit normal in the screen frame, once lit.
    normal: Vec3q,
    /// Light at the vertex, or [`UNLIT`] until this render lights it.
    intensity: Intensity,
}

/// The depth of a vertex that projects nowhere: depths are never negative.
const INVALID_DEPTH: i32 = -1;

/// The depth of a vertex nearer than the near plane: its triangles are
/// clipped there ([`Frame::near_pieces`]).
const BEHIND_DEPTH: i32 = -2;

/// The depth of a vertex beyond the far plane: its triangles are dropped.
const BEYOND_DEPTH: i32 = -3;

impl VertexNode {
    /// A node not projected yet (for static storage).
    pub const EMPTY: VertexNode = VertexNode {
        position: SubpixelPoint::new(0, 0),
        depth: INVALID_DEPTH,
        normal: Vec3q::ZERO,
        intensity: UNLIT,
    };

    /// The node of a projection, not lit.
    const fn of(projected: Result<ProjectedVertex, Unprojected>) -> VertexNode {
        match projected {
            Ok(p) => VertexNode {
                position: p.position,
                depth: p.depth,
                ..VertexNode::EMPTY
            },
            Err(Unprojected::Behind) => VertexNode {
                depth: BEHIND_DEPTH,
                ..VertexNode::EMPTY
            },
            Err(Unprojected::Beyond) => VertexNode {
                depth: BEYOND_DEPTH,
                ..VertexNode::EMPTY
            },
            Err(Unprojected::Outside) => VertexNode::EMPTY,
        }
    }

    /// Where the vertex projects, or `None` when it is invalid or nearer
    /// than the near plane.
    #[must_use]
    #[inline]
    pub const fn projected(&self) -> Option<ProjectedVertex> {
        if self.depth < 0 {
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
    /// The three midpoint intensities of a piece of a triangle cut at the
    /// near plane ([`Frame::near_pieces`]): lit now, from its nodes.
    #[must_use]
    pub fn of_piece(&self, nodes: &TriangleNodes) -> [Intensity; 3] {
        [0, 1, 2].map(|k| nodes.midpoint_light(self.lighting, k))
    }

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
    pub(crate) fn midpoint_light(&self, lighting: &Lighting, k: usize) -> Intensity {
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
            *node = VertexNode::of(projection.classify(q));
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
            *node = VertexNode {
                position: from.position,
                depth: from.depth,
                ..VertexNode::EMPTY
            };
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
            (v.depth >= 0).then_some(v.position)
        };
        Some([p(0)?, p(1)?, p(2)?])
    }

    /// Culls triangle `t` for the frame's target ([`raster::cull`]); its
    /// corners are projected, so within the guard band, unchecked. A
    /// triangle cut at the near plane is culled piece by piece
    /// ([`Frame::near_pieces`]), its bounds those of its pieces together.
    ///
    /// # Errors
    /// [`Reject`] says why the triangle has no pixels: a corner beyond
    /// the far plane is [`Reject::BeyondFar`], an invalid corner (NaN, or
    /// beyond the guard band, or a cut beyond it) is
    /// [`Reject::BeyondGuardBand`].
    #[inline(always)]
    pub fn cull(&self, t: usize, cull: Cull) -> Result<Bounds, Reject> {
        let size = (self.width, self.height);
        match self.positions(t) {
            Some(p) => raster::cull_within_band(&GridTriangle::new(p), size.0, size.1, cull),
            None => self.cull_cut(t, cull),
        }
    }

    /// [`Frame::cull`] of a triangle cut at the near plane: out of line,
    /// so that the common path stays small where it is inlined.
    #[inline(never)]
    fn cull_cut(&self, t: usize, cull: Cull) -> Result<Bounds, Reject> {
        let polygon = self.near_polygon(t).ok_or_else(|| self.unprojected(t))?;
        let mut all: Result<Bounds, Reject> = Err(Reject::Outside);
        for piece in polygon.pieces() {
            let p = piece.map(|k| polygon.corners[k].0.position);
            let b = raster::cull(&GridTriangle::new(p), self.width, self.height, cull);
            all = match (all, b) {
                (Ok(a), Ok(b)) => Ok(Bounds {
                    area2: a.area2 + b.area2,
                    x_first: a.x_first.min(b.x_first),
                    x_last: a.x_last.max(b.x_last),
                    y_first: a.y_first.min(b.y_first),
                    y_last: a.y_last.max(b.y_last),
                }),
                (Ok(a), Err(_)) | (Err(_), Ok(a)) => Ok(a),
                (Err(_), Err(e)) => Err(e),
            };
        }
        all
    }

    /// Why triangle `t`, which has a corner that does not project and is
    /// not cut at the near plane, is dropped.
    fn unprojected(&self, t: usize) -> Reject {
        let Some(tri) = self.mesh.triangles().get(t) else {
            return Reject::Outside;
        };
        let depth = |k: usize| self.vertices[usize::from(tri[k])].depth;
        if (0..3).any(|k| depth(k) == BEYOND_DEPTH) {
            Reject::BeyondFar
        } else {
            Reject::BeyondGuardBand
        }
    }

    /// The part of triangle `t` in front of the near plane, when `t` has a
    /// corner behind it and none invalid or beyond the far plane: its
    /// corners in order (the triangle's turn kept), each a projected
    /// corner of `t` or a cut of one of its edges.
    fn near_polygon(&self, t: usize) -> Option<NearPolygon> {
        let tri = self.mesh.triangles().get(t)?.map(usize::from);
        let node = |k: usize| &self.vertices[tri[k]];
        if (0..3).any(|k| matches!(node(k).depth, INVALID_DEPTH | BEYOND_DEPTH))
            || (0..3).all(|k| node(k).depth != BEHIND_DEPTH)
        {
            return None;
        }
        let positions = self.mesh.positions();
        let clip = |k: usize| self.projection.clip_point(positions[tri[k]]);
        let mut corners = heapless::Vec::new();
        for a in 0..3 {
            let b = (a + 1) % 3;
            let (front_a, front_b) = (node(a).depth >= 0, node(b).depth >= 0);
            if front_a {
                let _ = corners.push((node(a).projected()?, PolygonCorner::Vertex(a)));
            }
            if front_a != front_b {
                let (f, r) = if front_a { (a, b) } else { (b, a) };
                let (cut, weights) = self.projection.near_cut(&clip(f)?, &clip(r)?)?;
                let corner = PolygonCorner::Cut {
                    front: f,
                    behind: r,
                    weights,
                };
                let _ = corners.push((self.projection.project(cut)?, corner));
            }
        }
        (corners.len() >= 3).then_some(NearPolygon { corners })
    }

    /// The part of triangle `t` in front of the near plane as one or two
    /// triangles, lit (the vertices of `t` lit in this render), when `t`
    /// has a corner behind the near plane and none invalid. A cut's normal
    /// is the mix of its edge's unit normals by the cut's weights,
    /// normalised, and lit like any node; its midpoints are lit per piece.
    #[must_use]
    pub fn near_pieces(&self, t: usize) -> heapless::Vec<TriangleNodes, 2> {
        let mut out = heapless::Vec::new();
        let Some(polygon) = self.near_polygon(t) else {
            return out;
        };
        let tri = self.mesh.triangles()[t].map(usize::from);
        let node = |k: usize| &self.vertices[tri[k]];
        if (0..3).any(|k| node(k).intensity == UNLIT) {
            return out;
        }
        let lit: heapless::Vec<(Vec3q, Intensity), 4> = polygon
            .corners
            .iter()
            .map(|(_, c)| match *c {
                PolygonCorner::Vertex(k) => (node(k).normal, node(k).intensity),
                PolygonCorner::Cut {
                    front,
                    behind,
                    weights,
                } => {
                    let n = mix_normals(node(front).normal, node(behind).normal, weights);
                    (n, self.lighting.intensity(n))
                }
            })
            .collect();
        for piece in polygon.pieces() {
            let c = piece.map(|k| polygon.corners[k].0);
            let _ = out.push(TriangleNodes {
                position: c.map(|v| v.position),
                depth: c.map(|v| v.depth),
                normal: piece.map(|k| lit[k].0),
                vertex: piece.map(|k| lit[k].1),
            });
        }
        out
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
        let valid = |n: &VertexNode| n.depth >= 0 && n.intensity != UNLIT;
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

/// A corner of a triangle's part in front of the near plane.
#[derive(Clone, Copy, Debug)]
enum PolygonCorner {
    /// Corner `k` of the triangle.
    Vertex(usize),
    /// The cut of the edge from corner `front` to corner `behind`; its
    /// point mixes them by `weights` ([`Projection::near_cut`]).
    Cut {
        front: usize,
        behind: usize,
        weights: [i64; 2],
    },
}

/// A triangle's part in front of the near plane: three or four corners.
#[derive(Debug)]
struct NearPolygon {
    corners: heapless::Vec<(ProjectedVertex, PolygonCorner), 4>,
}

impl NearPolygon {
    /// Its triangles: a fan from the first corner.
    fn pieces(&self) -> impl Iterator<Item = [usize; 3]> {
        (2..self.corners.len()).map(|k| [0, k - 1, k])
    }
}

/// The unit normal of `a w0 + b w1` (`a`, `b` unit normals, `w0`, `w1 >=
/// 0`): the weights cut to 30 bits, exact 32 x 32-bit products, the sum
/// cut to 30 bits and normalised; zero when it vanishes.
fn mix_normals(a: Vec3q, b: Vec3q, weights: [i64; 2]) -> Vec3q {
    let top = weights[0].max(weights[1]).max(1);
    let cut = (64 - top.leading_zeros()).saturating_sub(30);
    let [w0, w1] = weights.map(|w| (w >> cut) as i32);
    let sum: [i64; 3] = core::array::from_fn(|k| mul_full(a.0[k], w0) + mul_full(b.0[k], w1));
    let big = sum.iter().map(|c| c.unsigned_abs()).max().unwrap_or(0);
    let down = (64 - big.leading_zeros()).saturating_sub(30);
    Vec3q(sum.map(|c| (c >> down) as i32))
        .normalised()
        .unwrap_or(Vec3q::ZERO)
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
    Lighting::of_lit(lit, to_screen(camera), material)
}

/// The lighting of `lit` on `material` as `camera` sees it, and the
/// colours it is drawn in when a light or the ambient is coloured
/// ([`Lighting::of_lit_tinted`]).
///
/// # Errors
/// [`LightError`], as [`Lighting::of_lit_tinted`].
pub fn screen_lighting_tinted(
    camera: &Camera,
    lit: &(impl Lit + ?Sized),
    material: Material,
) -> Result<(Lighting, Option<Tint>), LightError> {
    Lighting::of_lit_tinted(lit, to_screen(camera), material)
}

/// A world direction as `camera` sees it: unit, in the screen frame;
/// `None` for a zero or non-finite one.
fn to_screen(camera: &Camera) -> impl Fn([f32; 3]) -> Option<Vec3q> + '_ {
    |d| normalise_f32(camera.direction_to_screen(d)).and_then(Vec3q::from_f32)
}

/// `v / |v|` in f32; `None` for zero or non-finite vectors.
fn normalise_f32(v: [f32; 3]) -> Option<[f32; 3]> {
    let len = libm::sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    (len > 0.0 && len.is_finite()).then(|| v.map(|c| c / len))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vector::VEC_ONE;

    #[test]
    fn a_cut_normal_mixes_its_edge_normals_by_its_weights() {
        let (x, y) = (Vec3q([VEC_ONE, 0, 0]), Vec3q([0, VEC_ONE, 0]));
        let half = mix_normals(x, y, [1 << 40, 1 << 40]);
        let r = f64::from(half.0[0]) / f64::from(VEC_ONE);
        assert!(
            (r - core::f64::consts::FRAC_1_SQRT_2).abs() < 1e-8,
            "{half:?}"
        );
        assert_eq!(half.0[0], half.0[1]);
        // Weights 3 : 1 point a quarter of the way from x to y.
        let quarter = mix_normals(x, y, [3, 1]);
        let (a, b) = (f64::from(quarter.0[0]), f64::from(quarter.0[1]));
        assert!((b / a - 1.0 / 3.0).abs() < 1e-8, "{quarter:?}");
        assert_eq!(mix_normals(x, y, [1, 0]), x);
        assert_eq!(mix_normals(x, Vec3q([-VEC_ONE, 0, 0]), [1, 1]), Vec3q::ZERO);
    }

    #[test]
    fn the_memory_table_is_true() {
        assert_eq!(core::mem::size_of::<VertexNode>(), 28);
        assert_eq!(core::mem::size_of::<Intensity>(), 4);
    }
}
