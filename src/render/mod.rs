//! The wgpu view (WebGL2 in the browser): flat-shaded faces coloured per face, and face-id
//! picking through an offscreen Rgba8 target read back one pixel at a time.

mod camera;
mod gpu;

pub use camera::Camera;
pub use gpu::{PendingPick, Renderer};
