//! A mesh with its material and every buffer a frame of it needs, owned
//! and sized by const generics: `V` vertices, `T` triangles, `E` edges at
//! most, and `LAYERS` (1 or 2) layers of per-frame storage: with two, a
//! shiny coloured material is drawn with white highlights (its diffuse
//! and its specular layer, [`Layer::of`]); with one, its highlights take
//! the material's colour.
//!
//! | what | per | bytes |
//! |---|---|---:|
//! | packed position and normal | vertex | 12 |
//! | lit node ([`VertexNode`]) | vertex | 28 |
//! | triangle, its edge map, bin and adaptive plan | triangle | 22 |
//! | lit midpoint | edge | 4 |
//!
//! A second layer adds its nodes, midpoints, bins and plans, `28 V +
//! 4 T + 4 E` bytes. [`Object::BYTES`] is the exact total, `40 V + 22 T +
//! 4 E` and a few bytes for one layer: 172 KiB for the bunny (1,839 vertices, 3,674 triangles, 5,511
//! edges), 15 KiB for icosphere-2 (162, 320, 480). Firmware short of RAM
//! keeps the packed mesh and its edge map in flash and uses the
//! caller-storage [`crate::parts`] instead: 28 bytes per vertex, 4 per
//! triangle and 4 per edge in RAM.

use crate::camera::Camera;
use crate::error::{Error, FrameError, Storage, StorageTooSmall};
use crate::frame::{EdgeCache, Frame, FrameStorage, ObjectView, VertexNode};
use crate::intensity::Intensity;
use crate::light::{Layer, Lighting, Lit, Material};
use crate::mesh::{
    build_edge_map, check_packing, check_vertices, is_degenerate, pack_normals, pack_positions,
    Bounds, EdgeKey, Mesh,
};
use crate::placement::Placement;
use heapless::Vec;

/// What an object of no layers of storage lacks.
const NO_LAYERS: StorageTooSmall = StorageTooSmall {
    storage: Storage::Layers,
    needs: 1,
    has: 0,
};

/// A mesh of at most `V` vertices, `T` triangles and `E` edges, packed,
/// with its material and its per-frame storage.
///
/// ```
/// use quadshade::error::{Storage, StorageTooSmall};
/// use quadshade::prelude::*;
/// let positions = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
/// let material = Material::builder().colour([255, 200, 80]).build()?;
/// let triangle = Object::<3, 1, 3>::new(&positions, &[[0.0, 0.0, 1.0]; 3], &[[0, 1, 2]], material)?;
/// assert_eq!(triangle.triangles(), 1);
/// // Too little edge storage is an error, not a wrong picture.
/// let short = Object::<3, 1, 2>::new(&positions, &[[0.0, 0.0, 1.0]; 3], &[[0, 1, 2]], material);
/// assert_eq!(
///     short.err(),
///     Some(Error::Storage(StorageTooSmall { storage: Storage::Edges, needs: 3, has: 2 }))
/// );
/// # Ok::<(), Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Object<const V: usize, const T: usize, const E: usize, const LAYERS: usize = 1> {
    positions: [[i16; 3]; V],
    normals: [[i16; 3]; V],
    triangles: [[u16; 3]; T],
    edge_map: [[u32; 3]; T],
    vertex_count: usize,
    triangle_count: usize,
    /// Triangles dropped at intake: they name a vertex twice.
    dropped: usize,
    edge_count: usize,
    bounds: Bounds,
    layers: [LayerStorage<V, T, E>; LAYERS],
    /// The object's material.
    pub material: Material,
    /// Where the object stands in the world.
    pub placement: Placement,
}

/// What one layer of an object's frame keeps: its lit nodes, and its
/// render's bins and plans.
#[derive(Clone, Debug)]
struct LayerStorage<const V: usize, const T: usize, const E: usize> {
    nodes: [VertexNode; V],
    midpoints: [Intensity; E],
    bins: [u16; T],
    plans: [u16; T],
}

impl<const V: usize, const T: usize, const E: usize> LayerStorage<V, T, E> {
    const EMPTY: Self = LayerStorage {
        nodes: [VertexNode::EMPTY; V],
        midpoints: [Intensity::ZERO; E],
        bins: [0; T],
        plans: [0; T],
    };
}

/// One frame of an object, projected: the frame, and the per-triangle
/// storage of its render ([`crate::render::RenderStorage`]'s `bins` and
/// `plans`), for a program that drives [`crate::render::FrameRenderer`]
/// itself.
#[derive(Debug)]
pub struct PreparedObject<'a> {
    /// The frame.
    pub frame: Frame<'a, 'a>,
    /// One bin link per triangle.
    pub bins: &'a mut [u16],
    /// One adaptive plan per triangle.
    pub plans: &'a mut [u16],
}

impl<const V: usize, const T: usize, const E: usize, const LAYERS: usize> Object<V, T, E, LAYERS> {
    /// The exact size of an object, in bytes.
    pub const BYTES: usize = core::mem::size_of::<Self>();

    /// An object from world positions, one normal per position (any
    /// length but zero; the direction is kept), counter-clockwise
    /// triangles seen from outside, and a material. Triangles that name a
    /// vertex twice are dropped and counted
    /// ([`Object::dropped_triangles`]); `T` and `E` need hold only the
    /// others ([`crate::mesh::edges_at_most`] and
    /// [`crate::mesh::edges_of_closed`] give `E`). Builds the edge map
    /// with `24 T` bytes of stack.
    ///
    /// # Errors
    /// [`Error::Mesh`] naming the vertex or triangle: a NaN or infinite
    /// position, a zero, NaN or infinite normal, a normal missing, an
    /// index out of range, or a vertex so far out that packing would
    /// merge a triangle's corners ([`crate::mesh::check_packing`]);
    /// [`Error::Storage`] when the mesh has more than `V` vertices, `T`
    /// triangles or `E` edges, with the size it needs.
    pub fn new(
        positions: &[[f32; 3]],
        normals: &[[f32; 3]],
        triangles: &[[u16; 3]],
        material: Material,
    ) -> Result<Self, Error> {
        check_vertices(positions, normals)?;
        StorageTooSmall::check(Storage::Vertices, positions.len(), V)?;
        let kept = triangles.iter().filter(|&&t| !is_degenerate(t)).count();
        StorageTooSmall::check(Storage::Triangles, kept, T)?;
        let mut object = Object {
            positions: [[0; 3]; V],
            normals: [[0; 3]; V],
            triangles: [[0; 3]; T],
            edge_map: [[0; 3]; T],
            vertex_count: positions.len(),
            triangle_count: kept,
            dropped: triangles.len() - kept,
            edge_count: 0,
            bounds: Bounds::default(),
            layers: [const { LayerStorage::EMPTY }; LAYERS],
            material,
            placement: Placement::IDENTITY,
        };
        let (nv, nt) = (object.vertex_count, object.triangle_count);
        object.bounds = pack_positions(positions, &mut object.positions[..nv])?;
        pack_normals(normals, &mut object.normals[..nv])?;
        check_packing(positions, &object.positions[..nv], triangles)?;
        let kept = triangles.iter().filter(|&&t| !is_degenerate(t));
        for (slot, &t) in object.triangles[..nt].iter_mut().zip(kept) {
            *slot = t;
        }
        // Validates the indices before the edge map reads them.
        Mesh::new(
            &object.positions[..nv],
            &object.normals[..nv],
            &object.triangles[..nt],
            object.bounds,
        )?;
        let mut scratch: [[EdgeKey; 3]; T] = [[(0, 0, 0); 3]; T];
        let edges = build_edge_map(
            &object.triangles[..nt],
            scratch.as_flattened_mut(),
            &mut object.edge_map[..nt],
        )?;
        StorageTooSmall::check(Storage::Edges, edges, E)?;
        object.edge_count = edges;
        Ok(object)
    }

    /// The mesh's vertex count.
    #[must_use]
    pub const fn vertices(&self) -> usize {
        self.vertex_count
    }

    /// The mesh's triangle count.
    #[must_use]
    pub const fn triangles(&self) -> usize {
        self.triangle_count
    }

    /// The triangles [`Object::new`] dropped because they name a vertex
    /// twice ([`crate::mesh::is_degenerate`]): they have no area.
    #[must_use]
    pub const fn dropped_triangles(&self) -> usize {
        self.dropped
    }

    /// The mesh's edge count.
    #[must_use]
    pub const fn edges(&self) -> usize {
        self.edge_count
    }

    /// Projects the object, placed by [`Object::placement`], for `camera`
    /// under `lit` (one [`crate::light::Light`] or [`crate::light::Lights`]),
    /// its depth keys over its own depth range, in one
    /// layer with the whole material: the frame, and the render's
    /// per-triangle storage.
    ///
    /// # Errors
    /// [`FrameError::Light`] for lights [`Lighting::of_lit`] refuses;
    /// [`FrameError::Placement`] for a placement that is not valid
    /// ([`Placement::is_valid`]); [`FrameError::Storage`] for an object of
    /// no layers.
    pub fn prepare(
        &mut self,
        camera: &Camera,
        lit: &(impl Lit + ?Sized),
    ) -> Result<PreparedObject<'_>, FrameError> {
        let lighting = crate::frame::screen_lighting(camera, lit, self.material)?;
        let view = ObjectView {
            camera,
            placement: self.placement,
            depth: None,
        };
        let whole = Vec::from_iter([(Layer::Diffuse, self.material)]);
        let mut frames = self.prepare_parts(&view, &lighting, whole)?;
        frames
            .pop()
            .map(|(_, p)| p)
            .ok_or(FrameError::Storage(NO_LAYERS))
    }

    /// One frame per `(layer, material)` of `parts`, each in a layer of
    /// storage, placed by [`Object::placement`].
    fn prepare_parts(
        &mut self,
        view: &ObjectView<'_>,
        lighting: &Lighting,
        parts: Vec<(Layer, Material), 2>,
    ) -> Result<Vec<(Layer, PreparedObject<'_>), 2>, FrameError> {
        if !self.placement.is_valid() {
            return Err(FrameError::Placement);
        }
        let view = ObjectView {
            placement: self.placement,
            ..*view
        };
        let (nv, nt) = (self.vertex_count, self.triangle_count);
        // Checked when the object was made.
        let Ok(mesh) = Mesh::new(
            &self.positions[..nv],
            &self.normals[..nv],
            &self.triangles[..nt],
            self.bounds,
        ) else {
            return Ok(Vec::new());
        };
        let (edge_map, edges) = (&self.edge_map[..nt], self.edge_count);
        let mut storage = self.layers.iter_mut();
        let mut parts = parts.into_iter();
        let mut out = Vec::new();
        let Some((layer, m)) = parts.next() else {
            return Ok(out);
        };
        let s = storage.next().ok_or(NO_LAYERS)?;
        let first = s.prepare(mesh, edge_map, edges, &view, lighting.with_material(m))?;
        // A second layer copies the first's projection.
        let second = match parts.next() {
            Some((l, m)) => {
                let s = storage.next().ok_or(StorageTooSmall {
                    storage: Storage::Layers,
                    needs: 2,
                    has: LAYERS,
                })?;
                Some((l, s.layer_of(&first, edge_map, edges, m)?))
            }
            None => None,
        };
        let _ = out.push((layer, first));
        if let Some(p) = second {
            let _ = out.push(p);
        }
        Ok(out)
    }
}

impl<const V: usize, const T: usize, const E: usize> LayerStorage<V, T, E> {
    /// This layer's frame of `mesh` lit with `material`.
    fn prepare<'a>(
        &'a mut self,
        mesh: Mesh<'a>,
        edge_map: &'a [[u32; 3]],
        edges: usize,
        view: &ObjectView<'_>,
        lighting: Lighting,
    ) -> Result<PreparedObject<'a>, StorageTooSmall> {
        let (nv, nt) = (mesh.positions().len(), mesh.triangles().len());
        let storage = FrameStorage {
            vertices: &mut self.nodes[..nv],
            edges: Some(EdgeCache {
                map: edge_map,
                midpoints: &mut self.midpoints[..edges],
            }),
        };
        let frame = Frame::prepare_lit(mesh, view, lighting, storage)?;
        Ok(PreparedObject {
            frame,
            bins: &mut self.bins[..nt],
            plans: &mut self.plans[..nt],
        })
    }

    /// This layer's frame of `first`'s mesh, seen as `first` is, lit with
    /// `material` ([`Frame::layer_of`]).
    fn layer_of<'a>(
        &'a mut self,
        first: &PreparedObject<'a>,
        edge_map: &'a [[u32; 3]],
        edges: usize,
        material: Material,
    ) -> Result<PreparedObject<'a>, StorageTooSmall> {
        let (nv, nt) = (
            first.frame.vertices().len(),
            first.frame.mesh().triangles().len(),
        );
        let storage = FrameStorage {
            vertices: &mut self.nodes[..nv],
            edges: Some(EdgeCache {
                map: edge_map,
                midpoints: &mut self.midpoints[..edges],
            }),
        };
        Ok(PreparedObject {
            frame: Frame::layer_of(&first.frame, material, storage)?,
            bins: &mut self.bins[..nt],
            plans: &mut self.plans[..nt],
        })
    }
}

/// An object of a scene, whatever its storage's sizes: what a renderer
/// drawing several objects asks of each.
pub trait SceneObject {
    /// The object's material.
    fn material(&self) -> Material;

    /// A sphere around the placed object, in world space: centre and
    /// radius.
    fn reach(&self) -> ([f32; 3], f32);

    /// Projects the object as `view` says, lit by `lighting` (its lights,
    /// in the screen frame of `view`'s camera, on any material: each layer
    /// takes its part of the object's own), in the layers
    /// its storage and material call for: one with the whole material,
    /// or, with two layers of storage and a shiny coloured material, the
    /// diffuse and the specular layer ([`Layer::of`]).
    ///
    /// # Errors
    /// [`FrameError::Placement`] for a placement that is not valid;
    /// [`FrameError::Storage`] for an object of no layers.
    fn prepare_layers(
        &mut self,
        view: &ObjectView<'_>,
        lighting: &Lighting,
    ) -> Result<Vec<(Layer, PreparedObject<'_>), 2>, FrameError>;
}

impl<const V: usize, const T: usize, const E: usize, const LAYERS: usize> SceneObject
    for Object<V, T, E, LAYERS>
{
    fn material(&self) -> Material {
        self.material
    }

    fn reach(&self) -> ([f32; 3], f32) {
        let h = self.bounds.half;
        let radius = libm::sqrtf(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        (
            self.placement.apply(self.bounds.centre),
            radius * self.placement.scale(),
        )
    }

    fn prepare_layers(
        &mut self,
        view: &ObjectView<'_>,
        lighting: &Lighting,
    ) -> Result<Vec<(Layer, PreparedObject<'_>), 2>, FrameError> {
        let parts = if LAYERS >= 2 {
            Layer::of(self.material).collect()
        } else {
            Vec::from_iter([(Layer::Diffuse, self.material)])
        };
        self.prepare_parts(view, lighting, parts)
    }
}
