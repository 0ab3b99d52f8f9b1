// A case-specific pair term built outside sloshSPH, against its installed headers and libraries:
// relativeDrag, registered with one line, selected by a sub-dictionary of the case's system/sphSchemes.
//
//   externalTermCheck -case DIR
//
// On a still-water case that the installed sphFlow has run (tests/install/runInstallTest), it checks
// the latest time folder's bottom pressure against hydrostatics, then runs the case on with the term
// and checks that the term was selected and computed (its work booked in a channel of its own).
// Exits non-zero when a check fails.
#include "application.H"
#include "caseProperties.H"
#include "flowSolver.H"
#include "runtimePairTerm.H"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

// du_i/dt = k sum_j (u_j - u_i) w_ij V_j, w_ij = -gradW_ij . x_ij >= 0: pulls neighbours' velocities
// together, so its power is never positive.
template<int D>
class RelativeDrag : public RuntimePairTerm<D>
{
public:
    RelativeDrag(const Dictionary& dict, const PairTermContext&, int channel) : k_(dict.getScalar("k")), channel_(channel)
    {
        if (!(k_ >= 0)) throw IOError(dict.file(), dict.entry("k").line, "k", "expected k >= 0");
    }
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const override
    {
        const double w = -g.gradW.dot(g.xij) * g.Vj;
        sum.add(g.ghost, Eigen::Matrix<double, D, 1>(w * (s.uViscous[g.j] - t.u)));
    }
    double scale(const PairTarget<D>&) const override { return k_; }
    int channel() const override { return channel_; }
    std::string summary() const override { return "relative drag, k = " + std::to_string(k_); }

private:
    double k_;
    int channel_;
};

const bool registered = registerPairTerm<RelativeDrag>("relativeDrag", "WN_relativeDrag", true);

// The fitted p(y = 0) of p = a + b y (testHydrostatic's fit) over the particles more than 2 dx below
// the highest, away from the free surface's truncated kernels.
double bottomPressure(const ParticleSet& set, double dx)
{
    double yMax = -HUGE_VAL;
    for (const vector& x : set.positions()) yMax = std::max(yMax, x[1] - 2 * dx);
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        const double y = set.positions()[i][1];
        if (y > yMax) continue;
        const Eigen::Vector2d row(1.0, y);
        A += row * row.transpose();
        b += row * set.scalarField("p")[i];
    }
    return A.ldlt().solve(b)[0];
}

// The weight per unit width of the water over the floor's width, g sum(m) / W: the bottom pressure
// rho0 g H of a column at rest, whatever its compression (its mass, not its height, sets the weight).
double weightPerWidth(const ParticleSet& set, const Tank& tank, double g)
{
    double m = 0;
    for (const double mi : set.scalarField("m")) m += mi;
    return g * m / (tank.max[0] - tank.min[0]);
}

ParticleSet fluidOf(const fs::path& caseDir, const TimeDir& time)
{
    for (const ParticleSet& set : readTimeFolder(caseDir, time.name))
        if (set.name() == "fluid") return set;
    throw IOError((caseDir / time.name).string(), 0, "fluid", "no particle set 'fluid'");
}

int check(int argc, char** argv)
{
    Application app("externalTermCheck", "A pair term built against an installed sloshSPH, run on a still-water case.", true);
    if (!app.parse(argc, argv)) return 0;
    const fs::path caseDir = app.casePath();
    const Tank tank = readTank(caseDir);
    const FlowSettings settings = readFlowSettings(caseDir, tank);
    const double g = settings.gravity.norm();
    bool ok = registered;

    // 1. The installed sphFlow's time folders after the start: their mean bottom pressure against
    // hydrostatics within testHydrostatic's bound, 1 % of rho0 g H (there over the last fifth of the run,
    // here over the written instants: acoustic waves of period 2H/c0 ride on each).
    const auto times = listTimes(caseDir);
    double sum = 0;
    int n = 0;
    for (const TimeDir& time : times)
    {
        if (time.value == times.front().value) continue;
        const ParticleSet set = fluidOf(caseDir, time);
        const double ratio = bottomPressure(set, tank.dx) / weightPerWidth(set, tank, g);
        std::cout << "time " << time.name << ": bottom p / (rho0 g H) = " << ratio << "\n";
        sum += ratio;
        ++n;
    }
    std::cout << "mean over " << n << " times: " << sum / n << "\n";
    if (!(n > 0 && std::abs(sum / n - 1) < 0.01))
    {
        std::cout << "FAILED: the bottom pressure is not rho0 g H within 1 %\n";
        ok = false;
    }
    const TimeDir last = times.back();
    const ParticleSet fluid = fluidOf(caseDir, last);

    // 2. The term from system/sphSchemes, run on for 50 steps from that state.
    if (settings.schemes.runtimeTerms.size() != 1 || settings.schemes.summary().find("relativeDrag") == std::string::npos)
    {
        std::cout << "FAILED: system/sphSchemes does not select the relativeDrag term:\n" << settings.schemes.summary();
        return 1;
    }
    std::cout << "Terms:\n" << settings.schemes.summary();
    if (tank.dimension != 2) throw IOError((caseDir / "constant/tank").string(), 0, "dimension", "expected a 2D tank");
    FlowSolver<2> solver(settings, fluid);
    const int channel = pairTermTypes().at("relativeDrag").channel;
    double t = last.value;
    for (int step = 0; step < 50; ++step) t += solver.step(t, HUGE_VAL);
    const double W = solver.works()[channel];
    std::cout << "after 50 steps to time " << t << ": work of WN_relativeDrag = " << W << " J/m\n";
    // The spurious velocities of a still tank are small but not zero, so a term that is computed
    // dissipates something, and a drag never gives energy back.
    if (!(W < 0))
    {
        std::cout << "FAILED: the term's work is not negative: it was not computed in the pair loop\n";
        ok = false;
    }
    if (!ok) return 1;
    return app.end();
}

} // namespace

int main(int argc, char** argv)
{
    return runMain([&] { return check(argc, argv); });
}
