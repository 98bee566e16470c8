//! Seeded segmentation against human segmentations and the generator's truth.

use crate::common::{load, psb_off, shared};
use lunette::generate::{generate_frame, FrameParams};
use lunette::learn::{Mlp, MlpOptions};
use lunette::mesh::{load_mesh, write_glb, NoFiles};
use lunette::evaluate::{area_accuracy, matched_agreement, simulate_seeds};
use lunette::segment::{argmax, crease_distance, crease_distance_within, face_graph, label_regions, label_part_fragments, label_unreached, CreaseSteps, PieceStructure, FaceEdge, FaceGraph, Method, Seed, SegmentError, Seeds, Segmenter};
use lunette::spectral::EigsOptions;
use nalgebra::DMatrix;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn segmenter(mesh: lunette::mesh::LoadedMesh) -> Segmenter {
    Segmenter::with_spectrum(mesh, &EigsOptions::default(), &mut |_| true).unwrap()
}

fn truth_of(text: &[u8]) -> Vec<u32> {
    String::from_utf8_lossy(text).split_whitespace().map(|t| t.parse().unwrap()).collect()
}

fn score(s: &Segmenter, truth: &[u32], per: usize, border: usize, method: Method) -> f64 {
    let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, truth, per, border);
    let classes = *truth.iter().max().unwrap() as usize + 1;
    area_accuracy(&s.segment(&seeds, classes, method).unwrap(), truth, &s.areas)
}

#[test]
fn human_segmentations_are_recovered_from_seeds() {
    let cases: [(u32, &[u8]); 3] = [
        (41, shared!("psb-glasses/seg/41/41_0.seg")),
        (45, shared!("psb-glasses/seg/45/45_0.seg")),
        (48, shared!("psb-glasses/seg/48/48_0.seg")),
    ];
    for (id, seg) in cases {
        let s = segmenter(load(&format!("{id}.off"), psb_off(id)));
        let truth = truth_of(seg);
        let default = score(&s, &truth, 10, 3, Method::Default);
        let walk = score(&s, &truth, 10, 3, Method::RandomWalk);
        let report = score(&s, &truth, 10, 3, Method::Report);
        // Measured 0.9981, 0.9992, 0.9984 (random walk 0.9876, 0.9880, 0.9811).
        assert!(default >= 0.99, "{id}: default {default}");
        assert!(default > walk, "{id}: default {default} below random walk {walk}");
        assert!(report > 0.85, "{id}: report {report}");
    }
}

#[test]
fn generated_frame_labels_are_recovered() {
    let frame = generate_frame(&FrameParams { resolution: 150, ..Default::default() });
    let mesh = load_mesh("frame.glb", &write_glb(&frame.mesh, None), &NoFiles, Default::default()).unwrap();
    assert_eq!(mesh.welded.mesh.face_count(), frame.mesh.face_count());
    let s = segmenter(mesh);
    // The generator's borders sit on smooth blends, not creases (measured: default 0.9958,
    // crease walk 0.9940).
    let walk = score(&s, &frame.labels, 10, 3, Method::CreaseWalk);
    assert!(walk >= 0.99, "generator truth recovered at {walk} by the crease walk");
    let default = score(&s, &frame.labels, 10, 3, Method::Default);
    assert!(default >= 0.99, "generator truth recovered at {default} by the default");
}

#[test]
fn segmentation_is_deterministic() {
    let s = segmenter(load("46.off", psb_off(46)));
    let truth = truth_of(shared!("psb-glasses/seg/46/46_0.seg"));
    let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, 3, 1);
    let classes = *truth.iter().max().unwrap() as usize + 1;
    for method in Method::ALL {
        assert_eq!(s.segment(&seeds, classes, method).unwrap(), s.segment(&seeds, classes, method).unwrap());
    }
}

#[test]
fn mlp_gradients_match_finite_differences() {
    let x = DMatrix::from_fn(7, 4, |r, c| ((r * 5 + c * 3) % 7) as f64 / 7.0 - 0.4);
    let y = [0u32, 1, 2, 1, 0, 2, 2];
    let model = Mlp::train(&x, &y, 3, &MlpOptions { hidden: 6, steps: 5, ..Default::default() });
    let xs = DMatrix::from_fn(7, 4, |r, c| (x[(r, c)] - model.mean[c]) * model.scale[c]);
    let g = model.gradients(&xs, &y, 1e-3);
    let loss_at = |perturb: &dyn Fn(&mut Mlp)| {
        let mut m = model.clone();
        perturb(&mut m);
        m.gradients(&xs, &y, 1e-3).loss
    };
    let h = 1e-6;
    for (i, j) in [(0, 0), (2, 3), (3, 5)] {
        let numeric = (loss_at(&|m| m.w1[(i, j)] += h) - loss_at(&|m| m.w1[(i, j)] -= h)) / (2.0 * h);
        assert!((numeric - g.w1[(i, j)]).abs() < 1e-6, "w1[{i},{j}]: {numeric} vs {}", g.w1[(i, j)]);
    }
    for (i, j) in [(0, 0), (5, 2)] {
        let numeric = (loss_at(&|m| m.w2[(i, j)] += h) - loss_at(&|m| m.w2[(i, j)] -= h)) / (2.0 * h);
        assert!((numeric - g.w2[(i, j)]).abs() < 1e-6, "w2[{i},{j}]: {numeric} vs {}", g.w2[(i, j)]);
    }
}

#[test]
fn bad_seeds_get_typed_errors() {
    let clean = vec![Some(0), None, Some(1)];
    let seeds = |labels: usize, list: &[(usize, usize)]| Seeds {
        labels: (0..labels).map(|i| format!("l{i}")).collect(),
        seeds: list.iter().map(|&(face, label)| Seed { face, label }).collect(),
    };
    assert!(matches!(seeds(2, &[(9, 0)]).resolve(&clean), Err(SegmentError::NoSuchFace { face: 9, .. })));
    assert!(matches!(seeds(2, &[(1, 0)]).resolve(&clean), Err(SegmentError::DroppedFace { face: 1, .. })));
    assert!(matches!(seeds(2, &[(0, 5)]).resolve(&clean), Err(SegmentError::NoSuchLabel { label: 5, .. })));
    assert!(matches!(seeds(65, &[(0, 0)]).resolve(&clean), Err(SegmentError::LabelCount(65))));
    assert!(matches!(seeds(2, &[]).resolve(&clean), Err(SegmentError::NoSeeds)));
    assert_eq!(seeds(2, &[(2, 1)]).resolve(&clean).unwrap(), vec![(1, 1)]);
    assert!(Seeds::from_json("{\"labels\": 3}").is_err());
    let round = seeds(3, &[(0, 2)]);
    assert_eq!(Seeds::from_json(&round.to_json()).unwrap(), round);
}

#[test]
fn crease_distances_are_shortest_paths() {
    let frame = generate_frame(&FrameParams { resolution: 40, ..Default::default() });
    let mesh = load_mesh("frame.glb", &write_glb(&frame.mesh, None), &NoFiles, Default::default()).unwrap();
    let graph = face_graph(&mesh, &lunette::segment::file_parts(&mesh), 0.02);
    let detour = 0.05;
    let sources = [0, graph.neighbours.len() / 2];
    let d = crease_distance(&CreaseSteps::new(&graph, detour), &sources);
    let step = |f: usize, g: usize, w: f64| {
        let (a, b) = (graph.centroids[f], graph.centroids[g]);
        ((0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>()).sqrt() + detour * -w.ln()
    };
    // Bellman's conditions: no edge shortens a distance, and every face but the sources is
    // reached through some neighbour exactly.
    for (f, across) in graph.neighbours.iter().enumerate() {
        assert!(across.iter().all(|&(g, w)| d[f] <= d[g as usize] + step(g as usize, f, w) + 1e-9), "face {f}");
        let reached = across.iter().any(|&(g, w)| (d[f] - d[g as usize] - step(g as usize, f, w)).abs() < 1e-9);
        assert!(sources.contains(&f) || !d[f].is_finite() || reached, "face {f} at {} reached by no neighbour", d[f]);
    }
    assert!(sources.iter().all(|&s| d[s] == 0.0));
    assert!(d.iter().filter(|x| x.is_finite()).count() > graph.neighbours.len() / 2);
    // Within a limit: the same distances below it, infinite at and beyond it.
    let mut sorted: Vec<f64> = d.iter().copied().filter(|x| x.is_finite()).collect();
    sorted.sort_by(f64::total_cmp);
    let limit = sorted[sorted.len() / 3];
    let near = crease_distance_within(&CreaseSteps::new(&graph, detour), &sources, limit);
    assert!(d.iter().zip(&near).all(|(&a, &b)| if a < limit { a == b } else { b == f64::INFINITY }));
    assert!(near.iter().filter(|x| x.is_finite()).count() >= sorted.len() / 3);
}

#[test]
fn regions_of_equal_label_are_numbered_in_the_order_of_their_first_face() {
    // Face 0 meets face 2 only through face 5, and face 1 meets face 4 through 3 where 4's
    // label differs: three regions, {0, 2, 5}, {1, 3}, {4}.
    let links = [(0, 5), (2, 5), (1, 3), (3, 4), (4, 5)];
    let mut neighbours = vec![Vec::new(); 6];
    for &(f, g) in &links {
        neighbours[f].push((g as u32, 1.0));
        neighbours[g].push((f as u32, 1.0));
    }
    let graph = FaceGraph { neighbours, edges: Vec::new(), centroids: vec![[0.0; 3]; 6] };
    assert_eq!(label_regions(&graph, &[7, 1, 7, 1, 2, 7]), (vec![0, 1, 0, 1, 2, 0], 3));
    assert_eq!(label_regions(&graph, &[3; 6]), (vec![0; 6], 1));
    assert_eq!(label_regions(&graph, &[0, 1, 2, 3, 4, 5]), ((0..6).collect(), 6));
}

#[test]
fn matched_agreement_ignores_label_ids() {
    let areas = [1.0, 1.0, 2.0, 4.0];
    // The same partition under other ids agrees everywhere.
    assert!((matched_agreement(&[0, 0, 1, 2], &[2, 2, 0, 1], &areas) - 1.0).abs() < 1e-9);
    // One label split in two: the larger half is matched, the other half disagrees (1 of 8).
    assert!((matched_agreement(&[0, 1, 2, 3], &[0, 0, 1, 2], &areas) - 7.0 / 8.0).abs() < 1e-9);
    assert!((matched_agreement(&[0, 0, 1, 2], &[0, 1, 2, 3], &areas) - 7.0 / 8.0).abs() < 1e-9);
    // One-to-one: two labels may not both take the same one (best is 4 + 2 of 8 here).
    assert!((matched_agreement(&[0, 0, 0, 1], &[0, 0, 1, 1], &areas) - 6.0 / 8.0).abs() < 1e-9);
}

/// A frame of `real-frames/` (glTF, its buffer, its hand-made truth: temple, front, lens, nose
/// pad, hardware) prepared, with the truth per welded face.
fn real_frame(gltf: &[u8], bin: &[u8], truth: &[u8]) -> (Segmenter, Vec<u32>) {
    let files = lunette::mesh::FileMap(vec![("scene.bin".into(), bin.to_vec())]);
    let mesh = load_mesh("scene.gltf", gltf, &files, Default::default()).unwrap();
    let s = segmenter(mesh);
    let per_input = truth_of(truth);
    let truth = s.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    (s, truth)
}

/// The 15-piece plastic sunglasses.
fn plastic_sunglasses() -> (Segmenter, Vec<u32>) {
    real_frame(shared!("real-frames/plastic-sunglasses/scene.gltf"), shared!("real-frames/plastic-sunglasses/scene.bin"), shared!("real-frames/plastic-sunglasses/truth.seg"))
}

#[test]
fn real_frames_in_many_pieces_are_recovered_from_seeds() {
    let frames = [
        ("eyeglasses", real_frame(shared!("real-frames/eyeglasses/scene.gltf"), shared!("real-frames/eyeglasses/scene.bin"), shared!("real-frames/eyeglasses/truth.seg"))),
        ("plastic sunglasses", plastic_sunglasses()),
        ("sport-b307", real_frame(shared!("real-frames/sport-b307/scene.gltf"), shared!("real-frames/sport-b307/scene.bin"), shared!("real-frames/sport-b307/truth.seg"))),
    ];
    let (mut ten_sum, mut three_sum) = (0.0, 0.0);
    for (name, (s, truth)) in &frames {
        assert!(s.mesh.topology.components >= 10, "{name}: {} pieces", s.mesh.topology.components);
        let (ten, three) = (score(s, truth, 10, 3, Method::Default), score(s, truth, 3, 1, Method::Default));
        eprintln!("{name}: {ten:.4} / {three:.4}");
        // sport-b307's lens is welded to its front: the file's parts, not a crease, divide them,
        // and its rim's inner lip, joined to the rim at vertices only, stays with its part.
        assert!(ten >= 0.99 && three >= 0.96, "{name}: {ten} / {three}");
        (ten_sum, three_sum) = (ten_sum + ten, three_sum + three);
    }
    let (ten, three) = (ten_sum / 3.0, three_sum / 3.0);
    // At 10 seeds sport-b307's lens spilled onto a ring of its front's part (0.972; mean 0.9907).
    assert!(ten >= 0.995 && three >= 0.99, "mean {ten} / {three}");
    // The same frames as an STL export holds them, one part: the lenses found by shape stand
    // for the parts (sport-b307 was 0.941 / 0.934, its rim's lip taken by the lens).
    for (name, (s, truth)) in &frames {
        let s = Segmenter::new(lunette::evaluate::without_structure(s.mesh.clone()), &EigsOptions::default());
        let (ten, three) = (score(&s, truth, 10, 3, Method::Default), score(&s, truth, 3, 1, Method::Default));
        // At 20 seeds the front's border seeds carried it into sport-b307's lens (0.926); the
        // part rule that held it to 0.993 went with the click protocol (0.985 without it,
        // docs/segmentation.md, "Every click helps").
        let twenty = score(&s, truth, 20, 5, Method::Default);
        eprintln!("{name}, one part: {ten:.4} / {three:.4}, 20 seeds {twenty:.4}");
        assert!(ten >= 0.99 && three >= 0.98 && twenty >= 0.98, "{name}, one part: {ten} / {three} / {twenty}");
    }
}

/// A row of `count` faces, each joined to the next.
fn row_graph(count: u32) -> FaceGraph {
    let neighbours = (0..count).map(|i: u32| [i.checked_sub(1), (i + 1 < count).then_some(i + 1)].into_iter().flatten().map(|g| (g, 1.0)).collect()).collect();
    let edges = (0..count - 1).map(|i| FaceEdge { faces: [i, i + 1], length: 1.0 }).collect();
    FaceGraph { neighbours, edges, centroids: (0..count).map(|i| [i as f64, 0.0, 0.0]).collect() }
}

#[test]
fn a_fragment_of_a_part_reached_only_across_its_border_keeps_its_parts_label() {
    // Faces 0–5 in a row; part 0 is faces 0–2 and 5, part 1 faces 3–4. Face 5 is joined only
    // to part 1's face 4, so the walk gives it part 1's label; it holds no seed.
    let graph = row_graph(6);
    let part = [0, 0, 0, 1, 1, 0];
    let mut labels = vec![0, 0, 0, 1, 1, 1];
    label_part_fragments(&graph, &part, &[1.0; 6], &[(0, 0), (3, 1)], &mut labels);
    assert_eq!(labels, vec![0, 0, 0, 1, 1, 0]);
    // A seed on it, or a label its part's seeded fragments hold, keeps what the walk gave.
    let mut seeded = vec![0, 0, 0, 1, 1, 1];
    label_part_fragments(&graph, &part, &[1.0; 6], &[(0, 0), (3, 1), (5, 1)], &mut seeded);
    assert_eq!(seeded, vec![0, 0, 0, 1, 1, 1]);
    let mut held = vec![0, 1, 0, 1, 1, 1];
    label_part_fragments(&graph, &part, &[1.0; 6], &[(0, 0), (1, 1), (3, 1)], &mut held);
    assert_eq!(held, vec![0, 1, 0, 1, 1, 1]);
}

#[test]
fn a_piece_no_seed_reaches_takes_one_label() {
    // At 3 seeds per part, none lands on one of sport-b307's temples: its faces took the label
    // of their nearest labelled faces, front near the hinge and temple beyond (a third front).
    let (s, truth) = real_frame(shared!("real-frames/sport-b307/scene.gltf"), shared!("real-frames/sport-b307/scene.bin"), shared!("real-frames/sport-b307/truth.seg"));
    let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, 3, 1);
    let labels = s.segment(&seeds, 5, Method::Default).unwrap();
    let piece = s.mesh.face_pieces();
    let seeded: std::collections::BTreeSet<usize> = seeds.iter().map(|&(f, _)| piece[f]).collect();
    let temple_pieces: std::collections::BTreeSet<usize> = (0..truth.len()).filter(|&f| truth[f] == 0).map(|f| piece[f]).collect();
    let unseeded_temple = temple_pieces.iter().copied().find(|k| !seeded.contains(k) && (0..truth.len()).filter(|&f| piece[f] == *k).map(|f| s.areas[f]).sum::<f64>() > 0.1 * s.areas.iter().sum::<f64>());
    let k = unseeded_temple.expect("a temple with no seed");
    let taken: std::collections::BTreeSet<u32> = (0..truth.len()).filter(|&f| piece[f] == k).map(|f| labels[f]).collect();
    assert_eq!(taken, [0].into(), "the temple no seed reached is one part, a temple");
}

#[test]
fn a_temple_seeded_on_one_side_only_labels_its_mirror_image() {
    // One click per part: the plastic sunglasses' other temple, a piece no walk reaches, took
    // its nearest labelled faces' label, the front's at the hinge (0.17 of the surface).
    let (s, truth) = plastic_sunglasses();
    for s in [Segmenter::new(s.mesh.clone(), &EigsOptions::default()), Segmenter::new(lunette::evaluate::without_structure(s.mesh.clone()), &EigsOptions::default())] {
        let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, 1, 0);
        let labels = s.segment(&seeds, 5, Method::Default).unwrap();
        let temple: f64 = (0..truth.len()).filter(|&f| truth[f] == 0).map(|f| s.areas[f]).sum();
        let right: f64 = (0..truth.len()).filter(|&f| truth[f] == 0 && labels[f] == 0).map(|f| s.areas[f]).sum();
        assert!(right / temple > 0.99, "{} parts: {:.4} of the temples' area is temple", s.mesh.parts.len(), right / temple);
    }
}

#[test]
fn a_click_on_one_side_labels_the_unclicked_mirror_piece_and_a_click_there_wins() {
    // One click per part on sport-b307: the temple on the side no click was on, welded to the
    // front at its hinge, is reached from the front and took its label (0.836 of the surface).
    let (s, truth) = real_frame(shared!("real-frames/sport-b307/scene.gltf"), shared!("real-frames/sport-b307/scene.bin"), shared!("real-frames/sport-b307/truth.seg"));
    let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, 1, 0);
    let labels = s.segment(&seeds, 5, Method::Default).unwrap();
    let accuracy = area_accuracy(&labels, &truth, &s.areas);
    assert!(accuracy >= 0.95, "one click per part: {accuracy:.4}");
    // A click of another label on a piece its mirror image's click reached: the user's wins.
    let piece = s.mesh.face_pieces();
    let seeded: std::collections::BTreeSet<usize> = seeds.iter().map(|&(f, _)| piece[f]).collect();
    let total: f64 = s.areas.iter().sum();
    let area_of = |k: usize| (0..piece.len()).filter(|&f| piece[f] == k).map(|f| s.areas[f]).sum::<f64>();
    let k = (0..s.mesh.topology.components).find(|&k| !seeded.contains(&k) && area_of(k) > 0.1 * total && (0..piece.len()).any(|f| piece[f] == k && truth[f] == 0)).expect("an unclicked temple");
    let face = (0..piece.len()).find(|&f| piece[f] == k).unwrap();
    let mut clicked = seeds.clone();
    clicked.push((face, 3));
    let labels = s.segment(&clicked, 5, Method::Default).unwrap();
    let kept = (0..piece.len()).filter(|&f| piece[f] == k && labels[f] == 3).map(|f| s.areas[f]).sum::<f64>() / area_of(k);
    assert!(kept > 0.9, "{kept:.3} of the clicked piece kept the click's label");
}

#[test]
fn a_piece_no_seed_reaches_takes_the_nearest_labelled_piece() {
    let (s, truth) = plastic_sunglasses();
    // Seeds on everything but the hardware (label 4): its pieces must not take a label by
    // accident, but the label of the piece they sit in or on.
    let seeds: Vec<(usize, u32)> = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, 10, 3).into_iter().filter(|x| x.1 != 4).collect();
    let labels = s.segment(&seeds, 4, Method::Default).unwrap();
    let tree = lunette::mesh::PointIndex::new(&(0..truth.len()).filter(|&f| truth[f] != 4).map(|f| s.graph.centroids[f]).collect::<Vec<_>>());
    let others: Vec<usize> = (0..truth.len()).filter(|&f| truth[f] != 4).collect();
    let hardware: Vec<usize> = (0..truth.len()).filter(|&f| truth[f] == 4).collect();
    let area = |faces: &mut dyn Iterator<Item = usize>| faces.map(|f| s.areas[f]).sum::<f64>();
    let agree = area(&mut hardware.iter().copied().filter(|&f| labels[f] == labels[others[tree.nearest(s.graph.centroids[f])]]));
    let share = agree / area(&mut hardware.iter().copied());
    eprintln!("hardware area labelled as the nearest other part: {share:.3}");
    // Without the nearest-piece rule none of it did (0.0): unreached faces took label 0.
    assert!(share >= 0.75, "{share} of the hardware's area took the nearest labelled part's label");
}

#[test]
fn twenty_labels_are_segmented() {
    let s = segmenter(load("41.off", psb_off(41)));
    // 20 bands along the frame's width, as a human segmentation of a finer object might have.
    let xs: Vec<f64> = s.graph.centroids.iter().map(|c| c[0]).collect();
    let (lo, hi) = xs.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let truth: Vec<u32> = xs.iter().map(|&x| (((x - lo) / (hi - lo) * 20.0) as u32).min(19)).collect();
    let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, 3, 1);
    let labels = s.segment(&seeds, 20, Method::Default).unwrap();
    let present: std::collections::BTreeSet<u32> = labels.iter().copied().collect();
    assert_eq!(present.len(), 20);
    let json = |n: usize| format!(r#"{{"labels": [{}], "seeds": [{{"face": 0, "label": 0}}]}}"#, (0..n).map(|i| format!("\"part{i}\"")).collect::<Vec<_>>().join(","));
    let faces = vec![Some(0u32); 4];
    assert!(Seeds::from_json(&json(64)).unwrap().resolve(&faces).is_ok());
    assert_eq!(Seeds::from_json(&json(65)).unwrap().resolve(&faces).unwrap_err(), SegmentError::LabelCount(65));
}

#[test]
fn the_default_method_needs_no_spectrum_and_labels_as_with_one() {
    let truth = truth_of(shared!("psb-glasses/seg/45/45_0.seg"));
    let lazy = Segmenter::new(load("45.off", psb_off(45)), &EigsOptions::default());
    let eager = segmenter(load("45.off", psb_off(45)));
    let seeds = simulate_seeds(&lazy.mesh.welded.mesh, &lazy.graph, &truth, 10, 3);
    let classes = *truth.iter().max().unwrap() as usize + 1;
    for method in [Method::Default, Method::CreaseWalk, Method::RandomWalk] {
        assert_eq!(lazy.segment(&seeds, classes, method).unwrap(), eager.segment(&seeds, classes, method).unwrap(), "{method:?}");
    }
    assert!(!lazy.has_spectrum(), "only the report's method reads the spectrum");
    assert_eq!(lazy.segment(&seeds, classes, Method::Report).unwrap(), eager.segment(&seeds, classes, Method::Report).unwrap());
    assert!(lazy.has_spectrum());
}

#[test]
fn a_spectrum_from_elsewhere_is_used_if_it_fits() {
    let mesh = || load("41.off", psb_off(41));
    let computed = segmenter(mesh());
    let given = Segmenter::new(mesh(), &EigsOptions::default());
    let eigen = computed.spectrum().unwrap().clone();
    let mut short = eigen.clone();
    short.vectors = short.vectors.rows(0, 10).into_owned();
    let refused = given.set_spectrum(short).unwrap_err();
    assert!(matches!(refused, SegmentError::SpectrumShape { rows: 10, .. }), "{refused}");
    given.set_spectrum(eigen.clone()).unwrap();
    assert_eq!(given.spectrum().unwrap().values, eigen.values);
    assert_eq!(given.set_spectrum(eigen), Err(SegmentError::SpectrumSet));
}

/// The cut found costs what the cheapest of all 2^n cuts costs, on small random networks.
#[test]
fn min_cut_matches_brute_force() {
    use rand_core::{Rng, SeedableRng};
    let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
    let mut unit = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    for trial in 0..400 {
        let n = 2 + trial % 9;
        let edges: Vec<(usize, usize, f64, f64)> = (0..2 * n + trial % 7)
            .map(|_| ((unit() * n as f64) as usize, (unit() * n as f64) as usize, unit(), unit()))
            .filter(|e| e.0 != e.1)
            .collect();
        let terminals: Vec<(f64, f64)> = (0..n).map(|_| (unit(), unit())).collect();
        let cost = |source_side: &dyn Fn(usize) -> bool| {
            let mut c = 0.0;
            for &(a, b, ab, ba) in &edges {
                c += match (source_side(a), source_side(b)) { (true, false) => ab, (false, true) => ba, _ => 0.0 };
            }
            for (v, &(s, t)) in terminals.iter().enumerate() {
                c += if source_side(v) { t } else { s };
            }
            c
        };
        let best = (0..1u32 << n).map(|m| cost(&|v| m >> v & 1 == 1)).fold(f64::INFINITY, f64::min);
        let mut net = lunette::segment::FlowNetwork::new(n);
        edges.iter().for_each(|&(a, b, ab, ba)| net.add_edge(a, b, ab, ba));
        terminals.iter().enumerate().for_each(|(v, &(s, t))| net.add_terminal(v, s, t));
        let side = net.min_cut();
        assert!((cost(&|v| side[v]) - best).abs() < 1e-9, "{} vs {best}", cost(&|v| side[v]));
    }
}

#[test]
fn faces_no_walk_reached_take_the_label_across_the_surface_then_the_nearest_piece() {
    // Faces 0–1–2 in a row (the walk reached 0 and 2, not 1, which lies nearer to 2's centroid
    // but is joined to 0 only), and face 3, a piece of its own beside face 2.
    let centroids = vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.5, 0.0, 0.0], [2.6, 1.0, 0.0]];
    let neighbours = vec![vec![(1, 1.0)], vec![(0, 1.0)], vec![], vec![]];
    let graph = FaceGraph { neighbours, edges: Vec::new(), centroids };
    let mut p = DMatrix::from_row_slice(4, 2, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    let walked = p.clone();
    let structure = |mirrors: Vec<Option<usize>>, lenses: Vec<bool>| move || PieceStructure { pieces: vec![0, 0, 1, 2], mirrors, lenses, lenses_apart: false };
    assert_eq!(label_unreached(&mut p, &graph, &[1.0; 4], structure(vec![None; 3], vec![false; 4])), 2);
    assert_eq!(argmax(&p), vec![0, 0, 1, 1]);
    // Face 3's piece the mirror image of faces 0–1's: it takes their label, not its neighbour's.
    let mut p = walked.clone();
    label_unreached(&mut p, &graph, &[1.0; 4], structure(vec![Some(2), None, Some(0)], vec![false; 4]));
    assert_eq!(argmax(&p), vec![0, 0, 1, 0]);
    // Face 2 a lens, its label on lenses only: face 3, no lens, does not take it from beside it;
    // a lens would.
    let mut p = walked.clone();
    label_unreached(&mut p, &graph, &[1.0; 4], structure(vec![None; 3], vec![false, false, true, false]));
    assert_eq!(argmax(&p), vec![0, 0, 1, 0]);
    let mut p = walked;
    label_unreached(&mut p, &graph, &[1.0; 4], structure(vec![None; 3], vec![false, false, true, true]));
    assert_eq!(argmax(&p), vec![0, 0, 1, 1]);
}

#[test]
fn a_piece_no_walk_reached_takes_the_label_it_touches_before_a_nearer_looking_one() {
    // Faces 2–5, a piece of their own: face 2 touches face 0 (label 0); faces 3–5, most of the
    // piece, lie nearest face 1 (label 1) without touching it. A rim holding a bridge bar at one
    // end and passing near a hinge took the hinge's label.
    let centroids = vec![[0.0, 0.0, 0.0], [3.0, 1.0, 0.0], [0.001, 0.0, 0.0], [2.0, 0.0, 0.0], [2.5, 0.0, 0.0], [3.0, 0.0, 0.0]];
    let neighbours = vec![vec![], vec![], vec![(3, 1.0)], vec![(2, 1.0), (4, 1.0)], vec![(3, 1.0), (5, 1.0)], vec![(4, 1.0)]];
    let graph = FaceGraph { neighbours, edges: Vec::new(), centroids };
    let mut p = DMatrix::zeros(6, 2);
    (p[(0, 0)], p[(1, 1)]) = (1.0, 1.0);
    let structure = || PieceStructure { pieces: vec![0, 1, 2, 2, 2, 2], mirrors: vec![None; 3], lenses: vec![false; 6], lenses_apart: false };
    assert_eq!(label_unreached(&mut p, &graph, &[1.0; 6], structure), 4);
    assert_eq!(argmax(&p), vec![0, 1, 0, 0, 0, 0]);
}

#[test]
fn unclicked_rims_of_a_frame_in_pieces_take_the_front_s_label_not_their_lens_s() {
    // Three clicks per part on a generated aviator of 22 pieces: the front's fell on its bridge
    // bars and end pieces, none on a rim, and the rims took the lens label from the lenses
    // they hold (0.805 of the surface right). At one click, the front's on the brow bar, they
    // took the hinges' (0.810).
    use lunette::generate::{generate_frame_in_pieces, PiecesStyle};
    for style in PiecesStyle::ALL {
        let frame = generate_frame_in_pieces(style);
        let mesh = load("f.glb", &lunette::mesh::write_glb_parts(&frame.mesh, &frame.parts));
        let truth: Vec<u32> = mesh.welded.input_face.iter().map(|&f| frame.classes[f as usize]).collect();
        let s = Segmenter::new(mesh, &EigsOptions::default());
        for (per, least) in [(3, 0.99), (1, 0.96)] {
            let seeds = simulate_seeds(&s.mesh.welded.mesh, &s.graph, &truth, per, per / 3);
            let accuracy = area_accuracy(&s.segment(&seeds, 5, Method::Default).unwrap(), &truth, &s.areas);
            assert!(accuracy >= least, "{} at {per} per part: {accuracy:.4}", style.name());
        }
    }
}
