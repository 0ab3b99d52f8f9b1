// Smooth analytic flows, both production presets side by side: the periodic decaying Taylor-Green
// vortex, u = -U cos(kx) sin(ky), v = U sin(kx) cos(ky), p = -rho0 U^2/4 (cos 2kx + cos 2ky), whose
// kinetic energy decays as exp(-4 nu k^2 t) (Taylor & Green 1937), at Re = 100, 100 particles a
// wavelength.
#include "energyFunctionObject.H"
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{

using namespace sph;
using namespace sph::testing;

constexpr double rho0 = 1000, U = 1, L = 1, Re = 100, nu = U * L / Re;

struct VortexRun
{
    double rateError = 0;      // (measured - exact) / exact decay rate of E_K
    double repulsionShare = 0; // -W_repulsion / E_K(0)
    double residual = 0;       // |budget residual| / E_K(0)
    double earlyRateError = 0; // the same for the rate over t = 0 .. 0.05 s
};

// n x n particles in the periodic unit square, c0 = 10 U, to t = 0.2 (E_K falls to 73 %); the rate is
// fitted between t = 0.05 (after the start's acoustic transient) and the end.
VortexRun vortex(const std::string& preset, const std::string& overrides, int n, double pBackground, double endTime = 0.2)
{
    const double dx = L / n, c0 = 10 * U, k = 2 * M_PI / L, fitStart = 0.05;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(L, L, 0), BoundaryType::periodic);
    ParticleSet set = latticeFluid(tank, tank.min, tank.max, rho0, c0, vector::Zero());
    auto& x = set.positions();
    auto& u = set.vectorField("U");
    auto& rho = set.scalarField("rho");
    auto& p = set.scalarField("p");
    auto& m = set.scalarField("m");
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        const double X = x[i][0], Y = x[i][1];
        u[i] = U * vector(-std::cos(k * X) * std::sin(k * Y), std::sin(k * X) * std::cos(k * Y), 0);
        p[i] = -rho0 * U * U / 4 * (std::cos(2 * k * X) + std::cos(2 * k * Y));
        rho[i] = rho0 + p[i] / (c0 * c0);
        m[i] = rho[i] * dx * dx;  // the lattice's volume dx^2 at the pressure's density
    }
    FlowSettings settings = makeSettings(tank, presetText(preset, overrides), rho0, nu, c0, vector::Zero());
    settings.transport.pBackground = pBackground;
    FlowSolver<2> solver(settings, set);
    auto EK = [&] { return solver.energies().EK; };
    auto energy = [&] {
        const auto e = solver.energies();
        return EnergyState{e.EK, e.EP, e.EC};
    };
    const EnergyState E0 = energy();
    double t = 0, EKfit = 0;
    bool fitting = false;
    while (t < endTime - 1e-12)
    {
        const double next = !fitting ? fitStart : endTime;
        t += solver.step(t, next - t);
        if (!fitting && t >= fitStart - 1e-12)
        {
            fitting = true;
            EKfit = EK();
        }
    }
    const double exactRate = 4 * nu * k * k;
    const double rate = -std::log(EK() / EKfit) / (endTime - fitStart);
    VortexRun r;
    r.rateError = (rate - exactRate) / exactRate;
    r.earlyRateError = (-std::log(EKfit / E0.EK) / fitStart - exactRate) / exactRate;
    r.repulsionShare = -solver.works()[int(Channel::repulsion)] / E0.EK;
    r.residual = std::abs(EnergyFunctionObject::residual(energy(), E0, solver.works())) / E0.EK;
    std::cout << preset << " " << overrides << ", " << n << " x " << n << " (p_b " << pBackground << " Pa): decay rate " << rate << " 1/s (exact " << exactRate
              << ", error " << 100 * r.rateError << " %; over the first " << fitStart << " s " << 100 * r.earlyRateError << " %), particle repulsion's work " << 100 * r.repulsionShare
              << " % of E_K(0), residual " << r.residual << " of E_K(0)\n";
    return r;
}

} // namespace

// The vortex's budget closes, with and without a background pressure (transportProperties pBackground,
// which enters the pressure, the ghosts and the compressible energy e(rho)): to 1e-5 of E_K(0), RK4 at
// CFL 1 on a smooth flow (measured 7e-8 at p_b = 0 and 1000 Pa). A p_b left out of e(rho) would leave
// the work p_b dV of the compressions unbooked.
// The decay rate, fitted between t = 0.05 and 0.2 s, is not yet within the 1 % issue 27 asks:
// measured +25 % (deltaSPH) and +66 % (deltaALESPH) at p_b = 0, +46 % and +73 % at 1000 Pa; the
// lattice disorders at the stagnation points and E_C grows from 0.1 % to 2.7 % of E_K(0) after
// t = 0.1 s (doc/validation.md, "The Taylor-Green vortex"). Over the first 0.05 s, before that,
// deltaSPH's rate is 3.9 % fast at p_b = 0 and 5.9 % at 1000 Pa: bounded here at 8 %, so that a change
// that made the smooth start worse is caught.
TEST(SmoothFlows, TaylorGreenVortexBudgetClosesWithABackgroundPressure)
{
    for (const double pb : {0.0, 1000.0})
    {
        const VortexRun r = vortex("deltaSPH", "", 100, pb);
        EXPECT_LT(r.residual, 1e-5) << pb;
        EXPECT_LT(std::abs(r.earlyRateError), 0.08) << pb;
    }
}

// The state equation with a background pressure, p = c0^2 (rho - rho0) + p_b, its inverse, and the
// compressible energy e(rho) whose derivative is p/rho^2 (checked by a central difference: the identity
// the budget's booking m p/rho^2 drho/dt rests on).
TEST(BackgroundPressure, StateEquationAndItsEnergyAgree)
{
    TransportProperties tp;
    tp.rho0 = 1000;
    tp.c0 = 20;
    tp.pBackground = 3000;
    EXPECT_DOUBLE_EQ(tp.pressure(1000), 3000);
    EXPECT_DOUBLE_EQ(tp.density(tp.pressure(1003.5)), 1003.5);
    EXPECT_DOUBLE_EQ(tp.compressibleEnergy(1000), 0);
    for (const double rho : {990.0, 1000.0, 1012.0})
    {
        const double d = 1e-3, dedrho = (tp.compressibleEnergy(rho + d) - tp.compressibleEnergy(rho - d)) / (2 * d);
        // 1e-6: the central difference's error at d = 1e-3 (about 1e-8 relative), far below p_b / rho^2 (3e-3).
        EXPECT_NEAR(dedrho, tp.pressure(rho) / (rho * rho), 1e-6 * std::abs(tp.pressure(rho)) / (rho * rho)) << rho;
    }
}

// Water in a tank with a free surface and a background pressure: refused at the first evaluation,
// before a step, naming transportProperties' pBackground and the particle that sees the surface.
TEST(BackgroundPressure, RefusedInACaseWithAFreeSurface)
{
    const double dx = 0.01, c0 = 20;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(0.2, 0.2, 0), BoundaryType::wall);
    const vector gravity(0, -9.81, 0);
    FlowSettings settings = makeSettings(tank, presetText("deltaSPH"), rho0, 1e-6, c0, gravity);
    settings.transport.pBackground = 1000;
    settings.transport.pBackgroundFile = "case/constant/transportProperties";
    settings.transport.pBackgroundLine = 21;
    FlowSolver<2> solver(settings, latticeFluid(tank, vector::Zero(), vector(0.2, 0.1, 0), rho0, c0, gravity));
    FlowSolver<2>::Derivative k;
    FlowSolver<2>::StageInfo info;
    try
    {
        solver.evaluate(solver.state(), 0, k, info);
        ADD_FAILURE() << "a background pressure with a free surface was accepted";
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.file(), "case/constant/transportProperties");
        EXPECT_EQ(e.line(), 21);
        EXPECT_EQ(e.keyword(), "pBackground");
        EXPECT_NE(std::string(e.what()).find("free surface"), std::string::npos) << e.what();
    }
    // The same box filled to its lid has no free surface: accepted.
    FlowSolver<2> full(settings, latticeFluid(tank, vector::Zero(), vector(0.2, 0.2, 0), rho0, c0, gravity));
    EXPECT_NO_THROW(full.evaluate(full.state(), 0, k, info));
}

// deltaALESPH's device for holding pairs apart (the particle repulsion, range 0.6 dx, its springs kept
// off the shifting) does no work to speak of on a smooth flow: under 0.1 % of E_K(0) (issue 27's bound)
// over the vortex's first 0.1 s (E_K falls to 85 %). Measured there: 0.049 % (0.049 % with the springs
// not kept off the shifting: on this flow the range is what matters); the former device (range 0.7 dx,
// frequency 1.2) 1.41 %, decay rate +28.9 % against +8.9 % now and +8.2 % with no device. To 0.2 s,
// when the lattice has disordered at the stagnation points (rate error +43 %), 0.19 % (former: 4.4 %).
TEST(SmoothFlows, TheParticleRepulsionDoesNoWorkOnTheTaylorGreenVortex)
{
    const VortexRun r = vortex("deltaALESPH", "particleShifting { Uref 1; }", 100, 0, 0.1);
    EXPECT_LT(std::abs(r.repulsionShare), 1e-3);
    EXPECT_LT(r.residual, 1e-4);  // RK4 at CFL 1, as deltaSPH's (measured 2.2e-5 with the former device)
}
