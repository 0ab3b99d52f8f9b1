// sloshSPH: the viscous term (sphSchemes/viscosity).
//
//   (rho0/rho_i) K nu_eff sum_j pi_ij gradW_ij V_j,  pi_ij = (u_j - u_i).(x_j - x_i)/|x_j - x_i|^2,
//   K = 2(d + 2)  (Monaghan-Cleary/Colagrossi form; physics.md 1.2; K nu = alpha h c0 for artificial)
//
//   none
//   laminar     nu_eff = nu of transportProperties: physical dissipation, channel WV
//   artificial  nu_eff = alpha h c0 / K (Monaghan's artificial viscosity in the delta-SPH family's form,
//               applied to every pair): numerical dissipation, channel WN_artificialViscosity
//
// Its power, summed over fluid pairs, is (K rho0 nu/2) sum F pi_ij^2 r^2 V_i V_j <= 0 (physics.md 3.4).
#pragma once

#include "dictionary.H"
#include "switchedOffKeywords.H"
#include "energyChannels.H"
#include "pairTerm.H"

namespace sph
{

struct ViscosityTerm
{
    enum class Type { none, laminar, artificial };
    Type type = Type::none;
    double nuEff = 0;  // the kinematic viscosity the pair sum is multiplied by
    double alpha = 0;

    bool enabled() const { return type != Type::none && nuEff > 0; }

    static ViscosityTerm read(const Dictionary& d, double nu, double h, double c0, int dimension)
    {
        ViscosityTerm t;
        const std::string w = d.getWordFrom("type", {"none", "laminar", "artificial"});
        if (w == "laminar")
        {
            t.type = Type::laminar;
            t.nuEff = nu;
        }
        else if (w == "artificial")
        {
            t.type = Type::artificial;
            t.alpha = d.getScalar("alpha");
            if (t.alpha < 0) throw IOError(d.file(), d.entry("alpha").line, "alpha", "expected a non-negative alpha");
            t.nuEff = t.alpha * h * c0 / K(dimension);
        }
        else
            warnSwitchedOffKeywords(d, {"alpha"});
        return t;
    }

    static double K(int dimension) { return 2.0 * (dimension + 2); }

    // pi_ij with the velocity difference u_j - u_i and x_ij = x_i - x_j.
    template<class Vec>
    static double pi(const Vec& uji, const Vec& xij, double r2)
    {
        return -uji.dot(xij) / r2;
    }

    // pi_ij gradW_ij V_j with the viscous velocities (no slip: the ghosts' 2 U_w - u): the pair sum that
    // the laminar, artificial and turbulent viscosities share.
    template<int D>
    static Eigen::Matrix<double, D, 1> pairSum(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g)
    {
        const Eigen::Matrix<double, D, 1> uvji = s.uViscous[g.j] - t.u;
        return (pi(uvji, g.xij, g.r2) * g.Vj) * g.gradW;
    }

    // -- as a pair term (pairTerm.H)
    bool active() const { return enabled(); }
    template<int D>
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const
    {
        sum.add(g.ghost, pairSum(s, t, g));
    }
    template<int D>
    double scale(const PairTarget<D>& t) const { return t.viscFactor * nuEff; }
    int channel() const { return int(type == Type::artificial ? Channel::artificialViscosity : Channel::viscous); }
    int ghostChannel() const { return channel(); }
    WallForcePart wallForcePart() const { return WallForcePart::viscous; }
};

} // namespace sph
