//! The colour maps of a scene file's frames for 24-bit output: white
//! highlights drawn in one pass go through the core's fine tables
//! ([`quadshade::display::fine`], rounded once), every other frame
//! through its layer map.

use super::plan::{drawn_over, Colouring, FramePlan};
use super::FileScene;
use embedded_graphics::pixelcolor::Rgb888;
use quadshade::display::fine::{FineDiffuse, FineHighlight, FineTables};
use quadshade::display::highlight::{Channels, LayerMap};
use quadshade::intensity::Intensity;
use quadshade::render::ColourMap;

/// One frame's map (a layer map is a table; the fine maps borrow theirs).
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum SceneMap<'t, C> {
    /// A layer of 8-bit tables.
    Layer(LayerMap<C>),
    /// The diffuse layer of white highlights, fine.
    Diffuse(FineDiffuse<'t, C>),
    /// The specular layer of white highlights, fine.
    Highlight(FineHighlight<'t, C>),
}

impl<C: Channels> ColourMap for SceneMap<'_, C> {
    type Colour = C;

    fn colour(&self, i: Intensity, t: u32, x: u32, y: u32) -> C {
        match self {
            SceneMap::Layer(m) => m.colour(i, t, x, y),
            SceneMap::Diffuse(m) => m.colour(i, t, x, y),
            SceneMap::Highlight(m) => m.colour(i, t, x, y),
        }
    }

    fn background(&self) -> C {
        match self {
            SceneMap::Layer(m) => m.background(),
            SceneMap::Diffuse(m) => m.background(),
            SceneMap::Highlight(m) => m.background(),
        }
    }

    fn draws_over(&self) -> bool {
        match self {
            SceneMap::Layer(m) => m.draws_over(),
            SceneMap::Diffuse(m) => m.draws_over(),
            SceneMap::Highlight(m) => m.draws_over(),
        }
    }

    fn keeps_below_at_zero(&self) -> bool {
        match self {
            SceneMap::Layer(m) => m.keeps_below_at_zero(),
            SceneMap::Diffuse(m) => m.keeps_below_at_zero(),
            SceneMap::Highlight(m) => m.keeps_below_at_zero(),
        }
    }

    fn over(&self, below: C, i: Intensity, t: u32, x: u32, y: u32) -> C {
        match self {
            SceneMap::Layer(m) => m.over(below, i, t, x, y),
            SceneMap::Diffuse(m) => m.over(below, i, t, x, y),
            SceneMap::Highlight(m) => m.over(below, i, t, x, y),
        }
    }

    fn combine<B: ColourMap<Colour = C>>(
        &self,
        below: &B,
        i_below: Intensity,
        i: Intensity,
        t: u32,
        x: u32,
        y: u32,
    ) -> C {
        match self {
            SceneMap::Highlight(m) => m.combine(below, i_below, i, t, x, y),
            _ => self.over(below.colour(i_below, t, x, y), i, t, x, y),
        }
    }
}

/// The fine tables of each object drawn with white highlights in one
/// pass, by object.
#[derive(Debug)]
pub struct FineMaps<C> {
    tables: Vec<Option<FineTables<C>>>,
    background: C,
}

impl<C: Channels + From<Rgb888>> FineMaps<C> {
    /// The tables `plans` (of `scene`) call for, on `background`: an
    /// object's diffuse layer (no constant part) with its white specular
    /// layer drawn over it in the same pass, its colour as the file gives
    /// it.
    #[must_use]
    pub fn of(scene: &FileScene, plans: &[FramePlan], background: C) -> FineMaps<C> {
        let objects = plans.iter().map(|p| p.of.object + 1).max().unwrap_or(0);
        let mut tables: Vec<Option<FineTables<C>>> = (0..objects).map(|_| None).collect();
        for (i, &over) in drawn_over(plans).iter().enumerate() {
            let (first, next) = (&plans[i], plans.get(i + 1));
            let white = next.is_some_and(|n| n.colouring == Colouring::Add { tint: [255; 3] });
            if let (
                true,
                true,
                Colouring::Palette {
                    base: [0, 0, 0], ..
                },
            ) = (over, white, first.colouring)
            {
                let exact = scene.objects[first.of.object].exact.0;
                let fractions = exact.map(|c| (c.clamp(0.0, 1.0) * 65_535.0).round() as u16);
                tables[first.of.object] = Some(FineTables::of_fractions(fractions, background));
            }
        }
        FineMaps { tables, background }
    }

    /// The map of `plan`.
    #[must_use]
    pub fn map(&self, plan: &FramePlan) -> SceneMap<'_, C> {
        match (self.tables.get(plan.of.object), plan.colouring) {
            (Some(Some(t)), Colouring::Palette { .. }) => SceneMap::Diffuse(FineDiffuse(t)),
            (Some(Some(t)), Colouring::Add { .. }) => SceneMap::Highlight(FineHighlight(t)),
            _ => SceneMap::Layer(plan.colouring.map(self.background)),
        }
    }
}
