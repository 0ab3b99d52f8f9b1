#include "caseCheck.H"

#include "functionObjectList.H"
#include "savedEnergy.H"
#include "timeFolders.H"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sph
{

namespace fs = std::filesystem;

namespace
{

// True when some time format (general, fixed or scientific, 1 to 17 digits) prints `value` as `name`:
// the folder is named after that time, whatever timeFormat wrote it.
bool printsAs(double value, const std::string& name)
{
    for (const TimeFormatKind kind : {TimeFormatKind::general, TimeFormatKind::fixed, TimeFormatKind::scientific})
        for (int precision = 1; precision <= 17; ++precision)
            if (timeName(value, TimeFormat{kind, precision}) == name) return true;
    return false;
}

// A run starts from what a solver or blockParticles wrote: uniform/time is always there, and its value
// is the time its folder is named after (else the run would restart at another time and overwrite
// the folders of that time).
void checkUniformTime(const fs::path& uniform, const Dictionary& u, const TimeDir& folder)
{
    const double value = u.getScalar("value");
    if (!printsAs(value, folder.name) && findTime({folder}, value) == nullptr)
    {
        std::ostringstream os;
        os << std::setprecision(17) << "value " << value << " is not the time of its folder " << folder.name
           << ": expected a value that prints as " << folder.name << " (a folder renamed or copied by hand?)";
        throw IOError(uniform.string(), u.entry("value").line, "value", os.str());
    }
}

} // namespace

StartPoint readStart(const fs::path& caseDir, const ControlDict& control, const Tank& tank, RecoverWrites recover)
{
    if (recover == RecoverWrites::yes) recoverInterruptedWrites(caseDir);
    const TimeDir chosen = startTimeFolder(listTimes(caseDir), control, caseDir);
    StartPoint s;
    s.name = chosen.name;
    s.time = chosen.value;
    const auto sets = readTimeFolder(caseDir, chosen.name);
    bool found = false;
    for (const auto& set : sets)
    {
        if (set.name() == "fluid") { s.fluid = set; found = true; }
        else s.carriedSets.push_back(set);
    }
    if (!found) throw IOError((caseDir / chosen.name).string(), 0, "", "no particle set 'fluid' in the start time folder");
    for (const char* f : {"U", "rho", "m"})
        if (!s.fluid.hasScalar(f) && !s.fluid.hasVector(f))
            throw IOError((caseDir / chosen.name / "fluid").string(), 0, f, "missing field");
    checkParticleSet(s.fluid, (caseDir / chosen.name / "fluid").string(), &tank);
    const fs::path uniform = caseDir / chosen.name / "uniform" / "time";
    // Without it the step index and the integrated works would silently restart from zero.
    if (!fs::exists(uniform))
        throw IOError(uniform.string(), 0, "",
                      "the start time folder " + chosen.name + " has no uniform/time (the exact time, step and "
                      "works a run continues from; blockParticles and sphFlow write it)");
    {
        const Dictionary u = Dictionary::read(uniform);
        checkUniformTime(uniform, u, chosen);
        s.time = u.getScalar("value");  // the exact time, not its rounded folder name
        s.index = u.getLabelOr("index", 0);
        u.found("name");
        u.found("deltaT");
        u.found("deltaT0");
        if (u.found("energy"))
        {
            const SavedEnergy saved = readSavedEnergy(u.subDict("energy"));
            s.works = saved.works;
            s.E0 = saved.E0;
            s.hasEnergyReference = true;
        }
        u.checkUnknownKeywords();
    }
    // Checked before anything is written: a run with nothing to do would still truncate energy.dat.
    if (!(control.endTime > s.time))
    {
        std::ostringstream os;
        os << std::setprecision(17) << "endTime " << control.endTime << " is not after the start time " << s.time
           << " (time folder " << s.name << "): nothing to run";
        throw IOError(control.file.string(), Dictionary::read(control.file).entry("endTime").line, "endTime", os.str());
    }
    return s;
}

template<int D>
void setWallParticles(FlowSolver<D>& solver, const StartPoint& start, const fs::path& caseDir)
{
    if (solver.settings().schemes.walls.model != WallCondition::Model::fixedParticles) return;
    // The wall particles are the start folder's set `walls`, fixed in the tank's frame.
    const auto walls = std::find_if(start.carriedSets.begin(), start.carriedSets.end(),
                                    [](const ParticleSet& p) { return p.name() == "walls"; });
    if (walls == start.carriedSets.end())
        throw IOError((caseDir / start.name).string(), 0, "walls",
                      "system/sphSchemes' walls use model fixedParticles, and the start folder has no particle set 'walls'");
    solver.setWallParticles(*walls);
}

void carryStartFields(ParticleSet& fluid, const ParticleSet& startFluid)
{
    for (const auto& [n, f] : startFluid.scalarFields())
        if (!fluid.hasScalar(n)) fluid.scalarField(n) = f;
    for (const auto& [n, f] : startFluid.vectorFields())
        if (!fluid.hasVector(n)) fluid.vectorField(n) = f;
    for (const auto& [n, f] : startFluid.labelFields())
        if (!fluid.hasLabel(n)) fluid.labelField(n) = f;
}

std::vector<std::string> dictionaryErrors(const fs::path& caseDir)
{
    std::vector<fs::path> files;
    for (const char* folder : {"system", "constant"})
    {
        std::error_code ec;
        const fs::path dir = caseDir / folder;
        if (!fs::is_directory(dir, ec)) continue;
        for (const auto& e : fs::recursive_directory_iterator(dir, ec))
        {
            const std::string name = e.path().filename().string();
            // Hidden files and a writer's temporaries are not the case's dictionaries.
            if (e.is_regular_file() && name[0] != '.' && name.find(".tmp.") == std::string::npos) files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    std::vector<std::string> errors;
    for (const fs::path& file : files)
    {
        try
        {
            Dictionary::read(file);
        }
        catch (const IOError& e)
        {
            errors.push_back(e.what());
        }
    }
    return errors;
}

void checkFunctionObjects(const ControlDict& control, const std::string& startName)
{
    const fs::path scratch = fs::temp_directory_path() / ("sloshSPH-check-" + std::to_string(::getpid()));
    try
    {
        const FunctionObjectList list(control.functions, FunctionObjectContext{scratch, startName, control.writeOptions.precision});
    }
    catch (...)
    {
        std::error_code ignored;
        fs::remove_all(scratch, ignored);
        throw;
    }
    std::error_code ignored;
    fs::remove_all(scratch, ignored);
}

template<int D>
StartTimeStep startTimeStep(FlowSolver<D>& solver, const ControlDict& control, const StartPoint& start)
{
    typename FlowSolver<D>::Derivative k;
    typename FlowSolver<D>::StageInfo info;
    solver.evaluate(solver.state(), start.time, k, info);
    const TimeStepControls controls = timeStepControls(control);
    // The solver's own limit with one factor at a time, the others infinite: each limit alone.
    const double inf = std::numeric_limits<double>::infinity();
    auto alone = [&](const TimeStepControls& c) {
        solver.setTimeStepControls(c);
        return solver.stableDeltaT(info);
    };
    StartTimeStep s;
    s.acoustic = alone({controls.maxCFL, inf, inf, inf});
    s.viscous = alone({inf, controls.maxViscousNumber, inf, inf});
    s.diffusion = alone({inf, inf, controls.maxDiffusionNumber, inf});
    s.force = alone({inf, inf, inf, controls.maxForceNumber});
    solver.setTimeStepControls(controls);
    typename FlowSolver<D>::TimeStepLimit binding;
    s.allowed = solver.stableDeltaT(info, &binding);
    s.binding = FlowSolver<D>::limitName(binding);
    // The first step of a run from step 0 is also bounded by deltaT, every step by maxDeltaT.
    if (start.index == 0 && control.deltaT < s.allowed) { s.allowed = control.deltaT; s.binding = "deltaT"; }
    if (control.maxDeltaT < s.allowed) { s.allowed = control.maxDeltaT; s.binding = "maxDeltaT"; }
    return s;
}

double estimatedPeakBytes(std::size_t particles, std::size_t neighbourListEntries, int dimension)
{
    // The program and its fixed buffers: the intercepts of fits of sphFlow's peak resident set (GNU
    // time's %M; deltaALESPH, mirror walls, one thread, 10 steps, one folder written) through two sizes.
    const double base = dimension == 2 ? 5374.0 * 1024 : 6607.0 * 1024;
    // Per particle besides the neighbour lists: sphBenchmarks' Memory/ and Memory3D/ (deltaALESPH, 1e6,
    // after one RK4 step) less their lists, 4 B an entry (tests/benchmarks/README.md): 2D 1170 B less
    // 2 x 70.7 x 4 B, 3D 1877 B less 249 x 4 B (neighbourSkin 0). The lists are the start's, counted.
    const double perParticle = dimension == 2 ? 604.0 : 880.0;
    return base + perParticle * static_cast<double>(particles) + 4.0 * static_cast<double>(neighbourListEntries);
}

template<int D>
std::string startSummary(const FlowSolver<D>& solver, const StartPoint& start, const StartTimeStep& step)
{
    const FlowSettings& settings = solver.settings();
    std::ostringstream os;
    os << std::setprecision(6);
    os << "Particles: " << solver.size() << " fluid";
    if (solver.wallParticleCount() > 0) os << ", " << solver.wallParticleCount() << " wall";
    for (const ParticleSet& set : start.carriedSets) os << ", set " << set.name() << " " << set.size();
    os << "\nSpacing: dx = " << settings.tank.dx << " m, h = " << settings.schemes.h << " m (hByDx "
       << settings.schemes.hByDx << "), " << D << "D\n";
    auto limit = [&](const char* name, double dt, const char* rule) {
        os << "    " << std::left << std::setw(10) << name << std::setw(36) << rule;
        if (std::isinf(dt)) os << "does not apply\n";
        else os << dt << " s\n";
    };
    os << "Time-step limits at the start (time " << start.time << "):\n";
    limit("acoustic", step.acoustic, "maxCFL h / c0");
    limit("viscous", step.viscous, "maxViscousNumber h^2 / nu");
    limit("diffusion", step.diffusion, "maxDiffusionNumber h^2 / delta");
    limit("force", step.force, "maxForceNumber sqrt(h / |a|max)");
    os << "    first step " << step.allowed << " s (the " << step.binding << " limit)\n";
    const double bytes = estimatedPeakBytes(solver.size(), solver.neighbourListEntries(), D);
    os << "Memory: about " << std::setprecision(3) << bytes / (1024.0 * 1024.0) << " MiB peak resident for the run\n";
    const double machine = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
    if (machine > 0 && bytes > 0.9 * machine)
    {
        // The kept lists are two of the skin's size; without a skin there is one of the stage's.
        os << "Warning: that is more than 90 % of this machine's " << machine / (1024.0 * 1024.0 * 1024.0) << " GiB";
        if (solver.neighbourSkin() > 0)
            os << "; `neighbourSkin 0;` in system/sphSchemes holds one neighbour list instead of two"
                  " (tests/benchmarks/README.md: 3D 4.8 -> 1.9 kB per particle)";
        os << "\n";
    }
    return os.str();
}

template void setWallParticles<2>(FlowSolver<2>&, const StartPoint&, const fs::path&);
template void setWallParticles<3>(FlowSolver<3>&, const StartPoint&, const fs::path&);
template StartTimeStep startTimeStep<2>(FlowSolver<2>&, const ControlDict&, const StartPoint&);
template StartTimeStep startTimeStep<3>(FlowSolver<3>&, const ControlDict&, const StartPoint&);
template std::string startSummary<2>(const FlowSolver<2>&, const StartPoint&, const StartTimeStep&);
template std::string startSummary<3>(const FlowSolver<3>&, const StartPoint&, const StartTimeStep&);

} // namespace sph
