#include "mortonOrder.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <type_traits>
#include <stdexcept>

namespace sph
{

namespace
{

// Spreads the low bits of v so that `gaps` zero bits follow each (1 in 2D, 2 in 3D).
std::uint64_t spread(std::uint64_t v, int dim)
{
    std::uint64_t r = 0;
    const int bits = dim == 3 ? 21 : 31;
    v = std::min<std::uint64_t>(v, (std::uint64_t(1) << bits) - 1);
    for (int b = 0; b < bits; ++b) r |= ((v >> b) & 1u) << (dim * b);
    return r;
}

} // namespace

std::uint64_t mortonCode(std::uint64_t i, std::uint64_t j, std::uint64_t k, int dim)
{
    std::uint64_t c = spread(i, dim) | spread(j, dim) << 1;
    if (dim == 3) c |= spread(k, dim) << 2;
    return c;
}

std::vector<std::size_t> mortonOrder(const std::vector<vector>& x, double cell, int dim)
{
    if (!(cell > 0)) throw std::invalid_argument("mortonOrder: the cell size must be positive");
    vector lo = vector::Constant(HUGE_VAL);
    for (const auto& p : x) lo = lo.cwiseMin(p);
    std::vector<std::uint64_t> code(x.size());
    for (std::size_t n = 0; n < x.size(); ++n)
    {
        auto index = [&](int a) { return static_cast<std::uint64_t>(std::floor((x[n][a] - lo[a]) / cell)); };
        code[n] = mortonCode(index(0), index(1), dim == 3 ? index(2) : 0, dim);
    }
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return code[a] < code[b]; });
    return order;
}

ParticleSet permuted(const ParticleSet& set, const std::vector<std::size_t>& order)
{
    if (order.size() != set.size()) throw std::invalid_argument("permuted: the order's length is not the set's size");
    ParticleSet out(set.name());
    auto apply = [&](const auto& field) {
        std::remove_cv_t<std::remove_reference_t<decltype(field)>> r(field.size());
        for (std::size_t n = 0; n < order.size(); ++n) r[n] = field[order[n]];
        return r;
    };
    for (const auto& [name, f] : set.scalarFields()) out.scalarField(name) = apply(f);
    for (const auto& [name, f] : set.vectorFields()) out.vectorField(name) = apply(f);
    for (const auto& [name, f] : set.labelFields()) out.labelField(name) = apply(f);
    return out;
}

} // namespace sph
