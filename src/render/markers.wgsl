// Seeds as discs of a fixed size on screen, so that they show at any zoom: each instance is a
// seed's position and colour; the six vertices of a quad are spread in pixels around it.
struct Uniforms {
    view_proj: mat4x4<f32>,
    light: vec4<f32>,
    // Canvas size in pixels, then the disc radius in pixels.
    viewport: vec4<f32>,
};
@group(0) @binding(0) var<uniform> u: Uniforms;

struct MarkerOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) offset: vec2<f32>,
    @location(1) color: vec4<f32>,
};

@vertex
fn vs_marker(@builtin(vertex_index) corner: u32, @location(0) position: vec3<f32>, @location(1) color: vec4<f32>) -> MarkerOut {
    var corners = array<vec2<f32>, 6>(vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));
    let offset = corners[corner];
    var out: MarkerOut;
    let centre = u.view_proj * vec4<f32>(position, 1.0);
    let pixels = offset * u.viewport.z * 2.0 / u.viewport.xy;
    // Drawn a little in front of the surface the seed lies on (about 1 % of the camera's
    // distance), so the face and its tilted neighbours do not cut the disc.
    out.clip = vec4<f32>(centre.xy + pixels * centre.w, centre.z - 0.0001 * centre.w, centre.w);
    out.offset = offset;
    out.color = color;
    return out;
}

// A disc of the seed's label colour in a ring: dark for the user's seeds (alpha 1), white for
// seeds a transfer carried (alpha < 1).
@fragment
fn fs_marker(o: MarkerOut) -> @location(0) vec4<f32> {
    let r = length(o.offset);
    if (r > 1.0) {
        discard;
    }
    if (r > 0.62) {
        let ring = select(vec3<f32>(1.0), vec3<f32>(0.08), o.color.a > 0.99);
        return vec4<f32>(ring, 1.0);
    }
    return vec4<f32>(o.color.rgb, 1.0);
}
