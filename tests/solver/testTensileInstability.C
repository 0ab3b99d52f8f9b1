// Tensile instability: the rotating square patch (Colagrossi 2005; Sun et al. 2017, 2018; validation.md
// 2(d)). A free square of fluid in rigid rotation u = omega (y, -x) has negative pressure inside (p = 0
// on its edge, lap p = 2 rho omega^2). Standard SPH lets particles clump in pairs and open voids there
// ("numerical cavitation"); deltaALESPH (shifting + tensile-instability control) keeps them ordered.
//
// Indicator of disorder: the fraction of particles in the patch's core (within 0.3 L of its centroid)
// whose nearest neighbour is closer than dx/2. On the initial lattice it is 0; pairing under tension
// drives it up, and shifting keeps it near 0. Measured (30 x 30 particles, t = 2): standardSPH 0.34,
// deltaALESPH 0.015 (0 with the former l = 2h). The same in the flagship's first downward stage (the
// heaving tank's floor holding the water in tension), whole fluid at t = 0.1 s: standardSPH 0.16,
// deltaALESPH 0.02 (0.005 with l = 2h).
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

constexpr double L = 1.0, omega = 1.0, rho0 = 1.0, c0 = 10.0;  // Ma = omega L / (sqrt2 c0) ~ 0.07
constexpr int nSide = 30;
constexpr double dx = L / nSide;
// The core, where the tension is strongest (the series' pressure minimum sits at the centre): the
// indicator is taken there, away from the free surface, whose particles rearrange in any scheme.
constexpr double coreRadius = 0.3 * L;

// The incompressible pressure of the rotating square: lap p = 2 rho omega^2 with p = 0 on the edge,
// by the double sine series (odd m, n).
double squarePressure(double x, double y)
{
    const double xs = x + 0.5 * L, ys = y + 0.5 * L;
    double p = 0;
    for (int m = 1; m < 60; m += 2)
        for (int n = 1; n < 60; n += 2)
        {
            const double k2 = (m * m + n * n) * M_PI * M_PI / (L * L);
            p -= 32 * rho0 * omega * omega / (m * n * M_PI * M_PI * k2) * std::sin(m * M_PI * xs / L) * std::sin(n * M_PI * ys / L);
        }
    return p;
}

ParticleSet rotatingSquare()
{
    ParticleSet set("fluid");
    auto& x = set.positions();
    auto& U = set.vectorField("U");
    auto& rho = set.scalarField("rho");
    auto& m = set.scalarField("m");
    auto& id = set.labelField("id");
    for (int j = 0; j < nSide; ++j)
        for (int i = 0; i < nSide; ++i)
        {
            const vector p(-0.5 * L + (i + 0.5) * dx, -0.5 * L + (j + 0.5) * dx, 0);
            x.push_back(p);
            U.push_back(vector(omega * p[1], -omega * p[0], 0));
            const double r = rho0 + squarePressure(p[0], p[1]) / (c0 * c0);
            rho.push_back(r);
            m.push_back(r * dx * dx);
            id.push_back(static_cast<label>(id.size()));
        }
    return set;
}

double pairedFraction(const std::vector<Eigen::Vector2d>& x, double coreRadius = HUGE_VAL, double spacing = dx)
{
    long paired = 0, counted = 0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& xi : x) centre += xi / static_cast<double>(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if ((x[i] - centre).norm() > coreRadius) continue;
        ++counted;
        double nearest = HUGE_VAL;
        for (std::size_t j = 0; j < x.size(); ++j)
            if (j != i) nearest = std::min(nearest, (x[i] - x[j]).norm());
        if (nearest < 0.5 * spacing) ++paired;
    }
    return static_cast<double>(paired) / static_cast<double>(counted);
}

double runTo(const std::string& schemes, double endTime, double& minPressure)
{
    const Tank tank = boxTank(2, dx, vector(-3, -3, 0), vector(3, 3, 0), BoundaryType::open);
    FlowSolver<2> solver(makeSettings(tank, schemes, rho0, 0.0, c0, vector::Zero()), rotatingSquare());
    double t = 0;
    minPressure = HUGE_VAL;
    long steps = 0;
    const auto start = std::chrono::steady_clock::now();
    while (t < endTime - 1e-12)
    {
        t += solver.step(t, endTime - t);
        ++steps;
        minPressure = std::min(minPressure, solver.diagnostics().pMin);
    }
    std::cout << steps << " steps in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    std::cout << "paired fraction in the whole patch " << pairedFraction(solver.state().x) << "\n";
    return pairedFraction(solver.state().x, coreRadius);
}

TEST(TensileInstability, StandardSphPairsDeltaAleSphDoesNot)
{
    const double endTime = 2.0;  // a third of a turn: standard SPH's core has paired up by then
    double pMinStandard, pMinAle;
    const double standard = runTo(presetText("standardSPH"), endTime, pMinStandard);
    const double ale = runTo(presetText("deltaALESPH", "particleShifting { Uref 1; }"), endTime, pMinAle);
    std::cout << "core paired fraction: standardSPH " << standard << ", deltaALESPH " << ale << "; min pressure "
              << pMinStandard << ", " << pMinAle << " (rho omega^2 L^2 = " << rho0 * omega * omega * L * L << ")\n";
    // Both runs feel the same strong tension (the centre pressure of the series, about -0.15 rho omega^2 L^2).
    EXPECT_LT(pMinStandard, -0.1 * rho0 * omega * omega * L * L);
    EXPECT_LT(pMinAle, -0.1 * rho0 * omega * omega * L * L);
    // Thresholds from the indicator's meaning: a tenth of the core paired is a visibly broken lattice;
    // a few hundredths are isolated pairs in an intact one (0.03: under 8 of the core's ~250 particles).
    // Measured: deltaALESPH 0 with the former preset's l = 2h, 0.015 with l = dx and the diffusivity
    // ceiling (16 times weaker density diffusion in a resolved flow); standardSPH 0.34.
    EXPECT_GT(standard, 0.1);
    EXPECT_LT(ale, 0.03);
}

// The flagship's first downward stage (tutorials/slowdHeave at H/dx = 20): the tank accelerates down
// at up to 8 g, the floor holds the water in tension (to about -3 kPa) until t = 0.1 s.
double heaveTensionStage(const std::string& schemes, double& minPressure)
{
    const double spacing = 0.0025, g = 9.81, a0 = 9.5 * g;
    const TankMotion heave = TankMotion::slowdHeave(a0, -2, 2 * M_PI * 6, vector::UnitY());
    BlockParticlesSpec spec;
    spec.tank = boxTank(2, spacing, vector::Zero(), vector(0.1, 0.2, 0), BoundaryType::wall);
    FluidRegion water;
    water.name = "water";
    water.max = vector(0.1, 0.05, 0);
    water.meniscusHeight = 0.002;
    water.meniscusWidth = 0.003;
    spec.regions.push_back(water);
    TransportProperties tp;
    tp.rho0 = 1000;
    tp.c0 = 40;
    const vector gravity(0, -g, 0);
    const ParticleSet fluid = generateParticles(spec, tp, gravity - a0 * vector::UnitY()).fluid;
    FlowSettings settings = makeSettings(spec.tank, schemes, 1000, 1e-6, 40, gravity);
    settings.motion.motion = heave;
    FlowSolver<2> solver(settings, fluid);
    double t = 0;
    minPressure = HUGE_VAL;
    while (t < 0.1 - 1e-12)
    {
        t += solver.step(t, 0.1 - t);
        minPressure = std::min(minPressure, solver.diagnostics().pMin);
    }
    return pairedFraction(solver.state().x, HUGE_VAL, spacing);
}

TEST(TensileInstability, HeavingTankTensionStage)
{
    double pMinStandard, pMinAle;
    const double standard = heaveTensionStage(presetText("standardSPH"), pMinStandard);
    const double ale = heaveTensionStage(presetText("deltaALESPH", "particleShifting { Uref 4; }"), pMinAle);
    std::cout << "heave, t = 0.1 s: paired fraction standardSPH " << standard << ", deltaALESPH " << ale
              << "; min pressure " << pMinStandard << ", " << pMinAle << " Pa\n";
    // Both hold the same tension: rho0 (8 g - g) H = 3.4 kPa at the floor at the peak.
    EXPECT_LT(pMinStandard, -1000);
    EXPECT_LT(pMinAle, -1000);
    // Measured 0.16 and 0.02 (0.005 with the former preset's l = 2h); the thresholds as for the
    // rotating square.
    EXPECT_GT(standard, 0.1);
    EXPECT_LT(ale, 0.03);
}

} // namespace

// The cavitation warning tells pairing under tension from a squeezed lattice, and quotes pressures in
// the case's own units (no "Pa": a case may be dimensionless) and as a share of rho0 c0^2.
TEST(CavitationWarning, TellsTensionFromASqueezedLatticeInTheCasesUnits)
{
    sph::FlowSolver<2>::Diagnostics d;
    d.pairedShare = 0.2;
    d.pressureScale = 100;  // a dimensionless case: rho0 = 1, c0 = 10
    d.pMin = -0.5;
    const std::string tension = sph::FlowSolver<2>::cavitationWarning(d);
    EXPECT_NE(tension.find("under tension"), std::string::npos) << tension;
    EXPECT_NE(tension.find("-0.005 rho0 c0^2"), std::string::npos) << tension;
    EXPECT_EQ(tension.find("Pa"), std::string::npos) << tension;
    d.pMin = 0.25;
    const std::string squeezed = sph::FlowSolver<2>::cavitationWarning(d);
    EXPECT_NE(squeezed.find("squeezed lattice"), std::string::npos) << squeezed;
    EXPECT_EQ(squeezed.find("under tension"), std::string::npos) << squeezed;
    d.pBackground = 1;  // below the background pressure a particle is in tension
    EXPECT_NE(sph::FlowSolver<2>::cavitationWarning(d).find("under tension"), std::string::npos);
    d.pairedShare = 0.01;
    EXPECT_TRUE(sph::FlowSolver<2>::cavitationWarning(d).empty());
}
