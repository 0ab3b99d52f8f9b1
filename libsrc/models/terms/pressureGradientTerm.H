// sloshSPH: the pressure gradient (sphSchemes/pressureGradient).
//
//   plain           -(1/rho_i) sum_j (p_j + p_i) gradW_ij V_j: conserves momentum, its power cancels the
//                   compressible power of the continuity divergence pair by pair
//   tensileControl  P_ij = p_j + p_i where p_i >= 0, p_j - p_i where p_i < 0, and p_j + p_i for
//                   free-surface particles and their band (Sun et al. 2018, CPC 224, the TIC); the left
//                   over power is booked as its own channel (physics.md 3.4)
#pragma once

#include "dictionary.H"
#include "energyChannels.H"
#include "pairTerm.H"

namespace sph
{

struct PressureGradientTerm
{
    enum class Type { plain, tensileControl };
    Type type = Type::plain;

    bool tensileControl() const { return type == Type::tensileControl; }

    static PressureGradientTerm read(const Dictionary& d)
    {
        PressureGradientTerm t;
        t.type = d.getWordFrom("type", {"plain", "tensileControl"}) == "plain" ? Type::plain : Type::tensileControl;
        return t;
    }

    // Whether the control acts on target i (P_ij = p_j - p_i): p_i < 0 and i neither a free-surface
    // particle nor in its band.
    bool acts(double pi, bool nearSurface) const { return type == Type::tensileControl && pi < 0 && !nearSurface; }
};

// The symmetric pressure gradient -(1/rho_i) sum_j (p_j + p_i) gradW_ij V_j (pairTerm.H's concept). Its
// fluid pairs' power cancels the continuity divergence's pair by pair; its ghost pairs push on the walls.
struct PressureForce
{
    bool active() const { return true; }
    template<int D>
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const
    {
        sum.add(g.ghost, Eigen::Matrix<double, D, 1>((-(s.p[g.j] + t.p) * g.Vj) * g.gradW));
    }
    template<int D>
    double scale(const PairTarget<D>& t) const { return t.invRho; }
    int channel() const { return conservative; }
    int ghostChannel() const { return int(Channel::wall); }
    WallForcePart wallForcePart() const { return WallForcePart::pressure; }
};

// The tensile-instability control's correction to it: P_ij - (p_i + p_j) = -2 p_i where p_i < 0 away
// from the free surface (Sun et al. 2018), where the target's `tensile` says the control acts. All its
// power, ghost pairs' too, is the control's channel: the correction is not a force of the walls.
struct TensileControlCorrection
{
    bool on = false;
    bool active() const { return on; }
    template<int D>
    void pair(const PairSources<D>&, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const
    {
        if (t.tensile) sum.add(g.ghost, Eigen::Matrix<double, D, 1>((2 * t.p * g.Vj) * g.gradW));
    }
    template<int D>
    double scale(const PairTarget<D>& t) const { return t.invRho; }
    int channel() const { return int(Channel::tensileControl); }
    int ghostChannel() const { return int(Channel::tensileControl); }
    WallForcePart wallForcePart() const { return WallForcePart::none; }
};

} // namespace sph
