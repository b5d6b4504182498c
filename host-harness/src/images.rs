//! Pictures: renders as RGB, error heat maps, PNG bytes and data URIs.

use crate::render::Probe;
use image::{ImageEncoder, RgbImage};

/// An RGB image from rows of Rgb888 colours, background where `None`.
#[must_use]
pub fn rgb(width: u32, height: u32, pixels: &[[u8; 3]]) -> RgbImage {
    RgbImage::from_fn(width, height, |x, y| {
        image::Rgb(pixels[(y * width + x) as usize])
    })
}

/// Heat-map colour of an error in LSB: black 0, blue 0.5, green 1,
/// yellow 2, red 4 and above; gray where uncovered.
#[must_use]
pub fn heat(err: Option<f64>) -> [u8; 3] {
    let Some(e) = err else { return [40, 40, 40] };
    let stops: [(f64, [f64; 3]); 5] = [
        (0.0, [0.0, 0.0, 0.0]),
        (0.5, [30.0, 60.0, 255.0]),
        (1.0, [0.0, 200.0, 0.0]),
        (2.0, [255.0, 230.0, 0.0]),
        (4.0, [255.0, 0.0, 0.0]),
    ];
    for w in stops.windows(2) {
        let ((e0, c0), (e1, c1)) = (w[0], w[1]);
        if e <= e1 {
            let t = ((e - e0) / (e1 - e0)).clamp(0.0, 1.0);
            return [0, 1, 2].map(|k| (c0[k] + t * (c1[k] - c0[k])).round() as u8);
        }
    }
    [255, 0, 0]
}

/// The heat map of per-pixel errors.
#[must_use]
pub fn heat_map(width: u32, height: u32, errors: &[Option<f64>]) -> RgbImage {
    RgbImage::from_fn(width, height, |x, y| {
        image::Rgb(heat(errors[(y * width + x) as usize]))
    })
}

/// The probe as gray intensities (for the reference picture and tests).
#[must_use]
pub fn probe_gray(probe: &[Probe]) -> Vec<Option<u8>> {
    probe.iter().map(|p| p.map(|(i, _)| i.to_u8())).collect()
}

/// PNG bytes of an RGB image.
///
/// # Errors
/// The encoder's.
pub fn png_bytes(img: &RgbImage) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(&mut out)
        .write_image(
            img.as_raw(),
            img.width(),
            img.height(),
            image::ExtendedColorType::Rgb8,
        )
        .map_err(|e| e.to_string())?;
    Ok(out)
}

/// Standard base64 of `bytes`.
#[must_use]
pub fn base64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for (k, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            if k <= chunk.len() {
                s.push(T[((n >> shift) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc_4648_examples() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }
}
