use super::Camera;
use wgpu::util::DeviceExt;

const DEPTH: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
const PICK: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The uniforms: view-projection (16), light (4), viewport width, height, marker radius (4).
const UNIFORM_FLOATS: usize = 24;

/// Everything on the GPU: device, surface, the two pipelines, the mesh buffers.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    shade: wgpu::RenderPipeline,
    pick: wgpu::RenderPipeline,
    marker: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    depth: wgpu::TextureView,
    pick_target: wgpu::Texture,
    geometry: Option<(wgpu::Buffer, wgpu::Buffer, wgpu::Buffer, u32)>,
    /// Seed markers: instances of (position, RGBA), their count, and their radius in pixels.
    markers: Option<(wgpu::Buffer, u32)>,
    marker_radius: f32,
}

impl Renderer {
    /// Opens WebGL2 on `canvas` (the surface first, so the adapter can draw to it).
    pub async fn new(canvas: web_sys::HtmlCanvasElement) -> Result<Self, String> {
        let (width, height) = (canvas.width().max(1), canvas.height().max(1));
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor { backends: wgpu::Backends::GL, ..wgpu::InstanceDescriptor::new_without_display_handle() });
        let surface = instance.create_surface(wgpu::SurfaceTarget::Canvas(canvas)).map_err(|e| format!("WebGL2 surface: {e}"))?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions { compatible_surface: Some(&surface), ..Default::default() })
            .await
            .map_err(|e| format!("no WebGL2 adapter: {e}"))?;
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
                ..Default::default()
            })
            .await
            .map_err(|e| format!("WebGL2 device: {e}"))?;
        let mut config = surface.get_default_config(&adapter, width, height).ok_or("the canvas cannot be drawn to")?;
        config.format = config.format.remove_srgb_suffix();
        surface.configure(&device, &config);
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lunette"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shader.wgsl").into()),
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("uniforms"),
            size: UNIFORM_FLOATS as u64 * 4,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer { ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: None },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniforms.as_entire_binding() }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let shade = pipeline(&device, &pipeline_layout, &shader, "fs_shade", config.format);
        let pick = pipeline(&device, &pipeline_layout, &shader, "fs_pick", PICK);
        let marker = marker_pipeline(&device, &pipeline_layout, config.format);
        let (depth, pick_target) = targets(&device, width, height);
        Ok(Renderer { device, queue, surface, config, shade, pick, marker, uniforms, bind_group, depth, pick_target, geometry: None, markers: None, marker_radius: 5.0 })
    }

    /// Follows a canvas resize (in device pixels).
    pub fn resize(&mut self, width: u32, height: u32) {
        let (width, height) = (width.max(1), height.max(1));
        if (width, height) == (self.config.width, self.config.height) {
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface.configure(&self.device, &self.config);
        (self.depth, self.pick_target) = targets(&self.device, width, height);
    }

    /// Uploads a mesh as #F·3 corners: `positions`, `normals` (flat, per corner) and `ids`.
    pub fn set_mesh(&mut self, positions_normals: &[f32], ids: &[u32], colors: &[u8]) {
        let make = |data: &[u8], usage| self.device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: None, contents: data, usage });
        let vertices = make(bytemuck_f32(positions_normals), wgpu::BufferUsages::VERTEX);
        let color = make(colors, wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST);
        let face = make(bytemuck_u32(ids), wgpu::BufferUsages::VERTEX);
        self.geometry = Some((vertices, color, face, ids.len() as u32));
    }

    /// Replaces the per-corner RGBA colours (#F·3·4 bytes).
    pub fn set_colors(&mut self, colors: &[u8]) {
        if let Some((_, color, _, n)) = &self.geometry {
            if colors.len() == *n as usize * 4 {
                self.queue.write_buffer(color, 0, colors);
            }
        }
    }

    /// Seed markers: #S instances of 16 bytes (x, y, z as f32, then RGBA), `radius` in device
    /// pixels.
    pub fn set_markers(&mut self, instances: &[u8], radius: f32) {
        let count = (instances.len() / 16) as u32;
        self.marker_radius = radius;
        self.markers = (count > 0).then(|| {
            let buffer = self.device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some("markers"), contents: &instances[..count as usize * 16], usage: wgpu::BufferUsages::VERTEX });
            (buffer, count)
        });
    }

    fn draw(&self, camera: &Camera, view: &wgpu::TextureView, pipeline: &wgpu::RenderPipeline, clear: wgpu::Color) -> wgpu::CommandEncoder {
        let mut data = [0f32; UNIFORM_FLOATS];
        data[..16].copy_from_slice(camera.view_proj().as_slice());
        let eye = camera.eye();
        let to_eye = nalgebra::Vector3::new(eye.x - camera.target[0], eye.y - camera.target[1], eye.z - camera.target[2]);
        let light = camera.to_model(nalgebra::Vector3::new(to_eye.x, to_eye.y + 0.3 * to_eye.norm(), to_eye.z));
        data[16..19].copy_from_slice(&[light.x, light.y, light.z]);
        data[20..23].copy_from_slice(&[self.config.width as f32, self.config.height as f32, self.marker_radius]);
        self.queue.write_buffer(&self.uniforms, 0, bytemuck_f32(&data));
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear), store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if let Some((vertices, color, face, n)) = &self.geometry {
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, &self.bind_group, &[]);
                pass.set_vertex_buffer(0, vertices.slice(..));
                pass.set_vertex_buffer(1, color.slice(..));
                pass.set_vertex_buffer(2, face.slice(..));
                pass.draw(0..*n, 0..1);
            }
            // Markers are drawn, not picked: a click picks the face under them.
            if let (Some((instances, count)), true) = (&self.markers, std::ptr::eq(pipeline, &self.shade)) {
                pass.set_pipeline(&self.marker);
                pass.set_bind_group(0, &self.bind_group, &[]);
                pass.set_vertex_buffer(0, instances.slice(..));
                pass.draw(0..6, 0..*count);
            }
        }
        encoder
    }

    /// Draws the mesh to the canvas.
    pub fn render(&mut self, camera: &Camera) {
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            _ => {
                self.surface.configure(&self.device, &self.config);
                return;
            }
        };
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        let background = wgpu::Color { r: 0.914, g: 0.910, b: 0.894, a: 1.0 };
        let encoder = self.draw(camera, &view, &self.shade, background);
        self.queue.submit([encoder.finish()]);
        self.queue.present(frame);
    }

    /// Starts reading back the face under device pixel (x, y); `finish_pick` awaits it. Split
    /// so that no borrow of the renderer is held while the GPU works.
    pub fn start_pick(&self, camera: &Camera, x: u32, y: u32) -> Option<PendingPick> {
        if x >= self.config.width || y >= self.config.height {
            return None;
        }
        let view = self.pick_target.create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = self.draw(camera, &view, &self.pick, wgpu::Color::TRANSPARENT);
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: 256,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo { texture: &self.pick_target, mip_level: 0, origin: wgpu::Origin3d { x, y, z: 0 }, aspect: wgpu::TextureAspect::All },
            wgpu::TexelCopyBufferInfo { buffer: &readback, layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(256), rows_per_image: Some(1) } },
            wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: 1 },
        );
        self.queue.submit([encoder.finish()]);
        let (sender, receiver) = futures_channel::oneshot::channel();
        readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = sender.send(r.is_ok());
        });
        Some(PendingPick { readback, receiver, device: self.device.clone() })
    }
}

/// A face-id readback under way.
pub struct PendingPick {
    readback: wgpu::Buffer,
    receiver: futures_channel::oneshot::Receiver<bool>,
    device: wgpu::Device,
}

impl PendingPick {
    /// The picked face, `None` over the background.
    pub async fn finish(mut self) -> Option<u32> {
        // WebGL signals the copy with a fence that only a later poll sees: poll between ticks.
        let mut mapped = None;
        for _ in 0..200 {
            let _ = self.device.poll(wgpu::PollType::Poll);
            match self.receiver.try_recv() {
                Ok(Some(ok)) => {
                    mapped = Some(ok);
                    break;
                }
                Ok(None) => next_tick().await,
                Err(_) => break,
            }
        }
        if mapped != Some(true) {
            return None;
        }
        let px: Vec<u8> = self.readback.slice(..).get_mapped_range().ok()?[..4].to_vec();
        let id = px[0] as u32 | (px[1] as u32) << 8 | (px[2] as u32) << 16;
        id.checked_sub(1)
    }
}

fn pipeline(device: &wgpu::Device, layout: &wgpu::PipelineLayout, shader: &wgpu::ShaderModule, fragment: &str, format: wgpu::TextureFormat) -> wgpu::RenderPipeline {
    const POSITION_NORMAL: [wgpu::VertexAttribute; 2] = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
    const COLOR: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![2 => Unorm8x4];
    const FACE: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![3 => Uint32];
    let buffers = [
        Some(wgpu::VertexBufferLayout { array_stride: 24, step_mode: wgpu::VertexStepMode::Vertex, attributes: &POSITION_NORMAL }),
        Some(wgpu::VertexBufferLayout { array_stride: 4, step_mode: wgpu::VertexStepMode::Vertex, attributes: &COLOR }),
        Some(wgpu::VertexBufferLayout { array_stride: 4, step_mode: wgpu::VertexStepMode::Vertex, attributes: &FACE }),
    ];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(fragment),
        layout: Some(layout),
        vertex: wgpu::VertexState { module: shader, entry_point: Some("vs_main"), compilation_options: Default::default(), buffers: &buffers },
        primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some(fragment),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// The seed markers' pipeline: one quad per instance, depth-tested but not written.
fn marker_pipeline(device: &wgpu::Device, layout: &wgpu::PipelineLayout, format: wgpu::TextureFormat) -> wgpu::RenderPipeline {
    const INSTANCE: [wgpu::VertexAttribute; 2] = wgpu::vertex_attr_array![0 => Float32x3, 1 => Unorm8x4];
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("markers"),
        source: wgpu::ShaderSource::Wgsl(include_str!("markers.wgsl").into()),
    });
    let buffers = [Some(wgpu::VertexBufferLayout { array_stride: 16, step_mode: wgpu::VertexStepMode::Instance, attributes: &INSTANCE })];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("markers"),
        layout: Some(layout),
        vertex: wgpu::VertexState { module: &shader, entry_point: Some("vs_marker"), compilation_options: Default::default(), buffers: &buffers },
        primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH,
            depth_write_enabled: Some(false),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_marker"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

fn targets(device: &wgpu::Device, width: u32, height: u32) -> (wgpu::TextureView, wgpu::Texture) {
    let texture = |format, usage| {
        device.create_texture(&wgpu::TextureDescriptor {
            label: None,
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    };
    let depth = texture(DEPTH, wgpu::TextureUsages::RENDER_ATTACHMENT).create_view(&Default::default());
    let pick = texture(PICK, wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC);
    (depth, pick)
}

fn bytemuck_f32(v: &[f32]) -> &[u8] {
    bytemuck::cast_slice(v)
}

fn bytemuck_u32(v: &[u32]) -> &[u8] {
    bytemuck::cast_slice(v)
}

/// Resolves after the browser has had a turn (a zero-delay timeout).
async fn next_tick() {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        if let Some(window) = web_sys::window() {
            let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, 2);
        }
    });
    let _ = wasm_bindgen_futures::JsFuture::from(promise).await;
}
