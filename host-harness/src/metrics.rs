//! Accuracy of a render against the f64 references, in 8-bit output LSB.
//!
//! - model + arithmetic error: `|8-bit output - 255 * f64 Phong|`, as max,
//!   p99, mean, the count over 1 LSB and PSNR;
//! - arithmetic error alone: `|fixed-point intensity before rounding -
//!   255 * f64 quadric|`, where the f64 quadric is fitted to the f64 node
//!   intensities (quadric modes only);
//! - coverage: pixels where the core's coverage differs from the f64
//!   top-left coverage of the same snapped triangles.
//!
//! The reference for a pixel is the triangle the core drew there (depth
//! ties are the core's business; shading error is what is measured).

use crate::mesh::HostMesh;
use crate::reference::{self, Lighting, Model, ScreenTri, Vec3};
use crate::render::Probe;
use crate::scenes::Scene;
use quadshade::camera::Camera;
use quadshade::frame::Frame;
use quadshade::light::ReflectionModel;
use quadshade::mesh::PACKED_ONE;
use quadshade::placement::Placement;
use serde::Serialize;

/// The f64 view of one frame: per triangle its snapped screen triangle and
/// f64 nodes, or `None` for a triangle the core cannot draw.
#[derive(Debug)]
pub struct FrameReference {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    /// The f64 lighting.
    pub lighting: Lighting,
    /// Per triangle, its pieces.
    pub tris: Vec<Pieces>,
}

fn to_f64(v: [f32; 3]) -> Vec3 {
    v.map(f64::from)
}

/// A world direction in the screen frame, turned in f64 by the camera's
/// rotation.
pub fn screen_direction(camera: &Camera, d: [f32; 3]) -> Vec3 {
    camera.screen_rotation().map(|r| {
        (0..3)
            .map(|k| f64::from(r[k]) * f64::from(d[k]))
            .sum::<f64>()
    })
}

/// Per triangle of `mesh`, placed by `placement`, its snapped screen
/// triangle as `frame` projected it and its normals as the core reads
/// them (packed), turned by the placement in `f32` (exact for the
/// identity) and into the screen frame in f64. A triangle with a corner
/// nearer than the camera's near plane is clipped there in f64 (the
/// core's way: the corners in front, then the cut of each edge that
/// crosses, fanned from the first), its cuts projected and their
/// normals mixed in f64; none for a triangle with a corner the core
/// cannot draw.
#[must_use]
pub fn screen_triangles(
    mesh: &HostMesh,
    placement: &Placement,
    camera: &Camera,
    frame: &Frame<'_, '_>,
) -> Vec<Pieces> {
    let turn = placement.rotation();
    let near = f64::from(camera.near());
    mesh.triangles
        .iter()
        .map(|t| {
            let mut corners = [([0.0; 2], [0.0; 3], [0.0; 4], true); 3];
            for (k, &index) in t.iter().enumerate() {
                let v = usize::from(index);
                let m = mesh.packed_normal(v);
                let world: [f32; 3] =
                    core::array::from_fn(|i| (0..3).map(|j| turn[i][j] * m[j]).sum());
                let normal = reference::normalise(screen_direction(camera, world));
                let clip = clip_coordinates(mesh, placement, camera, v);
                match frame.vertices()[v].projected() {
                    Some(p) => {
                        let p = [
                            f64::from(p.position.x) / 256.0,
                            f64::from(p.position.y) / 256.0,
                        ];
                        corners[k] = (p, normal, clip, true);
                    }
                    None if clip[3] < near => corners[k] = ([0.0; 2], normal, clip, false),
                    None => return Vec::new(),
                }
            }
            if corners.iter().all(|c| c.3) {
                return vec![ScreenTri {
                    p: corners.map(|c| c.0),
                    n: corners.map(|c| c.1),
                }];
            }
            let (w, h) = (f64::from(camera.width()), f64::from(camera.height()));
            let mut polygon: Vec<([f64; 2], Vec3)> = Vec::new();
            for a in 0..3 {
                let b = (a + 1) % 3;
                let (ca, cb) = (&corners[a], &corners[b]);
                if ca.3 {
                    polygon.push((ca.0, ca.1));
                }
                if ca.3 != cb.3 {
                    let (f, r) = if ca.3 { (ca, cb) } else { (cb, ca) };
                    let weights = [near - r.2[3], f.2[3] - near];
                    let mix =
                        |x: f64, y: f64| (x * weights[0] + y * weights[1]) / (f.2[3] - r.2[3]);
                    let cut: [f64; 4] = core::array::from_fn(|i| mix(f.2[i], r.2[i]));
                    let p = [
                        w / 2.0 * (cut[0] / cut[3] + 1.0),
                        h / 2.0 * (1.0 - cut[1] / cut[3]),
                    ];
                    let n = reference::normalise(core::array::from_fn(|i| mix(f.1[i], r.1[i])));
                    polygon.push((p, n));
                }
            }
            (2..polygon.len())
                .map(|k| ScreenTri {
                    p: [polygon[0].0, polygon[k - 1].0, polygon[k].0],
                    n: [polygon[0].1, polygon[k - 1].1, polygon[k].1],
                })
                .collect()
        })
        .collect()
}

/// A triangle's pieces on screen: one, two for a triangle clipped at the
/// near plane, none for one the core cannot draw.
pub type Pieces = Vec<ScreenTri>;

/// The piece of `pieces` that holds `q`: the one whose top-left rule
/// covers it, else (a pixel the core's rounding gave to the triangle) the
/// one it lies least outside of.
#[must_use]
pub fn piece_at(pieces: &[ScreenTri], q: [f64; 2]) -> Option<&ScreenTri> {
    if pieces.len() < 2 {
        return pieces.first();
    }
    pieces
        .iter()
        .find(|t| reference::covers(&t.p, q))
        .or_else(|| {
            pieces.iter().max_by(|a, b| {
                let inside = |t: &ScreenTri| {
                    reference::barycentric(&t.p, q).map_or(f64::NEG_INFINITY, |l| {
                        l.into_iter().fold(f64::INFINITY, f64::min)
                    })
                };
                inside(a).total_cmp(&inside(b))
            })
        })
}

/// Clip coordinates of vertex `v` of `mesh` (its packed position),
/// placed by `placement`, in f64.
fn clip_coordinates(mesh: &HostMesh, placement: &Placement, camera: &Camera, v: usize) -> [f64; 4] {
    let (rotation, scale, translation) = placement.parts();
    let q = mesh.packed_positions[v];
    let model: [f64; 3] = core::array::from_fn(|k| {
        f64::from(mesh.packing.centre[k])
            + f64::from(q[k]) * f64::from(mesh.packing.half[k]) / f64::from(PACKED_ONE)
    });
    let world: [f64; 3] = core::array::from_fn(|i| {
        (0..3)
            .map(|k| f64::from(rotation[i][k]) * f64::from(scale) * model[k])
            .sum::<f64>()
            + f64::from(translation[i])
    });
    core::array::from_fn(|i| {
        let r = camera.clip_row(i);
        (0..3).map(|k| f64::from(r[k]) * world[k]).sum::<f64>() + f64::from(r[3])
    })
}

impl FrameReference {
    /// Builds the references of a prepared frame.
    #[must_use]
    pub fn new(scene: &Scene, camera: &Camera, frame: &Frame<'_, '_>) -> FrameReference {
        let [ka, kd, ks, n] = scene.coefficients;
        let lighting = Lighting {
            light: reference::normalise(to_f64(camera.direction_to_screen(scene.light))),
            model: match scene.model {
                ReflectionModel::Blinn => Model::Blinn,
                ReflectionModel::Phong => Model::Phong,
            },
            ka: f64::from(ka),
            kd: f64::from(kd),
            ks: f64::from(ks),
            shininess: f64::from(n).round(),
        };
        let tris = screen_triangles(&scene.mesh, &Placement::IDENTITY, camera, frame);
        FrameReference {
            width: frame.width(),
            height: frame.height(),
            lighting,
            tris,
        }
    }

    /// Pixels covered by the f64 top-left rule (front faces only, as the
    /// core culls back faces).
    #[must_use]
    pub fn coverage(&self) -> Vec<bool> {
        let (w, h) = (self.width as usize, self.height as usize);
        let mut cov = vec![false; w * h];
        for t in self.tris.iter().flatten() {
            let p = &t.p;
            let s = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
            if s >= 0.0 {
                continue; // back face (or degenerate) in y-down coordinates
            }
            let lo = |k: usize| p.iter().map(|q| q[k]).fold(f64::INFINITY, f64::min);
            let hi = |k: usize| p.iter().map(|q| q[k]).fold(f64::NEG_INFINITY, f64::max);
            let x0 = (lo(0) - 0.5).ceil().max(0.0) as usize;
            let x1 = ((hi(0) - 0.5).floor().min(w as f64 - 1.0)).max(-1.0);
            let y0 = (lo(1) - 0.5).ceil().max(0.0) as usize;
            let y1 = ((hi(1) - 0.5).floor().min(h as f64 - 1.0)).max(-1.0);
            if x1 < 0.0 || y1 < 0.0 {
                continue;
            }
            for y in y0..=y1 as usize {
                for x in x0..=x1 as usize {
                    if reference::covers(p, [x as f64 + 0.5, y as f64 + 0.5]) {
                        cov[y * w + x] = true;
                    }
                }
            }
        }
        cov
    }
}

/// Accuracy of one method on one scene.
#[derive(Debug, Clone, Serialize)]
pub struct Accuracy {
    /// Largest error, LSB.
    pub max_err: f64,
    /// 99th percentile, LSB.
    pub p99_err: f64,
    /// Mean, LSB.
    pub mean_err: f64,
    /// Pixels more than 1 LSB off.
    pub pixels_over_1lsb: usize,
    /// PSNR in dB (`null` for a perfect match).
    pub psnr_db: Option<f64>,
    /// Largest arithmetic error, LSB (quadric modes).
    pub max_arith_err: Option<f64>,
}

/// Per-pixel errors of a probe render (`None` where uncovered).
#[must_use]
pub fn pixel_errors(reference: &FrameReference, probe: &[Probe]) -> Vec<Option<f64>> {
    let w = reference.width as usize;
    probe
        .iter()
        .enumerate()
        .map(|(idx, p)| {
            let (i, t) = (*p)?;
            let centre = [(idx % w) as f64 + 0.5, (idx / w) as f64 + 0.5];
            let tri = piece_at(&reference.tris[t as usize], centre)?;
            let truth =
                255.0 * reference::phong_value(tri, &reference.lighting, centre)?.clamp(0.0, 1.0);
            Some((f64::from(i.to_u8()) - truth).abs())
        })
        .collect()
}

/// Summarises per-pixel errors; `arith` adds the arithmetic error.
#[must_use]
pub fn accuracy(reference: &FrameReference, probe: &[Probe], arith: bool) -> Accuracy {
    let mut errs: Vec<f64> = pixel_errors(reference, probe)
        .into_iter()
        .flatten()
        .collect();
    errs.sort_by(f64::total_cmp);
    let n = errs.len().max(1) as f64;
    let mse = errs.iter().map(|e| e * e).sum::<f64>() / n;
    let max_arith_err = arith.then(|| {
        let w = reference.width as usize;
        probe
            .iter()
            .enumerate()
            .filter_map(|(idx, p)| {
                let (i, t) = (*p)?;
                let centre = [(idx % w) as f64 + 0.5, (idx / w) as f64 + 0.5];
                let tri = piece_at(&reference.tris[t as usize], centre)?;
                let (vertex, midpoint) = reference::node_intensities(tri, &reference.lighting);
                let truth = 255.0 * reference::quadric_value(&tri.p, vertex, midpoint, centre)?;
                Some((f64::from(i.to_bits()) / 65536.0 - truth).abs())
            })
            .fold(0.0, f64::max)
    });
    Accuracy {
        max_err: errs.last().copied().unwrap_or(0.0),
        p99_err: errs
            .get(((errs.len() as f64 * 0.99) as usize).min(errs.len().saturating_sub(1)))
            .copied()
            .unwrap_or(0.0),
        mean_err: errs.iter().sum::<f64>() / n,
        pixels_over_1lsb: errs.iter().filter(|&&e| e > 1.0).count(),
        psnr_db: (mse > 0.0).then(|| 10.0 * (255.0 * 255.0 / mse).log10()),
        max_arith_err,
    }
}
