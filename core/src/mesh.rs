//! Meshes as the frame path reads them: 16-bit positions in the mesh's
//! bounding box, 16-bit normals, 16-bit vertex indices, and the edge map
//! that lets triangles share their edge midpoints.
//!
//! A mesh is packed once, from `f32` data ([`pack_positions`],
//! [`pack_normals`]), on the host or at start-up, and can then live in
//! flash. Per frame nothing converts from float: the projection multiplies
//! 16-bit coordinates by 16-bit coefficients ([`crate::projection`]).
//!
//! | data | per | bytes |
//! |---|---|---:|
//! | position `[i16; 3]` | vertex | 6 |
//! | normal `[i16; 3]` | vertex | 6 |
//! | triangle `[u16; 3]` | triangle | 6 |
//! | edge map `[u32; 3]` | triangle | 12 |
//!
//! Positions are `centre + half q / 32767` per axis, so a 240-px view of
//! the box resolves 1/136 px; a non-finite position packs to
//! [`INVALID_POSITION`] and its triangles are dropped. Normals keep their
//! direction only: each is scaled so its largest component is ±32767
//! (within 3e-5 rad), a zero or non-finite one packs to zero and is lit by
//! the ambient term alone. [`crate::object::Object::new`] refuses both
//! ([`check_vertices`]), and a mesh that packing would collapse
//! ([`check_packing`]); programs that pack their own meshes call the same
//! checks.

use crate::error::{MeshError, Storage, StorageTooSmall};

/// The most triangles a mesh holds: render storage numbers them by `u16`,
/// and `u16::MAX` ends a bin list.
pub const MAX_TRIANGLES: usize = u16::MAX as usize - 1;

/// The packed position of a vertex that is not finite.
pub const INVALID_POSITION: [i16; 3] = [i16::MIN; 3];

/// Largest packed coordinate magnitude.
pub const PACKED_ONE: i32 = 32767;

/// The box a mesh's positions are packed into: `centre + half q / 32767`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Bounds {
    /// Centre of the box.
    pub centre: [f32; 3],
    /// Half its size per axis (never zero).
    pub half: [f32; 3],
}

impl Bounds {
    /// The world position of packed coordinates `q`.
    #[must_use]
    pub fn unpack(&self, q: [i16; 3]) -> [f32; 3] {
        core::array::from_fn(|k| {
            self.centre[k] + self.half[k] * f32::from(q[k]) / PACKED_ONE as f32
        })
    }
}

/// The most edges a mesh of `triangles` triangles has: `3 T` (every
/// triangle alone). The `E` of an [`crate::object::Object`] that takes
/// any mesh of `T` triangles.
///
/// ```
/// use quadshade::mesh::{edges_at_most, edges_of_closed};
/// assert_eq!(edges_at_most(2), 6);
/// // An icosahedron: 20 triangles, 30 edges.
/// assert_eq!(edges_of_closed(20), 30);
/// assert_eq!(edges_of_closed(3), 5);
/// assert_eq!(edges_at_most(usize::MAX), usize::MAX);
/// ```
#[must_use]
pub const fn edges_at_most(triangles: usize) -> usize {
    // Saturated: a count beyond `usize` is no mesh, and no wrap-around.
    triangles.saturating_mul(3)
}

/// The edges of a closed mesh (every edge shared by two triangles) of
/// `triangles` triangles: `3 T / 2`, rounded up. An open mesh has more,
/// up to [`edges_at_most`]; a mesh with a boundary of `b` edges has `(3 T
/// + b) / 2`.
#[must_use]
pub const fn edges_of_closed(triangles: usize) -> usize {
    // 3 T / 2 rounded up, as T + T / 2 + T % 2, saturated.
    triangles.saturating_add(triangles / 2 + triangles % 2)
}

/// Checks `f32` vertices before they are packed, as
/// [`crate::object::Object::new`] does: one normal per position, every
/// position finite, every normal finite and not zero.
///
/// ```
/// use quadshade::error::MeshError;
/// use quadshade::mesh::check_vertices;
/// let positions = [[0.0, 0.0, 0.0], [1.0, f32::NAN, 0.0]];
/// assert_eq!(check_vertices(&positions, &[[0.0, 0.0, 1.0]; 2]), Err(MeshError::Position { vertex: 1 }));
/// let normals = [[0.0, 0.0, 1.0], [0.0; 3]];
/// assert_eq!(check_vertices(&[[0.0; 3]; 2], &normals), Err(MeshError::Normal { vertex: 1 }));
/// ```
///
/// # Errors
/// [`MeshError`] naming the first vertex that is wrong.
pub fn check_vertices(positions: &[[f32; 3]], normals: &[[f32; 3]]) -> Result<(), MeshError> {
    if normals.len() != positions.len() {
        return Err(MeshError::NormalCount {
            positions: positions.len(),
            normals: normals.len(),
        });
    }
    let finite = |p: &[f32; 3]| p.iter().all(|c| c.is_finite());
    if let Some(vertex) = positions.iter().position(|p| !finite(p)) {
        return Err(MeshError::Position { vertex });
    }
    let has_direction = |n: &[f32; 3]| finite(n) && n.iter().any(|&c| c != 0.0);
    if let Some(vertex) = normals.iter().position(|n| !has_direction(n)) {
        return Err(MeshError::Normal { vertex });
    }
    Ok(())
}

/// Checks that packing kept the mesh: refuses it when half or more of its
/// triangles of area in `positions` pack (`packed`, by
/// [`pack_positions`]) onto a line or a point, where they have no pixel
/// at any zoom. The packing's step is the box's half-size over 32,767 per
/// axis, so one far outlier packs every other vertex onto a few points;
/// a few triangles below one step (at a UV sphere's poles, say) are
/// lost as they would be at any 16-bit precision, and the mesh is kept.
///
/// ```
/// use quadshade::error::MeshError;
/// use quadshade::mesh::{check_packing, pack_positions};
/// let positions = [[0.0, 0.0, 0.0], [1e-3, 0.0, 0.0], [0.0, 1e-3, 0.0], [1e30, 0.0, 0.0]];
/// let mut packed = [[0i16; 3]; 4];
/// pack_positions(&positions, &mut packed)?;
/// assert_eq!(
///     check_packing(&positions, &packed, &[[0, 1, 2], [0, 1, 3]]),
///     Err(MeshError::Collapsed { triangle: 0, vertex: 3 })
/// );
/// # Ok::<(), quadshade::error::StorageTooSmall>(())
/// ```
///
/// # Errors
/// [`MeshError::Collapsed`] naming the first collapsed triangle and the
/// vertex farthest from its first corner (the likely outlier);
/// [`MeshError::IndexOutOfRange`] for an index beyond the positions.
pub fn check_packing(
    positions: &[[f32; 3]],
    packed: &[[i16; 3]],
    triangles: &[[u16; 3]],
) -> Result<(), MeshError> {
    let vertices = positions.len().min(packed.len());
    check_indices(triangles, vertices)?;
    let (mut with_area, mut collapsed, mut first) = (0usize, 0usize, None);
    for (triangle, t) in triangles.iter().enumerate() {
        let [a, b, c] = t.map(usize::from);
        let (p, q) = (positions, packed);
        let f32_area = cross(
            core::array::from_fn(|k| p[b][k] - p[a][k]),
            core::array::from_fn(|k| p[c][k] - p[a][k]),
        );
        if f32_area.iter().all(|&x| x == 0.0) {
            continue;
        }
        with_area += 1;
        let d = |i: usize, k: usize| i64::from(q[i][k]) - i64::from(q[a][k]);
        let packed_area = cross(
            core::array::from_fn(|k| d(b, k)),
            core::array::from_fn(|k| d(c, k)),
        );
        if packed_area == [0; 3] {
            collapsed += 1;
            first = first.or(Some((triangle, a)));
        }
    }
    match first {
        Some((triangle, a)) if 2 * collapsed >= with_area => {
            let from = positions[a];
            let far = |v: &[f32; 3]| (0..3).fold(0.0f32, |m, k| m.max((v[k] - from[k]).abs()));
            let vertex = (0..vertices)
                .max_by(|&i, &j| far(&positions[i]).total_cmp(&far(&positions[j])))
                .unwrap_or(a);
            Err(MeshError::Collapsed { triangle, vertex })
        }
        _ => Ok(()),
    }
}

/// Every index of `triangles` names one of `vertices` vertices.
///
/// # Errors
/// [`MeshError::IndexOutOfRange`] for the first triangle that names
/// another.
fn check_indices(triangles: &[[u16; 3]], vertices: usize) -> Result<(), MeshError> {
    for (triangle, t) in triangles.iter().enumerate() {
        if let Some(&index) = t.iter().find(|&&i| usize::from(i) >= vertices) {
            return Err(MeshError::IndexOutOfRange {
                triangle,
                index,
                vertices,
            });
        }
    }
    Ok(())
}

/// `a x b`.
fn cross<T: Copy + core::ops::Mul<Output = T> + core::ops::Sub<Output = T>>(
    a: [T; 3],
    b: [T; 3],
) -> [T; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Whether triangle `t` names a vertex twice: no area at any position.
/// [`crate::object::Object::new`] drops such triangles and counts them.
#[must_use]
pub const fn is_degenerate(t: [u16; 3]) -> bool {
    t[0] == t[1] || t[1] == t[2] || t[2] == t[0]
}

/// Packs `positions` into `out` (one entry each) and returns the box.
///
/// # Errors
/// [`StorageTooSmall`] when `out` is shorter.
pub fn pack_positions(
    positions: &[[f32; 3]],
    out: &mut [[i16; 3]],
) -> Result<Bounds, StorageTooSmall> {
    StorageTooSmall::check(Storage::Vertices, positions.len(), out.len())?;
    let finite = |p: &[f32; 3]| p.iter().all(|c| c.is_finite());
    let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for p in positions.iter().filter(|p| finite(p)) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let mut b = Bounds::default();
    for k in 0..3 {
        if lo[k] <= hi[k] {
            b.centre[k] = lo[k] / 2.0 + hi[k] / 2.0;
            b.half[k] = hi[k] / 2.0 - lo[k] / 2.0;
        }
        // A flat or empty axis still needs a scale.
        if !(b.half[k] > 0.0 && b.half[k].is_finite()) {
            b.half[k] = 1.0;
        }
    }
    for (q, p) in out.iter_mut().zip(positions) {
        *q = if finite(p) {
            core::array::from_fn(|k| {
                let t = (p[k] - b.centre[k]) / b.half[k];
                libm::roundf(t.clamp(-1.0, 1.0) * PACKED_ONE as f32) as i16
            })
        } else {
            INVALID_POSITION
        };
    }
    Ok(b)
}

/// Packs `normals` into `out`, each scaled so its largest component is
/// ±32767; zero or non-finite normals pack to zero.
///
/// # Errors
/// [`StorageTooSmall`] when `out` is shorter.
pub fn pack_normals(normals: &[[f32; 3]], out: &mut [[i16; 3]]) -> Result<(), StorageTooSmall> {
    StorageTooSmall::check(Storage::Vertices, normals.len(), out.len())?;
    for (q, n) in out.iter_mut().zip(normals) {
        let max = n.iter().fold(0.0f32, |m, c| m.max(c.abs()));
        *q = if max > 0.0 && max.is_finite() && n.iter().all(|c| c.is_finite()) {
            n.map(|c| libm::roundf(c / max * PACKED_ONE as f32) as i16)
        } else {
            [0; 3]
        };
    }
    Ok(())
}

/// A triangle mesh with one normal per vertex, packed, borrowed.
#[derive(Clone, Copy, Debug)]
pub struct Mesh<'a> {
    positions: &'a [[i16; 3]],
    normals: &'a [[i16; 3]],
    triangles: &'a [[u16; 3]],
    bounds: Bounds,
}

impl<'a> Mesh<'a> {
    /// A mesh, validated: one normal per position, every index in range,
    /// at most [`MAX_TRIANGLES`] triangles.
    ///
    /// # Errors
    /// [`MeshError`] naming the first thing wrong.
    pub fn new(
        positions: &'a [[i16; 3]],
        normals: &'a [[i16; 3]],
        triangles: &'a [[u16; 3]],
        bounds: Bounds,
    ) -> Result<Mesh<'a>, MeshError> {
        if normals.len() != positions.len() {
            return Err(MeshError::NormalCount {
                positions: positions.len(),
                normals: normals.len(),
            });
        }
        if triangles.len() > MAX_TRIANGLES {
            return Err(MeshError::TooManyTriangles {
                triangles: triangles.len(),
                max: MAX_TRIANGLES,
            });
        }
        check_indices(triangles, positions.len())?;
        Ok(Mesh {
            positions,
            normals,
            triangles,
            bounds,
        })
    }

    /// Packed vertex positions.
    #[must_use]
    pub const fn positions(&self) -> &'a [[i16; 3]] {
        self.positions
    }

    /// Packed vertex normals.
    #[must_use]
    pub const fn normals(&self) -> &'a [[i16; 3]] {
        self.normals
    }

    /// Triangles as vertex indices.
    #[must_use]
    pub const fn triangles(&self) -> &'a [[u16; 3]] {
        self.triangles
    }

    /// The box the positions are packed in.
    #[must_use]
    pub const fn bounds(&self) -> &Bounds {
        &self.bounds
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
/// [`StorageTooSmall`] naming the scratch or the map.
pub fn build_edge_map(
    triangles: &[[u16; 3]],
    scratch: &mut [EdgeKey],
    map: &mut [[u32; 3]],
) -> Result<usize, StorageTooSmall> {
    let n = triangles.len();
    StorageTooSmall::check(Storage::EdgeScratch, 3 * n, scratch.len())?;
    StorageTooSmall::check(Storage::Triangles, n, map.len())?;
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

#[cfg(test)]
mod tests {
    use super::*;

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
            Err(StorageTooSmall {
                storage: Storage::EdgeScratch,
                needs: 6,
                has: 5
            })
        );
    }

    #[test]
    fn bad_meshes_are_refused() {
        let p = [[0i16; 3]; 3];
        let b = Bounds::default();
        assert_eq!(
            Mesh::new(&p, &p[..2], &[[0, 1, 2]], b).err(),
            Some(MeshError::NormalCount {
                positions: 3,
                normals: 2
            })
        );
        assert_eq!(
            Mesh::new(&p, &p, &[[0, 1, 3]], b).err(),
            Some(MeshError::IndexOutOfRange {
                triangle: 0,
                index: 3,
                vertices: 3
            })
        );
        assert!(Mesh::new(&[], &[], &[], b).is_ok());
    }

    #[test]
    fn packing_keeps_positions_and_directions() {
        let p = [[-1.0, 2.0, 0.5], [3.0, -2.0, 0.5], [f32::NAN, 0.0, 0.0]];
        let mut q = [[0i16; 3]; 3];
        let b = pack_positions(&p, &mut q).unwrap();
        assert_eq!(q[2], INVALID_POSITION);
        for k in 0..2 {
            let back = b.unpack(q[k]);
            for a in 0..3 {
                assert!((back[a] - p[k][a]).abs() <= 4.0 / 32767.0, "{back:?}");
            }
        }
        let n = [
            [0.0, 0.0, 2.0],
            [0.6, -0.8, 0.0],
            [0.0; 3],
            [f32::INFINITY, 0.0, 0.0],
        ];
        let mut m = [[9i16; 3]; 4];
        pack_normals(&n, &mut m).unwrap();
        assert_eq!(m, [[0, 0, 32767], [24575, -32767, 0], [0; 3], [0; 3]]);
    }
}
