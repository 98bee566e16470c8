use super::ellipsoid::ellipsoid;
use super::lens_plate::lens_plate;
use super::tube::tube;
use crate::mesh::{Part, TriMesh};
use std::f64::consts::PI;

/// Designs of metal frames made of separate pieces, as try-on assets come.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PiecesStyle {
    /// Large drop lenses in thin wire rims, a double bridge, nose pads on arms.
    Aviator,
    /// Round wire rims, one arched bridge, nose pads.
    Round,
    /// No rims: the bridge and end pieces are screwed to the lenses.
    Rimless,
    /// A thick brow over each lens and a thin wire under it; opaque lenses.
    Browline,
}

impl PiecesStyle {
    pub const ALL: [PiecesStyle; 4] = [PiecesStyle::Aviator, PiecesStyle::Round, PiecesStyle::Rimless, PiecesStyle::Browline];

    pub fn name(self) -> &'static str {
        match self {
            PiecesStyle::Aviator => "aviator",
            PiecesStyle::Round => "round",
            PiecesStyle::Rimless => "rimless",
            PiecesStyle::Browline => "browline",
        }
    }

    pub fn parse(name: &str) -> Option<PiecesStyle> {
        PiecesStyle::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// The truth's classes, as `real-frames/` numbers them.
pub const PIECE_CLASSES: [&str; 5] = ["temple", "front", "lens", "nose pad", "hardware"];
const TEMPLE: u32 = 0;
const FRONT: u32 = 1;
const LENS: u32 = 2;
const PAD: u32 = 3;
const HARDWARE: u32 = 4;

/// A frame in separate pieces, in metres: the mesh (#V×3, #F×3), one part per piece (named,
/// lenses see-through unless the style's are opaque) and the class of each face (#F indices
/// into `PIECE_CLASSES`).
#[derive(Debug, Clone)]
pub struct FrameInPieces {
    pub mesh: TriMesh,
    pub parts: Vec<Part>,
    pub classes: Vec<u32>,
}

struct Shape {
    lens: (f64, f64),
    gap: f64,
    wire: f64,
}

fn shape(style: PiecesStyle, variant: u64) -> Shape {
    let s = match style {
        PiecesStyle::Aviator => Shape { lens: (0.26, 0.22), gap: 0.12, wire: 0.011 },
        PiecesStyle::Round => Shape { lens: (0.2, 0.19), gap: 0.16, wire: 0.013 },
        PiecesStyle::Rimless => Shape { lens: (0.24, 0.15), gap: 0.15, wire: 0.012 },
        PiecesStyle::Browline => Shape { lens: (0.23, 0.17), gap: 0.14, wire: 0.01 },
    };
    if variant == 0 {
        return s;
    }
    // Proportions as frames of one design differ between makers: lenses ±15 %, the bridge's
    // gap −20 to +25 %, the wire −20 to +30 %.
    use rand_core::{Rng, SeedableRng};
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(variant);
    let mut factor = |low: f64, high: f64| low + (high - low) * (rng.next_u64() as f64 / u64::MAX as f64);
    Shape { lens: (s.lens.0 * factor(0.85, 1.15), s.lens.1 * factor(0.85, 1.15)), gap: s.gap * factor(0.8, 1.25), wire: s.wire * factor(0.8, 1.3) }
}

/// Builds a frame of `style`, its width about 0.14 m, its temples opened backwards (−z).
pub fn generate_frame_in_pieces(style: PiecesStyle) -> FrameInPieces {
    generate_frame_in_pieces_varied(style, 0)
}

/// `generate_frame_in_pieces` with proportions drawn from `variant` (0: the design's own).
pub fn generate_frame_in_pieces_varied(style: PiecesStyle, variant: u64) -> FrameInPieces {
    let mut out = FrameInPieces { mesh: TriMesh::default(), parts: Vec::new(), classes: Vec::new() };
    let s = shape(style, variant);
    let mut add = |name: String, class: u32, piece: TriMesh| {
        let start = out.mesh.faces.len();
        out.mesh.append(&piece);
        let see_through = class == LENS && style != PiecesStyle::Browline;
        out.parts.push(Part { name, faces: start..out.mesh.faces.len(), see_through });
        out.classes.extend(std::iter::repeat_n(class, piece.faces.len()));
    };
    for (side, tag) in [(-1.0, "R"), (1.0, "L")] {
        for (name, class, piece) in side_pieces(style, &s, side) {
            add(format!("{name}_{tag}"), class, piece);
        }
    }
    for (name, class, piece) in bridge_pieces(style, &s) {
        add(name.to_string(), class, piece);
    }
    const METRES_PER_UNIT: f64 = 0.1;
    out.mesh.positions.iter_mut().for_each(|p| *p = p.map(|x| x * METRES_PER_UNIT));
    out
}

/// A point of the lens outline on `side`: angle 0 at its outer edge, π at the nose.
fn rim_point(s: &Shape, side: f64, angle: f64, z: f64) -> [f64; 3] {
    let cx = s.gap / 2.0 + s.lens.0;
    [side * (cx + s.lens.0 * angle.cos()), s.lens.1 * angle.sin(), z]
}

fn arc(s: &Shape, side: f64, from: f64, to: f64, steps: usize) -> Vec<[f64; 3]> {
    (0..=steps).map(|i| rim_point(s, side, from + (to - from) * i as f64 / steps as f64, 0.0)).collect()
}

const UP: [f64; 3] = [0.0, 1.0, 0.0];
const FORWARD: [f64; 3] = [0.0, 0.0, 1.0];

fn side_pieces(style: PiecesStyle, s: &Shape, side: f64) -> Vec<(&'static str, u32, TriMesh)> {
    let (a, b) = s.lens;
    let r = s.wire;
    let cx = s.gap / 2.0 + a;
    let mut pieces = Vec::new();
    let inset = if style == PiecesStyle::Rimless { 0.0 } else { 0.4 * r };
    let thickness = if style == PiecesStyle::Rimless { 0.022 } else { 1.1 * r };
    pieces.push(("Lens", LENS, lens_plate([side * cx, 0.0, 0.0], (a - inset, b - inset), thickness, 0.015, 64, 6)));
    match style {
        PiecesStyle::Rimless => {}
        PiecesStyle::Browline => {
            pieces.push(("Brow", FRONT, tube(&arc(s, side, -0.15, PI + 0.15, 90), false, (2.2 * r, 3.0 * r), 16, FORWARD)));
            pieces.push(("Rim wire", FRONT, tube(&arc(s, side, PI, 2.0 * PI, 80), false, (r, r), 10, FORWARD)));
        }
        _ => pieces.push(("Rim", FRONT, tube(&arc(s, side, 0.0, 2.0 * PI, 160)[..160], true, (r, r), 12, FORWARD))),
    }
    let hinge = [side * (cx + a + 0.05), 0.3 * b, -0.035];
    let end_from = rim_point(s, side, 0.2, 0.0);
    let end_path = bezier(end_from, [side * (cx + a + 0.045), 0.3 * b, -0.005], [hinge[0] - side * 0.012, hinge[1], hinge[2]], 14);
    let end_radius = if style == PiecesStyle::Browline { 2.0 * r } else { 1.3 * r };
    pieces.push(("End piece", FRONT, tube(&end_path, false, (end_radius, end_radius), 12, UP)));
    pieces.push(("Hinge", HARDWARE, tube(&[offset(hinge, 1, -0.02), offset(hinge, 1, 0.02)], false, (0.012, 0.012), 14, FORWARD)));
    pieces.push(("Screw", HARDWARE, tube(&[offset(hinge, 1, -0.027), offset(hinge, 1, 0.026)], false, (0.004, 0.004), 8, FORWARD)));
    pieces.push(("Screw head", HARDWARE, ellipsoid(offset(hinge, 1, 0.027), [0.007, 0.003, 0.007], 6)));
    pieces.extend(temple_pieces(style, hinge, side, r));
    if matches!(style, PiecesStyle::Aviator | PiecesStyle::Round | PiecesStyle::Rimless) {
        let from = rim_point(s, side, PI + 0.45, 0.0);
        let pad = [side * (s.gap / 2.0 + 0.012), from[1] - 0.03, -0.05];
        let arm = bezier(from, [from[0], from[1] - 0.01, -0.03], [pad[0] + side * 0.006, pad[1], pad[2]], 16);
        pieces.push(("Pad arm", PAD, tube(&arm, false, (0.4 * r, 0.4 * r), 8, UP)));
        pieces.push(("Nose pad", PAD, ellipsoid(pad, [0.004, 0.032, 0.018], 10)));
    }
    if style == PiecesStyle::Rimless {
        for angle in [0.2, PI - 0.5] {
            let at = rim_point(s, side, angle, 0.0);
            let inward = [at[0] - side * 0.02, at[1], at[2]];
            pieces.push(("Lens screw", HARDWARE, tube(&[offset(inward, 2, -0.02), offset(inward, 2, 0.02)], false, (0.004, 0.004), 8, UP)));
        }
    }
    pieces
}

/// The temple wire from the hinge back over the ear and its tip sleeve over the bend.
fn temple_pieces(style: PiecesStyle, hinge: [f64; 3], side: f64, r: f64) -> Vec<(&'static str, u32, TriMesh)> {
    let x = hinge[0];
    let (y, z) = (hinge[1], hinge[2] - 0.015);
    // As long as the frame is wide, as real temples are (135–145 mm on a 140 mm front).
    let straight = bezier([x, y, z], [x + side * 0.02, y, -0.55], [x + side * 0.045, y - 0.01, -1.08], 80);
    let bend = bezier([x + side * 0.045, y - 0.01, -1.04], [x + side * 0.05, y - 0.02, -1.22], [x + side * 0.05, y - 0.2, -1.28], 30);
    if style == PiecesStyle::Browline {
        let whole: Vec<[f64; 3]> = straight.iter().chain(&bend[1..]).copied().collect();
        return vec![("Temple", TEMPLE, tube(&whole, false, (0.9 * r, 2.2 * r), 14, UP))];
    }
    vec![
        ("Temple", TEMPLE, tube(&straight, false, (0.8 * r, 0.8 * r), 10, UP)),
        ("Temple tip", TEMPLE, tube(&bend, false, (1.6 * r, 1.9 * r), 12, UP)),
    ]
}

fn bridge_pieces(style: PiecesStyle, s: &Shape) -> Vec<(&'static str, u32, TriMesh)> {
    let r = s.wire;
    let bar = |angle: f64, rise: f64, radius: f64| {
        let (from, to) = (rim_point(s, -1.0, angle, 0.0), rim_point(s, 1.0, angle, 0.0));
        let over = [0.0, from[1] + rise, 0.015];
        tube(&bezier(from, over, to, 40), false, (radius, radius), 12, FORWARD)
    };
    match style {
        PiecesStyle::Aviator => vec![("Bridge", FRONT, bar(PI - 0.75, 0.03, r)), ("Brow bar", FRONT, bar(PI - 0.2, 0.05, r))],
        PiecesStyle::Round => vec![("Bridge", FRONT, bar(PI - 0.5, 0.06, 1.1 * r))],
        PiecesStyle::Rimless => vec![("Bridge", FRONT, bar(PI - 0.5, 0.04, 1.2 * r))],
        PiecesStyle::Browline => vec![("Bridge", FRONT, bar(PI - 0.6, 0.03, 1.2 * r))],
    }
}

fn offset(p: [f64; 3], axis: usize, by: f64) -> [f64; 3] {
    let mut q = p;
    q[axis] += by;
    q
}

/// `steps`+1 points of the quadratic Bézier a–c–b.
fn bezier(a: [f64; 3], c: [f64; 3], b: [f64; 3], steps: usize) -> Vec<[f64; 3]> {
    (0..=steps)
        .map(|i| {
            let t = i as f64 / steps as f64;
            std::array::from_fn(|k| (1.0 - t) * (1.0 - t) * a[k] + 2.0 * t * (1.0 - t) * c[k] + t * t * b[k])
        })
        .collect()
}
