// Neighbour lists with a skin (FlowSolver::setNeighbourSkin): built over support + skin, kept while no
// source has moved more than half the skin, filtered to the support at every stage in source order.
// The identity tested: the pairs of every stage and the order of every sum are those of lists built
// at that stage, so a run is bit-identical whatever the skin (0 builds at every evaluation), while the
// lists are kept over several stages and rebuilt several times. It fails on a list that misses a pair
// (a rebuild criterion above skin/2, the walls' motion left out of it), on a ghost or image missing
// from the plan (no margin) or active where the rule has none, and on an order that depends on the
// build. Cases (deltaSPH, whose step stays near dt = 1e-3 s): a collapsing column, a swaying tank in the
// inertial frame (the ghosts move with the walls), a periodic channel (images, wraps), fixed wall
// particles (their own lists).
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

namespace
{

using namespace sph;
using namespace sph::testing;

constexpr double rho0 = 1000, c0 = 20, nu = 1e-6, dx = 0.01;  // h = 2 dx, support 0.04

struct ListCase
{
    std::string name, preset, overrides;
    Tank tank;
    MotionProperties motion;
    vector fluidMax;
    double uX = 0;      // initial velocity along x (the periodic channel)
    int steps = 120;    // 0.12 s: enough for several rebuilds
    bool wallParticles = false;
};

struct ListRun
{
    FlowSolver<2>::State state;
    ChannelArray works;
    long evaluations = 0, builds = 0;
    std::size_t listEntries = 0;  // neighbourListEntries() at the end
};

ListRun run(const ListCase& c, double skin, int steps)
{
    const vector g(0, -9.81, 0);
    FlowSettings settings = makeSettings(c.tank, presetText(c.preset, c.overrides), rho0, nu, c0, g);
    settings.motion = c.motion;
    FlowSolver<2> solver(settings, latticeFluid(c.tank, vector::Zero(), c.fluidMax, rho0, c0, g));
    if (c.wallParticles)
    {
        ParticleSet walls("walls");
        const vector& hi = c.tank.max;
        for (double y = -3.5 * dx; y < hi[1]; y += dx)
            for (double x = -3.5 * dx; x < hi[0] + 4 * dx; x += dx)
                if (x < 0 || x > hi[0] || y < 0) walls.positions().push_back(vector(x, y, 0));
        solver.setWallParticles(walls);
    }
    solver.setNeighbourSkin(skin);
    for (std::size_t i = 0; i < solver.size(); ++i)
        solver.state().u[i][0] = c.uX * (1 + 0.3 * std::sin(40 * solver.state().x[i][1]));
    double t = 0;
    for (int n = 0; n < steps; ++n) t += solver.step(t, 1e-3);
    return ListRun{solver.state(), solver.works(), solver.phaseTimes().evaluations, solver.phaseTimes().neighbourBuilds,
                   solver.neighbourListEntries()};
}

class NeighbourLists : public ::testing::TestWithParam<ListCase>
{
};

TEST_P(NeighbourLists, ResultsDoNotDependOnTheSkin)
{
    const ListCase& c = GetParam();
    const int steps = c.steps;
    const double h = 2 * dx;
    const ListRun everyStage = run(c, 0, steps);
    ASSERT_EQ(everyStage.builds, everyStage.evaluations) << "skin 0 builds at every evaluation";
    for (const double skin : {0.5 * h, 2 * h})
    {
        const ListRun kept = run(c, skin, steps);
        // The identity is only tested where lists are kept over stages and rebuilt as particles move.
        EXPECT_LT(kept.builds, kept.evaluations / 3) << c.name << ", skin " << skin;
        std::cout << c.name << ", skin " << skin << ": " << kept.builds << " builds in " << kept.evaluations << " evaluations\n";
        EXPECT_GT(kept.builds, 2) << c.name << ", skin " << skin << ": the particles should move past the skin";
        const auto& a = everyStage.state;
        const auto& b = kept.state;
        ASSERT_EQ(a.x.size(), b.x.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.x.size(); ++i)
            differing += !(a.x[i] == b.x[i] && a.u[i] == b.u[i] && a.rho[i] == b.rho[i]);
        // Bit-identical: the same pairs summed in the same order.
        EXPECT_EQ(differing, 0u) << c.name << ", skin " << skin << ": particles differ from lists built at every stage";
        for (int k = 0; k < channelCount(); ++k)
            EXPECT_EQ(everyStage.works[k], kept.works[k]) << c.name << ", skin " << skin << ", channel " << k;
        // Memory: with a skin two lists of the kept size are held (the kept one, about (1 + skin/2h)^2
        // times the stage pairs in 2D, and the stage one sized like it); without a skin only the stage
        // list. So skin 0 must hold under half of what a kept list of skin h/2 holds (with two lists
        // at skin 0, as before the single-list build, the ratio would be 2 / (2 x 1.56) = 0.64).
        EXPECT_LT(2 * everyStage.listEntries, kept.listEntries) << c.name << ", skin " << skin;
    }
}

ListCase collapse()
{
    ListCase c;
    c.name = "collapse";
    c.preset = "deltaSPH";
    c.tank = boxTank(2, dx, vector::Zero(), vector(0.4, 0.3, 0), BoundaryType::wall);
    c.fluidMax = vector(0.1, 0.2, 0);
    return c;
}

ListCase swayingTank()
{
    ListCase c = collapse();
    c.name = "swayingTank";
    c.fluidMax = vector(0.4, 0.1, 0);
    c.motion.frame = Frame::inertial;
    // 0.04 m at 2 Hz: the walls move at up to 0.5 m/s, half a support radius in 0.04 s.
    c.motion.motion = TankMotion::harmonic(0.04, 4 * M_PI, vector::UnitX(), TankMotion::Kind::harmonicSway);
    return c;
}

ListCase periodicChannel()
{
    ListCase c = collapse();
    c.name = "periodicChannel";
    c.tank.max = vector(0.2, 0.15, 0);
    c.tank.boundary[0] = c.tank.boundary[1] = BoundaryType::periodic;
    c.fluidMax = vector(0.2, 0.1, 0);
    c.uX = 1;  // 0.12 m in 120 steps: most particles wrap
    return c;
}

ListCase wallParticles()
{
    ListCase c = collapse();
    c.name = "wallParticles";
    c.overrides = "walls { model fixedParticles; }";
    c.wallParticles = true;
    return c;
}

INSTANTIATE_TEST_SUITE_P(Cases, NeighbourLists,
                         ::testing::Values(collapse(), swayingTank(), periodicChannel(), wallParticles()),
                         [](const ::testing::TestParamInfo<ListCase>& info) { return info.param.name; });

// The build's cells (FlowSolver::buildCellsPerRadius, a fraction of the radius, each row cut to the
// sphere) must find every pair within the support: the stage lists against a search over all pairs,
// on a jittered lattice (distances of every value near the support, particles on every side of a cell
// face) with the walls' ghosts, in 2D and 3D, with and without a skin. A row or a cell cut too short
// loses pairs near the support and the counts differ.
template<int D>
void checkPairsAgainstAllPairs(double skinByH)
{
    const double H = 0.1;
    const vector hi(0.16, 0.16, D == 3 ? 0.08 : 0.0);
    const Tank tank = boxTank(D, dx, vector::Zero(), hi, BoundaryType::wall);
    const vector g(0, -9.81, 0);
    FlowSolver<D> solver(makeSettings(tank, presetText("deltaSPH"), rho0, nu, c0, g),
                         latticeFluid(tank, vector::Zero(), vector(hi[0], H, hi[2]), rho0, c0, g));
    const double h = solver.settings().schemes.h, support = 2 * h;
    solver.setNeighbourSkin(skinByH * h);
    for (std::size_t i = 0; i < solver.size(); ++i)
        for (int a = 0; a < D; ++a)  // a fixed jitter of up to 0.3 dx, inside the tank
            solver.state().x[i][a] += 0.3 * dx * std::sin(12.9898 * i + 78.233 * a);
    typename FlowSolver<D>::Derivative out;
    typename FlowSolver<D>::StageInfo info;
    solver.evaluate(solver.state(), 0, out, info);
    const auto& xs = solver.sourcePositions();
    const auto& active = solver.sourceActive();
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < solver.size(); ++i)
        for (std::size_t k = 0; k < xs.size(); ++k)
            if (k != i && active[k] && (xs[k] - xs[i]).squaredNorm() < support * support) ++pairs;
    ASSERT_GT(xs.size(), solver.size()) << "the walls' ghosts take part";
    EXPECT_EQ(solver.neighbourPairs(), pairs) << D << "D, skin " << skinByH << " h";
}

TEST(NeighbourLists, StagePairsAreEveryPairWithinTheSupport)
{
    for (double skin : {0.0, 0.5})
    {
        checkPairsAgainstAllPairs<2>(skin);
        checkPairsAgainstAllPairs<3>(skin);
    }
}

} // namespace
