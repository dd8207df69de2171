// The one BVH traversal loop, expanded inside a query function of bvh_skin.glsl or
// bvh_hair.glsl (no include guard: once per BVH kind). What varies is the leaf test, as in
// madmann91/bvh's intersect<IsAnyHit>(ray, ..., leaf_fn). The includer defines
//   FG_BVH_NODES              the node texel buffer (usamplerBuffer: the grid, then
//                             kBvhNodeTexels per node)
//   FG_BVH_LEAF(first, count) a bool expression: intersects primitives [first, first + count)
//                             against `hit`, shrinking hit.t on a hit; true ends the query
//                             (an any-hit query found one)
// and has in scope: vec3 origin, vec3 inv (safe_inverse(dir)), bool any, and `hit` (its .t is
// tmax before the loop). Both macros are undefined at the end.
//
// Per step one node (2 texels, both child boxes on the BVH's grid), children visited nearer
// first with the farther pushed on a local-array stack (as fast as shared memory on lavapipe). Closest-hit
// queries push its entry distance too, to skip it once a nearer hit is found; any-hit queries
// need none (a masked scatter and gather fewer per push and pop on lavapipe). While-while
// (Aila and Laine 2009): inner nodes until this ray holds a leaf, so the lanes of a SIMD group
// intersect their leaves together.
{
    vec3 grid_origin = uintBitsToFloat(texelFetch(FG_BVH_NODES, 0).xyz);
    vec3 grid_cell = uintBitsToFloat(texelFetch(FG_BVH_NODES, 1).xyz);
    uint stack_node[kBvhStackSize];
    float stack_entry[kBvhStackSize];
    uint sp = 0u;
    uint node = 0u; // an inner node, a leaf ref or kBvhTraversalDone
    for (;;) {
        while ((node & kBvhLeafBit) == 0u) {
            int base = int(kBvhGridTexels + node * kBvhNodeTexels);
            uvec4 lt = texelFetch(FG_BVH_NODES, base);
            uvec4 rt = texelFetch(FG_BVH_NODES, base + 1);
            vec3 l_lo, l_hi, r_lo, r_hi;
            fg_unpack_box(lt.xyz, grid_origin, grid_cell, l_lo, l_hi);
            fg_unpack_box(rt.xyz, grid_origin, grid_cell, r_lo, r_hi);
            float tl = ray_box_entry(origin, inv, hit.t, l_lo, l_hi);
            float tr = ray_box_entry(origin, inv, hit.t, r_lo, r_hi);
            uint l = lt.w;
            uint r = rt.w;
            bool l_visit = tl < hit.t, r_visit = tr < hit.t;
            if (l_visit && r_visit) {
                bool left_first = tl <= tr;
                node = left_first ? l : r;
                stack_node[sp] = left_first ? r : l;
                if (!any) stack_entry[sp] = left_first ? tr : tl;
                ++sp;
            } else if (l_visit || r_visit) {
                node = l_visit ? l : r;
            } else {
                FG_BVH_POP(node, hit.t, any)
            }
        }
        if (node == kBvhTraversalDone) break;
        if (FG_BVH_LEAF(fg_leaf_first(node), fg_leaf_count(node))) break;
        FG_BVH_POP(node, hit.t, any)
        if (node == kBvhTraversalDone) break;
    }
}
#undef FG_BVH_NODES
#undef FG_BVH_LEAF
