//! Clipping at the near plane: a camera inside a torus's tube and a camera
//! whose near plane cuts a floor see no hole, in every mode. The core's
//! coverage is checked against the f64 reference, which clips the same
//! triangles in f64 (`metrics::screen_triangles`): a pixel may differ only
//! where its centre lies within 1/64 px of a reference edge (the core
//! snaps its cuts to 1/256 px), and the triangles cut at the near plane
//! must own a good part of the picture.

use quadshade::camera::Camera;
use quadshade::mode::ShadingMode;
use quadshade::span::{SpanMethod, MAX_K};
use quadshade_harness::mesh::HostMesh;
use quadshade_harness::metrics::{accuracy, FrameReference, Pieces};
use quadshade_harness::render::{prepare, render_frame, HostStorage, Probe, ProbeMap};
use quadshade_harness::scenes::Scene;
use quadshade_harness::scenes::{built_in, TORUS_INSIDE};

/// The floor's picture; the torus's is square, as its view needs.
const SIZE: (u32, u32) = (160, 120);
const SQUARE: (u32, u32) = (120, 120);

fn all_modes() -> Vec<ShadingMode> {
    let mut m = ShadingMode::NAMED.to_vec();
    for k in [0u8, MAX_K as u8] {
        m.push(ShadingMode::Quadric(SpanMethod::Segments { k }));
    }
    m
}

/// A square floor at y = 0, 4 x 4, of 8 x 8 quads facing up.
fn floor() -> HostMesh {
    let n = 8;
    let mut pos = Vec::new();
    for i in 0..=n {
        for j in 0..=n {
            pos.push([
                i as f32 / n as f32 * 4.0 - 2.0,
                0.0,
                j as f32 / n as f32 * 4.0 - 2.0,
            ]);
        }
    }
    let id = |i: usize, j: usize| i * (n + 1) + j;
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..n {
            tris.push([id(i, j), id(i, j + 1), id(i + 1, j + 1)]);
            tris.push([id(i, j), id(i + 1, j + 1), id(i + 1, j)]);
        }
    }
    let normals = vec![[0.0, 1.0, 0.0]; pos.len()];
    HostMesh::new("floor", pos, normals, tris).unwrap()
}

fn camera(eye: [f32; 3], target: [f32; 3], near: f32, size: (u32, u32)) -> Camera {
    Camera::builder()
        .eye(eye)
        .target(target)
        .up([0.0, 1.0, 0.0])
        .fov_y_deg(60.0)
        .depth_range(near, 50.0)
        .viewport(size.0, size.1)
        .build()
        .unwrap()
}

/// Distance from `q` to the segment `a b`.
fn to_segment(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let s = if len2 > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((q[0] - a[0] - s * dx).powi(2) + (q[1] - a[1] - s * dy).powi(2)).sqrt()
}

/// How near `q` lies to an edge of any reference piece.
fn to_nearest_edge(tris: &[Pieces], q: [f64; 2]) -> f64 {
    tris.iter()
        .flatten()
        .flat_map(|t| (0..3).map(move |k| to_segment(q, t.p[k], t.p[(k + 1) % 3])))
        .fold(f64::INFINITY, f64::min)
}

struct Seen {
    covered: usize,
    by_cut: usize,
    far_from_edges: usize,
    max_err: f64,
}

/// Renders `scene` seen by `camera` in `mode`, and compares its coverage
/// with the f64 reference's.
fn look(scene: &Scene, camera: &Camera, mode: ShadingMode) -> Seen {
    let mut storage = HostStorage::for_scene(scene);
    let mut frame = prepare(scene, camera, &mut storage).unwrap();
    let (probe, _) = render_frame(&mut frame, mode, &ProbeMap, 16);
    let reference = FrameReference::new(scene, camera, &frame);
    let cut: Vec<bool> = scene
        .mesh
        .triangles
        .iter()
        .map(|t| {
            t.iter()
                .any(|&v| frame.vertices()[usize::from(v)].projected().is_none())
        })
        .collect();
    let expected = reference.coverage();
    let w = camera.width() as usize;
    let mut seen = Seen {
        covered: 0,
        by_cut: 0,
        far_from_edges: 0,
        max_err: accuracy(&reference, &probe, false).max_err,
    };
    for (idx, (p, &e)) in probe.iter().zip(&expected).enumerate() {
        let p: &Probe = p;
        if let Some((_, t)) = p {
            seen.covered += 1;
            seen.by_cut += usize::from(cut[*t as usize]);
        }
        if p.is_some() != e {
            let q = [(idx % w) as f64 + 0.5, (idx / w) as f64 + 0.5];
            if to_nearest_edge(&reference.tris, q) > 1.0 / 64.0 {
                seen.far_from_edges += 1;
            }
        }
    }
    seen
}

#[test]
fn a_camera_inside_a_torus_sees_its_tube_all_round() {
    // Inside the tube, looking along it: its walls fill the view, and the
    // outer wall beside the camera crosses the near plane.
    let scene = built_in(TORUS_INSIDE).unwrap();
    let camera = scene.camera(SQUARE.0, SQUARE.1).unwrap();
    let pixels = (SQUARE.0 * SQUARE.1) as usize;
    for mode in all_modes() {
        let seen = look(&scene, &camera, mode);
        assert_eq!(seen.covered, pixels, "{mode:?}: a hole in a closed tube");
        assert_eq!(
            seen.far_from_edges, 0,
            "{mode:?}: coverage differs from f64"
        );
        assert!(
            seen.by_cut > pixels / 10,
            "{mode:?}: {} px of cut triangles",
            seen.by_cut
        );
        if matches!(mode, ShadingMode::Phong | ShadingMode::Adaptive { .. }) {
            assert!(seen.max_err <= 1.0, "{mode:?}: {} LSB", seen.max_err);
        }
    }
}

#[test]
fn a_camera_whose_near_plane_cuts_a_floor_sees_it_up_to_the_cut() {
    let scene = Scene::standard(floor());
    // Low over the floor, looking down ahead: the floor under the camera
    // is nearer than the near plane, the rest beyond it.
    let camera = camera([0.0, 0.25, 1.0], [0.0, -0.5, -1.0], 0.5, SIZE);
    for mode in all_modes() {
        let seen = look(&scene, &camera, mode);
        assert_eq!(
            seen.far_from_edges, 0,
            "{mode:?}: coverage differs from f64"
        );
        assert!(
            seen.by_cut > seen.covered / 10 && seen.covered > 2000,
            "{mode:?}: {} of {} px from cut triangles",
            seen.by_cut,
            seen.covered
        );
        if matches!(mode, ShadingMode::Phong | ShadingMode::Adaptive { .. }) {
            assert!(seen.max_err <= 1.0, "{mode:?}: {} LSB", seen.max_err);
        }
    }
}
