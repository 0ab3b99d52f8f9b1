// sphFlow: weakly-compressible SPH for violent sloshing, from standard SPH to delta-LES-SPH in ALE form
// with particle shifting. Reads constant/{tank,transportProperties,g,motionProperties},
// system/{controlDict,sphSchemes} and the start time folder; writes time folders and the function
// objects' output.
#include "application.H"
#include "caseCheck.H"
#include "caseProperties.H"
#include "controlDict.H"
#include "energyFunctionObject.H"
#include "flowSolver.H"
#include "functionObjectList.H"
#include "savedEnergy.H"
#include "solverFlowView.H"
#include "sphSchemes.H"
#include "tankMotion.H"
#include "tankShape.H"
#include "timeFolders.H"
#include "timeStepWatch.H"
#ifdef SLOSHSPH_HAVE_MPI
#include "parallelRun.H"
#else
namespace sph { template<int D> class ParallelRun; }  // -parallel is refused without MPI
#endif

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <set>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

// The SIGINT or SIGTERM received, read by the time loop between steps: a handler can safely do no more.
volatile std::sig_atomic_t stopSignal = 0;

void requestStop(int signal) { stopSignal = signal; }

void installStopHandlers()
{
    struct sigaction action = {};
    action.sa_handler = requestStop;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: a second signal of the same kind stops at once (time folders are renamed into place
    // only when complete, so that loses no folder); SA_RESTART: a write in progress is not cut short.
    action.sa_flags = SA_RESTART | SA_RESETHAND;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

template<int D>
class Run
{
public:
    // dryRun: everything read and checked, nothing written (no interrupted write put back, the function
    // objects built in a scratch folder); dryRunSummary() then says what the run would be.
    // par: a parallel run's process (sphFlow -parallel), which reads and writes its processor folder.
    Run(const fs::path& caseDir, const Tank& tank, bool dryRun, ParallelRun<D>* par = nullptr)
        : caseDir_(caseDir), writeDir_(caseDir), par_(par)
    {
        control_ = ControlDict::read(caseDir);
        FlowSettings settings = readFlowSettings(caseDir, tank);
        settings.timeStep = timeStepControls();
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
        {
            writeDir_ = par_->processorDir();
            start_ = readStart(writeDir_, par_->commonStart(control_), tank, RecoverWrites::no);
            checkParallelStart();
        }
        else
#endif
        start_ = readStart(caseDir, control_, tank, dryRun ? RecoverWrites::no : RecoverWrites::yes);
        stepWatch_ = TimeStepWatch(TimeStepWatch::Settings{control_.minDeltaTFraction});
        for (const TimeDir& t : listTimes(writeDir_)) foldersBeforeRun_.insert(t.name);
        // %.{p}g with p < 17 does not round-trip every double.
        if (control_.writeOptions.format == WriteFormat::ascii && control_.writeOptions.precision < 17)
            std::cerr << "--> sloshSPH Warning: " << control_.file.string() << ": writeFormat ascii with writePrecision "
                      << control_.writeOptions.precision << ": restarts from ascii time folders are exact only at "
                         "writePrecision 17 (or use writeFormat binary)\n";
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
        {
            solver_ = par_->makeSolver(settings, start_.fluid, start_.carriedSets);
            // Every processor's uniform/time holds the whole run's works: rank 0 carries them on.
            if (par_->comm().master()) solver_->works() = start_.works;
            particles_ = par_->comm().sumAll(static_cast<long>(par_->halo().ownedCount()));
            std::cout << "Parallel: " << par_->comm().size() << " processes; " << par_->summary() << "\n";
        }
        else
#endif
        {
            solver_ = std::make_unique<FlowSolver<D>>(settings, start_.fluid);
            setWallParticles(*solver_, start_, caseDir);
            solver_->works() = start_.works;
            particles_ = static_cast<long>(solver_->size());
        }

        std::cout << "Dimension " << D << ", " << particles_ << " particles, rho0 = " << settings.transport.rho0
                  << ", nu = " << settings.transport.nu << ", c0 = " << settings.transport.c0 << "\n"
                  << "Frame " << (settings.motion.frame == Frame::tank ? "tank" : "inertial") << "\n"
                  << "Terms:\n" << settings.schemes.summary()
                  << carriedSummary()
                  << "Starting from time " << start_.name << " (step " << start_.index << ")\n\n";

        if (dryRun) checkFunctionObjects(control_, start_.name);
        else createFunctionObjects();
    }

    std::string dryRunSummary()
    {
        return startSummary(*solver_, start_, startTimeStep(*solver_, control_, start_));
    }

    int run()
    {
        const auto wallStart = std::chrono::steady_clock::now();
        double t = start_.time;
        long index = start_.index;
        const double tStart = t;
        double lastDt = 0;
        double lastWritten = t;
        std::string lastName = start_.name;
        const double eps = 1e-12;  // relative tolerance for "at the write time"

        bool timeFolderWritten = false;  // at t: the function objects' writeTime control
        int stoppedBy = 0;               // the signal that stopped the run
        auto writeNow = [&](double time) {
            TimeFormat& tf = control_.timeFormat;
            const std::string name = distinctTimeName(time, lastWritten, tf);
            writeTime(time, name, index, lastDt, PurgeOld::yes);
            lastWritten = time;
            lastName = name;
            timeFolderWritten = true;
        };

        installStopHandlers();
        try
        {
            while (true)
            {
                if (control_.reReadIfModified()) solver_->setTimeStepControls(timeStepControls());
#ifdef SLOSHSPH_HAVE_MPI
                if (par_) stopSignal = static_cast<int>(par_->comm().maxAll(static_cast<long>(stopSignal)));  // every process stops
#endif
                if (stopSignal != 0)
                {
                    stoppedBy = stopSignal;
                    const char* signalName = stoppedBy == SIGINT ? "SIGINT" : "SIGTERM";
                    // Before the first step the state is the start folder's: rewriting it would change it.
                    if (index == start_.index)
                        std::cerr << "\n--> sloshSPH: " << signalName << " before the first step: stopping, the start folder "
                                  << start_.name << " is left as it was\n";
                    else
                    {
                        if (!timeFolderWritten) writeNow(t);
                        std::cerr << "\n--> sloshSPH: " << signalName << ": stopped at time " << std::setprecision(10) << t
                                  << " (step " << index << "), the state is in time folder " << lastName << "\n";
                    }
                    break;
                }
                if (control_.stopAt == ControlDict::StopAt::writeNow)
                {
                    std::cout << "stopAt writeNow: writing time " << t << " and stopping\n";
                    writeNow(t);
                    break;
                }
                if (control_.stopAt == ControlDict::StopAt::noWriteNow)
                {
                    std::cout << "stopAt noWriteNow: stopping at time " << t << " without writing\n";
                    break;
                }
                if (t >= control_.endTime * (1 - eps) - eps) break;

                double dtMax = std::min(control_.maxDeltaT, control_.endTime - t);
                if (index == 0) dtMax = std::min(dtMax, control_.deltaT);
                double nextWrite = HUGE_VAL;
                if (control_.writeControl != ControlDict::WriteControl::timeStep)
                {
                    nextWrite = (std::floor(t / control_.writeInterval * (1 + eps) + eps) + 1) * control_.writeInterval;
                    if (control_.writeControl == ControlDict::WriteControl::adjustableRunTime)
                        dtMax = std::min(dtMax, nextWrite - t);
                }
                double dt;
                try
                {
#ifdef SLOSHSPH_HAVE_MPI
                    if (par_) par_->beforeStep(solver_, t);
#endif
                    // The function objects sample at the step's start time, after its first stage.
                    dt = solver_->step(t, dtMax, [&] {
                        const auto start = std::chrono::steady_clock::now();
                        executeFunctionObjects(t, index, false, timeFolderWritten);
                        timeFolderWritten = false;
                        functionObjectSeconds_ += secondsSince(start);
                    });
                }
                catch (const FlowFailure& f)
                {
                    failOrAbort(t, index, lastDt, f.what());
                    return 1;
                }
                // The collapse check uses the stability limit: a step clipped to a write time may be short.
                lastDt = dt;
                const std::string collapse =
                    stepWatch_.check(solver_->lastStableDeltaT(), FlowSolver<D>::limitName(solver_->lastBindingLimit()));
                if (!collapse.empty())
                {
                    t += dt;
                    ++index;
                    fail(t, index, dt, collapse);
                    return 1;
                }
                // Land exactly on the write and end times when the step was clipped to them.
                const double tNew = t + dt;
                if (dt == nextWrite - t) t = nextWrite;
                else if (dt == control_.endTime - t) t = control_.endTime;
                else t = tNew;
                ++index;

                bool write = false;
                if (control_.writeControl == ControlDict::WriteControl::timeStep)
                    write = index % static_cast<long>(control_.writeInterval) == 0;
                else
                    write = t >= nextWrite * (1 - eps) - eps;
                const bool end = t >= control_.endTime * (1 - eps) - eps;
                if (control_.stopAt == ControlDict::StopAt::nextWrite && write) { writeNow(t); break; }
                if (write || end) writeNow(t);

                if (index % control_.logInterval == 0 || write || end)
                {
                    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
                    const double done = (t - tStart) / std::max(control_.endTime - tStart, 1e-300);
                    std::cout << "Time = " << std::setprecision(8) << t << "  step " << index << "  deltaT = "
                              << std::setprecision(4) << dt << " ("
                              << (dt < solver_->lastStableDeltaT() * (1 - 1e-6) ? "maxDeltaT, write or end time; " : "")
                              << FlowSolver<D>::limitName(solver_->lastBindingLimit()) << " limit "
                              << solver_->lastStableDeltaT() << ")  particles " << particles_ << "  clock "
                              << std::setprecision(4) << elapsed << " s  left ~ "
                              << (done > 0 ? elapsed * (1 - done) / done : 0.0) << " s" << std::endl;  // a log read while it runs
                    if (!par_ && solver_->lastBindingLimit() == FlowSolver<D>::TimeStepLimit::diffusion) logDiffusivityHotSpot(t);
                }
            }
            const auto endStart = std::chrono::steady_clock::now();
            executeFunctionObjectsAtEnd(t, index, timeFolderWritten);
            functionObjectSeconds_ += secondsSince(endStart);
        }
        catch (const FlowFailure& f)
        {
            failOrAbort(t, index, lastDt, f.what());
            return 1;
        }
        // No step, no rows: an earlier run's files of the same start time are left as they were.
        if (index != start_.index) functionObjects_.flush();
        // The wall fix-up is a guard: a wall that leaks is a defect of the boundary, said once at the end.
        if (const long leaked = diagnostics().wallReflections; leaked > 0)
        {
            // The guard reflects at the tank's own wall: the box's planes, or a shaped tank's section.
            const bool ghosts = solver_->settings().schemes.walls.model == WallCondition::Model::mirrorGhosts;
            std::cerr << "--> sloshSPH Warning: particles passed through the "
                      << (ghosts ? std::string("mirror-ghost walls ")
                                 : "tank's " + tankShapeName(solver_->settings().tank) + " wall (fixed wall particles) ")
                      << leaked
                      << " times and were put back by the wall fix-up (doc/robustness.md: the wall leak)" << std::endl;
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        std::cout << "\nRan " << index - start_.index << " steps to time " << t << " in " << elapsed << " s ("
                  << (index - start_.index) * particles_ / std::max(elapsed, 1e-9) << " particle-steps/s, "
                  << omp_get_max_threads() << " threads)\n";
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
            std::cout << "Parallel: " << par_->comm().size() << " processes, the particles redistributed "
                      << par_->redistributions() << " times (re-decomposed " << par_->redecompositions()
                      << "); " << par_->summary() << "\n(the phases below are the last distribution's)\n";
#endif
        writePhaseTable(std::cout, solver_->phaseTimes(),
                        {{"function objects", functionObjectSeconds_}, {"writing", writeSeconds_}}, elapsed);
        // The process's CPU time (all threads): on a shared machine steadier than the wall time.
        std::cout << "CPU time " << static_cast<double>(std::clock()) / CLOCKS_PER_SEC << " s\n";
        // The shell's convention for a process ended by a signal: a script sees that the run did not finish.
        if (stoppedBy != 0) return 128 + stoppedBy;
        return 0;
    }

private:
    fs::path caseDir_;
    fs::path writeDir_;          // where the time folders are: the case, or a parallel run's processor folder
    ParallelRun<D>* par_ = nullptr;
    long particles_ = 0;         // fluid particles (of every process)
    bool hasFunctionObjects_ = false;  // on any process (rank 0 holds a parallel run's)
    bool hasEnergy_ = false;           // an energy function object: uniform/time gets its reference
    EnergyState reference_;
    ControlDict control_;
    StartPoint start_;
    std::unique_ptr<FlowSolver<D>> solver_;
    FunctionObjectList functionObjects_;
    EnergyFunctionObject* energy_ = nullptr;  // in functionObjects_: its reference goes into uniform/time
    std::set<std::string> foldersBeforeRun_;  // a failed run leaves these as they were
    double functionObjectSeconds_ = 0, writeSeconds_ = 0;  // the log's phase table
    static double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    TimeStepWatch stepWatch_;

    enum class PurgeOld { yes, no };

    // What the run keeps without computing it: other particle sets and the fluid's extra fields.
    std::string carriedSummary() const
    {
        std::ostringstream os;
        const bool wallModel = solver_->settings().schemes.walls.model == WallCondition::Model::fixedParticles;
        for (const auto& set : start_.carriedSets)
            os << "Particle set " << set.name() << " (" << set.size() << " particles): "
               << (wallModel && set.name() == "walls" ? "the fixed wall particles (walls { model fixedParticles; })"
                                                      : "no model acts on it")
               << "; written unchanged\n";
        const std::set<std::string> computed{"positions", "U", "rho", "p", "m", "id"};
        std::string extra;
        for (const auto& [n, f] : start_.fluid.scalarFields()) if (!computed.count(n)) extra += " " + n;
        for (const auto& [n, f] : start_.fluid.vectorFields()) if (!computed.count(n)) extra += " " + n;
        for (const auto& [n, f] : start_.fluid.labelFields()) if (!computed.count(n)) extra += " " + n;
        if (!extra.empty()) os << "Fluid fields carried with their particles, not computed:" << extra << "\n";
        return os.str();
    }

    TimeStepControls timeStepControls() const
    {
        return sph::timeStepControls(control_);
    }

    EnergyState energyState() const
    {
#ifdef SLOSHSPH_HAVE_MPI
        if (par_) return par_->energies(*solver_);
#endif
        const auto e = solver_->energies();
        return EnergyState{e.EK, e.EP, e.EC};
    }

    void createFunctionObjects()
    {
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
        {
            // Rank 0 holds the function objects and writes their files, from the gathered flow.
            if (par_->comm().master())
                functionObjects_ = FunctionObjectList(control_.functions,
                                                      FunctionObjectContext{caseDir_, start_.name, control_.writeOptions.precision});
            energy_ = functionObjects_.find<EnergyFunctionObject>();
            int flags[3] = {!functionObjects_.objects().empty(), energy_ != nullptr, functionObjects_.needsWallForces()};
            par_->comm().broadcast(flags, sizeof flags);
            hasFunctionObjects_ = flags[0];
            hasEnergy_ = flags[1];
            reference_ = start_.hasEnergyReference ? start_.E0 : energyState();
            if (energy_) energy_->setReference(reference_);
            solver_->setRecordWallForces(flags[2]);
            for (const auto& fo : functionObjects_.objects())
                std::cout << "Function object " << fo->name() << " (" << fo->type() << "): " << fo->summary() << "\n";
            return;
        }
#endif
        functionObjects_ = FunctionObjectList(control_.functions,
                                              FunctionObjectContext{caseDir_, start_.name, control_.writeOptions.precision});
        energy_ = functionObjects_.find<EnergyFunctionObject>();
        if (energy_) energy_->setReference(start_.hasEnergyReference ? start_.E0 : energyState());
        hasFunctionObjects_ = !functionObjects_.objects().empty();
        solver_->setRecordWallForces(functionObjects_.needsWallForces());
        for (const auto& fo : functionObjects_.objects())
            std::cout << "Function object " << fo->name() << " (" << fo->type() << "): " << fo->summary() << "\n";
    }

    // The last rows, at the end time, with the powers (and wall forces) of one more evaluation.
    void executeFunctionObjectsAtEnd(double t, long index, bool timeFolderWritten)
    {
        if (!hasFunctionObjects_ || index == start_.index) return;
        typename FlowSolver<D>::Derivative k;
        typename FlowSolver<D>::StageInfo info;
#ifdef SLOSHSPH_HAVE_MPI
        if (par_) par_->halo().refreshHalo(solver_->state());  // the step left the halo's own update
#endif
        solver_->evaluate(solver_->state(), t, k, info);
        executeFunctionObjects(t, index, true, timeFolderWritten);
        functionObjects_.flush();
    }

    // The function objects' rows at t: from the solver, or (parallel) from the flow gathered on rank 0.
    void executeFunctionObjects(double t, long index, bool atEnd, bool timeFolderWritten)
    {
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
        {
            if (!hasFunctionObjects_) return;
            const GatheredFlowView view = par_->gather(*solver_, t, index);
            if (par_->comm().master()) functionObjects_.execute(view, atEnd, timeFolderWritten);
            return;
        }
#endif
        const SolverFlowView<D> view(*solver_, t, index);
        functionObjects_.execute(view, atEnd, timeFolderWritten);
    }

    typename FlowSolver<D>::Diagnostics diagnostics() const
    {
#ifdef SLOSHSPH_HAVE_MPI
        if (par_) return par_->diagnostics(*solver_);
#endif
        return solver_->diagnostics();
    }

    // A parallel run's fluid has the fields the solver computes only: a carried field would have to
    // migrate with its particles.
    void checkParallelStart() const
    {
        const std::set<std::string> computed{"positions", "U", "rho", "p", "m", "id"};
        std::vector<std::string> extra;
        for (const auto& [n, f] : start_.fluid.scalarFields()) if (!computed.count(n)) extra.push_back(n);
        for (const auto& [n, f] : start_.fluid.vectorFields()) if (!computed.count(n)) extra.push_back(n);
        for (const auto& [n, f] : start_.fluid.labelFields()) if (!computed.count(n)) extra.push_back(n);
        if (!extra.empty())
            throw IOError((writeDir_ / start_.name / "fluid" / extra[0]).string(), 0, extra[0],
                          "sphFlow -parallel carries no fluid field that the solver does not compute: expected only "
                          "U, rho, p, m and id (run it serially, or remove the field)");
        if (!start_.fluid.hasLabel("id"))
            throw IOError((writeDir_ / start_.name / "fluid").string(), 0, "id", "sphFlow -parallel needs the particles' id");
    }

    // A failure on one process stops every process (the others would wait for it at the next exchange),
    // naming the process; the last complete time is in every processor folder for a restart.
    void failOrAbort(double t, long index, double dt, const std::string& why)
    {
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
        {
            std::ostringstream os;
            os << "\n--> sloshSPH FATAL ERROR on process " << par_->comm().rank() << " of " << par_->comm().size()
               << ": the run cannot go on at time " << std::setprecision(10) << t << " (step " << index << "):\n    " << why
               << "\n    the job stops; restart from the latest time in every processor folder";
            if (par_->comm().master()) functionObjects_.flush();
            par_->comm().abort(os.str());
        }
#endif
        fail(t, index, dt, why);
    }

    void writeTime(double t, const std::string& name, long index, double dt, PurgeOld purge)
    {
        const auto start = std::chrono::steady_clock::now();
        struct BookWrite  // on every way out
        {
            double& seconds;
            std::chrono::steady_clock::time_point start;
            ~BookWrite() { seconds += secondsSince(start); }
        } bookWrite{writeSeconds_, start};
#ifdef SLOSHSPH_HAVE_MPI
        ParticleSet fluid = par_ ? par_->ownedSet(*solver_) : solver_->toParticleSet("fluid");
#else
        ParticleSet fluid = solver_->toParticleSet("fluid");
#endif
        // The fluid's own fields that no model computes move with their particles: the solver keeps the
        // particles' order.
        carryStartFields(fluid, start_.fluid);
        std::vector<const ParticleSet*> sets{&fluid};
        for (const auto& set : start_.carriedSets) sets.push_back(&set);
        // The rows up to this time on the disk before the folder is: a machine crash leaves no folder
        // without its rows.
        functionObjects_.flush();
        Dictionary u;
        u.set("value", t);
        u.set("name", "\"" + name + "\"");
        u.set("index", index);
        u.set("deltaT", std::max(dt, 0.0));
        u.set("deltaT0", std::max(dt, 0.0));
#ifdef SLOSHSPH_HAVE_MPI
        if (par_)
        {
            const ChannelArray works = par_->works(*solver_);  // every processor's file: the whole run's
            if (hasEnergy_) writeSavedEnergy(u.setDict("energy"), works, reference_);
        }
        else
#endif
        if (energy_) writeSavedEnergy(u.setDict("energy"), solver_->works(), energy_->reference());
        writeTimeFolder(writeDir_, name, sets, u, control_.writeOptions);
        if (purge == PurgeOld::yes) purgeTimeFolders(writeDir_, control_.purgeWrite);
        const auto d = diagnostics();
        std::cout << "Writing time " << name << ": p in [" << d.pMin << ", " << d.pMax << "], |U|max " << d.UMax;
        if (d.freeSurfaceCount >= 0) std::cout << ", free-surface particles " << d.freeSurfaceCount;
        if (d.wallReflections > 0) std::cout << ", wall reflections so far " << d.wallReflections;
        std::ostringstream paired;
        paired << std::setprecision(3) << 100 * d.pairedShare;
        std::cout << ", paired particles " << paired.str() << " %" << std::endl;
        const std::string cavitation = FlowSolver<D>::cavitationWarning(d);
        if (!cavitation.empty()) std::cerr << "--> sloshSPH Warning: time " << name << ": " << cavitation << std::endl;
    }

    // Where the deltaLES density diffusion's limit comes from: the particle of the largest nu^delta, its
    // free-surface class, lambda (the renormalisation matrix's smallest eigenvalue; below 0.2 the plain
    // gradient is used) and its distance to the nearest tank side, in h. The step collapse of issue 9
    // is read off these lines (doc/validation.md).
    void logDiffusivityHotSpot(double t) const
    {
        const auto& nuD = solver_->densityDiffusivity();
        if (nuD.empty()) return;
        const std::size_t i = std::max_element(nuD.begin(), nuD.end()) - nuD.begin();
        const auto x = solver_->sourcePositions()[i];  // where the evaluation that computed nu^delta saw it
        const Tank& tank = solver_->settings().tank;
        double wall = std::numeric_limits<double>::infinity();
        if (tank.shape.type != TankShape::Type::box)
        {
            // The shape's wall, in the tank's frame (the last evaluation was the step's last stage, at t).
            const typename FlowSolver<D>::Vec local = x - solver_->wallOffset(t);
            wall = -tankWallDistance(tank, vector(local[0], local[1], D == 3 ? local[D - 1] : 0.0));
        }
        else
            for (int a = 0; a < D; ++a) wall = std::min({wall, x[a] - tank.min[a], tank.max[a] - x[a]});
        const auto& flags = solver_->surfaceFlags();
        const char* where = flags.empty() ? "no detection"
                            : flags[i] == SurfaceFlag::surface ? "free surface"
                            : flags[i] == SurfaceFlag::band    ? "surface band"
                                                               : "interior";
        std::cout << "    largest nu^delta " << std::setprecision(4) << nuD[i] << " m^2/s: particle " << i << " at ("
                  << x.transpose() << "), " << where << ", lambda " << solver_->lambda()[i] << ", "
                  << wall / solver_->settings().schemes.h << " h from a wall" << std::endl;
    }

    // The last good state is written as a time folder before the run stops, unless that would change
    // a folder that existed before the run (the start folder, when no step was completed) or purge one.
    void fail(double t, long index, double dt, const std::string& why)
    {
        std::cerr << "\n--> sloshSPH FATAL ERROR: the run cannot go on at time " << std::setprecision(10) << t
                  << " (step " << index << "):\n    " << why << "\n";
        try
        {
            TimeFormat tf = control_.timeFormat;
            tf.precision = std::max(tf.precision, 10);
            const std::string name = timeName(t, tf);
            if (index == start_.index)
                std::cerr << "    no step was completed: the last good state is the start folder " << start_.name
                          << ", left as it was\n";
            else if (foldersBeforeRun_.count(name) != 0)
                std::cerr << "    the last good state is not written: time folder " << name
                          << " existed before this run and is left as it was\n";
            else
            {
                writeTime(t, name, index, dt, PurgeOld::no);
                std::cerr << "    the last good state is in time folder " << name << "\n";
            }
        }
        catch (const std::exception& e)
        {
            std::cerr << "    and the last good state could not be written: " << e.what() << "\n";
        }
        if (index != start_.index) functionObjects_.flush();
    }
};

} // namespace

// The streams get their own buffers back before the null one goes (static destruction flushes them).
struct RestoreStreams
{
    std::streambuf* out = std::cout.rdbuf();
    std::streambuf* err = std::cerr.rdbuf();
    ~RestoreStreams()
    {
        std::cout.rdbuf(out);
        std::cerr.rdbuf(err);
    }
};

// Discards what it is given: the standard streams of a parallel run's processes other than rank 0.
struct NullBuffer : std::streambuf
{
    int overflow(int c) override { return c; }
};

int main(int argc, char** argv)
{
    bool parallel = false;
    for (int i = 1; i < argc; ++i) parallel = parallel || std::string(argv[i]) == "-parallel" || std::string(argv[i]) == "--parallel";
#ifdef SLOSHSPH_HAVE_MPI
    // MPI before anything reads the arguments; only rank 0 logs.
    std::unique_ptr<Communicator> comm;
    NullBuffer null;
    RestoreStreams restore;
    if (parallel)
    {
        comm = std::make_unique<Communicator>(argc, argv);
        if (!comm->master())
        {
            std::cout.rdbuf(&null);
            std::cerr.rdbuf(&null);
        }
    }
#endif
    return runMain([&] {
        Application app("sphFlow", "Weakly-compressible SPH solver for violent sloshing (standard SPH to delta-LES-SPH ALE).");
        app.options().add_options()
            ("dry-run", "read and check the case, print the particles, spacing, start time-step limits and memory; "
                        "write nothing and take no step")
            ("parallel", "run under mpirun, one process per subdomain of system/decomposeParDict: each reads and "
                         "writes its processor<N>/ (sphDecompose, sphReconstruct; doc/parallel.md)");
        if (!app.parse(argc, argv)) return 0;
        const Tank tank = readTank(app.casePath());
        const bool dryRun = app.has("dry-run");
        int status = 0;
        auto go = [&](auto&& run) {
            if (!dryRun) return run.run();
            std::cout << run.dryRunSummary() << "Dry run: the case was read and checked; nothing was written\n";
            return 0;
        };
        if (parallel)
        {
#ifdef SLOSHSPH_HAVE_MPI
            if (dryRun) throw std::invalid_argument("-dry-run and -parallel: check the case with a serial sphFlow -dry-run");
            // A process that fails stops the job (the others would wait for it), naming itself.
            try
            {
                if (tank.dimension == 2)
                {
                    ParallelRun<2> par(*comm, app.casePath(), tank);
                    status = Run<2>(app.casePath(), tank, false, &par).run();
                }
                else
                {
                    ParallelRun<3> par(*comm, app.casePath(), tank);
                    status = Run<3>(app.casePath(), tank, false, &par).run();
                }
            }
            catch (const std::exception& e)
            {
                comm->abort("\n--> sloshSPH FATAL ERROR on process " + std::to_string(comm->rank()) + " of " +
                            std::to_string(comm->size()) + ":\n" + e.what() + "\n");
            }
#else
            throw std::invalid_argument("-parallel: this sphFlow was built without MPI (configure with -DSLOSHSPH_MPI=ON "
                                        "where Open MPI's libopenmpi-dev is installed; doc/parallel.md)");
#endif
        }
        else if (tank.dimension == 2) status = go(Run<2>(app.casePath(), tank, dryRun));
        else status = go(Run<3>(app.casePath(), tank, dryRun));
        if (status != 0) return status;
        return app.end();
    });
}
