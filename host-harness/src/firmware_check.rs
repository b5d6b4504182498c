//! The host half of the firmware run: parses what the firmware printed
//! over semihosting, renders every frame it names on the host with the same
//! scene, size, strip height and mode into the same hashing target, and
//! compares the hashes. It also turns clock ticks (SysTick, or `minstret`
//! on RISC-V) into instructions with the firmware's own calibration loop.

use crate::modes;
use crate::render::{prepare, HostStorage};
use crate::scenes;
use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
use quadshade::display::hash::HashTarget;
use std::collections::HashMap;
use std::fmt::Write as _;

/// One `frame` line.
#[derive(Debug, Clone)]
pub struct FrameLine {
    /// Scene name.
    pub scene: String,
    /// Mode name.
    pub mode: String,
    /// Layers: 1, or 2 for white highlights (the specular layer over the
    /// diffuse one).
    pub layers: u32,
    /// Target size.
    pub size: (u32, u32),
    /// Strip rows.
    pub rows: u32,
    /// Hash printed by the firmware.
    pub hash: u32,
    /// Ticks of `Frame::prepare`.
    pub prepare_ticks: u64,
    /// Ticks of `draw_frame`.
    pub draw_ticks: u64,
    /// Pixels shaded.
    pub pixels: u64,
    /// Triangle setups.
    pub setups: u64,
    /// Setups repeated because the active list was full.
    pub resetups: u64,
    /// Active list slots.
    pub active: u64,
    /// Ticks per phase, in [`quadshade::render::Phase::ALL`] order (projection is `prepare`).
    pub phases: [u64; 5],
    /// The deepest stack while the frame drew, bytes below the stack's
    /// top, when the firmware says.
    pub stack: Option<u64>,
    /// Ticks of the same draw into a null target (no pixel read), when
    /// the firmware says.
    pub null_draw_ticks: Option<u64>,
}

impl FrameLine {
    /// The whole frame's ticks: `prepare` and `draw_frame`.
    #[must_use]
    pub const fn frame_ticks(&self) -> u64 {
        self.prepare_ticks + self.draw_ticks
    }

    /// The whole frame's ticks with its output into a null target.
    #[must_use]
    pub fn null_frame_ticks(&self) -> Option<u64> {
        self.null_draw_ticks.map(|d| self.prepare_ticks + d)
    }

    /// The mode as the tables name it: `+white` for white highlights.
    #[must_use]
    pub fn label(&self) -> String {
        if self.layers == 2 {
            format!("{}+white", self.mode)
        } else {
            self.mode.clone()
        }
    }
}

/// One `part` line: one function timed alone, `reps` calls.
#[derive(Debug, Clone)]
pub struct PartLine {
    /// What was timed.
    pub name: String,
    /// Calls.
    pub reps: u64,
    /// Ticks spent.
    pub ticks: u64,
}

/// One `span` line: a span method alone, `reps` spans of `n` pixels.
#[derive(Debug, Clone)]
pub struct SpanLine {
    /// Method name.
    pub method: String,
    /// Pixels per span.
    pub n: u64,
    /// Spans filled.
    pub reps: u64,
    /// Ticks spent.
    pub ticks: u64,
}

/// A parsed log.
#[derive(Debug, Clone)]
pub struct Log {
    /// Instructions per clock tick, from the calibration line.
    pub instructions_per_tick: f64,
    /// The frames.
    pub frames: Vec<FrameLine>,
    /// The span measurements.
    pub spans: Vec<SpanLine>,
    /// The parts timed alone.
    pub parts: Vec<PartLine>,
    /// Bytes of stack the firmware never touched, when it says.
    pub stack_free: Option<u64>,
    /// Bytes of RAM its statics take, when it says.
    pub statics: Option<u64>,
    /// Bytes of storage per item on the target, when it says: vertex,
    /// edge, triangle, active slot, strip pixel, row pixel.
    pub memory: Option<[u64; 6]>,
}

fn fields(line: &str) -> HashMap<&str, &str> {
    line.split_whitespace()
        .filter_map(|f| f.split_once('='))
        .collect()
}

/// Parses a firmware log; `name` names it in errors.
///
/// # Errors
/// No calibration line, no frames, no `done` line, or a malformed field.
pub fn parse(text: &str, name: &str) -> Result<Log, String> {
    let mut ipt = None;
    let mut frames = Vec::new();
    let mut spans = Vec::new();
    let mut parts = Vec::new();
    let mut stack_free = None;
    let mut statics = None;
    let mut memory = None;
    let mut done = false;
    for (n, line) in text.lines().enumerate() {
        let at = |what: &str| format!("{name}:{}: {what}", n + 1);
        let f = fields(line);
        let get = |k: &str| f.get(k).copied().ok_or_else(|| at(&format!("missing {k}")));
        let num = |k: &str| -> Result<u64, String> {
            get(k)?.parse().map_err(|_| at(&format!("bad {k}")))
        };
        if line.starts_with("calibration ") {
            ipt = Some(num("instructions")? as f64 / num("ticks")?.max(1) as f64);
        } else if line.starts_with("frame ") {
            let (w, h) = get("size")?.split_once('x').ok_or_else(|| at("bad size"))?;
            frames.push(FrameLine {
                scene: get("scene")?.to_string(),
                mode: get("mode")?.to_string(),
                layers: match f.get("layers") {
                    None => 1,
                    Some(l) => l.parse().map_err(|_| at("bad layers"))?,
                },
                size: (
                    w.parse().map_err(|_| at("bad size"))?,
                    h.parse().map_err(|_| at("bad size"))?,
                ),
                rows: num("rows")? as u32,
                hash: u32::from_str_radix(get("hash")?, 16).map_err(|_| at("bad hash"))?,
                prepare_ticks: num("prepare_ticks")?,
                draw_ticks: num("draw_ticks")?,
                pixels: num("pixels")?,
                setups: num("setups")?,
                resetups: num("resetups")?,
                active: num("active")?,
                phases: [
                    num("projection_ticks")?,
                    num("lighting_ticks")?,
                    num("setup_ticks")?,
                    num("spans_ticks")?,
                    num("output_ticks")?,
                ],
                stack: f
                    .get("stack")
                    .map(|v| v.parse().map_err(|_| at("bad stack")))
                    .transpose()?,
                null_draw_ticks: f
                    .get("null_draw_ticks")
                    .map(|v| v.parse().map_err(|_| at("bad null_draw_ticks")))
                    .transpose()?,
            });
        } else if line.starts_with("part ") {
            parts.push(PartLine {
                name: get("name")?.to_string(),
                reps: num("reps")?,
                ticks: num("ticks")?,
            });
        } else if line.starts_with("memory ") {
            memory = Some([
                num("vertex")?,
                num("edge")?,
                num("triangle")?,
                num("active")?,
                num("strip_px")?,
                num("row_px")?,
            ]);
        } else if line.starts_with("stack ") {
            stack_free = Some(num("never-used")?);
            statics = f
                .get("statics")
                .map(|v| v.parse().map_err(|_| at("bad statics")))
                .transpose()?;
        } else if line.starts_with("span ") {
            spans.push(SpanLine {
                method: get("method")?.to_string(),
                n: num("n")?,
                reps: num("reps")?,
                ticks: num("ticks")?,
            });
        } else if line.trim() == "done" {
            done = true;
        } else if line.contains("panicked") {
            return Err(at(&format!("the firmware panicked: {line}")));
        }
    }
    let instructions_per_tick = ipt.ok_or_else(|| format!("{name}: no calibration line"))?;
    if frames.is_empty() || !done {
        return Err(format!(
            "{name}: {} frames and no 'done': the firmware did not finish",
            frames.len()
        ));
    }
    Ok(Log {
        instructions_per_tick,
        frames,
        spans,
        parts,
        stack_free,
        statics,
        memory,
    })
}

/// Bytes of stack a board must have left under every frame.
pub const STACK_MARGIN: u64 = 1024;

/// What every frame of `log` would leave of a board with `ram` bytes of
/// RAM: `ram - statics - deepest stack`, the frames' table, and the frames
/// that leave less than [`STACK_MARGIN`]. A log measured on a board of
/// more RAM (the micro:bit's code on the AN385) tells what the smaller
/// board would have left, however deep the stack went.
///
/// # Errors
/// A log without the statics' size or a frame's stack.
pub fn stack_room(log: &Log, ram: u64, machine: &str) -> Result<(String, usize), String> {
    let statics = log
        .statics
        .ok_or_else(|| format!("{machine}: the log gives no statics' size"))?;
    let mut out = format!(
        "{machine}: stack of each frame, and what {ram} bytes of RAM would leave \
         ({statics} of statics, at least {STACK_MARGIN} needed)\n{:<12} {:<18} {:>8} {:>8}\n",
        "scene", "mode", "stack", "left"
    );
    let mut short = 0;
    for f in &log.frames {
        let stack = f
            .stack
            .ok_or_else(|| format!("{machine}: frame {} {} gives no stack", f.scene, f.mode))?;
        let left = ram as i64 - statics as i64 - stack as i64;
        let bad = left < STACK_MARGIN as i64;
        short += usize::from(bad);
        let _ = writeln!(
            out,
            "{:<12} {:<18} {:>8} {:>8}{}",
            f.scene,
            f.label(),
            stack,
            left,
            if bad { "  too little" } else { "" }
        );
    }
    Ok((out, short))
}

/// The host's hash of one frame.
///
/// # Errors
/// Unknown scene or mode.
pub fn host_hash(f: &FrameLine) -> Result<u32, String> {
    let mode = modes::parse(&f.mode)?;
    if crate::scene_file::BUILT_IN.contains(&f.scene.as_str()) {
        // A scene of several objects, drawn by the firmware's Renderer.
        let file = crate::scene_file::built_in(&f.scene)?;
        let (w, h) = f.size;
        let camera = file.camera(w, h)?;
        return crate::scene_file::hash(&file, &camera, mode, f.rows);
    }
    let scene = scenes::built_in(&f.scene)?;
    let camera = scene
        .camera(f.size.0, f.size.1)
        .map_err(|e| format!("camera: {e}"))?;
    if f.layers == 2 {
        let layering = crate::render::Layering::OnePass;
        return Ok(crate::render::layered_hash(
            &scene, &camera, mode, f.rows, layering,
        ));
    }
    let mut storage = HostStorage::for_scene(&scene);
    let mut frame = prepare(&scene, &camera, &mut storage).map_err(|e| format!("{e:?}"))?;
    let mut target = HashTarget::new(f.size.0, f.size.1);
    crate::render::draw_onto(&mut target, &mut frame, mode, f.rows, Rgb565::BLACK)
        .map_err(|e| format!("{e:?}"))?;
    Ok(target.hash)
}

/// Checks every frame; returns the tables and the number of mismatches.
///
/// # Errors
/// As [`host_hash`].
pub fn check(log: &Log, machine: &str) -> Result<(String, usize), String> {
    let insns = |t: u64| t as f64 * log.instructions_per_tick;
    let mut out = format!(
        "{machine}: {:.2} instructions per clock tick (calibration loop)\n\
         whole frames (prepare + draw; null: the output into a null target), instructions per shaded pixel, and per phase\n\
         {:<12} {:<18} {:>8} {:>7} {:>9} {:>9} {:>8} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7}  hash\n",
        log.instructions_per_tick,
        "scene",
        "mode",
        "size",
        "rows",
        "frame",
        "null",
        "per px",
        "/gour.",
        "project",
        "light",
        "setup",
        "spans",
        "output",
        "setups"
    );
    let mut mismatches = 0;
    let find = |f: &FrameLine, mode: &str| {
        log.frames
            .iter()
            .find(|g| g.scene == f.scene && g.size == f.size && g.mode == mode && g.layers == 1)
            .map(|g| insns(g.frame_ticks()))
    };
    for f in &log.frames {
        let host = host_hash(f)?;
        let ok = host == f.hash;
        if !ok {
            mismatches += 1;
        }
        let frame = insns(f.frame_ticks());
        let px = f.pixels.max(1) as f64;
        let ratio = |m: &str| find(f, m).map_or("-".to_string(), |b| format!("{:.2}", frame / b));
        let per = |t: u64| format!("{:.1}", insns(t) / px);
        let _ = writeln!(
            out,
            "{:<12} {:<18} {:>8} {:>7} {:>8.2}M {:>9} {:>8.1} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7}  {}",
            f.scene,
            f.label(),
            format!("{}x{}", f.size.0, f.size.1),
            f.rows,
            frame / 1e6,
            f.null_frame_ticks()
                .map_or("-".to_string(), |t| format!("{:.2}M", insns(t) / 1e6)),
            frame / px,
            ratio("gouraud"),
            per(f.phases[0]),
            per(f.phases[1]),
            per(f.phases[2]),
            per(f.phases[3]),
            per(f.phases[4]),
            if f.resetups > 0 {
                format!("{}+{}", f.setups - f.resetups, f.resetups)
            } else {
                f.setups.to_string()
            },
            if ok {
                format!("{:08x} = host", f.hash)
            } else {
                format!("{:08x} != host {host:08x}", f.hash)
            }
        );
    }
    if !log.parts.is_empty() {
        let _ = writeln!(out, "\n{machine}: parts timed alone, instructions per call");
        for p in &log.parts {
            let _ = writeln!(
                out,
                "  {:<34} {:>9.0}",
                p.name,
                insns(p.ticks) / p.reps.max(1) as f64
            );
        }
    }
    if !log.spans.is_empty() {
        let per_px = |s: &SpanLine| insns(s.ticks) / (s.n * s.reps).max(1) as f64;
        let base = |m: &str| log.spans.iter().find(|s| s.method == m).map(per_px);
        let _ = writeln!(
            out,
            "\n{machine}: spans alone (fill + Rgb565 palette), instructions per pixel"
        );
        for s in &log.spans {
            let p = per_px(s);
            let ratio = |b: Option<f64>| b.map_or("-".to_string(), |b| format!("{:.2}", p / b));
            let _ = writeln!(
                out,
                "  {:<13} n={:<4} {:>7.2} /px  x gouraud {:>5}  x flat-fill {:>5}",
                s.method,
                s.n,
                p,
                ratio(base("gouraud")),
                ratio(base("flat-fill"))
            );
        }
    }
    if let Some([v, e, t, a, s, r]) = log.memory {
        let _ = writeln!(
            out,
            "\n{machine}: storage bytes: {v} per vertex, {e} per edge, {t} per triangle, \
             {a} per active slot, {s} per strip pixel, {r} per pixel of the row"
        );
        for f in &log.frames {
            if f.mode != "forward-diff" {
                continue;
            }
            let Ok(scene) = scenes::built_in(&f.scene) else {
                continue;
            };
            let m = &scene.mesh;
            let bytes = m.positions.len() as u64 * v
                + m.edges as u64 * e
                + m.triangles.len() as u64 * t
                + u64::from(f.size.1) * 2
                + f.active * a
                + u64::from(f.size.0) * (u64::from(f.rows) * s + r);
            let _ = writeln!(
                out,
                "  {} {}x{}, {} rows, {} slots: {bytes} bytes ({:.1} KiB)",
                f.scene,
                f.size.0,
                f.size.1,
                f.rows,
                f.active,
                bytes as f64 / 1024.0
            );
        }
    }
    if let Some(free) = log.stack_free {
        if free == 0 {
            return Err(format!(
                "{machine}: no byte of stack was left unused: the stack may have run into storage"
            ));
        }
        let _ = writeln!(out, "\n{machine}: {free} bytes of stack never used");
    }
    Ok((out, mismatches))
}

/// Compares the instruction counts of the frames two logs share (same
/// scene, mode, size, strips and active list): the same code on two boards
/// should count the same instructions, to within one clock tick of
/// either clock per measured interval. Returns the table and the frames
/// that differ by more.
#[must_use]
pub fn same_counts(a: &Log, b: &Log, names: (&str, &str)) -> (String, usize) {
    let mut out = format!(
        "instructions per frame, {} (a) against {} (b)\n{:<12} {:<13} {:>8} {:>12} {:>12} {:>8}\n",
        names.0, names.1, "scene", "mode", "size", "a", "b", "b - a"
    );
    let (mut differ, mut shared) = (0, 0);
    // prepare and draw: two intervals, each within a tick of either clock.
    let slack = 2.0 * (a.instructions_per_tick + b.instructions_per_tick);
    for f in &a.frames {
        let Some(g) = b.frames.iter().find(|g| {
            g.scene == f.scene
                && g.mode == f.mode
                && g.layers == f.layers
                && g.size == f.size
                && g.rows == f.rows
                && g.active == f.active
        }) else {
            continue;
        };
        shared += 1;
        let x = f.frame_ticks() as f64 * a.instructions_per_tick;
        let y = g.frame_ticks() as f64 * b.instructions_per_tick;
        let bad = (x - y).abs() > slack;
        differ += usize::from(bad);
        let _ = writeln!(
            out,
            "{:<12} {:<13} {:>8} {:>12.0} {:>12.0} {:>+8.0}{}",
            f.scene,
            f.mode,
            format!("{}x{}", f.size.0, f.size.1),
            x,
            y,
            y - x,
            if bad { "  differs" } else { "" }
        );
    }
    if shared == 0 {
        differ += 1;
        out.push_str("no frame in common\n");
    }
    (out, differ)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A log of two frames, their stacks given, and the statics' size.
    fn log(stacks: [u64; 2], statics: u64) -> String {
        let frame = |mode: &str, stack: u64| {
            format!(
                "frame scene=icosphere-1 mode={mode} layers=1 size=8x8 rows=2 active=3 hash=0 \
                 prepare_ticks=1 draw_ticks=1 pixels=1 spans=1 setups=1 resetups=0 \
                 projection_ticks=0 lighting_ticks=0 setup_ticks=0 spans_ticks=0 output_ticks=0 stack={stack}\n"
            )
        };
        format!(
            "calibration instructions=100 ticks=10\n{}{}stack never-used=9 ram=99 statics={statics} deepest=1\ndone\n",
            frame("gouraud", stacks[0]),
            frame("adaptive", stacks[1])
        )
    }

    #[test]
    fn a_frame_that_leaves_less_than_the_margin_is_counted() {
        let ok = parse(&log([3000, 4000], 10_000), "ok").unwrap();
        assert_eq!(stack_room(&ok, 16_384, "m").unwrap().1, 0);
        // 16384 - 10000 - 5400 = 984: under 1024.
        let short = parse(&log([3000, 5400], 10_000), "short").unwrap();
        let (table, n) = stack_room(&short, 16_384, "m").unwrap();
        assert_eq!(n, 1);
        assert!(table.contains("984  too little"), "{table}");
        // Exactly the margin is enough.
        let edge = parse(&log([3000, 16_384 - 10_000 - 1024], 10_000), "edge").unwrap();
        assert_eq!(stack_room(&edge, 16_384, "m").unwrap().1, 0);
    }

    #[test]
    fn a_log_without_stacks_cannot_be_checked() {
        let text = log([1, 1], 10).replace(" stack=1", "");
        let parsed = parse(&text, "old").unwrap();
        assert!(stack_room(&parsed, 16_384, "m").is_err());
        let text = log([1, 1], 10).replace(" statics=10", "");
        let parsed = parse(&text, "old").unwrap();
        assert!(stack_room(&parsed, 16_384, "m").is_err());
    }
}
