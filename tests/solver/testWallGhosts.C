// The mirror ghosts of the tank walls (Colagrossi & Landrini 2003; physics.md, walls): a few particles
// near the walls, edges and corners of a box tank; after evaluate every ghost is checked against the
// mirror image of its parent:
//   * position: reflected across each wall within one support radius, one wall per axis, and every
//     combination of them (the point reflection through a corner in 2D, edges and corners in 3D);
//     no ghost for a wall further than the support radius;
//   * free slip: the velocity component normal to each reflecting wall reversed relative to the wall's
//     velocity, u_g,a = 2 U_w,a - u_a, the tangential ones kept; the viscous velocity the same;
//   * no slip: the viscous velocity 2 U_w - u (= -u for a fixed wall), the continuity/pressure one free-slip;
//   * pressure: p_parent + rho0 f . (x_g - x_parent), f = g - a_T the body force in the walls' frame.
// The tank frame at rest (2D and 3D) and the inertial frame with a swaying tank (2D): the walls at
// their moved position, the wall velocity U_w = A w sin(wt) along x.
#include "solverTestCases.H"
#include "dictionary.H"
#include "flowSolver.H"
#include "sphSchemes.H"
#include "tankMotion.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace
{


constexpr double rho0 = 1000, c0 = 20, dx = 0.05;  // h = 0.1, support 0.2

struct WallCase
{
    int dim = 2;
    bool noSlip = false;
    MotionProperties motion;
    double t = 0;
    vector gravity = vector::Zero();
    std::vector<vector> x, u;
    std::vector<double> rho;
};

template<int D>
void checkGhosts(const WallCase& c)
{
    using Vec = typename FlowSolver<D>::Vec;
    FlowSettings settings;
    settings.transport = TransportProperties{rho0, 1e-6, c0};
    settings.gravity = c.gravity;
    settings.motion = c.motion;
    settings.tank.dimension = D;
    settings.tank.dx = dx;
    settings.tank.min = vector::Zero();
    settings.tank.max = vector(1, 1, D == 3 ? 1 : 0);
    settings.tank.boundary.fill(BoundaryType::wall);
    const std::string text = sph::testing::presetText("deltaSPH") + (c.noSlip ? "\nwalls { type noSlip; }\n" : "\n");
    settings.schemes = SphSchemes::read(Dictionary::parse(text), dx, D, settings.transport.nu, c0);

    ParticleSet set;
    set.positions() = c.x;
    set.vectorField("U") = c.u;
    set.scalarField("rho") = c.rho;
    auto& p = set.scalarField("p");
    auto& m = set.scalarField("m");
    auto& id = set.labelField("id");
    for (std::size_t i = 0; i < c.x.size(); ++i)
    {
        p.push_back(c0 * c0 * (c.rho[i] - rho0));
        m.push_back(rho0 * std::pow(dx, D));
        id.push_back(static_cast<label>(i));
    }
    FlowSolver<D> solver(settings, set);
    typename FlowSolver<D>::Derivative k;
    typename FlowSolver<D>::StageInfo info;
    solver.evaluate(solver.state(), c.t, k, info);

    const double support = 2 * settings.schemes.h;
    const std::size_t N = solver.size();
    ASSERT_EQ(solver.firstGhost(), N) << "no periodic sides: no images";
    const auto& xs = solver.sourcePositions();
    const auto& us = solver.sourceVelocities();
    const auto& uvs = solver.sourceViscousVelocities();
    const auto& ps = solver.sourcePressures();
    const auto& parent = solver.sourceParents();

    // The walls and their motion: x_wall = tank +- offset(t), U_w = A w sin(wt) d (inertial frame only).
    Vec offset = Vec::Zero(), Uw = Vec::Zero();
    const auto& tm = c.motion.motion;
    if (c.motion.frame == Frame::inertial)
        for (int a = 0; a < D; ++a)
        {
            offset[a] = tm.displacement(c.t) * tm.direction()[a];
            Uw[a] = tm.velocity(c.t) * tm.direction()[a];
        }
    // Check our helpers against the solver's (they are the only moving-wall input to the ghosts).
    EXPECT_LT((solver.wallOffset(c.t) - offset).norm(), 1e-15);
    EXPECT_LT((solver.wallVelocity(c.t) - Uw).norm(), 1e-15);
    Vec fWall = Vec::Zero();
    for (int a = 0; a < D; ++a) fWall[a] = c.gravity[a] - tm.acceleration(c.t) * tm.direction()[a];

    // Expected ghosts per parent: for each axis none, the lower or the upper wall if within the
    // support; every combination except "none at all".
    std::map<int, std::vector<std::size_t>> ghostsOf;
    // Only the active sources: the neighbour skin also plans the ghosts of particles near a wall,
    // switched off where the rule leaves them out (FlowSolver::sourceActive).
    const auto& active = solver.sourceActive();
    std::size_t activeGhosts = 0;
    for (std::size_t g = N; g < xs.size(); ++g)
        if (active[g]) { ghostsOf[parent[g]].push_back(g); ++activeGhosts; }
    std::size_t expectedTotal = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
        const Vec xi = solver.state().x[i], ui = solver.state().u[i];
        const double pi = c0 * c0 * (solver.state().rho[i] - rho0);
        std::vector<std::vector<int>> options(D);  // per axis: 0 none, -1 lower, +1 upper
        for (int a = 0; a < D; ++a)
        {
            options[a].push_back(0);
            const double lo = settings.tank.min[a] + offset[a], hi = settings.tank.max[a] + offset[a];
            if (xi[a] - lo < support) options[a].push_back(-1);
            if (hi - xi[a] < support) options[a].push_back(+1);
        }
        std::vector<std::vector<int>> combos{{}};
        for (int a = 0; a < D; ++a)
        {
            std::vector<std::vector<int>> next;
            for (const auto& cmb : combos)
                for (int o : options[a])
                {
                    auto e = cmb;
                    e.push_back(o);
                    next.push_back(e);
                }
            combos = next;
        }
        const auto& mine = ghostsOf[static_cast<int>(i)];
        std::vector<bool> used(mine.size(), false);
        for (const auto& cmb : combos)
        {
            if (std::all_of(cmb.begin(), cmb.end(), [](int o) { return o == 0; })) continue;
            ++expectedTotal;
            Vec xg = xi, ug = ui;
            for (int a = 0; a < D; ++a)
            {
                if (cmb[a] == 0) continue;
                const double w = (cmb[a] < 0 ? settings.tank.min[a] : settings.tank.max[a]) + offset[a];
                xg[a] = 2 * w - xi[a];
                ug[a] = 2 * Uw[a] - ui[a];  // the normal velocity relative to the wall reverses
            }
            // Find the ghost at that position (positions are exact to a few ulp of O(1) coordinates).
            std::size_t found = xs.size();
            for (std::size_t q = 0; q < mine.size(); ++q)
                if (!used[q] && (xs[mine[q]] - xg).norm() < 1e-12) { found = mine[q]; used[q] = true; break; }
            std::ostringstream what;
            what << "parent " << i << " at (" << xi.transpose() << "), mirror combination (";
            for (int o : cmb) what << ' ' << o;
            what << " ) at t = " << c.t;
            ASSERT_LT(found, xs.size()) << what.str() << ": no ghost at (" << xg.transpose() << ")";
            // Velocities: the same arithmetic as the definition, to round-off of O(1) values.
            EXPECT_LT((us[found] - ug).norm(), 1e-12) << what.str() << ": ghost velocity " << us[found].transpose()
                                                      << ", expected " << ug.transpose();
            const Vec uvExpected = c.noSlip ? Vec(2 * Uw - ui) : ug;
            EXPECT_LT((uvs[found] - uvExpected).norm(), 1e-12) << what.str() << ": viscous velocity "
                                                               << uvs[found].transpose() << ", expected "
                                                               << uvExpected.transpose();
            // Hydrostatic correction; the pressure is O(100) Pa: 1e-9 is round-off.
            const double pExpected = pi + rho0 * fWall.dot(xg - xi);
            EXPECT_NEAR(ps[found], pExpected, 1e-9) << what.str();
        }
        EXPECT_EQ(mine.size(), static_cast<std::size_t>(std::count(used.begin(), used.end(), true)))
            << "parent " << i << " has ghosts no wall accounts for";
    }
    EXPECT_EQ(activeGhosts, expectedTotal);
}

// Particles: at a wall, in a corner (two walls), one just inside and one just outside the support of
// a wall, one in the middle (no ghosts), and the opposite corner.
WallCase case2D()
{
    WallCase c;
    c.dim = 2;
    c.gravity = vector(0, -9.81, 0);
    c.x = {vector(0.03, 0.5, 0), vector(0.5, 0.07, 0), vector(0.04, 0.06, 0), vector(0.93, 0.95, 0),
           vector(1 - 0.19, 0.45, 0), vector(0.5, 1 - 0.21, 0), vector(0.5, 0.5, 0), vector(0.12, 0.15, 0)};
    c.u = {vector(0.3, -0.2, 0), vector(-0.1, 0.4, 0), vector(0.25, 0.15, 0), vector(-0.3, 0.2, 0),
           vector(0.05, -0.35, 0), vector(0.2, 0.1, 0), vector(0.0, 0.0, 0), vector(-0.2, -0.3, 0)};
    c.rho = {1000.2, 1000.5, 999.8, 1000.1, 1000.3, 999.9, 1000.0, 1000.4};
    return c;
}

TEST(WallGhosts, FreeSlipTankFrame2D) { checkGhosts<2>(case2D()); }

TEST(WallGhosts, NoSlipTankFrame2D)
{
    WallCase c = case2D();
    c.noSlip = true;
    checkGhosts<2>(c);
}

TEST(WallGhosts, FreeSlipTankFrame3D)
{
    WallCase c;
    c.dim = 3;
    c.gravity = vector(0, 0, -9.81);
    // A corner (7 ghosts), an edge (3), a face (1), an opposite corner, the middle.
    c.x = {vector(0.03, 0.05, 0.07), vector(0.04, 0.5, 0.06), vector(0.5, 0.5, 0.02), vector(0.95, 0.85, 0.9),
           vector(0.5, 0.5, 0.5)};
    c.u = {vector(0.1, -0.2, 0.3), vector(-0.3, 0.1, 0.2), vector(0.2, 0.2, -0.1), vector(0.4, -0.1, 0.05),
           vector(0.1, 0.1, 0.1)};
    c.rho = {1000.3, 999.7, 1000.1, 1000.6, 1000.0};
    checkGhosts<3>(c);
}

TEST(WallGhosts, NoSlipTankFrame3D)
{
    WallCase c;
    c.dim = 3;
    c.noSlip = true;
    c.gravity = vector(0, 0, -9.81);
    c.x = {vector(0.03, 0.05, 0.07), vector(0.96, 0.5, 0.94)};
    c.u = {vector(0.1, -0.2, 0.3), vector(-0.3, 0.1, 0.2)};
    c.rho = {1000.3, 999.7};
    checkGhosts<3>(c);
}

// The inertial frame, the tank swaying harmonically along x: X = A (1 - cos wt). At t = 0.3 s the
// walls have moved by 0.0655 and move at 0.30 m/s; the particles are placed near the moved walls.
WallCase swayCase(bool noSlip)
{
    WallCase c;
    c.dim = 2;
    c.noSlip = noSlip;
    c.gravity = vector(0, -9.81, 0);
    c.motion.frame = Frame::inertial;
    const double A = 0.05, w = 2 * M_PI;
    c.motion.motion = TankMotion::harmonic(A, w, vector::UnitX(), TankMotion::Kind::harmonicSway);
    c.t = 0.3;
    const double X = A * (1 - std::cos(w * c.t));
    c.x = {vector(X + 0.03, 0.5, 0), vector(X + 1 - 0.05, 0.6, 0), vector(X + 0.04, 0.06, 0),
           vector(X + 0.95, 0.93, 0), vector(X + 0.5, 0.08, 0), vector(X + 0.21, 0.5, 0)};
    c.u = {vector(0.1, -0.2, 0), vector(0.5, 0.1, 0), vector(0.2, 0.3, 0), vector(0.35, -0.25, 0),
           vector(0.3, -0.05, 0), vector(0.3, 0, 0)};
    c.rho = {1000.2, 1000.1, 1000.4, 999.9, 1000.3, 1000.0};
    return c;
}

TEST(WallGhosts, FreeSlipInertialFrameSwayingTank)
{
    const WallCase c = swayCase(false);
    // Sanity of the setup: the walls really moved, and the side walls move.
    ASSERT_GT(c.motion.motion.displacement(c.t), 0.05);
    ASSERT_GT(c.motion.motion.velocity(c.t), 0.2);
    checkGhosts<2>(c);
}

TEST(WallGhosts, NoSlipInertialFrameSwayingTank) { checkGhosts<2>(swayCase(true)); }

} // namespace
