// The particle repulsion (terms/particleRepulsion.H): a central pair force from the potential
// mu k s^2 (law linear) or 2/3 mu k s^3 / R (law quadratic, deltaALESPH's), s = R - r, between fluid
// particles closer than R, the term that holds deltaALESPH's surface pairs apart where every grad W
// force fades (doc/robustness.md, "The particle repulsion", "The quadratic law").
#include "energyFunctionObject.H"
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{

using namespace sph;
using namespace sph::testing;

constexpr double rho0 = 1000, c0 = 10, dx = 0.005;
const std::string spring = "particleRepulsion { type spring; law linear; range 0.5; frequency 1; pairs all; }";
const std::string quadraticSpring = "particleRepulsion { type spring; law quadratic; range 0.5; frequency 1; pairs all; }";

// Two particles in the middle of a 0.2 x 0.2 m tank (their ghosts beyond the kernel's support), at
// x0 -+ d/2 along the unit vector e, with masses m1 and m2, velocities -+ v e; no gravity.
FlowSolver<2> pairOf(const std::string& overrides, double d, const vector& e, double m1, double m2, double v = 0)
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.2, 0.2, 0), BoundaryType::wall);
    ParticleSet fluid("fluid");
    const vector x0(0.1, 0.1, 0);
    fluid.positions() = {x0 - 0.5 * d * e, x0 + 0.5 * d * e};
    fluid.vectorField("U") = {v * e, -v * e};
    fluid.scalarField("rho") = {rho0, rho0};
    fluid.scalarField("m") = {m1, m2};
    fluid.labelField("id") = {0, 1};
    return FlowSolver<2>(makeSettings(tank, presetText("standardSPH", overrides), rho0, 1e-6, c0, vector::Zero()), fluid);
}

// The accelerations of the two particles with the term minus those without it: the term's own.
struct PairForce
{
    Eigen::Vector2d a1, a2;
};
PairForce repulsionOf(double d, const vector& e, double m1, double m2, const std::string& law = spring)
{
    auto du = [&](const std::string& overrides) {
        FlowSolver<2> s = pairOf(overrides, d, e, m1, m2);
        FlowSolver<2>::Derivative out;
        FlowSolver<2>::StageInfo info;
        s.evaluate(s.state(), 0, out, info);
        return out.du;
    };
    const auto with = du(law), without = du("");
    return PairForce{with[0] - without[0], with[1] - without[1]};
}

TEST(ParticleRepulsion, APairCloserThanItsRangeIsPushedApartAlongItsLineWithEqualAndOppositeForces)
{
    const Eigen::Vector2d e = Eigen::Vector2d(3, 4).normalized();  // a line along no axis
    const double m1 = rho0 * dx * dx, m2 = 1.7 * m1, r = 0.3 * dx, R = 0.5 * dx;
    const PairForce f = repulsionOf(r, vector(e[0], e[1], 0), m1, m2);
    // Particle 1 sits at -e from particle 2: pushed along -e, particle 2 along +e.
    EXPECT_LT(f.a1.dot(e), 0);
    EXPECT_GT(f.a2.dot(e), 0);
    // Along the line: the part across it is round-off of the a 1e2 m/s^2 force (1e-12 relative).
    const Eigen::Vector2d across(-e[1], e[0]);
    EXPECT_LT(std::abs(f.a1.dot(across)), 1e-12 * f.a1.norm());
    EXPECT_LT(std::abs(f.a2.dot(across)), 1e-12 * f.a2.norm());
    // Equal and opposite forces: m1 a1 = -m2 a2 (to round-off of the subtraction of the other terms).
    EXPECT_LT((m1 * f.a1 + m2 * f.a2).norm(), 1e-10 * (m1 * f.a1).norm());
    // The law: |F| = 2 mu k (R - r), mu = m1 m2/(m1 + m2), k = (c0/h)^2 at frequency 1.
    const double k = std::pow(c0 / (2 * dx), 2), mu = m1 * m2 / (m1 + m2);
    EXPECT_NEAR((m1 * f.a1).norm(), 2 * mu * k * (R - r), 1e-9 * 2 * mu * k * (R - r));
}

// The quadratic law: the same line and symmetry, |F| = 2 mu k (R - r)^2 / R, which is the linear
// law's at r = 0 and weaker everywhere else; and each law's force is minus the slope of its potential.
TEST(ParticleRepulsion, TheQuadraticLawPushesWithTheSquareOfTheDepthAndIsTheSlopeOfItsPotential)
{
    const Eigen::Vector2d e = Eigen::Vector2d(3, 4).normalized();
    const double m1 = rho0 * dx * dx, m2 = 1.7 * m1, R = 0.5 * dx;
    const double k = std::pow(c0 / (2 * dx), 2), mu = m1 * m2 / (m1 + m2);
    for (const double r : {0.1 * dx, 0.3 * dx, 0.45 * dx})
    {
        const PairForce f = repulsionOf(r, vector(e[0], e[1], 0), m1, m2, quadraticSpring);
        EXPECT_LT(f.a1.dot(e), 0);
        EXPECT_LT((m1 * f.a1 + m2 * f.a2).norm(), 1e-10 * (m1 * f.a1).norm());
        const double expected = 2 * mu * k * (R - r) * (R - r) / R;
        EXPECT_NEAR((m1 * f.a1).norm(), expected, 1e-9 * expected) << "r = " << r / dx << " dx";
        // Weaker than the linear law inside the range (by the factor (R - r)/R).
        EXPECT_LT((m1 * f.a1).norm(), 2 * mu * k * (R - r));
    }
    // -dPhi/dr by a central difference equals the law's force, for both laws: WN_repulsion books the
    // work of a potential force, so a law and its potential that disagree would leave the budget open.
    // The difference's error is d^2/(3 s^2) relative for the cubic potential (1.3e-8 at the smallest
    // depth s = 0.05 dx with d = 1e-5 dx; 0 for the linear law's quadratic one): bound 1e-6.
    ParticleRepulsion t;
    t.on = true;
    t.rangeByDx = 0.5;
    t.frequency = 1;
    for (const auto law : {ParticleRepulsion::Law::linear, ParticleRepulsion::Law::quadratic})
    {
        t.law = law;
        const ParticleRepulsionLaw<2> L(t, dx, 2 * dx, c0, 1, 0.5);
        for (const double r : {0.1 * dx, 0.3 * dx, 0.45 * dx})
        {
            const double d = 1e-5 * dx;
            const double slope = (L.potential(r + d, m1, m2) - L.potential(r - d, m1, m2)) / (2 * d);
            const Eigen::Vector2d a = L.acceleration(Eigen::Vector2d(r, 0), r * r, m1, m2);
            EXPECT_NEAR(m1 * a[0], -slope, 1e-6 * std::abs(slope));
        }
        EXPECT_EQ(L.potential(R, m1, m2), 0.0);
    }
}

// The contact limit follows the depth for the quadratic law: a pair at rest just inside the range
// (0.69 dx of 0.7) does not hold the step, where the linear law's constant stiffness holds it to
// 1/sqrt(2k) = h/(sqrt(2) c0), under the acoustic step h/c0.
TEST(ParticleRepulsion, AQuadraticPairThatGrazesTheRangeDoesNotHoldTheStep)
{
    const vector e(1, 0, 0);
    const double m = rho0 * dx * dx, h = 2 * dx;
    auto firstStep = [&](const std::string& overrides) {
        FlowSolver<2> s = pairOf(overrides, 0.69 * dx, e, m, m);
        return s.step(0, 1);
    };
    const double without = firstStep(""),
                 linear = firstStep("particleRepulsion { type spring; law linear; range 0.7; frequency 1; }"),
                 quadratic = firstStep("particleRepulsion { type spring; law quadratic; range 0.7; frequency 1; }");
    EXPECT_EQ(quadratic, without);
    EXPECT_LE(linear, h / (std::sqrt(2.0) * c0) * (1 + 1e-12));
    EXPECT_LT(linear, 0.9 * without);
}

TEST(ParticleRepulsion, IsExactlyZeroBeyondItsRange)
{
    // At 0.51 dx (range 0.5 dx) the accelerations are bit for bit those without the term.
    const vector e(1, 0, 0);
    const PairForce f = repulsionOf(0.51 * dx, e, rho0 * dx * dx, rho0 * dx * dx);
    EXPECT_EQ(f.a1, Eigen::Vector2d::Zero());
    EXPECT_EQ(f.a2, Eigen::Vector2d::Zero());
    // And it is continuous at the range: just inside, the force is R - r small.
    const PairForce g = repulsionOf(0.4999 * dx, e, rho0 * dx * dx, rho0 * dx * dx);
    EXPECT_GT(g.a2[0], 0);
    EXPECT_LT(g.a2[0], std::pow(c0 / (2 * dx), 2) * 1e-4 * dx * (1 + 1e-6));
}

// A deltaALESPH tank at rest on a lattice (every pair at dx or more): with the term off, the preset's
// (quadratic, 0.7 dx) or the linear law at 0.5 dx, the run is the same bit for bit, step count and works
// included; the term costs nothing where it does not act.
TEST(ParticleRepulsion, OnALatticeBeyondItsRangeOrSwitchedOffTheRunIsBitForBitTheSame)
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    const vector g(0, -9.81, 0);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.1, 0.05, 0), rho0, c0, g);
    auto run = [&](const std::string& overrides) {
        FlowSolver<2> s(makeSettings(tank, presetText("deltaALESPH", "particleShifting { Uref 1; } " + overrides), rho0, 1e-6, c0, g),
                        fluid);
        double t = 0;
        for (int n = 0; n < 30; ++n) t += s.step(t, 1);
        return std::make_pair(s.state(), s.works());
    };
    const auto absent = run("particleRepulsion { type none; }"), preset = run(""),
               on = run("particleRepulsion { type spring; law linear; range 0.5; frequency 1; pairs all; }");
    for (const auto* r : {&preset, &on})
    {
        EXPECT_EQ(r->first.x, absent.first.x);
        EXPECT_EQ(r->first.u, absent.first.u);
        EXPECT_EQ(r->first.rho, absent.first.rho);
        EXPECT_TRUE(r->second == absent.second);
    }
}

// Two lone particles thrown at each other at 1 m/s each (closing at 2 m/s, under the barrier's
// sqrt(2) omega R = 3.5 m/s): the repulsion stops them and sends them back. The budget closes with its
// channel, momentum is kept, and while the pair is in the range the step is at most 1/Omega.
void collidingPair(const std::string& law, bool quadratic)
{
    const vector e(1, 0, 0);
    const double m = rho0 * dx * dx, v = 1;
    FlowSolver<2> s = pairOf(law, 1.5 * dx, e, m, m, v);
    auto energy = [&] {
        const auto E = s.energies();
        return EnergyState{E.EK, E.EP, E.EC};
    };
    const EnergyState E0 = energy();
    const double EK0 = m * v * v;
    const double k = std::pow(c0 / (2 * dx), 2), R = 0.5 * dx;
    // The contact's stiffness at the step's start: 2k (linear), 4 k (R - r)/R (quadratic).
    auto Omega = [&](double r) { return std::sqrt(quadratic ? 4 * k * (R - r) / R : 2 * k); };
    double t = 0, maxResidual = 0, maxRepulsionWork = 0, nearest = HUGE_VAL;
    long stepsInRange = 0, stepsOverLimit = 0;
    const double endTime = 0.006;  // the pair meets at about 0.0025 s and is apart again by 0.004 s
    while (t < endTime - 1e-12)
    {
        const double r = (s.state().x[1] - s.state().x[0]).norm();
        t += s.step(t, endTime - t);
        nearest = std::min(nearest, r);
        if (r < R)
        {
            ++stepsInRange;
            if (s.lastDeltaT() > (1 / Omega(r)) * (1 + 1e-9)) ++stepsOverLimit;
        }
        maxResidual = std::max(maxResidual, std::abs(EnergyFunctionObject::residual(energy(), E0, s.works())));
        maxRepulsionWork = std::max(maxRepulsionWork, std::abs(s.works()[int(Channel::repulsion)]));
    }
    const Eigen::Vector2d momentum = m * (s.state().u[0] + s.state().u[1]);
    std::cout << "nearest " << nearest / dx << " dx, steps in range " << stepsInRange << ", residual " << maxResidual / EK0
              << " of EK0, max |W_repulsion| " << maxRepulsionWork / EK0 << " of EK0, final u " << s.state().u[0].transpose()
              << ", momentum " << momentum.transpose() << "\n";
    EXPECT_GE(stepsInRange, 2);            // it acted (the contact lasts about pi/Omega: 3 steps)
    EXPECT_GT(nearest, 0.1 * dx);          // and held them apart
    EXPECT_LT(s.state().u[0][0], 0);       // bounced
    EXPECT_EQ(stepsOverLimit, 0);          // the contact is resolved: dt <= 1/Omega in the range
    // Momentum: the pair forces are antisymmetric; the sum is round-off of m v (1e-12 relative).
    EXPECT_LT(momentum.norm(), 1e-12 * m * v);
    // The repulsion held most of the kinetic energy at the deepest point: an unbooked repulsion would
    // leave a residual of that size.
    EXPECT_GT(maxRepulsionWork, 0.3 * EK0);
    // Booked, the residual is RK4's error on the contact at Omega dt <= 1 (a few steps in the range):
    // (Omega dt)^6/144 ~ 0.7 % of the contact's energy per step at most, as the wall repulsion's
    // (testWallRepulsion.C); bound 2 % of the kinetic energy.
    EXPECT_LT(maxResidual, 0.02 * EK0);
}

TEST(ParticleRepulsion, ACollidingPairBouncesAndTheBudgetClosesWithItsChannel)
{
    collidingPair(spring, false);
}

TEST(ParticleRepulsion, ACollidingPairBouncesOffTheQuadraticLawAndTheBudgetClosesWithItsChannel)
{
    // Its barrier 2/3 mu k R^2 stops a closing speed of sqrt(4/3) omega R = 2.9 m/s, over the 2 m/s.
    collidingPair(quadraticSpring, true);
}

// pairs nearSurface acts only where either particle is a surface or band particle: two interior
// particles of a deltaALESPH tank at rest brought to 0.3 dx feel it with `pairs all` and not with
// `pairs nearSurface`, where the right-hand side is bit for bit the one without the term.
TEST(ParticleRepulsion, NearSurfacePairsLeaveTheInteriorAlone)
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    const vector g(0, -9.81, 0);
    ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.1, 0.06, 0), rho0, c0, g);
    // The particle nearest (0.05, 0.0125), 9 dx under the surface, and its right-hand neighbour.
    auto nearest = [&](const vector& x) {
        std::size_t best = 0;
        for (std::size_t k = 0; k < fluid.size(); ++k)
            if ((fluid.positions()[k] - x).norm() < (fluid.positions()[best] - x).norm()) best = k;
        return best;
    };
    const std::size_t i = nearest(vector(0.05, 0.0125, 0)), j = nearest(fluid.positions()[i] + vector(dx, 0, 0));
    ASSERT_NEAR((fluid.positions()[j] - fluid.positions()[i]).norm(), dx, 1e-9);
    fluid.positions()[i] = fluid.positions()[j] - vector(0.3 * dx, 0, 0);
    auto du = [&](const std::string& overrides, std::vector<SurfaceFlag>* flags = nullptr) {
        FlowSolver<2> s(makeSettings(tank, presetText("deltaALESPH", "particleShifting { Uref 1; } " + overrides), rho0, 1e-6, c0, g),
                        fluid);
        FlowSolver<2>::Derivative out;
        FlowSolver<2>::StageInfo info;
        s.evaluate(s.state(), 0, out, info);
        if (flags) *flags = s.surfaceFlags();
        return out.du;
    };
    std::vector<SurfaceFlag> flags;
    const auto none = du("particleRepulsion { type none; }", &flags);
    ASSERT_EQ(flags[i], SurfaceFlag::interior);  // the premise: both interior
    ASSERT_EQ(flags[j], SurfaceFlag::interior);
    const auto nearSurface = du("particleRepulsion { type spring; pairs nearSurface; }");
    const auto all = du("particleRepulsion { type spring; pairs all; }");
    EXPECT_EQ(nearSurface, none);
    EXPECT_LT((all[i] - none[i])[0], 0);  // i, on j's left, pushed left
    EXPECT_GT((all[j] - none[j])[0], 0);
}

TEST(ParticleRepulsion, BadKeywordsAreErrorsNamingThem)
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    auto message = [&](const std::string& preset, const std::string& overrides) {
        try
        {
            makeSettings(tank, presetText(preset, overrides), rho0, 1e-6, c0, vector::Zero());
        }
        catch (const IOError& e)
        {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("standardSPH", "particleRepulsion { type spring; range 1.2; }").find("range"), std::string::npos);
    EXPECT_NE(message("standardSPH", "particleRepulsion { type spring; frequency -1; }").find("frequency"), std::string::npos);
    EXPECT_NE(message("standardSPH", "particleRepulsion { type spring; pairs some; }").find("pairs"), std::string::npos);
    EXPECT_NE(message("standardSPH", "particleRepulsion { type spring; rnage 0.5; }").find("rnage"), std::string::npos);
    EXPECT_NE(message("standardSPH", "particleRepulsion { type spring; law cubic; }").find("law"), std::string::npos);
    // nearSurface needs the free-surface flags standardSPH does not compute.
    EXPECT_NE(message("standardSPH", "particleRepulsion { type spring; pairs nearSurface; }").find("freeSurface"), std::string::npos);
    EXPECT_EQ(message("standardSPH", "particleRepulsion { type spring; }"), "accepted");
    EXPECT_EQ(message("deltaALESPH", "particleShifting { Uref 1; } particleRepulsion { type spring; }"), "accepted");
}

} // namespace

// The springs kept off the shifting (`conservative yes`, the default): a pair at rest at 0.3 dx, inside
// a 0.5 dx range, with the full shifting on (no free-surface treatment, so the lone pair's shifting
// pushes each particle straight away from the other, along its contact force). The spring's energy
// Phi(0.3 dx) must all come back as the pair's kinetic energy: W_repulsion = Phi0 once they are apart.
// With `conservative no` the shifting carries them apart too, and the part of Phi it lets go is no
// force's work: W_repulsion falls short of Phi0 (the flagship's 14 % loss, doc/robustness.md).
TEST(ParticleRepulsion, KeptOffTheShiftingItsWorkIsTheEnergyItsSpringsHeld)
{
    const double m = rho0 * dx * dx, d = 0.3 * dx;
    auto run = [&](const std::string& conservative) {
        const vector e(1, 0, 0);
        const std::string overrides = "particleShifting { Uref 1; } freeSurface { type none; } pressureGradient { type plain; }"
                                      " particleRepulsion { type spring; law quadratic; range 0.5; frequency 1; conservative " +
                                      conservative + "; }";
        const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.2, 0.2, 0), BoundaryType::wall);
        ParticleSet fluid("fluid");
        const vector x0(0.1, 0.1, 0);
        fluid.positions() = {x0 - 0.5 * d * e, x0 + 0.5 * d * e};
        fluid.vectorField("U") = {vector::Zero(), vector::Zero()};
        fluid.scalarField("rho") = {rho0, rho0};
        fluid.scalarField("m") = {m, m};
        fluid.labelField("id") = {0, 1};
        FlowSolver<2> s(makeSettings(tank, presetText("deltaALESPH", overrides), rho0, 1e-6, c0, vector::Zero()), fluid);
        double t = 0;
        while (t < 0.002 - 1e-12) t += s.step(t, 0.002 - t);
        const double r = (s.state().x[1] - s.state().x[0]).norm();
        EXPECT_GT(r, 0.5 * dx) << conservative;  // apart: the spring holds nothing at the end
        return s.works()[int(Channel::repulsion)];
    };
    const ParticleRepulsionLaw<2> law(ParticleRepulsion::read(Dictionary::parse(
                                          "type spring; law quadratic; range 0.5; frequency 1;", "<particleRepulsion>")),
                                      dx, 2 * dx, c0, 1, 0.5);
    const double Phi0 = law.potential(d, m, m);
    const double kept = run("yes"), relaxed = run("no");
    std::cout << "Phi0 " << Phi0 << ", W_repulsion kept off the shifting " << kept << ", relaxed by it " << relaxed << "\n";
    // 1 %: RK4's error on the contact (the colliding pair's bound, above, is 2 % of a larger energy).
    EXPECT_NEAR(kept / Phi0, 1.0, 0.01);
    // Measured: kept 1.002 Phi0, relaxed 0.196 Phi0 (the shifting let 80 % of the spring go).
    EXPECT_LT(relaxed / Phi0, 0.9);
}
