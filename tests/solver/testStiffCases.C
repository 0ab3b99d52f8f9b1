// The stiff and extreme matrix (issue 10), at sizes ctest can afford: each case a few seconds of CPU
// at most, coarse particles and short times. doc/robustness.md lists the measured outcomes; rerun with
//     build/tests/testSolver --gtest_filter='StiffCase*'
//
// Every deltaALESPH case checks, over the whole run:
//   - no FlowFailure (no NaN/Inf, no non-positive density, no particle out of the tank);
//   - the step: dt <= lastStableDeltaT() at every step (up to the documented millionth by which
//     step() stretches a step onto an end or write time);
//   - the energy residual -Wext + dE - sum(W) under a bound, as a fraction of the case's energy scale
//     (the largest of |Wext|, EK and |EP - EP0| over the run: the energy put in or set in motion);
//   - the particle disorder: the nearest-neighbour distance of every fluid particle, sampled every few
//     steps; the indicator is the largest fraction of particles whose nearest neighbour is closer than
//     dx/2 (on a lattice 0; pairing/clumping drives it up, as testTensileInstability.C measures), and
//     the smallest nearest distance over dx is printed and bounded too.
//   - the solver's own indicator, Diagnostics::pairedShare, equals the brute-force paired fraction at
//     every sample (an identity: its neighbour lists hold every pair that close), and sphFlow's
//     TimeStepWatch, fed every step, never calls the step collapsing.
// standardSPH runs where it is known to fail (tension under a downward-accelerating tank): the failure
// must be named by the solver itself, by a FlowFailure message or its numerical-cavitation warning.
#include "energyFunctionObject.H"
#include "solverTestCases.H"
#include "tankShape.H"
#include "timeStepWatch.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <string>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

constexpr double g = 9.81, rho0 = 1000;
const vector gravity(0, -g, 0);

struct CaseResult
{
    long steps = 0;
    double reached = 0;            // the time the run got to
    double cpu = 0;                // CPU seconds (printed, never asserted)
    std::string failure;           // the FlowFailure's message, empty when none
    long dtViolations = 0;         // steps with dt > lastStableDeltaT() (1 + 1e-6)
    double maxResidual = 0;        // max |residual| over the run
    double energyScale = 0;        // max of |Wext|, EK, |EP - EP0| (and the case's floor)
    double maxPairedFraction = 0;  // largest fraction of particles with a neighbour closer than dx/2
    double minNearest = HUGE_VAL;  // smallest nearest-neighbour distance, in dx
    double minDtOverAcoustic = HUGE_VAL;  // the smallest step over the acoustic limit maxCFL h/c0
    std::string minDtLimit = "acoustic";  // the limit that set that smallest step
    double minDtTime = 0;
    double pMin = HUGE_VAL;
    long reflections = 0;          // wall fix-ups (FlowSolver::reflectAtWalls)
    long indicatorMismatches = 0;  // samples where Diagnostics::pairedShare differs from the brute force
    double maxPairedShare = 0;     // the solver's indicator, largest over the samples
    std::string cavitationWarning; // the solver's warning at the sample where it was largest, if any
    std::string collapse;          // TimeStepWatch's message, empty when none
    // Where the paired particles were at the sample with the largest paired fraction (printed only):
    // by free-surface flag, within dx of a wall, in tension (p < 0).
    long pairedSurface = 0, pairedBand = 0, pairedInterior = 0, pairedAtWall = 0, pairedInTension = 0;
    double relResidual() const { return maxResidual / energyScale; }
};

// The disorder indicator of a state: the fraction of particles whose nearest neighbour is closer than
// dx/2, and the smallest nearest distance, in dx (brute force: the cases have at most a few hundred).
template<int D>
void disorder(const FlowSolver<D>& solver, double dx, double& paired, double& nearest, std::vector<std::size_t>* which = nullptr)
{
    const auto& x = solver.state().x;
    const std::size_t N = x.size();
    long count = 0;
    nearest = HUGE_VAL;
    if (which) which->clear();
    for (std::size_t i = 0; i < N; ++i)
    {
        double d2 = HUGE_VAL;
        for (std::size_t j = 0; j < N; ++j)
            if (j != i) d2 = std::min(d2, (x[i] - x[j]).squaredNorm());
        const double d = std::sqrt(d2) / dx;
        nearest = std::min(nearest, d);
        if (d < 0.5)
        {
            ++count;
            if (which) which->push_back(i);
        }
    }
    paired = static_cast<double>(count) / static_cast<double>(N);
}

template<int D>
EnergyState energyOf(const FlowSolver<D>& s)
{
    const auto e = s.energies();
    return EnergyState{e.EK, e.EP, e.EC};
}

// Runs to endTime (or to a FlowFailure), checking the step and sampling the residual every step and
// the disorder every `sampleEvery` steps and at the end.
template<int D>
CaseResult run(FlowSolver<D>& solver, double endTime, const std::string& name, double energyFloor = 0, int sampleEvery = 10,
               double stepFractionOf = 0)
{
    CaseResult r;
    const double dx = solver.settings().tank.dx;
    const double acoustic = solver.settings().timeStep.maxCFL * solver.settings().schemes.h / solver.settings().transport.c0;
    const EnergyState E0 = energyOf(solver);
    r.energyScale = energyFloor;
    const std::clock_t start = std::clock();
    double t = 0;
    TimeStepWatch watch;
    const char* fraction = std::getenv("SLOSHSPH_STIFF_STEP_FRACTION");
    const double stepFraction = stepFractionOf > 0 ? stepFractionOf : fraction ? std::atof(fraction) : 1.0;
    std::vector<std::size_t> which;
    auto sample = [&] {
        double paired, nearest;
        disorder(solver, dx, paired, nearest, &which);
        if (paired > r.maxPairedFraction)
        {
            const auto& flags = solver.surfaceFlags();
            const ParticleSet now = solver.toParticleSet();
            const auto& p = now.scalarField("p");
            r.pairedSurface = r.pairedBand = r.pairedInterior = r.pairedAtWall = r.pairedInTension = 0;
            for (std::size_t i : which)
            {
                const SurfaceFlag f = flags.empty() ? SurfaceFlag::interior : flags[i];
                ++(f == SurfaceFlag::surface ? r.pairedSurface : f == SurfaceFlag::band ? r.pairedBand : r.pairedInterior);
                vector xi = vector::Zero();
                for (int k = 0; k < D; ++k) xi[k] = solver.state().x[i][k];
                if (-tankWallDistance(solver.settings().tank, xi) < dx) ++r.pairedAtWall;
                if (p[i] < 0) ++r.pairedInTension;
            }
        }
        r.maxPairedFraction = std::max(r.maxPairedFraction, paired);
        r.minNearest = std::min(r.minNearest, nearest);
        const auto d = solver.diagnostics();
        if (d.pairedShare != paired) ++r.indicatorMismatches;
        if (d.pairedShare >= r.maxPairedShare)
        {
            r.maxPairedShare = d.pairedShare;
            r.cavitationWarning = FlowSolver<D>::cavitationWarning(d);
        }
    };
    try
    {
        while (t < endTime - 1e-12)
        {
            // SLOSHSPH_STIFF_STEP_FRACTION (a measurement, doc/robustness.md): each step at most that share
            // of the last stable one, to tell the time error from the rest of a residual.
            const double dtMax = stepFraction < 1 && r.steps > 0 ? std::min(endTime - t, stepFraction * solver.lastStableDeltaT()) : endTime - t;
            const double dt = solver.step(t, dtMax);
            t += dt;
            ++r.steps;
            if (r.collapse.empty())
                r.collapse = watch.check(solver.lastStableDeltaT(), FlowSolver<D>::limitName(solver.lastBindingLimit()));
            // The documented stretch: a limit within a millionth of dtMax takes dtMax (flowSolver.H).
            if (!(dt > 0) || dt > solver.lastStableDeltaT() * (1 + 1e-6)) ++r.dtViolations;
            if (solver.lastStableDeltaT() / acoustic < r.minDtOverAcoustic)
            {
                r.minDtOverAcoustic = solver.lastStableDeltaT() / acoustic;
                r.minDtLimit = FlowSolver<D>::limitName(solver.lastBindingLimit());
                r.minDtTime = t;
            }
            const EnergyState E = energyOf(solver);
            r.maxResidual = std::max(r.maxResidual, std::abs(EnergyFunctionObject::residual(E, E0, solver.works())));
            r.energyScale = std::max({r.energyScale, std::abs(solver.works()[int(Channel::external)]), E.EK, std::abs(E.EP - E0.EP)});
            r.pMin = std::min(r.pMin, solver.diagnostics().pMin);
            if (r.steps % sampleEvery == 0) sample();
        }
    }
    catch (const FlowFailure& e)
    {
        r.failure = e.what();
    }
    sample();
    r.reached = t;
    r.reflections = solver.diagnostics().wallReflections;
    r.cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    std::cout << "[" << name << "] N " << solver.size() << ", " << r.steps << " steps to t = " << r.reached << ", cpu "
              << r.cpu << " s; residual " << r.maxResidual << " of scale " << r.energyScale << " = " << r.relResidual()
              << "; paired fraction " << r.maxPairedFraction << ", min nearest " << r.minNearest << " dx; min dt/acoustic "
              << r.minDtOverAcoustic << " (" << r.minDtLimit << ", t = " << r.minDtTime << "); pMin " << r.pMin << "; dt violations " << r.dtViolations << "; wall fix-ups "
              << r.reflections << "; paired at surface/band/interior " << r.pairedSurface << "/" << r.pairedBand << "/"
              << r.pairedInterior << ", within dx of a wall " << r.pairedAtWall << ", in tension " << r.pairedInTension
              << "; solver's paired share " << r.maxPairedShare
              << (r.cavitationWarning.empty() ? std::string() : "; WARNING: " + r.cavitationWarning)
              << (r.collapse.empty() ? std::string() : "; COLLAPSE: " + r.collapse)
              << (r.failure.empty() ? std::string() : "; FAILURE: " + r.failure) << "\n";
    return r;
}

// What every deltaALESPH case must show. `residualBound` is the case's, with its reason at the call.
// `cavitationAllowed`: the case's pairedBound is above the solver's 5 % warning share, and the share
// measured crosses it (the warning must then fire, consistently with the indicator).
void expectSound(const CaseResult& r, double endTime, double residualBound, double pairedBound = 0.01, double nearestBound = 0.3,
                 bool cavitationAllowed = false)
{
    EXPECT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_NEAR(r.reached, endTime, 1e-9);
    EXPECT_EQ(r.dtViolations, 0);
    EXPECT_LT(r.relResidual(), residualBound);
    // A hundredth of the particles paired is the threshold of testTensileInstability.C for an intact
    // lattice; a nearest neighbour closer than 0.3 dx is a clump no healthy flow makes.
    EXPECT_LT(r.maxPairedFraction, pairedBound);
    EXPECT_GT(r.minNearest, nearestBound);
    EXPECT_EQ(r.indicatorMismatches, 0);
    if (cavitationAllowed)
        EXPECT_EQ(r.cavitationWarning.empty(), r.maxPairedFraction <= FlowSolver<2>::cavitationShare) << r.cavitationWarning;
    else
        EXPECT_TRUE(r.cavitationWarning.empty()) << r.cavitationWarning;
    EXPECT_TRUE(r.collapse.empty()) << r.collapse;
    // The walls hold: no particle crossed a wall to be put back by the fix-up (the free fall needed
    // 8 before the wall repulsion, doc/robustness.md).
    EXPECT_EQ(r.reflections, 0);
}

// standardSPH in tension: its known failure (pairing, "numerical cavitation") must be named by the
// solver, either as a FlowFailure naming the cause or as its cavitation warning (over
// FlowSolver::cavitationShare of the particles paired); a run that ends with no message would be the
// silent wrong answer this guards against... or a sign that the case no longer has tension.
void expectFailureNamed(const CaseResult& r)
{
    EXPECT_EQ(r.dtViolations, 0);
    EXPECT_EQ(r.indicatorMismatches, 0);
    const bool named = !r.failure.empty() || !r.cavitationWarning.empty();
    EXPECT_TRUE(named) << "standardSPH ended with no failure and no warning (paired " << r.maxPairedFraction << ")";
    if (!r.failure.empty())
    {
        const bool cause = r.failure.find("NaN") != std::string::npos || r.failure.find("density") != std::string::npos
                           || r.failure.find("left the domain") != std::string::npos
                           || r.failure.find("far outside") != std::string::npos;
        EXPECT_TRUE(cause) << r.failure;
    }
    if (!r.cavitationWarning.empty()) EXPECT_NE(r.cavitationWarning.find("numerical cavitation"), std::string::npos);
}

// SLOSHSPH_STIFF_LONG=1 (tutorials/Allvalidate -stiff): every case to its long end time, with the same
// assertions (doc/robustness.md, the long matrix); ctest's short one otherwise.
double endTimeOf(double ctest, double longer)
{
    const char* v = std::getenv("SLOSHSPH_STIFF_LONG");
    return v && std::string(v) == "1" ? longer : ctest;
}

// The CFL number of the cases with an impact (the dam breaks, the free fall, the sharp corner): 1 in
// ctest, 0.5 in the long matrix. The residual bound 1e-3 is a bound of the budget at a resolved step:
// at CFL 1 the long runs' residuals (3e-3 to 2e-2 of the scale) are RK4's time error after the impact,
// not an open channel, since each halving of the step divides them by 8 to 40 (doc/robustness.md, "The
// budget residuals"; StiffCase.BudgetResidualConvergesWithTheStep asserts it). Heave3D runs at 0.5
// for the same reason. The free fall needs 0.25 (measured, long, with the particle repulsion: 3.3e-3 at
// 0.5, 6.1e-5 with every step halved again).
double impactCFL(double longCFL = 0.5)
{
    const char* v = std::getenv("SLOSHSPH_STIFF_LONG");
    return v && std::string(v) == "1" ? longCFL : 1.0;
}

// ---------------------------------------------------------------------------------------------------
// Heave: the SLOWD law a(t) = a0 exp(-2 t) cos(2 pi 6 t) along y, tank frame, water 0.05 m deep in a
// 0.1 x 0.2 m tank at H/dx = 10: the upward stage (water pressed to the floor at up to
// a0) and the first downward stage, where the tank accelerates down at up to 0.85 a0 and the floor
// holds the water in tension. c0 = 40 m/s as the flagship's tests (Ma under 0.1 relative to the tank).
template<int D>
FlowSolver<D> heave(double a0, const std::string& schemes, double c0 = 40, double dx = 0.005, double maxCFL = 1)
{
    const double L = D == 3 ? 0.06 : 0.1, H = D == 3 ? 0.03 : 0.05;
    BlockParticlesSpec spec;
    spec.tank = boxTank(D, dx, vector::Zero(), vector(L, 2 * L, D == 3 ? L : 0.0), BoundaryType::wall);
    FluidRegion water;
    water.name = "water";
    water.max = vector(L, H, D == 3 ? L : 0.0);
    // The flagship's wall meniscus (2 mm high, 3 mm wide at dx = 2.5 mm) scaled with dx: the seed that
    // breaks the lattice's symmetry, without which a perfect lattice under uniform tension stays put.
    water.meniscusHeight = 0.8 * dx;
    water.meniscusWidth = 1.2 * dx;
    spec.regions.push_back(water);
    spec.hydrostatic = true;
    TransportProperties tp;
    tp.rho0 = rho0;
    tp.c0 = c0;
    const ParticleSet fluid = generateParticles(spec, tp, gravity - a0 * vector::UnitY()).fluid;
    FlowSettings settings = makeSettings(spec.tank, schemes, rho0, 1e-6, c0, gravity);
    settings.motion.motion = TankMotion::slowdHeave(a0, -2, 2 * M_PI * 6, vector::UnitY());
    settings.timeStep.maxCFL = maxCFL;
    return FlowSolver<D>(settings, fluid);
}

// Uref of the shifting law: the tank's peak velocity a0/omega, as the heave tests' Uref 4 at 6 g.
std::string aleSchemes(double Uref)
{
    // For measurements (doc/robustness.md): SLOSHSPH_STIFF_SHIFTING, entries added to particleShifting
    // (e.g. "maxShift 2;"); SLOSHSPH_STIFF_SCHEMES, sphSchemes entries added (e.g. "walls { repulsion off; }").
    const char* shifting = std::getenv("SLOSHSPH_STIFF_SHIFTING");
    const char* schemes = std::getenv("SLOSHSPH_STIFF_SCHEMES");
    // The preset as it is, its particle repulsion included (doc/robustness.md, "The quadratic law").
    return presetText("deltaALESPH", "particleShifting { Uref " + std::to_string(Uref) + "; " + (shifting ? shifting : "") + " } "
                                         + (schemes ? schemes : ""));
}

TEST(StiffCase, Heave10g)
{
    // To t = 0.07 s, into the downward stage (tension from t = 0.042 s): later the density
    // diffusion's limit takes the step to a few percent of the acoustic one and the case costs seconds.
    const double a0 = 10 * g, endTime = endTimeOf(0.07, 0.1);
    FlowSolver<2> ale = heave<2>(a0, aleSchemes(a0 / (2 * M_PI * 6)));
    const CaseResult r = run(ale, endTime, "heave 10 g deltaALESPH");
    // Residual bound 1e-3 of the work put in: the bound and testEnergyBudget's for 6 g
    // (measured 1e-4).
    expectSound(r, endTime, 1e-3);
    EXPECT_LT(r.pMin, -1000);  // the tension is really there (about rho0 (4.5 g) H = 2.2 kPa at 0.07 s)

    // standardSPH through the whole downward stage (cos(omega t) < 0 up to t = 3/24 s = 0.125 s): its
    // lattice breaks late in it. Measured paired shares: 2 % at 0.1 s (under the solver's 5 % warning,
    // which is why a run to 0.1 s did not name it), 24 % at 0.11 s, 33 % at 0.125 s (doc/robustness.md).
    FlowSolver<2> standard = heave<2>(a0, presetText("standardSPH"));
    expectFailureNamed(run(standard, 0.125, "heave 10 g standardSPH"));
}

TEST(StiffCase, Heave20g)
{
    const double a0 = 20 * g, endTime = endTimeOf(0.07, 0.1);
    FlowSolver<2> ale = heave<2>(a0, aleSchemes(a0 / (2 * M_PI * 6)));
    const CaseResult r = run(ale, endTime, "heave 20 g deltaALESPH");
    expectSound(r, endTime, 1e-3);
    EXPECT_LT(r.pMin, -2000);

    // standardSPH to t = 0.1 s, the tension's peak: measured 55 % of its particles paired.
    FlowSolver<2> standard = heave<2>(a0, presetText("standardSPH"));
    expectFailureNamed(run(standard, 0.1, "heave 20 g standardSPH"));
}

TEST(StiffCase, Heave3D)
{
    // 8 x 4 x 8 particles (H/dx = 4): the coarsest 3D tank that has an interior.
    const double a0 = 10 * g, endTime = endTimeOf(0.05, 0.1);
    // maxCFL 0.5: the residual is RK4's time error (dt^4). With the preset's l = 2h the diffusion limit
    // held the step far below the acoustic one and the residual was tiny at CFL 1; with l = dx and the
    // diffusivity ceiling the acoustic step holds, and at CFL 1 the residual was 2.9e-3 of the scale.
    FlowSolver<3> ale = heave<3>(a0, aleSchemes(a0 / (2 * M_PI * 6)), 40, 0.0075, 0.5);
    const CaseResult r = run(ale, endTime, "heave 10 g 3D deltaALESPH");
    expectSound(r, endTime, 1e-3);
}

// ---------------------------------------------------------------------------------------------------
// A small dam break: a 0.1 x 0.1 m column (H/dx = 20) in a 0.2 x 0.2 m tank, to t = 0.045 s (the front
// reaches the far wall; from there the density diffusion's limit makes each case cost far more). c0 = 10 sqrt(g H) = 10 m/s unless changed.
FlowSolver<2> damBreak(const std::string& schemes, double c0, double nu, double dx = 0.005, double maxCFL = impactCFL())
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.2, 0.2, 0), BoundaryType::wall);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.1, 0.1, 0), rho0, c0, gravity);
    FlowSettings settings = makeSettings(tank, schemes, rho0, nu, c0, gravity);
    settings.timeStep.maxCFL = maxCFL;
    return FlowSolver<2>(settings, fluid);
}

TEST(StiffCase, StiffLiquidFiveTimesC0)
{
    const double endTime = endTimeOf(0.045, 0.2);
    FlowSolver<2> solver = damBreak(aleSchemes(2), 50, 1e-6);  // Uref 2 = 2 sqrt(g H), the front's speed
    const CaseResult r = run(solver, endTime, "dam break c0 x 5 deltaALESPH");
    expectSound(r, endTime, 1e-3);
}

// The preset with its Smagorinsky line replaced (an override would merge, keeping Cs).
std::string noTurbulence(std::string text)
{
    const std::string line = "turbulence { type smagorinsky; Cs 0.12; }";
    const auto at = text.find(line);
    if (at == std::string::npos) throw std::runtime_error("deltaALESPH preset: no Smagorinsky line");
    return text.replace(at, line.size(), "turbulence { type none; }");
}

TEST(StiffCase, NoViscosityAtAll)
{
    // nu = 0 and no Smagorinsky: only the density diffusion and the ALE terms remain dissipative.
    const double endTime = endTimeOf(0.045, 0.2);
    FlowSolver<2> solver = damBreak(noTurbulence(aleSchemes(2)), 10, 0.0);
    const CaseResult r = run(solver, endTime, "dam break nu = 0 deltaALESPH");
    expectSound(r, endTime, 1e-3);
}

TEST(StiffCase, VeryViscousLiquid)
{
    // nu = 1e-3 (Re = H sqrt(gH)/nu = 100). Its limit 0.125 h^2/nu = 12 ms is far above h/c0 = 1 ms.
    const double endTime = endTimeOf(0.045, 0.2);
    FlowSolver<2> solver = damBreak(aleSchemes(2), 10, 1e-3);
    const CaseResult r = run(solver, endTime, "dam break nu = 1e-3 deltaALESPH");
    expectSound(r, endTime, 1e-3);
}

// The budget's residual is the time integration's error, which RK4 makes fall like dt^4: at half the
// step (every step at most half the stable one) it must be at most a quarter of the full step's
// (measured on the long dam breaks, the free fall and the sharp corner: 8 to 40 times smaller,
// doc/robustness.md). A channel left open (a force whose power is booked nowhere) leaves a residual that
// does not fall with the step, and fails this. The dam break without viscosity at CFL 1, the case whose
// residual is the least damped by dissipation.
TEST(StiffCase, BudgetResidualConvergesWithTheStep)
{
    const double endTime = endTimeOf(0.045, 0.2);
    FlowSolver<2> full = damBreak(noTurbulence(aleSchemes(2)), 10, 0.0, 0.005, 1.0);
    const CaseResult r1 = run(full, endTime, "dam break nu = 0 deltaALESPH, CFL 1");
    FlowSolver<2> half = damBreak(noTurbulence(aleSchemes(2)), 10, 0.0, 0.005, 1.0);
    const CaseResult r2 = run(half, endTime, "dam break nu = 0 deltaALESPH, CFL 1, half steps", 0, 10, 0.5);
    std::cout << "residual ratio (half step / full step) " << r2.relResidual() / r1.relResidual() << "\n";
    EXPECT_TRUE(r1.failure.empty() && r2.failure.empty()) << r1.failure << r2.failure;
    EXPECT_GT(r2.steps, 3 * r1.steps / 2);  // the steps were really halved (where the limit held)
    EXPECT_LE(r2.relResidual(), 0.25 * r1.relResidual());
}

// ---------------------------------------------------------------------------------------------------
TEST(StiffCase, ColumnFallsOntoWall)
{
    // A 0.04 x 0.08 m column at rest pressure (p = 0), its bottom 0.1 m above the floor, moving down at
    // 1 m/s: it hits the floor at 1.7 m/s near t = 0.07 s (an impact pressure rho c0 U ~ 34 kPa against
    // a hydrostatic 0.8 kPa). c0 = 20 m/s (Ma 0.09 at impact).
    const double dx = 0.005, c0 = 20, endTime = endTimeOf(0.08, 0.15);
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.2, 0), BoundaryType::wall);
    ParticleSet fluid = latticeFluid(tank, vector(0.03, 0.1, 0), vector(0.07, 0.18, 0), rho0, c0, vector::Zero());
    for (auto& u : fluid.vectorField("U")) u = vector(0, -1, 0);
    FlowSettings settings = makeSettings(tank, aleSchemes(2), rho0, 1e-6, c0, gravity);
    settings.timeStep.maxCFL = impactCFL(0.25);
    FlowSolver<2> solver(settings, fluid);
    const CaseResult r = run(solver, endTime, "free fall onto a wall deltaALESPH");
    // Disorder bound 0.1, not 0.01: after an impact the lattice is rearranged by the flow itself (the
    // splash at the floor's corners); 0.1 is testTensileInstability's "visibly broken" threshold.
    // Measured 0.03 paired with the former preset (l = 2h), 0.0625 (8 of 128 particles) with l = dx and
    // the diffusivity ceiling, nearest 0.31 dx, 8 wall fix-ups (doc/robustness.md); above 5 % the
    // solver's cavitation warning fires, as it must.
    expectSound(r, endTime, 1e-3, 0.1, 0.3, true);
}

TEST(StiffCase, LongHydrostatic)
{
    // H = 0.05 m at H/dx = 10, c0 = 10 m/s: one acoustic period 2H/c0 = 10 ms = 10 steps; 1 s of
    // flow is 100 periods (2.4 s of CPU); the long run (Allvalidate -stiff) goes to the 10 000.
    const double dx = 0.005, H = 0.05, c0 = 10, endTime = endTimeOf(1, 100);  // long: 10 000 periods
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.1, H, 0), rho0, c0, gravity);
    FlowSolver<2> solver(makeSettings(tank, aleSchemes(0.1 * std::sqrt(g * H)), rho0, 1e-6, c0, gravity), fluid);
    double M = 0;
    for (double m : solver.mass()) M += m;
    // Nothing is put in: the scale is the column's potential energy M g H/2.
    const CaseResult r = run(solver, endTime, "long hydrostatic deltaALESPH", M * g * H / 2, 100);
    expectSound(r, endTime, 1e-6);
    EXPECT_LT(solver.diagnostics().UMax, 0.01 * std::sqrt(g * H));  // still at rest
}

TEST(StiffCase, IsolatedParticlesFly)
{
    // Still water 0.05 m deep in a 0.2 x 0.15 m tank, and three lone particles above it thrown at
    // 2 to 3 m/s: no neighbours (an empty kernel sum, a singular renormalisation matrix), then a wall,
    // then the water's surface.
    const double dx = 0.005, c0 = 30, endTime = endTimeOf(0.05, 0.15);
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.2, 0.15, 0), BoundaryType::wall);
    ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.2, 0.05, 0), rho0, c0, gravity);
    auto& x = fluid.positions();
    auto& U = fluid.vectorField("U");
    const vector starts[3] = {vector(0.02, 0.1, 0), vector(0.1, 0.12, 0), vector(0.15, 0.08, 0)};
    const vector speeds[3] = {vector(3, 0.5, 0), vector(-2, 1, 0), vector(2, -0.5, 0)};
    for (int k = 0; k < 3; ++k)
    {
        x.push_back(starts[k]);
        U.push_back(speeds[k]);
        fluid.scalarField("rho").push_back(rho0);
        fluid.scalarField("m").push_back(rho0 * dx * dx);
        fluid.labelField("id").push_back(static_cast<label>(fluid.size() - 1));
    }
    FlowSolver<2> solver(makeSettings(tank, aleSchemes(3), rho0, 1e-6, c0, gravity), fluid);
    const CaseResult r = run(solver, endTime, "isolated particles deltaALESPH");
    expectSound(r, endTime, 1e-3);
}

// Disabled until the particle repulsion (doc/robustness.md): the 9 particles clumped (2 to 7 of 9
// paired, nearest 0.005 to 0.19 dx). With it none is paired (nearest 0.57 dx).
TEST(StiffCase, SharpCornerFewNeighbours)
{
    // A 3 x 3 block of water in the tank's lower left corner (each particle has at most 8 fluid
    // neighbours, the rest are the two walls' and the corner's ghosts), the tank swaying at 3 Hz with
    // 5 mm amplitude (peak 1.8 m/s^2) so the block is pressed into the corner and pulled out of it.
    const double dx = 0.005, c0 = 10, endTime = endTimeOf(0.1, 0.3);
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(3 * dx, 3 * dx, 0), rho0, c0, gravity);
    FlowSettings settings = makeSettings(tank, aleSchemes(0.1), rho0, 1e-6, c0, gravity);
    settings.motion.motion = TankMotion::harmonic(0.005, 2 * M_PI * 3, vector::UnitX(), TankMotion::Kind::harmonicSway);
    // maxCFL 0.25, in ctest and in the long matrix (0.04 and 0.1 s of CPU): the residual is RK4's time
    // error of a tank swaying under 9 particles held off two walls by their repulsion; measured with
    // the particle repulsion, short (to 0.1 s) 3.5e-3 at CFL 1, 1.4e-4 at 0.25; long (0.3 s) 1.4e-2 at
    // 0.5, 4.3e-4 at 0.25.
    settings.timeStep.maxCFL = 0.25;
    FlowSolver<2> solver(settings, fluid);
    const CaseResult r = run(solver, endTime, "sharp corner deltaALESPH");
    expectSound(r, endTime, 1e-3);
}

// ---------------------------------------------------------------------------------------------------
// The collapse watch (timeStepWatch.H, which sphFlow runs after every step) on step sequences whose
// outcome follows from its rule: the smallest step of each window of 1000 steps, falling for 20 windows
// in a row and by 10 in all, or a step under 1e-3 of the first.
long stepsUntilStopped(const std::function<double(long)>& dt, std::string& why, long maxSteps = 200000)
{
    TimeStepWatch watch;
    for (long n = 0; n < maxSteps; ++n)
    {
        why = watch.check(dt(n), "force");
        if (!why.empty()) return n + 1;
    }
    return -1;
}

TEST(StiffCase, GeometricallyCollapsingStepStops)
{
    // dt_n = q^n, q = 0.99995 (the steps add up to 20 000 dt_0: the run never passes that time; the
    // floor 1e-3 would stop it only at step 138 000). Window k ends at step 1000 k with its smallest
    // step q^(1000 k - 1); windows 2 on each fall, and the fall from window 1's q^999 reaches 10 when
    // 1000 (k - 1) ln(1/q) >= ln 10, k - 1 >= 46.05: k = 48, step 48 000.
    std::string why;
    EXPECT_EQ(stepsUntilStopped([](long n) { return std::pow(0.99995, n); }, why), 48000);
    EXPECT_NE(why.find("collapsing"), std::string::npos) << why;
    EXPECT_NE(why.find("(the force limit)"), std::string::npos) << why;
}

TEST(StiffCase, HarmonicallyCollapsingStepStops)
{
    // dt_n = 1/(n + 300): the step of a force limit under a growing acceleration; its sum grows only
    // as log n, so the run would take e^(T/dt) steps. Window k's smallest step is 1/(1000 k + 299):
    // the fall from window 1's 1/1299 is 10 at k = 13, and the 20 falling windows in a row are
    // windows 2 to 21: step 21 000.
    std::string why;
    EXPECT_EQ(stepsUntilStopped([](long n) { return 1.0 / (n + 300); }, why), 21000);
    EXPECT_NE(why.find("collapsing"), std::string::npos) << why;
}

TEST(StiffCase, DipsAndOnsetsOfALimitDoNotStopTheRun)
{
    // An onset as the flagship's (slowdHeave -test, measured): the step falls by 20 in 2000 steps, from
    // the acoustic limit to the density diffusion's, and holds there; then 20 impacts, each taking it
    // down by 20 over 10 000 steps (10 windows falling) and back up over the next 10 000. Never a run
    // of 20 falling windows: never stopped.
    std::string why;
    auto steps = [](long n) {
        const double onset = std::pow(20.0, -std::min(n, 2000L) / 2000.0);
        const long phase = n % 20000;
        const double depth = std::log(20.0) / 10000;
        return onset * std::exp(-depth * static_cast<double>(phase < 10000 ? phase : 20000 - phase));
    };
    EXPECT_EQ(stepsUntilStopped(steps, why, 400000), -1) << why;
}

TEST(StiffCase, StepUnderItsFloorStopsAtOnce)
{
    // minDeltaTFraction 1e-3: the step at 1e-4 of the first stops the run at that step.
    std::string why;
    EXPECT_EQ(stepsUntilStopped([](long n) { return n < 50 ? 1.0 : 1e-4; }, why), 51);
    EXPECT_NE(why.find("collapsed to 0.0001 (the force limit), below 0.001 of the first step 1"), std::string::npos) << why;
}

} // namespace
