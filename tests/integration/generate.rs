//! The synthetic frame is one closed manifold piece with every part present.

use lunette::generate::{generate_frame, FrameParams};
use lunette::mesh::{topology, write_glb};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn frame_is_closed_connected_and_labelled() {
    for temples in [false, true] {
        let frame = generate_frame(&FrameParams { resolution: 90, temples, ..Default::default() });
        let t = topology(&frame.mesh);
        assert_eq!((t.components, t.boundary_edges, t.nonmanifold_edges), (1, 0, 0), "temples {temples}");
        for label in 0..frame.names.len() as u32 {
            let n = frame.labels.iter().filter(|&&l| l == label).count();
            assert!(n > 50, "label {} has {n} faces", frame.names[label as usize]);
        }
        let volume: f64 = (0..frame.mesh.face_count())
            .map(|f| {
                let [a, b, c] = frame.mesh.corners(f);
                (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
            })
            .sum();
        assert!(volume > 0.0, "faces wind outward");
    }
}

#[test]
fn faces_grow_with_resolution() {
    let small = generate_frame(&FrameParams { resolution: 60, ..Default::default() }).mesh.face_count();
    let large = generate_frame(&FrameParams { resolution: 120, ..Default::default() }).mesh.face_count();
    assert!(large > 3 * small, "{small} → {large}");
}

#[test]
fn glb_round_trip_keeps_the_mesh() {
    let frame = generate_frame(&FrameParams { resolution: 60, ..Default::default() });
    let glb = write_glb(&frame.mesh, None);
    let back = crate::common::load("f.glb", &glb);
    assert_eq!(back.welded.mesh.face_count(), frame.mesh.face_count());
    assert_eq!(back.welded.mesh.vertex_count(), frame.mesh.vertex_count());
}

#[test]
fn labelled_glb_reads_back_with_one_primitive_per_label() {
    let frame = generate_frame(&FrameParams { resolution: 60, ..Default::default() });
    let names: Vec<lunette::mesh::ExportLabel> =
        frame.names.iter().map(|n| lunette::mesh::ExportLabel { name: n.clone(), color: [0.5, 0.2, 0.1] }).collect();
    let glb = write_glb(&frame.mesh, Some((&frame.labels, &names)));
    let json_len = u32::from_le_bytes([glb[12], glb[13], glb[14], glb[15]]) as usize;
    let json: serde_json::Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    assert_eq!(json["meshes"][0]["primitives"].as_array().unwrap().len(), frame.names.len());
    assert_eq!(json["materials"][1]["name"], "circle");
    let back = crate::common::load("labelled.glb", &glb);
    assert_eq!(back.welded.mesh.face_count(), frame.mesh.face_count());
}

#[test]
fn frames_in_pieces_read_back_piece_by_piece_in_their_face_order() {
    use lunette::generate::{generate_frame_in_pieces, PiecesStyle, PIECE_CLASSES};
    for style in PiecesStyle::ALL {
        let frame = generate_frame_in_pieces(style);
        let back = crate::common::load("f.glb", &lunette::mesh::write_glb_parts(&frame.mesh, &frame.parts));
        assert_eq!(back.parts, frame.parts, "{}", style.name());
        assert_eq!(back.input.face_count(), frame.mesh.face_count(), "{}", style.name());
        let moved = (0..frame.mesh.face_count())
            .flat_map(|f| back.input.corners(f).into_iter().zip(frame.mesh.corners(f)))
            .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max))
            .fold(0.0, f64::max);
        assert!(moved < 1e-6, "{}: a corner moved by {moved}", style.name());
        let t = topology(&back.welded.mesh);
        assert_eq!((t.components, t.boundary_edges, t.nonmanifold_edges), (frame.parts.len(), 0, 0), "{}", style.name());
        let width = lunette::mesh::BoundingBox::of(&frame.mesh.positions).map(|b| b.max[0] - b.min[0]).unwrap_or(0.0);
        assert!((0.11..0.15).contains(&width), "{} is {width} m wide", style.name());
        let lenses = frame.parts.iter().filter(|p| p.see_through).count();
        assert_eq!(lenses, if style == PiecesStyle::Browline { 0 } else { 2 }, "{}", style.name());
        for class in 0..PIECE_CLASSES.len() as u32 {
            let pads = class == 3 && style == PiecesStyle::Browline;
            assert_eq!(frame.classes.contains(&class), !pads, "{} {}", style.name(), PIECE_CLASSES[class as usize]);
        }
    }
}
