// sloshSPH: the particles of a parallel run (sphFlow -parallel): each process owns the fluid particles
// in its subdomain's box (decomposition.H) and holds, beside them, copies of the other processes'
// particles within `width` of its box, the halo. Owned and halo particles are one fluid set for the
// process's FlowSolver, ordered by id, so that every owned target gathers from its neighbours in the
// order the serial run does (the serial run's particles are in id order: blockParticles and
// sphReconstruct write them so); the solver leaves the halo out of every sum (FlowSolver::setHalo).
//
// The halo is wide enough for an owned particle's right-hand side to be the serial one: its force pass
// reads the gradient-pass results of its neighbours (one support), whose free-surface band reads the
// surface flags of theirs (two), whose scan test reads their neighbours' positions (three). Plus the
// skin: the sets are redistributed (migration) before a step in which a particle could pass skin/2
// from where it was distributed (its displacement so far plus twice the last step's largest motion),
// and a particle that passed it all the same stops the run (FlowFailure) instead of a wrong result.
#pragma once

#include "communicator.H"
#include "decomposition.H"
#include "flowSolver.H"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace sph
{

template<int D>
class HaloExchange
{
public:
    using Vec = Eigen::Matrix<double, D, 1>;
    using State = typename FlowSolver<D>::State;

    // One particle with every field the solver computes.
    struct Particle
    {
        double x[D], u[D], rho, m;
        label id;
    };

    // width: the halo's (3 supports + skin); skin: the motion allowed between distributions.
    HaloExchange(const Communicator& comm, const Tank& tank, double width, double skin);

    // The boxes of dict's method from every process's particles `owned` and `fixed` positions (the
    // wall particles) together, as sphDecompose places them. Collective.
    void placeBoxes(const DecomposeParDict& dict, const std::vector<Particle>& owned, const std::vector<vector>& fixed);
    const Decomposition& decomposition() const { return *decomposition_; }

    // Every particle to the process whose box holds it, then the halo copies: local() is then this
    // process's owned and halo particles in id order, halo() marks the halo. Collective.
    void distribute(std::vector<Particle> owned);
    const std::vector<Particle>& local() const { return local_; }
    const std::vector<std::uint8_t>& halo() const { return halo_; }
    std::size_t ownedCount() const { return local_.size() - haloCount_; }
    std::size_t haloCount() const { return haloCount_; }
    // The owned particles this process sends at each refresh (to every other process together).
    std::size_t sentPerRefresh() const
    {
        std::size_t n = 0;
        for (const auto& s : sendIndex_) n += s.size();
        return n;
    }
    // The local particles as the solver's fluid set (positions, U, rho, m, id).
    ParticleSet localSet() const;

    // The owned particles of a solver's state.
    std::vector<Particle> owned(const State& s, const std::vector<double>& m, const std::vector<label>& id) const;

    // The halo's positions, velocities and densities from their owners' s. Collective.
    void refreshHalo(State& s) const;

    // The largest distances an owned particle of s has moved since the distribution (first) and since
    // the last call (second: a step's motion), over every process. Collective.
    std::pair<double, double> maxDisplacement(const State& s);
    double skin() const { return skin_; }

    // Largest owned count over the mean, over every process. Collective.
    double imbalance() const;

private:
    const Communicator& comm_;
    const Tank& tank_;
    double width_, skin_;
    std::unique_ptr<Decomposition> decomposition_;
    std::vector<Particle> local_;
    std::vector<std::uint8_t> halo_;
    std::size_t haloCount_ = 0;
    std::vector<std::vector<int>> sendIndex_, recvIndex_;  // per process: local indices sent, received
    std::vector<Vec> xDistributed_, xLast_;                 // local positions at the distribution, at the last call

    double boxDistance(const Vec& x, const SubdomainBox& box) const;
    double periodicDistance(const Vec& x, const Vec& y) const;
};

extern template class HaloExchange<2>;
extern template class HaloExchange<3>;

} // namespace sph
