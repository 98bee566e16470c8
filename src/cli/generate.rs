use super::Io;
use crate::generate::{generate_frame, generate_frame_in_pieces_varied, FrameParams, PiecesStyle, PIECE_CLASSES};
use crate::mesh::{write_glb, write_glb_parts};

/// Writes a generated frame as GLB (or OFF by extension) and its true labels as `.seg`.
pub fn run(resolution: usize, temples: bool, out: &str, labels_out: Option<&str>, io: &mut dyn Io) -> Result<(), String> {
    let frame = generate_frame(&FrameParams { resolution, temples, ..Default::default() });
    let bytes = if out.to_ascii_lowercase().ends_with(".off") {
        crate::mesh::write_off(&frame.mesh).into_bytes()
    } else {
        write_glb(&frame.mesh, None)
    };
    io.write(out, &bytes)?;
    write_labels(&frame.labels, labels_out, io)?;
    io.stderr(&format!("{} faces; labels {}\n", frame.mesh.face_count(), frame.names.join(", ")));
    Ok(())
}

/// Writes a frame in pieces of design `style` (its proportions drawn from `variant`, 0 for the
/// design's own) as GLB and its classes as `.seg`.
pub fn run_pieces(style: &str, variant: u64, out: &str, labels_out: Option<&str>, io: &mut dyn Io) -> Result<(), String> {
    let names: Vec<&str> = PiecesStyle::ALL.iter().map(|s| s.name()).collect();
    let style = PiecesStyle::parse(style).ok_or_else(|| format!("--pieces {style}: no such design (one of {})", names.join(", ")))?;
    let frame = generate_frame_in_pieces_varied(style, variant);
    io.write(out, &write_glb_parts(&frame.mesh, &frame.parts))?;
    write_labels(&frame.classes, labels_out, io)?;
    io.stderr(&format!("{} faces in {} pieces; labels {}\n", frame.mesh.face_count(), frame.parts.len(), PIECE_CLASSES.join(", ")));
    Ok(())
}

fn write_labels(labels: &[u32], path: Option<&str>, io: &mut dyn Io) -> Result<(), String> {
    if let Some(path) = path {
        let text: String = labels.iter().map(|l| format!("{l}\n")).collect();
        io.write(path, text.as_bytes())?;
    }
    Ok(())
}
