// What the BVH traversals share (bvh_skin.glsl, bvh_hair.glsl): the leaf refs, the end marker,
// the stack pop. The loop itself is bvh_traverse_loop.glsl, expanded once per BVH kind.
#ifndef FG_BVH_TRAVERSE_GLSL
#define FG_BVH_TRAVERSE_GLSL
#include "bvh_layout.h"

// A child travels through the traversal (and its stack) as its ref word (bvh_layout.h).
// kBvhTraversalDone has bit 30 set, which no leaf ref has.
const uint kBvhTraversalDone = 0xffffffffu;
uint fg_leaf_first(uint ref) { return ref & kBvhLeafFirstMask; }
uint fg_leaf_count(uint ref) { return (ref >> kBvhLeafCountShift) & 15u; }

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
