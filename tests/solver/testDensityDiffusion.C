// The density-diffusion term alone: a periodic 2D lattice at rest, continuity lagrangian, no viscosity,
// plain pressure; with u = 0 the continuity divergence vanishes identically and the diffusion term is
// the whole d rho/dt. The density is integrated alone (x and u frozen) by explicit Euler.
//
//   molteniColagrossi  d rho_i/dt = delta h c0 sum_j 2 (rho_j - rho_i) (-F_ij) V_j, F_ij <= 0: positive
//                      weights, so an explicit Euler step with dt a_i <= 1 (a_i = delta h c0 sum_j 2(-F_ij)V_j)
//                      is a convex combination of the old densities: the max cannot grow nor the min drop,
//                      on any lattice and for any density field. Its power
//                      P = sum_i m_i p_i/rho_i^2 d rho_i/dt = -(1/2) sum_ij delta h c0 2(-F_ij) V_i V_j
//                      (rho_j - rho_i)(p_j/rho_j - p_i/rho_i) <= 0 term by term (p/rho increases with rho).
//   antuono            the jump is corrected by the renormalised gradients, (rho_j - rho_i) - 1/2(<grad rho>_i
//                      + <grad rho>_j).x_ji, which cancels the jump of a linear field: what is left acts like a
//                      higher-order (hyper)diffusion, dissipative for smooth fields but without a maximum
//                      principle in general (its weights are not all positive). The max/min check is therefore
//                      made on a field where it is a theorem: a single Fourier mode on a perfect lattice, an
//                      eigenvector of the (translation-invariant) linearised operator, which decays in place.
//                      Its power is dissipative only up to higher-order terms (Antuono et al. 2015).
//                      Measured (not asserted): a Gaussian bump (sigma = 0.1, amplitude 1 kg/m^3) on the perfect
//                      or the perturbed lattice undershoots its far-field minimum by 6.3e-4 kg/m^3 in one step,
//                      the ring that a fourth-order operator leaves at the foot of a bump; the correction
//                      vanishes exactly for quadratic fields, so what remains is ~ -grad^4 rho.
#include "solverTestCases.H"
#include "blockParticles.H"
#include "dictionary.H"
#include "flowSolver.H"
#include "sphSchemes.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace sph;

namespace
{


double uniform(std::mt19937& gen) { return 2.0 * (gen() / 4294967296.0) - 1.0; }

constexpr double rho0 = 1000, c0 = 10, L = 1, dx = L / 25;

enum class Field { random, mode, bump };

struct DiffusionSetup
{
    FlowSettings settings;
    ParticleSet set;
};

DiffusionSetup makeSetup(const std::string& type, bool perturbLattice, Field field)
{
    BlockParticlesSpec spec;
    spec.tank.dimension = 2;
    spec.tank.dx = dx;
    spec.tank.min = vector::Zero();
    spec.tank.max = vector(L, L, 0);
    spec.tank.boundary.fill(BoundaryType::periodic);
    FluidRegion box;
    box.min = spec.tank.min;
    box.max = spec.tank.max;
    spec.regions.push_back(box);
    spec.hydrostatic = false;
    TransportProperties transport{rho0, 0.0, c0};
    DiffusionSetup s{FlowSettings{}, generateParticles(spec, transport, vector::Zero()).fluid};

    std::mt19937 gen(2024);
    auto& x = s.set.positions();
    auto& rho = s.set.scalarField("rho");
    auto& p = s.set.scalarField("p");
    auto& m = s.set.scalarField("m");
    const double twoPi = 2 * M_PI;
    for (std::size_t i = 0; i < s.set.size(); ++i)
    {
        if (perturbLattice)
            for (int a = 0; a < 2; ++a) x[i][a] += 0.1 * dx * uniform(gen);
        const double X = x[i][0], Y = x[i][1];
        double d = 0;
        switch (field)
        {
        case Field::random: d = uniform(gen); break;
        case Field::mode: d = std::cos(twoPi * X) * std::cos(twoPi * Y); break;
        case Field::bump:
        {
            const double r2 = (X - 0.5) * (X - 0.5) + (Y - 0.5) * (Y - 0.5);
            d = std::exp(-r2 / (2 * 0.1 * 0.1));
            break;
        }
        }
        rho[i] = rho0 * (1 + 1e-3 * d);
        p[i] = c0 * c0 * (rho[i] - rho0);
        m[i] = rho0 * dx * dx;  // the lattice volume at rho0: V_i = m_i/rho_i varies with rho
    }
    s.settings.transport = transport;
    s.settings.tank = spec.tank;
    const std::string text = sph::testing::presetText("deltaSPH") + "\nviscosity { type none; }\ndensityDiffusion { type " + type + "; }\n";
    s.settings.schemes = SphSchemes::read(Dictionary::parse(text), dx, 2, 0.0, c0);
    // Only the diffusion acts on rho (u = 0), nothing else is switched on that could move it.
    EXPECT_FALSE(s.settings.schemes.viscosity.enabled());
    EXPECT_FALSE(s.settings.schemes.continuity.ale());
    EXPECT_FALSE(s.settings.schemes.particleShifting.enabled());
    EXPECT_EQ(s.settings.schemes.densityDiffusion.type, type == "antuono" ? DensityDiffusionTerm::Type::antuono
                                                                          : DensityDiffusionTerm::Type::molteniColagrossi);
    return s;
}

// a_i = D sum_j 2 (-F_ij) V_j over the periodic images (brute force, minimum image): the Euler
// step dt <= 1/max a_i makes the Molteni-Colagrossi update a convex combination.
double maxDiagonal(const FlowSolver<2>& solver, const FlowSettings& settings)
{
    const Kernel kernel(settings.schemes.kernel, 2, settings.schemes.h);
    const auto& s = solver.state();
    double amax = 0;
    for (std::size_t i = 0; i < solver.size(); ++i)
    {
        double a = 0;
        for (std::size_t j = 0; j < solver.size(); ++j)
        {
            if (j == i) continue;
            Eigen::Vector2d r = s.x[i] - s.x[j];
            for (int c = 0; c < 2; ++c) r[c] -= L * std::round(r[c] / L);
            a += 2 * -kernel.F(r.norm()) * solver.mass()[j] / s.rho[j];
        }
        amax = std::max(amax, a);
    }
    return settings.schemes.densityDiffusion.coefficient * amax;
}

struct Trace
{
    double maxIncrease = -HUGE_VAL, minDecrease = -HUGE_VAL;  // worst step
    double amplitude0 = 0, amplitude1 = 0;                   // max - min before and after
    double worstPowerRatio = -HUGE_VAL;                      // max over steps of P / sum |m p/rho^2 drho|
    double worstPower = -HUGE_VAL;
};

Trace integrate(const std::string& type, bool perturbLattice, Field field, int steps)
{
    const char* fieldNames[] = {"random", "mode", "bump"};
    DiffusionSetup setup = makeSetup(type, perturbLattice, field);
    FlowSolver<2> solver(setup.settings, setup.set);
    const double dt = 0.5 / maxDiagonal(solver, setup.settings);  // half the convexity limit
    FlowSolver<2>::Derivative k;
    FlowSolver<2>::StageInfo info;
    Trace tr;
    auto& rho = solver.state().rho;
    const double c02 = c0 * c0;
    for (int n = 0; n < steps; ++n)
    {
        const double maxBefore = *std::max_element(rho.begin(), rho.end());
        const double minBefore = *std::min_element(rho.begin(), rho.end());
        if (n == 0) tr.amplitude0 = maxBefore - minBefore;
        solver.evaluate(solver.state(), 0.0, k, info);
        double magnitude = 0;
        for (std::size_t i = 0; i < solver.size(); ++i)
        {
            const double p = c02 * (rho[i] - rho0);
            magnitude += std::abs(solver.mass()[i] * p / (rho[i] * rho[i]) * k.drho[i]);
        }
        const double P = info.power[int(Channel::densityDiffusion)];
        tr.worstPower = std::max(tr.worstPower, P);
        tr.worstPowerRatio = std::max(tr.worstPowerRatio, P / magnitude);
        for (std::size_t i = 0; i < solver.size(); ++i) rho[i] += dt * k.drho[i];
        const double maxAfter = *std::max_element(rho.begin(), rho.end());
        const double minAfter = *std::min_element(rho.begin(), rho.end());
        tr.maxIncrease = std::max(tr.maxIncrease, maxAfter - maxBefore);
        tr.minDecrease = std::max(tr.minDecrease, minBefore - minAfter);
        tr.amplitude1 = maxAfter - minAfter;
    }
    std::cout << "  " << type << (perturbLattice ? ", perturbed lattice, " : ", perfect lattice, ") << fieldNames[int(field)]
              << " field, " << steps << " Euler steps of " << dt << " s: worst step max increase " << tr.maxIncrease
              << ", min decrease " << tr.minDecrease << "; range " << tr.amplitude0 << " -> " << tr.amplitude1
              << "; max P_N_diffusion " << tr.worstPower << ", max P/sum|.| " << tr.worstPowerRatio << "\n";
    return tr;
}

// rho ~ 1000 is held to an ulp of 1.1e-13; a convex combination may land a few ulp beyond the old
// extremes by rounding, so "never increases" is checked to 1e-12 absolute (1e-9 of the 1 kg/m^3
// perturbation amplitude).
constexpr double roundOff = 1e-12;

TEST(DensityDiffusion, MolteniColagrossiMaximumPrincipleRandomField)
{
    const Trace tr = integrate("molteniColagrossi", true, Field::random, 20);
    EXPECT_LE(tr.maxIncrease, roundOff);
    EXPECT_LE(tr.minDecrease, roundOff);
    // The field did diffuse (the check is not vacuous): the random field's range shrinks markedly.
    EXPECT_LT(tr.amplitude1, 0.8 * tr.amplitude0);
    // The power is a sum of non-positive pair terms: strictly negative for a non-uniform field.
    EXPECT_LT(tr.worstPower, 0.0) << "P_N_diffusion = " << tr.worstPower;
}

TEST(DensityDiffusion, MolteniColagrossiMaximumPrincipleBump)
{
    const Trace tr = integrate("molteniColagrossi", true, Field::bump, 20);
    EXPECT_LE(tr.maxIncrease, roundOff);
    EXPECT_LE(tr.minDecrease, roundOff);
    EXPECT_LT(tr.amplitude1, tr.amplitude0);
    EXPECT_LT(tr.worstPower, 0.0) << "P_N_diffusion = " << tr.worstPower;
}

TEST(DensityDiffusion, AntuonoFourierModeDecays)
{
    // Perfect lattice, one Fourier mode: see the header. The nonlinearity (V_j = m/rho_j, p/rho) is of
    // relative size 1e-3 and does not move the extremes by more than round-off over 20 steps.
    const Trace tr = integrate("antuono", false, Field::mode, 20);
    EXPECT_LE(tr.maxIncrease, roundOff);
    EXPECT_LE(tr.minDecrease, roundOff);
    EXPECT_LT(tr.amplitude1, tr.amplitude0);
    // A decaying eigenmode: P = lambda |.|^2 < 0.
    EXPECT_LT(tr.worstPower, 0.0);
}

TEST(DensityDiffusion, AntuonoPowerDissipativeOnDisorderedLattice)
{
    // On a perturbed lattice with a bump and with a random field the renormalised correction makes the
    // pair terms of the power of either sign; the total stays dissipative up to the higher-order
    // terms. Allowed: P <= 1e-2 sum_i |m_i p_i/rho_i^2 drho_i| (a net positive power of 1 % of the
    // gross would be a sign the correction dominates the diffusion, which it must not for these fields).
    for (Field f : {Field::bump, Field::random})
    {
        const Trace tr = integrate("antuono", true, f, 5);
        EXPECT_LE(tr.worstPowerRatio, 1e-2) << "field " << int(f) << ": P / sum|.| = " << tr.worstPowerRatio
                                            << ", P = " << tr.worstPower;
        EXPECT_LT(tr.amplitude1, tr.amplitude0) << "field " << int(f);
    }
}

} // namespace
