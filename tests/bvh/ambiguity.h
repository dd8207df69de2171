#pragma once
// Which rays may legitimately get different answers from two correct float traversals (the GPU
// and the C++ reference): rays that, evaluated in double precision, pass within a few dozen
// float rounding errors of a primitive's boundary or reach it within that of either end of the
// ray. Any disagreement outside this class fails a test; inside it, disagreements are counted
// and reported.
#include "bvh/ray.h"
#include "scene/groom.h"
#include "scene/mesh.h"

#include <vector>

namespace fg::test {

// Bands in units of the float rounding of the quantities involved: kAmbiguityUlps ulps of the
// largest coordinate or distance (u = 2^-24 each).
constexpr double kAmbiguityUlps = 64.0;

// For a triangle: the double-precision hit's barycentrics are within kAmbiguityUlps * u * D / h
// of 0 (D the largest of |v - o|, |v|, |o|; h the triangle's smallest height), or its distance
// is within kAmbiguityUlps * u * D of 0 or tmax, or the ray is within 1e-4 of parallel to the
// plane (its distance to the plane then carries the whole error).
bool ambiguous_for_triangle(const scene::Mesh& mesh, uint32_t triangle, const bvh::Ray& ray);

// For a segment: hit and miss differ between the round cone with both radii grown and shrunk
// by max(1e-4 r, kAmbiguityUlps * u * D) (D the largest of |o - p|, |p|, |o| over the ends),
// evaluated in double, with the ray's ends moved by the same band.
bool ambiguous_for_segment(const scene::Groom& groom, uint32_t segment, const bvh::Ray& ray);

// Every triangle / segment the float routines hit within (0, tmax).
std::vector<uint32_t> all_triangle_hits(const scene::Mesh& mesh, const bvh::Ray& ray);
std::vector<uint32_t> all_segment_hits(const scene::Groom& groom, const bvh::Ray& ray, uint32_t ignore_strand);

} // namespace fg::test
