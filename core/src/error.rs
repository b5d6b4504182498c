//! One error for everything a drawing program calls: [`Error`], with a
//! conversion from each part's own error, so `?` works throughout.

use crate::camera::CameraError;
use crate::light::MaterialError;
use crate::mesh::SceneError;
use crate::render::RenderError;

/// Why a mesh, a camera, a material or a frame was refused, or a display
/// failed. `E` is the display's error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Error<E = core::convert::Infallible> {
    /// The mesh or the light: see [`SceneError`].
    Scene(SceneError),
    /// The material: see [`MaterialError`].
    Material(MaterialError),
    /// The camera: see [`CameraError`].
    Camera(CameraError),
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
    /// Owned storage is shorter than the mesh needs (a const generic is
    /// too small).
    StorageTooSmall,
    /// The display refused a write.
    Display(E),
}

impl<E> From<SceneError> for Error<E> {
    fn from(e: SceneError) -> Self {
        match e {
            SceneError::StorageTooSmall => Error::StorageTooSmall,
            other => Error::Scene(other),
        }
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

impl<E> From<RenderError<E>> for Error<E> {
    fn from(e: RenderError<E>) -> Self {
        match e {
            RenderError::BuffersTooSmall | RenderError::StorageTooSmall => Error::StorageTooSmall,
            RenderError::MixedSizes => Error::MixedSizes,
            RenderError::Display(d) => Error::Display(d),
        }
    }
}

impl<E: core::fmt::Debug> core::fmt::Display for Error<E> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Error::Scene(e) => write!(f, "mesh or light refused: {e:?}"),
            Error::Material(e) => write!(f, "material refused: {e:?}"),
            Error::Camera(e) => write!(f, "camera refused: {e:?}"),
            Error::TargetSize { expected, found } => write!(
                f,
                "target is {}x{}, the renderer draws {}x{}",
                found.0, found.1, expected.0, expected.1
            ),
            Error::MixedSizes => f.write_str("objects of one frame differ in size"),
            Error::StorageTooSmall => f.write_str("owned storage is smaller than the mesh needs"),
            Error::Display(e) => write!(f, "display error: {e:?}"),
        }
    }
}

impl<E: core::fmt::Debug> core::error::Error for Error<E> {}
