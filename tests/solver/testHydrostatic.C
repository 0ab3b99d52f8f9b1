// Hydrostatic tank (validation.md 2(a)): water at rest in a walled tank must stay at rest, with the
// pressure p = rho0 g (H - y), no drift of its free surface over many acoustic periods, and its mass
// exactly conserved. 2D with deltaSPH and deltaALESPH; every preset also in 3D at a coarse resolution.
#include "solverTestCases.H"

#include "install/externalTerm/bottomPressure.H"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

constexpr double rho0 = 1000, g = 9.81, nu = 1e-6;

// The mean free-surface level of a rectangular column of water: twice its centre of mass height. It
// does not care which particle is on top, so shifting's rearrangements of the surface layer do not
// count as drift, while any net rise or fall of the water does.
template<int D>
double surfaceHeight(const FlowSolver<D>& solver, double)
{
    double my = 0, m = 0;
    for (std::size_t i = 0; i < solver.size(); ++i)
    {
        my += solver.mass()[i] * solver.state().x[i][1];
        m += solver.mass()[i];
    }
    return 2 * my / m;
}

struct HydrostaticResult
{
    double bottomPressureRatio;  // fitted p(0) / (rho0 g H)
    double surfaceSettling;      // change of the surface height over the first half of the run, in dx
    double surfaceDrift;         // change over the second half (after settling), in dx
    double maxSpeed;             // |u|max at the end, over sqrt(g H)
    double massChange;
    std::size_t particles;
};

template<int D>
HydrostaticResult runTank(const std::string& schemes, double dx, double width, double H, double c0, double endTime)
{
    const vector top(width, 1.5 * H, D == 3 ? width : 0.0);
    const Tank tank = boxTank(D, dx, vector::Zero(), top, BoundaryType::wall);
    const vector gravity(0, -g, 0);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(width, H, D == 3 ? width : 0.0), rho0, c0, gravity);
    FlowSolver<D> solver(makeSettings(tank, schemes, rho0, nu, c0, gravity), fluid);
    double mass0 = 0;
    for (double m : solver.mass()) mass0 += m;
    const double surface0 = surfaceHeight(solver, dx);
    double surfaceHalf = surface0;
    bool halfway = false;
    double t = 0;
    // The pressure is averaged over the last fifth of the run: acoustic waves of period 2H/c0 ride on it.
    double pSum = 0;
    long pCount = 0;
    while (t < endTime - 1e-12)
    {
        t += solver.step(t, (halfway ? endTime : 0.5 * endTime) - t);
        if (!halfway && t >= 0.5 * endTime)
        {
            surfaceHalf = surfaceHeight(solver, dx);
            halfway = true;
        }
        if (t > 0.8 * endTime)
        {
            pSum += bottomPressure(solver.toParticleSet(), H - 2 * dx);  // install/externalTerm/bottomPressure.H
            ++pCount;
        }
    }
    double mass = 0;
    for (double m : solver.mass()) mass += m;
    HydrostaticResult r;
    r.bottomPressureRatio = pSum / pCount / (rho0 * g * H);
    r.surfaceSettling = (surfaceHalf - surface0) / dx;
    r.surfaceDrift = (surfaceHeight(solver, dx) - surfaceHalf) / dx;
    r.maxSpeed = solver.diagnostics().UMax / std::sqrt(g * H);
    r.massChange = mass - mass0;
    r.particles = solver.size();
    std::cout << "bottom p / (rho g H) = " << r.bottomPressureRatio << ", surface settles by " << r.surfaceSettling
              << " dx then drifts by " << r.surfaceDrift << " dx, |u|max / sqrt(gH) = " << r.maxSpeed << ", " << r.particles << " particles\n";
    return r;
}

class Hydrostatic2D : public ::testing::TestWithParam<std::string>
{
};

TEST_P(Hydrostatic2D, PressureSurfaceAndMass)
{
    // H/dx = 20, c0 = 15 m/s (1.5 times 10 sqrt(gH)), 1 s = 75 acoustic periods 2H/c0.
    const double H = 0.1, dx = 0.005;
    const std::string preset = GetParam();
    const std::string schemes = presetText(preset, preset == "deltaALESPH" ? "particleShifting { Uref 1; }" : "");
    const auto r = runTank<2>(schemes, dx, 0.2, H, 15.0, 1.0);
    // The bound: 1 % of rho g H.
    EXPECT_NEAR(r.bottomPressureRatio, 1.0, 0.01);
    // "No spurious drift": the mean level moves by less than a fiftieth of a spacing over each half
    // of the run (measured: under 1e-3 dx; a fiftieth is far below anything visible and far above
    // the column's elastic settling, rho g H/(2 c0^2) H ~ 0.04 dx, had the start not been hydrostatic).
    EXPECT_LT(std::abs(r.surfaceSettling), 0.02);
    EXPECT_LT(std::abs(r.surfaceDrift), 0.02);
    // At rest: spurious velocities below 1 % of the gravity-wave speed.
    EXPECT_LT(r.maxSpeed, 0.01);
    EXPECT_EQ(r.massChange, 0.0);  // masses are constant per particle: exactly
}

INSTANTIATE_TEST_SUITE_P(Presets, Hydrostatic2D, ::testing::Values("deltaSPH", "deltaALESPH"));

class Hydrostatic3D : public ::testing::TestWithParam<std::string>
{
};

TEST_P(Hydrostatic3D, EveryPresetRunsIn3D)
{
    // 8 x 8 x 6 particles (H/dx = 6): coarse, so the bounds are looser than in 2D and say only that the
    // scheme runs and stays hydrostatic.
    const double H = 0.045, dx = 0.0075;
    const std::string preset = GetParam();
    const std::string schemes = presetText(preset, preset == "deltaALESPH" ? "particleShifting { Uref 1; }" : "");
    const auto r = runTank<3>(schemes, dx, 0.06, H, 10.0, 0.2);
    // 2 %: the pressure fit over six layers with a kernel that sees the walls from every particle
    // (measured: within 1 %).
    EXPECT_NEAR(r.bottomPressureRatio, 1.0, 0.02);
    EXPECT_LT(std::abs(r.surfaceSettling), 0.02);
    EXPECT_LT(std::abs(r.surfaceDrift), 0.02);
    EXPECT_LT(r.maxSpeed, 0.05);
    EXPECT_EQ(r.massChange, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Presets, Hydrostatic3D,
                         ::testing::Values("standardSPH", "deltaSPH", "deltaLESSPH", "deltaALESPH"));

} // namespace
