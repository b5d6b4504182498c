//! The camera: view and projection in `f32` (glam, scalar maths, libm), a
//! viewport of `width x height` pixels.
//!
//! `f32` is used once per frame, to build the fixed-point
//! [`crate::projection::Projection`] that every vertex goes through.
//! glam's scalar path and libm give the same correctly rounded operations
//! on every target, so host and MCU build the same projection.

use crate::error::CameraError;
use glam::{Mat4, Vec3, Vec4};

/// A perspective camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    view: Mat4,
    view_proj: Mat4,
    near: f32,
    far: f32,
    width: u32,
    height: u32,
}

/// A vertex in screen space: pixels (x right, y down) and the clip `w`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenVertex {
    /// x in pixels.
    pub x: f32,
    /// y in pixels.
    pub y: f32,
    /// Clip-space w (view depth); positive in front of the camera.
    pub w: f32,
}

impl Camera {
    /// The near plane's distance.
    #[must_use]
    pub const fn near(&self) -> f32 {
        self.near
    }

    /// The far plane's distance: triangles with a corner beyond it are
    /// not drawn.
    #[must_use]
    pub const fn far(&self) -> f32 {
        self.far
    }

    /// Row `i` of the view-projection matrix: clip coordinate `i` of a
    /// world point `p` is `row . (p, 1)`.
    #[must_use]
    pub fn clip_row(&self, i: usize) -> [f32; 4] {
        let c = self.view_proj.to_cols_array_2d();
        [c[0][i], c[1][i], c[2][i], c[3][i]]
    }

    /// The rotation from world directions to the screen frame (x right,
    /// y down, z towards the viewer): row `i` dotted with a direction gives
    /// its component `i`.
    #[must_use]
    pub fn screen_rotation(&self) -> [[f32; 3]; 3] {
        let c = self.view.to_cols_array_2d();
        let row = |i: usize, sign: f32| [sign * c[0][i], sign * c[1][i], sign * c[2][i]];
        [row(0, 1.0), row(1, -1.0), row(2, 1.0)]
    }

    /// Target width in pixels.
    #[must_use]
    pub const fn width(&self) -> u32 {
        self.width
    }

    /// Target height in pixels.
    #[must_use]
    pub const fn height(&self) -> u32 {
        self.height
    }

    /// Projects a world position; `None` behind the camera, on its plane,
    /// or for non-finite input.
    #[must_use]
    pub fn project(&self, p: [f32; 3]) -> Option<ScreenVertex> {
        let c = self.view_proj * Vec4::new(p[0], p[1], p[2], 1.0);
        if c.w.is_nan() || c.w <= 1e-6 || !c.x.is_finite() || !c.y.is_finite() {
            return None;
        }
        let (nx, ny) = (c.x / c.w, c.y / c.w);
        Some(ScreenVertex {
            x: (nx + 1.0) * 0.5 * self.width as f32,
            y: (1.0 - ny) * 0.5 * self.height as f32,
            w: c.w,
        })
    }

    /// The view depth of a world point: its distance in front of the
    /// camera along the view direction (clip `w`).
    #[must_use]
    pub fn view_depth(&self, p: [f32; 3]) -> f32 {
        let r = self.clip_row(3);
        r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + r[3]
    }

    /// A world direction (normal or light) in the screen frame: x right,
    /// y down, z towards the viewer. Not normalised.
    #[must_use]
    pub fn direction_to_screen(&self, d: [f32; 3]) -> [f32; 3] {
        let v = self.view.transform_vector3(Vec3::from(d));
        [v.x, -v.y, v.z]
    }
}

/// Builds a [`Camera`] by named parts.
///
/// ```
/// use quadshade::camera::Camera;
/// use quadshade::error::CameraError;
/// let camera = Camera::builder()
///     .eye([0.0, 0.9, 3.4])
///     .target([0.0, 0.0, 0.0])
///     .fov_y_deg(40.0)
///     .viewport(240, 240)
///     .build()
///     .unwrap();
/// assert_eq!((camera.width(), camera.height()), (240, 240));
/// assert_eq!(Camera::builder().fov_y_deg(180.0).build(), Err(CameraError::FieldOfView));
/// ```
///
/// Its fields are what firmware generates as a constant and builds on its
/// own target; [`CameraBuilder::build`] checks them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraBuilder {
    /// Where the camera is.
    pub eye: [f32; 3],
    /// The point it looks at.
    pub target: [f32; 3],
    /// Roughly up.
    pub up: [f32; 3],
    /// The vertical field of view, radians.
    pub fov_y: f32,
    /// The near plane's distance.
    pub near: f32,
    /// The far plane's distance.
    pub far: f32,
    /// The target's width in pixels.
    pub width: u32,
    /// The target's height in pixels.
    pub height: u32,
}

impl Camera {
    /// A builder: by default at `(0, 0, 3)` looking at the origin, y up,
    /// 45 degrees, depth `0.1 .. 100`, 240 x 240 pixels.
    #[must_use]
    pub const fn builder() -> CameraBuilder {
        CameraBuilder {
            eye: [0.0, 0.0, 3.0],
            target: [0.0; 3],
            up: [0.0, 1.0, 0.0],
            fov_y: 45.0 * (core::f32::consts::PI / 180.0),
            near: 0.1,
            far: 100.0,
            width: 240,
            height: 240,
        }
    }
}

impl CameraBuilder {
    /// Where the camera is.
    #[must_use]
    pub const fn eye(self, eye: [f32; 3]) -> Self {
        CameraBuilder { eye, ..self }
    }

    /// The point it looks at.
    #[must_use]
    pub const fn target(self, target: [f32; 3]) -> Self {
        CameraBuilder { target, ..self }
    }

    /// Roughly up.
    #[must_use]
    pub const fn up(self, up: [f32; 3]) -> Self {
        CameraBuilder { up, ..self }
    }

    /// The vertical field of view in degrees.
    #[must_use]
    pub const fn fov_y_deg(self, fov_y_deg: f32) -> Self {
        self.fov_y(fov_y_deg * (core::f32::consts::PI / 180.0))
    }

    /// The vertical field of view in radians.
    #[must_use]
    pub const fn fov_y(self, fov_y: f32) -> Self {
        CameraBuilder { fov_y, ..self }
    }

    /// The depth range, distances along the view direction: triangles
    /// are clipped at the near plane, and a triangle with a corner beyond
    /// the far plane is not drawn (counted in
    /// [`crate::render::RenderStats::beyond_far`]).
    #[must_use]
    pub const fn depth_range(self, near: f32, far: f32) -> Self {
        CameraBuilder { near, far, ..self }
    }

    /// The target's size in pixels.
    #[must_use]
    pub const fn viewport(self, width: u32, height: u32) -> Self {
        CameraBuilder {
            width,
            height,
            ..self
        }
    }

    /// The camera.
    ///
    /// # Errors
    /// A [`CameraError`] naming the part that is out of range.
    pub fn build(self) -> Result<Camera, CameraError> {
        let finite = |v: [f32; 3]| v.iter().all(|c| c.is_finite());
        let (eye, target, up) = (
            Vec3::from(self.eye),
            Vec3::from(self.target),
            Vec3::from(self.up),
        );
        let forward = target - eye;
        if !(finite(self.eye) && finite(self.target) && finite(self.up)) {
            return Err(CameraError::NotFinite);
        }
        if forward.length_squared() <= f32::MIN_POSITIVE {
            return Err(CameraError::EyeOnTarget);
        }
        if forward.cross(up).length_squared()
            <= 1e-12 * forward.length_squared() * up.length_squared()
        {
            return Err(CameraError::UpAlongView);
        }
        if !(self.fov_y > 0.0 && self.fov_y < core::f32::consts::PI) {
            return Err(CameraError::FieldOfView);
        }
        if !(self.near > 0.0 && self.near < self.far && self.far.is_finite()) {
            return Err(CameraError::DepthRange);
        }
        if !(1..=32767).contains(&self.width) || !(1..=32767).contains(&self.height) {
            return Err(CameraError::Viewport);
        }
        let view = Mat4::look_at_rh(eye, target, up);
        let aspect = self.width as f32 / self.height as f32;
        let proj = Mat4::perspective_rh(self.fov_y, aspect, self.near, self.far);
        Ok(Camera {
            view,
            view_proj: proj * view,
            near: self.near,
            far: self.far,
            width: self.width,
            height: self.height,
        })
    }
}
