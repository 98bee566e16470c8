//! The only place with `#[wasm_bindgen]`: a thin layer that turns core results into JS values
//! and core errors into JS `Error` messages.

mod archive;
mod carried_share;
mod cli;
mod mesh;
mod segment_session;
mod template_set;
mod templates;
mod view;

pub use archive::zip_files;
pub use carried_share::CarriedShare;
pub use cli::run_cli;
pub use mesh::{open_mesh, sample_frame, MeshHandle};
pub use segment_session::SegmentSession;
pub use template_set::TemplateSetFile;
pub use templates::TemplateLibrary;
pub use view::View;

#[wasm_bindgen::prelude::wasm_bindgen(start)]
fn start() {
    std::panic::set_hook(Box::new(|info| {
        web_sys_log(&format!("lunette panicked: {info}"));
    }));
}

#[wasm_bindgen::prelude::wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn web_sys_log(s: &str);
}
