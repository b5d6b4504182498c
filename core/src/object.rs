//! A mesh with its material and every buffer a frame of it needs, owned
//! and sized by const generics: `V` vertices, `T` triangles, `E` edges at
//! most.
//!
//! | what | per | bytes |
//! |---|---|---:|
//! | packed position and normal | vertex | 12 |
//! | lit node ([`VertexNode`]) | vertex | 28 |
//! | triangle, its edge map, bin and adaptive plan | triangle | 22 |
//! | lit midpoint | edge | 4 |
//!
//! [`Object::BYTES`] is the exact total, `40 V + 22 T + 4 E` and a few
//! bytes: 172 KiB for the bunny (1,839 vertices, 3,674 triangles, 5,511
//! edges), 15 KiB for icosphere-2 (162, 320, 480). Firmware short of RAM
//! keeps the packed mesh and its edge map in flash and uses the
//! caller-storage [`crate::parts`] instead: 28 bytes per vertex, 4 per
//! triangle and 4 per edge in RAM.

use crate::camera::Camera;
use crate::error::Error;
use crate::intensity::Intensity;
use crate::light::{Light, Material};
use crate::mesh::{
    build_edge_map, pack_normals, pack_positions, Bounds, EdgeKey, Mesh, SceneError,
};
use crate::placement::Placement;
use crate::scene::{EdgeCache, Frame, FrameStorage, ObjectView, VertexNode};

/// A mesh of at most `V` vertices, `T` triangles and `E` edges, packed,
/// with its material and its per-frame storage.
///
/// ```
/// use quadshade::prelude::*;
/// let positions = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
/// let material = Material::builder().colour([255, 200, 80]).build()?;
/// let triangle = Object::<3, 1, 3>::new(&positions, &[[0.0, 0.0, 1.0]; 3], &[[0, 1, 2]], material)?;
/// assert_eq!(triangle.triangles(), 1);
/// // Too little edge storage is an error, not a wrong picture.
/// let short = Object::<3, 1, 2>::new(&positions, &[[0.0, 0.0, 1.0]; 3], &[[0, 1, 2]], material);
/// assert_eq!(short.err(), Some(Error::StorageTooSmall));
/// # Ok::<(), Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Object<const V: usize, const T: usize, const E: usize> {
    positions: [[i16; 3]; V],
    normals: [[i16; 3]; V],
    triangles: [[u16; 3]; T],
    edge_map: [[u32; 3]; T],
    vertex_count: usize,
    triangle_count: usize,
    edge_count: usize,
    bounds: Bounds,
    nodes: [VertexNode; V],
    midpoints: [Intensity; E],
    bins: [u16; T],
    plans: [u16; T],
    /// The object's material.
    pub material: Material,
    /// Where the object stands in the world.
    pub placement: Placement,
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

impl<const V: usize, const T: usize, const E: usize> Object<V, T, E> {
    /// The exact size of an object, in bytes.
    pub const BYTES: usize = core::mem::size_of::<Self>();

    /// An object from world positions, one normal per position (any
    /// length but zero; the direction is kept), counter-clockwise
    /// triangles seen from outside, and a material. Builds the edge map
    /// with `24 T` bytes of stack.
    ///
    /// # Errors
    /// [`Error::StorageTooSmall`] when the mesh has more than `V`
    /// vertices, `T` triangles or `E` edges; [`Error::Scene`] when a
    /// normal is missing or an index is out of range.
    pub fn new(
        positions: &[[f32; 3]],
        normals: &[[f32; 3]],
        triangles: &[[u16; 3]],
        material: Material,
    ) -> Result<Self, Error> {
        if positions.len() > V || triangles.len() > T {
            return Err(Error::StorageTooSmall);
        }
        if normals.len() != positions.len() {
            return Err(SceneError::NormalCount.into());
        }
        let mut object = Object {
            positions: [[0; 3]; V],
            normals: [[0; 3]; V],
            triangles: [[0; 3]; T],
            edge_map: [[0; 3]; T],
            vertex_count: positions.len(),
            triangle_count: triangles.len(),
            edge_count: 0,
            bounds: Bounds::default(),
            nodes: [VertexNode::EMPTY; V],
            midpoints: [Intensity::ZERO; E],
            bins: [0; T],
            plans: [0; T],
            material,
            placement: Placement::IDENTITY,
        };
        let (nv, nt) = (object.vertex_count, object.triangle_count);
        object.bounds = pack_positions(positions, &mut object.positions[..nv])?;
        pack_normals(normals, &mut object.normals[..nv])?;
        object.triangles[..nt].copy_from_slice(triangles);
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
        if edges > E {
            return Err(Error::StorageTooSmall);
        }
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

    /// The mesh's edge count.
    #[must_use]
    pub const fn edges(&self) -> usize {
        self.edge_count
    }

    /// Projects the object, placed by [`Object::placement`], for `camera`
    /// under `light`, its depth keys over its own depth range: the frame,
    /// and the render's per-triangle storage.
    ///
    /// # Errors
    /// [`SceneError::BadLight`] for a zero or non-finite light direction.
    pub fn prepare(
        &mut self,
        camera: &Camera,
        light: &Light,
    ) -> Result<PreparedObject<'_>, SceneError> {
        let view = ObjectView {
            camera,
            placement: self.placement,
            depth: None,
        };
        self.prepare_in(&view, light)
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

    /// Projects the object as `view` says, under `light`.
    ///
    /// # Errors
    /// [`SceneError::BadLight`] for a zero or non-finite light direction.
    fn prepare_in(
        &mut self,
        view: &ObjectView<'_>,
        light: &Light,
    ) -> Result<PreparedObject<'_>, SceneError>;
}

impl<const V: usize, const T: usize, const E: usize> SceneObject for Object<V, T, E> {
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

    fn prepare_in(
        &mut self,
        view: &ObjectView<'_>,
        light: &Light,
    ) -> Result<PreparedObject<'_>, SceneError> {
        let (nv, nt) = (self.vertex_count, self.triangle_count);
        let mesh = Mesh::new(
            &self.positions[..nv],
            &self.normals[..nv],
            &self.triangles[..nt],
            self.bounds,
        )?;
        let storage = FrameStorage {
            vertices: &mut self.nodes[..nv],
            edges: Some(EdgeCache {
                map: &self.edge_map[..nt],
                midpoints: &mut self.midpoints[..self.edge_count],
            }),
        };
        let view = ObjectView {
            placement: self.placement,
            ..*view
        };
        let frame = Frame::prepare_placed(
            mesh,
            &view,
            light.direction,
            light.model,
            self.material,
            storage,
        )?;
        Ok(PreparedObject {
            frame,
            bins: &mut self.bins[..nt],
            plans: &mut self.plans[..nt],
        })
    }
}
