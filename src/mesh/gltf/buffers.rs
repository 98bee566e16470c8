use crate::mesh::{ExternalFiles, MeshError};
use base64::Engine;

/// The bytes of every buffer: the GLB's BIN chunk, a data URI, or an external file.
pub fn load(gltf: &gltf::Gltf, external: &dyn ExternalFiles) -> Result<Vec<Vec<u8>>, MeshError> {
    gltf.buffers()
        .map(|buffer| {
            let data = match buffer.source() {
                gltf::buffer::Source::Bin => gltf
                    .blob
                    .clone()
                    .ok_or_else(|| MeshError::Gltf("buffer refers to a GLB chunk the file does not have".into()))?,
                gltf::buffer::Source::Uri(uri) => resolve_uri(uri, external)
                    .or_else(|e| renamed_buffer(gltf, buffer.length(), external).ok_or(e))?,
            };
            if data.len() < buffer.length() {
                return Err(MeshError::truncated(
                    "glTF",
                    format!("buffer {} declares {} bytes, has {}", buffer.index(), buffer.length(), data.len()),
                ));
            }
            Ok(data)
        })
        .collect()
}

/// The bytes of buffer view `view` within the loaded `buffers`; an error when it runs past them.
pub fn view_bytes<'a>(buffers: &'a [Vec<u8>], view: &gltf::buffer::View) -> Result<&'a [u8], MeshError> {
    let buffer = buffers.get(view.buffer().index()).ok_or_else(|| MeshError::Gltf("missing buffer".into()))?;
    view.offset()
        .checked_add(view.length())
        .and_then(|end| buffer.get(view.offset()..end))
        .ok_or_else(|| MeshError::truncated("glTF", format!("buffer view {} runs past its buffer", view.index())))
}

fn resolve_uri(uri: &str, external: &dyn ExternalFiles) -> Result<Vec<u8>, MeshError> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (_, payload) = rest.split_once(";base64,").ok_or_else(|| MeshError::Gltf("a data URI that is not base64".into()))?;
        return base64::engine::general_purpose::STANDARD
            .decode(payload)
            .map_err(|e| MeshError::Gltf(format!("bad base64 in a data URI: {e}")));
    }
    let name = percent_decode(uri);
    external.get(&name).ok_or(MeshError::MissingFile(name))
}

/// Exporters and users rename `.bin` files; when the named one is missing, the only `.bin` on
/// offer that no buffer names and that has exactly the declared length is the one meant.
fn renamed_buffer(gltf: &gltf::Gltf, length: usize, external: &dyn ExternalFiles) -> Option<Vec<u8>> {
    let named: Vec<String> = gltf
        .buffers()
        .filter_map(|b| match b.source() {
            gltf::buffer::Source::Uri(uri) => Some(percent_decode(uri)),
            gltf::buffer::Source::Bin => None,
        })
        .collect();
    let mut fits = external
        .names()
        .into_iter()
        .filter(|n| n.to_ascii_lowercase().ends_with(".bin") && !named.iter().any(|u| u.rsplit('/').next() == Some(n)))
        .filter_map(|n| external.get(&n).filter(|b| b.len() == length));
    let first = fits.next()?;
    fits.next().is_none().then_some(first)
}

fn percent_decode(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok()).and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}
