//! Every error the library returns, one type per cause, each with a
//! message that says what was wrong ([`core::fmt::Display`]) and
//! [`core::error::Error`]. [`Error`] gathers them for a drawing program,
//! with a conversion from each, so `?` works throughout.
//!
//! This module imports nothing of the crate: every other module may use
//! it.

use core::fmt;

/// Why a mesh was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshError {
    /// The mesh has not one normal per position.
    NormalCount {
        /// Positions given.
        positions: usize,
        /// Normals given.
        normals: usize,
    },
    /// A triangle names a vertex that does not exist.
    IndexOutOfRange {
        /// The triangle's number.
        triangle: usize,
        /// The index it names.
        index: u16,
        /// The mesh's vertex count.
        vertices: usize,
    },
    /// A position is NaN or infinite.
    Position {
        /// The vertex's number.
        vertex: usize,
    },
    /// A normal is NaN, infinite or zero: it has no direction to light.
    Normal {
        /// The vertex's number.
        vertex: usize,
    },
    /// Packing the positions into 16 bits per axis over their box would
    /// flatten half or more of the triangles onto lines or points: one
    /// vertex lies so far from the others that the box's step (its
    /// half-size over 32,767) swallows the rest of the mesh.
    Collapsed {
        /// The first triangle it merges.
        triangle: usize,
        /// The vertex farthest out along the box's widest axis: the
        /// likely outlier.
        vertex: usize,
    },
    /// More triangles than render storage numbers (`u16`).
    TooManyTriangles {
        /// Triangles given.
        triangles: usize,
        /// The most a mesh holds.
        max: usize,
    },
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::NormalCount { positions, normals } => write!(
                f,
                "the mesh has {positions} positions and {normals} normals: one normal per position"
            ),
            MeshError::IndexOutOfRange {
                triangle,
                index,
                vertices,
            } => write!(
                f,
                "triangle {triangle} names vertex {index}, the mesh has {vertices} vertices"
            ),
            MeshError::Position { vertex } => {
                write!(f, "vertex {vertex}: its position is NaN or infinite")
            }
            MeshError::Normal { vertex } => write!(
                f,
                "vertex {vertex}: its normal is zero, NaN or infinite, so it has no direction"
            ),
            MeshError::Collapsed { triangle, vertex } => write!(
                f,
                "vertex {vertex} lies so far out that packing the mesh flattens triangle {triangle} and half the others: move or drop it"
            ),
            MeshError::TooManyTriangles { triangles, max } => {
                write!(
                    f,
                    "the mesh has {triangles} triangles, at most {max} are drawn"
                )
            }
        }
    }
}

impl core::error::Error for MeshError {}

/// Why the lights of a frame were refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightError {
    /// No light at all.
    NoLight,
    /// More lights than a lighting holds.
    TooMany {
        /// Lights given.
        lights: usize,
        /// The most a lighting holds.
        max: usize,
    },
    /// A light's direction is zero or not finite (in the world, or turned
    /// into the screen frame).
    Direction {
        /// The light's number.
        light: usize,
    },
    /// A light is coloured (its three channels differ): one lighting
    /// draws one grey intensity (white highlights and coloured lights are
    /// layers of their own).
    Colour {
        /// The light's number.
        light: usize,
    },
    /// A light's colour is not a multiple of the first coloured light's:
    /// the renderer draws lights of one colour (at any levels) under an
    /// ambient of any colour.
    Colours {
        /// The light's number.
        light: usize,
    },
    /// A light's level (its grey channel) is NaN or outside [0, 1].
    Level {
        /// The light's number.
        light: usize,
    },
    /// The ambient light is coloured.
    AmbientColour,
    /// The ambient light's level is NaN or outside [0, 1].
    AmbientLevel,
}

impl fmt::Display for LightError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LightError::NoLight => f.write_str("no light: a frame needs at least one"),
            LightError::TooMany { lights, max } => {
                write!(f, "{lights} lights given, at most {max} light a frame")
            }
            LightError::Direction { light } => {
                write!(f, "light {light}: its direction is zero or not finite")
            }
            LightError::Colour { light } => write!(
                f,
                "light {light}: its channels differ; a lighting takes grey lights only"
            ),
            LightError::Colours { light } => write!(
                f,
                "light {light}: its colour is not a multiple of the other lights' colour; the renderer draws one light colour, at any levels"
            ),
            LightError::Level { light } => {
                write!(f, "light {light}: its level is NaN or outside [0, 1]")
            }
            LightError::AmbientColour => f.write_str(
                "the ambient light's channels differ; a lighting takes a grey ambient only",
            ),
            LightError::AmbientLevel => {
                f.write_str("the ambient light's level is NaN or outside [0, 1]")
            }
        }
    }
}

impl core::error::Error for LightError {}

/// Why a material was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaterialError {
    /// A coefficient is NaN or outside [0, 1].
    Coefficient,
    /// The shininess is NaN or outside [0, 10000].
    Shininess,
}

impl fmt::Display for MaterialError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MaterialError::Coefficient => "a material coefficient is NaN or outside [0, 1]",
            MaterialError::Shininess => "the shininess is NaN or outside [0, 10000]",
        })
    }
}

impl core::error::Error for MaterialError {}

/// Why a camera was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraError {
    /// The eye, the target or `up` is NaN or infinite.
    NotFinite,
    /// The eye is on the target: no view direction.
    EyeOnTarget,
    /// `up` is zero or parallel to the view direction.
    UpAlongView,
    /// The field of view is not inside (0, 180) degrees.
    FieldOfView,
    /// The depth range is not `0 < near < far`, both finite.
    DepthRange,
    /// The viewport is empty or wider or taller than 32767 pixels.
    Viewport,
}

impl fmt::Display for CameraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            CameraError::NotFinite => "camera: the eye, the target or up is NaN or infinite",
            CameraError::EyeOnTarget => "camera: the eye is on the target, so it looks nowhere",
            CameraError::UpAlongView => {
                "camera: up is zero or along the view direction, so the picture has no up"
            }
            CameraError::FieldOfView => "camera: the field of view is not inside (0, 180) degrees",
            CameraError::DepthRange => "camera: the depth range is not 0 < near < far, both finite",
            CameraError::Viewport => "camera: the viewport is empty or over 32767 pixels",
        })
    }
}

impl core::error::Error for CameraError {}

/// Which storage was too short.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    /// Vertices: packed positions, normals or lit nodes (`V`).
    Vertices,
    /// Triangles: the mesh, the edge map, bins or plans (`T`).
    Triangles,
    /// Edges: the midpoint cache (`E`).
    Edges,
    /// The scratch the edge map is built in (`3 T`).
    EdgeScratch,
    /// Row heads: one per target row.
    Rows,
    /// Frames of one object (`LAYERS`): one per layer.
    Layers,
    /// Frames of one draw (`OBJECTS`): one per object and layer.
    Frames,
    /// A second layer's surfaces: one per slot of the active list.
    LayerSurfaces,
    /// Strip buffers: a full row of the target.
    Strip,
}

impl fmt::Display for Storage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Storage::Vertices => "vertex storage (V)",
            Storage::Triangles => "triangle storage (T)",
            Storage::Edges => "edge storage (E)",
            Storage::EdgeScratch => "edge-map scratch (3 T)",
            Storage::Rows => "row heads (one per target row)",
            Storage::Layers => "layer storage (LAYERS)",
            Storage::Frames => "frame storage (OBJECTS)",
            Storage::LayerSurfaces => "layer surfaces (one per active slot)",
            Storage::Strip => "strip buffers (one full target row)",
        })
    }
}

/// Caller or owned storage is shorter than the mesh, the lights or the
/// target need.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StorageTooSmall {
    /// Which storage.
    pub storage: Storage,
    /// How many entries are needed.
    pub needs: usize,
    /// How many there are.
    pub has: usize,
}

impl StorageTooSmall {
    /// `Err` when `has < needs`.
    ///
    /// # Errors
    /// [`StorageTooSmall`] naming `storage` when `has < needs`.
    pub const fn check(storage: Storage, needs: usize, has: usize) -> Result<(), StorageTooSmall> {
        if has < needs {
            Err(StorageTooSmall {
                storage,
                needs,
                has,
            })
        } else {
            Ok(())
        }
    }
}

impl fmt::Display for StorageTooSmall {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} holds {}, {} are needed",
            self.storage, self.has, self.needs
        )
    }
}

impl core::error::Error for StorageTooSmall {}

/// Why a frame could not be prepared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameError {
    /// The lights: see [`LightError`].
    Light(LightError),
    /// The frame's storage: see [`StorageTooSmall`].
    Storage(StorageTooSmall),
    /// The object's placement is NaN or infinite, or its scale is not
    /// positive: it would stand nowhere.
    Placement,
}

/// What [`FrameError::Placement`] says.
const PLACEMENT: &str = "the object's placement is NaN or infinite, or its scale is not positive";

impl From<LightError> for FrameError {
    fn from(e: LightError) -> Self {
        FrameError::Light(e)
    }
}

impl From<StorageTooSmall> for FrameError {
    fn from(e: StorageTooSmall) -> Self {
        FrameError::Storage(e)
    }
}

impl fmt::Display for FrameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FrameError::Light(e) => e.fmt(f),
            FrameError::Storage(e) => e.fmt(f),
            FrameError::Placement => f.write_str(PLACEMENT),
        }
    }
}

impl core::error::Error for FrameError {}

/// Why a frame could not be drawn. `E` is the display's error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderError<E> {
    /// Render storage or strip buffers: see [`StorageTooSmall`].
    Storage(StorageTooSmall),
    /// Frames drawn onto one strip, or the layers of one frame, differ in
    /// size.
    MixedSizes,
    /// The display refused a write.
    Display(E),
}

impl<E> From<StorageTooSmall> for RenderError<E> {
    fn from(e: StorageTooSmall) -> Self {
        RenderError::Storage(e)
    }
}

impl<E: fmt::Debug> fmt::Display for RenderError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Storage(e) => e.fmt(f),
            RenderError::MixedSizes => f.write_str("frames drawn together differ in size"),
            RenderError::Display(e) => write!(f, "display error: {e:?}"),
        }
    }
}

impl<E: fmt::Debug> core::error::Error for RenderError<E> {}

/// Why a mesh, a light, a camera, a material or a frame was refused, or
/// a display failed. `E` is the display's error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Error<E = core::convert::Infallible> {
    /// The mesh: see [`MeshError`].
    Mesh(MeshError),
    /// The lights: see [`LightError`].
    Light(LightError),
    /// The material: see [`MaterialError`].
    Material(MaterialError),
    /// The camera: see [`CameraError`].
    Camera(CameraError),
    /// Owned or caller storage (a const generic too small): see
    /// [`StorageTooSmall`].
    Storage(StorageTooSmall),
    /// An object's placement: see [`FrameError::Placement`].
    Placement,
    /// The display, or the camera's viewport, is not the renderer's size.
    TargetSize {
        /// The renderer's width and height.
        expected: (u32, u32),
        /// The display's or the viewport's.
        found: (u32, u32),
    },
    /// Objects of one frame were projected for cameras of different
    /// sizes.
    MixedSizes,
    /// The display refused a write.
    Display(E),
}

impl<E> From<MeshError> for Error<E> {
    fn from(e: MeshError) -> Self {
        Error::Mesh(e)
    }
}

impl<E> From<LightError> for Error<E> {
    fn from(e: LightError) -> Self {
        Error::Light(e)
    }
}

impl<E> From<MaterialError> for Error<E> {
    fn from(e: MaterialError) -> Self {
        Error::Material(e)
    }
}

impl<E> From<CameraError> for Error<E> {
    fn from(e: CameraError) -> Self {
        Error::Camera(e)
    }
}

impl<E> From<StorageTooSmall> for Error<E> {
    fn from(e: StorageTooSmall) -> Self {
        Error::Storage(e)
    }
}

impl<E> From<FrameError> for Error<E> {
    fn from(e: FrameError) -> Self {
        match e {
            FrameError::Light(e) => Error::Light(e),
            FrameError::Storage(e) => Error::Storage(e),
            FrameError::Placement => Error::Placement,
        }
    }
}

impl<E> From<RenderError<E>> for Error<E> {
    fn from(e: RenderError<E>) -> Self {
        match e {
            RenderError::Storage(s) => Error::Storage(s),
            RenderError::MixedSizes => Error::MixedSizes,
            RenderError::Display(d) => Error::Display(d),
        }
    }
}

impl<E: fmt::Debug> fmt::Display for Error<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Mesh(e) => e.fmt(f),
            Error::Light(e) => e.fmt(f),
            Error::Material(e) => e.fmt(f),
            Error::Camera(e) => e.fmt(f),
            Error::Storage(e) => e.fmt(f),
            Error::Placement => f.write_str(PLACEMENT),
            Error::TargetSize { expected, found } => write!(
                f,
                "target is {}x{}, the renderer draws {}x{}",
                found.0, found.1, expected.0, expected.1
            ),
            Error::MixedSizes => f.write_str("objects of one frame differ in size"),
            Error::Display(e) => write!(f, "display error: {e:?}"),
        }
    }
}

impl<E: fmt::Debug> core::error::Error for Error<E> {}

#[cfg(test)]
mod tests {
    use super::*;

    /// A `core::fmt::Write` into a fixed buffer.
    struct Text {
        bytes: [u8; 128],
        len: usize,
    }

    impl fmt::Write for Text {
        fn write_str(&mut self, s: &str) -> fmt::Result {
            let end = self.len + s.len();
            self.bytes
                .get_mut(self.len..end)
                .ok_or(fmt::Error)?
                .copy_from_slice(s.as_bytes());
            self.len = end;
            Ok(())
        }
    }

    fn text(e: &impl fmt::Display) -> Text {
        let mut t = Text {
            bytes: [0; 128],
            len: 0,
        };
        fmt::write(&mut t, format_args!("{e}")).unwrap();
        t
    }

    fn says(e: &impl fmt::Display, part: &str) -> bool {
        let t = text(e);
        let s = core::str::from_utf8(&t.bytes[..t.len]).unwrap();
        s.contains(part)
    }

    #[test]
    fn messages_name_what_was_wrong() {
        let too_many = LightError::TooMany { lights: 3, max: 2 };
        assert!(says(&too_many, "at most 2"));
        let storage = StorageTooSmall::check(Storage::Edges, 30, 12).unwrap_err();
        assert!(says(&storage, "edge storage (E) holds 12, 30 are needed"));
        let index = MeshError::IndexOutOfRange {
            triangle: 7,
            index: 9,
            vertices: 4,
        };
        assert!(says(&Error::<()>::from(index), "triangle 7 names vertex 9"));
        assert!(StorageTooSmall::check(Storage::Edges, 12, 12).is_ok());
    }
}
