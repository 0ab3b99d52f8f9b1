// sloshSPH: what a pair term is, and what the pair loop hands it.
//
// A pair term is a class with these members (checked at compile time where the loop calls them):
//
//   bool active() const;                        // switched off: never called, costs one branch a target
//   void pair(const PairSources<D>&, const PairTarget<D>&, const PairGeometry<D>&, TermSums<D>&) const;
//                                               // one neighbour j's contribution to du_i and drho_i
//   double scale(const PairTarget<D>&) const;   // the factor the target's sums are multiplied by
//   int channel() const;                        // where the power of its fluid pairs goes
//   int ghostChannel() const;                   // and of its ghost pairs (Channel, or `conservative`)
//   WallForcePart wallForcePart() const;        // whether its ghost pairs are a force on the walls
//   double pairCoefficient(...)                 // optional: via TermSums::pairMax, for the time step
//
// The loop driver (flowSolver.C, forcePass) owns the neighbour iteration, the order of the sums and the
// chunked reductions; the terms own their formulas. The power of every channel is derived by the driver
// from the term's own sums, never written beside the force:
//
//   P_channel += m_i u_i . du_i^term + m_i p_i / rho_i^2 drho_i^term        (physics.md 3.4)
//
// so a force and its booking cannot disagree. `conservative` marks contributions whose powers cancel
// pair by pair (the symmetric pressure gradient with the continuity divergence, the exchange between
// kinetic and compressible energy): they are booked nowhere.
#pragma once

#include <Eigen/Core>

#include <cstddef>

namespace sph
{

constexpr int conservative = -1;

// What a ghost pair's force is to the walls: the `forces` function object's parts, and (in the inertial
// frame) the walls' work F . U_w, moved from the term's channel to the external one.
enum class WallForcePart { none, pressure, viscous };

// The source particles' fields (the fluid, its periodic images, the walls' mirror ghosts).
template<int D>
struct PairSources
{
    using Vec = Eigen::Matrix<double, D, 1>;
    const Vec* u;        // continuity and pressure velocity
    const Vec* uViscous; // the viscous velocity (no slip: the ghost's 2 U_w - u)
    const Vec* shift;    // the shifting velocity du
    const Vec* gradRho;  // the renormalised density gradient
    const double* rho;
    const double* p;
    const double* nuT;
    const double* nuDelta;
};

// The target fluid particle i.
template<int D>
struct PairTarget
{
    using Vec = Eigen::Matrix<double, D, 1>;
    std::size_t i;
    Vec u, shift, gradRho;
    double rho, p, nuT, nuDelta;
    double invRho;       // 1/rho_i
    double viscFactor;   // (rho0/rho_i) K, the viscous terms' prefactor
    bool nearSurface;    // a free-surface particle or in its band
    bool tensile;        // the tensile control acts on it: p_i < 0 away from the surface, as decided at the
                         // step's first stage (stepSwitches.H)
};

// One neighbour j of the target: x_ij = x_i - x_j, gradW_ij = F(r) x_ij, V_j = m_j / rho_j.
template<int D>
struct PairGeometry
{
    using Vec = Eigen::Matrix<double, D, 1>;
    std::size_t j;
    Vec xij;
    double r2;
    Vec gradW;
    double Vj;
    bool ghost;
};

// A term's sums over the target's neighbours, split by the kind of pair.
template<int D>
struct TermSums
{
    using Vec = Eigen::Matrix<double, D, 1>;
    Vec du = Vec::Zero(), duGhost = Vec::Zero();
    double drho = 0, drhoGhost = 0;
    double pairMax = 0;  // the largest pair coefficient (diffusivities), for the time step

    void add(bool ghost, const Vec& a)
    {
        if (ghost) duGhost += a;
        else du += a;
    }
    void add(bool ghost, double d)
    {
        if (ghost) drhoGhost += d;
        else drho += d;
    }
};

} // namespace sph
