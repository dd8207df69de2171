// Skin seen by the camera: Lambertian, lit by its own gathers (cosine-weighted over the
// shading normal's hemisphere), each ray tested against the skin BVH and dimmed by the fur
// above it: the volumetric layer from height 0, as dense as the skin's fur coverage there (or
// the hair BVH in ray-traced mode). Needs
// hair_gather.glsl (occlusion and environment).
#ifndef FG_SKIN_SHADING_GLSL
#define FG_SKIN_SHADING_GLSL

// Per skin triangle, 4 RGBA32F texels: vertex normals n0, n1, n2 with their vertex's fur
// coverage in w, and the geometric normal.
layout(set = 0, binding = kBindingSkinNormals) uniform samplerBuffer skin_normals;

// An orthonormal basis around unit n (Duff et al. 2017, branchless).
void basis_around(vec3 n, out vec3 b1, out vec3 b2) {
    float sign_z = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sign_z + n.z);
    float b = n.x * n.y * a;
    b1 = vec3(1.0 + sign_z * n.x * n.x * a, sign_z * b, -sign_z * n.x);
    b2 = vec3(b, sign_z + n.y * n.y * a, -n.y);
}

// Adds rays [first, first + kGatherRaysPerDispatch) of skin sample k of `pixel`, seen along
// camera ray `dir`, to `sum`: the sum over its skin_rays_per_sample() rays of the radiance each
// brings (render_common.glsl's skin_radiance turns it into radiance). Split over dispatches
// like the hair gathers (render_layout.h), continuing the sum in the order one loop would.
void shade_skin(uint triangle, vec3 dir, float depth, uvec2 pixel, uint k, uint first,
                inout vec3 sum, inout GatherCounts counts) {
    if (!HAS_SKIN) return;
    // The record keeps depth and triangle only: re-intersect for the hit point's barycentrics.
    vec3 p; // from the triangle's vertices, not eye + t dir: no acne far from the camera
    SkinHit hit = skin_closest_hit_point(frame.eye, dir, kRayInfinity, p);
    if (hit.triangle == kBvhNoHit) return;
    int base = int(hit.triangle) * 4;
    vec4 n0 = texelFetch(skin_normals, base), n1 = texelFetch(skin_normals, base + 1);
    vec4 n2 = texelFetch(skin_normals, base + 2);
    vec3 ng = texelFetch(skin_normals, base + 3).xyz;
    vec4 nc = (1.0 - hit.barycentric.x - hit.barycentric.y) * n0 + hit.barycentric.x * n1 +
              hit.barycentric.y * n2;
    vec3 n = normalize(nc.xyz);
    // Seen from behind (an open mesh or a camera inside it): shade the side facing the camera.
    if (dot(ng, dir) > 0.0) { ng = -ng; n = -n; }
    if (dot(n, dir) > 0.0) n = ng;
    vec3 origin = offset_ray_origin(p, ng);
    vec3 b1, b2;
    basis_around(n, b1, b2);
    HairPoint root; // the skin point as the bottom of the fur layer
    root.p = p;
    root.n_o = n;
    root.h = 0.0;
    root.layer = clamp(nc.w, 0.0, 1.0); // bare skin (no strand near) sees no fur above it
    root.strand = kBvhNoHit;
    // The auto layer over the skin: its corners' whole columns, interpolated (h = 0: the fur
    // above is all of it).
    LayerColumn column;
    column.above_diag = column.total_diag = vec4(0.0);
    column.above_off = column.total_off = vec3(0.0);
    layer_calibration_row(column, 0.0);
    if (DENSITY_AUTO && !LAYER_GRID && OCCLUSION_MODE == kOcclusionVolumetric) {
        vec3 b = vec3(1.0 - hit.barycentric.x - hit.barycentric.y, hit.barycentric.x, hit.barycentric.y);
        for (uint c = 0u; c < 3u; ++c) {
            vec4 d;
            vec3 o;
            layer_entry(skin_layer, hit.triangle * 3u + c, d, o);
            // S weighted by A, so a corner with no fur adds nothing to the mean.
            column.total_diag += b[c] * vec4(d.w * d.xyz, d.w);
            column.total_off += b[c] * d.w * o;
        }
        float a = column.total_diag.w;
        column.total_diag.xyz /= max(a, 1e-30);
        column.total_off /= max(a, 1e-30);
        // The column's disc (about 96 roots) reaches over the edge of the fur onto bare skin;
        // the fur coverage (32 roots) says where the layer ends, as in the hand-set mode.
        column.total_diag.w = a * root.layer;
        column.above_diag = column.total_diag;
        column.above_off = column.total_off;
    }
    uint count = skin_rays_per_sample();
    uint end = min(count, first + kGatherRaysPerDispatch);
    SkinBallsSeen balls = skin_balls_seen(origin);
    RayCullMask no_cull = RayCullMask(uvec4(0xffffffffu), uvec4(0xffffffffu)); // no masks for skin points
    uint j = first;
    while (j < end) {
        uint hsh = hash_u32(hash_u32(pixel.x + (pixel.y << 16)) ^ (k * 0x9e3779b9u) ^ (j << 24));
        // Stratified in the first dimension over the pixel's rays.
        float u1 = (float(j) + u32_to_unit(hsh)) / float(count);
        float u2 = u32_to_unit(hash_u32(hsh));
        float r = sqrt(u1), phi = 2.0 * kPi * u2;
        vec3 w = r * cos(phi) * b1 + r * sin(phi) * b2 + sqrt(max(0.0, 1.0 - u1)) * n;
        if (dot(w, ng) > 0.0) // below the true surface the skin itself blocks it
            sum += hair_incident(root, column, origin, w, no_cull, balls, counts);
        ++j;
    }
}

#endif
