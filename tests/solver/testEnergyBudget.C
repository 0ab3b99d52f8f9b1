// The energy budget (physics.md 3): closure of -P_ext + dE_M/dt + dE_C/dt = P_V + P_V^turb + P_N with
// its residual shrinking like dt^4, the viscous decay of a standing wave against linear theory, the
// signs of the dissipative channels, and frame invariance of the dissipation in a heaving tank.
#include "energyFunctionObject.H"
#include "functionObjectList.H"
#include "solverFlowView.H"
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>

#include <unistd.h>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

EnergyState energyOf(const FlowSolver<2>& s)
{
    const auto e = s.energies();
    return EnergyState{e.EK, e.EP, e.EC};
}

double dissipated(const ChannelArray& w)
{
    double d = 0;
    for (int c = 1; c < channelCount(); ++c) d += w[c];
    return d;
}

// ---------------------------------------------------------------------------------------------------
// Standing wave (validation.md 2(b)): g = 1, rho0 = 1, tank L = 2 (one wavelength, k = pi), depth H = 1,
// steepness eps = 0.1, Re = H sqrt(gH)/nu = 250. Linear velocity field, no elevation: all the wave's
// energy E0 = eps^2 g H^2 lambda/16 = 1.25e-3 starts as kinetic energy. E(t) = E0 exp(-4 nu k^2 t).
struct StandingWave
{
    static constexpr double L = 2, H = 1, g = 1, rho0 = 1, eps = 0.1, nu = 0.004, c0 = 15;
    static constexpr double k = M_PI;
    static double omega() { return std::sqrt(g * k * std::tanh(k * H)); }
    static double period() { return 2 * M_PI / omega(); }
    static double E0() { return eps * eps * g * H * H * L / 16; }

    // h/dx = 3, not the presets' 2: at Re = 250 the viscous decay converges only with enough neighbours
    // (Colagrossi et al. 2013; measured at H/dx = 25: rate 7 % low at h/dx = 2, 3.3 % at h/dx = 3, and
    // still 11 % low at H/dx = 50 with h/dx = 2).
    static constexpr double hByDx = 3;

    static FlowSolver<2> make(int HbyDx, const std::string& schemes, double maxCFL)
    {
        const double dx = H / HbyDx;
        const Tank tank = boxTank(2, dx, vector::Zero(), vector(L, 1.5 * H, 0), BoundaryType::wall);
        const vector gravity(0, -g, 0);
        ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(L, H, 0), rho0, c0, gravity);
        const double Uk = eps * g * H * k / (2 * omega() * std::cosh(k * H));
        auto& U = fluid.vectorField("U");
        for (std::size_t i = 0; i < fluid.size(); ++i)
        {
            const vector& x = fluid.positions()[i];
            // y measured from the bottom: cosh(k y), sinh(k y) are the linear theory's depth profiles.
            U[i] = vector(Uk * std::sin(k * x[0]) * std::cosh(k * x[1]), -Uk * std::cos(k * x[0]) * std::sinh(k * x[1]), 0);
        }
        FlowSettings settings = makeSettings(tank, schemes + "\nhByDx " + std::to_string(hByDx) + ";\n", rho0, nu, c0, gravity);
        settings.timeStep.maxCFL = maxCFL;
        return FlowSolver<2>(settings, fluid);
    }
};

struct WaveRun
{
    double decayRate;        // fitted d ln(E)/dt of the wave energy
    double laminarShare;     // -WV over the energy lost
    double maxResidual;      // max |residual| / E0
    double maxPV, maxPNdiffusion, minPV;  // extreme powers (signs)
};

WaveRun runWave(int HbyDx, const std::string& schemes, double maxCFL, double periods)
{
    FlowSolver<2> solver = StandingWave::make(HbyDx, schemes, maxCFL);
    const EnergyState E0 = energyOf(solver);
    const double rest = E0.EP + E0.EC;  // the still water's energy: no elevation, hydrostatic density
    const double endTime = periods * StandingWave::period();
    double t = 0;
    // Least-squares slope of ln(E_wave) against t.
    double st = 0, sl = 0, stt = 0, stl = 0;
    long n = 0;
    WaveRun r{0, 0, 0, -HUGE_VAL, -HUGE_VAL, HUGE_VAL};
    while (t < endTime - 1e-12)
    {
        t += solver.step(t, endTime - t);
        const EnergyState E = energyOf(solver);
        const double wave = E.EK + E.EP + E.EC - rest;
        const double l = std::log(wave);
        st += t; sl += l; stt += t * t; stl += t * l; ++n;
        r.maxResidual = std::max(r.maxResidual, std::abs(EnergyFunctionObject::residual(E, E0, solver.works())) / StandingWave::E0());
        r.maxPV = std::max(r.maxPV, solver.lastPowers()[int(Channel::viscous)]);
        r.minPV = std::min(r.minPV, solver.lastPowers()[int(Channel::viscous)]);
        r.maxPNdiffusion = std::max(r.maxPNdiffusion, solver.lastPowers()[int(Channel::densityDiffusion)]);
    }
    r.decayRate = (n * stl - st * sl) / (n * stt - st * st);
    const EnergyState E = energyOf(solver);
    const double lost = E0.EK - (E.EK + E.EP + E.EC - rest);
    r.laminarShare = -solver.works()[int(Channel::viscous)] / lost;
    std::cout << "H/dx " << HbyDx << ", CFL " << maxCFL << ": decay rate " << r.decayRate << " (theory "
              << -4 * StandingWave::nu * StandingWave::k * StandingWave::k << "), laminar share " << r.laminarShare
              << ", max |residual|/E0 " << r.maxResidual << ", PV in [" << r.minPV << ", " << r.maxPV << "], max PN_diffusion "
              << r.maxPNdiffusion << "\n";
    return r;
}

TEST(EnergyBudget, StandingWaveDecaysAtTheViscousRate)
{
    const WaveRun r = runWave(25, presetText("deltaSPH"), 1.0, 2.0);
    const double theory = -4 * StandingWave::nu * StandingWave::k * StandingWave::k;
    // The bound: within 5 % of linear theory's exp(-4 nu k^2 t).
    EXPECT_NEAR(r.decayRate / theory, 1.0, 0.05);
    // And the laminar channel accounts for the loss: measured 90 %, the rest numerical (density
    // diffusion, walls). Bound: at least 85 %.
    EXPECT_GT(r.laminarShare, 0.85);
    EXPECT_LT(r.laminarShare, 1.05);
    // Laminar dissipation is never positive (the pairwise form (K mu/2) sum F pi^2 r^2 V V <= 0, up to
    // the ghosts' slightly asymmetric volumes: allowed a millionth of its largest magnitude), nor the
    // density diffusion's beyond its higher-order terms (1 % of the viscous power's magnitude).
    EXPECT_LE(r.maxPV, 1e-6 * std::abs(r.minPV));
    EXPECT_LE(r.maxPNdiffusion, 1e-2 * std::abs(r.minPV));
}

TEST(EnergyBudget, ResidualClosesAndConvergesLikeDtToTheFourth)
{
    // Fixed steps: the acoustic limit binds (maxCFL h/c0), so halving maxCFL halves dt.
    const WaveRun coarse = runWave(20, presetText("deltaSPH"), 1.0, 0.5);
    const WaveRun fine = runWave(20, presetText("deltaSPH"), 0.5, 0.5);
    // The bounds: under 0.1 % of the energy put in (E0), and a factor 8 when dt halves
    // (RK4's 16, less what the neighbour lists' switching between stages leaves).
    EXPECT_LT(coarse.maxResidual, 1e-3);
    EXPECT_GT(coarse.maxResidual / fine.maxResidual, 8.0);
}

} // namespace

// ---------------------------------------------------------------------------------------------------
// Frame invariance: the same tank run in its own frame (walls fixed, inertial body force) and in the
// inertial frame (walls moving). The dissipative terms depend on velocity differences only, so the
// dissipated energy must agree; Wext and EM differ by the frame's kinetic energy.
struct FrameRun
{
    double dissipated, Wext, EM, residual;
    ChannelArray works;
    ChannelArray maxPower, minPower;  // over every step's first stage
};

// The water fills [0, depth] from the floor, in hydrostatic equilibrium with the body force at t = 0;
// or, with a gap, it is a slab [gap, gap + depth] held at rest with p = 0, to fall onto the floor.
FrameRun runTankMotion(Frame frame, const TankMotion& motion, const std::string& schemes, double dx, double width,
                       double height, double depth, double c0, double endTime, double gap = 0, double maxCFL = 1)
{
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(width, height, 0), BoundaryType::wall);
    const vector gravity(0, -9.81, 0);
    // In equilibrium with the body force at t = 0 when it acts along gravity, as blockParticles starts it.
    const vector a0 = motion.acceleration(0) * motion.direction();
    const vector f0 = gap > 0 ? vector(vector::Zero()) : a0.cross(gravity).norm() == 0 ? vector(gravity - a0) : gravity;
    const ParticleSet fluid = latticeFluid(tank, vector(0, gap, 0), vector(width, gap + depth, 0), 1000, c0, f0);
    FlowSettings settings = makeSettings(tank, schemes, 1000, 1e-6, c0, gravity);
    settings.motion.frame = frame;
    settings.motion.motion = motion;
    settings.timeStep.maxCFL = maxCFL;
    FlowSolver<2> solver(settings, fluid);
    const EnergyState E0 = energyOf(solver);
    double t = 0;
    ChannelArray maxP, minP;
    maxP.fill(-HUGE_VAL);
    minP.fill(HUGE_VAL);
    while (t < endTime - 1e-12)
    {
        t += solver.step(t, endTime - t);
        for (int c = 0; c < channelCount(); ++c)
        {
            maxP[c] = std::max(maxP[c], solver.lastPowers()[c]);
            minP[c] = std::min(minP[c], solver.lastPowers()[c]);
        }
    }
    const EnergyState E = energyOf(solver);
    FrameRun r{dissipated(solver.works()), solver.works()[int(Channel::external)], E.EK + E.EP,
               EnergyFunctionObject::residual(E, E0, solver.works()), solver.works(), maxP, minP};
    std::cout << (frame == Frame::tank ? "tank frame:     " : "inertial frame: ") << "dissipated " << r.dissipated
              << ", Wext " << r.Wext << ", EM " << r.EM << ", residual " << r.residual << "; works";
    for (int c = 0; c < channelCount(); ++c) std::cout << " " << channelNames()[c] << " " << r.works[c];
    std::cout << "\n";
    return r;
}

// Each frame's budget closes: the residual under 0.1 % of the work put in (the bound).
void expectEachFrameCloses(const FrameRun& tank, const FrameRun& inertial)
{
    EXPECT_LT(std::abs(tank.residual), 1e-3 * std::abs(tank.Wext));
    EXPECT_LT(std::abs(inertial.residual), 1e-3 * std::abs(inertial.Wext));
}

// deltaSPH's terms depend on velocity differences only: the same dissipation in both frames, within the
// issue's 2 % (the two runs take different steps, the body-force limit sees different accelerations,
// so they agree to the time integration's error, not to round-off), while the mechanical energy is
// frame-dependent (by the frame's kinetic energy M U_T^2/2 and its work) and must differ.
void expectFrameInvariantDissipation(const FrameRun& tank, const FrameRun& inertial)
{
    EXPECT_NEAR(inertial.dissipated / tank.dissipated, 1.0, 0.02);
    EXPECT_GT(std::abs(inertial.EM - tank.EM), 10 * std::abs(tank.residual));
    expectEachFrameCloses(tank, inertial);
}

TEST(EnergyBudget, DissipationIsFrameInvariantForDeltaSphThroughAnImpact)
{
    // The SLOWD heave law (a0 = 6 g up at t = 0) on a slab of water held 3 cm above the floor: it falls
    // at 7 g and hits the floor flat at about 2 m/s (t = 0.03 s), the first impact. Run to t = 0.045 s,
    // when the tank's acceleration reaches -g and the water, pressed to the floor until then, would go
    // into tension: deltaSPH (no tensile control) takes that stage badly (measured: at a0 = 6 g, flat
    // start, a particle left through the floor at t = 0.086 s; at 9.5 g with the meniscus it runs on,
    // 57 % of its particles paired), the tensile instability the slides show. So the impact is made
    // by the slab falling.
    const TankMotion heave = TankMotion::slowdHeave(6 * 9.81, -2, 2 * M_PI * 6, vector::UnitY());
    const std::string schemes = presetText("deltaSPH");
    // maxCFL 0.5: the flat impact is the stiffest moment of the run; the budget's residual there falls
    // from 0.85 % of Wext at maxCFL 1 to 0.027 % at 0.5 and 0.0007 % at 0.25 (measured), so 0.5 meets the
    // issue's 0.1 %.
    const FrameRun tank = runTankMotion(Frame::tank, heave, schemes, 0.0025, 0.1, 0.2, 0.03, 40, 0.045, 0.03, 0.5);
    const FrameRun inertial = runTankMotion(Frame::inertial, heave, schemes, 0.0025, 0.1, 0.2, 0.03, 40, 0.045, 0.03, 0.5);
    // The impact dissipates: a sizeable share of the slab's kinetic energy at impact (about
    // m 7 g 0.03 = 6 J/m) is lost, not a round-off quantity.
    EXPECT_LT(tank.dissipated, -0.1);
    expectFrameInvariantDissipation(tank, inertial);
    EXPECT_GT(std::abs(inertial.Wext - tank.Wext), 10 * std::abs(tank.residual));
}

TEST(EnergyBudget, DeltaAleSphFrameDifferenceThroughAnImpact)
{
    // The falling slab of DissipationIsFrameInvariantForDeltaSphThroughAnImpact with the headline model.
    // Two terms are not Galilean-invariant. The ALE momentum term holds the absolute velocity (adding
    // U_T adds U_T (rho0/rho_i) sum (du_j + du_i).gradW V_j), and the tensile control's pair pressure
    // P_ij = p_j - p_i (p_i < 0) makes the pair forces non-antisymmetric: a net force
    // F_TIC = sum_i 2 p_i V_i sum_j gradW_ij V_j wherever a particle's kernel-gradient sum is not zero
    // (disorder; after the impact's rarefaction, p < 0 in the bulk), whose power changes by F_TIC . U_T.
    const TankMotion heave = TankMotion::slowdHeave(6 * 9.81, -2, 2 * M_PI * 6, vector::UnitY());
    const std::string schemes = presetText("deltaALESPH", "particleShifting { Uref 4; }");
    // maxCFL 0.25, not the deltaSPH tests' 0.5: with the preset's l = dx and diffusivity ceiling the
    // acoustic step holds through the impact (with l = 2h the diffusion limit held it far lower), and
    // at 0.5 the residual, RK4's dt^4 error, was 2.9e-3 of Wext, above the 1e-3.
    const FrameRun tank = runTankMotion(Frame::tank, heave, schemes, 0.0025, 0.1, 0.2, 0.03, 40, 0.045, 0.03, 0.25);
    const FrameRun inertial = runTankMotion(Frame::inertial, heave, schemes, 0.0025, 0.1, 0.2, 0.03, 40, 0.045, 0.03, 0.25);
    const double difference = inertial.dissipated - tank.dissipated;
    std::cout << "deltaALESPH slab: dissipated, inertial - tank = " << difference << " J/m of " << tank.dissipated << "; by channel:";
    for (int c = 1; c < channelCount(); ++c) std::cout << " " << channelNames()[c] << " " << inertial.works[c] - tank.works[c];
    std::cout << "\n";
    // Measured (preset l = dx, maxDelta 0.1, CFL 0.25): the frames differ by 1.12 J/m (of 1.57 J/m
    // dissipated in the tank frame), 101 % of it in the tensile-control channel; the ALE (shifting)
    // channel differs by 11 %, the others by up to 8 % (2.2 % density diffusion, 8.5 % walls).
    const double tensileDifference = inertial.works[int(Channel::tensileControl)] - tank.works[int(Channel::tensileControl)];
    EXPECT_GT(std::abs(difference), 0.1 * std::abs(tank.dissipated));  // a real, measured difference
    EXPECT_NEAR(tensileDifference / difference, 1.0, 0.05);
    // The ALE channel holds the absolute velocity too, so it is frame-dependent by construction: 0.3 %
    // apart with the former preset's l = 2h, 11 % with l = dx and the diffusivity ceiling (0.886 at
    // CFL 0.5, 0.890 at 0.25: not the time error). Bounded as the other channels.
    EXPECT_NEAR(inertial.works[int(Channel::shifting)] / tank.works[int(Channel::shifting)], 1.0, 0.15);
    for (int c : {int(Channel::turbulent), int(Channel::densityDiffusion), int(Channel::wall)})
        EXPECT_NEAR(inertial.works[c] / tank.works[c], 1.0, 0.15) << channelNames()[c];
    expectEachFrameCloses(tank, inertial);
}

TEST(EnergyBudget, DissipationIsFrameInvariantForDeltaSphInSway)
{
    // A swaying tank at its first sloshing mode, omega_1 = sqrt(g k tanh(k H)), k = pi/L: the water
    // runs up the walls, the frames' velocities differ horizontally.
    const double L = 0.1, H = 0.05, k = M_PI / L;
    const double omega1 = std::sqrt(9.81 * k * std::tanh(k * H));
    const TankMotion sway = TankMotion::harmonic(0.004, omega1, vector::UnitX(), TankMotion::Kind::harmonicSway);
    const std::string schemes = presetText("deltaSPH");
    // Two thirds of a sloshing period: the water has run up the wall and come back. (Later, at
    // t = 0.295 s, a free-surface particle at the wall, with no pressure to hold it, slips through the
    // wall: mirror ghosts hold particles by pressure only.)
    const FrameRun tank = runTankMotion(Frame::tank, sway, schemes, 0.0025, L, 0.1, H, 20, 0.25);
    const FrameRun inertial = runTankMotion(Frame::inertial, sway, schemes, 0.0025, L, 0.1, H, 20, 0.25);
    EXPECT_LT(tank.dissipated, 0.0);
    expectFrameInvariantDissipation(tank, inertial);
}

TEST(EnergyBudget, DeltaAleSphFrameDifferenceInTension)
{
    // The SLOWD heave law, a(t) = a0 exp(lambda t) cos(omega t), a0 = 6 g, water on the floor, through
    // its first strong downward stage: the water is held by the floor in tension (to -2 kPa), the
    // tensile control active in the bulk. (See DeltaAleSphFrameDifferenceThroughAnImpact for the terms
    // that are not Galilean-invariant.) The water hardly moves relative to the tank, so little is
    // dissipated; what matters here is that the frames do not manufacture a difference.
    const TankMotion heave = TankMotion::slowdHeave(6 * 9.81, -2, 2 * M_PI * 6, vector::UnitY());
    const std::string schemes = presetText("deltaALESPH", "particleShifting { Uref 4; }");
    const FrameRun tank = runTankMotion(Frame::tank, heave, schemes, 0.0025, 0.1, 0.2, 0.05, 40, 0.15);
    const FrameRun inertial = runTankMotion(Frame::inertial, heave, schemes, 0.0025, 0.1, 0.2, 0.05, 40, 0.15);
    const double difference = inertial.dissipated - tank.dissipated;
    const double tensileDifference = inertial.works[int(Channel::tensileControl)] - tank.works[int(Channel::tensileControl)];
    std::cout << "deltaALESPH: dissipated, inertial - tank = " << difference << " J/m, of which the tensile control "
              << tensileDifference << " J/m; Wext (inertial) " << inertial.Wext << " J/m\n";
    // Measured: the frames differ by 1.3e-4 J/m, 5e-5 of the inertial frame's external work (2.5 J/m),
    // 99 % of it in the tensile-control channel. (Before the control's correction on ghost pairs was
    // booked in its own channel rather than in the wall force, the inertial frame's walls did its work
    // and the frames differed by 1.76 J/m.) Bound: 2e-4 of the work, and the control's share within 5 %.
    EXPECT_LT(std::abs(difference), 2e-4 * std::abs(inertial.Wext));
    EXPECT_NEAR(tensileDifference / difference, 1.0, 0.05);
    for (int c : {int(Channel::viscous), int(Channel::turbulent), int(Channel::densityDiffusion), int(Channel::wall)})
    {
        EXPECT_NEAR(inertial.works[c] / tank.works[c], 1.0, 0.25) << channelNames()[c];
    }
    // Signs, at every step: the turbulent dissipation is never positive (harmonic-mean alpha_ij is
    // symmetric, so its pairwise power is (K rho0/2) sum alpha F pi^2 r^2 V V <= 0; the ghosts' volumes
    // allow a millionth of its magnitude). The density diffusion's is not sign-definite: the
    // renormalised correction 1/2 (<grad rho>_i + <grad rho>_j).x_ji breaks the Molteni-Colagrossi
    // pairwise sign (Antuono et al. 2015); measured here, its positive excursions reach 9 % of its
    // largest magnitude (bound 15 %), and its work over the run is a loss.
    for (const FrameRun* r : {&tank, &inertial})
    {
        EXPECT_LE(r->maxPower[int(Channel::turbulent)], 1e-6 * std::abs(r->minPower[int(Channel::turbulent)]));
        EXPECT_LE(r->maxPower[int(Channel::viscous)], 1e-6 * std::abs(r->minPower[int(Channel::viscous)]));
        EXPECT_LE(r->maxPower[int(Channel::densityDiffusion)], 0.15 * std::abs(r->minPower[int(Channel::densityDiffusion)]));
        EXPECT_LT(r->works[int(Channel::densityDiffusion)], 0.0);
    }
    expectEachFrameCloses(tank, inertial);
}

TEST(EnergyBudget, HeavingTankResidualConvergesLikeDtToTheFourth)
{
    // The heaving tank's first 0.04 s (the upward stage, water pressed to the floor at up to 7 g), tank
    // frame, deltaALESPH; halving maxCFL halves dt (the acoustic limit binds). The bounds: the
    // residual under 0.1 % of the work put in and falling by a factor 8 or more.
    const TankMotion heave = TankMotion::slowdHeave(6 * 9.81, -2, 2 * M_PI * 6, vector::UnitY());
    const std::string schemes = presetText("deltaALESPH", "particleShifting { Uref 4; }");
    auto run = [&](double cfl) {
        const Tank tank = boxTank(2, 0.0025, vector::Zero(), vector(0.1, 0.2, 0), BoundaryType::wall);
        const vector gravity(0, -9.81, 0);
        const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(0.1, 0.05, 0), 1000, 40, gravity - 6 * 9.81 * vector::UnitY());
        FlowSettings settings = makeSettings(tank, schemes, 1000, 1e-6, 40, gravity);
        settings.motion.motion = heave;
        settings.timeStep.maxCFL = cfl;
        FlowSolver<2> solver(settings, fluid);
        const EnergyState E0 = energyOf(solver);
        double t = 0, maxResidual = 0, maxWext = 0;
        while (t < 0.04 - 1e-12)
        {
            t += solver.step(t, 0.04 - t);
            maxResidual = std::max(maxResidual, std::abs(EnergyFunctionObject::residual(energyOf(solver), E0, solver.works())));
            maxWext = std::max(maxWext, std::abs(solver.works()[int(Channel::external)]));
        }
        std::cout << "maxCFL " << cfl << ": max |residual| " << maxResidual << ", max |Wext| " << maxWext << "\n";
        return std::make_pair(maxResidual, maxWext);
    };
    const auto coarse = run(1.0), fine = run(0.5);
    EXPECT_LT(coarse.first, 1e-3 * coarse.second);
    EXPECT_GT(coarse.first / fine.first, 8.0);
}

// sphFlow's energy function object warns, once, when the residual passes 0.5 % of the energy put in:
// a swaying tank (work put in) whose reference energy is moved by 1 % of the work it ends with opens the
// budget by that much (the warning, once, however many rows follow); the true reference does not warn.
TEST(EnergyBudget, TheEnergyFunctionObjectWarnsOnceOfAnOpenBudget)
{
    const double L = 0.1, H = 0.05, k = M_PI / L, omega1 = std::sqrt(9.81 * k * std::tanh(k * H));
    auto run = [&](double shiftByWork) {
        const Tank tank = boxTank(2, 0.005, vector::Zero(), vector(L, 0.1, 0), BoundaryType::wall);
        const vector gravity(0, -9.81, 0);
        FlowSettings settings = makeSettings(tank, presetText("deltaSPH"), 1000, 1e-6, 20, gravity);
        settings.motion.frame = Frame::tank;
        settings.motion.motion = TankMotion::harmonic(0.004, omega1, vector::UnitX(), TankMotion::Kind::harmonicSway);
        FlowSolver<2> solver(settings, latticeFluid(tank, vector::Zero(), vector(L, H, 0), 1000, 20, gravity));
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("sloshSPH_testOpenBudget_" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir);
        FunctionObjectList fos(Dictionary::parse("energy { type energy; }", "<functions>"), FunctionObjectContext{dir, "0", 12});
        const auto e0 = solver.energies();
        // 1 % of the work the run ends with (measured first with shiftByWork 0: |Wext| at 0.1 s)
        fos.find<EnergyFunctionObject>()->setReference(EnergyState{e0.EK, e0.EP + shiftByWork, e0.EC});
        double t = 0;
        long index = 0;
        ::testing::internal::CaptureStderr();
        while (t < 0.1 - 1e-12)
        {
            t += solver.step(t, 0.1 - t, [&] { fos.execute(SolverFlowView<2>(solver, t, index), false, false); });
            ++index;
        }
        fos.flush();
        const std::string err = ::testing::internal::GetCapturedStderr();
        std::filesystem::remove_all(dir);
        return std::make_pair(err, std::abs(solver.works()[int(Channel::external)]));
    };
    const auto [quiet, Wext] = run(0);
    EXPECT_EQ(quiet.find("residual"), std::string::npos) << quiet;
    ASSERT_GT(Wext, 0);
    const auto [warned, unused] = run(0.01 * Wext);
    const auto first = warned.find("the budget's residual");
    ASSERT_NE(first, std::string::npos) << warned;
    EXPECT_EQ(warned.find("the budget's residual", first + 1), std::string::npos) << warned;  // once
    EXPECT_NE(warned.find("past 0.5 %"), std::string::npos) << warned;
}
