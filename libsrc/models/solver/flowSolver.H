// sloshSPH: the weakly-compressible SPH right-hand side and its RK4 integration, in 2D or 3D.
//
// One evaluation of the right-hand side, for the terms the case switched on only:
//   1. state equation p = c0^2 (rho - rho0), volumes V = m/rho;
//   2. source particles: the fluid, its periodic images and the walls' mirror ghosts;
//   3. neighbour lists from a cell-linked list (cells of one support radius);
//   4. [gradient pass] L_i, lambda_i, <grad rho>, <grad u>, nu^T, nu^d, raw shifting sum: the terms'
//      gradient hooks (gradientTerm.H);
//   5. [free surface] Marrone's scan test and the band; the shifting velocity's limiter and projection;
//   6. the force pass: continuity, momentum, transport velocity and every energy channel's power.
// Each target particle gathers from its neighbours in a fixed order, and every reduction runs over
// fixed chunks, so the result does not depend on the thread count.
#pragma once

#include "caseProperties.H"
#include "controlDict.H"
#include "energyChannels.H"
#include "flowView.H"
#include "kernel.H"
#include "particleSet.H"
#include "sourceProvider.H"
#include "sphSchemes.H"
#include "stepSwitches.H"
#include "tankMotion.H"

#include <Eigen/Core>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

struct TimeStepControls
{
    double maxCFL = 1.0;            // dt <= maxCFL h / c0
    double maxViscousNumber = 0.125;  // dt <= maxViscousNumber h^2 / (nu + alpha_ij max)
    double maxDiffusionNumber = 0.125;  // dt <= maxDiffusionNumber h^2 / delta_ij max (deltaLES; physics.md [I])
    double maxForceNumber = 0.25;   // dt <= maxForceNumber sqrt(h / |a|_max)
    // dt <= maxWallApproachNumber r_w / v_n max: a particle that can reach the wall repulsion's range
    // r_w in an acoustic step enters it by at most this share of r_w per step; and while one is in the
    // range, dt <= 1/Omega, Omega^2 its law's stiffness at the particle's depth (boundaries/wallRepulsion.H)
    double maxWallApproachNumber = 0.5;
    // dt <= maxPairApproachNumber R / v_max: the same two rules for the particle repulsion's pairs
    // (terms/particleRepulsion.H): a pair closes into its range R by at most this share of R a step,
    // and while one is in it, dt <= 1/Omega of its relative motion
    double maxPairApproachNumber = 0.5;
    // The right-hand side's switches decided at a step's first RK4 stage and held through its others,
    // so that the budget closes to RK4's error (terms/stepSwitches.H); controlDict `freezeSwitches`
    bool freezeSwitches = true;
};

// controlDict's time-step limits, as the solver takes them.
inline TimeStepControls timeStepControls(const ControlDict& c)
{
    TimeStepControls t{c.maxCFL, c.maxViscousNumber, c.maxDiffusionNumber, c.maxForceNumber};
    t.maxWallApproachNumber = c.maxWallApproachNumber;
    t.maxPairApproachNumber = c.maxPairApproachNumber;
    t.freezeSwitches = c.freezeSwitches;
    return t;
}

struct FlowSettings
{
    SphSchemes schemes;
    TransportProperties transport;
    vector gravity = vector::Zero();
    Tank tank;
    MotionProperties motion;
    TimeStepControls timeStep;
};

// The settings every application that builds a solver reads from a case: constant/transportProperties,
// constant/g, constant/motionProperties and system/sphSchemes, for `tank` (constant/tank). The time-step
// controls stay at their defaults: they come from controlDict, which only the solver's time loop reads.
FlowSettings readFlowSettings(const std::filesystem::path& caseDir, const Tank& tank);

// Why a run had to stop.
struct FlowFailure : public std::runtime_error
{
    using std::runtime_error::runtime_error;
};

// Wall-clock seconds spent in each phase of the solver (steady_clock around each phase; sphFlow prints
// them at the end of its log). Not part of any result.
enum class Phase { state, sources, neighbourBuild, neighbourStage, walls, gradients, freeSurface, force, integration, count };
const char* phaseName(Phase p);
struct PhaseTimes
{
    std::array<double, static_cast<std::size_t>(Phase::count)> seconds{};
    long evaluations = 0;      // right-hand sides
    long neighbourBuilds = 0;  // neighbour-list builds (cells and candidate lists)
    double& operator[](Phase p) { return seconds[static_cast<std::size_t>(p)]; }
    double operator[](Phase p) const { return seconds[static_cast<std::size_t>(p)]; }
};
// The table of a run's phases: seconds and share of `wall` for each solver phase, then the `extra`
// phases measured outside the solver (function objects, writing), then what none of them holds.
void writePhaseTable(std::ostream& os, const PhaseTimes& times, const std::vector<std::pair<std::string, double>>& extra,
                     double wall);

template<int D>
class FlowSolver
{
public:
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;

    struct State
    {
        std::vector<Vec> x, u;
        std::vector<double> rho;
    };

    struct Derivative
    {
        std::vector<Vec> dx, du;
        std::vector<double> drho;
    };

    // Stage results beyond the derivative: channel powers and the maxima the time step needs.
    struct StageInfo
    {
        ChannelArray power{};
        double maxAcceleration = 0, maxNuT = 0, maxNuDelta = 0;  // the largest pair coefficients alpha_ij, delta_ij
        // The fastest approach to a wall of a particle within an acoustic step of its repulsion; at
        // least maxWallApproachNumber r_w Omega when one is in the range (the step 1/Omega)
        double maxWallApproach = 0;
        // The same for the particle repulsion's pairs (terms/particleRepulsion.H): the fastest closing
        // speed of a pair within an acoustic step of its range, or maxPairApproachNumber R Omega in it
        double maxPairApproach = 0;
    };

    FlowSolver(const FlowSettings& settings, const ParticleSet& fluid);

    // The fixed wall particles (walls { model fixedParticles; }): positions in the tank's frame, each of
    // volume dx^D (their lattice cell, as the fluid's). Throws std::invalid_argument when the schemes use mirror ghosts.
    void setWallParticles(const ParticleSet& walls);
    std::size_t wallParticleCount() const { return wallX_.size(); }

    const FlowSettings& settings() const { return settings_; }
    void setTimeStepControls(const TimeStepControls& c) { settings_.timeStep = c; }
    std::size_t size() const { return m_.size(); }
    const State& state() const { return state_; }
    State& state() { return state_; }
    const std::vector<double>& mass() const { return m_; }
    const std::vector<label>& ids() const { return id_; }

    // The right-hand side at time t (public for tests).
    void evaluate(const State& s, double t, Derivative& out, StageInfo& info);

    // The time-step limit from a stage's information: the smallest of the acoustic, viscous, density
    // diffusion, body-force and wall-approach limits; `binding`, when given, names the one that holds.
    enum class TimeStepLimit { acoustic, viscous, diffusion, force, wallApproach, particleRepulsion };
    static constexpr int timeStepLimitCount = 6;
    static const char* limitName(TimeStepLimit l);
    double stableDeltaT(const StageInfo& info, TimeStepLimit* binding = nullptr) const;
    // Each limit's value, in TimeStepLimit's order; HUGE_VAL where it does not apply (no viscosity, no
    // density diffusion, no acceleration, no particle near a repulsive wall).
    using TimeStepLimits = std::array<double, timeStepLimitCount>;
    TimeStepLimits timeStepLimits(const StageInfo& info) const;

    // One RK4 step from time t, with dt = min(stable limit, dtMax) (dtMax when the limit exceeds it by
    // less than a millionth); returns the dt taken. Throws
    // FlowFailure (the state left untouched) on NaN/Inf or a particle leaving the domain.
    // `atStepStart`, when given, is called after the first stage's evaluation, while the state, the
    // works and lastPowers() (and the recorded wall forces) all still describe time t: the function
    // objects sample there, so a row at time t is one consistent snapshot, and no extra evaluation.
    double step(double t, double dtMax, const std::function<void()>& atStepStart = {});

    // Energies of the current state: kinetic, potential (gravity), compressible.
    struct Energies
    {
        double EK = 0, EP = 0, EC = 0;
    };
    Energies energies(const State& s) const;
    Energies energies() const { return energies(state_); }

    // Works integrated with the RK4 weights since the start, per channel; settable for restarts.
    ChannelArray& works() { return works_; }
    const ChannelArray& works() const { return works_; }
    // The powers of the last step's first stage (instantaneous, at the step's start time), or of the
    // last evaluate() called from outside step().
    const ChannelArray& lastPowers() const { return lastPowers_; }

    // Per-particle wall forces (for the `forces` function object): when on, the first stage of each
    // step and every outside evaluate() record, for each fluid particle and each side of the tank, the
    // force the fluid exerts on that wall through the particle's ghost pairs (pressure, and laminar plus
    // turbulent or artificial viscous parts). Off by default: it costs memory of 4 D vectors per particle.
    void setRecordWallForces(bool on) { recordWallForces_ = on; }
    bool recordsWallForces() const { return recordWallForces_; }
    // On side s (TankSide order, or wholeWallSide for all of them: a shaped tank's wall) through particle
    // i: pressure, viscous. Zero where nothing was recorded.
    Vec wallPressureForce(std::size_t i, int side) const { return wallForce_[wallSlot(i, side, 0)]; }
    Vec wallViscousForce(std::size_t i, int side) const { return wallForce_[wallSlot(i, side, 1)]; }
    // The stability limit of the last step (before clipping to write or end times).
    double lastStableDeltaT() const { return lastStableDeltaT_; }
    // Which limit set it (the log says so: a step held far below the acoustic one has a reason).
    TimeStepLimit lastBindingLimit() const { return lastBindingLimit_; }
    // The last step's limits, start time and dt taken: set before step()'s atStepStart is called, so a
    // function object sampling at a step's start sees the step it starts (the `timeStep` object).
    const TimeStepLimits& lastTimeStepLimits() const { return lastLimits_; }
    double lastStepStartTime() const { return lastStepStart_; }  // NaN before the first step
    double lastDeltaT() const { return lastDeltaT_; }

    // The case's run-time terms (runtimePairTerm.H), in sphSchemes' order.
    const std::vector<std::shared_ptr<RuntimePairTerm<D>>>& runtimeTerms() const { return runtimeTerms_; }

    // Wall-clock seconds in each phase since construction (not part of any result).
    const PhaseTimes& phaseTimes() const { return phaseTimes_; }

    // Current fields as a particle set: positions, U, rho, p, m, id.
    ParticleSet toParticleSet(const std::string& name = "fluid") const;

    // A parallel run's hooks (libsrc/models/parallel/haloExchange.H); unset in a serial run, which then costs
    // one branch a stage. The halo: particles that another process owns, held here as fluid particles
    // in id order among the owned ones (so every target gathers in the serial run's order), evaluated
    // but left out of every sum and maximum (powers, energies, the time step's maxima, the diagnostics)
    // and of the state checks: their state is the owner's, refreshed before every stage.
    void setHalo(std::vector<std::uint8_t> halo) { halo_ = std::move(halo); }
    bool isHalo(std::size_t i) const { return !halo_.empty() && halo_[i] != 0; }
    // Before each stage's evaluation (the state it evaluates): the halo's state from its owners.
    void setStageExchange(std::function<void(State&)> f) { stageExchange_ = std::move(f); }
    // After the first stage's evaluation: its maxima over every process (the time step is global).
    void setStageInfoReduction(std::function<void(StageInfo&)> f) { stageInfoReduction_ = std::move(f); }

    // Diagnostics of the current state.
    struct Diagnostics
    {
        double pMin = 0, pMax = 0, UMax = 0;
        double pressureScale = 0;    // rho0 c0^2, in the case's own units (the case may be dimensionless)
        double pBackground = 0;      // below it a particle is in tension
        long freeSurfaceCount = -1;  // -1 when detection is off
        long wallReflections = 0;    // particles put back through a wall since the start of the run
        // The share of fluid particles with a fluid neighbour closer than pairedDistance dx: 0 on a
        // lattice; particles pairing and clumping (numerical cavitation) raise it.
        double pairedShare = 0;
        long particles = 0, paired = 0;  // the (owned) particles counted, and those paired
    };
    Diagnostics diagnostics() const;
    // Numerical cavitation, standardSPH's failure under negative pressure (particles pair and clump,
    // no NaN, a silently wrong answer): a warning for the log when over cavitationShare of the particles
    // are paired, empty otherwise. The threshold is measured in doc/robustness.md. It tells pairing
    // under tension (some p below the background pressure) from a squeezed lattice (no particle in
    // tension: a compression, not the tensile instability), and quotes pressures in the case's units
    // and as a share of rho0 c0^2.
    static constexpr double pairedDistance = 0.5, cavitationShare = 0.05;
    static std::string cavitationWarning(const Diagnostics& d);

    // Free-surface flags of the last evaluation (surface, band, interior); empty when detection is off.
    const std::vector<SurfaceFlag>& surfaceFlags() const { return flag_; }
    const std::vector<double>& lambda() const { return lambda_; }
    // nu^delta_i of the deltaLES density diffusion (its pairs' harmonic mean bounds the time step); empty
    // or zero when that term is off.
    const std::vector<double>& densityDiffusivity() const { return nuD_; }
    const std::vector<Vec>& shiftingVelocity() const { return du_; }
    const std::vector<Vec>& densityGradient() const { return gradRho_; }
    // The pairs within the support in the last evaluation (each fluid target with each source).
    std::size_t neighbourPairs() const;
    // The neighbour-list entries held (kept and stage lists, fluid and wall targets), 4 B each: with a
    // skin two lists of the kept size, without one a single list of the build's (stage) pairs.
    std::size_t neighbourListEntries() const;

    // Neighbour lists with a skin (Verlet lists): built over support + skin and kept while no source
    // (fluid, image, ghost, wall particle) and no wall has moved more than skin/2 since the build; the
    // images and ghosts of every particle within the skin of a periodic side or wall are planned then,
    // and switched on and off at each stage by the same rule as without a skin. Each stage filters the
    // lists to the pairs within the support, in source order, so the pairs and the order of every sum
    // do not depend on when the lists were built: the results are the same for any skin (a restart
    // matches the run). 0: built at every evaluation. In metres; the default is sphSchemes'
    // neighbourSkin (in h).
    void setNeighbourSkin(double skin);
    double neighbourSkin() const { return skin_; }
    // Which sources take part in the last evaluation (a planned image or ghost may be switched off).
    const std::vector<std::uint8_t>& sourceActive() const { return active_; }

    // The source particles of the last evaluation: [0, N) the fluid, [N, firstGhost()) periodic
    // images, then the walls' mirror ghosts; parent = the fluid particle each copies.
    const std::vector<Vec>& sourcePositions() const { return xs_; }
    const std::vector<Vec>& sourceVelocities() const { return us_; }        // continuity, pressure
    const std::vector<Vec>& sourceViscousVelocities() const { return uvs_; } // viscous term
    const std::vector<double>& sourcePressures() const { return ps_; }
    const std::vector<int>& sourceParents() const { return parent_; }
    std::size_t firstGhost() const { return nImagesEnd_; }

    // The mirror ghosts' wall repulsion (boundaries/wallRepulsion.H): range in dx, frequency omega in
    // c0/h. Not with fixed wall particles, and off with sphSchemes' walls { repulsion off; }.
    static constexpr double wallRepulsionRange = 0.25, wallRepulsionFrequency = 2;

    // The tank walls' offset and velocity at time t (zero in the tank frame).
    Vec wallOffset(double t) const;
    Vec wallVelocity(double t) const;
    Vec bodyForce(double t) const;  // per unit mass, on the fluid, in the frame of the case
    Vec wallFrameForce(double t) const;  // g - a_T(t): what the fluid at rest against a wall feels

private:
    FlowSettings settings_;
    Kernel kernel_;
    double h_, support_, support2_;
    std::vector<double> m_;
    std::vector<label> id_;
    State state_;
    ChannelArray works_{};
    ChannelArray lastPowers_{};
    double lastStableDeltaT_ = 0;
    TimeStepLimit lastBindingLimit_ = TimeStepLimit::acoustic;
    TimeStepLimits lastLimits_{};
    double lastStepStart_ = std::nan(""), lastDeltaT_ = 0;
    bool recordWallForces_ = false;
    bool insideStep_ = false;  // stages 2 to 4 of a step record no wall forces
    PhaseTimes phaseTimes_;
    // Books the time since the last call (or construction) to phase p.
    struct PhaseClock
    {
        PhaseTimes& times;
        std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
        void book(Phase p)
        {
            const auto now = std::chrono::steady_clock::now();
            times[p] += std::chrono::duration<double>(now - last).count();
            last = now;
        }
    };
    std::vector<std::shared_ptr<RuntimePairTerm<D>>> runtimeTerms_;  // sphSchemes' run-time terms
    std::vector<RuntimePairTerm<D>*> runtimeGradientTerms_;           // those with gradient-pass work
    // [(i * (2D + 1) + side) * 2 + part], part 0 pressure, 1 viscous; side 2D the whole wall
    std::vector<Vec> wallForce_;
    static constexpr int wallSlots = 2 * D + 1;
    static std::size_t wallSlot(std::size_t i, int side, int part)
    {
        return (i * wallSlots + static_cast<std::size_t>(side == wholeWallSide ? 2 * D : side)) * 2 + part;
    }

    // Per-evaluation work arrays, kept between calls to avoid reallocation.
    std::vector<double> p_, V_;
    // Sources: [0, N) the fluid, then periodic images, then ghosts.
    std::vector<Vec> xs_, us_, uvs_, dus_, gradRhos_;
    std::vector<Vec> origin_;            // where each source's mirror chain starts (hydrostatic correction)
    std::vector<std::uint8_t> active_;   // off: a planned image or ghost that the rule leaves out this stage
    // The source providers (boundaries/sourceProvider.H), in source order: periodic images, then the
    // mirror ghosts or the fixed wall particles. Each plans its sources at a neighbour build and fills
    // them at every stage.
    std::vector<std::unique_ptr<SourceProvider<D>>> providers_;
    std::vector<double> rhos_, ps_, Vs_, nuTs_, nuDs_;
    std::vector<int> parent_;
    std::vector<std::uint8_t> reflect_;  // bit a: mirrored across a wall normal to axis a
    std::size_t nImagesEnd_ = 0;         // sources before this index are fluid or images
    std::size_t firstWall_ = 0;          // fixed wall particles from here to the end of the sources
    std::vector<Vec> wallX_;             // their positions in the tank's frame
    double wallVolume_ = 0;
    std::vector<std::size_t> wallNbrStart_;  // CSR: each wall particle's fluid (and image) neighbours
    std::vector<int> wallNbrIndex_;
    // Neighbour lists over the fluid targets: the build's (support + skin) in verletIndex_ from
    // nbrStart_[i] to nbrStart_[i + 1], sorted; the stage's (within the support) in nbrIndex_ from
    // nbrStart_[i] to nbrEnd_[i]. Likewise for the fixed wall particles (wallNbr*).
    double skin_ = 0;
    bool listsBuilt_ = false;
    std::vector<Vec> xsBuild_;  // the sources' positions at the build
    Vec offsetBuild_;           // the walls' offset at the build
    std::vector<std::size_t> nbrStart_, nbrEnd_;
    std::vector<int> verletIndex_, nbrIndex_;
    std::vector<std::size_t> wallNbrEnd_;
    std::vector<int> wallVerletIndex_;
    std::vector<int> cellStart_, cellSources_;
    // The neighbour build's cells per radius (support + skin): 1 scans 3^D cells of the radius for the
    // sphere, 27 r^3 for 4.19 r^3 in 3D; 2, with the rows cut to the sphere, scans about half of that
    // (tests/benchmarks/README.md: the build's instructions).
    static constexpr int buildCellsPerRadius = 2;
    // Renormalisation-pass results.
    std::vector<double> lambda_, nuT_, nuD_;
    std::vector<Vec> gradRho_, normal_, du_;
    std::vector<SurfaceFlag> flag_;
    StepSwitches switches_;  // the right-hand side's switches, held through a step (terms/stepSwitches.H)
    bool backgroundPressureChecked_ = false;
    void refuseBackgroundPressureAtAFreeSurface(const State& s);
    std::vector<std::uint8_t> surfaceOnly_;  // the band pass's read-only copy of the surface flags
    // RK4 scratch.
    State stageState_;
    Derivative k_[4];

    SourceStage<D> sourceStage(const State& s, double t) const;
    SourceArrays<D> sourceArrays();
    void planSources(const State& s, double t);
    void fillSources(const State& s, double t);
    bool movedBeyondSkin(double t) const;
    void buildNeighbourLists(double t);
    void filterNeighbourLists();
    void extrapolateWallParticles(double t);
    template<class F>
    void forEachNeighbour(std::size_t i, F&& f) const;
    void renormalisationPass(const State& s);
    void freeSurfacePass(const State& s);
    void keepShiftingOffContacts(const State& s);
    void updateSourceAuxiliaries(const State& s, double t);
    void forcePass(const State& s, double t, Derivative& out, StageInfo& info);
    bool repulsionActs(const ParticleRepulsionLaw<D>& law, bool nearI, std::size_t pj, bool fsOn) const;
    void repelPair(const ParticleRepulsionLaw<D>& law, const PairTarget<D>& t, const PairGeometry<D>& g, bool shift,
                   bool fsOn, double range2, Vec& acc, double& omega2, double& maxApproach) const;
    void checkState(const State& s, double t) const;
    void wrapPeriodic(State& s) const;
    ChannelArray reflectAtWalls(State& s, double t);
    void recordWallPair(std::size_t i, std::size_t ghost, const Vec& pressureForce, const Vec& viscousForce,
                        const Tank& tank, const Vec& offset);
    long reflections_ = 0;
    std::vector<std::uint8_t> halo_;  // a parallel run's halo particles (empty: none)
    std::function<void(State&)> stageExchange_;
    std::function<void(StageInfo&)> stageInfoReduction_;
};

// Kinetic, potential and compressible energies of N fluid particles, summed in the solver's fixed
// chunks (so that the sum over the same particles in the same order is the same number); `skip`, when
// not null, leaves out the particles it marks.
template<int D>
typename FlowSolver<D>::Energies fluidEnergies(const typename FlowSolver<D>::State& s, const std::vector<double>& m,
                                               const Eigen::Matrix<double, D, 1>& g, const TransportProperties& transport,
                                               const std::uint8_t* skip = nullptr);

extern template class FlowSolver<2>;
extern template class FlowSolver<3>;

} // namespace sph
