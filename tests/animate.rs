//! Animations: a full turn of the camera, one panel per method, as a GIF
//! that decodes to the frames written.

use image::AnimationDecoder;
use quadshade::mode::ShadingMode;
use quadshade_harness::animate::{self, Source};
use quadshade_harness::{scene_file, scenes};

#[test]
fn a_turn_has_its_frames_side_by_side_and_the_camera_moves() {
    let source = Source::File(scene_file::load("builtin:two-objects").unwrap());
    let modes = [ShadingMode::Gouraud, ShadingMode::ADAPTIVE];
    let frames = animate::frames(&source, &modes, (64, 48), 4).unwrap();
    assert_eq!(frames.len(), 4);
    assert!(frames.iter().all(|f| f.dimensions() == (2 * 64 + 4, 48)));
    // A quarter turn changes the picture; the two panels differ too.
    assert_ne!(frames[0], frames[1]);
    let panel =
        |f: &image::RgbaImage, x0: u32| image::imageops::crop_imm(f, x0, 0, 64, 48).to_image();
    assert_ne!(panel(&frames[0], 0), panel(&frames[0], 68));
    // Something is drawn in each panel.
    assert!(panel(&frames[0], 68).pixels().any(|p| p.0[0] > 100));

    let path = std::env::temp_dir().join(format!("quadshade-spin-{}.gif", std::process::id()));
    animate::write_gif(&path, frames, 50).unwrap();
    let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
    let decoded = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(decoded.len(), 4);
}

#[test]
fn a_built_in_scene_turns_and_bad_requests_are_refused() {
    let source = Source::Scene(scenes::built_in("torus").unwrap());
    let frames = animate::frames(&source, &[ShadingMode::Phong], (32, 32), 3).unwrap();
    assert_ne!(frames[0], frames[1]);
    assert!(animate::frames(&source, &[], (32, 32), 3).is_err());
    assert!(animate::frames(&source, &[ShadingMode::Phong], (32, 32), 0).is_err());
    let bad = std::path::Path::new("/no/such/dir/spin.gif");
    assert!(animate::write_gif(bad, Vec::new(), 50)
        .unwrap_err()
        .contains("/no/such/dir"));
}
