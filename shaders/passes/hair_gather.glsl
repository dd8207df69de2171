// The cone-shell gathers of one hair shading point (docs/model.md 1.2-1.5): the strand's canonical
// samples rotated into the point's frame, each ray weighted by its lobe, attenuated by the
// volumetric hair transmittance, tested against the skin BVH (and the hair BVH in ray-traced
// mode, or over the near range in the hybrid), and lit by the environment. Self-normalized estimator sum q L V T / sum q: exact in a
// furnace, consistent otherwise (lib/cone_shell.glsl). Needs render_common.glsl, hair_point.glsl.
#ifndef FG_HAIR_GATHER_GLSL
#define FG_HAIR_GATHER_GLSL

#include "render_environment.glsl"
#include "lib/lobes.glsl"
#include "lib/volumetric_occlusion.glsl"
#include "lib/layer_density.glsl"
#include "lib/layer_grid.glsl"
#include "lib/bvh_skin.glsl"
#include "lib/bvh_hair.glsl"
#include "lib/ray_cull.glsl"
#include "lib/skin_balls.glsl"

// Below this volumetric transmittance a ray's contribution (at most T times the brightest
// radiance) is negligible: it is not traced and counts as blocked. Bias < 1e-4 of the lobe.
const float kSkipTransmittance = 1e-4;

// The auto-density layer's tables (density "auto"; lib/layer_density.glsl).
layout(set = 0, binding = kBindingStrandLayer) uniform samplerBuffer strand_layer;
layout(set = 0, binding = kBindingSkinLayer) uniform samplerBuffer skin_layer;
layout(set = 0, binding = kBindingLayerCalibration) uniform samplerBuffer layer_calibration_texels;
// The grid layer's (occlusion.layer "grid"; lib/layer_grid.glsl).
layout(set = 0, binding = kBindingLayerBricks) uniform usamplerBuffer layer_bricks;
layout(set = 0, binding = kBindingLayerVoxels) uniform usamplerBuffer layer_voxels;

// What a gather's rays cost: `traced` went through a BVH, `skipped` the layer made pointless,
// `culled` the skin tests a point's mask proved to miss (lib/ray_cull.glsl), `proved` the skin
// tests a ball inside the skin proved to hit (lib/skin_balls.glsl).
struct GatherCounts {
    uint traced, skipped, culled, proved;
};

GatherCounts gather_counts_none() { return GatherCounts(0u, 0u, 0u, 0u); }

// A ray origin's view of the balls inside the closed skins (lib/skin_balls.glsl): the offsets
// from their centres and whether it lies in one, taken once per point for all of its rays.
struct SkinBallsSeen {
    vec3 d[kMaxSkinBalls];
    bool inside;
    vec3 d_bound;       // the offset from the skin's bounding ball's centre
    bool outside_bound; // the origin lies outside that ball
};

SkinBallsSeen skin_balls_seen(vec3 origin) {
    SkinBallsSeen s;
    s.d_bound = origin - frame.skin_bound.xyz;
    s.outside_bound = dot(s.d_bound, s.d_bound) > frame.skin_bound.w * frame.skin_bound.w;
    s.inside = false;
    for (uint i = 0u; i < frame.skin_ball_count; ++i) {
        s.d[i] = origin - frame.skin_balls[i].xyz;
        s.inside = s.inside || dot(s.d[i], s.d[i]) < frame.skin_balls[i].w * frame.skin_balls[i].w;
    }
    return s;
}

// Whether the ray (from the origin `seen`) enters a ball inside a closed skin: then the skin
// blocks it. The same test as ray_meets_ball, its origin's half taken before.
bool skin_proved_hit(SkinBallsSeen seen, vec3 w) {
    if (seen.inside) return true;
    for (uint i = 0u; i < frame.skin_ball_count; ++i)
        if (line_meets_ball_ahead(seen.d[i], frame.skin_balls[i].w * frame.skin_balls[i].w, w)) return true;
    return false;
}

// Whether the ray (from the origin `seen`) may reach the skin: false proves it misses, for it
// leaves from outside the skin's bounding ball and its line does not enter it ahead. The same
// test as bvh::ray_may_reach_ball, its origin's half taken before.
bool skin_may_reach(SkinBallsSeen seen, vec3 w) {
    return !seen.outside_bound || line_meets_ball_ahead(seen.d_bound, frame.skin_bound.w * frame.skin_bound.w, w);
}

// Optical depth above which a ray's transmittance is under kSkipTransmittance.
const float kSkipDepth = -log(kSkipTransmittance);

// The grid layer's transmittance along w from origin, Omega and the scale in `scale`; the march
// starts past the hybrid's near range.
float grid_transmittance(vec3 origin, vec3 w, float scale) {
    vec3 q0 = (origin - frame.grid_origin) * frame.grid_inv_voxel;
    float start = NEAR_FIELD ? frame.near_distance * frame.grid_inv_voxel : 0.0;
    float tau = layer_grid_depth(layer_bricks, layer_voxels, q0, w, frame.grid_voxels, frame.grid_ball, start,
                                 kSkipDepth / max(scale, 1e-30));
    return exp(-scale * tau);
}

// A hair point's column of the auto layer (zero, and unused, with a hand-set density).
LayerColumn hair_layer_column(HairPoint hp) {
    LayerColumn c;
    c.above_diag = c.total_diag = vec4(0.0);
    c.above_off = c.total_off = vec3(0.0);
    c.cal_row = 0u;
    c.cal_frac = 0.0;
    if (DENSITY_AUTO && OCCLUSION_MODE == kOcclusionVolumetric) {
        if (LAYER_GRID) layer_calibration_row(c, hp.h); // the grid needs no column
        else c = layer_column_of_strand(strand_layer, hp.strand, hp.h);
    }
    return c;
}

// A gather ray up to its BVH traversals: the radiance it brings if nothing blocks it (zero when
// the layer or a skin ball already decided) and whether a traversal must decide the rest.
struct IncidentRay {
    vec3 radiance;
    bool skin;     // the skin BVH must be traversed (not proved, not culled)
    bool traverse; // some BVH must be: the skin's, or the hair's in ray-traced mode or the hybrid
};

// The hybrid's near range is traced only where the layer models the rest.
const bool NEAR_FIELD_TRACED = NEAR_FIELD && OCCLUSION_MODE == kOcclusionVolumetric;

// hair_incident's work before any BVH, counted in `counts`; `cull`: the point's skin culling
// mask; `balls`: skin_balls_seen(origin). `column`: the point's auto layer (hair_layer_column),
// read only with DENSITY_AUTO, where frame.density is the density_scale and the calibration's
// Omega multiplies the depth. NEAR_FIELD (the hybrid): the hair BVH is traced over
// [0, frame.near_distance] and the layer covers only the path beyond
// (lib/layer_density.glsl, layer_transmittance_beyond).
IncidentRay hair_incident_unblocked(HairPoint hp, LayerColumn column, vec3 origin, vec3 w, RayCullMask cull,
                                    SkinBallsSeen balls, inout GatherCounts counts) {
    float transmittance = 1.0;
    if (OCCLUSION_MODE == kOcclusionVolumetric) {
        float mu = dot(w, hp.n_o);
        float near = NEAR_FIELD ? frame.near_height : 0.0;
        float scale = DENSITY_AUTO
            ? frame.density * layer_calibration(layer_calibration_texels, column, mu) : 0.0;
        transmittance = DENSITY_AUTO
            ? (LAYER_GRID ? grid_transmittance(origin, w, scale)
               : !NEAR_FIELD ? layer_transmittance(column, w, mu, scale)
               : hp.strand == kBvhNoHit // a skin point: no strand table to index
                   ? layer_transmittance_beyond_column(column, w, mu, near, scale)
                   : layer_transmittance_beyond(strand_layer, hp.strand, column, hp.h, w, mu, near, scale))
            : volumetric_transmittance(hp.h + mu * near, mu, frame.density * hp.layer);
        if (transmittance < kSkipTransmittance) {
            ++counts.skipped;
            return IncidentRay(vec3(0.0), false, false);
        }
    }
    // The cheapest proof first: a ray into the skin's inner ball is blocked, whatever else.
    if (SKIN_OCCLUSION && skin_proved_hit(balls, w)) {
        ++counts.proved;
        return IncidentRay(vec3(0.0), false, false);
    }
    bool skin = SKIN_OCCLUSION && skin_may_reach(balls, w) && (!RAY_CULL || ray_cull_may_hit(cull, w));
    if (SKIN_OCCLUSION && !skin) ++counts.culled;
    bool traverse = skin || OCCLUSION_MODE == kOcclusionRaytraced || NEAR_FIELD_TRACED;
    if (traverse) ++counts.traced;
    return IncidentRay(transmittance * environment_radiance(w), skin, traverse);
}

// Whether the BVHs block a ray that hair_incident_unblocked said must be traversed: the skin
// where r.skin, the hair in ray-traced mode, the near hair in the hybrid.
bool hair_incident_blocked(HairPoint hp, vec3 origin, vec3 w, IncidentRay r) {
    if (r.skin && skin_any_hit(origin, w, kRayInfinity)) return true;
    if (OCCLUSION_MODE == kOcclusionRaytraced && hair_any_hit(origin, w, kRayInfinity, hp.strand)) return true;
    return NEAR_FIELD_TRACED && hair_any_hit(origin, w, frame.near_distance, hp.strand);
}

// Radiance reaching a hair point from world direction w, with every occluder the scene asks
// for (arguments as hair_incident_unblocked's).
vec3 hair_incident(HairPoint hp, LayerColumn column, vec3 origin, vec3 w, RayCullMask cull,
                   SkinBallsSeen balls, inout GatherCounts counts) {
    IncidentRay r = hair_incident_unblocked(hp, column, origin, w, cull, balls, counts);
    return r.traverse && hair_incident_blocked(hp, origin, w, r) ? vec3(0.0) : r.radiance;
}

HairFrame hair_frame(HairPoint hp) {
    HairFrame f;
    f.t = hp.t;
    f.x = hp.x;
    f.y = hp.y;
    return f;
}

// Ray i of the point's lobe: its world direction and weight q (nothing to trace where q <= 0).
struct LobeRay {
    vec3 w;
    float q;
};

LobeRay lobe_ray(HairFrame f, StrandSampleSet set, ConeShellLobe l, uint lobe, vec3 view_local, uint i) {
    if (LOBE_MODEL == kLobeKajiyaKay) {
        vec3 d = kajiya_kay_sample(strand_sample(set, i));
        float q = lobe == kLobeDiffuse ? kajiya_kay_diffuse_weight(d)
                                       : kajiya_kay_specular_weight(d, view_local, frame.kk_exponent);
        return LobeRay(frame_to_world(f, d), q);
    }
    LobeSample ls = cone_shell_lobe_sample(l, strand_sample(set, i));
    return LobeRay(frame_to_world(f, ls.dir), ls.weight);
}

// Adds rays [first, first + count) of the lobe's `rays` samples (or Kajiya-Kay's) to the running
// sums acc = (sum q L V T, sum q): a gather split over dispatches (kGatherRaysPerDispatch) adds
// in the order one loop would, so the result is the same to the bit. Value: acc.rgb / acc.a.
//
// Two loops, because lavapipe runs an `if` for all 8 lanes of a SIMD group and skips only a loop
// that no lane is left in: the inner loop runs the rays up to the next one that some lane must
// trace through a BVH (the layer, the skin balls and the culling masks decide the others), and
// the traversal after it runs only then, for the rays of that index, not masked for every ray.
// The lanes stop together (subgroupAny), so they trace the same ray index of neighbouring
// points, as coherent as one loop, and each lane adds its rays in order: the same sums.
void gather_lobe(HairPoint hp, uint lobe, vec3 view_local, uint rays, uint first, uint count,
                 inout vec4 acc, inout GatherCounts counts) {
    uint end = min(rays, first + count);
    if (first >= end) return;
    HairFrame f = hair_frame(hp);
    RayCullMask cull = RAY_CULL ? ray_cull_mask(hp.strand, hp.s)
                                : RayCullMask(uvec4(0xffffffffu), uvec4(0xffffffffu));
    // Rays leave from just off the skin along N_O: harmless above it, and the root's own skin
    // triangle cannot catch the ray (ulp-scaled offset, no scene epsilon).
    vec3 origin = offset_ray_origin(hp.p, hp.n_o);
    SkinBallsSeen balls = skin_balls_seen(origin);
    LayerColumn column = hair_layer_column(hp);
    uint seed = hp.seed;
    if (frame.sample_salt != 0u) // the per-point random variant: a seed per point and frame
        seed = strand_hash(seed ^ strand_hash(frame.sample_salt ^ strand_hash(floatBitsToUint(hp.p.x) ^
               strand_hash(floatBitsToUint(hp.p.y) ^ strand_hash(floatBitsToUint(hp.p.z))))));
    StrandSampleSet set = strand_sample_set(seed,
        lobe == kLobeDiffuse ? kStrandStreamDiffuse : kStrandStreamSpecular, rays);
    ConeShellLobe l;
    if (LOBE_MODEL != kLobeKajiyaKay) {
        ConeShell shell = lobe == kLobeDiffuse
            ? cone_shell_make(frame.diffuse_th_min, frame.diffuse_th_max)
            : cone_shell_specular(view_local, frame.specular_shift, frame.specular_half_width);
        l = cone_shell_lobe(shell, lobe, lobe == kLobeDiffuse ? DIFFUSE_IS : SPECULAR_IS);
    }
    vec3 sum = acc.rgb;
    float sum_q = acc.a;
    uint i = first;
    while (i < end) {
        LobeRay ray;
        IncidentRay r;
        bool stopped = false;
        while (i < end) {
            ray = lobe_ray(f, set, l, lobe, view_local, i);
            sum_q += ray.q;
            r = IncidentRay(vec3(0.0), false, false);
            if (ray.q > 0.0) r = hair_incident_unblocked(hp, column, origin, ray.w, cull, balls, counts);
            if (subgroupAny(r.traverse)) {
                stopped = true;
                break;
            }
            if (ray.q > 0.0) sum += ray.q * r.radiance;
            ++i;
        }
        if (stopped) { // ray i of every lane still here, and some lane's needs a traversal
            if (r.traverse && hair_incident_blocked(hp, origin, ray.w, r)) r.radiance = vec3(0.0);
            if (ray.q > 0.0) sum += ray.q * r.radiance;
            ++i;
        }
    }
    acc = vec4(sum, sum_q);
}

// A point's diffuse or specular gather, chosen per lane, through one copy of the per-ray code:
// lavapipe runs both sides of a branch for every lane of a subgroup, so a subgroup mixing the
// lobes (the reference gather's alternating lanes) runs the longer lobe's rays, not both lobes'
// one after the other, and the pipeline compiles the ray code once. to_eye: unit direction from
// the point to the camera (world), read by the specular lobe only.
void gather_point(HairPoint hp, bool specular, vec3 to_eye, uint first, uint count, inout vec4 acc,
                  inout GatherCounts counts) {
    vec3 view_local = specular ? frame_to_local(hair_frame(hp), to_eye) : vec3(0.0, 0.0, 1.0);
    gather_lobe(hp, specular ? kLobeSpecular : kLobeDiffuse, view_local,
                specular ? frame.specular_rays : frame.diffuse_rays, first, count, acc, counts);
}

#endif
