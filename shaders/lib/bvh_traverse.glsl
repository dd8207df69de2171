// What the BVH traversals share (bvh_skin.glsl, bvh_hair.glsl): the child boxes' decoding, the
// leaf refs, the end marker, the stack pop. The loop itself is bvh_traverse_loop.glsl, expanded
// once per BVH kind.
#ifndef FG_BVH_TRAVERSE_GLSL
#define FG_BVH_TRAVERSE_GLSL
#include "bvh_layout.h"

// A child travels through the traversal (and its stack) as its ref word (bvh_layout.h).
// kBvhTraversalDone has bit 30 set, which no leaf ref has.
const uint kBvhTraversalDone = 0xffffffffu;
uint fg_leaf_first(uint ref) { return ref & kBvhLeafFirstMask; }
uint fg_leaf_count(uint ref) { return (ref >> kBvhLeafCountShift) & 15u; }

// A child's box from its three words of grid coordinates (bvh_layout.h): origin + q * cell,
// `precise` so that the multiply and add stay two roundings, unreassociated. The packer
// (host/bvh/bvh_pack.h, unpack_box) makes that box, and the fused one too, hold the exact box.
void fg_unpack_box(uvec3 words, vec3 grid_origin, vec3 grid_cell, out vec3 lo, out vec3 hi) {
    precise vec3 qlo = vec3(uvec3(words.x & 0xffffu, words.x >> 16, words.y & 0xffffu));
    precise vec3 qhi = vec3(uvec3(words.y >> 16, words.z & 0xffffu, words.z >> 16));
    precise vec3 l = grid_origin + qlo * grid_cell;
    precise vec3 h = grid_origin + qhi * grid_cell;
    lo = l;
    hi = h;
}

// Pops the next subtree still in front of the nearest hit into NODE (kBvhTraversalDone when
// none is left). Needs the traversal's stack_node, stack_entry and sp in scope. Any-hit
// queries (ANY) keep no entry distances: every pushed subtree is still to be visited.
#define FG_BVH_POP(NODE, T, ANY)                                                                   \
    {                                                                                              \
        if (ANY) {                                                                                 \
            uint top_ = sp > 0u ? sp - 1u : 0u;                                                    \
            NODE = sp > 0u ? stack_node[top_] : kBvhTraversalDone;                                 \
            sp = top_;                                                                             \
        } else {                                                                                   \
            bool found_ = false;                                                                   \
            while (sp > 0u && !found_) {                                                           \
                --sp;                                                                              \
                found_ = stack_entry[sp] < (T);                                                    \
                NODE = stack_node[sp];                                                             \
            }                                                                                      \
            if (!found_) NODE = kBvhTraversalDone;                                                 \
        }                                                                                          \
    }

#endif
