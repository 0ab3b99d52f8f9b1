// sloshSPH: the pressure gradient (sphSchemes/pressureGradient).
//
//   plain           -(1/rho_i) sum_j (p_j + p_i) gradW_ij V_j: conserves momentum, its power cancels the
//                   compressible power of the continuity divergence pair by pair
//   tensileControl  P_ij = p_j + p_i where p_i >= 0, p_j - p_i where p_i < 0, and p_j + p_i for
//                   free-surface particles and their band (Sun et al. 2018, CPC 224, the TIC); the left
//                   over power is booked as its own channel (physics.md 3.4)
#pragma once

#include "dictionary.H"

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

    // P_ij for target i; `nearSurface`: i is a free-surface particle or in its band.
    double pairPressure(double pi, double pj, bool nearSurface) const
    {
        if (type == Type::tensileControl && pi < 0 && !nearSurface) return pj - pi;
        return pj + pi;
    }
};

} // namespace sph
