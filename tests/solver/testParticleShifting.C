// The delta-plus shifting velocity on a disordered periodic lattice (freeSurface none, Uref = 1):
//   du_i = -Uref l sum_j [1 + R (W_ij/W(dx))^n] gradW_ij V_j,  l = 2h,  clipped to |du| <= 0.5 Uref.
// 1. The solver's shiftingVelocity() is that law, recomputed here by brute force over the periodic images.
// 2. |du| <= 0.5 Uref everywhere; on a strongly disordered lattice (0.45 dx) the raw law exceeds it and the
//    limiter is engaged (so the bound is not vacuous; at 0.1 dx the law stays below it).
// 3. Moving the particles by x += dt_s du repeatedly orders the lattice: the disorder indicators
//    (the RMS of h |sum_j gradW_ij V_j|, zero on a perfect lattice, and the RMS deviation of the
//    nearest-neighbour distance from dx) decrease.
// The pseudo-step dt_s = 0.1 dx / Uref: with the limiter a particle moves at most 0.05 dx per iteration,
// i.e. dt_s Uref = 0.05 h, the displacement the delta-plus law gives for CFL Ma = 0.05 (Sun et al. 2017's
// delta r = CFL Ma (2h)^2 ... with the group's CFL ~ 1 and Ma ~ 0.05-0.1): a realistic, stable relaxation step.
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

constexpr double rho0 = 1000, c0 = 10, L = 1, Uref = 1;

template<int D>
struct ShiftCase
{
    using Vec = Eigen::Matrix<double, D, 1>;
    double dx;
    FlowSettings settings;
    ParticleSet set;

    ShiftCase(double spacing, double perturbation) : dx(spacing)
    {
        // A fully periodic box filled with the lattice, at rest and at rho0 (no gravity).
        const Tank tank = sph::testing::boxTank(D, dx, vector::Zero(), vector(L, L, D == 3 ? L : 0.0), BoundaryType::periodic);
        set = sph::testing::latticeFluid(tank, tank.min, tank.max, rho0, c0, vector::Zero());
        std::mt19937 gen(777);
        for (auto& x : set.positions())
            for (int a = 0; a < D; ++a) x[a] += perturbation * dx * uniform(gen);
        settings.transport = TransportProperties{rho0, 1e-6, c0};
        settings.tank = tank;
        const std::string text = sph::testing::presetText("deltaSPH") + "\nparticleShifting { type deltaPlus; Uref 1; }\n";
        settings.schemes = SphSchemes::read(Dictionary::parse(text), dx, D, settings.transport.nu, c0);
    }
};

template<class Vec>
Vec minimumImage(Vec r)
{
    for (int a = 0; a < r.size(); ++a) r[a] -= L * std::round(r[a] / L);
    return r;
}

template<int D>
struct Indicators
{
    double gradientSum = 0, nearestNeighbour = 0;
};

// Disorder indicators of a state, by brute force over the minimum images.
template<int D>
Indicators<D> disorder(const FlowSolver<D>& solver, double dx)
{
    using Vec = typename FlowSolver<D>::Vec;
    const auto& sc = solver.settings().schemes;
    const Kernel kernel(sc.kernel, D, sc.h);
    const auto& s = solver.state();
    const std::size_t N = solver.size();
    Indicators<D> ind;
    for (std::size_t i = 0; i < N; ++i)
    {
        Vec g = Vec::Zero();
        double nn = HUGE_VAL;
        for (std::size_t j = 0; j < N; ++j)
        {
            if (j == i) continue;
            const Vec r = minimumImage<Vec>(s.x[i] - s.x[j]);
            const double d = r.norm();
            nn = std::min(nn, d);
            g += kernel.F(d) * r * solver.mass()[j] / s.rho[j];
        }
        ind.gradientSum += (sc.h * g).squaredNorm();
        ind.nearestNeighbour += (nn - dx) * (nn - dx) / (dx * dx);
    }
    ind.gradientSum = std::sqrt(ind.gradientSum / N);
    ind.nearestNeighbour = std::sqrt(ind.nearestNeighbour / N);
    return ind;
}

// `perturbation`: the lattice disorder in units of dx; `limiterEngaged`: whether the raw law must exceed
// 0.5 Uref somewhere (so that the limiter is tested), else the relaxation itself is checked.
template<int D>
void checkShifting(double dx, int iterations, double perturbation, bool limiterEngaged)
{
    using Vec = typename FlowSolver<D>::Vec;
    ShiftCase<D> c(dx, perturbation);
    FlowSolver<D> solver(c.settings, c.set);
    const auto& sc = solver.settings().schemes;
    const auto& law = sc.particleShifting;
    ASSERT_DOUBLE_EQ(law.Uref, Uref);
    ASSERT_DOUBLE_EQ(law.l, 4 * dx);  // l_s = shiftingLengthScale h = 2 (2 dx), the preset's
    const Kernel kernel(sc.kernel, D, sc.h);
    const double invWdx = 1 / kernel.W(dx);
    const double dtShift = 0.1 * dx / Uref;
    const std::size_t N = solver.size();

    typename FlowSolver<D>::Derivative k;
    typename FlowSolver<D>::StageInfo info;
    const Indicators<D> first = disorder<D>(solver, dx);
    Indicators<D> last = first;
    int clipped = 0;
    double duMax = 0;
    for (int it = 0; it < iterations; ++it)
    {
        solver.evaluate(solver.state(), 0.0, k, info);
        const auto& du = solver.shiftingVelocity();
        ASSERT_EQ(du.size(), N);
        auto& s = solver.state();
        for (std::size_t i = 0; i < N; ++i)
        {
            // 0.5 Uref, with round-off of the rescaling du *= maxDu/|du| (a few ulp).
            ASSERT_LE(du[i].norm(), 0.5 * Uref * (1 + 1e-12)) << "particle " << i << " iteration " << it;
            if (it == 0) duMax = std::max(duMax, du[i].norm());
            if (it == 0)
            {
                Vec raw = Vec::Zero();
                for (std::size_t j = 0; j < N; ++j)
                {
                    if (j == i) continue;
                    const Vec r = minimumImage<Vec>(s.x[i] - s.x[j]);
                    const double d = r.norm();
                    raw += (1 + law.R * std::pow(kernel.W(d) * invWdx, law.n)) * kernel.F(d) * r * solver.mass()[j] / s.rho[j];
                }
                raw *= -Uref * law.l;
                Vec expected = raw;
                if (raw.norm() > 0.5 * Uref) { expected *= 0.5 * Uref / raw.norm(); ++clipped; }
                // Same sum in another order (and through the images): round-off ~1e-15 of the O(1) terms.
                EXPECT_LT((du[i] - expected).norm(), 1e-10 * Uref) << "particle " << i << ": solver " << du[i].transpose()
                                                                 << ", law " << expected.transpose();
            }
            // dx/dt of the derivative is u + du with u = 0.
            EXPECT_EQ((k.dx[i] - du[i]).norm(), 0.0);
        }
        for (std::size_t i = 0; i < N; ++i)
        {
            s.x[i] += dtShift * du[i];
            for (int a = 0; a < D; ++a) s.x[i][a] -= L * std::floor(s.x[i][a] / L);
        }
        const Indicators<D> now = disorder<D>(solver, dx);
        // Each iteration orders the lattice a little more (a gradient-descent-like relaxation).
        EXPECT_LT(now.gradientSum, last.gradientSum) << "iteration " << it;
        last = now;
    }
    std::cout << "  [" << D << "D, disorder " << perturbation << " dx] RMS h|sum gradW V| " << first.gradientSum << " -> "
              << last.gradientSum << ", RMS nearest-neighbour deviation " << first.nearestNeighbour << " -> "
              << last.nearestNeighbour << " (dx) in " << iterations << " iterations; first iteration: max |du| = "
              << duMax / Uref << " Uref, " << clipped << " of " << N << " clipped\n";
    if (limiterEngaged)
    {
        // The raw law exceeded 0.5 Uref for some particles (so the bound above is tested), and the
        // clipped ones sit exactly on it.
        EXPECT_GT(clipped, 0);
        EXPECT_NEAR(duMax, 0.5 * Uref, 1e-12);
        return;
    }
    // After the iterations the gradient-sum disorder has at least halved and the nearest-neighbour
    // spread shrunk (this one is not monotone step by step: nearest neighbours switch).
    EXPECT_LT(last.gradientSum, 0.5 * first.gradientSum);
    EXPECT_LT(last.nearestNeighbour, 0.8 * first.nearestNeighbour);
}

// 0.1 dx disorder: the raw law stays below the limit (|du| ~ 0.1-0.2 Uref); the relaxation is checked.
TEST(ParticleShifting, OrdersADisorderedLattice2D) { checkShifting<2>(L / 25, 30, 0.1, false); }

TEST(ParticleShifting, OrdersADisorderedLattice3D) { checkShifting<3>(L / 12, 15, 0.1, false); }

// 0.45 dx disorder: close pairs push the raw law beyond 0.5 Uref; the limiter caps it (one iteration).
TEST(ParticleShifting, LimiterCapsAtHalfUref2D) { checkShifting<2>(L / 25, 1, 0.45, true); }

TEST(ParticleShifting, LimiterCapsAtHalfUref3D) { checkShifting<3>(L / 12, 1, 0.45, true); }

} // namespace
