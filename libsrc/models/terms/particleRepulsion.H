// sloshSPH: a short-range repulsion between fluid particles (sphSchemes/particleRepulsion; issue 10,
// doc/robustness.md "The particle repulsion").
//
//   particleRepulsion { type none; }        // the default of every preset but deltaALESPH: no term, no cost
//   particleRepulsion { type spring; law quadratic; range 0.6; frequency 2; pairs all; conservative yes; }   // deltaALESPH's (the defaults)
//
// Why: deltaALESPH pairs particles at the free surface and in its band, where the tensile control is off
// and the shifting tangential. Every push between two particles that comes from grad W (the pressure
// force, the TIC, the delta+ shifting) fades as they close, since grad W vanishes as r -> 0
// (doc/robustness.md, "The two candidates tried"). This force grows as r falls.
//
// The pair potential (a penalty potential as Monaghan's 1994 boundary force, but polynomial, so that its
// stiffness is bounded and a step can resolve it, as the wall repulsion, boundaries/wallRepulsion.H),
// with the depth s = R - r, mu_ij = m_i m_j / (m_i + m_j), k = omega^2, omega = frequency c0 / h,
// R = range dx, for r < R (0 beyond):
//
//   law linear:     Phi_ij = mu_ij k s^2,            force 2 mu_ij k s          (a harmonic spring)
//   law quadratic:  Phi_ij = 2/3 mu_ij k s^3 / R,    force 2 mu_ij k s^2 / R    (equal to it at r = 0)
//
// Both are zero with zero slope at R, so the force is continuous. The force on i, F_ij = -dPhi/dx_i, is
// central along x_ij and F_ji = -F_ij bit for bit (r, mu_ij and x_ji = -x_ij are symmetric), so momentum
// is conserved. The quadratic law is the default: it is weak where a flow packs particles just inside the
// range (the dam break's impact) and as strong as the linear one where a pair has really closed, and its
// stiffness 4 k s / R vanishes at the range, so a pair that only grazes it does not hold the step
// (doc/robustness.md, "The quadratic law"). Its power m_i u_i . a_i is booked in its own channel,
// WN_repulsion.
//
// pairs: `all`, or `nearSurface` (a pair where either particle is a free-surface or band particle, where
// deltaALESPH's clumping is). Ghost pairs never: the wall repulsion holds particles off the mirror walls.
//
// conservative (default yes): the particles move with u + du, so the potential changes as
// dPhi/dt = -sum m a . (u + du) and the booked power is P = -dPhi/dt - sum m a . du: where the shifting
// moves a particle along its contact force, the springs let go energy no force returns to the flow (the
// flagship's 14 % WN_repulsion). With `conservative yes` the solver keeps each particle's shifting
// velocity off its contact acceleration (FlowSolver::keepShiftingOffContacts), so P = -dPhi/dt and the
// channel holds only what the springs store: 0.8 to 1.3 % of the flagship's loss (doc/robustness.md,
// "Holding pairs apart without a foreign loss"). The defaults, range 0.6 dx and frequency 2, were chosen
// there: at 0.6 dx a smoothly squeezed lattice is out of range, and frequency 2 holds the pairs at it.
#pragma once

#include "dictionary.H"
#include "switchedOffKeywords.H"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>

namespace sph
{

struct ParticleRepulsion
{
    enum class Pairs { all, nearSurface };
    enum class Law { linear, quadratic };
    bool on = false;
    // The defaults (doc/robustness.md, "Holding pairs apart without a foreign loss", 2026-12-22): the
    // quadratic law at range 0.6 dx and frequency 2, conservative: on the flagship 0.48 % paired at most,
    // nearest 0.466 dx, 0.84 % of the loss; range 0.6 at frequency 1.2 left 1.3 % paired, 0.5 left 29 %.
    // Before: range 0.7 dx, frequency 1.2 (doc/robustness.md, "The quadratic law"). All pairs: the
    // surface and band only left interior pairs after the impacts, at no saving in steps.
    Law law = Law::quadratic;
    double rangeByDx = 0.6;   // R / dx
    double frequency = 2;     // omega h / c0
    Pairs pairs = Pairs::all;
    // The shifting velocity kept off each particle's contact force, so that the repulsion's work is the
    // energy its springs hold (flowSolver.C, keepShiftingOffContacts).
    bool conservative = true;

    bool enabled() const { return on; }

    // The sub-dictionary is optional: without it, or with `type none`, the term is off.
    static ParticleRepulsion read(const Dictionary& d)
    {
        ParticleRepulsion t;
        t.on = d.getWordFrom("type", {"none", "spring"}) == "spring";
        if (!t.on)
        {
            warnSwitchedOffKeywords(d, {"law", "range", "frequency", "pairs", "conservative"});
            return t;
        }
        t.law = d.getWordFromOr("law", {"linear", "quadratic"}, "quadratic") == "linear" ? Law::linear : Law::quadratic;
        t.rangeByDx = d.getScalarOr("range", t.rangeByDx);
        if (!(t.rangeByDx > 0 && t.rangeByDx < 1))
            throw IOError(d.file(), d.entry("range").line, "range", "expected a range in dx between 0 and 1 (a lattice at dx must not feel it)");
        t.frequency = d.getScalarOr("frequency", t.frequency);
        if (!(t.frequency > 0))
            throw IOError(d.file(), d.entry("frequency").line, "frequency", "expected a positive omega h / c0");
        t.pairs = d.getWordFromOr("pairs", {"all", "nearSurface"}, "all") == "all" ? Pairs::all : Pairs::nearSurface;
        t.conservative = d.getBoolOr("conservative", true);
        return t;
    }

    std::string summary() const
    {
        if (!on) return "none";
        return std::string("spring, ") + (law == Law::linear ? "linear" : "quadratic") + ", range " + std::to_string(rangeByDx) + " dx, omega = " + std::to_string(frequency) + " c0/h, pairs "
               + (pairs == Pairs::all ? "all" : "nearSurface") + (conservative ? ", kept off the shifting" : "");
    }
};

// The term's numbers for one case, and the pair law.
template<int D>
struct ParticleRepulsionLaw
{
    using Vec = Eigen::Matrix<double, D, 1>;

    ParticleRepulsionLaw(const ParticleRepulsion& t, double dx, double h, double c0, double maxCFL, double maxApproachNumber)
        : range(t.rangeByDx * dx),
          stiffness(std::pow(t.frequency * c0 / h, 2)),
          acousticStep(maxCFL * h / c0),
          // The closing speed the barrier Phi(0) stops: 1/2 mu v^2 = mu k R^2 (linear), 2/3 mu k R^2 (quadratic).
          barrierSpeed(range * std::sqrt((t.law == ParticleRepulsion::Law::linear ? 2.0 : 4.0 / 3.0) * stiffness)),
          approachNumber(maxApproachNumber),
          nearSurfaceOnly(t.pairs == ParticleRepulsion::Pairs::nearSurface),
          quadratic(t.law == ParticleRepulsion::Law::quadratic)
    {
    }

    // The acceleration of i (mass mi) from j (mass mj) at x_ij, r^2 = r2 < range^2, r > 0.
    Vec acceleration(const Vec& xij, double r2, double mi, double mj) const
    {
        const double r = std::sqrt(r2);
        const double mu = mi * mj / (mi + mj);
        const double s = range - r;
        return ((2 * mu * stiffness * (quadratic ? s * s / range : s) / r) / mi) * xij;
    }

    // The pair's energy Phi_ij (for tests and the barrier).
    double potential(double r, double mi, double mj) const
    {
        if (!(r < range)) return 0.0;
        const double s = range - r;
        return mi * mj / (mi + mj) * stiffness * (quadratic ? 2 * s * s * s / (3 * range) : s * s);
    }

    // The step limit (the `particleRepulsion` limit, dt <= approachNumber range / maxApproach): a pair
    // that could reach the range within an acoustic step closes into it by at most approachNumber of the
    // range a step (the closing speed capped at the barrier's: a faster pair passes whatever the step);
    // a particle whose pairs in the range have the stiffness Omega^2 (the sum of contactStiffness) holds
    // the step to 1/Omega, its contact resolved as the wall repulsion's is (boundaries/wallRepulsion.H).
    double approachSpeed(double r, double closing) const
    {
        const double v = std::min(barrierSpeed, closing);
        return v > 0 && r - range < v * acousticStep ? v : 0.0;
    }
    // One pair's share of Omega^2, the stiffness d(a_i - a_j)/ds of its relative motion at depth
    // s = R - r (equal masses): 2 k for the linear law, 4 k s / R for the quadratic one, which vanishes at
    // the range.
    double contactStiffness(double r) const
    {
        return quadratic ? 4 * stiffness * (range - r) / range : 2 * stiffness;
    }
    double contactSpeed(double omega2) const
    {
        return omega2 > 0 ? approachNumber * range * std::sqrt(omega2) : 0.0;
    }

    double range, stiffness, acousticStep, barrierSpeed, approachNumber;
    bool nearSurfaceOnly, quadratic;
};

} // namespace sph
