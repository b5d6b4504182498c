//! Adaptive shading on meshes no one tuned it to: 300 random smooth
//! meshes (100 in debug builds), bumped spheres and tori of every
//! tessellation, with random materials (shininess 1 to 256, either
//! reflection model) and lights from anywhere. At every budget B of the
//! dial, the output is within B LSB of the f64 Phong reference, or within
//! per-pixel Phong's own error where B is below what an 8-bit output can
//! meet (Phong itself rounds by up to 1/2 LSB).

use quadshade::intensity::Intensity;
use quadshade::light::ReflectionModel;
use quadshade::mode::ShadingMode;
use quadshade_harness::mesh::HostMesh;
use quadshade_harness::metrics::{pixel_errors, FrameReference};
use quadshade_harness::render::{prepare, render_frame, HostStorage, ProbeMap};
use quadshade_harness::scenes::Scene;

use quadshade_harness::xorshift::Xorshift as Stream;

/// A smooth bumpy surface: a sphere or a torus displaced by a few low
/// harmonics, its normals computed from the faces.
fn random_mesh(s: &mut Stream, k: usize) -> HostMesh {
    let (rings, segments) = (
        4 + (s.unit_f32() * 20.0) as usize,
        6 + (s.unit_f32() * 30.0) as usize,
    );
    let torus = k % 3 == 2;
    let waves: Vec<(f32, f32, f32, f32)> = (0..3)
        .map(|_| {
            (
                s.between_f32(0.0, 0.12),
                s.between_f32(1.0, 4.0),
                s.between_f32(1.0, 4.0),
                s.between_f32(0.0, 6.3),
            )
        })
        .collect();
    let bump = |u: f32, v: f32| {
        1.0 + waves
            .iter()
            .map(|&(a, fu, fv, ph)| a * (fu * u + ph).sin() * (fv * v).cos())
            .sum::<f32>()
    };
    let mut pos = Vec::new();
    for i in 0..=rings {
        for j in 0..segments {
            let u = j as f32 / segments as f32 * std::f32::consts::TAU;
            let p = if torus {
                let v = i as f32 / rings as f32 * std::f32::consts::TAU;
                let r = 0.35 * bump(u, v);
                [
                    (1.0 + r * v.cos()) * u.cos(),
                    r * v.sin(),
                    (1.0 + r * v.cos()) * u.sin(),
                ]
            } else {
                let v = (i as f32 / rings as f32) * std::f32::consts::PI;
                let r = bump(u, v);
                [r * v.sin() * u.cos(), r * v.cos(), r * v.sin() * u.sin()]
            };
            pos.push(p);
        }
    }
    let mut tris = Vec::new();
    for i in 0..rings {
        for j in 0..segments {
            let (a, b) = (i * segments + j, i * segments + (j + 1) % segments);
            let (c, d) = (a + segments, b + segments);
            tris.push([a, c, b]);
            tris.push([b, c, d]);
        }
    }
    HostMesh::with_computed_normals(&format!("random-{k}"), &pos, &tris).expect("a valid mesh")
}

#[test]
fn adaptive_stays_within_every_budget_on_random_meshes() {
    let meshes = if cfg!(debug_assertions) { 100 } else { 300 };
    let budgets = [0.25f64, 0.5, 1.0, 2.0, 4.0];
    let mut s = Stream(0x853c_49e6_748f_ea9b);
    let mut worst = [0.0f64; 5];
    for k in 0..meshes {
        let mesh = random_mesh(&mut s, k);
        let light = [
            s.between_f32(-1.0, 1.0),
            s.between_f32(-1.0, 1.0),
            s.between_f32(-1.0, 1.0),
        ];
        let n = (1.0 + s.unit_f32() * 255.0).round();
        let scene = Scene {
            light: if light.iter().all(|c| c.abs() < 0.05) {
                [0.0, 0.0, 1.0]
            } else {
                light
            },
            model: if k % 4 == 3 {
                ReflectionModel::Phong
            } else {
                ReflectionModel::Blinn
            },
            coefficients: [
                s.between_f32(0.0, 0.2),
                s.between_f32(0.2, 0.8),
                s.between_f32(0.0, 0.6),
                n,
            ],
            ..Scene::standard(mesh)
        };
        let camera = scene.camera(96, 96).unwrap();
        let mut storage = HostStorage::for_scene(&scene);
        let mut frame = prepare(&scene, &camera, &mut storage).expect("a valid frame");
        let reference = FrameReference::new(&scene, &camera, &frame);
        let max_err = |frame: &mut _, mode| {
            let (probe, _) = render_frame(frame, mode, &ProbeMap, 16);
            pixel_errors(&reference, &probe)
                .into_iter()
                .flatten()
                .fold(0.0f64, f64::max)
        };
        let phong = max_err(&mut frame, ShadingMode::Phong);
        for (b, worst) in budgets.iter().zip(&mut worst) {
            let mode = ShadingMode::Adaptive {
                budget: Intensity::from_bits((b * 65536.0) as i32),
            };
            let e = max_err(&mut frame, mode);
            assert!(
                e <= b.max(phong) + 1e-9,
                "mesh {k} (n {n}, {:?}): adaptive-{b} is off by {e} LSB (Phong {phong})",
                scene.model
            );
            *worst = worst.max(e);
        }
    }
    // The dial does something: a larger budget may stray further.
    assert!(worst[4] > worst[0], "{worst:?}");
}
