//! The `quadshade-harness` command line.

use clap::{Parser, Subcommand};
use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use indicatif::{ProgressBar, ProgressStyle};
use quadshade::display::palette;
use quadshade::intensity::Intensity;
use quadshade_harness::mesh::HostMesh;
use quadshade_harness::report::{self, Options};
use quadshade_harness::scenes::{self, Scene};
use quadshade_harness::{
    animate, firmware_check, images, modes, ops, picture, render, scene_file, scene_report,
    tri_render, trifile,
};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "quadshade-harness",
    version,
    about = "Accuracy, cost and pictures of quadshade's shading methods"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Operation counts of every span filler beside the paper's Table 1.
    Ops {
        /// Span length in pixels.
        #[arg(long, default_value_t = 16)]
        n: usize,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// How tight adaptive shading's proven bound is on a scene's visible
    /// triangles: bound against sampled error by decile of N.H.
    BoundTightness {
        /// A built-in scene.
        #[arg(long, default_value = "bunny")]
        scene: String,
        /// Target size, WxH.
        #[arg(long, default_value = "240x240")]
        size: String,
        /// The budget, LSB.
        #[arg(long, default_value_t = 1.0)]
        budget: f32,
    },
    /// Render one image.
    Render {
        /// A built-in scene (icosphere-N, torus, bunny).
        #[arg(long, conflicts_with_all = ["mesh", "tris", "scene_file"])]
        scene: Option<String>,
        /// A JSON scene file (several objects): RGBA output, alpha 0 where
        /// nothing covers a pixel.
        #[arg(long, conflicts_with_all = ["mesh", "tris"])]
        scene_file: Option<String>,
        /// An OBJ file.
        #[arg(long, conflicts_with = "tris")]
        mesh: Option<String>,
        /// A tri file (screen-space test vectors): gray + alpha output.
        #[arg(long)]
        tris: Option<String>,
        /// Shading mode.
        #[arg(long, default_value = "forward-diff")]
        mode: String,
        /// Target size, WxH (tri files default to 64x64).
        #[arg(long)]
        size: Option<String>,
        /// Output PNG.
        #[arg(long)]
        out: PathBuf,
        /// Rows per strip (scenes and meshes).
        #[arg(long, default_value_t = 16)]
        rows: u32,
    },
    /// Compare a firmware run's hashes with the host's, and print its
    /// instruction counts.
    FirmwareCheck {
        /// The firmware's semihosting output.
        #[arg(long)]
        log: String,
        /// Name of the machine, for the table.
        #[arg(long, default_value = "mcu")]
        machine: String,
        /// Another board's log of the same code: the frames both ran must
        /// count the same instructions.
        #[arg(long)]
        same_as: Option<String>,
        /// The RAM, bytes, of the board the frames are for: each frame's
        /// stack must leave at least 1024 bytes of it beside the statics
        /// (the micro:bit's 16384, checked on a log of its code measured
        /// with more RAM).
        #[arg(long)]
        stack_room: Option<u64>,
    },
    /// The comparison picture: modes side by side over their error heat
    /// maps (the README's picture is `assets/comparison.png`).
    Picture {
        /// A built-in scene.
        #[arg(long, default_value = "icosphere-1")]
        scene: String,
        /// Modes, one column each.
        #[arg(long, default_values_t = ["gouraud".to_string(), "forward-diff".to_string(), "adaptive".to_string(), "phong".to_string()])]
        modes: Vec<String>,
        /// Panel size, WxH.
        #[arg(long, default_value = "200x200")]
        size: String,
        /// Output PNG.
        #[arg(long)]
        out: PathBuf,
    },
    /// A turning camera as a looping GIF: one panel per mode, side by
    /// side.
    Animate {
        /// A built-in scene (icosphere-N, torus, bunny).
        #[arg(
            long,
            conflicts_with = "scene_file",
            required_unless_present = "scene_file"
        )]
        scene: Option<String>,
        /// A JSON scene file, or builtin:two-objects.
        #[arg(long)]
        scene_file: Option<String>,
        /// Shading mode; give it again for panels side by side.
        #[arg(long, default_values_t = ["adaptive".to_string()])]
        mode: Vec<String>,
        /// Frames in one full turn.
        #[arg(long, default_value_t = 36)]
        frames: u32,
        /// Panel size, WxH.
        #[arg(long, default_value = "160x120")]
        size: String,
        /// Milliseconds per frame.
        #[arg(long, default_value_t = 80)]
        delay_ms: u32,
        /// Output GIF.
        #[arg(long)]
        out: PathBuf,
    },
    /// Every scene with every method: pictures, metrics.json, report.html.
    Report {
        /// OBJ files to report on instead of the built-in scenes.
        #[arg(long)]
        mesh: Vec<String>,
        /// A JSON scene file (several objects) to report on: errors per
        /// channel, pictures and error maps per method.
        #[arg(long, conflicts_with_all = ["mesh", "scene"])]
        scene_file: Option<String>,
        /// Built-in scenes to report on (default: all, unless --mesh).
        #[arg(long)]
        scene: Vec<String>,
        /// Target size, WxH.
        #[arg(long, default_value = "320x240")]
        size: String,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Whole-frame renders timed per method.
        #[arg(long, default_value_t = 7)]
        reps: usize,
    },
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("--size '{s}': expected WxH with each side 1..=4096");
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let (w, h): (u32, u32) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if !(1..=4096).contains(&w) || !(1..=4096).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

fn load_scene(name: Option<&str>, mesh: Option<&str>) -> Result<Scene, String> {
    match (name, mesh) {
        (Some(n), None) => scenes::built_in(n),
        (None, Some(p)) => Ok(Scene::standard(HostMesh::load(p)?)),
        _ => Err("give one of --scene, --mesh or --tris".into()),
    }
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Ops { n, json } => {
            if n == 0 || n > 4096 {
                return Err(format!("--n {n}: span length must be 1..=4096"));
            }
            let rows = ops::table(n);
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?
                );
            } else {
                print!("{}", ops::render_text(&rows, n));
            }
        }
        Command::BoundTightness {
            scene,
            size,
            budget,
        } => {
            if !(budget.is_finite() && budget > 0.0 && budget <= 255.0) {
                return Err(format!("--budget {budget}: expected 0 to 255 LSB"));
            }
            let scene = scenes::built_in(&scene)?;
            let budget = Intensity::from_bits((budget * 65536.0) as i32);
            let d =
                quadshade_harness::bound_tightness::deciles(&scene, parse_size(&size)?, budget)?;
            print!("{}", quadshade_harness::bound_tightness::table(&d));
            let r =
                quadshade_harness::bound_tightness::by_size(&scene, parse_size(&size)?, budget)?;
            print!("\n{}", quadshade_harness::bound_tightness::size_table(&r));
        }
        Command::Render {
            scene,
            scene_file,
            mesh,
            tris,
            mode,
            size,
            out,
            rows,
        } => {
            let mode = modes::parse(&mode)?;
            let write_err = |e: image::ImageError| format!("{}: {e}", out.display());
            if let Some(path) = scene_file {
                let (w, h) = parse_size(size.as_deref().unwrap_or("320x240"))?;
                let file = scene_file::load(&path)?;
                let camera = file.camera(w, h).map_err(|e| format!("{path}: {e}"))?;
                scene_file::render_rgba(&file, &camera, mode, rows.max(1))?
                    .save(&out)
                    .map_err(write_err)?;
            } else if let Some(path) = tris {
                let (w, h) = parse_size(size.as_deref().unwrap_or("64x64"))?;
                let file = trifile::load(&path)?;
                let (pixels, _) = tri_render::render(&file, mode, w, h)?;
                tri_render::to_image(&pixels, w, h)
                    .save(&out)
                    .map_err(write_err)?;
            } else {
                let (w, h) = parse_size(size.as_deref().unwrap_or("320x240"))?;
                let scene = load_scene(scene.as_deref(), mesh.as_deref())?;
                let camera = scene.camera(w, h).map_err(|e| format!("camera: {e}"))?;
                let mut storage = render::HostStorage::for_scene(&scene);
                let mut frame =
                    render::prepare(&scene, &camera, &mut storage).map_err(|e| format!("{e:?}"))?;
                let map = palette(scene.colour, Rgb888::BLACK);
                let (px, _) = render::render_frame(&mut frame, mode, &map, rows.max(1));
                let rgb: Vec<[u8; 3]> = px.iter().map(|c| [c.r(), c.g(), c.b()]).collect();
                images::rgb(w, h, &rgb).save(&out).map_err(write_err)?;
            }
            println!("wrote {}", out.display());
        }
        Command::Picture {
            scene,
            modes: names,
            size,
            out,
        } => {
            let size = parse_size(&size)?;
            let modes = names
                .iter()
                .map(|m| modes::parse(m))
                .collect::<Result<Vec<_>, _>>()?;
            let scene = scenes::built_in(&scene)?;
            picture::comparison(&scene, size, &modes)?
                .save(&out)
                .map_err(|e| format!("{}: {e}", out.display()))?;
            println!("wrote {}", out.display());
        }
        Command::Animate {
            scene,
            scene_file: file,
            mode: names,
            frames,
            size,
            delay_ms,
            out,
        } => {
            let size = parse_size(&size)?;
            if !(1..=720).contains(&frames) {
                return Err(format!("--frames {frames}: 1..=720"));
            }
            let modes = names
                .iter()
                .map(|m| modes::parse(m))
                .collect::<Result<Vec<_>, _>>()?;
            let source = match (scene, file) {
                (Some(name), None) => animate::Source::Scene(scenes::built_in(&name)?),
                (None, Some(path)) => animate::Source::File(scene_file::load(&path)?),
                _ => return Err("give one of --scene or --scene-file".into()),
            };
            let pictures = animate::frames(&source, &modes, size, frames)?;
            animate::write_gif(&out, pictures, delay_ms)?;
            println!("wrote {}", out.display());
        }
        Command::FirmwareCheck {
            log,
            machine,
            same_as,
            stack_room,
        } => {
            let text = std::fs::read_to_string(&log).map_err(|e| format!("{log}: {e}"))?;
            let parsed = firmware_check::parse(&text, &log)?;
            if let Some(ram) = stack_room {
                let (table, short) = firmware_check::stack_room(&parsed, ram, &machine)?;
                print!("{table}");
                if short > 0 {
                    return Err(format!(
                        "{log}: {short} frames would leave less than {} bytes of stack in {ram} bytes of RAM",
                        firmware_check::STACK_MARGIN
                    ));
                }
                println!(
                    "{machine}: every frame leaves at least {} bytes in {ram}\n",
                    firmware_check::STACK_MARGIN
                );
            }
            let (table, mismatches) = firmware_check::check(&parsed, &machine)?;
            print!("{table}");
            if mismatches > 0 {
                return Err(format!(
                    "{log}: {mismatches} of {} frames hash differently on the host",
                    parsed.frames.len()
                ));
            }
            println!(
                "{machine}: all {} frames hash equal to the host",
                parsed.frames.len()
            );
            if let Some(other) = same_as {
                let text = std::fs::read_to_string(&other).map_err(|e| format!("{other}: {e}"))?;
                let theirs = firmware_check::parse(&text, &other)?;
                let stem = |p: &str| {
                    std::path::Path::new(p)
                        .file_stem()
                        .map_or(p.to_string(), |s| s.to_string_lossy().into_owned())
                };
                let (table, differ) =
                    firmware_check::same_counts(&parsed, &theirs, (&stem(&log), &stem(&other)));
                print!("\n{table}");
                if differ > 0 {
                    return Err(format!(
                        "{log} and {other}: {differ} shared frames count different instructions"
                    ));
                }
            }
        }
        Command::Report {
            mesh,
            scene_file: Some(path),
            size,
            out,
            ..
        } if mesh.is_empty() => {
            let size = parse_size(&size)?;
            let modes = ["flat", "gouraud", "forward-diff", "adaptive", "phong"]
                .map(modes::parse)
                .into_iter()
                .collect::<Result<Vec<_>, _>>()?;
            let results = scene_report::run(&path, size, &modes, &out)?;
            println!(
                "{:<14} {:>8} {:>8} {:>8} {:>8}",
                "method", "max", "p99", "mean", "ns/px"
            );
            for r in &results {
                println!(
                    "{:<14} {:>8.2} {:>8.2} {:>8.3} {:>8.1}",
                    r.method, r.max_err, r.p99_err, r.mean_err, r.ns_per_px
                );
            }
            println!(
                "wrote {}/report.html and {}/metrics.json",
                out.display(),
                out.display()
            );
        }
        Command::Report {
            mesh,
            scene,
            size,
            out,
            reps,
            ..
        } => {
            let size = parse_size(&size)?;
            let mut list: Vec<Scene> = Vec::new();
            for p in &mesh {
                list.push(Scene::standard(HostMesh::load(p)?));
            }
            let everything = scene.is_empty() && mesh.is_empty();
            let names: Vec<String> = if everything {
                scenes::BUILT_IN.iter().map(|s| s.to_string()).collect()
            } else {
                scene
            };
            for n in &names {
                list.push(scenes::built_in(n)?);
            }
            let opts = Options {
                size,
                ks: vec![0, 1, 2, 3, 4, 5, 6, 8],
                reps,
            };
            let modes = modes::report_modes(&opts.ks).len();
            let bar = ProgressBar::new((list.len() * modes) as u64);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}")
                    .map_err(|e| e.to_string())?,
            );
            let mut results = Vec::new();
            for s in &list {
                let r = report::run_scene(s, &opts, |m| {
                    bar.set_message(format!("{} {m}", s.mesh.name));
                    bar.inc(1);
                })?;
                results.push(r);
            }
            bar.finish_and_clear();
            let curves = report::stability_curves();
            let stress = quadshade_harness::stress::all()?;
            // The built-in scene of several objects, and its animation:
            // adaptive beside Gouraud.
            let mut files = Vec::new();
            if everything {
                for name in scene_file::BUILT_IN {
                    let path = format!("builtin:{name}");
                    let modes = ["flat", "gouraud", "forward-diff", "adaptive", "phong"]
                        .map(modes::parse)
                        .into_iter()
                        .collect::<Result<Vec<_>, _>>()?;
                    let methods = scene_report::run(&path, size, &modes, &out.join(name))?;
                    let source = animate::Source::File(scene_file::load(&path)?);
                    let turn = [modes[1], modes[3]];
                    let gif = format!("{name}/spin.gif");
                    animate::write_gif(
                        &out.join(&gif),
                        animate::frames(&source, &turn, (160, 120), 24)?,
                        100,
                    )?;
                    files.push(report::FileSection {
                        name: name.to_string(),
                        dir: name.to_string(),
                        size,
                        methods,
                        animation: Some((
                            gif,
                            "gouraud (left) and adaptive (right), 160x120".into(),
                        )),
                    });
                }
            }
            report::write(&out, &results, &files, &curves, &stress, &opts.ks)?;
            for (r, _) in &results {
                println!("{}", report::summary(r));
            }
            println!(
                "wrote {}/report.html and {}/metrics.json",
                out.display(),
                out.display()
            );
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
