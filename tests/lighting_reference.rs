//! Fixed-point lighting against the f64 formula (1): the
//! accuracy bound the light module derives.

use proptest::prelude::*;
use quadshade::light::{Lighting, Material, ReflectionModel};
use quadshade::vector::{Vec3q, VEC_ONE};
use quadshade_harness::reference::{self, Model};

fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = reference::normalise(v);
    (reference::dot(n, n) > 0.5).then_some(n)
}

fn q(v: [f64; 3]) -> Vec3q {
    Vec3q(v.map(|c| (c * f64::from(VEC_ONE)).round() as i32))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20000))]

    #[test]
    fn fixed_lighting_is_within_its_documented_bound(
        n in prop::array::uniform3(-1.0f64..1.0),
        l in prop::array::uniform3(-1.0f64..1.0),
        k in prop::array::uniform3(0.0f32..1.0),
        shininess in 0u16..=quadshade::light::MAX_SHININESS,
        phong in any::<bool>(),
    ) {
        let (Some(n), Some(l)) = (unit(n), unit(l)) else { return Ok(()) };
        let model = if phong { ReflectionModel::Phong } else { ReflectionModel::Blinn };
        let material = Material::new(k[0], k[1], k[2], f32::from(shininess), [255; 3]).unwrap();
        let lighting = Lighting::new(q(l), model, material).unwrap();
        let got = f64::from(lighting.intensity(q(n).normalised().unwrap()).to_bits()) / 65536.0;
        let truth = reference::Lighting {
            light: l,
            model: if phong { Model::Phong } else { Model::Blinn },
            ka: f64::from(k[0]),
            kd: f64::from(k[1]),
            ks: f64::from(k[2]),
            shininess: f64::from(shininess),
        }
        .intensity(n) * 255.0;
        // Where N.L is within rounding of 0 the specular term switches on
        // or off: a real discontinuity of formula (1), not an error.
        let nl = reference::dot(n, l);
        prop_assume!(nl.abs() > 1e-6);
        // The bound derived in core/src/light.rs.
        let n = f64::from(shininess);
        let bound = 255.0
            * ((f64::from(k[1]) + f64::from(k[2]) * n) * 2f64.powi(-24)
                + f64::from(k[2]) * (2.0 * n.max(1.0).log2() + 2.0) * 2f64.powi(-28))
            + 2f64.powi(-16);
        prop_assert!((got - truth).abs() <= bound, "fixed {got} f64 {truth} bound {bound}");
        // The same bound in integers, which adaptive shading's allowance
        // takes.
        let raw = f64::from(lighting.arithmetic_error());
        prop_assert!((got - truth).abs() * 65536.0 <= raw, "fixed {got} f64 {truth} error {raw}");
    }

    #[test]
    fn the_arithmetic_error_counts_every_light(level in 0i32..=quadshade::vector::VEC_ONE) {
        let m = Material::new(0.1, 0.6, 0.4, 10_000.0, [255; 3]).unwrap();
        let one = Lighting::new(q([0.0, 0.0, 1.0]), ReflectionModel::Blinn, m).unwrap();
        let two = one.with_light(q([0.6, 0.0, 0.8]), level).unwrap();
        prop_assert!(two.arithmetic_error() >= one.arithmetic_error());
        // At shininess 10,000 and level 1: 0.15 LSB times ks (0.4).
        prop_assert!((3_900..4_100).contains(&one.arithmetic_error()));
    }

    #[test]
    fn normalising_is_exact_to_2_pow_minus_27(v in prop::array::uniform3(-7.9f64..7.9), scale in 0i32..20) {
        let raw = q(v).0.map(|c| c >> scale);
        let Some(n) = Vec3q(raw).normalised() else {
            prop_assert!(raw == [0; 3]);
            return Ok(());
        };
        let truth = reference::normalise(raw.map(f64::from));
        for (&c, t) in n.0.iter().zip(truth) {
            let got = f64::from(c) / f64::from(VEC_ONE);
            prop_assert!((got - t).abs() < 2f64.powi(-27), "{got} vs {t}");
        }
    }
}

#[test]
fn shininess_zero_and_grazing_light_are_defined() {
    let m = Material::new(0.0, 0.0, 1.0, 0.0, [255; 3]).unwrap();
    let l = Lighting::new(Vec3q([0, 0, VEC_ONE]), ReflectionModel::Blinn, m).unwrap();
    // c^0 = 1 wherever N.L > 0.
    assert_eq!(l.intensity(Vec3q([0, 0, VEC_ONE])).to_u8(), 255);
    // N.L <= 0: no specular at all.
    assert_eq!(l.intensity(Vec3q([VEC_ONE, 0, 0])).to_u8(), 0);
    assert_eq!(l.intensity(Vec3q([0, 0, -VEC_ONE])).to_u8(), 0);
    // A zero normal gets the ambient term only (here 0).
    assert_eq!(l.intensity(Vec3q::ZERO).to_u8(), 0);
    assert!(Lighting::new(Vec3q::ZERO, ReflectionModel::Phong, m).is_none());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5000))]

    /// Several grey lights: the sum of each light's formula (1) at its
    /// level, the ambient at its level, within the bound summed over the
    /// lights (the levels' Q4.28 rounding adds 2^-28 per coefficient).
    #[test]
    fn several_lights_sum_within_their_bounds(
        n in prop::array::uniform3(-1.0f64..1.0),
        lights in prop::collection::vec((prop::array::uniform3(-1.0f64..1.0), 0.0f32..=1.0), 1..=quadshade::light::MAX_LIGHTS),
        ambient in 0.0f32..=1.0,
        k in prop::array::uniform3(0.0f32..1.0),
        shininess in 0u16..=200,
    ) {
        let Some(n) = unit(n) else { return Ok(()) };
        let lights: Vec<([f64; 3], f32)> = lights
            .into_iter()
            .filter_map(|(l, level)| unit(l).map(|l| (l, level)))
            .collect();
        prop_assume!(!lights.is_empty());
        let q28 = |x: f32| (x * VEC_ONE as f32).round() as i32;
        let material = Material::new(k[0], k[1], k[2], f32::from(shininess), [255; 3]).unwrap();
        let mut lighting = Lighting::new(q(lights[0].0), ReflectionModel::Blinn, material)
            .unwrap()
            .with_level(q28(lights[0].1))
            .with_ambient(q28(ambient));
        for &(l, level) in &lights[1..] {
            lighting = lighting.with_light(q(l), q28(level)).unwrap();
        }
        prop_assert_eq!(lighting.terms().len(), lights.len());
        let got = f64::from(lighting.intensity(q(n).normalised().unwrap()).to_bits()) / 65536.0;
        let one = |l: [f64; 3], ka: f64| reference::Lighting {
            light: l,
            model: Model::Blinn,
            ka,
            kd: f64::from(k[1]),
            ks: f64::from(k[2]),
            shininess: f64::from(shininess),
        }
        .intensity(n);
        let mut truth = f64::from(k[0]) * f64::from(ambient);
        for &(l, level) in &lights {
            prop_assume!(reference::dot(n, l).abs() > 1e-6);
            truth += f64::from(level) * one(l, 0.0);
        }
        let truth = truth * 255.0;
        let s = f64::from(shininess);
        let per_light = 255.0
            * ((f64::from(k[1]) + f64::from(k[2]) * s) * 2f64.powi(-24)
                + f64::from(k[2]) * (2.0 * s.max(1.0).log2() + 2.0) * 2f64.powi(-28)
                + 3.0 * 2f64.powi(-27));
        let bound = per_light * (lights.len() + 1) as f64 + 2f64.powi(-16);
        prop_assert!((got - truth).abs() <= bound, "fixed {got} f64 {truth} bound {bound}");
        // The same bound in integers, which adaptive shading's allowance
        // takes.
        let raw = f64::from(lighting.arithmetic_error());
        prop_assert!((got - truth).abs() * 65536.0 <= raw, "fixed {got} f64 {truth} error {raw}");
    }

}

#[test]
fn a_light_too_many_is_refused_and_one_light_at_level_1_keeps_its_bits() {
    let m = Material::new(0.1, 0.6, 0.3, 20.0, [255; 3]).unwrap();
    let towards = Vec3q([0, 0, VEC_ONE]);
    let one = Lighting::new(towards, ReflectionModel::Blinn, m).unwrap();
    assert_eq!(one.with_level(VEC_ONE).with_ambient(VEC_ONE), one);
    let mut many = one;
    for _ in 1..quadshade::light::MAX_LIGHTS {
        many = many.with_light(towards, VEC_ONE / 2).unwrap();
    }
    assert!(many.with_light(towards, VEC_ONE).is_none());
    assert!(one.with_light(Vec3q::ZERO, VEC_ONE).is_none());
    // MAX_LIGHTS - 1 more lights at half level in the same direction:
    // (MAX_LIGHTS + 1) / 2 times the diffuse and specular terms.
    let n = towards;
    let (a, b) = (one.intensity(n).to_bits(), many.intensity(n).to_bits());
    let ambient = (0.1 * 255.0 * 65536.0) as i32;
    let times = quadshade::light::MAX_LIGHTS as i32 + 1;
    assert!(
        ((b - ambient) * 2 - (a - ambient) * times).abs() < 16,
        "{a} {b}"
    );
}
