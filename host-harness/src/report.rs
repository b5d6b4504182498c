//! The report: every scene with every method, their pictures and errors,
//! `metrics.json`, a self-contained `report.html` with tables and charts,
//! and a summary table for the terminal.

use crate::charts::{self, SegmentPoint, SpeedPoint};
use crate::images;
use crate::metrics::{accuracy, pixel_errors, Accuracy, FrameReference};
use crate::modes;
use crate::ops;
use crate::peer_euc::EucFrame;
use crate::reference;
use crate::render::Probe;
use crate::render::{prepare, render_frame, render_strips, HostStorage, ProbeMap};
use crate::scenes::Scene;
use crate::stability::{self, Curve};
use crate::stress::Outcome;
use embedded_graphics::pixelcolor::{Rgb565, Rgb888, RgbColor};
use quadshade::adaptive::AdaptiveCounts;
use quadshade::display::palette;
use quadshade::intensity::Intensity;
use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// One method on one scene.
#[derive(Debug, Clone, Serialize)]
pub struct MethodResult {
    /// Command-line name.
    pub method: String,
    /// Errors.
    #[serde(flatten)]
    pub accuracy: Accuracy,
    /// Median ns per covered pixel of whole-frame renders, setup included.
    pub ns_per_px: f64,
    /// Triangle setups whose surface fell back.
    pub fallbacks: u32,
    /// Spans that took the guarded path.
    pub guarded_spans: u32,
    /// Adaptive mode: surfaces that chose Gouraud, quadric, Phong, and the
    /// splits at edge midpoints.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive_choices: Option<AdaptiveChoices>,
    /// The peer: pixels its coverage differs from the core's (its errors
    /// are measured where both cover).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coverage_differs: Option<usize>,
}

/// What adaptive shading chose on a frame, every strip counted.
#[derive(Debug, Clone, Serialize)]
pub struct AdaptiveChoices {
    /// Surfaces drawn by Gouraud.
    pub gouraud: u32,
    /// Surfaces drawn by the quadric.
    pub quadric: u32,
    /// Surfaces drawn by per-pixel Phong.
    pub phong: u32,
    /// Splits of whole triangles, then of their children.
    pub splits: Vec<u32>,
    /// Pieces decided by the proven bound.
    pub bounded: u32,
    /// Pieces decided by sampling.
    pub sampled: u32,
    /// Pieces too small to sample, given Phong.
    pub small: u32,
    /// Pieces too small for a decision to pay, given Phong undecided.
    pub undecided: u32,
    /// True lightings the decisions made.
    pub lightings: u32,
    /// Those lightings per drawn triangle.
    pub lightings_per_triangle: f64,
}

impl AdaptiveChoices {
    /// The counts of a render that drew `triangles` whole triangles.
    #[must_use]
    pub fn of(c: AdaptiveCounts, triangles: u32) -> AdaptiveChoices {
        AdaptiveChoices {
            gouraud: c.gouraud,
            quadric: c.quadric,
            phong: c.phong,
            splits: c.splits.to_vec(),
            bounded: c.bounded,
            sampled: c.sampled,
            small: c.small,
            undecided: c.undecided,
            lightings: c.lightings,
            lightings_per_triangle: f64::from(c.lightings) / f64::from(triangles.max(1)),
        }
    }
}

/// One scene.
#[derive(Debug, Clone, Serialize)]
pub struct SceneResult {
    /// Scene name.
    pub name: String,
    /// Target width.
    pub width: u32,
    /// Target height.
    pub height: u32,
    /// Mesh triangles.
    pub triangles: usize,
    /// Covered pixels.
    pub pixels: usize,
    /// Pixels where the core's coverage differs from the f64 coverage.
    pub coverage_mismatch: usize,
    /// Per method.
    pub methods: Vec<MethodResult>,
}

/// Options of a report run.
#[derive(Debug, Clone)]
pub struct Options {
    /// Target size.
    pub size: (u32, u32),
    /// Segment exponents for `segments-K` and `bisection-K`.
    pub ks: Vec<u8>,
    /// Whole-frame renders timed per method (median taken).
    pub reps: usize,
}

/// Pictures of one scene, PNG bytes by name.
pub type Pictures = Vec<(String, Vec<u8>)>;

fn to_rgb888_rows(px: &[Rgb888]) -> Vec<[u8; 3]> {
    px.iter().map(|c| [c.r(), c.g(), c.b()]).collect()
}

/// Median ns per covered pixel of `reps` whole frames: prepare (project,
/// light every node) plus every strip of 16 rows into Rgb565.
fn time_frames(
    scene: &Scene,
    mode: ShadingMode,
    opts: &Options,
    covered: usize,
) -> Result<f64, String> {
    let camera = scene
        .camera(opts.size.0, opts.size.1)
        .map_err(|e| format!("camera: {e}"))?;
    let mut storage = HostStorage::for_scene(scene);
    let mut samples = Vec::with_capacity(opts.reps);
    for _ in 0..opts.reps.max(1) {
        let t0 = Instant::now();
        let mut frame = prepare(scene, &camera, &mut storage).map_err(|e| format!("{e:?}"))?;
        let map = palette(frame.lighting().material().colour, Rgb565::BLACK);
        let mut sum = 0u32;
        render_strips(&mut frame, mode, &map, 16, |s| {
            sum = sum.wrapping_add(u32::from(s[s.len() / 2].g()))
        });
        std::hint::black_box(sum);
        samples.push(t0.elapsed().as_nanos() as f64);
    }
    samples.sort_by(f64::total_cmp);
    Ok(samples[samples.len() / 2] / covered.max(1) as f64)
}

/// Runs every mode on one scene. `tick` is called once per mode.
///
/// # Errors
/// What the core refuses about the scene.
pub fn run_scene(
    scene: &Scene,
    opts: &Options,
    mut tick: impl FnMut(&str),
) -> Result<(SceneResult, Pictures), String> {
    let (w, h) = opts.size;
    let camera = scene.camera(w, h).map_err(|e| format!("camera: {e}"))?;
    let mut storage = HostStorage::for_scene(scene);
    let mut frame =
        prepare(scene, &camera, &mut storage).map_err(|e| format!("{}: {e:?}", scene.mesh.name))?;
    let reference = FrameReference::new(scene, &camera, &frame);
    let mut pictures = Pictures::new();

    // The f64 Phong picture, the truth.
    let (probe, _) = render_frame(&mut frame, ShadingMode::Flat, &ProbeMap, 16);
    let truth: Vec<[u8; 3]> = probe
        .iter()
        .enumerate()
        .map(|(idx, p)| {
            let Some((_, t)) = p else { return [0, 0, 0] };
            let c = [
                (idx % w as usize) as f64 + 0.5,
                (idx / w as usize) as f64 + 0.5,
            ];
            let Some(tri) = crate::metrics::piece_at(&reference.tris[*t as usize], c) else {
                return [0, 0, 0];
            };
            let i = reference::phong_value(tri, &reference.lighting, c)
                .unwrap_or(0.0)
                .clamp(0.0, 1.0);
            scene
                .colour
                .map(|ch| (f64::from(ch) * (255.0 * i).round() / 255.0).round() as u8)
        })
        .collect();
    pictures.push((
        "reference-phong-f64".into(),
        images::png_bytes(&images::rgb(w, h, &truth))?,
    ));

    let covered_ref = reference.coverage();
    let coverage_mismatch = covered_ref
        .iter()
        .zip(&probe)
        .filter(|(r, p)| **r != p.is_some())
        .count();
    let covered = probe.iter().filter(|p| p.is_some()).count();

    let mut results = Vec::new();
    for mode in modes::report_modes(&opts.ks) {
        let name = modes::name(mode);
        tick(&name);
        let (probe, stats) = render_frame(&mut frame, mode, &ProbeMap, 16);
        let acc = accuracy(&reference, &probe, matches!(mode, ShadingMode::Quadric(_)));
        let errors = pixel_errors(&reference, &probe);
        let map = palette(scene.colour, Rgb888::BLACK);
        let (rgb, _) = render_frame(&mut frame, mode, &map, 16);
        pictures.push((
            name.clone(),
            images::png_bytes(&images::rgb(w, h, &to_rgb888_rows(&rgb)))?,
        ));
        pictures.push((
            format!("{name}-error"),
            images::png_bytes(&images::heat_map(w, h, &errors))?,
        ));
        results.push(MethodResult {
            method: name,
            accuracy: acc,
            ns_per_px: time_frames(scene, mode, opts, covered)?,
            fallbacks: stats.fallbacks,
            guarded_spans: stats.guarded_spans,
            adaptive_choices: matches!(mode, ShadingMode::Adaptive { .. }).then(|| {
                let drawn = frame.mesh().triangles().len() as u32 - stats.rejected;
                AdaptiveChoices::of(stats.adaptive, drawn)
            }),
            coverage_differs: None,
        });
    }
    tick("peer-euc");
    results.push(peer_result(scene, opts, &reference, &probe, covered)?);
    Ok((
        SceneResult {
            name: scene.mesh.name.clone(),
            width: w,
            height: h,
            triangles: scene.mesh.triangles.len(),
            pixels: covered,
            coverage_mismatch,
            methods: results,
        },
        pictures,
    ))
}

/// The `euc` peer on the same scene: its 8-bit output against the same
/// f64 Phong, on the pixels both it and the core cover (the truth there is
/// the core's triangle), and its median frame time.
fn peer_result(
    scene: &Scene,
    opts: &Options,
    reference: &FrameReference,
    core: &[Probe],
    covered: usize,
) -> Result<MethodResult, String> {
    let (w, h) = opts.size;
    let mut peer = EucFrame::new(scene, w, h);
    let img = peer.render().to_vec();
    let cov = peer.covered();
    let probe: Vec<Probe> = core
        .iter()
        .zip(img.iter().zip(&cov))
        .map(|(c, (&v, &drawn))| match (c, drawn) {
            (Some((_, t)), true) => Some((Intensity::from_lsb(i16::from(v)), *t)),
            _ => None,
        })
        .collect();
    let differs = core
        .iter()
        .zip(&cov)
        .filter(|(c, d)| c.is_some() != **d)
        .count();
    let mut samples = Vec::new();
    for _ in 0..opts.reps.max(1) {
        let t0 = Instant::now();
        std::hint::black_box(peer.render());
        samples.push(t0.elapsed().as_nanos() as f64);
    }
    samples.sort_by(f64::total_cmp);
    Ok(MethodResult {
        method: "peer-euc".into(),
        accuracy: accuracy(reference, &probe, false),
        ns_per_px: samples[samples.len() / 2] / covered.max(1) as f64,
        fallbacks: 0,
        guarded_spans: 0,
        adaptive_choices: None,
        coverage_differs: Some(differs),
    })
}

/// The terminal summary of one scene.
#[must_use]
pub fn summary(r: &SceneResult) -> String {
    let mut s = format!(
        "{} ({}x{}, {} triangles, {} px, coverage mismatch {})\n  {:<14} {:>8} {:>8} {:>8} {:>8} {:>10} {:>8}\n",
        r.name, r.width, r.height, r.triangles, r.pixels, r.coverage_mismatch, "method", "max", "p99", "mean", ">1LSB", "arith max", "ns/px"
    );
    for m in &r.methods {
        let a = &m.accuracy;
        let arith = a
            .max_arith_err
            .map_or("-".to_string(), |e| format!("{e:.4}"));
        let _ = writeln!(
            s,
            "  {:<14} {:>8.3} {:>8.3} {:>8.4} {:>8} {:>10} {:>8.2}",
            m.method, a.max_err, a.p99_err, a.mean_err, a.pixels_over_1lsb, arith, m.ns_per_px
        );
    }
    s
}

fn speed_points(r: &SceneResult) -> Vec<SpeedPoint> {
    r.methods
        .iter()
        .map(|m| SpeedPoint {
            method: m.method.clone(),
            ns_per_px: m.ns_per_px,
            max_err: m.accuracy.max_err,
            mean_err: m.accuracy.mean_err,
        })
        .collect()
}

fn segment_points(r: &SceneResult, ks: &[u8]) -> Vec<SegmentPoint> {
    let find = |name: String| r.methods.iter().find(|m| m.method == name);
    ks.iter()
        .filter_map(|&k| {
            let s = find(SpanMethod::Segments { k }.to_string())?;
            let b = find(SpanMethod::Bisection { k }.to_string())?;
            Some(SegmentPoint {
                k,
                segments: (s.accuracy.max_err, s.ns_per_px),
                bisection: (b.accuracy.max_err, b.ns_per_px),
            })
        })
        .collect()
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A scene of several objects in the report: its accuracy per method and
/// a turning animation.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FileSection {
    /// The scene's name.
    pub name: String,
    /// Its directory, relative to the report's.
    pub dir: String,
    /// Target size.
    pub size: (u32, u32),
    /// Accuracy and speed per method.
    pub methods: Vec<crate::scene_report::MethodAccuracy>,
    /// An animation (path relative to the report, caption).
    pub animation: Option<(String, String)>,
}

/// Writes `metrics.json`, the pictures and `report.html` into `dir`.
///
/// # Errors
/// I/O errors, naming the path.
pub fn write(
    dir: &Path,
    scenes: &[(SceneResult, Pictures)],
    files: &[FileSection],
    curves: &[Curve],
    stress: &[Outcome],
    ks: &[u8],
) -> Result<(), String> {
    let io = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let metrics: Vec<&SceneResult> = scenes.iter().map(|(r, _)| r).collect();
    let json = serde_json::json!({
        "scenes": metrics, "scene_files": files, "stability": curves, "stress": stress
    });
    let path = dir.join("metrics.json");
    std::fs::write(
        &path,
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?,
    )
    .map_err(|e| io(&path, e))?;

    let mut html = String::from(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>quadshade report</title><style>\
         body{font-family:sans-serif;margin:2em;max-width:1200px} table{border-collapse:collapse;font-size:13px}\
         td,th{border:1px solid #ccc;padding:2px 6px;text-align:right} th{background:#eee} td:first-child{text-align:left}\
         .pics{display:flex;flex-wrap:wrap;gap:8px} figure{margin:0;font-size:12px} img{image-rendering:pixelated}\
         </style></head><body><h1>quadshade: accuracy and cost of every shading method</h1>\
         <p>Errors are |8-bit output &minus; 255 &middot; f64 per-pixel Phong| in output LSB; the arithmetic error is \
         |fixed-point intensity before rounding &minus; f64 quadric through the f64 nodes|. ns/px is the median of whole-frame \
         renders on this host (projection, lighting of every node, every strip into Rgb565), per covered pixel. \
         Heat maps: black 0, blue 0.5, green 1, yellow 2, red &ge; 4 LSB.</p>",
    );
    for (r, pics) in scenes {
        let _ = write!(
            html,
            "<h2>{}</h2><p>{}x{}, {} triangles, {} covered pixels, coverage mismatch against f64: {}</p>\
             <table><tr><th>method</th><th>max</th><th>p99</th><th>mean</th><th>&gt;1 LSB</th><th>PSNR dB</th>\
             <th>arith max</th><th>ns/px</th><th>fallbacks</th><th>guarded spans</th></tr>",
            escape(&r.name), r.width, r.height, r.triangles, r.pixels, r.coverage_mismatch
        );
        for m in &r.methods {
            let a = &m.accuracy;
            let _ = write!(
                html,
                "<tr><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.4}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.2}</td><td>{}</td><td>{}</td></tr>",
                m.method, a.max_err, a.p99_err, a.mean_err, a.pixels_over_1lsb,
                a.psnr_db.map_or("&infin;".into(), |p| format!("{p:.2}")),
                a.max_arith_err.map_or("-".into(), |e| format!("{e:.5}")),
                m.ns_per_px, m.fallbacks, m.guarded_spans
            );
        }
        html += "</table>";
        html += &charts::speed_accuracy(&r.name, &speed_points(r));
        let seg = segment_points(r, ks);
        if !seg.is_empty() {
            html += &charts::segments(&r.name, &seg);
        }
        html += "<div class=\"pics\">";
        let scene_dir = dir.join(&r.name);
        std::fs::create_dir_all(&scene_dir).map_err(|e| io(&scene_dir, e))?;
        for (name, png) in pics {
            let p = scene_dir.join(format!("{name}.png"));
            std::fs::write(&p, png).map_err(|e| io(&p, e))?;
            let _ = write!(
                html,
                "<figure><img src=\"data:image/png;base64,{}\" width=\"{}\"><figcaption>{}</figcaption></figure>",
                images::base64(png),
                r.width.min(320),
                escape(name)
            );
        }
        html += "</div>";
    }
    for f in files {
        let _ = write!(
            html,
            "<h2>{name}: several objects</h2><p>{w}x{h}; errors per channel against f64 Phong with white \
             highlights, the largest channel of each pixel (<a href=\"{dir}/report.html\">pictures and error maps</a>).</p>\
             <table><tr><th>method</th><th>max</th><th>p99</th><th>mean</th><th>&gt;1 LSB</th><th>ns/px</th></tr>",
            name = escape(&f.name),
            w = f.size.0,
            h = f.size.1,
            dir = escape(&f.dir)
        );
        for m in &f.methods {
            let _ = write!(
                html,
                "<tr><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.4}</td><td>{}</td><td>{:.1}</td></tr>",
                m.method, m.max_err, m.p99_err, m.mean_err, m.pixels_over_1lsb, m.ns_per_px
            );
        }
        html += "</table>";
        if let Some((gif, caption)) = &f.animation {
            let _ = write!(
                html,
                "<figure><img src=\"{}\"><figcaption>{}</figcaption></figure>",
                escape(gif),
                escape(caption)
            );
        }
    }
    html += "<h2>Stability along long spans</h2><p>Arithmetic error of each recurrence against span length, for parabolas \
             along a row of a 4096 px triangle, seeds computed exactly from the quantised coefficients (thick) and rounded \
             independently from f64 (thin). The black line is 0.5 LSB.</p>";
    html += &charts::stability(curves);
    html += "<table><tr><th>method</th><th>seeds</th><th>error at 16</th><th>at 256</th><th>at 4096</th><th>crosses 0.5 LSB at</th></tr>";
    for c in curves {
        let at = |n: usize| {
            c.error_at
                .iter()
                .find(|(m, _)| *m == n)
                .map_or(0.0, |x| x.1)
        };
        let _ = write!(
            html,
            "<tr><td>{}</td><td>{}</td><td>{:.2e}</td><td>{:.2e}</td><td>{:.2e}</td><td>{}</td></tr>",
            c.method, c.seeds, at(16), at(256), at(4096),
            c.crosses_half_lsb.map_or("never (to 4096)".into(), |n| format!("{n} px"))
        );
    }
    html += "</table><h2>Where methods fail</h2><p>Screen-space stress cases (64x64, the render --tris path): the \
             largest |8-bit output &minus; 255 &middot; f64 Phong| in LSB.</p><table><tr><th>case</th>";
    let mut methods: Vec<&str> = Vec::new();
    for o in stress {
        if !methods.contains(&o.method.as_str()) {
            methods.push(&o.method);
        }
    }
    for m in &methods {
        let _ = write!(html, "<th>{m}</th>");
    }
    html += "<th>coverage mismatch</th></tr>";
    let mut cases: Vec<&str> = stress.iter().map(|o| o.case.as_str()).collect();
    cases.dedup();
    for c in cases {
        let _ = write!(html, "<tr><td>{}</td>", escape(c));
        for m in &methods {
            let e = stress
                .iter()
                .find(|o| o.case == c && o.method == *m)
                .map_or(f64::NAN, |o| o.max_err);
            let _ = write!(html, "<td>{e:.2}</td>");
        }
        let mismatch: usize = stress
            .iter()
            .filter(|o| o.case == c)
            .map(|o| o.coverage_mismatch)
            .sum();
        let _ = write!(html, "<td>{mismatch}</td></tr>");
    }
    html += "</table><h2>Operation counts (n = 16)</h2><pre>";
    html += &escape(&ops::render_text(&ops::table(16), 16));
    html += "</pre></body></html>\n";
    let path = dir.join("report.html");
    std::fs::write(&path, html).map_err(|e| io(&path, e))?;
    Ok(())
}

/// The stability curves.
#[must_use]
pub fn stability_curves() -> Vec<Curve> {
    stability::curves()
}
