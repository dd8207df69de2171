#include "bvh/bvh_stats.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace fg::bvh {

BvhStats compute_stats(const Bvh& bvh, const BuildOptions& costs) {
    BvhStats s;
    s.nodes = bvh.nodes.size();
    s.primitives = bvh.prims.size();
    s.host_bytes = bvh.nodes.size() * sizeof(Node) + bvh.prims.size() * sizeof(uint32_t);
    if (bvh.empty()) return s;
    const double root_area = std::max(static_cast<double>(bvh.nodes[0].box.half_area()), 1e-300);
    s.min_leaf = UINT32_MAX;
    std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}}; // node, depth
    while (!stack.empty()) {
        const auto [i, depth] = stack.back();
        stack.pop_back();
        const Node& n = bvh.nodes[i];
        const double rel = n.box.half_area() / root_area;
        s.depth = std::max(s.depth, depth);
        if (n.leaf()) {
            ++s.leaves;
            s.min_leaf = std::min(s.min_leaf, n.count);
            s.max_leaf = std::max(s.max_leaf, n.count);
            s.sah_cost += rel * costs.primitive_cost * n.count;
        } else {
            s.sah_cost += rel * costs.node_cost;
            stack.push_back({n.first, depth + 1});
            stack.push_back({n.first + 1, depth + 1});
        }
    }
    s.mean_leaf = static_cast<double>(s.primitives) / static_cast<double>(s.leaves);
    return s;
}

std::string format_stats(const BvhStats& s) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%zu nodes, %zu leaves (%u-%u, mean %.2f), depth %u, SAH %.1f, %.2f MiB",
                  s.nodes, s.leaves, s.min_leaf, s.max_leaf, s.mean_leaf, s.depth, s.sah_cost,
                  static_cast<double>(s.host_bytes) / (1024.0 * 1024.0));
    return buf;
}

} // namespace fg::bvh
