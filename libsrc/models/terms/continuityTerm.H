// sloshSPH: the continuity equation's form (sphSchemes/continuity).
//
//   lagrangian       d rho_i/dt = - rho_i sum_j (u_j - u_i) . gradW_ij V_j              (standard SPH)
//   quasiLagrangian  the same with the transport velocity u + du, plus the ALE flux
//                    sum_j (rho_j du_j + rho_i du_i) . gradW_ij V_j, and in the momentum equation
//                    (rho0/rho_i) sum_j (u_j (x) du_j + u_i (x) du_i) . gradW_ij V_j
//                    (Antuono et al. 2021, as written on the SLOWD slides; physics.md, the model).
//
// The u-only part pairs exactly with the pressure gradient (their powers cancel pair by pair, physics.md
// 3.4); the du parts are the ALE terms, booked in the shifting channel.
#pragma once

#include "dictionary.H"
#include "energyChannels.H"
#include "pairTerm.H"

namespace sph
{

struct ContinuityTerm
{
    enum class Type { lagrangian, quasiLagrangian };
    Type type = Type::lagrangian;

    bool ale() const { return type == Type::quasiLagrangian; }

    static ContinuityTerm read(const Dictionary& d)
    {
        ContinuityTerm t;
        t.type = d.getWordFrom("type", {"lagrangian", "quasiLagrangian"}) == "lagrangian" ? Type::lagrangian
                                                                                            : Type::quasiLagrangian;
        return t;
    }

    // -rho_i (u_j - u_i) . gradW V_j
    template<class Vec>
    static double divergence(double rhoi, const Vec& uji, const Vec& gradW, double Vj)
    {
        return -rhoi * uji.dot(gradW) * Vj;
    }

    // ALE part of continuity: -rho_i (du_j - du_i) . gradW V_j + (rho_j du_j + rho_i du_i) . gradW V_j
    template<class Vec>
    static double aleFlux(double rhoi, double rhoj, const Vec& dui, const Vec& duj, const Vec& gradW, double Vj)
    {
        return (-rhoi * (duj - dui) + rhoj * duj + rhoi * dui).dot(gradW) * Vj;
    }

    // ALE momentum term (rho0/rho_i is applied by the caller): (u_j (du_j . gradW) + u_i (du_i . gradW)) V_j
    template<class Vec>
    static Vec aleMomentum(const Vec& ui, const Vec& uj, const Vec& dui, const Vec& duj, const Vec& gradW, double Vj)
    {
        return (uj * duj.dot(gradW) + ui * dui.dot(gradW)) * Vj;
    }
};

// The continuity divergence -rho_i sum_j (u_j - u_i) . gradW_ij V_j (pairTerm.H's concept). Its ghost
// pairs' power is the wall's: the ghosts' density carries the hydrostatic correction for the walls'
// acceleration, which the fluid need not be in.
struct ContinuityDivergence
{
    bool active() const { return true; }
    template<int D>
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const
    {
        const Eigen::Matrix<double, D, 1> uji = s.u[g.j] - t.u;
        sum.add(g.ghost, ContinuityTerm::divergence(t.rho, uji, g.gradW, g.Vj));
    }
    template<int D>
    double scale(const PairTarget<D>&) const { return 1; }
    int channel() const { return conservative; }
    int ghostChannel() const { return int(Channel::wall); }
    WallForcePart wallForcePart() const { return WallForcePart::none; }
};

// The quasi-Lagrangian form's ALE terms: the flux in continuity and (rho0/rho_i) times the momentum term,
// over every pair, ghosts included: all in the shifting channel (they are the shifting's corrections).
struct AleTerms
{
    bool on = false;
    double rho0 = 0;
    bool active() const { return on; }
    template<int D>
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const
    {
        sum.drho += ContinuityTerm::aleFlux(t.rho, s.rho[g.j], t.shift, s.shift[g.j], g.gradW, g.Vj);
        sum.du += ContinuityTerm::aleMomentum(t.u, s.u[g.j], t.shift, s.shift[g.j], g.gradW, g.Vj);
    }
    template<int D>
    double scale(const PairTarget<D>& t) const { return rho0 * t.invRho; }
    int channel() const { return int(Channel::shifting); }
    int ghostChannel() const { return int(Channel::shifting); }
    WallForcePart wallForcePart() const { return WallForcePart::none; }
};

} // namespace sph
