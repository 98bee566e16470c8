struct Uniforms {
    view_proj: mat4x4<f32>,
    light: vec4<f32>,
    viewport: vec4<f32>,
};
@group(0) @binding(0) var<uniform> u: Uniforms;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) face: u32,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) @interpolate(flat) face: u32,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = u.view_proj * vec4<f32>(v.position, 1.0);
    out.normal = v.normal;
    out.color = v.color;
    out.face = v.face;
    return out;
}

@fragment
fn fs_shade(o: VertexOut) -> @location(0) vec4<f32> {
    let n = normalize(o.normal);
    let lit = 0.3 + 0.7 * abs(dot(n, normalize(u.light.xyz)));
    return vec4<f32>(o.color.rgb * lit, 1.0);
}

// Face ids for picking: id + 1 in the red, green and blue bytes (0 means background).
@fragment
fn fs_pick(o: VertexOut) -> @location(0) vec4<f32> {
    let id = o.face + 1u;
    return vec4<f32>(f32(id & 255u), f32((id >> 8u) & 255u), f32((id >> 16u) & 255u), 255.0) / 255.0;
}
