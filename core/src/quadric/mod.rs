//! The second-order intensity surface (2) and its six-node fit.
//!
//! Within one triangle the intensity is modelled by
//! `I(u, v) = A u^2 + B v^2 + C u v + D u + E v + F`, formula (2), where
//! `u, v` are whole pixels counted from a local origin pixel (the corner of
//! the triangle's clipped bounding box), so that `u = 0, v = 0` is the
//! centre of that pixel. Local coordinates keep every term small: for a
//! target of up to 8192 x 8192 pixels no coefficient times its monomial
//! leaves `i64`, and inside a triangle the terms stay near the intensity
//! range.
//!
//! The fit is the quadratic Lagrange (P2) element of docs/method.md section 2,
//! written out with integer edge functions: with `e_i` the edge function
//! opposite vertex `i` and `S = e_0 + e_1 + e_2` (twice the signed area),
//! `w_i = e_i / S` and
//!
//! `S^2 I = sum_i I_i (2 e_i^2 - S e_i) + 4 sum_{i<j} I_ij e_i e_j`.
//!
//! In integers the fit works in the frame of the triangle's corner 0
//! ([`FitFrame`]): every coefficient is an exact numerator over twice the
//! area (or its square), and one reciprocal per triangle turns each into a
//! multiply and a shift ([`fit`](Quadric::fit) derives it). No `i128`, no
//! division per coefficient.

mod eval;
mod fit;
mod frame;
mod plane;
mod surface;

pub use eval::{direct, horner};
pub use fit::NODE_LIMIT;
pub use frame::{FitFrame, EXACT_EXTENT};
pub use plane::{Plane, VALUE_LIMIT};
pub use surface::{FitError, Nodes, Quadric, WideQuadric, WIDE_EXTRA, WIDE_FRAC};
