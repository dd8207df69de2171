#pragma once
// Shape and cost of a BVH, for `furgather inspect` and the benchmarks.
#include "bvh/bvh.h"
#include "bvh/bvh_build.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace fg::bvh {

struct BvhStats {
    std::size_t nodes = 0, leaves = 0, primitives = 0;
    uint32_t depth = 0;             // of the deepest leaf, root = 0
    uint32_t min_leaf = 0, max_leaf = 0;
    double mean_leaf = 0.0;
    double sah_cost = 0.0;          // sum over nodes of area/root area x cost (BuildOptions costs)
    std::size_t host_bytes = 0;     // nodes + prims as the host holds them
};

BvhStats compute_stats(const Bvh& bvh, const BuildOptions& costs = {});

// One line: "12345 nodes, 6173 leaves (1-4, mean 3.2), depth 21, SAH 54.3, 1.2 MiB".
std::string format_stats(const BvhStats& s);

} // namespace fg::bvh
