use super::Io;
use crate::generate::{generate_frame, FrameParams};
use crate::mesh::write_glb;

/// Writes a generated frame as GLB (or OFF by extension) and its true labels as `.seg`.
pub fn run(resolution: usize, temples: bool, out: &str, labels_out: Option<&str>, io: &mut dyn Io) -> Result<(), String> {
    let frame = generate_frame(&FrameParams { resolution, temples, ..Default::default() });
    let bytes = if out.to_ascii_lowercase().ends_with(".off") {
        crate::mesh::write_off(&frame.mesh).into_bytes()
    } else {
        write_glb(&frame.mesh, None)
    };
    io.write(out, &bytes)?;
    if let Some(path) = labels_out {
        let text: String = frame.labels.iter().map(|l| format!("{l}\n")).collect();
        io.write(path, text.as_bytes())?;
    }
    io.stderr(&format!("{} faces; labels {}\n", frame.mesh.face_count(), frame.names.join(", ")));
    Ok(())
}
