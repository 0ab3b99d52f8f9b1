// sphPostProcess: the function objects of system/controlDict run over stored time folders, as
// OpenFOAM's `<solver> -postProcess -func <name>`: probes, forces, surface gauges (and the energy rows,
// where uniform/time holds the works) at times a run wrote, without rerunning it.
//
//   sphPostProcess -case tank -func wallProbes -time '0.1:0.5'
//
// Each selected time's fluid set is loaded into the solver and the right-hand side evaluated once (so
// `forces` gets the same ghost-pair forces a run records); every selected function object then writes
// one row for that time, whatever its writeControl (timeStart and timeEnd still apply). Output goes to
// postProcessing/<name>/<first selected time>/, which must not exist yet: earlier output is never
// overwritten.
#include "application.H"
#include "caseProperties.H"
#include "controlDict.H"
#include "energyFunctionObject.H"
#include "flowSolver.H"
#include "functionObjectList.H"
#include "savedEnergy.H"
#include "solverFlowView.H"

#include <iostream>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

struct StoredTime
{
    double value = 0;
    long index = 0;
    bool hasWorks = false;
    ChannelArray works{};
    EnergyState E0;
};

StoredTime readStoredTime(const fs::path& caseDir, const TimeDir& time)
{
    StoredTime st;
    st.value = time.value;
    const fs::path file = caseDir / time.name / "uniform" / "time";
    if (!fs::exists(file)) return st;
    const Dictionary u = Dictionary::read(file);
    st.value = u.getScalarOr("value", time.value);
    st.index = u.getLabelOr("index", 0);
    if (u.found("energy"))
    {
        const SavedEnergy saved = readSavedEnergy(u.subDict("energy"));
        st.works = saved.works;
        st.E0 = saved.E0;
        st.hasWorks = true;
    }
    return st;
}

// Only the function objects named by -func (all of them without it), checked against controlDict.
Dictionary selectFunctions(const ControlDict& control, const std::vector<std::string>& names)
{
    const Dictionary& all = control.functions;
    if (names.empty()) return all;
    Dictionary chosen("functions", all.file(), all.line());
    for (const std::string& n : names)
    {
        if (!all.found(n) || !all.isDict(n))
        {
            std::string valid;
            for (const auto& k : all.keys()) valid += " " + k;
            throw IOError(control.file.string(), all.line(), "functions/" + n,
                          "-func " + n + ": no such function object in controlDict's functions; they are:" + valid);
        }
        chosen.setDict(n, all.subDict(n));
    }
    return chosen;
}

template<int D>
void postProcess(const fs::path& caseDir, const Tank& tank, const std::vector<TimeDir>& times,
                 const std::vector<std::string>& names)
{
    const ControlDict control = ControlDict::read(caseDir);
    const Dictionary functions = selectFunctions(control, names);
    if (functions.keys().empty()) throw IOError(control.file.string(), 0, "functions", "no function objects to run");
    for (const std::string& n : functions.keys())
    {
        const fs::path out = caseDir / "postProcessing" / n / times.front().name;
        if (fs::exists(out))
        {
            throw std::runtime_error(out.string() + " exists: sphPostProcess never overwrites earlier output "
                                     "(remove it, or select other times)");
        }
    }
    const FlowSettings settings = readFlowSettings(caseDir, tank);
    FunctionObjectList fos(functions, FunctionObjectContext{caseDir, times.front().name, control.writeOptions.precision});
    EnergyFunctionObject* energy = fos.find<EnergyFunctionObject>();
    for (const TimeDir& time : times)
    {
        std::cout << "Time = " << time.name << "\n";
        const StoredTime st = readStoredTime(caseDir, time);
        ParticleSet fluid;
        bool found = false;
        for (auto& set : readTimeFolder(caseDir, time.name))
            if (set.name() == "fluid") { fluid = set; found = true; }
        if (!found) throw IOError((caseDir / time.name).string(), 0, "", "no particle set 'fluid'");
        if (energy && !st.hasWorks)
        {
            throw IOError((caseDir / time.name / "uniform" / "time").string(), 0, "energy",
                          "the energy function object needs the works a run saves here, and there are none");
        }
        if (energy) energy->setReference(st.E0);
        FlowSolver<D> solver(settings, fluid);
        solver.works() = st.works;
        solver.setRecordWallForces(fos.needsWallForces());
        typename FlowSolver<D>::Derivative k;
        typename FlowSolver<D>::StageInfo info;
        solver.evaluate(solver.state(), st.value, k, info);
        fos.execute(SolverFlowView<D>(solver, st.value, st.index), true, true);
    }
    fos.flush();
    for (const auto& fo : fos.objects()) std::cout << "Function object " << fo->name() << ": " << fo->summary() << "\n";
}

} // namespace

int main(int argc, char** argv)
{
    return runMain([&] {
        Application app("sphPostProcess",
                        "Run controlDict's function objects (all, or those named by -func) over stored time folders.",
                        true);
        app.options().add_options()("func", boost::program_options::value<std::vector<std::string>>()->composing(),
                                    "a function object of controlDict's functions to run (repeatable)");
        if (!app.parse(argc, argv)) return 0;
        const Tank tank = readTank(app.casePath());
        const auto times = app.selectedTimes();
        if (times.empty()) throw std::runtime_error("no time folder matches the selection in case " + app.casePath().string());
        const auto names = app.has("func") ? app.get<std::vector<std::string>>("func") : std::vector<std::string>{};
        if (tank.dimension == 2) postProcess<2>(app.casePath(), tank, times, names);
        else postProcess<3>(app.casePath(), tank, times, names);
        return app.end();
    });
}
