use super::mesh::MeshHandle;
use crate::render::{Camera, Renderer};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// The 3D view on the page's canvas: camera, colours, picking.
#[wasm_bindgen]
pub struct View {
    renderer: Rc<RefCell<Renderer>>,
    camera: Camera,
    home: Camera,
    faces: usize,
}

#[wasm_bindgen]
impl View {
    /// Opens WebGL2 on `canvas` through wgpu.
    pub async fn create(canvas: web_sys::HtmlCanvasElement) -> Result<View, JsError> {
        let aspect = canvas.width().max(1) as f32 / canvas.height().max(1) as f32;
        let renderer = Renderer::new(canvas).await.map_err(|e| JsError::new(&e))?;
        let camera = Camera { target: [0.0; 3], yaw: 0.0, pitch: 0.3, distance: 3.0, aspect, orientation: nalgebra::Matrix3::identity(), pivot: [0.0; 3] };
        Ok(View { renderer: Rc::new(RefCell::new(renderer)), camera, home: camera, faces: 0 })
    }

    /// Shows `mesh` flat-shaded in neutral grey and frames it.
    pub fn set_mesh(&mut self, mesh: &MeshHandle) {
        let m = mesh.welded();
        let mut attributes = Vec::with_capacity(m.face_count() * 18);
        for f in 0..m.face_count() {
            let c = m.corners(f);
            let n = crate::mesh::trimesh::cross(crate::mesh::trimesh::sub(c[1], c[0]), crate::mesh::trimesh::sub(c[2], c[0]));
            let len = crate::mesh::trimesh::norm(n).max(1e-300);
            for p in c {
                attributes.extend(p.iter().map(|&x| x as f32));
                attributes.extend(n.iter().map(|&x| (x / len) as f32));
            }
        }
        let ids: Vec<u32> = (0..m.face_count() as u32).flat_map(|f| [f, f, f]).collect();
        let grey = vec![180u8; m.face_count() * 12];
        if let Ok(mut r) = self.renderer.try_borrow_mut() {
            r.set_mesh(&attributes, &ids, &grey);
            r.set_markers(&[], 4.0);
        }
        self.faces = m.face_count();
        let b = crate::mesh::BoundingBox::of(&m.positions).unwrap_or(crate::mesh::BoundingBox { min: [0.0; 3], max: [1.0; 3] });
        let target = std::array::from_fn(|k| ((b.min[k] + b.max[k]) / 2.0) as f32);
        let orientation = crate::mesh::front_view(m).cast::<f32>();
        let distance = (b.diagonal() as f32 * 1.4).max(1e-6);
        self.home = Camera { target, yaw: 0.0, pitch: 0.25, distance, aspect: self.camera.aspect, orientation, pivot: target };
        self.camera = self.home;
    }

    /// Per-face colours: #F×3 RGB bytes.
    pub fn set_face_colors(&mut self, rgb: &[u8]) {
        if rgb.len() != self.faces * 3 {
            return;
        }
        let rgba: Vec<u8> = rgb.chunks_exact(3).flat_map(|c| [c[0], c[1], c[2], 255].repeat(3)).collect();
        if let Ok(mut r) = self.renderer.try_borrow_mut() {
            r.set_colors(&rgba);
        }
    }

    /// Seeds drawn as discs `radius` device pixels wide at any zoom: #S×3 `positions` (model
    /// units) and #S×4 RGBA `colors` (alpha 255 for the user's seeds, less for carried ones).
    pub fn set_markers(&mut self, positions: &[f32], colors: &[u8]) -> Result<(), JsError> {
        if positions.len() % 3 != 0 || colors.len() != positions.len() / 3 * 4 {
            return Err(JsError::new(&format!("{} marker coordinates for {} colour bytes", positions.len(), colors.len())));
        }
        let instances: Vec<u8> = positions.chunks_exact(3).zip(colors.chunks_exact(4)).flat_map(|(p, c)| p.iter().flat_map(|x| x.to_le_bytes()).chain(c.iter().copied()).collect::<Vec<u8>>()).collect();
        let radius = 4.0 * web_sys::window().map_or(1.0, |w| w.device_pixel_ratio()) as f32;
        if let Ok(mut r) = self.renderer.try_borrow_mut() {
            r.set_markers(&instances, radius);
        }
        Ok(())
    }

    pub fn resize(&mut self, width: u32, height: u32) {
        self.camera.aspect = width.max(1) as f32 / height.max(1) as f32;
        self.home.aspect = self.camera.aspect;
        if let Ok(mut r) = self.renderer.try_borrow_mut() {
            r.resize(width, height);
        }
    }

    /// Turns the camera by pixel deltas.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.camera.yaw -= dx * 0.008;
        self.camera.pitch = (self.camera.pitch + dy * 0.008).clamp(-1.55, 1.55);
    }

    /// Moves the orbit centre by pixel deltas.
    pub fn pan(&mut self, dx: f32, dy: f32) {
        let (sy, cy) = self.camera.yaw.sin_cos();
        let s = self.camera.distance * 0.0015;
        let right = [cy, 0.0, -sy];
        for k in 0..3 {
            self.camera.target[k] -= right[k] * dx * s;
        }
        self.camera.target[1] += dy * s;
    }

    /// Zooms by `factor` (> 1 moves away).
    pub fn zoom(&mut self, factor: f32) {
        self.camera.distance = (self.camera.distance * factor).clamp(self.home.distance * 0.02, self.home.distance * 20.0);
    }

    /// Where the point (x, y, z) appears, as [x, y] in 0..1 of the canvas (y down), and whether
    /// it is in front of the camera.
    pub fn project(&self, x: f32, y: f32, z: f32) -> Vec<f32> {
        let clip = self.camera.view_proj() * nalgebra::Vector4::new(x, y, z, 1.0);
        if clip.w <= 0.0 {
            return vec![-1.0, -1.0];
        }
        vec![(clip.x / clip.w + 1.0) / 2.0, (1.0 - clip.y / clip.w) / 2.0]
    }

    /// The framed model's size (its bounding-box diagonal, roughly), in model units.
    pub fn model_size(&self) -> f32 {
        self.home.distance / 1.4
    }

    pub fn frame_model(&mut self) {
        self.camera = self.home;
    }

    pub fn render(&mut self) {
        if let Ok(mut r) = self.renderer.try_borrow_mut() {
            r.render(&self.camera);
        }
    }

    /// Resolves to the face under device pixel (x, y), or −1.
    pub fn pick(&self, x: u32, y: u32) -> js_sys::Promise {
        let (renderer, camera) = (self.renderer.clone(), self.camera);
        let pending = renderer.try_borrow().ok().and_then(|r| r.start_pick(&camera, x, y));
        wasm_bindgen_futures::future_to_promise(async move {
            let face = match pending {
                Some(p) => p.finish().await,
                None => None,
            };
            Ok(JsValue::from(face.map_or(-1, |f| f as i32)))
        })
    }
}

