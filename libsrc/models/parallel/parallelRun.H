// sloshSPH: what sphFlow -parallel adds to a run (doc/parallel.md): the start from processor<N>/, the
// particles' distribution (haloExchange.H) and its renewal before a step when they have moved (with a
// new decomposition when the load is out of balance: decomposeParDict's maxImbalance), the reductions
// of the time step, works, energies and diagnostics, and the gathered view that the function objects
// on rank 0 sample.
#pragma once

#include "controlDict.H"
#include "communicator.H"
#include "decomposition.H"
#include "flowSolver.H"
#include "flowView.H"
#include "haloExchange.H"
#include "solverFlowView.H"

#include <filesystem>
#include <memory>
#include <string>

namespace sph
{

// Every process's owned particles, gathered on rank 0 in id order (the serial run's order): the
// energies are then summed as the serial run sums them; works and powers are the processes' sums
// added in rank order. On other ranks: empty (size 0), for the collective call only.
class GatheredFlowView : public FlowView
{
public:
    double time() const override { return t_; }
    long timeIndex() const override { return index_; }
    int dimension() const override { return dimension_; }
    const Kernel& kernel() const override { return *kernel_; }
    const Tank& tank() const override { return *tank_; }
    vector wallOffset() const override { return offset_; }
    std::size_t size() const override { return x_.size(); }
    vector position(std::size_t i) const override { return x_[i]; }
    vector velocity(std::size_t i) const override { return u_[i]; }
    double pressure(std::size_t i) const override { return c02_ * (rho_[i] - rho0_); }
    double density(std::size_t i) const override { return rho_[i]; }
    double mass(std::size_t i) const override { return m_[i]; }
    bool hasEnergies() const override { return true; }
    EnergyState energies() const override { return energies_; }
    const ChannelArray& works() const override { return works_; }
    const ChannelArray& powers() const override { return powers_; }
    bool hasWallForces() const override { return !wallForces_.empty(); }
    bool hasTimeStep() const override { return hasTimeStep_; }
    TimeStepRecord timeStep() const override { return timeStep_; }
    WallForce wallForce(std::size_t i, int side) const override
    {
        return wallForces_[i * sides_ + (side == wholeWallSide ? sides_ - 1 : side)];
    }

    template<int D>
    friend class ParallelRun;

private:
    double t_ = 0, c02_ = 0, rho0_ = 0;
    long index_ = 0;
    int dimension_ = 0, sides_ = 0;
    bool hasTimeStep_ = false;  // rank 0's step: its limits are the global ones (the stage info is reduced)
    TimeStepRecord timeStep_;
    std::shared_ptr<Kernel> kernel_;
    const Tank* tank_ = nullptr;
    vector offset_ = vector::Zero();
    std::vector<vector> x_, u_;
    std::vector<double> rho_, m_;
    EnergyState energies_;
    ChannelArray works_{}, powers_{};
    std::vector<WallForce> wallForces_;
};

template<int D>
class ParallelRun
{
public:
    using Solver = FlowSolver<D>;

    // Reads system/decomposeParDict (numberOfSubdomains must be the number of processes) and checks the
    // processor folders. IOError naming the file, line and keyword.
    ParallelRun(const Communicator& comm, const std::filesystem::path& caseDir, const Tank& tank);

    const Communicator& comm() const { return comm_; }
    std::filesystem::path processorDir() const { return caseDir_ / ("processor" + std::to_string(comm_.rank())); }
    // controlDict with its start as a time every processor folder has (latestTime: the latest complete
    // in every one: a run stopped while writing leaves one processor a time ahead). Collective.
    ControlDict commonStart(const ControlDict& control) const;

    // The solver of this process's particles from its start folder (and every process's wall
    // particles), with the halo. Collective.
    std::unique_ptr<Solver> makeSolver(const FlowSettings& settings, const ParticleSet& fluid,
                                       const std::vector<ParticleSet>& carriedSets);
    // Before a step: the particles redistributed when they have moved more than skin/4 since the last
    // distribution (re-decomposed first when the imbalance exceeds maxImbalance), the solver rebuilt
    // from them (the works, controls and wall-force recording kept). Collective. FlowFailure when a
    // particle moved more than skin/2 (a step moved it further than the halo allows).
    void beforeStep(std::unique_ptr<Solver>& solver, double t);
    // The halo's skin, in h: the motion between two distributions is up to half of it. The dam break of
    // tutorials/damBreak -test (2.2 m/s, 4.4 mm a step, h = 35 mm) redistributes 180 times in 263 steps
    // with 1 h; with 0.5 h a step moved a particle past a quarter of it (doc/parallel.md).
    static constexpr double parallelSkinByH = 1.0;
    long redistributions() const { return redistributions_; }
    long redecompositions() const { return redecompositions_; }
    double imbalance() const { return halo_->imbalance(); }
    const HaloExchange<D>& halo() const { return *halo_; }
    // The particles per process (owned: the largest over the mean; halo: the sum over the owned sum)
    // and where the parallel run's own time went on this process. Collective.
    std::string summary() const;

    // The owned particles as a set (to write processor<N>/<time>/fluid).
    ParticleSet ownedSet(const Solver& solver) const;
    // Collective reductions: the works (rank order), the diagnostics.
    ChannelArray works(const Solver& solver) const;
    typename Solver::Diagnostics diagnostics(const Solver& solver) const;
    // The flow gathered on rank 0 for the function objects. Collective.
    GatheredFlowView gather(const Solver& solver, double t, long index) const;
    // The energies of the gathered state, on every process. Collective.
    EnergyState energies(const Solver& solver) const;

private:
    const Communicator& comm_;
    std::filesystem::path caseDir_;
    const Tank& tank_;
    DecomposeParDict dict_;
    double maxImbalance_ = 1.2;
    std::unique_ptr<HaloExchange<D>> halo_;
    ParticleSet walls_;                // every process's wall particles, by id (fixedParticles)
    std::vector<vector> wallPoints_;   // their positions, for the decomposition
    long redistributions_ = 0, redecompositions_ = 0;
    // Seconds (steady clock) in the halo refreshes, the redistributions and the gathers; bytes sent.
    mutable double exchangeSeconds_ = 0, redistributeSeconds_ = 0, gatherSeconds_ = 0, bytesSent_ = 0;
    long exchanges_ = 0;

    std::unique_ptr<Solver> build(const FlowSettings& settings, std::vector<typename HaloExchange<D>::Particle> owned);
};

extern template class ParallelRun<2>;
extern template class ParallelRun<3>;

} // namespace sph
