// sloshSPH: the mirror ghosts' wall repulsion (doc/robustness.md, "The wall leak"). A particle at d from
// a wall meets its own ghost at 2d, and that pair's pressure force (p_i + p_g) grad W(2d) vanishes as
// d -> 0, so nothing else holds a particle off the wall's last fraction of a spacing. Closer than
// range = rangeByDx dx, at depth s = range - d, it is pushed off with the acceleration
//   quadratic (walls { repulsionLaw quadratic; }, the default):  k s^2 / range,
//   linear (the former law):                                    k s,
// k = omega^2, omega = frequency c0/h: a penalty force as Monaghan's (1994) boundary force, but
// polynomial, so that its stiffness is bounded and the wallApproach limit of the step resolves it
// (dt <= 1/Omega while a particle is in the range, Omega^2 the law's stiffness: k for the linear law,
// 2 k s / range for the quadratic one, which holds the step only as deep as a particle goes; entry by at
// most maxWallApproachNumber of the range a step). Its barrier, (1/2) k range^2 (linear) or (1/3) k
// range^2 (quadratic), stops a normal speed of omega range (c0/4 at the defaults, h = 2 dx) or
// sqrt(2/3) of it. The solver's force pass books what push() is given (wall channel, the moving walls'
// share as external work). doc/robustness.md, "The wall leak" and "The quadratic law for the walls".
#pragma once

#include "caseProperties.H"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace sph
{

template<int D>
struct WallRepulsion
{
    using Vec = Eigen::Matrix<double, D, 1>;

    WallRepulsion(double dx, double h, double c0, double rangeByDx, double frequency, double maxCFL, double maxWallApproachNumber,
                  bool quadraticLaw)
        : range(rangeByDx * dx),
          stiffness(std::pow(frequency * c0 / h, 2)),
          acousticStep(maxCFL * h / c0),
          barrierSpeed(range * std::sqrt((quadraticLaw ? 2.0 / 3.0 : 1.0) * stiffness)),
          approachNumber(maxWallApproachNumber),
          quadratic(quadraticLaw)
    {
    }

    // The acceleration off the wall at depth s = range - d > 0 (d < 0 past the wall, in an RK stage).
    double acceleration(double s) const { return quadratic ? stiffness * s * s / range : stiffness * s; }
    // The speed that holds the step to 1/Omega in the range (dt <= approachNumber range / speed).
    double contactSpeed(double s) const
    {
        return approachNumber * range * std::sqrt(quadratic ? 2 * stiffness * s / range : stiffness);
    }

    // For a particle at x moving at dxdt (with its shifting) against walls at `offset` moving at Uw:
    // raises maxApproach to what limits the step, and calls push(a, upper, an) with the acceleration an
    // along axis a for each wall side within the range.
    template<class Push>
    void apply(const Tank& tank, const Vec& offset, const Vec& Uw, const Vec& x, const Vec& dxdt, double& maxApproach,
               Push&& push) const
    {
        for (int a = 0; a < D; ++a)
            for (int upper = 0; upper < 2; ++upper)
            {
                if (tank.side(a, upper) != BoundaryType::wall) continue;
                const double w = (upper ? tank.max[a] : tank.min[a]) + offset[a];
                const double d = upper ? w - x[a] : x[a] - w;
                // The speed towards the wall, up to the barrier's: a faster particle crosses whatever the
                // step, so the step is never held below maxWallApproachNumber/omega for it (the stop is
                // then checkState's).
                const double approach = std::min(barrierSpeed, (upper ? 1 : -1) * (dxdt[a] - Uw[a]));
                if (approach > 0 && d - range < approach * acousticStep) maxApproach = std::max(maxApproach, approach);
                if (d >= range) continue;
                // In the range, the speed that limits the step to 1/Omega: the contact resolved.
                const double s = range - d;
                maxApproach = std::max(maxApproach, contactSpeed(s));
                push(a, upper, acceleration(s) * (upper ? -1 : 1));
            }
    }

    double range, stiffness, acousticStep, barrierSpeed, approachNumber;
    bool quadratic;
};

} // namespace sph
