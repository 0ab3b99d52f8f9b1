// A case-specific pair term built outside sloshSPH, against its installed headers and libraries:
// relativeDrag (relativeDrag.H, the term in one file), registered here with one line, selected by a
// sub-dictionary of the case's system/sphSchemes.
//
//   externalTermCheck -case DIR
//
// On a still-water case that the installed sphFlow has run (tests/install/runInstallTest), it checks
// the time folders' bottom pressure against hydrostatics, then runs the case on with the term and
// checks that the term was selected and computed (its work booked in a channel of its own).
// Exits non-zero when a check fails.
#include "application.H"
#include "caseProperties.H"
#include "flowSolver.H"
#include "runtimePairTerm.H"

// Shared with the tests of the source tree (tests/install/externalTerm/).
#include "bottomPressure.H"
#include "relativeDrag.H"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

const bool registered = registerPairTerm<RelativeDrag>("relativeDrag", "WN_relativeDrag", true);

// testHydrostatic's fit, over the particles more than 2 dx below the highest.
double bottomPressureOf(const ParticleSet& set, double dx)
{
    double yMax = -HUGE_VAL;
    for (const vector& x : set.positions()) yMax = std::max(yMax, x[1] - 2 * dx);
    return bottomPressure(set, yMax);
}

// The weight per unit width of the water over the floor's width, g sum(m) / W: the bottom pressure
// rho0 g H of a column at rest, whatever its compression (its mass, not its height, sets the weight).
double weightPerWidth(const ParticleSet& set, const Tank& tank, double g)
{
    double m = 0;
    for (const double mi : set.scalarField("m")) m += mi;
    return g * m / (tank.max[0] - tank.min[0]);
}

ParticleSet fluidOf(const fs::path& caseDir, const TimeDir& time)
{
    for (const ParticleSet& set : readTimeFolder(caseDir, time.name))
        if (set.name() == "fluid") return set;
    throw IOError((caseDir / time.name).string(), 0, "fluid", "no particle set 'fluid'");
}

int check(int argc, char** argv)
{
    Application app("externalTermCheck", "A pair term built against an installed sloshSPH, run on a still-water case.", true);
    if (!app.parse(argc, argv)) return 0;
    const fs::path caseDir = app.casePath();
    const Tank tank = readTank(caseDir);
    const FlowSettings settings = readFlowSettings(caseDir, tank);
    const double g = settings.gravity.norm();
    bool ok = registered;

    // 1. The installed sphFlow's time folders after the start: their mean bottom pressure against
    // hydrostatics within testHydrostatic's bound, 1 % of rho0 g H (there over the last fifth of the run,
    // here over the written instants: acoustic waves of period 2H/c0 ride on each).
    const auto times = listTimes(caseDir);
    double sum = 0;
    int n = 0;
    for (const TimeDir& time : times)
    {
        if (time.value == times.front().value) continue;
        const ParticleSet set = fluidOf(caseDir, time);
        const double ratio = bottomPressureOf(set, tank.dx) / weightPerWidth(set, tank, g);
        std::cout << "time " << time.name << ": bottom p / (rho0 g H) = " << ratio << "\n";
        sum += ratio;
        ++n;
    }
    std::cout << "mean over " << n << " times: " << sum / n << "\n";
    if (!(n > 0 && std::abs(sum / n - 1) < 0.01))
    {
        std::cout << "FAILED: the bottom pressure is not rho0 g H within 1 %\n";
        ok = false;
    }
    const TimeDir last = times.back();
    const ParticleSet fluid = fluidOf(caseDir, last);

    // 2. The term from system/sphSchemes, run on for 50 steps from that state.
    if (settings.schemes.runtimeTerms.size() != 1 || settings.schemes.summary().find("relativeDrag") == std::string::npos)
    {
        std::cout << "FAILED: system/sphSchemes does not select the relativeDrag term:\n" << settings.schemes.summary();
        return 1;
    }
    std::cout << "Terms:\n" << settings.schemes.summary();
    if (tank.dimension != 2) throw IOError((caseDir / "constant/tank").string(), 0, "dimension", "expected a 2D tank");
    FlowSolver<2> solver(settings, fluid);
    const int channel = pairTermTypes().at("relativeDrag").channel;
    double t = last.value;
    for (int step = 0; step < 50; ++step) t += solver.step(t, HUGE_VAL);
    const double W = solver.works()[channel];
    std::cout << "after 50 steps to time " << t << ": work of WN_relativeDrag = " << W << " J/m\n";
    // The spurious velocities of a still tank are small but not zero, so a term that is computed
    // dissipates something, and a drag never gives energy back.
    if (!(W < 0))
    {
        std::cout << "FAILED: the term's work is not negative: it was not computed in the pair loop\n";
        ok = false;
    }
    if (!ok) return 1;
    return app.end();
}

} // namespace

int main(int argc, char** argv)
{
    return runMain([&] { return check(argc, argv); });
}
