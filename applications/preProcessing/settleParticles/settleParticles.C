// settleParticles: a settled start (OpenFOAM's potentialFoam or setFields as a start-state utility;
// SPHinXsys's particle relaxation for body-fitted particles). Runs the case's own solver (its schemes,
// walls, tank and gravity, controlDict's time-step limits) from the start time folder with the tank at
// rest and the velocities damped (particleSettling.H), then writes the settled state back as the
// start folder with U = 0. The folder as it was is kept as <start>.unsettled/ (replaced by each run:
// it is the state before the latest settling); both writes are atomic, so a failed or interrupted
// settling leaves the start folder as it was. doc/architecture.md, "The still tank", has the
// measurements behind the defaults.
#include "application.H"
#include "caseCheck.H"
#include "caseProperties.H"
#include "controlDict.H"
#include "flowSolver.H"
#include "particleSettling.H"
#include "tankShape.H"
#include "timeFolders.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace sph;

namespace
{

// An option's number, or an error naming the option and what it expects.
double positiveOption(const Application& app, const std::string& option, double fallback, bool zeroAllowed)
{
    if (!app.has(option)) return fallback;
    const std::string text = app.get<std::string>(option);
    double value = 0;
    std::size_t used = 0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value) || value < 0 || (!zeroAllowed && value == 0))
        throw std::invalid_argument("option -" + option + " " + text + ": expected a time in s, " +
                                    (zeroAllowed ? ">= 0" : "> 0"));
    return value;
}

template<int D>
void settle(const Application& app, const Tank& tank)
{
    const fs::path caseDir = app.casePath();
    // The options are checked before anything is read or run; the defaults need the water (below).
    const SettlingControls::Damping damping =
        app.has("damping") ? settlingDamping(app.get<std::string>("damping")) : SettlingControls::Damping::viscous;
    const double time = positiveOption(app, "settlingTime", 0, true), tau = positiveOption(app, "tau", 0, false);
    if (app.has("tau") && damping != SettlingControls::Damping::viscous)
        throw std::invalid_argument("option -tau is the viscous damping's time: -damping " +
                                    std::string(settlingDampingName(damping)) + " has none");

    const ControlDict control = ControlDict::read(caseDir);
    FlowSettings settings = readFlowSettings(caseDir, tank);
    settings.timeStep =
        timeStepControls(control);
    const StartPoint start = readStart(caseDir, control, tank, RecoverWrites::yes);
    if (start.hasEnergyReference)
        throw IOError((caseDir / start.name / "uniform" / "time").string(), 0, "energy",
                      "the start folder " + start.name + " is a run's restart state (it holds the energies of a run "
                      "so far): settle the case's initial folder, before any run");
    // The still water the run starts from is that of the tank at rest under gravity: a motion that has
    // already moved the tank at the start time would settle against walls where they are not.
    const TankMotion& motion = settings.motion.motion;
    if (motion.kind() != TankMotion::Kind::none)
    {
        const double speed = std::abs(motion.velocity(start.time)), shift = std::abs(motion.displacement(start.time));
        if (speed > 0 || shift > 0)
        {
            std::ostringstream os;
            os << std::setprecision(6) << "the tank moves at the start time " << start.time << " (velocity " << speed
               << " m/s, displacement " << shift
               << " m): settleParticles settles the water of a tank at rest; settle the folder of t = 0, where every "
                  "motion starts from rest";
            throw IOError((caseDir / "constant/motionProperties").string(), 0, "motion", os.str());
        }
        std::cout << "The tank's motion is held at rest while settling (the water settles under gravity alone)\n";
        settings.motion.motion = TankMotion();
    }
    FlowSolver<D> solver(settings, start.fluid);
    setWallParticles(solver, start, caseDir);
    const double T1 = firstSloshingPeriod(solver);
    if (!std::isfinite(T1) && (!app.has("settlingTime") || (damping == SettlingControls::Damping::viscous && !app.has("tau"))))
        throw IOError((caseDir / "constant/g").string(), 0, "value",
                      "no gravity: the defaults of -settlingTime and -tau are multiples of the water's first sloshing "
                      "period; give both");
    SettlingControls controls = defaultSettling(T1);
    controls.damping = damping;
    if (app.has("settlingTime")) controls.time = time;
    if (app.has("tau")) controls.tau = tau;
    std::cout << "The water's first sloshing period T1 = " << std::setprecision(4) << T1
              << " s (the defaults: -settlingTime 6 T1, -tau 0.75 T1)\n";

    // The speeds are said relative to sqrt(g H), H the water's height along gravity.
    const vector g = settings.gravity;
    const double gNorm = g.norm();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const vector& x : start.fluid.positions())
    {
        const double up = gNorm > 0 ? -x.dot(g) / gNorm : x[1];
        lo = std::min(lo, up);
        hi = std::max(hi, up);
    }
    const double U = std::sqrt(std::max(gNorm * (hi - lo + tank.dx), 1e-300));
    std::cout << "Settling " << start.fluid.size() << " particles of time folder " << start.name << " for "
              << controls.time << " s, damping " << settlingDampingName(controls.damping);
    if (controls.damping == SettlingControls::Damping::viscous) std::cout << " (tau " << controls.tau << " s)";
    std::cout << "; speeds below in sqrt(g H) = " << std::setprecision(4) << U << " m/s\n";

    double nextLog = start.time;
    const double logEvery = controls.time / 10;
    const SettlingReport report = settleParticles(solver, start.time, controls, [&](double t, const SettlingReport& r) {
        if (t < nextLog - 1e-12 * std::max(1.0, std::abs(t))) return;
        nextLog += logEvery;
        double um = 0;
        for (const auto& u : solver.state().u) um = std::max(um, u.norm());
        std::cout << "Time = " << std::setprecision(6) << t << "  step " << r.steps << "  |U|max " << std::setprecision(4)
                  << um / U << " sqrt(gH)";
        if (controls.damping == SettlingControls::Damping::kinetic) std::cout << "  resets " << r.resets;
        std::cout << std::endl;
    });
    std::cout << "Settled in " << report.steps << " steps";
    if (controls.damping == SettlingControls::Damping::kinetic) std::cout << " (" << report.resets << " resets)";
    std::cout << ": largest displacement " << std::setprecision(4) << report.maxDisplacement << " m ("
              << report.maxDisplacement / tank.dx << " dx), residual speed |U|max " << report.residualSpeed << " m/s ("
              << report.residualSpeed / U << " sqrt(gH)), rms " << report.residualRmsSpeed / U << " sqrt(gH); U set to 0\n";

    // The settled fluid with the start's own fields that no model computes, carried by particle.
    ParticleSet fluid = solver.toParticleSet("fluid");
    carryStartFields(fluid, start.fluid);
    checkParticleSet(fluid, (caseDir / start.name / "fluid").string(), &tank);
    std::vector<const ParticleSet*> sets{&fluid};
    for (const ParticleSet& set : start.carriedSets) sets.push_back(&set);
    Dictionary uniformTime = Dictionary::read(caseDir / start.name / "uniform" / "time");
    uniformTime.remove("FoamFile");  // written anew with the folder

    // First the original, whole, as <start>.unsettled; then the settled state in its place.
    const std::string keep = start.name + ".unsettled";
    const fs::path staging = beginFolderWrite(caseDir, keep);
    fs::copy(caseDir / start.name, staging, fs::copy_options::recursive);
    publishFolder(caseDir, keep);
    writeTimeFolder(caseDir, start.name, sets, uniformTime, control.writeOptions);
    std::cout << "Written " << (caseDir / start.name).string() << "; the folder as it was is "
              << (caseDir / keep).string() << " (move it back to undo)\n";
}

} // namespace

int main(int argc, char** argv)
{
    return runMain([&] {
        Application app("settleParticles",
                        "Settle the start time folder's particles with the case's own solver (the tank at rest, the\n"
                        "velocities damped) and write them back with U = 0, keeping the folder as <start>.unsettled.");
        app.options().add_options()
            ("settlingTime", po::value<std::string>(), "how long to settle, s (default 6 T1, T1 the water's first "
                                                       "sloshing period)")
            ("damping", po::value<std::string>(), "kinetic (zero every velocity at each kinetic-energy peak) or viscous "
                                                   "(a force -u/tau; the default)")
            ("tau", po::value<std::string>(), "the viscous damping's time, s (default 0.75 T1)");
        if (!app.parse(argc, argv)) return 0;
        const Tank tank = readTank(app.casePath());
        if (tank.dimension == 2) settle<2>(app, tank);
        else settle<3>(app, tank);
        return app.end();
    });
}
