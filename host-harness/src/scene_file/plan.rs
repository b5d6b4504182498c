//! A scene file's frames: every object in its layers, each layer lit by
//! one light and coloured its own way.

use super::FileScene;
use embedded_graphics::pixelcolor::Rgb888;
use quadshade::display::highlight::{tinted, Channels, LayerMap};
use quadshade::display::lit_palette;
use quadshade::light::Layer;
use quadshade::light::{grey_level, Light, Lights, Material, ReflectionModel, MAX_LIGHTS};

/// One frame of a scene: an object drawn in one layer under one light.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameOf {
    /// The object's index.
    pub object: usize,
    /// The layer: the first diffuse layer replaces what is below, every
    /// other layer adds to it.
    pub layer: Layer,
    /// The light's index.
    pub light: usize,
}

/// How a frame's intensities become colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Colouring {
    /// Replaces what is below with `base + tint i / 255`.
    Palette {
        /// The constant part (ambient light on the material).
        base: [u8; 3],
        /// The lit part.
        tint: [u8; 3],
    },
    /// Adds `tint i / 255` to what is below.
    Add {
        /// The light on the material (diffuse) or the light (specular).
        tint: [u8; 3],
    },
}

impl Colouring {
    /// The colour map of this colouring.
    #[must_use]
    pub fn map<C: Channels + From<Rgb888>>(self, background: C) -> LayerMap<C> {
        match self {
            Colouring::Palette { base, tint } => {
                LayerMap::Diffuse(lit_palette(base, tint, background))
            }
            Colouring::Add { tint } => LayerMap::Specular(tinted(tint, background)),
        }
    }
}

/// A frame to draw: which, lit how, by which lights, coloured how.
#[derive(Clone, Debug)]
pub struct FramePlan {
    /// Which frame.
    pub of: FrameOf,
    /// The material part it is lit with.
    pub material: Material,
    /// Its lights: all of a scene of grey lights, one otherwise.
    pub lit: Lights<MAX_LIGHTS>,
    /// How its intensities become colours.
    pub colouring: Colouring,
}

fn byte(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0).round() as u8
}

impl FileScene {
    /// The scene's lights as the core's renderer takes them: when every
    /// light and the ambient are grey and there are at most
    /// [`MAX_LIGHTS`] lights (two intensities per pixel); `None` for
    /// coloured lights.
    #[must_use]
    pub fn grey_lights(&self) -> Option<Lights<MAX_LIGHTS>> {
        grey_level(self.ambient)?;
        if self.lights.len() > MAX_LIGHTS || self.lights.iter().any(|l| grey_level(l.1).is_none()) {
            return None;
        }
        let mut lit = Lights::new().ambient(self.ambient);
        for &(direction, colour) in &self.lights {
            let light = Light::directional(direction)
                .with_colour(colour)
                .with_model(self.model);
            lit = lit.with(light).ok()?;
        }
        Some(lit)
    }
}

/// One white light towards `direction` under a white ambient.
fn one_light(direction: [f32; 3], model: ReflectionModel) -> Lights<MAX_LIGHTS> {
    Lights::new()
        .with(Light::directional(direction).with_model(model))
        .expect("room for one light")
}

/// The frames of `scene`. Grey lights under a grey ambient
/// ([`FileScene::grey_lights`]): each object's diffuse layer and, if it is
/// shiny and coloured, its white specular layer, each lit by every light.
/// Otherwise, per object: the ambient and the first light's diffuse
/// term in one replacing layer, every further light's diffuse term and
/// every light's specular term in additive layers, each tinted by the
/// light's colour (and the material's, for diffuse light).
#[must_use]
pub fn frames_of(scene: &FileScene) -> Vec<FramePlan> {
    let mut plans = Vec::new();
    let grey_lights = scene.grey_lights();
    for (object, o) in scene.objects.iter().enumerate() {
        if let Some(lit) = &grey_lights {
            for (layer, material) in Layer::of(o.material) {
                let colouring = match layer {
                    Layer::Diffuse => Colouring::Palette {
                        base: [0; 3],
                        tint: o.material.colour,
                    },
                    Layer::Specular => Colouring::Add { tint: [255; 3] },
                };
                plans.push(FramePlan {
                    of: FrameOf {
                        object,
                        layer,
                        light: 0,
                    },
                    material,
                    lit: lit.clone(),
                    colouring,
                });
            }
            continue;
        }
        let (col, [ka, kd, ks, n]) = o.exact;
        let part = |kd: f32, ks: f32| {
            Material::new(0.0, kd, ks, n, o.material.colour).expect("a checked material")
        };
        for (l, &(direction, lcol)) in scene.lights.iter().enumerate() {
            let tint = core::array::from_fn(|c| byte(col[c] * lcol[c]));
            let colouring = if l == 0 {
                let base = core::array::from_fn(|c| byte(ka * scene.ambient[c] * col[c]));
                Colouring::Palette { base, tint }
            } else {
                Colouring::Add { tint }
            };
            plans.push(FramePlan {
                of: FrameOf {
                    object,
                    layer: Layer::Diffuse,
                    light: l,
                },
                material: part(kd, 0.0),
                lit: one_light(direction, scene.model),
                colouring,
            });
        }
        if ks > 0.0 {
            for (l, &(direction, lcol)) in scene.lights.iter().enumerate() {
                plans.push(FramePlan {
                    of: FrameOf {
                        object,
                        layer: Layer::Specular,
                        light: l,
                    },
                    material: part(0.0, ks),
                    lit: one_light(direction, scene.model),
                    colouring: Colouring::Add {
                        tint: lcol.map(byte),
                    },
                });
            }
        }
    }
    plans
}

/// For each of `plans`, whether the next is drawn over it in the same
/// pass ([`quadshade::render::TwoLayers`]): a replacing layer and the
/// specular layer after it, of the same object, lit alike.
#[must_use]
pub fn drawn_over(plans: &[FramePlan]) -> Vec<bool> {
    (0..plans.len())
        .map(|i| {
            plans.get(i + 1).is_some_and(|next| {
                let first = &plans[i];
                next.of.layer == Layer::Specular
                    && next.of.object == first.of.object
                    && next.lit == first.lit
                    && matches!(first.colouring, Colouring::Palette { .. })
            })
        })
        .collect()
}

/// The plan each of [`super::with_renderers`]'s renderers draws first: one
/// renderer per plan, but one for a plan and the one drawn over it.
#[must_use]
pub fn renderer_plans(plans: &[FramePlan]) -> Vec<usize> {
    let over = drawn_over(plans);
    let mut firsts = Vec::new();
    let mut i = 0;
    while i < plans.len() {
        firsts.push(i);
        i += if over[i] { 2 } else { 1 };
    }
    firsts
}
