// energyBudget's analysis on a real run with a run-time pair term (runtimePairTerm.H): the relative
// drag of testRuntimeTerm booked as WN_drag, which the analysis finds in energy.dat's header alone.
#include "solverTestCases.H"

#include "energyBudget.H"
#include "energyFunctionObject.H"
#include "functionObjectList.H"
#include "install/externalTerm/relativeDrag.H"
#include "runtimePairTerm.H"
#include "solverFlowView.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace
{

using namespace sph;
using namespace sph::testing;

const bool dragRegistered = registerPairTerm<RelativeDrag>("budgetDrag", "WN_drag", true);

TEST(RuntimeTermBudget, TheTableListsTheRunTimeChannelAndTheBudgetCloses)
{
    ASSERT_TRUE(dragRegistered);
    const int channel = pairTermTypes().at("budgetDrag").channel;
    // A sloshing mode in a 1 x 0.5 box (g = 1, rho0 = 1, c0 = 15, H/dx = 16): the first mode's velocity
    // field, damped by the drag and deltaSPH's diffusion, for a quarter of its period.
    const double L = 1, H = 0.5, g = 1, dx = H / 16, k = M_PI / L, U0 = 0.02;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(L, 2 * H, 0), BoundaryType::wall);
    ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(L, H, 0), 1, 15, vector(0, -g, 0));
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        const vector& x = fluid.positions()[i];
        fluid.vectorField("U")[i] = U0 * vector(std::sin(k * x[0]) * std::cosh(k * x[1]), -std::cos(k * x[0]) * std::sinh(k * x[1]), 0);
    }
    FlowSettings settings = makeSettings(tank, presetText("deltaSPH", "drag { type budgetDrag; k 1; }"), 1, 0.004, 15,
                                         vector(0, -g, 0));
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("sloshSPH_testRuntimeTermBudget_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    FunctionObjectList fos(Dictionary::parse("energy { type energy; writeInterval 1; }", "<functions>"),
                           FunctionObjectContext{dir, "0", 15});
    FlowSolver<2> solver(settings, fluid);
    const auto e0 = solver.energies();
    fos.find<EnergyFunctionObject>()->setReference(EnergyState{e0.EK, e0.EP, e0.EC});
    const double end = 0.25 * 2 * M_PI / std::sqrt(g * k * std::tanh(k * H));
    double t = 0;
    long index = 0;
    double lastWork = 0;  // the drag's work as the last row booked it
    while (t < end - 1e-12)
    {
        t += solver.step(t, end - t, [&] {
            fos.execute(SolverFlowView<2>(solver, t, index), false, false);
            lastWork = solver.works()[channel];
        });
        ++index;
    }
    fos.flush();

    const EnergySeries series = readEnergySeries(dir / "postProcessing/energy");
    std::filesystem::remove_all(dir);
    const EnergyBudget budget = computeEnergyBudget(series);
    std::ostringstream table;
    printEnergyBudget(table, budget);
    std::cout << table.str();

    const auto drag = std::find_if(budget.channels.begin(), budget.channels.end(),
                                   [](const ChannelShare& c) { return c.name == "WN_drag"; });
    ASSERT_NE(drag, budget.channels.end()) << table.str();
    EXPECT_NE(table.str().find("    WN_drag "), std::string::npos) << table.str();
    // Its work is the solver's (the file's 15 digits), a sizeable share of what was dissipated.
    EXPECT_NEAR(drag->dissipated, -lastWork, 1e-12 * std::abs(lastWork));
    EXPECT_GT(drag->share, 0.05);
    // WN holds it: the sum of its parts.
    double parts = 0;
    for (const auto& c : budget.channels)
        if (isNumericalChannel(c.name)) parts += c.dissipated;
    EXPECT_NEAR(budget.channels.back().dissipated, parts, 1e-10 * std::abs(parts));
    // The closure from the table is the file's residual at the end (the table misses no channel), and the
    // residual stays under the energy tests' bound, 0.1 % of the energy at stake (here the mode's
    // kinetic energy at t = 0, all of EM + EC's change when it is dissipated).
    const double residualEnd = series.rows.back()[series.index("residual")];
    const double E0 = budget.energyChangeMaxAbs;
    EXPECT_NEAR(budget.dEM + budget.dEC - budget.wextEnd + budget.dissipatedTotal, residualEnd, 1e-9 * E0);
    EXPECT_LT(budget.residualMaxAbs, 1e-3 * e0.EK) << "EK0 " << e0.EK << ", max|EM+EC-EM0-EC0| " << E0;
}

} // namespace
