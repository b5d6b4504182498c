//! Adaptive shading: per triangle (or piece of one), the cheapest surface
//! that stays within an error budget of per-pixel Phong.
//!
//! - [`estimate`] decides from 13 sampled true lightings: Gouraud, the
//!   quadric, Phong, or a split;
//! - [`split`] cuts a triangle at its edge midpoints into four pieces that
//!   cover exactly its pixels and light nothing new;
//! - [`plan`] keeps a whole triangle's decision in one byte, so a triangle
//!   that spans several strips is estimated once per frame.
//!
//! [`shade_triangle`] puts them together and hands each chosen piece, set
//! up as a [`ShadedTriangle`], to the renderer. The surfaces themselves
//! are [`crate::shade`]'s: this module only chooses among them.

mod choice;
pub mod estimate;
pub mod plan;
pub mod split;

pub use choice::Choice;

use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::raster::{self, Reject};
use crate::scene::TriangleNodes;
pub use crate::shade::Window;
use crate::shade::{Corners, DepthPlane, ShadedTriangle};
use crate::vector::Vec3q;
use estimate::{choose, Decision};
use plan::Plan;
use split::Piece;

/// Shades one triangle adaptively within `budget`, handing every surface
/// and its choice to `draw`: the whole triangle, or four pieces that
/// together cover exactly its pixels. Only pieces that reach the window's
/// rows are set up and handed; which surface a piece gets does not depend
/// on the rows, so strips of any height give the same bits. `kept` holds
/// the triangle's [`Plan`] byte across calls ([`plan::UNDECIDED`]: not
/// made yet), so later strips skip the estimates. Returns whether the
/// triangle is split.
///
/// Out of line, so that its frame is paid for only here (the M0's 16 KiB
/// count).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
#[inline(never)]
pub fn shade_triangle(
    nodes: &TriangleNodes,
    midpoints: [Intensity; 3],
    lighting: &Lighting,
    budget: Intensity,
    window: Window,
    kept: Option<&mut u8>,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Choice),
) -> Result<bool, Reject> {
    // The whole triangle's setup decides culling and rejection, and its
    // depth plane serves every piece.
    let corners = Corners::of(nodes);
    let rows = window.rows;
    let (w, h) = window.size;
    let origin =
        raster::cull(&corners.position, w, h, window.cull).map(|b| (b.x_first, b.y_first))?;
    let depth = DepthPlane::of_triangle(nodes, origin);
    let normal = &nodes.normal;
    let root = Piece::whole(&corners, midpoints);
    // A plan made now keeps the root's samples: its children's nodes.
    let mut children: Option<[Piece; 4]> = None;
    let plan = match kept.as_deref().copied().and_then(Plan::decode) {
        Some(plan) => plan,
        None => {
            let plan = make_plan(&root, normal, lighting, budget, &mut children);
            if let Some(k) = kept {
                *k = plan.encode();
            }
            plan
        }
    };
    match plan {
        Plan::Whole(c) => {
            emit(&root, normal, c, depth, lighting, window, draw);
            Ok(false)
        }
        Plan::Split(choices) => {
            // A kept plan lights only what this strip's quadric children
            // need: three midpoints each.
            let fresh = children.is_some();
            if children.is_none() {
                children = root.split_corners();
            }
            let Some(kids) = children.as_mut() else {
                return Ok(false);
            };
            for (i, (kid, c)) in kids.iter_mut().zip(choices).enumerate() {
                let (lo, hi) = kid.rows();
                if hi < rows.0 || lo > rows.1 {
                    continue;
                }
                if !fresh && c == Choice::Quadric {
                    kid.midpoint = root.child_midpoints(i, normal, lighting, None);
                }
                emit(kid, normal, c, depth, lighting, window, draw);
            }
            Ok(true)
        }
    }
}

/// Estimates `root` and, when it splits, each child; a split keeps its
/// children (their midpoints taken from the root's samples) in
/// `children`. Every child is chosen for now, so the plan is whole
/// whichever strip asked first.
#[inline(never)]
fn make_plan(
    root: &Piece,
    normal: &[Vec3q; 3],
    lighting: &Lighting,
    budget: Intensity,
    children: &mut Option<[Piece; 4]>,
) -> Plan {
    let choose_for =
        |p: &Piece| choose(&p.candidate(true), budget, |w| p.truth(normal, lighting, w));
    let estimate = choose_for(root);
    match estimate.decision {
        Decision::Surface(c) => Plan::Whole(c),
        Decision::Split => match root.split(normal, lighting, Some(&estimate.samples)) {
            Some(kids) => {
                // A child is never split (its level is the deepest), so
                // its decision is a surface.
                let plan = Plan::Split(kids.map(|k| match choose_for(&k).decision {
                    Decision::Surface(c) => c,
                    Decision::Split => Choice::Phong,
                }));
                *children = Some(kids);
                plan
            }
            // No finer grid to split on: Phong is always within budget.
            None => Plan::Whole(Choice::Phong),
        },
    }
}

/// Sets up one leaf and draws it, if it has pixels in the target. Out of
/// line, so the walk's frame does not hold a [`ShadedTriangle`] (the M0's
/// 16 KiB count).
#[inline(never)]
fn emit(
    piece: &Piece,
    normal: &[Vec3q; 3],
    choice: Choice,
    depth: DepthPlane,
    lighting: &Lighting,
    window: Window,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Choice),
) {
    let corners = piece.corners(normal);
    let mut shaded = ShadedTriangle::piece(
        &corners,
        || piece.midpoint,
        choice.surface(),
        depth,
        lighting,
        window,
    );
    if let Ok(s) = &mut shaded {
        draw(s, choice);
    }
}
