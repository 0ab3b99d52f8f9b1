// sloshSPH: particles ordered along a Morton (Z-order) curve, so that particles near in space are near
// in memory (issue 11, lever 2). The curve runs over cells of a given size from the particles' lower
// corner; within a cell the particles keep their order. Used by sphBenchmarks (`order:morton`) to
// measure what the order of the fluid arrays costs a right-hand side (tests/benchmarks/README.md); the
// solver itself keeps the order it was given (the written time folders stay in the input's order).
#pragma once

#include "particleSet.H"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph
{

// The Morton code of the cell (i, j, k) (k unused in 2D): the bits of the indices interleaved, 21 bits
// an index in 3D, 31 in 2D (larger indices are clipped).
std::uint64_t mortonCode(std::uint64_t i, std::uint64_t j, std::uint64_t k, int dim);

// The permutation listing the points along the curve over cells of size `cell`: order[n] is the index
// of the n-th point. Deterministic: equal codes keep their index order.
std::vector<std::size_t> mortonOrder(const std::vector<vector>& x, double cell, int dim);

// The set with its particles in `order` (every field permuted alike).
ParticleSet permuted(const ParticleSet& set, const std::vector<std::size_t>& order);

} // namespace sph
