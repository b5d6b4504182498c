//! How tight adaptive shading's proven bound is where a scene has its
//! triangles: over every visible triangle of a frame, the bound of
//! Gouraud's plane and of the six-node quadric against their true
//! distance from per-pixel Phong (f64 lighting of the interpolated
//! normals, sampled densely), by decile of the corners' largest `N.H`
//! (near a highlight the bound is loosest), and by the triangle's size in
//! pixels (what a decision there can save).

use quadshade::adaptive::bound::{allowance, regularity, Regularity};
use quadshade::adaptive::split::Piece;
use quadshade::intensity::Intensity;
use quadshade::light::{LightTerm, Lighting};
use quadshade::raster::Cull;
use quadshade::shade::Corners;
use quadshade::vector::{Vec3q, VEC_ONE};

use crate::render::{prepare, HostStorage};
use crate::scenes::Scene;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn f(v: Vec3q) -> [f64; 3] {
    v.0.map(|c| f64::from(c) / f64::from(VEC_ONE))
}

/// Formula (1), Blinn, in f64 at the normalised `m`, in raw Q16.16, of
/// one light's diffuse and specular terms (the ambient, a constant both
/// surfaces reproduce, left out).
fn term(m: [f64; 3], t: &LightTerm, n: i32) -> f64 {
    let k = |x: i32| f64::from(x) / f64::from(VEC_ONE);
    let len = dot(m, m).sqrt();
    let nn = m.map(|c| c / len);
    let nl = dot(nn, f(t.light));
    let mut i = 0.0;
    if nl > 0.0 {
        i += k(t.kd) * nl;
        let c = dot(nn, f(t.half));
        if c > 0.0 || n == 0 {
            i += k(t.ks) * c.max(0.0).powi(n);
        }
    }
    i * 255.0 * 65536.0
}

/// The largest distances, raw Q16.16, of Gouraud's plane and of the
/// quadric (both through the f64 lighting at their nodes) from the f64
/// lighting over the piece of corner normals `unit`, sampled at the
/// points of a barycentric grid of `steps` per edge.
#[must_use]
pub fn sampled_errors(unit: &[Vec3q; 3], lighting: &Lighting, steps: u32) -> (f64, f64) {
    let n = i32::from(lighting.material().shininess());
    let p = unit.map(f);
    let at = |w: [f64; 3]| {
        let mix = [0, 1, 2].map(|c| (0..3).map(|k| w[k] * p[k][c]).sum::<f64>());
        lighting
            .terms()
            .iter()
            .map(|t| term(mix, t, n))
            .sum::<f64>()
    };
    let vertex = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(at);
    let mid = [[0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]].map(at);
    let (mut e_g, mut e_q) = (0.0f64, 0.0f64);
    for i in 0..=steps {
        for j in 0..=steps - i {
            let w = [i, j, steps - i - j].map(|x| f64::from(x) / f64::from(steps));
            let t = at(w);
            let plane: f64 = (0..3).map(|k| vertex[k] * w[k]).sum();
            let quad: f64 = (0..3)
                .map(|k| {
                    vertex[k] * w[k] * (2.0 * w[k] - 1.0) + 4.0 * mid[k] * w[k] * w[(k + 1) % 3]
                })
                .sum();
            e_g = e_g.max((t - plane).abs());
            e_q = e_q.max((t - quad).abs());
        }
    }
    (e_g, e_q)
}

/// One visible triangle: the corners' largest `N.H`, the bound where one
/// holds, the sampled errors and the allowance its size leaves.
#[derive(Clone, Copy, Debug)]
struct Case {
    nh: f64,
    bound: Option<(i64, i64)>,
    error: (f64, f64),
    allowance: i64,
    area_px: i64,
}

impl Case {
    /// Whether the bound admits Gouraud or the quadric.
    fn proven(&self) -> bool {
        self.bound.is_some_and(|b| b.0.min(b.1) <= self.allowance)
    }

    /// Whether the sampled error does (what a tight bound would admit).
    fn admissible(&self) -> bool {
        self.error.0.min(self.error.1) <= self.allowance as f64
    }
}

/// A decile of the triangles by `N.H`.
#[derive(Clone, Debug, PartialEq)]
pub struct Decile {
    /// The `N.H` range.
    pub nh: (f64, f64),
    /// Triangles in it.
    pub triangles: usize,
    /// Those the bound holds for (no terminator or highlight edge inside).
    pub bounded: usize,
    /// Median bound / sampled error, Gouraud's plane.
    pub plane_ratio: f64,
    /// Median bound / sampled error, the quadric.
    pub quadric_ratio: f64,
    /// Triangles whose bound admits Gouraud or the quadric.
    pub proven: usize,
    /// Triangles whose sampled error does (what a tight bound would admit).
    pub admissible: usize,
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Every visible triangle of `scene` at `w x h` for `budget`.
fn cases(scene: &Scene, (w, h): (u32, u32), budget: Intensity) -> Result<Vec<Case>, String> {
    let camera = scene.camera(w, h).map_err(|e| format!("camera: {e}"))?;
    let mut storage = HostStorage::for_scene(scene);
    let mut frame = prepare(scene, &camera, &mut storage).map_err(|e| format!("{e:?}"))?;
    let mut cases = Vec::new();
    for t in 0..frame.mesh().triangles().len() {
        if frame.cull(t, Cull::Back).is_err() {
            continue;
        }
        frame.light_vertices(t);
        let Some(nodes) = frame.triangle(t) else {
            continue;
        };
        let (lighting, _) = frame.split_lighting();
        let unit = nodes.normal;
        let half = lighting.terms().first().map_or([0.0; 3], |t| f(t.half));
        let nh = unit
            .iter()
            .map(|&n| dot(f(n), half))
            .fold(f64::MIN, f64::max);
        let bound = match regularity(&unit, lighting) {
            Regularity::Bounded(b) => Some((b.gouraud, b.quadric)),
            _ => None,
        };
        // The extent the decision measures the allowance over.
        let whole = Piece::whole(&Corners::of(&nodes), [Intensity::ZERO; 3]);
        cases.push(Case {
            nh,
            bound,
            error: sampled_errors(&unit, lighting, 32),
            allowance: allowance(budget, whole.extent_px(), lighting.arithmetic_error()),
            area_px: whole.area_px(),
        });
    }
    Ok(cases)
}

/// The deciles of `scene`'s visible triangles at `size` for `budget`.
///
/// # Errors
/// The scene's camera or frame refused.
pub fn deciles(scene: &Scene, size: (u32, u32), budget: Intensity) -> Result<Vec<Decile>, String> {
    let mut cases = cases(scene, size, budget)?;
    cases.sort_by(|a, b| a.nh.total_cmp(&b.nh));
    let n = cases.len();
    let deciles = (0..10)
        .filter_map(|d| {
            let part = &cases[d * n / 10..(d + 1) * n / 10];
            let (first, last) = (part.first()?, part.last()?);
            let bounded: Vec<&Case> = part.iter().filter(|c| c.bound.is_some()).collect();
            // Ratios where the error is above a raw step's noise.
            let ratio = |pick: fn(&Case) -> (f64, f64)| {
                median(
                    bounded
                        .iter()
                        .map(|c| pick(c))
                        .filter(|&(_, e)| e > 16.0)
                        .map(|(b, e)| b / e)
                        .collect(),
                )
            };
            Some(Decile {
                nh: (first.nh, last.nh),
                triangles: part.len(),
                bounded: bounded.len(),
                plane_ratio: ratio(|c| (c.bound.map_or(0, |b| b.0) as f64, c.error.0)),
                quadric_ratio: ratio(|c| (c.bound.map_or(0, |b| b.1) as f64, c.error.1)),
                proven: part.iter().filter(|c| c.proven()).count(),
                admissible: part.iter().filter(|c| c.admissible()).count(),
            })
        })
        .collect();
    Ok(deciles)
}

/// The deciles as a markdown table.
#[must_use]
pub fn table(deciles: &[Decile]) -> String {
    let mut out = String::from(
        "| N.H decile | N.H | triangles | bounded | bound / error, plane | bound / error, quadric | proven | admissible |\n|---:|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for (k, d) in deciles.iter().enumerate() {
        out += &format!(
            "| {} | {:.3} to {:.3} | {} | {} | {:.1} | {:.1} | {} | {} |\n",
            k + 1,
            d.nh.0,
            d.nh.1,
            d.triangles,
            d.bounded,
            d.plane_ratio,
            d.quadric_ratio,
            d.proven,
            d.admissible
        );
    }
    out
}

/// The triangles of one range of sizes.
#[derive(Clone, Debug, PartialEq)]
pub struct SizeRange {
    /// Whole pixels, from and below.
    pub px: (i64, i64),
    /// Triangles in it.
    pub triangles: usize,
    /// Their mean size, whole pixels.
    pub mean_px: f64,
    /// Triangles whose bound admits Gouraud or the quadric.
    pub proven: usize,
    /// Triangles whose sampled error does.
    pub admissible: usize,
}

/// The sizes the ranges start at, whole pixels: below 16 no bound is
/// computed (`adaptive::estimate::DECIDE_MIN_PX`), from 24 the estimate
/// samples.
const SIZE_STARTS: [i64; 7] = [0, 8, 16, 24, 48, 96, 192];

/// `scene`'s visible triangles at `size` for `budget`, by their size in
/// pixels: how often the bound proves a surface where a decision costs
/// the same whatever the size.
///
/// # Errors
/// The scene's camera or frame refused.
pub fn by_size(
    scene: &Scene,
    size: (u32, u32),
    budget: Intensity,
) -> Result<Vec<SizeRange>, String> {
    let cases = cases(scene, size, budget)?;
    Ok(SIZE_STARTS
        .iter()
        .enumerate()
        .map(|(k, &from)| {
            let below = SIZE_STARTS.get(k + 1).copied().unwrap_or(i64::MAX);
            let part: Vec<&Case> = cases
                .iter()
                .filter(|c| (from..below).contains(&c.area_px))
                .collect();
            let total: i64 = part.iter().map(|c| c.area_px).sum();
            SizeRange {
                px: (from, below),
                triangles: part.len(),
                mean_px: total as f64 / part.len().max(1) as f64,
                proven: part.iter().filter(|c| c.proven()).count(),
                admissible: part.iter().filter(|c| c.admissible()).count(),
            }
        })
        .collect())
}

/// The size ranges as a markdown table.
#[must_use]
pub fn size_table(ranges: &[SizeRange]) -> String {
    let mut out = String::from(
        "| pixels | triangles | mean px | proven | admissible |\n|---|---:|---:|---:|---:|\n",
    );
    for r in ranges {
        let px = if r.px.1 == i64::MAX {
            format!("{} and more", r.px.0)
        } else {
            format!("{} to {}", r.px.0, r.px.1 - 1)
        };
        out += &format!(
            "| {px} | {} | {:.1} | {} | {} |\n",
            r.triangles, r.mean_px, r.proven, r.admissible
        );
    }
    out
}
