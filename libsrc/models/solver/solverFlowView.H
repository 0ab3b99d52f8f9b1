// sloshSPH: the FlowView of a running FlowSolver at the time its state describes.
#pragma once

#include "flowSolver.H"
#include "flowView.H"

namespace sph
{

// The solver's last step as a function object sees it (SolverFlowView, and a parallel run's gathered view).
template<int D>
TimeStepRecord lastTimeStep(const FlowSolver<D>& solver)
{
    static_assert(FlowSolver<D>::timeStepLimitCount == TimeStepRecord::count, "one column per limit");
    TimeStepRecord r;
    r.startTime = solver.lastStepStartTime();
    r.deltaT = solver.lastDeltaT();
    r.stable = solver.lastStableDeltaT();
    r.limits = solver.lastTimeStepLimits();
    r.binding = int(solver.lastBindingLimit());
    return r;
}

template<int D>
class SolverFlowView : public FlowView
{
public:
    SolverFlowView(const FlowSolver<D>& solver, double t, long index)
        : solver_(solver), kernel_(solver.settings().schemes.kernel, D, solver.settings().schemes.h), t_(t), index_(index)
    {
    }

    double time() const override { return t_; }
    long timeIndex() const override { return index_; }
    int dimension() const override { return D; }
    const Kernel& kernel() const override { return kernel_; }
    const Tank& tank() const override { return solver_.settings().tank; }
    vector wallOffset() const override { return to3(solver_.wallOffset(t_)); }

    std::size_t size() const override { return solver_.size(); }
    vector position(std::size_t i) const override { return to3(solver_.state().x[i]); }
    vector velocity(std::size_t i) const override { return to3(solver_.state().u[i]); }
    double pressure(std::size_t i) const override
    {
        const auto& tp = solver_.settings().transport;
        return tp.pressure(solver_.state().rho[i]);
    }
    double density(std::size_t i) const override { return solver_.state().rho[i]; }
    double mass(std::size_t i) const override { return solver_.mass()[i]; }

    bool hasEnergies() const override { return true; }
    EnergyState energies() const override
    {
        const auto e = solver_.energies();
        return EnergyState{e.EK, e.EP, e.EC};
    }
    const ChannelArray& works() const override { return solver_.works(); }
    const ChannelArray& powers() const override { return solver_.lastPowers(); }

    bool hasWallForces() const override { return solver_.recordsWallForces(); }
    WallForce wallForce(std::size_t i, int side) const override
    {
        return WallForce{to3(solver_.wallPressureForce(i, side)), to3(solver_.wallViscousForce(i, side))};
    }

    bool hasTimeStep() const override { return !std::isnan(solver_.lastStepStartTime()); }
    TimeStepRecord timeStep() const override { return lastTimeStep(solver_); }

private:
    const FlowSolver<D>& solver_;
    Kernel kernel_;
    double t_;
    long index_;

    template<class V>
    static vector to3(const V& v)
    {
        vector r = vector::Zero();
        for (int a = 0; a < D; ++a) r[a] = v[a];
        return r;
    }
};

} // namespace sph
