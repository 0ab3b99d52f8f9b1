// sloshSPH: the density-diffusion term (sphSchemes/densityDiffusion), sum_j D_ij psi_ij . gradW_ij V_j.
//
//   none
//   molteniColagrossi  D_ij = delta h c0, psi_ij = 2 (rho_j - rho_i) x_ji/|x_ji|^2  (Molteni & Colagrossi 2009)
//   antuono            D_ij = delta h c0, psi_ij = 2 [(rho_j - rho_i) - 1/2 (<grad rho>^L_i + <grad rho>^L_j) . x_ji]
//                      x_ji/|x_ji|^2  (Antuono et al. 2010, 2012: the delta-SPH term)
//   deltaLES           D_ij = 2 nu^d_i nu^d_j/(nu^d_i + nu^d_j), nu^d_i = (C_delta l)^2 ||D_i||, with the
//                      antuono psi (keeping its factor 2; Antuono et al. 2021; physics.md's decisions);
//                      maxDelta M caps nu^d_i at M h c0, the delta-SPH coefficient (M = 0: no cap). Why:
//                      ||D_i|| of a free-surface particle at a wall (the surge's toe) comes from a
//                      one-sided renormalised gradient and is not the flow's; uncapped, its nu^d set the
//                      step 100 times below the acoustic one (doc/validation.md, the step collapse).
//
// Its power, through the compressible energy, is never positive for molteniColagrossi and only to
// within higher-order terms for the renormalised forms (Antuono et al. 2015). Channel WN_densityDiffusion.
#pragma once

#include "dictionary.H"
#include "switchedOffKeywords.H"
#include "energyChannels.H"
#include "gradientTerm.H"
#include "pairTerm.H"
#include "turbulenceTerm.H"

#include <algorithm>
#include <limits>

namespace sph
{

struct DensityDiffusionTerm
{
    enum class Type { none, molteniColagrossi, antuono, deltaLES };
    Type type = Type::none;
    double delta = 0.1;
    double Cdelta = 6;
    double l = 0;
    double coefficient = 0;  // delta h c0 for the first two
    double maxDelta = 0.1;   // deltaLES: the ceiling nu^d <= maxDelta h c0 (0: none)
    double nuDeltaCeiling = std::numeric_limits<double>::infinity();

    bool enabled() const { return type != Type::none; }
    bool needsDensityGradient() const { return type == Type::antuono || type == Type::deltaLES; }

    static DensityDiffusionTerm read(const Dictionary& d, double h, double c0, double lengthScale)
    {
        DensityDiffusionTerm t;
        const std::string w = d.getWordFrom("type", {"none", "molteniColagrossi", "antuono", "deltaLES"});
        t.type = w == "none" ? Type::none : w == "molteniColagrossi" ? Type::molteniColagrossi
                                          : w == "antuono" ? Type::antuono : Type::deltaLES;
        if (t.type == Type::molteniColagrossi || t.type == Type::antuono)
        {
            t.delta = d.getScalarOr("delta", 0.1);
            if (t.delta < 0) throw IOError(d.file(), d.entry("delta").line, "delta", "expected a non-negative delta");
            t.coefficient = t.delta * h * c0;
        }
        if (t.type == Type::deltaLES)
        {
            t.Cdelta = d.getScalarOr("Cdelta", 6.0);
            if (t.Cdelta < 0) throw IOError(d.file(), d.entry("Cdelta").line, "Cdelta", "expected a non-negative constant");
            // maxDelta: nu^d_i <= maxDelta h c0, the delta-SPH coefficient as a ceiling; 0 for none. The
            // default 0.1 was chosen on the dam break among 0.05, 0.1, 0.2 and none (doc/validation.md).
            t.maxDelta = d.getScalarOr("maxDelta", 0.1);
            if (t.maxDelta < 0)
                throw IOError(d.file(), d.entry("maxDelta").line, "maxDelta", "expected a non-negative ceiling (0: none)");
            t.nuDeltaCeiling = t.maxDelta > 0 ? t.maxDelta * h * c0 : std::numeric_limits<double>::infinity();
        }
        if (t.type == Type::none) warnSwitchedOffKeywords(d, {"delta", "Cdelta", "maxDelta"});
        t.l = lengthScale;
        return t;
    }

    double rawNuDelta(double normD) const { return Cdelta * Cdelta * l * l * normD; }

    // psi_ij . gradW, with x_ij = x_i - x_j (so x_ji = -x_ij) and the renormalised density gradients.
    template<class Vec>
    double psiDotGradW(double rhoi, double rhoj, const Vec& gradRhoi, const Vec& gradRhoj, const Vec& xij,
                       double r2, const Vec& gradW) const
    {
        double jump = rhoj - rhoi;
        if (type != Type::molteniColagrossi) jump += 0.5 * (gradRhoi + gradRhoj).dot(xij);
        return -2 * jump * xij.dot(gradW) / r2;
    }

    // -- as a pair term (pairTerm.H). deltaLES: D_ij the harmonic mean of nu^d, whose largest value
    // bounds the time step. The ghost pairs' power is the wall's (as the continuity divergence's).
    bool active() const { return enabled(); }
    template<int D>
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const
    {
        double coeff = coefficient;
        if (type == Type::deltaLES)
        {
            coeff = TurbulenceTerm::harmonicMean(t.nuDelta, s.nuDelta[g.j]);
            sum.pairMax = std::max(sum.pairMax, coeff);
        }
        sum.add(g.ghost, coeff * psiDotGradW(t.rho, s.rho[g.j], t.gradRho, s.gradRho[g.j], g.xij, g.r2, g.gradW) * g.Vj);
    }
    template<int D>
    double scale(const PairTarget<D>&) const { return 1; }
    int channel() const { return int(Channel::densityDiffusion); }
    int ghostChannel() const { return int(Channel::wall); }
    WallForcePart wallForcePart() const { return WallForcePart::none; }

    // -- in the gradient pass (gradientTerm.H): <grad rho>_i = L_i sum_j (rho_j - rho_i) gradW_ij V_j,
    // and for deltaLES nu^d_i from the shared velocity gradient's ||D_i||.
    bool needsVelocityGradient() const { return type == Type::deltaLES; }
    bool gradientActive() const { return needsDensityGradient(); }
    template<int D>
    struct GradientSums
    {
        Eigen::Matrix<double, D, 1> sumRho = Eigen::Matrix<double, D, 1>::Zero();
    };
    template<int D>
    void gradientPair(const GradientSources<D>& s, const GradientTarget<D>& t, const GradientGeometry<D>& g,
                      GradientSums<D>& sum) const
    {
        sum.sumRho += (s.rho[g.j] - t.rho) * g.gradVj;
    }
    template<int D>
    void gradientFinish(const GradientTarget<D>& t, const GradientSums<D>& sum, RenormalisedTarget<D>& r,
                        const GradientFields<D>& out) const
    {
        out.gradRho[t.i] = r.L * sum.sumRho;
        if (type != Type::deltaLES) return;
        // The ceiling is a switch: held at it or not, as the step's first stage decided (stepSwitches.H).
        const double raw = rawNuDelta(r.strainRate);
        out.nuDelta[t.i] = out.switches->hold(t.i, StepSwitches::diffusionCapped, raw > nuDeltaCeiling) ? nuDeltaCeiling : raw;
    }
};

} // namespace sph
