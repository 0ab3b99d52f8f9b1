// sloshSPH: the particle shifting technique (sphSchemes/particleShifting).
//
//   none
//   deltaPlus  du_i = - Ma l c0 sum_j [1 + R (W_ij/W(dx))^n] gradW_ij V_j,  Ma c0 = Uref  (Sun et al. 2017,
//              2019 as a velocity; the SLOWD slides' law, with l the shifting length, sphSchemes'
//              shiftingLengthScale h, default 2h as in Sun et al.), |du| <= maxShift Uref,
//              and near the free surface (Marrone et al. 2010 detection): du = 0 where lambda < 0.4,
//              projected on the tangent plane (I - n n) where 0.4 <= lambda <= 0.75 or in the band
//              within 2h of a surface particle, full elsewhere (physics.md 2.3). R = 0.2, n = 4.
//
// Uref is the case's reference velocity (no default: it depends on the flow).
#pragma once

#include "dictionary.H"
#include "gradientTerm.H"
#include "stepSwitches.H"
#include "switchedOffKeywords.H"

#include <cmath>

namespace sph
{

struct ParticleShiftingTerm
{
    enum class Type { none, deltaPlus };
    Type type = Type::none;
    double R = 0.2;
    double n = 4;
    double Uref = 0;
    double maxShift = 0.5;   // |du| <= maxShift Uref
    double l = 0;            // shifting length l_s = shiftingLengthScale h (sphSchemes)
    double WdxInverse = 0;   // 1/W(dx), set by the solver with its kernel
    double lambdaZero = 0.4;     // below: no shift
    double lambdaInterior = 0.75;  // above (and outside the band): full shift

    bool enabled() const { return type != Type::none; }

    static ParticleShiftingTerm read(const Dictionary& d, double lengthScale)
    {
        ParticleShiftingTerm t;
        t.type = d.getWordFrom("type", {"none", "deltaPlus"}) == "none" ? Type::none : Type::deltaPlus;
        if (t.enabled())
        {
            t.R = d.getScalarOr("R", 0.2);
            t.n = d.getScalarOr("n", 4.0);
            t.Uref = d.getScalar("Uref");
            if (!(t.Uref > 0)) throw IOError(d.file(), d.entry("Uref").line, "Uref", "expected a positive reference velocity");
            t.maxShift = d.getScalarOr("maxShift", 0.5);
            t.lambdaZero = d.getScalarOr("lambdaZero", 0.4);
            t.lambdaInterior = d.getScalarOr("lambdaInterior", 0.75);
        }
        else
            warnSwitchedOffKeywords(d, {"R", "n", "Uref", "maxShift", "lambdaZero", "lambdaInterior"});
        t.l = lengthScale;
        return t;
    }

    // The weight [1 + R (W/W(dx))^n] of one pair.
    double weight(double W) const { return 1 + R * std::pow(W * WdxInverse, n); }
    double prefactor() const { return -Uref * l; }

    // The free-surface treatment and the limiter of a raw shifting velocity du (the free-surface pass):
    // with detection, zero where lambda < lambdaZero, projected on the tangent plane of the normal n
    // where lambda <= lambdaInterior or near the surface (a surface or band particle); then
    // |du| <= maxShift Uref. Each of the three decisions goes through `hold(bit, condition)`, which
    // returns the condition or, in a step's later RK4 stages, what the first stage decided
    // (terms/stepSwitches.H): the treatment is then one smooth function over the step.
    template<class Vec, class Hold>
    Vec limited(Vec du, bool detection, double lambda, bool nearSurface, const Vec& n, Hold&& hold) const
    {
        if (detection)
        {
            if (hold(StepSwitches::shiftZero, lambda < lambdaZero)) du.setZero();
            else if (hold(StepSwitches::shiftTangential, lambda <= lambdaInterior || nearSurface)) du -= n * n.dot(du);
        }
        const double maxDu = maxShift * Uref;
        const double norm = du.norm();
        if (hold(StepSwitches::shiftLimited, norm > maxDu) && norm > 0) du *= maxDu / norm;
        return du;
    }

    // -- in the gradient pass (gradientTerm.H): the raw shifting velocity -Uref l_s sum_j [1 + R (W/W(dx))^n]
    // gradW_ij V_j; the free-surface pass limits and projects it.
    bool gradientActive() const { return enabled(); }
    template<int D>
    struct GradientSums
    {
        Eigen::Matrix<double, D, 1> sumShift = Eigen::Matrix<double, D, 1>::Zero();
    };
    template<int D>
    void gradientPair(const GradientSources<D>& s, const GradientTarget<D>&, const GradientGeometry<D>& g,
                      GradientSums<D>& sum) const
    {
        sum.sumShift += weight(s.kernel->W(g.r)) * g.gradVj;
    }
    template<int D>
    void gradientFinish(const GradientTarget<D>& t, const GradientSums<D>& sum, RenormalisedTarget<D>&,
                        const GradientFields<D>& out) const
    {
        out.shift[t.i] = prefactor() * sum.sumShift;
    }
};

} // namespace sph
