//! The report of a scene file: every method drawn through one depth test,
//! with errors per channel against the f64 reference of
//! `I_c = ka amb col_c + kd max(0, N.L) col_c + ks max(0, N.H)^n`, the
//! normal interpolated in screen space as Phong shading does.
//!
//! The reference of a pixel is the triangle of the object the core drew
//! there (depth ties are the core's business). The core draws a shiny
//! object in two layers, the tinted diffuse light and the white highlight
//! over it ([`quadshade::display::highlight`]).

use crate::images;
use crate::metrics::{screen_direction, screen_triangles};
use crate::reference::{self, Lighting, Model};
use crate::scene_file::fine_maps::{FineMaps, SceneMap};
use crate::scene_file::{self, FileScene, FramePlan};
use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use quadshade::camera::Camera;
use quadshade::intensity::Intensity;
use quadshade::light::ReflectionModel;
use quadshade::mode::ShadingMode;
use quadshade::render::ColourMap;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// The probe of one frame: what the display map shows, with the
/// triangle and object the first layer drew.
#[derive(Debug, Clone)]
struct ObjectProbe<'t> {
    map: SceneMap<'t, Rgb888>,
    object: u32,
}

/// A probed pixel: its colour, triangle, object.
type Probed = Option<(Rgb888, u32, u32)>;

impl ColourMap for ObjectProbe<'_> {
    type Colour = Probed;
    fn colour(&self, i: Intensity, triangle: u32, x: u32, y: u32) -> Probed {
        Some((self.map.colour(i, triangle, x, y), triangle, self.object))
    }
    fn background(&self) -> Probed {
        None
    }
    fn draws_over(&self) -> bool {
        self.map.draws_over()
    }
    fn over(&self, below: Probed, i: Intensity, triangle: u32, x: u32, y: u32) -> Probed {
        below.map(|(c, t, o)| (self.map.over(c, i, triangle, x, y), t, o))
    }
    fn combine<B: ColourMap<Colour = Probed>>(
        &self,
        below: &B,
        i_below: Intensity,
        i: Intensity,
        triangle: u32,
        x: u32,
        y: u32,
    ) -> Probed {
        let under = below.colour(i_below, triangle, x, y);
        match &self.map {
            SceneMap::Highlight(h) => {
                under.map(|(_, t, o)| (h.combine(h, i_below, i, triangle, x, y), t, o))
            }
            _ => self.over(under, i, triangle, x, y),
        }
    }
}

/// The f64 reference of one object: its screen triangles, and per light
/// its diffuse and specular lighting and colour.
struct ObjectReference {
    tris: Vec<crate::metrics::Pieces>,
    lights: Vec<(Lighting, Lighting, [f64; 3])>,
    ambient: [f64; 3],
    colour: [f64; 3],
}

/// One method's accuracy on the scene.
#[derive(Debug, Clone, Serialize)]
pub struct MethodAccuracy {
    /// The method.
    pub method: String,
    /// Largest error over pixels and channels, LSB.
    pub max_err: f64,
    /// 99th percentile of the per-pixel largest channel error.
    pub p99_err: f64,
    /// Mean of the per-pixel largest channel error.
    pub mean_err: f64,
    /// Pixels whose largest channel error exceeds 1 LSB.
    pub pixels_over_1lsb: usize,
    /// Pixels drawn.
    pub pixels: usize,
    /// Host median of whole frames, ns per covered pixel.
    pub ns_per_px: f64,
    /// Adaptive shading: the triangles and pieces it drew with Gouraud's
    /// plane and with the quadric (zero for the other methods).
    pub surfaces: (u32, u32),
}

fn references(
    file: &FileScene,
    camera: &Camera,
    frames: &[&quadshade::frame::Frame<'_, '_>],
) -> Vec<ObjectReference> {
    let model = match file.model {
        ReflectionModel::Blinn => Model::Blinn,
        ReflectionModel::Phong => Model::Phong,
    };
    file.objects
        .iter()
        .zip(frames)
        .map(|(o, frame)| {
            let (colour, [ka, kd, ks, n]) = o.exact;
            let tris = screen_triangles(&o.mesh, &o.placement, camera, frame);
            let lighting = |light, kd: f32, ks: f32| Lighting {
                light,
                model,
                ka: 0.0,
                kd: f64::from(kd),
                ks: f64::from(ks),
                shininess: f64::from(n).round(),
            };
            let lights = file
                .lights
                .iter()
                .map(|&(direction, lcol)| {
                    let l = reference::normalise(screen_direction(camera, direction));
                    (
                        lighting(l, kd, 0.0),
                        lighting(l, 0.0, ks),
                        lcol.map(f64::from),
                    )
                })
                .collect();
            ObjectReference {
                tris,
                lights,
                ambient: file.ambient.map(|a| f64::from(ka) * f64::from(a)),
                colour: colour.map(f64::from),
            }
        })
        .collect()
}

/// Renders `file` with every mode and measures each against the f64
/// reference, writing `metrics.json`, one PNG and one error map per mode
/// and `report.html` into `dir`.
///
/// # Errors
/// What the core refuses, or a file that cannot be written.
pub fn run(
    path: &str,
    (w, h): (u32, u32),
    modes: &[ShadingMode],
    dir: &Path,
) -> Result<Vec<MethodAccuracy>, String> {
    let file = scene_file::load(path)?;
    let camera = file.camera(w, h).map_err(|e| format!("{path}: {e}"))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut results = Vec::new();
    for &mode in modes {
        let name = crate::modes::name(mode);
        // The references from the frames the render uses (each object's
        // first frame: all its frames project alike).
        let plans = scene_file::frames_of(&file);
        let fine = FineMaps::of(&file, &plans, Rgb888::BLACK);
        let probe_of = |f: &FramePlan| ObjectProbe {
            map: fine.map(f),
            object: f.of.object as u32,
        };
        let firsts = scene_file::renderer_plans(&plans);
        let refs = scene_file::with_renderers(&file, &camera, mode, probe_of, |r| {
            let mut seen = vec![false; file.objects.len()];
            let frames: Vec<_> = r
                .iter()
                .zip(firsts.iter().map(|&i| &plans[i]))
                .filter(|(_, p)| !std::mem::replace(&mut seen[p.of.object], true))
                .map(|(r, _)| r.frame())
                .collect();
            references(&file, &camera, &frames)
        })?;
        let (probe, stats) = scene_file::render_mapped(&file, &camera, mode, probe_of, None, 16)?;
        let mut times = Vec::new();
        for _ in 0..3 {
            let t = Instant::now();
            scene_file::render(
                &file,
                &camera,
                mode,
                embedded_graphics::pixelcolor::Rgb888::new(0, 0, 0),
                16,
            )?;
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        let errors: Vec<Option<f64>> = probe
            .iter()
            .enumerate()
            .map(|(idx, p)| {
                let (shown, t, o) = (*p)?;
                let r = &refs[o as usize];
                let q = [(idx as u32 % w) as f64 + 0.5, (idx as u32 / w) as f64 + 0.5];
                let tri = crate::metrics::piece_at(&r.tris[t as usize], q)?;
                let mut truth: [f64; 3] = core::array::from_fn(|c| r.ambient[c] * r.colour[c]);
                for (diffuse, specular, lcol) in &r.lights {
                    let d = reference::phong_value(tri, diffuse, q)?;
                    let s = reference::phong_value(tri, specular, q)?;
                    for ((t, l), col) in truth.iter_mut().zip(lcol).zip(&r.colour) {
                        *t += l * (col * d + s);
                    }
                }
                let shown = [shown.r(), shown.g(), shown.b()];
                Some(
                    (0..3)
                        .map(|c| (f64::from(shown[c]) - 255.0 * truth[c].clamp(0.0, 1.0)).abs())
                        .fold(0.0, f64::max),
                )
            })
            .collect();
        let mut errs: Vec<f64> = errors.iter().flatten().copied().collect();
        errs.sort_by(f64::total_cmp);
        let n = errs.len().max(1);
        let result = MethodAccuracy {
            method: name.clone(),
            max_err: errs.last().copied().unwrap_or(0.0),
            p99_err: errs.get((n * 99 / 100).min(n - 1)).copied().unwrap_or(0.0),
            mean_err: errs.iter().sum::<f64>() / n as f64,
            pixels_over_1lsb: errs.iter().filter(|&&e| e > 1.0).count(),
            pixels: errs.len(),
            ns_per_px: times[1] * 1e9 / n as f64,
            surfaces: (stats.adaptive.gouraud, stats.adaptive.quadric),
        };
        let save = |img: image::RgbaImage, file: String| {
            let p = dir.join(file);
            img.save(&p).map_err(|e| format!("{}: {e}", p.display()))
        };
        save(
            scene_file::render_rgba(&file, &camera, mode, 16)?,
            format!("{name}.png"),
        )?;
        let heat = images::heat_map(w, h, &errors);
        let heat = image::DynamicImage::ImageRgb8(heat).to_rgba8();
        save(heat, format!("{name}-error.png"))?;
        results.push(result);
    }
    let json =
        serde_json::json!({ "scene_file": path, "width": w, "height": h, "methods": results });
    let p = dir.join("metrics.json");
    std::fs::write(
        &p,
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?,
    )
    .map_err(|e| format!("{}: {e}", p.display()))?;
    let mut html = format!(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>quadshade: {path}</title></head><body>\
         <h1>{path}, {w}x{h}</h1><p>Errors in 8-bit LSB, the largest channel of each pixel, against f64 \
         per-pixel Phong with white highlights.</p>\
         <table border=\"1\"><tr><th>method</th><th>max</th><th>p99</th><th>mean</th><th>px &gt; 1 LSB</th><th>ns/px</th><th>picture</th><th>error</th></tr>"
    );
    for r in &results {
        html += &format!(
            "<tr><td>{m}</td><td>{:.2}</td><td>{:.2}</td><td>{:.3}</td><td>{}</td><td>{:.1}</td><td><img src=\"{m}.png\"></td><td><img src=\"{m}-error.png\"></td></tr>",
            r.max_err, r.p99_err, r.mean_err, r.pixels_over_1lsb, r.ns_per_px, m = r.method
        );
    }
    html += "</table></body></html>\n";
    let p = dir.join("report.html");
    std::fs::write(&p, html).map_err(|e| format!("{}: {e}", p.display()))?;
    Ok(results)
}
