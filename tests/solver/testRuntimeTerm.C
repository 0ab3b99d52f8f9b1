// A term added in one file, registered with one line: it is selected by sphSchemes, listed in the
// summary, computed in both pair loops (the gradient pass's hook and the force pass), and its power is
// booked in a channel of its own that the budget (energy.dat, the residual) carries, without any other
// file knowing of it.
#include "solverTestCases.H"

#include "energyFunctionObject.H"
#include "functionObjectList.H"
#include "install/externalTerm/relativeDrag.H"
#include "runtimePairTerm.H"
#include "solverFlowView.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

// The toy term: the relative drag of install/externalTerm/relativeDrag.H with the coefficient k ||D_i||
// (k dimensionless), the strain rate of its own renormalised velocity gradient <grad u>_i =
// [sum_j (u_j - u_i) (x) gradW_ij V_j] L_i^T, summed in the gradient pass's hook: a drag that acts where
// the flow is strained.
template<int D>
class StrainDrag : public RelativeDrag<D>
{
public:
    using Mat = Eigen::Matrix<double, D, D>;
    StrainDrag(const Dictionary& d, const PairTermContext& c, int channel) : RelativeDrag<D>(d, c, channel) {}
    bool gradientPass() const override { return true; }
    bool needsRenormalisation() const override { return true; }
    void beginGradientPass(std::size_t targets) override
    {
        gradU_.assign(targets, Mat::Zero());
        strainRate_.assign(targets, 0.0);
    }
    void gradientPair(const GradientSources<D>& s, const GradientTarget<D>& t, const GradientGeometry<D>& g,
                      RuntimeGradientSums<D>& sum) const override
    {
        sum.M.noalias() += (s.u[g.j] - t.u) * g.gradVj.transpose();
    }
    void gradientFinish(const GradientTarget<D>& t, const RuntimeGradientSums<D>& sum, const RenormalisedTarget<D>& r) override
    {
        gradU_[t.i] = sum.M * r.L.transpose();
        const Mat Dm = 0.5 * (gradU_[t.i] + gradU_[t.i].transpose());
        strainRate_[t.i] = std::sqrt(2 * Dm.squaredNorm());
    }
    double scale(const PairTarget<D>& t) const override { return RelativeDrag<D>::scale(t) * strainRate_[t.i]; }
    std::string summary() const override { return "strain-rate drag: " + RelativeDrag<D>::summary(); }
    const std::vector<Mat>& velocityGradient() const { return gradU_; }

private:
    std::vector<Mat> gradU_;
    std::vector<double> strainRate_;
};

const bool toyDragRegistered = registerPairTerm<StrainDrag>("toyDrag", "WN_toyDrag", true);

TEST(RuntimeTerm, ATermInOneFileIsSelectedComputedAndBookedInItsOwnChannel)
{
    ASSERT_TRUE(toyDragRegistered);
    ASSERT_TRUE(pairTermTypes().count("toyDrag"));
    const int channel = pairTermTypes().at("toyDrag").channel;
    EXPECT_EQ(channelNames()[static_cast<std::size_t>(channel)], "WN_toyDrag");
    EXPECT_TRUE(isNumerical(channel));

    // The standing wave of the energy tests (validation.md 2(b): g = 1, rho0 = 1, L = 2, H = 1, steepness
    // 0.1, nu = 0.004, c0 = 15, H/dx = 20), deltaSPH plus the toy term, for half a period, at two steps.
    struct Result
    {
        double W, maxPower, maxResidual, E0;
        std::string header;
    };
    auto run = [&](double maxCFL) {
        const double L = 2, H = 1, g = 1, k = M_PI, eps = 0.1, dx = H / 20;
        const double omega = std::sqrt(g * k * std::tanh(k * H)), E0 = eps * eps * g * H * H * L / 16;
        const Tank tank = boxTank(2, dx, vector::Zero(), vector(L, 1.5 * H, 0), BoundaryType::wall);
        ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(L, H, 0), 1, 15, vector(0, -g, 0));
        const double Uk = eps * g * H * k / (2 * omega * std::cosh(k * H));
        for (std::size_t i = 0; i < fluid.size(); ++i)
        {
            const vector& x = fluid.positions()[i];
            fluid.vectorField("U")[i] =
                vector(Uk * std::sin(k * x[0]) * std::cosh(k * x[1]), -Uk * std::cos(k * x[0]) * std::sinh(k * x[1]), 0);
        }
        FlowSettings settings = makeSettings(tank, presetText("deltaSPH", "drag { type toyDrag; k 4; }"), 1, 0.004, 15,
                                             vector(0, -g, 0));
        settings.timeStep.maxCFL = maxCFL;
        EXPECT_EQ(settings.schemes.runtimeTerms.size(), 1u);
        EXPECT_NE(settings.schemes.summary().find("toyDrag (run-time term, channel WN_toyDrag)"), std::string::npos)
            << settings.schemes.summary();
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("sloshSPH_testRuntimeTerm_" + std::to_string(::getpid()) + "_" + std::to_string(maxCFL));
        std::filesystem::remove_all(dir);
        FunctionObjectList fos(Dictionary::parse("energy { type energy; writeInterval 100; }", "<functions>"),
                               FunctionObjectContext{dir, "0", 12});
        FlowSolver<2> solver(settings, fluid);
        const auto e0 = solver.energies();
        const EnergyState start{e0.EK, e0.EP, e0.EC};
        fos.find<EnergyFunctionObject>()->setReference(start);
        Result r{0, -HUGE_VAL, 0, E0, ""};
        const double end = 0.5 * 2 * M_PI / omega;
        double t = 0;
        long index = 0;
        while (t < end - 1e-12)
        {
            t += solver.step(t, end - t, [&] { fos.execute(SolverFlowView<2>(solver, t, index), false, false); });
            r.maxPower = std::max(r.maxPower, solver.lastPowers()[channel]);
            const auto e = solver.energies();
            r.maxResidual = std::max(r.maxResidual, std::abs(EnergyFunctionObject::residual(EnergyState{e.EK, e.EP, e.EC}, start,
                                                                                              solver.works())) / E0);
            ++index;
        }
        fos.flush();
        r.W = solver.works()[channel];
        std::ifstream is(dir / "postProcessing/energy/0/energy.dat");
        std::getline(is, r.header);
        std::filesystem::remove_all(dir);
        std::cout << "maxCFL " << maxCFL << ": toy drag work " << r.W / E0 << " E0, max power " << r.maxPower
                  << ", max |residual| " << r.maxResidual << " E0\n";
        return r;
    };
    const Result coarse = run(1.0), fine = run(0.5);
    // It dissipates a sizeable share of the wave's energy, and its power is never above round-off.
    EXPECT_LT(coarse.W, -0.05 * coarse.E0);
    EXPECT_LT(coarse.maxPower, 1e-12 * coarse.E0);
    // The budget closes with the new channel in it as it does without (the energy tests' bound, 0.1 % of
    // E0), and like dt^4: a booking that disagreed with the force would leave a residual that does not
    // shrink with the step (the energy tests' factor 8 for halving dt).
    EXPECT_LT(coarse.maxResidual, 1e-3);
    EXPECT_GT(coarse.maxResidual / fine.maxResidual, 8.0);
    // energy.dat carries the channel's work and power columns.
    EXPECT_NE(coarse.header.find("\tWN_toyDrag\t"), std::string::npos) << coarse.header;
    EXPECT_NE(coarse.header.find("\tPN_toyDrag"), std::string::npos) << coarse.header;
}

// The gradient-pass hook sees every pair of the target once, in the pass that computes L_i: for a linear
// velocity field u = A x the renormalised gradient is exact, [sum_j A x_ji (x) gradW_ij V_j] L_i^T = A B_i
// B_i^-1 = A (B_i is symmetric, gradW_ij being along x_ij), also at the free surface where the support
// is cut (lambda_i down to 0.2) and the plain sum A B_i is off by O(1). Only particles whose support
// holds no mirror ghost take part (a ghost's velocity is mirrored, not A x).
TEST(RuntimeTerm, TheGradientHookGivesTheExactGradientOfALinearField)
{
    const double dx = 0.05, L = 1, H = 0.6;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(L, 1.5 * H, 0), BoundaryType::wall);
    ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(L, H, 0), 1000, 20, vector(0, -9.81, 0));
    Eigen::Matrix2d A;
    A << 0.3, -0.7, 0.2, -0.1;
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        const vector& x = fluid.positions()[i];
        fluid.vectorField("U")[i] = vector(A(0, 0) * x[0] + A(0, 1) * x[1], A(1, 0) * x[0] + A(1, 1) * x[1], 0);
    }
    FlowSettings settings = makeSettings(tank, presetText("standardSPH", "drag { type toyDrag; k 1; }"), 1000, 1e-6, 20,
                                         vector(0, -9.81, 0));
    FlowSolver<2> solver(settings, fluid);
    FlowSolver<2>::Derivative out;
    FlowSolver<2>::StageInfo info;
    solver.evaluate(solver.state(), 0, out, info);
    ASSERT_EQ(solver.runtimeTerms().size(), 1u);
    const auto* drag = dynamic_cast<const StrainDrag<2>*>(solver.runtimeTerms()[0].get());
    ASSERT_NE(drag, nullptr);
    ASSERT_EQ(drag->velocityGradient().size(), solver.size());
    const double reach = 2 * settings.schemes.h;  // the Wendland kernel's support radius
    long checked = 0, cut = 0;
    double worst = 0;
    for (std::size_t i = 0; i < solver.size(); ++i)
    {
        const Eigen::Vector2d x = solver.state().x[i];
        if (x[0] < reach || x[0] > L - reach || x[1] < reach || !(solver.lambda()[i] > 0.2)) continue;
        ++checked;
        if (solver.lambda()[i] < 0.9) ++cut;
        worst = std::max(worst, (drag->velocityGradient()[i] - A).norm() / A.norm());
    }
    std::cout << checked << " particles (" << cut << " with a cut support, lambda < 0.9): largest |<grad u> - A|/|A| "
              << worst << "\n";
    EXPECT_GT(checked, 50);
    EXPECT_GT(cut, 10);
    // Round-off of the sums and of a 2x2 inverse of condition number up to 1/0.2.
    EXPECT_LT(worst, 1e-10);
}

// A misspelled built-in term is still an unknown keyword with its nearest name, not a run-time term.
TEST(RuntimeTerm, AMisspelledBuiltInTermIsStillAnUnknownKeyword)
{
    const Tank tank = boxTank(2, 0.01, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    try
    {
        makeSettings(tank, presetText("deltaSPH", "viscocity { type laminar; }"), 1000, 1e-6, 10, vector::Zero());
        FAIL() << "accepted";
    }
    catch (const IOError& err)
    {
        EXPECT_NE(std::string(err.what()).find("viscosity"), std::string::npos) << err.what();
    }
    EXPECT_THROW(makeSettings(tank, presetText("deltaSPH", "drag { type toyDrag; kk 1; }"), 1000, 1e-6, 10, vector::Zero()),
                 IOError);
}

} // namespace

// A sub-dictionary that is no built-in and whose type is not a registered term (a term whose file was
// never linked, issue 22) names its type, the registered terms and the built-in sub-dictionaries.
TEST(RuntimeTerm, AnUnregisteredTypeNamesTheRegisteredTerms)
{
    const Tank tank = boxTank(2, 0.01, vector::Zero(), vector(0.1, 0.1, 0), BoundaryType::wall);
    try
    {
        makeSettings(tank, presetText("deltaSPH", "drag { type linearDrag; k 1; }"), 1000, 1e-6, 10, vector::Zero());
        FAIL() << "accepted";
    }
    catch (const IOError& err)
    {
        const std::string text = err.what();
        EXPECT_EQ(err.keyword(), "type");
        EXPECT_NE(text.find("type 'linearDrag' is not a registered term"), std::string::npos) << text;
        EXPECT_NE(text.find("toyDrag"), std::string::npos) << text;  // this program's registered term
        EXPECT_NE(text.find("densityDiffusion"), std::string::npos) << text;
    }
}
