//! The camera: view and projection in `f32` (glam, scalar maths, libm), a
//! viewport of `width x height` pixels.
//!
//! `f32` is used once per frame, to build the fixed-point
//! [`crate::projection::Projection`] that every vertex goes through.
//! glam's scalar path and libm give the same correctly rounded operations
//! on every target, so host and MCU build the same projection.

use glam::{Mat4, Vec3, Vec4};

/// A perspective camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    view: Mat4,
    view_proj: Mat4,
    near: f32,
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
    /// A camera at `eye` looking at `target`, `up` roughly up, vertical
    /// field of view `fov_y` radians, depth range `near..far`.
    #[must_use]
    #[allow(clippy::too_many_arguments)]
    pub fn look_at(
        eye: [f32; 3],
        target: [f32; 3],
        up: [f32; 3],
        fov_y: f32,
        near: f32,
        far: f32,
        width: u32,
        height: u32,
    ) -> Camera {
        let view = Mat4::look_at_rh(Vec3::from(eye), Vec3::from(target), Vec3::from(up));
        let aspect = width.max(1) as f32 / height.max(1) as f32;
        let proj = Mat4::perspective_rh(fov_y, aspect, near, far);
        Camera {
            view,
            view_proj: proj * view,
            near,
            width,
            height,
        }
    }

    /// The near plane's distance.
    #[must_use]
    pub const fn near(&self) -> f32 {
        self.near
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

    /// A world direction (normal or light) in the screen frame: x right,
    /// y down, z towards the viewer. Not normalised.
    #[must_use]
    pub fn direction_to_screen(&self, d: [f32; 3]) -> [f32; 3] {
        let v = self.view.transform_vector3(Vec3::from(d));
        [v.x, -v.y, v.z]
    }
}
