// Linear momentum conservation of the right-hand side and of the RK4 step, in a fully periodic box.
//
// Every momentum term of the schemes without tensile control is a pair sum of the form
//   m_i du_i/dt = sum_j V_i V_j A_ij gradW_ij,   A_ij = A_ji,  gradW_ij = -gradW_ji:
//   pressure      A_ij = -(p_i + p_j)
//   viscosity     A_ij = rho0 K nu pi_ij                       (pi_ij symmetric)
//   turbulence    A_ij = rho0 K alpha_ij pi_ij                 (alpha_ij a harmonic mean: symmetric)
//   ALE momentum  rho0 V_i V_j (u_j (x) du_j + u_i (x) du_i) . gradW_ij: the bracket is symmetric under
//                 i <-> j and gradW antisymmetric, so this cancels pairwise too.
// So sum_i m_i du_i/dt = 0 pair by pair, and with no body force the total momentum is constant.
//
// deltaALESPH's own preset is excluded: its tensile control uses P_ij = p_j - p_i where p_i < 0, which is
// not symmetric in i, j (P_ji = p_i - p_j or p_i + p_j), so the pressure force no longer cancels pair by
// pair and momentum is not conserved (physics.md 1.2, "Consequence"). It runs here with the plain
// pressure gradient (and freeSurface none, which tensile control would forbid).
#include "solverTestCases.H"
#include "blockParticles.H"
#include "dictionary.H"
#include "flowSolver.H"
#include "sphSchemes.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace sph;

namespace
{


// A uniform random number in [-1, 1) from the (standardised) mt19937 bit stream.
double uniform(std::mt19937& gen) { return 2.0 * (gen() / 4294967296.0) - 1.0; }

struct MomentumCase
{
    std::string name;
    std::string preset;
    std::string overrides;
    int dim;
    bool pressure;  // density perturbed (pressure active) or uniform (only the other terms act)
};

std::ostream& operator<<(std::ostream& os, const MomentumCase& c) { return os << c.name; }

constexpr double rho0 = 1000, c0 = 10, nu = 1e-3, L = 1;

template<int D>
FlowSolver<D> makeSolver(const MomentumCase& c)
{
    const double dx = D == 2 ? L / 20 : L / 10;  // support 4 dx < L/2: a pair sees one periodic image only
    // A fully periodic box filled with the lattice, at rest and at rho0 (no gravity).
    const Tank tank = sph::testing::boxTank(D, dx, vector::Zero(), vector(L, L, D == 3 ? L : 0.0), BoundaryType::periodic);
    ParticleSet set = sph::testing::latticeFluid(tank, tank.min, tank.max, rho0, c0, vector::Zero());

    // Perturbed lattice, a smooth velocity field with a little noise, perturbed density and masses.
    std::mt19937 gen(12345);
    const double twoPi = 2 * M_PI;
    auto& x = set.positions();
    auto& U = set.vectorField("U");
    auto& rho = set.scalarField("rho");
    auto& p = set.scalarField("p");
    auto& m = set.scalarField("m");
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        for (int a = 0; a < D; ++a) x[i][a] += 0.1 * dx * uniform(gen);
        const double X = x[i][0], Y = x[i][1], Z = x[i][2];
        U[i] = 0.5 * vector(std::sin(twoPi * Y) + 0.3 * std::cos(2 * twoPi * X + 1) + 0.2 * std::sin(twoPi * Z),
                            std::cos(twoPi * X) + 0.4 * std::sin(twoPi * (X + Y)) + 0.2 * std::cos(twoPi * Z),
                            D == 3 ? std::sin(twoPi * (X - Y)) : 0.0);
        for (int a = 0; a < D; ++a) U[i][a] += 0.05 * uniform(gen);
        rho[i] = c.pressure ? rho0 * (1 + 0.005 * std::sin(twoPi * X) * std::cos(twoPi * Y) + 0.002 * uniform(gen)) : rho0;
        p[i] = c0 * c0 * (rho[i] - rho0);
        m[i] = rho0 * std::pow(dx, D) * (1 + 0.1 * uniform(gen));
    }

    FlowSettings settings;
    settings.transport = TransportProperties{rho0, nu, c0};
    settings.tank = tank;
    settings.gravity = vector::Zero();
    settings.schemes = SphSchemes::read(Dictionary::parse(sph::testing::presetText(c.preset) + "\n" + c.overrides), dx, D, nu, c0);
    return FlowSolver<D>(settings, set);
}

template<int D>
void checkMomentum(const MomentumCase& c)
{
    using Vec = typename FlowSolver<D>::Vec;
    FlowSolver<D> solver = makeSolver<D>(c);
    const auto& m = solver.mass();
    const std::size_t N = solver.size();

    typename FlowSolver<D>::Derivative k;
    typename FlowSolver<D>::StageInfo info;
    solver.evaluate(solver.state(), 0.0, k, info);
    Vec sum = Vec::Zero();
    double scale = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
        sum += m[i] * k.du[i];
        scale += m[i] * k.du[i].norm();
    }
    ASSERT_GT(scale, 0.0) << "nothing acts: the test would be empty";
    if (c.preset == "deltaALESPH")
    {
        // The ALE momentum term is only tested if the shifting velocity is non-zero.
        double duMax = 0;
        for (const auto& du : solver.shiftingVelocity()) duMax = std::max(duMax, du.norm());
        EXPECT_GT(duMax, 1e-3) << "the shifting velocity vanishes: the ALE term is not exercised";
    }
    // Each particle sums O(100) pair terms, each exact to a few ulp; the per-pair cancellation then
    // leaves O(eps sqrt(N n)) relative to the sum of |m du|, ~1e-14. 1e-12 leaves margin for round-off
    // but catches any non-antisymmetric pair term larger than a millionth of the total.
    EXPECT_LT(sum.norm(), 1e-12 * scale) << "sum m du/dt = " << sum.transpose() << ", sum m |du/dt| = " << scale;
    std::cout << "  " << c.name << ": |sum m du/dt| / sum m|du/dt| = " << sum.norm() / scale;

    // A few RK4 steps: each stage's sum m du/dt vanishes, so the total momentum stays put.
    auto momentum = [&](Vec& P, double& Pscale) {
        P.setZero();
        Pscale = 0;
        for (std::size_t i = 0; i < N; ++i)
        {
            P += m[i] * solver.state().u[i];
            Pscale += m[i] * solver.state().u[i].norm();
        }
    };
    Vec P0, P1;
    double s0, s1;
    momentum(P0, s0);
    double t = 0;
    for (int n = 0; n < 5; ++n) t += solver.step(t, 1.0);
    momentum(P1, s1);
    ASSERT_GT(t, 0.0);
    // The update u + dt k rounds each particle's velocity to an ulp (eps |u|); summed over N particles
    // and 5 steps that is ~ eps sqrt(N) relative to sum m |u|: 1e-12 is round-off with margin.
    std::cout << ", after 5 RK4 steps |P - P0| / sum m|u| = " << (P1 - P0).norm() / s0 << "\n";
    EXPECT_LT((P1 - P0).norm(), 1e-12 * s0) << "P0 = " << P0.transpose() << ", P1 = " << P1.transpose()
                                            << ", sum m|u| = " << s0 << ", t = " << t;
    // The velocity field did change (the test exercises the dynamics, not a frozen state).
    EXPECT_GT(std::abs(s1 - s0), 1e-9 * s0);
}

class MomentumConservation : public ::testing::TestWithParam<MomentumCase>
{
};

TEST_P(MomentumConservation, PairwiseCancellationAndRK4)
{
    const MomentumCase& c = GetParam();
    if (c.dim == 2) checkMomentum<2>(c);
    else checkMomentum<3>(c);
}

const char* aleOverrides = "pressureGradient { type plain; }\nfreeSurface { type none; }\nparticleShifting { Uref 1; }\n";

std::vector<MomentumCase> cases()
{
    std::vector<MomentumCase> v;
    for (int dim : {2, 3})
        for (bool pressure : {true, false})
        {
            const std::string suffix = std::string(dim == 2 ? "2D" : "3D") + (pressure ? "" : "_uniformDensity");
            v.push_back({"standardSPH_" + suffix, "standardSPH", "", dim, pressure});
            v.push_back({"deltaSPH_" + suffix, "deltaSPH", "", dim, pressure});
            v.push_back({"deltaLESSPH_" + suffix, "deltaLESSPH", "", dim, pressure});
            v.push_back({"deltaALESPH_plainPressure_" + suffix, "deltaALESPH", aleOverrides, dim, pressure});
        }
    return v;
}

INSTANTIATE_TEST_SUITE_P(Schemes, MomentumConservation, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<MomentumCase>& info) { return info.param.name; });

// The control: deltaALESPH with its tensile control (and the Marrone detection it needs; the periodic box
// has no free surface, so the control is active wherever p_i < 0). P_ij = p_j - p_i for p_i < 0 is not
// symmetric, and the right-hand side's momentum sum is then far from round-off: this is why that scheme
// is left out above, and it shows the check above can fail.
TEST(MomentumConservationControl, TensileControlBreaksPairwiseCancellation)
{
    const MomentumCase c{"deltaALESPH_tensileControl_2D", "deltaALESPH", "particleShifting { Uref 1; }\n", 2, true};
    FlowSolver<2> solver = makeSolver<2>(c);
    ASSERT_TRUE(solver.settings().schemes.pressureGradient.tensileControl());
    FlowSolver<2>::Derivative k;
    FlowSolver<2>::StageInfo info;
    solver.evaluate(solver.state(), 0.0, k, info);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double scale = 0;
    int negative = 0;
    for (std::size_t i = 0; i < solver.size(); ++i)
    {
        sum += solver.mass()[i] * k.du[i];
        scale += solver.mass()[i] * k.du[i].norm();
        negative += solver.state().rho[i] < rho0;
    }
    ASSERT_GT(negative, 0) << "no negative pressure: the control would not act";
    std::cout << "  " << c.name << ": |sum m du/dt| / sum m|du/dt| = " << sum.norm() / scale << "\n";
    // Many orders of magnitude above the 1e-12 round-off bound of the conserving schemes.
    EXPECT_GT(sum.norm(), 1e-6 * scale);
}

} // namespace
