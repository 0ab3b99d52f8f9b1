#include "parallelRun.H"

#include "dictionary.H"
#include "timeFolders.H"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <set>
#include <sstream>

namespace sph
{

namespace fs = std::filesystem;

namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

template<int D>
ParallelRun<D>::ParallelRun(const Communicator& comm, const fs::path& caseDir, const Tank& tank)
    : comm_(comm), caseDir_(caseDir), tank_(tank)
{
    const fs::path file = caseDir / "system" / "decomposeParDict";
    dict_ = readDecomposeParDict(file, tank.dimension);
    maxImbalance_ = dict_.maxImbalance;
    if (dict_.numberOfSubdomains != comm.size())
    {
        throw IOError(file.string(), Dictionary::read(file).entry("numberOfSubdomains").line, "numberOfSubdomains",
                      "numberOfSubdomains " + std::to_string(dict_.numberOfSubdomains) + " for a run on " +
                          std::to_string(comm.size()) + " processes: expected the number of processes (mpirun -np " +
                          std::to_string(dict_.numberOfSubdomains) + "), or sphDecompose again");
    }
    const std::vector<fs::path> dirs = processorDirs(caseDir);
    if (static_cast<int>(dirs.size()) != comm.size())
        throw IOError(caseDir.string(), 0, "processor" + std::to_string(dirs.size()),
                      std::to_string(dirs.size()) + " processor folders for a run on " + std::to_string(comm.size()) +
                          " processes: expected processor0 to processor" + std::to_string(comm.size() - 1) +
                          " (sphDecompose writes them)");
}

template<int D>
ControlDict ParallelRun<D>::commonStart(const ControlDict& control) const
{
    recoverInterruptedWrites(processorDir());
    std::vector<char> mine;
    for (const TimeDir& t : listTimes(processorDir()))
    {
        mine.insert(mine.end(), t.name.begin(), t.name.end());
        mine.push_back('\0');
    }
    std::set<std::string> common;
    bool first = true;
    for (const auto& part : comm_.allGather(mine))
    {
        std::set<std::string> names;
        for (std::size_t at = 0; at < part.size();)
        {
            const std::string name(part.data() + at);
            names.insert(name);
            at += name.size() + 1;
        }
        if (first) common = names;
        else
        {
            std::set<std::string> both;
            std::set_intersection(common.begin(), common.end(), names.begin(), names.end(), std::inserter(both, both.end()));
            common.swap(both);
        }
        first = false;
    }
    std::vector<TimeDir> times;
    for (const TimeDir& t : listTimes(processorDir()))
        if (common.count(t.name)) times.push_back(t);
    if (times.empty())
        throw IOError(caseDir_.string(), 0, "", "no time folder is in every processor folder (run sphDecompose)");
    const TimeDir chosen = startTimeFolder(times, control, caseDir_);
    ControlDict c = control;
    c.startFrom = ControlDict::StartFrom::startTime;
    c.startTime = chosen.value;
    return c;
}

template<int D>
std::unique_ptr<FlowSolver<D>> ParallelRun<D>::makeSolver(const FlowSettings& settings, const ParticleSet& fluid,
                                                         const std::vector<ParticleSet>& carriedSets)
{
    // The halo: three supports (see haloExchange.H) and the skin of the neighbour lists.
    const Kernel kernel(settings.schemes.kernel, D, settings.schemes.h);
    const double skin = parallelSkinByH * settings.schemes.h;
    halo_ = std::make_unique<HaloExchange<D>>(comm_, tank_, 3 * kernel.supportRadius() + skin, skin);
    // Every process's wall particles, in id order (the serial run's order of the set).
    for (const ParticleSet& set : carriedSets)
    {
        if (set.name() != "walls") continue;
        std::vector<char> mine;
        const auto& id = set.hasLabel("id") ? set.labelField("id") : std::vector<label>{};
        for (std::size_t i = 0; i < set.size(); ++i)
        {
            appendBytes(mine, id.empty() ? label(i) : id[i]);
            appendBytes(mine, set.positions()[i]);
        }
        struct Wall
        {
            label id;
            vector x;
        };
        std::vector<Wall> all;
        for (const auto& part : comm_.allGather(mine))
        {
            for (std::size_t at = 0; at + sizeof(label) + sizeof(vector) <= part.size(); at += sizeof(label) + sizeof(vector))
            {
                Wall w;
                std::memcpy(&w.id, part.data() + at, sizeof(label));
                std::memcpy(static_cast<void*>(&w.x), part.data() + at + sizeof(label), sizeof(vector));
                all.push_back(w);
            }
        }
        std::stable_sort(all.begin(), all.end(), [](const Wall& a, const Wall& b) { return a.id < b.id; });
        walls_ = ParticleSet("walls");
        for (const Wall& w : all)
        {
            walls_.positions().push_back(w.x);
            wallPoints_.push_back(w.x);
        }
    }
    std::vector<typename HaloExchange<D>::Particle> owned;
    const auto& x = fluid.positions();
    const auto& U = fluid.vectorField("U");
    const auto& rho = fluid.scalarField("rho");
    const auto& m = fluid.scalarField("m");
    const auto& id = fluid.labelField("id");
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        typename HaloExchange<D>::Particle p;
        for (int a = 0; a < D; ++a)
        {
            p.x[a] = x[i][a];
            p.u[a] = U[i][a];
        }
        p.rho = rho[i];
        p.m = m[i];
        p.id = id[i];
        owned.push_back(p);
    }
    halo_->placeBoxes(dict_, owned, wallPoints_);
    return build(settings, std::move(owned));
}

template<int D>
std::unique_ptr<FlowSolver<D>> ParallelRun<D>::build(const FlowSettings& settings,
                                                    std::vector<typename HaloExchange<D>::Particle> owned)
{
    halo_->distribute(std::move(owned));
    auto solver = std::make_unique<Solver>(settings, halo_->localSet());
    if (settings.schemes.walls.model == WallCondition::Model::fixedParticles) solver->setWallParticles(walls_);
    solver->setHalo(halo_->halo());
    solver->setStageExchange([this](typename Solver::State& s) {
        const auto start = std::chrono::steady_clock::now();
        halo_->refreshHalo(s);
        exchangeSeconds_ += secondsSince(start);
        ++exchanges_;
        bytesSent_ += static_cast<double>(halo_->sentPerRefresh()) * (2 * D + 1) * sizeof(double);
    });
    const Communicator* comm = &comm_;
    solver->setStageInfoReduction([comm](typename Solver::StageInfo& info) {
        double v[5] = {info.maxAcceleration, info.maxNuT, info.maxNuDelta, info.maxWallApproach, info.maxPairApproach};
        comm->maxAll(v, 5);  // maxima: exact in any order, so the time step is the serial run's
        info.maxAcceleration = v[0];
        info.maxNuT = v[1];
        info.maxNuDelta = v[2];
        info.maxWallApproach = v[3];
        info.maxPairApproach = v[4];
    });
    return solver;
}

template<int D>
void ParallelRun<D>::beforeStep(std::unique_ptr<Solver>& solver, double t)
{
    const auto [moved, stepMotion] = halo_->maxDisplacement(solver->state());
    const double skin = halo_->skin();
    if (moved > skin / 2)
    {
        std::ostringstream os;
        os << "at time " << t << " a particle has moved " << moved << " m since the particles were distributed, more "
           << "than the half skin (" << skin / 2 << " m) that the halo allows (the last step moved one " << stepMotion << " m)";
        throw FlowFailure(os.str());
    }
    // The next step may move a particle twice as far as the last did.
    if (moved + 2 * stepMotion <= skin / 2) return;
    const auto start = std::chrono::steady_clock::now();
    auto owned = halo_->owned(solver->state(), solver->mass(), solver->ids());
    ++redistributions_;
    if (halo_->imbalance() > maxImbalance_)
    {
        halo_->placeBoxes(dict_, owned, wallPoints_);
        ++redecompositions_;
    }
    const ChannelArray works = solver->works();
    const TimeStepControls controls = solver->settings().timeStep;
    const bool record = solver->recordsWallForces();
    FlowSettings settings = solver->settings();
    solver = build(settings, std::move(owned));
    solver->works() = works;
    solver->setTimeStepControls(controls);
    solver->setRecordWallForces(record);
    redistributeSeconds_ += secondsSince(start);
}

template<int D>
std::string ParallelRun<D>::summary() const
{
    const long owned = static_cast<long>(halo_->ownedCount()), halo = static_cast<long>(halo_->haloCount());
    const long ownedSum = comm_.sumAll(owned), haloSum = comm_.sumAll(halo);
    double largest[2] = {static_cast<double>(owned), static_cast<double>(halo)};
    comm_.maxAll(largest, 2);
    std::ostringstream os;
    os.precision(4);
    const double mean = static_cast<double>(ownedSum) / comm_.size();
    os << "particles per process: owned " << mean << " on average, " << largest[0] << " at most (imbalance "
       << largest[0] / mean << "); halo " << static_cast<double>(haloSum) / comm_.size() << " on average, " << largest[1]
       << " at most (halo fraction " << static_cast<double>(haloSum) / std::max(ownedSum, 1L) << ")\n"
       << "rank 0: " << exchanges_ << " halo refreshes in " << exchangeSeconds_ << " s (" << bytesSent_ / 1e6
       << " MB sent), " << redistributions_ << " redistributions in " << redistributeSeconds_ << " s, gathers for the "
       << "function objects " << gatherSeconds_ << " s";
    return os.str();
}

template<int D>
ParticleSet ParallelRun<D>::ownedSet(const Solver& solver) const
{
    const ParticleSet all = solver.toParticleSet("fluid");
    std::vector<int> owner(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) owner[i] = solver.isHalo(i) ? 1 : 0;
    return splitParticleSet(all, owner, 2)[0];
}

template<int D>
ChannelArray ParallelRun<D>::works(const Solver& solver) const
{
    ChannelArray w = solver.works();
    comm_.sumInRankOrder(&w[0], channelCount());
    return w;
}

template<int D>
typename FlowSolver<D>::Diagnostics ParallelRun<D>::diagnostics(const Solver& solver) const
{
    auto d = solver.diagnostics();
    double mx[3] = {-d.pMin, d.pMax, d.UMax};
    comm_.maxAll(mx, 3);
    d.pMin = -mx[0];
    d.pMax = mx[1];
    d.UMax = mx[2];
    d.particles = comm_.sumAll(d.particles);
    d.paired = comm_.sumAll(d.paired);
    d.pairedShare = static_cast<double>(d.paired) / static_cast<double>(std::max(d.particles, 1L));
    d.wallReflections = comm_.sumAll(d.wallReflections);
    if (d.freeSurfaceCount >= 0) d.freeSurfaceCount = comm_.sumAll(d.freeSurfaceCount);
    return d;
}

template<int D>
GatheredFlowView ParallelRun<D>::gather(const Solver& solver, double t, long index) const
{
    const auto start = std::chrono::steady_clock::now();
    struct Book
    {
        double& seconds;
        std::chrono::steady_clock::time_point start;
        ~Book() { seconds += secondsSince(start); }
    } book{gatherSeconds_, start};
    GatheredFlowView v;
    const auto& s = solver.settings();
    v.t_ = t;
    v.index_ = index;
    v.dimension_ = D;
    v.sides_ = 2 * D + 1;  // the box's sides, then the whole wall (wholeWallSide)
    v.kernel_ = std::make_shared<Kernel>(s.schemes.kernel, D, s.schemes.h);
    v.tank_ = &s.tank;
    for (int a = 0; a < D; ++a) v.offset_[a] = solver.wallOffset(t)[a];
    v.rho0_ = s.transport.rho0;
    v.c02_ = s.transport.c0 * s.transport.c0;
    v.works_ = works(solver);
    v.powers_ = solver.lastPowers();
    v.hasTimeStep_ = !std::isnan(solver.lastStepStartTime());
    if (v.hasTimeStep_) v.timeStep_ = lastTimeStep(solver);
    comm_.sumInRankOrder(&v.powers_[0], channelCount());
    const bool forces = solver.recordsWallForces();
    struct Row
    {
        label id;
        double x[D], u[D], rho, m;
    };
    std::vector<char> rows, wallRows;
    const auto& st = solver.state();
    const auto& ids = solver.ids();
    for (std::size_t i = 0; i < solver.size(); ++i)
    {
        if (solver.isHalo(i)) continue;
        Row r;
        r.id = ids[i];
        for (int a = 0; a < D; ++a)
        {
            r.x[a] = st.x[i][a];
            r.u[a] = st.u[i][a];
        }
        r.rho = st.rho[i];
        r.m = solver.mass()[i];
        appendBytes(rows, r);
        if (forces)
            for (int k = 0; k <= 2 * D; ++k)
            {
                const int side = k == 2 * D ? wholeWallSide : k;
                appendBytes(wallRows, solver.wallPressureForce(i, side));
                appendBytes(wallRows, solver.wallViscousForce(i, side));
            }
    }
    const auto parts = comm_.gather(rows);
    const auto wallParts = forces ? comm_.gather(wallRows) : std::vector<std::vector<char>>{};
    if (!comm_.master()) return v;
    using Vec = typename Solver::Vec;
    struct Gathered
    {
        Row row;
        std::vector<Vec> wall;
    };
    std::vector<Gathered> all;
    for (std::size_t r = 0; r < parts.size(); ++r)
    {
        const auto part = fromBytes<Row>(parts[r]);
        const auto wall = forces ? fromBytes<Vec>(wallParts[r]) : std::vector<Vec>{};
        for (std::size_t k = 0; k < part.size(); ++k)
        {
            Gathered g{part[k], {}};
            if (forces) g.wall.assign(wall.begin() + static_cast<long>(k * (4 * D + 2)), wall.begin() + static_cast<long>((k + 1) * (4 * D + 2)));
            all.push_back(std::move(g));
        }
    }
    std::sort(all.begin(), all.end(), [](const Gathered& a, const Gathered& b) { return a.row.id < b.row.id; });
    typename Solver::State state;
    for (const Gathered& g : all)
    {
        vector x = vector::Zero(), u = vector::Zero();
        Vec xd, ud;
        for (int a = 0; a < D; ++a)
        {
            x[a] = xd[a] = g.row.x[a];
            u[a] = ud[a] = g.row.u[a];
        }
        v.x_.push_back(x);
        v.u_.push_back(u);
        v.rho_.push_back(g.row.rho);
        v.m_.push_back(g.row.m);
        state.x.push_back(xd);
        state.u.push_back(ud);
        state.rho.push_back(g.row.rho);
        for (int side = 0; side <= 2 * D && forces; ++side)
        {
            WallForce f;
            for (int a = 0; a < D; ++a)
            {
                f.pressure[a] = g.wall[2 * side][a];
                f.viscous[a] = g.wall[2 * side + 1][a];
            }
            v.wallForces_.push_back(f);
        }
    }
    Vec g;
    for (int a = 0; a < D; ++a) g[a] = s.gravity[a];
    const auto e = fluidEnergies<D>(state, v.m_, g, s.transport);
    v.energies_ = EnergyState{e.EK, e.EP, e.EC};
    return v;
}

template<int D>
EnergyState ParallelRun<D>::energies(const Solver& solver) const
{
    const GatheredFlowView v = gather(solver, 0, 0);
    EnergyState e = v.energies();
    double b[3] = {e.EK, e.EP, e.EC};
    comm_.broadcast(b, sizeof b);
    return EnergyState{b[0], b[1], b[2]};
}

template class ParallelRun<2>;
template class ParallelRun<3>;

} // namespace sph
