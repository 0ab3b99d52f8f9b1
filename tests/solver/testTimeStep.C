// The time-step controller names the limit that holds (acoustic, viscous, density diffusion, force),
// and takes the smallest of them: each case below makes one limit the smallest and checks both.
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

TEST(TimeStep, TheSmallestLimitHoldsAndIsNamed)
{
    const double dx = 0.01, c0 = 10, nu = 1e-6;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.1, 0.05, 0), 1000, c0, vector::Zero());
    FlowSolver<2> solver(makeSettings(tank, presetText("deltaSPH"), 1000, nu, c0, vector::Zero()), fluid);
    const double h = solver.settings().schemes.h;
    using L = FlowSolver<2>::TimeStepLimit;
    L binding;

    FlowSolver<2>::StageInfo info;
    EXPECT_DOUBLE_EQ(solver.stableDeltaT(info, &binding), h / c0);  // maxCFL 1
    EXPECT_EQ(binding, L::acoustic);

    info.maxNuT = 10 * h * c0;  // the viscous limit 0.125 h^2/nu is then 80 times below h/c0
    EXPECT_NEAR(solver.stableDeltaT(info, &binding), 0.125 * h * h / (nu + info.maxNuT), 1e-15);
    EXPECT_EQ(binding, L::viscous);

    info.maxNuDelta = 100 * h * c0;
    EXPECT_NEAR(solver.stableDeltaT(info, &binding), 0.125 * h * h / info.maxNuDelta, 1e-15);
    EXPECT_EQ(binding, L::diffusion);

    info.maxAcceleration = 1e12;  // 0.25 sqrt(h / a) is far below the rest
    EXPECT_NEAR(solver.stableDeltaT(info, &binding), 0.25 * std::sqrt(h / 1e12), 1e-15);
    EXPECT_EQ(binding, L::force);
    EXPECT_STREQ(FlowSolver<2>::limitName(L::diffusion), "densityDiffusion");
}

} // namespace
