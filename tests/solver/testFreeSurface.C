// Marrone et al. 2010 free-surface detection (freeSurface marrone, the deltaALESPH preset) on patches of
// fluid at rest in a large open box with no gravity: a rectangular block and a circular patch (2D) and
// a cube (3D).
//
// Criteria, with "depth" the distance of a particle's centre from the patch's edge (the lattice's
// boundary sits half a spacing outside the outermost particles):
//   * every particle of the outermost layer (depth < 0.5 dx + rounding for the box; for the circle, whose
//     lattice boundary is ragged, depth < 0.5 dx from the circle) is flagged surface: its kernel support is
//     about half empty, lambda ~ 0.5 or below, and the scan cone in the outward normal direction is empty;
//   * nothing deeper than 2 dx is flagged surface: from the third layer inwards the cone of the scan test
//     (radius h = 2 dx around x_i + h n) always contains a particle of the layers outside it. Layer 2
//     (depth 1.5 dx) is allowed either way: at box corners the scan test may flag it, as Marrone's paper
//     notes for corners;
//   * the band: every non-surface particle within 2h of a surface particle is band, every other interior;
//   * lambda within 2 % of 1 where the support lies wholly inside the patch (depth >= 2h): lambda is then
//     the lattice quadrature of int x (x) gradW dV = -I; for Wendland C2 with h = 2 dx that quadrature is
//     accurate to ~1e-3 on a regular lattice, the circle's particles being lattice nodes too. 2 % is
//     the margin the detection's thresholds (0.75) rely on, and far above that quadrature error.
#include "solverTestCases.H"
#include "blockParticles.H"
#include "dictionary.H"
#include "flowSolver.H"
#include "sphSchemes.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

using namespace sph;

namespace
{


constexpr double rho0 = 1000, c0 = 10, dx = 0.02;

template<int D>
struct SurfaceResult
{
    std::vector<vector> x;
    std::vector<SurfaceFlag> flags;
    std::vector<double> lambda;
};

template<int D>
SurfaceResult<D> detect(const FluidRegion& region)
{
    BlockParticlesSpec spec;
    spec.tank.dimension = D;
    spec.tank.dx = dx;
    spec.tank.min = vector::Zero();
    spec.tank.max = vector(1, 1, D == 3 ? 1 : 0);
    spec.tank.boundary.fill(BoundaryType::open);
    spec.regions.push_back(region);
    spec.hydrostatic = false;
    TransportProperties transport{rho0, 1e-6, c0};
    FlowSettings settings;
    settings.transport = transport;
    settings.tank = spec.tank;
    settings.gravity = vector::Zero();
    const std::string text = sph::testing::presetText("deltaALESPH") + "\nparticleShifting { Uref 1; }\n";
    settings.schemes = SphSchemes::read(Dictionary::parse(text), dx, D, transport.nu, c0);
    EXPECT_TRUE(settings.schemes.freeSurface.enabled());
    const ParticleSet set = generateParticles(spec, transport, vector::Zero()).fluid;
    FlowSolver<D> solver(settings, set);
    typename FlowSolver<D>::Derivative k;
    typename FlowSolver<D>::StageInfo info;
    solver.evaluate(solver.state(), 0.0, k, info);
    SurfaceResult<D> r{set.positions(), solver.surfaceFlags(), solver.lambda()};
    EXPECT_EQ(r.flags.size(), set.size());
    EXPECT_EQ(r.lambda.size(), set.size());
    return r;
}

template<int D>
void checkDetection(const SurfaceResult<D>& r, const std::function<double(const vector&)>& depth, double outerDepth,
                    const std::string& what)
{
    const std::size_t N = r.x.size();
    const double h = 2 * dx, support = 2 * h;
    int surface = 0, outer = 0, band = 0, interiorChecked = 0;
    double worstLambda = 0, deepestSurface = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
        const double d = depth(r.x[i]);
        const bool isSurface = r.flags[i] == SurfaceFlag::surface;
        surface += isSurface;
        if (isSurface) deepestSurface = std::max(deepestSurface, d);
        band += r.flags[i] == SurfaceFlag::band;
        if (d < outerDepth)
        {
            ++outer;
            EXPECT_TRUE(isSurface) << what << ": outer particle at (" << r.x[i].transpose() << "), depth " << d / dx
                                   << " dx, lambda " << r.lambda[i] << " not flagged";
        }
        if (d > 2 * dx)
        {
            EXPECT_FALSE(isSurface) << what << ": particle at depth " << d / dx << " dx (" << r.x[i].transpose()
                                    << "), lambda " << r.lambda[i] << " flagged surface";
        }
        if (d >= support)
        {
            ++interiorChecked;
            worstLambda = std::max(worstLambda, std::abs(r.lambda[i] - 1));
            EXPECT_NEAR(r.lambda[i], 1.0, 0.02) << what << ": full-support particle at (" << r.x[i].transpose() << ")";
        }
        // The band: within 2h of a surface particle (brute force).
        if (!isSurface)
        {
            bool near = false;
            for (std::size_t j = 0; j < N && !near; ++j)
                near = r.flags[j] == SurfaceFlag::surface && (r.x[j] - r.x[i]).norm() < support;
            EXPECT_EQ(r.flags[i], near ? SurfaceFlag::band : SurfaceFlag::interior)
                << what << ": particle at (" << r.x[i].transpose() << ")";
        }
    }
    ASSERT_GT(outer, 0);
    ASSERT_GT(interiorChecked, 0) << what << ": the patch is too small to have full-support particles";
    std::cout << "  " << what << ": " << N << " particles, " << surface << " surface (" << outer << " outer), " << band
              << " band; deepest surface particle at " << deepestSurface / dx << " dx; max |lambda - 1| over " << interiorChecked << " full-support particles " << worstLambda << "\n";
}

TEST(FreeSurface, RectangularBlock2D)
{
    FluidRegion box;
    box.min = vector(0.3, 0.4, 0);
    box.max = vector(0.3 + 24 * dx, 0.4 + 16 * dx, 0);
    const auto r = detect<2>(box);
    ASSERT_EQ(r.x.size(), 24u * 16u);
    auto depth = [&](const vector& x) {
        return std::min({x[0] - box.min[0], box.max[0] - x[0], x[1] - box.min[1], box.max[1] - x[1]});
    };
    // The outer layer sits at depth 0.5 dx exactly (up to the lattice's rounding): 0.6 dx separates it
    // from the second layer at 1.5 dx.
    checkDetection<2>(r, depth, 0.6 * dx, "block");
}

TEST(FreeSurface, CircularPatch2D)
{
    FluidRegion circle;
    circle.shape = FluidRegion::Shape::circle;
    circle.centre = vector(0.5, 0.5, 0);
    circle.radius = 12 * dx;
    const auto r = detect<2>(circle);
    auto depth = [&](const vector& x) { return circle.radius - (x - circle.centre).head(2).norm(); };
    // On the ragged lattice boundary of a circle the outermost particle of a ray lies anywhere between 0
    // and ~0.7 dx inside the circle; those within 0.5 dx of it have at least a half-plane of empty
    // support in front of them and must be surface. The ones between 0.5 and 0.7 dx may be
    // shadowed by a neighbour further out and are left to the detection.
    checkDetection<2>(r, depth, 0.5 * dx, "circle");
}

TEST(FreeSurface, Cube3D)
{
    FluidRegion box;
    box.min = vector(0.3, 0.3, 0.3);
    box.max = vector(0.3 + 12 * dx, 0.3 + 12 * dx, 0.3 + 10 * dx);
    const auto r = detect<3>(box);
    ASSERT_EQ(r.x.size(), 12u * 12u * 10u);
    auto depth = [&](const vector& x) {
        double d = HUGE_VAL;
        for (int a = 0; a < 3; ++a) d = std::min({d, x[a] - box.min[a], box.max[a] - x[a]});
        return d;
    };
    checkDetection<3>(r, depth, 0.6 * dx, "cube");
}

} // namespace
