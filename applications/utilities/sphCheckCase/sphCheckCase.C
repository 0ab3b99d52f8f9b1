// sphCheckCase: checks a case before a run, as checkMesh does for OpenFOAM's meshes. Every dictionary
// of system/ and constant/ is read (each one that cannot be read is named with its file and line);
// then what sphFlow reads at its start, with sphFlow's own checks: the start folder's particles
// inside the tank, unique ids, fields of one length, finite values, positive masses (checkParticleSet,
// also on the other particle sets, without the tank), the schemes, the function objects. It prints
// the particle count and spacing, the time step each limit (acoustic, viscous, diffusion, force)
// allows at the start, and the memory the run will need. Exit status 1 when anything is wrong.
// Nothing in the case is written.
#include "application.H"
#include "caseCheck.H"
#include "caseProperties.H"
#include "controlDict.H"
#include "flowSolver.H"

#include <iostream>
#include <memory>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

template<int D>
void checkStart(const fs::path& caseDir, const Tank& tank)
{
    const ControlDict control = ControlDict::read(caseDir);
    const FlowSettings settings = readFlowSettings(caseDir, tank);
    const StartPoint start = readStart(caseDir, control, tank, RecoverWrites::no);
    for (const ParticleSet& set : start.carriedSets)
        checkParticleSet(set, (caseDir / start.name / set.name()).string(), nullptr);
    FlowSolver<D> solver(settings, start.fluid);
    setWallParticles(solver, start, caseDir);
    checkFunctionObjects(control, start.name);
    std::cout << "Start folder " << start.name << ": checked\n" << startSummary(solver, start, startTimeStep(solver, control, start));
}

} // namespace

int main(int argc, char** argv)
{
    return runMain([&] {
        Application app("sphCheckCase", "Checks a case before a run: dictionaries, particles, start time-step limits, memory.");
        if (!app.parse(argc, argv)) return 0;
        const fs::path caseDir = app.casePath();
        const std::vector<std::string> errors = dictionaryErrors(caseDir);
        for (const std::string& e : errors) std::cout << "--> FAILED: " << e << "\n\n";
        std::cout << "Dictionaries of system/ and constant/: " << (errors.empty() ? "all read" : std::to_string(errors.size()) + " not read")
                  << "\n";
        try
        {
            const Tank tank = readTank(caseDir);
            if (tank.dimension == 2) checkStart<2>(caseDir, tank);
            else checkStart<3>(caseDir, tank);
        }
        catch (const std::exception& e)
        {
            std::cout << "--> FAILED: " << e.what() << "\n";
            std::cout << "\nFailed: the case has errors\n";
            return 1;
        }
        if (!errors.empty())
        {
            std::cout << "\nFailed: the case has errors\n";
            return 1;
        }
        std::cout << "\nCase OK\n";
        return app.end();
    });
}
