// sloshSPH: fields of the fluid particles at arbitrary points, by kernel interpolation with Shepard
// normalisation (Shepard 1968; the usual SPH probe, e.g. Crespo et al. 2015's gauges):
//
//   f(x) = sum_j f_j W(x - x_j) V_j / sum_j W(x - x_j) V_j,   V_j = m_j / rho_j,
//
// over the fluid particles within the kernel's support of x. The denominator (the kernel sum) is the
// share of the support the fluid fills: about 1 inside the fluid, 1/2 at a flat free surface or a wall,
// 0 in air. A cell list of one support radius is built once per sample time.
#pragma once

#include "flowView.H"

#include <functional>
#include <vector>

namespace sph
{

class ParticleInterpolation
{
public:
    explicit ParticleInterpolation(const FlowView& view);

    // The kernel sum at x (the Shepard denominator).
    double kernelSum(const vector& x) const;
    // Shepard-normalised p and U at x, and the kernel sum; false (p and U untouched) where the kernel
    // sum is below minSum.
    bool interpolate(const vector& x, double minSum, double& p, vector& U, double& kernelSum) const;

private:
    const FlowView& view_;
    double support_;
    vector lo_;
    std::array<long, 3> n_{1, 1, 1};
    std::vector<std::size_t> cellStart_, cellParticles_;
    std::vector<vector> x_;
    std::vector<double> V_;

    void forNeighbours(const vector& x, const std::function<void(std::size_t, double)>& visit) const;
};

} // namespace sph
