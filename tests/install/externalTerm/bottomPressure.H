// The bottom pressure of still water: the fitted p(y = 0) of p = a + b y over the particles below yMax
// (above it, the free surface's truncated kernels bend the profile). Used by tests/solver/testHydrostatic.C
// and, built against an installed sloshSPH, by externalTermCheck.C.
#pragma once

#include "particleSet.H"

#include <Eigen/Dense>

namespace sph
{

inline double bottomPressure(const ParticleSet& set, double yMax)
{
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        const double y = set.positions()[i][1];
        if (y > yMax) continue;
        const Eigen::Vector2d row(1.0, y);
        A += row * row.transpose();
        b += row * set.scalarField("p")[i];
    }
    return A.ldlt().solve(b)[0];
}

} // namespace sph
