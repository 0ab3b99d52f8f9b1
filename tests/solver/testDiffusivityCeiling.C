// deltaLES density diffusion's ceiling, densityDiffusion { maxDelta M; }: nu^delta_i <= M h c0.
// Without it the surge toe of a dam break (a free-surface particle on the floor, whose renormalised
// velocity gradient is one-sided) sets nu^delta and holds the step 10 to 100 times below the acoustic
// one (doc/validation.md). The properties: the ceiling holds at every particle and every step's first
// stage (it is a switch held through the step, terms/stepSwitches.H), so the
// diffusion limit 0.125 h^2 / delta_ij can never fall below 0.125 h / (M c0); and where the flow's
// nu^delta stays under the ceiling the run is the uncapped run, bit for bit.
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <algorithm>

namespace
{

using namespace sph;
using namespace sph::testing;

constexpr double g = 9.81, rho0 = 1000, nu = 1e-6;

// A column 0.1 m wide and 0.2 m high collapsing in a 0.4 m tank, deltaALESPH at dx = 10 mm; returns
// the largest nu^delta seen and the smallest diffusion-limited step over `steps` steps.
struct CollapseResult
{
    double maxNuDelta = 0;
    double minDiffusionStep = 1e300;
    int diffusionBound = 0;
    FlowSolver<2>::State state;
};

CollapseResult collapse(const std::string& overrides, int steps, double c0)
{
    const double dx = 0.01;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.4, 0.3, 0), BoundaryType::wall);
    const vector gravity(0, -g, 0);
    FlowSolver<2> solver(makeSettings(tank, presetText("deltaALESPH", "particleShifting { Uref 2; }\n" + overrides), rho0,
                                      nu, c0, gravity),
                         latticeFluid(tank, vector::Zero(), vector(0.1, 0.2, 0), rho0, c0, gravity));
    CollapseResult r;
    double t = 0;
    for (int k = 0; k < steps; ++k)
    {
        t += solver.step(t, 1.0);
        // The ceiling is a switch held through a step (terms/stepSwitches.H): a particle under it at
        // the step's first stage keeps its own nu^delta in the later stages, however near the ceiling.
        // Where it holds exactly is an evaluation that decides: a step's first stage, which sets the
        // step, or a lone one as here.
        typename FlowSolver<2>::Derivative k1;
        typename FlowSolver<2>::StageInfo info;
        solver.evaluate(solver.state(), t, k1, info);
        const auto& nuD = solver.densityDiffusivity();
        r.maxNuDelta = std::max(r.maxNuDelta, *std::max_element(nuD.begin(), nuD.end()));
        if (solver.lastBindingLimit() == FlowSolver<2>::TimeStepLimit::diffusion)
        {
            ++r.diffusionBound;
            r.minDiffusionStep = std::min(r.minDiffusionStep, solver.lastStableDeltaT());
        }
    }
    r.state = solver.state();
    return r;
}

} // namespace

// 300 steps take the column into its collapse (about 0.1 s at the acoustic step h/c0 = 3.3e-4 s), where the
// toe runs along the floor. Uncapped, nu^delta there exceeds 0.1 h c0 and the diffusion limit binds (this is
// the measured failure, so the test shows the ceiling is what changes it); with maxDelta 0.1 it never
// exceeds the ceiling (min() is exact) and the diffusion limit never binds below 1.25 h/c0, above the
// acoustic limit at the preset's maxCFL 1.
TEST(DiffusivityCeiling, HoldsAtEveryParticleAndKeepsTheDiffusionLimitAboveTheAcousticOne)
{
    const double c0 = 30, h = 0.02;
    const CollapseResult uncapped = collapse("densityDiffusion { maxDelta 0; }", 300, c0);
    std::cout << "uncapped: max nu^delta " << uncapped.maxNuDelta << " m^2/s (0.1 h c0 = " << 0.1 * h * c0
              << "), diffusion limit bound " << uncapped.diffusionBound << " of 300 steps, down to "
              << uncapped.minDiffusionStep << " s\n";
    EXPECT_GT(uncapped.maxNuDelta, 0.1 * h * c0);
    const CollapseResult capped = collapse("densityDiffusion { maxDelta 0.1; }", 300, c0);
    std::cout << "maxDelta 0.1: max nu^delta " << capped.maxNuDelta << ", diffusion limit bound " << capped.diffusionBound
              << " of 300 steps\n";
    EXPECT_LE(capped.maxNuDelta, 0.1 * h * c0);
    EXPECT_GT(capped.maxNuDelta, 0);  // the term is on
    EXPECT_EQ(capped.diffusionBound, 0);
}

// Still water: nu^delta is the lattice's noise, far below the ceiling, so the ceiling changes nothing:
// the same state bit for bit after 200 steps (a min() that always returns its first argument).
TEST(DiffusivityCeiling, ChangesNothingWhereTheFlowStaysUnderIt)
{
    const double c0 = 30;
    auto still = [&](const std::string& overrides) {
        const double dx = 0.01;
        const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.2, 0.15, 0), BoundaryType::wall);
        const vector gravity(0, -g, 0);
        FlowSolver<2> solver(makeSettings(tank, presetText("deltaALESPH", "particleShifting { Uref 1; }\n" + overrides),
                                          rho0, nu, c0, gravity),
                             latticeFluid(tank, vector::Zero(), vector(0.2, 0.1, 0), rho0, c0, gravity));
        double t = 0, maxNuD = 0;
        for (int k = 0; k < 200; ++k)
        {
            t += solver.step(t, 1.0);
            const auto& nuD = solver.densityDiffusivity();
            maxNuD = std::max(maxNuD, *std::max_element(nuD.begin(), nuD.end()));
        }
        return std::make_pair(solver.state(), maxNuD);
    };
    const auto [a, maxNuD] = still("densityDiffusion { maxDelta 0; }");
    const auto [b, unused] = still("densityDiffusion { maxDelta 0.1; }");
    EXPECT_LT(maxNuD, 0.1 * 0.02 * c0);  // under the ceiling throughout, so the comparison is meaningful
    ASSERT_EQ(a.x.size(), b.x.size());
    for (std::size_t i = 0; i < a.x.size(); ++i)
    {
        ASSERT_EQ(a.x[i], b.x[i]) << i;
        ASSERT_EQ(a.u[i], b.u[i]) << i;
        ASSERT_EQ(a.rho[i], b.rho[i]) << i;
    }
}
