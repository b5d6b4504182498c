//! Host meshes: owned vertex data the core borrows (packed once, as a
//! firmware would store it), normals computed where a file has none, the
//! edge map.

use crate::fixed_hash::FixedHashMap;
use crate::obj::{self, Obj, ParseError};
use quadshade::error::MeshError;
use quadshade::mesh::{build_edge_map, check_packing, pack_normals, pack_positions, Bounds, Mesh};

/// A mesh the harness owns.
#[derive(Debug, Clone)]
pub struct HostMesh {
    /// Name, for reports.
    pub name: String,
    /// Positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals, one per position.
    pub normals: Vec<[f32; 3]>,
    /// Triangles.
    pub triangles: Vec<[u16; 3]>,
    /// Edge map (see [`quadshade::mesh::build_edge_map`]).
    pub edge_map: Vec<[u32; 3]>,
    /// Number of edges.
    pub edges: usize,
    /// The positions packed for the core.
    pub packed_positions: Vec<[i16; 3]>,
    /// The normals packed for the core: the mesh's normals as the core
    /// (and the f64 reference) sees them.
    pub packed_normals: Vec<[i16; 3]>,
    /// The box the positions are packed in.
    pub packing: Bounds,
}

/// Crease angle for computed normals: faces meeting at more than this
/// keep separate normals (a hard edge), faces within it share one.
pub const CREASE_DEGREES: f32 = 60.0;

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalised(a: [f32; 3]) -> Option<[f32; 3]> {
    let l = dot(a, a).sqrt();
    (l > 0.0 && l.is_finite()).then(|| a.map(|c| c / l))
}

/// The core's packing check on an OBJ's own positions and faces, its
/// vertex numbered as the file numbers it (from 1). Faces beyond `u16`
/// indices are left to [`HostMesh::new`]'s limit.
///
/// # Errors
/// One line naming `name` and the vertex.
pub fn check_obj_packing(name: &str, obj: &Obj) -> Result<(), String> {
    let faces: Option<Vec<[u16; 3]>> = obj
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|corner| u16::try_from(corner.0).ok());
            Some([a?, b?, c?])
        })
        .collect();
    let Some(faces) = faces else {
        return Ok(());
    };
    let mut packed = vec![[0i16; 3]; obj.positions.len()];
    pack_positions(&obj.positions, &mut packed).map_err(|e| format!("{name}: {e}"))?;
    match check_packing(&obj.positions, &packed, &faces) {
        Err(MeshError::Collapsed { triangle, vertex }) => Err(format!(
            "{name}: vertex {} (v line {}) lies so far out that packing the mesh flattens face {} and half the others",
            vertex,
            vertex + 1,
            triangle + 1
        )),
        Err(e) => Err(format!("{name}: {e}")),
        Ok(()) => Ok(()),
    }
}

impl HostMesh {
    /// A mesh from vertex data; builds the edge map.
    ///
    /// # Errors
    /// More than 65535 vertices, or what [`Mesh::new`] refuses.
    pub fn new(
        name: &str,
        positions: Vec<[f32; 3]>,
        normals: Vec<[f32; 3]>,
        triangles: Vec<[usize; 3]>,
    ) -> Result<HostMesh, String> {
        if positions.len() > usize::from(u16::MAX) + 1 {
            return Err(format!(
                "{name}: {} vertices, at most 65536 supported",
                positions.len()
            ));
        }
        let triangles: Vec<[u16; 3]> = triangles.iter().map(|t| t.map(|i| i as u16)).collect();
        let mut scratch = vec![(0u16, 0u16, 0u32); 3 * triangles.len()];
        let mut edge_map = vec![[0u32; 3]; triangles.len()];
        let edges = build_edge_map(&triangles, &mut scratch, &mut edge_map)
            .map_err(|e| format!("{name}: {e:?}"))?;
        let mut packed_positions = vec![[0i16; 3]; positions.len()];
        let mut packed_normals = vec![[0i16; 3]; normals.len()];
        let packing = pack_positions(&positions, &mut packed_positions)
            .map_err(|e| format!("{name}: {e:?}"))?;
        pack_normals(&normals, &mut packed_normals).map_err(|e| format!("{name}: {e:?}"))?;
        let mesh = HostMesh {
            name: name.to_string(),
            positions,
            normals,
            triangles,
            edge_map,
            edges,
            packed_positions,
            packed_normals,
            packing,
        };
        mesh.core().map_err(|e| format!("{name}: {e:?}"))?;
        Ok(mesh)
    }

    /// The core's view of it.
    ///
    /// # Errors
    /// As [`Mesh::new`].
    pub fn core(&self) -> Result<Mesh<'_>, MeshError> {
        Mesh::new(
            &self.packed_positions,
            &self.packed_normals,
            &self.triangles,
            self.packing,
        )
    }

    /// Vertex `v`'s normal as the core reads it: the packed direction.
    #[must_use]
    pub fn packed_normal(&self, v: usize) -> [f32; 3] {
        self.packed_normals[v].map(|c| f32::from(c) / 32767.0)
    }

    /// From a parsed OBJ: its normals where every corner has one, else
    /// normals computed by [`HostMesh::with_computed_normals`].
    ///
    /// # Errors
    /// As [`HostMesh::new`]; also zero or non-finite file normals.
    pub fn from_obj(name: &str, obj: &Obj) -> Result<HostMesh, String> {
        let has_normals = obj.triangles.iter().flatten().all(|c| c.1.is_some());
        if !has_normals {
            let tris: Vec<[usize; 3]> = obj.triangles.iter().map(|t| t.map(|c| c.0)).collect();
            return HostMesh::with_computed_normals(name, &obj.positions, &tris);
        }
        let (corners, tris) = obj::unify(obj);
        let positions = corners.iter().map(|c| obj.positions[c.0]).collect();
        let normals = corners
            .iter()
            .map(|c| {
                let n = obj.normals[c.1.unwrap_or(0)];
                normalised(n).ok_or_else(|| format!("{name}: a zero normal {n:?}"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        HostMesh::new(name, positions, normals, tris)
    }

    /// Reads an OBJ file.
    ///
    /// # Errors
    /// I/O and parse errors, naming the file (and line); a vertex so far
    /// out that packing would flatten the mesh
    /// ([`quadshade::mesh::check_packing`], naming the file's vertex).
    pub fn load(path: &str) -> Result<HostMesh, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        let obj = obj::parse(&text, path).map_err(|e: ParseError| e.to_string())?;
        check_obj_packing(path, &obj)?;
        let name = std::path::Path::new(path)
            .file_stem()
            .map_or("mesh".into(), |s| s.to_string_lossy().into_owned());
        HostMesh::from_obj(&name, &obj)
    }

    /// Area-weighted vertex normals, welding corners that share a position
    /// and whose faces meet within [`CREASE_DEGREES`]; degenerate faces
    /// are dropped.
    ///
    /// # Errors
    /// As [`HostMesh::new`].
    pub fn with_computed_normals(
        name: &str,
        positions: &[[f32; 3]],
        triangles: &[[usize; 3]],
    ) -> Result<HostMesh, String> {
        // Weld by exact position.
        let mut weld: FixedHashMap<[u32; 3], usize> = FixedHashMap::default();
        let pos_id: Vec<usize> = positions
            .iter()
            .map(|p| {
                let n = weld.len();
                *weld.entry(p.map(f32::to_bits)).or_insert(n)
            })
            .collect();
        let faces: Vec<([usize; 3], [f32; 3])> = triangles
            .iter()
            .filter_map(|t| {
                let n = cross(
                    sub(positions[t[1]], positions[t[0]]),
                    sub(positions[t[2]], positions[t[0]]),
                );
                normalised(n).map(|_| (*t, n))
            })
            .collect();
        let mut around: Vec<Vec<usize>> = vec![Vec::new(); weld.len()];
        for (f, (t, _)) in faces.iter().enumerate() {
            for &v in t {
                around[pos_id[v]].push(f);
            }
        }
        let cos_crease = CREASE_DEGREES.to_radians().cos();
        let mut out_pos = Vec::new();
        let mut out_nrm = Vec::new();
        let mut ids: FixedHashMap<(usize, [u32; 3]), usize> = FixedHashMap::default();
        let mut out_tris = Vec::with_capacity(faces.len());
        for (t, n_f) in &faces {
            let unit_f = normalised(*n_f).unwrap_or([0.0, 0.0, 1.0]);
            let corner = t.map(|v| {
                let mut sum = [0f32; 3];
                for &g in &around[pos_id[v]] {
                    let n_g = faces[g].1;
                    if dot(unit_f, normalised(n_g).unwrap_or(unit_f)) >= cos_crease {
                        sum = [sum[0] + n_g[0], sum[1] + n_g[1], sum[2] + n_g[2]];
                    }
                }
                let n = normalised(sum).unwrap_or(unit_f);
                *ids.entry((pos_id[v], n.map(f32::to_bits)))
                    .or_insert_with(|| {
                        out_pos.push(positions[v]);
                        out_nrm.push(n);
                        out_pos.len() - 1
                    })
            });
            out_tris.push(corner);
        }
        HostMesh::new(name, out_pos, out_nrm, out_tris)
    }

    /// Centre and radius of the bounding box's circumscribed sphere.
    #[must_use]
    pub fn bounds(&self) -> ([f32; 3], f32) {
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for p in &self.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let c = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
        let r = dot(sub(hi, c), sub(hi, c)).sqrt();
        (c, r.max(1e-6))
    }
}
