// The mirror ghosts' wall repulsion (flowSolver.C, wallRepulsionRange): what holds a particle off a
// wall's last fraction of a spacing, where the pressure of its own ghost, at 2d, pushes with
// (p_i + p_g) grad W(2d) -> 0 as d -> 0. Without it particles crossed the walls and were put back by
// the wall fix-up (reflectAtWalls) 489 times in the dam break (doc/robustness.md, "The wall leak").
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

struct Bounce
{
    long fixUps = 0;
    double minHeight = HUGE_VAL;  // the particle's lowest distance to the floor, in dx
    double finalVy = 0;           // relative to the floor
    double maxResidual = 0;       // |dE - Wext - sum W| over the run
    double kineticEnergy = 0;     // (1/2) m v0^2 relative to the floor
    double wallWork = 0;          // the wall channel at the end
    double externalWork = 0;
};

// A lone particle (no fluid neighbour: only its own ghost and the repulsion hold it) thrown at the floor
// of a 0.1 x 0.1 m tank at v0, from 2 dx above it, for 0.02 s; standardSPH (pressure, continuity and
// the artificial viscosity, whose own-ghost pair dissipates into its channel). In the inertial frame
// the tank heaves (2 mm at 5 Hz, floor speed up to 63 mm/s), so the repulsion's work on the moving
// floor must be booked as external work.
Bounce throwAtFloor(double v0, Frame frame, const std::string& law = "quadratic")
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    ParticleSet fluid("fluid");
    fluid.positions().push_back(vector(0.05, 2 * dx, 0));
    fluid.vectorField("U").push_back(vector(0, -v0, 0));
    fluid.scalarField("rho").push_back(rho0);
    fluid.scalarField("m").push_back(rho0 * dx * dx);
    fluid.labelField("id").push_back(0);
    FlowSettings settings =
        makeSettings(tank, presetText("standardSPH", "walls { repulsionLaw " + law + "; }"), rho0, 1e-6, c0, vector(0, -9.81, 0));
    if (frame == Frame::inertial)
    {
        settings.motion.frame = Frame::inertial;
        settings.motion.motion = TankMotion::harmonic(0.002, 2 * M_PI * 5, vector::UnitY(), TankMotion::Kind::harmonicHeave);
    }
    FlowSolver<2> solver(settings, fluid);
    auto energy = [&] {
        const auto e = solver.energies();
        return EnergyState{e.EK, e.EP, e.EC};
    };
    const EnergyState E0 = energy();
    Bounce b;
    b.kineticEnergy = 0.5 * rho0 * dx * dx * std::pow(v0 + solver.wallVelocity(0)[1], 2);
    double t = 0;
    while (t < 0.02 - 1e-12)
    {
        t += solver.step(t, 0.02 - t);
        const double floor = solver.wallOffset(t)[1];
        b.minHeight = std::min(b.minHeight, (solver.state().x[0][1] - floor) / dx);
        b.maxResidual = std::max(b.maxResidual, std::abs(EnergyFunctionObject::residual(energy(), E0, solver.works())));
    }
    b.fixUps = solver.diagnostics().wallReflections;
    b.finalVy = solver.state().u[0][1] - solver.wallVelocity(t)[1];
    b.wallWork = solver.works()[int(Channel::wall)];
    b.externalWork = solver.works()[int(Channel::external)];
    std::cout << "[" << law << ", v0 " << v0 << (frame == Frame::inertial ? ", inertial" : ", tank frame") << "] fix-ups " << b.fixUps
              << ", lowest " << b.minHeight << " dx, final vy " << b.finalVy << ", residual " << b.maxResidual << " of EK "
              << b.kineticEnergy << ", Wwall " << b.wallWork << ", Wext " << b.externalWork << "\n";
    return b;
}

class WallRepulsion : public ::testing::TestWithParam<Frame>
{
};

TEST_P(WallRepulsion, ALoneParticleThrownAtTheFloorBouncesWithoutAFixUp)
{
    // At each law's barrier speed (boundaries/wallRepulsion.H): c0/4 = 2.5 m/s for the linear law,
    // sqrt(2/3) c0/4 = 2.04 m/s for the quadratic one. Without the repulsion this particle crossed the
    // floor and was put back by the fix-up (measured: 1 fix-up in either frame).
  for (const auto& [law, v0] : {std::pair<std::string, double>{"linear", 2.5}, {"quadratic", 2.5 * std::sqrt(2.0 / 3.0)}})
  {
    SCOPED_TRACE(law);
    const Bounce b = throwAtFloor(v0, GetParam(), law);
    EXPECT_EQ(b.fixUps, 0);
    EXPECT_GT(b.minHeight, 0);
    EXPECT_GT(b.finalVy, 0);  // it bounced
    // The budget stays closed: the repulsion's power is booked in the wall channel, the moving floor's
    // share as external work. Left over is RK4's error on the contact, resolved at omega dt = 1 (the
    // wallApproach limit): about (omega dt)^6/144 = 0.7 % of the contact's energy per step, over a
    // few steps; measured 2.8e-3 of the particle's kinetic energy. An unbooked repulsion would leave
    // the energy it holds at the deepest point, over half of it (the particle gets within 0.05 dx of
    // the floor), and an unbooked wall work 2 m v U_w, a tenth of it in the inertial frame.
    EXPECT_LT(b.maxResidual, 0.02 * b.kineticEnergy);
  }
}

// The quadratic law's contact limit follows the depth: a particle at rest 0.24 dx from the floor (0.01 dx
// inside the range) does not hold the step (Omega^2 = 2 k s/r_w: 1/Omega = 1.8 h/c0, over the acoustic
// step), where the linear law's constant stiffness holds it to 1/omega = h/(2 c0).
TEST(WallRepulsionLaw, AParticleJustInsideTheRangeHoldsTheStepOnlyWithTheLinearLaw)
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    auto firstStep = [&](const std::string& walls) {
        ParticleSet fluid("fluid");
        fluid.positions().push_back(vector(0.05, 0.24 * dx, 0));
        fluid.vectorField("U").push_back(vector::Zero());
        fluid.scalarField("rho").push_back(rho0);
        fluid.scalarField("m").push_back(rho0 * dx * dx);
        fluid.labelField("id").push_back(0);
        FlowSolver<2> s(makeSettings(tank, presetText("standardSPH", walls), rho0, 1e-6, c0, vector::Zero()), fluid);
        return s.step(0, 1);
    };
    const double off = firstStep("walls { repulsion off; }"), quadratic = firstStep("walls { repulsionLaw quadratic; }"),
                 linear = firstStep("walls { repulsionLaw linear; }");
    const double h = 2 * dx;
    EXPECT_EQ(quadratic, off);
    EXPECT_LE(linear, h / (2 * c0) * (1 + 1e-12));
    EXPECT_LT(linear, 0.9 * off);
}

INSTANTIATE_TEST_SUITE_P(Frames, WallRepulsion, ::testing::Values(Frame::tank, Frame::inertial),
                         [](const auto& info) { return std::string(info.param == Frame::tank ? "tankFrame" : "inertialFrame"); });

} // namespace
