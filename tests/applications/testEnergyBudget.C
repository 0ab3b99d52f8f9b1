// energyBudget: the analysis functions (energyBudget.H) on synthetic energy.dat files with known works,
// split over restart folders that overlap, and the program itself.
//
// The synthetic run (0 <= t <= 12 s, rows every h = 0.01 s): two impacts, Gaussians in time,
//   PV     = -(g1 + g2),            g_k = A_k N(t; mu_k, s_k), N the normal density
//   PVturb = -cTurb g1              (turbulence in the first impact only)
//   PN     = -cDiff (g1 + g2) - b   (density diffusion and a constant shifting background)
//   Pext   = P0,   residual = r0 sin(pi t / T),   EC = 0.05 (1 - cos t),
//   EM     = EM0 + Wext + WV + WVturb + WN + residual - EC (so that the file's residual is the true one),
// and every work is the exact integral of its power (normal CDFs), so the expected numbers are closed forms.
#include "programRunner.H"
#include "dictionary.H"
#include "energyBudget.H"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const std::string program = std::string(SLOSHSPH_BIN_DIR) + "/energyBudget";

const char* const header = "# time\tEK\tEP\tEC\tEM\tWext\tWV\tWVturb\tWN_diffusion\tWN_shifting\tWN_tensile\t"
                           "WN_artificial\tWN_wall\tWN\tresidual\tPext\tPV\tPVturb\tPN_diffusion\tPN_shifting\t"
                           "PN_tensile\tPN_artificial\tPN_wall\tPN";

// The header with the run-time channels after the built-in ones, as the function object writes them.
std::string runtimeHeader()
{
    std::string text = header;
    text.insert(text.find("\tWN\t"), "\tWN_drag\tWfriction");
    text.insert(text.find("\tPN", text.find("PN_wall")), "\tPN_drag\tPfriction");
    return text;
}

constexpr double pi = 3.14159265358979323846;
constexpr double T = 12, h = 0.01;
constexpr double A1 = 2, mu1 = 3, s1 = 0.3;  // first impact: sharp
constexpr double A2 = 3, mu2 = 8, s2 = 0.5;  // second impact: wider, lower peak
constexpr double cTurb = 0.5, cDiff = 0.25, b = 0.02, r0 = 1e-3, EM0 = 10;

double density(double t, double mu, double s) { return std::exp(-0.5 * (t - mu) * (t - mu) / (s * s)) / (s * std::sqrt(2 * pi)); }
double cdf(double t, double mu, double s) { return 0.5 * std::erfc(-(t - mu) / (s * std::sqrt(2.0))); }

struct Model
{
    double P0 = 0.5;  // constant external power
    // Run-time channels (runtimePairTerm.H) when set: WN_drag, numerical, at the constant power -qDrag, and
    // Wfriction, physical, at -qFriction, as a solver with those terms registered writes them.
    bool runtimeChannels = false;
    double qDrag = 0.03, qFriction = 0.01;

    double g1(double t) const { return A1 * density(t, mu1, s1); }
    double g2(double t) const { return A2 * density(t, mu2, s2); }
    // Cumulative from t = 0, so that every work starts at exactly 0.
    double G1(double t) const { return A1 * (cdf(t, mu1, s1) - cdf(0, mu1, s1)); }
    double G2(double t) const { return A2 * (cdf(t, mu2, s2) - cdf(0, mu2, s2)); }

    // The dissipated energy of each channel up to t (-W), in dissipationChannels() order.
    std::vector<double> dissipated(double t) const
    {
        const double G = G1(t) + G2(t);
        return {G, cTurb * G1(t), cDiff * G, b * t, 0, 0, 0, cDiff * G + b * t};
    }
    double rate(double t) const { return (1 + cTurb + cDiff) * g1(t) + (1 + cDiff) * g2(t) + b; }  // D(t)
    double residual(double t) const { return r0 * std::sin(pi * t / T); }
    double EC(double t) const { return 0.05 * (1 - std::cos(t)); }
    double energyChange(double t) const  // EM + EC - EM0 - EC0
    {
        const auto d = dissipated(t);
        return P0 * t - (d[0] + d[1] + d[7]) + residual(t);
    }

    // One row as the function object writes it; `stale` spoils it (rows a restart must replace).
    std::string row(double t, bool stale = false) const
    {
        const auto d = dissipated(t);
        const double WV = -d[0] - (stale ? 100 : 0), WVturb = -d[1], WNd = -d[2], WNs = -d[3];
        const double PV = -(g1(t) + g2(t)) - (stale ? 100 : 0), PVturb = -cTurb * g1(t);
        const double PNd = -cDiff * (g1(t) + g2(t)), PNs = -b;
        const double WDrag = runtimeChannels ? -qDrag * t : 0, WFriction = runtimeChannels ? -qFriction * t : 0;
        const double WN = WNd + WNs + WDrag, PN = PNd + PNs + (runtimeChannels ? -qDrag : 0);
        const double EC = this->EC(t);
        const double EM = EM0 + P0 * t + WV + WVturb + WN + WFriction + residual(t) - EC;
        const double EK = 1 + 0.1 * std::sin(t);
        std::ostringstream os;
        os << std::setprecision(15);
        std::vector<double> v{t, EK, EM - EK, EC, EM, P0 * t, WV, WVturb, WNd, WNs, 0, 0, 0};
        if (runtimeChannels) v.insert(v.end(), {WDrag, WFriction});
        v.insert(v.end(), {WN, residual(t), P0, PV, PVturb, PNd, PNs, 0, 0, 0});
        if (runtimeChannels) v.insert(v.end(), {-qDrag, -qFriction});
        v.push_back(PN);
        for (std::size_t k = 0; k < v.size(); ++k) os << (k ? "\t" : "") << v[k];
        return os.str();
    }

    // energy.dat for rows i0 .. i1 (t = i h); rows from `staleFrom` on are spoiled.
    std::string file(int i0, int i1, int staleFrom = 1 << 30) const
    {
        std::string text = runtimeChannels ? runtimeHeader() + "\n" : std::string(header) + "\n";
        for (int i = i0; i <= i1; ++i) text += row(i * h, i >= staleFrom) + "\n";
        return text;
    }
};

// Where D(t) = threshold next to the peak at mu, on the side `sign` (bisection on the closed form).
double crossing(const Model& m, double threshold, double mu, double sign)
{
    double inside = mu, outside = mu + sign * 3;
    for (int k = 0; k < 200; ++k)
    {
        const double mid = 0.5 * (inside + outside);
        (m.rate(mid) > threshold ? inside : outside) = mid;
    }
    return 0.5 * (inside + outside);
}

using sph::testing::readFile;

class EnergyBudgetTest : public ::testing::Test
{
protected:
    fs::path case_;
    Model model_;

    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        case_ = fs::temp_directory_path() / ("sloshSPH-testEnergyBudget-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(case_);
        fs::create_directories(case_);
    }

    void TearDown() override { fs::remove_all(case_); }

    fs::path write(const fs::path& relative, const std::string& text) const
    {
        const fs::path file = case_ / relative;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

    // Three runs: 0 -> 5.5 (the last 51 rows re-run by the restart from 5), 5 -> 10 and 10 -> 12 (first row
    // repeating the time where the run before stopped). Lexically "10" sorts before "5": numerical sort only.
    void writeRestartedRun(const std::string& function = "energy") const
    {
        const fs::path dir = fs::path("postProcessing") / function;
        write(dir / "0/energy.dat", model_.file(0, 550, 500));
        write(dir / "5/energy.dat", model_.file(500, 1000));
        write(dir / "10/energy.dat", model_.file(1000, 1200));
        fs::create_directories(case_ / dir / "notATime");  // ignored
    }

    // The IOError that reading this case's energy output throws (a test failure when none is thrown).
    sph::IOError readError(const std::string& what) const
    {
        try
        {
            sph::readEnergySeries(case_ / "postProcessing/energy");
        }
        catch (const sph::IOError& e)
        {
            return e;
        }
        ADD_FAILURE() << "no error on " << what;
        return sph::IOError("", 0, "", "");
    }

    sph::testing::ProgramOutput run(const std::string& arguments) const
    {
        return sph::testing::runCaptured(program + " -case " + case_.string() + " " + arguments, case_);
    }
};

// name -> value of budget.csv
std::map<std::string, double> readBudgetCsv(const fs::path& file)
{
    std::map<std::string, double> values;
    std::istringstream in(readFile(file));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line))
    {
        const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1);
        values[line.substr(0, c1)] = std::atof(line.substr(c1 + 1, c2 - c1 - 1).c_str());
    }
    return values;
}

} // namespace

TEST_F(EnergyBudgetTest, MergesRestartFoldersInNumericalOrder)
{
    writeRestartedRun();
    const sph::EnergySeries s = sph::readEnergySeries(case_ / "postProcessing/energy");
    ASSERT_EQ(s.sources.size(), 3u);
    EXPECT_EQ(s.sources[0].file.parent_path().filename(), "0");
    EXPECT_EQ(s.sources[1].file.parent_path().filename(), "5");
    EXPECT_EQ(s.sources[2].file.parent_path().filename(), "10");
    EXPECT_EQ(s.sources[1].replaced, 51u);  // 5.00 .. 5.50 of the first run
    EXPECT_EQ(s.sources[2].replaced, 1u);   // the repeated row at 10
    ASSERT_EQ(s.size(), 1201u);
    for (std::size_t i = 0; i < s.size(); ++i) ASSERT_NEAR(s.time(i), i * h, 1e-12) << "row " << i;
    // Every row, the overlaps included, is the later run's: none of the spoiled ones is left.
    const std::vector<double> WV = s.column("WV");
    for (std::size_t i = 0; i < s.size(); ++i) ASSERT_NEAR(WV[i], -model_.dissipated(i * h)[0], 1e-12) << "row " << i;
    EXPECT_TRUE(s.warnings.empty());
}

TEST_F(EnergyBudgetTest, MergeRule)
{
    // A later run replaces the earlier rows from its first time on, also when it starts at 0.
    const fs::path a = write("a.dat", model_.file(0, 10)), b1 = write("b.dat", model_.file(4, 20));
    sph::EnergySeries s = sph::readEnergyFile(a);
    sph::mergeEnergySeries(s, sph::readEnergyFile(b1));
    ASSERT_EQ(s.size(), 21u);
    EXPECT_EQ(s.sources.back().replaced, 7u);
    sph::mergeEnergySeries(s, sph::readEnergyFile(write("c.dat", model_.file(0, 3))));
    EXPECT_EQ(s.size(), 4u);
    EXPECT_EQ(s.sources.back().replaced, 21u);
    // Different columns cannot be merged: one more column than the function object writes.
    std::string other = model_.file(30, 31);
    std::string extended;
    std::istringstream lines(other);
    for (std::string line; std::getline(lines, line);) extended += line + (line[0] == '#' ? "\textra" : "\t0") + "\n";
    const sph::EnergySeries wider = sph::readEnergyFile(write("wider.dat", extended));
    EXPECT_EQ(wider.columns.back(), "extra");
    EXPECT_THROW(sph::mergeEnergySeries(s, wider), sph::IOError);
}

// A run started by a build without the particle repulsion and resumed by one with it: its
// postProcessing/energy/<time>/ folders differ by WN_repulsion and PN_repulsion, which the earlier
// rows lack because the channel did not exist (zero). They merge, in either order, into the wider
// columns with those rows zero and every other column where it was; any other difference is an error.
TEST_F(EnergyBudgetTest, FoldersWithAndWithoutTheParticleRepulsionMerge)
{
    // The function object's layout now: WN_repulsion before WN, PN_repulsion before PN (the last).
    auto withRepulsion = [](const std::string& text) {
        std::string out;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);)
        {
            std::vector<std::string> f;
            std::istringstream fields(line);
            for (std::string x; std::getline(fields, x, '\t');) f.push_back(x);
            const bool head = line[0] == '#';
            const std::size_t iWN = 13, iPN = f.size() - 1;  // the header's WN and PN (24 columns)
            f.insert(f.begin() + static_cast<long>(iPN), head ? "PN_repulsion" : "0");
            f.insert(f.begin() + static_cast<long>(iWN), head ? "WN_repulsion" : "0");
            for (std::size_t k = 0; k < f.size(); ++k) out += (k ? "\t" : "") + f[k];
            out += "\n";
        }
        return out;
    };
    for (const bool oldFirst : {true, false})
    {
        const std::string older = model_.file(0, 10), newer = withRepulsion(model_.file(4, 20));
        sph::EnergySeries s = sph::readEnergyFile(write("first.dat", oldFirst ? older : newer));
        ASSERT_NO_THROW(sph::mergeEnergySeries(s, sph::readEnergyFile(write("second.dat", oldFirst ? newer : older))));
        ASSERT_TRUE(s.has("WN_repulsion"));
        ASSERT_TRUE(s.has("PN_repulsion"));
        EXPECT_EQ(s.columns.size(), 26u);
        ASSERT_EQ(s.size(), oldFirst ? 21u : 11u);  // the later file replaces from its first time on
        const std::vector<double> WV = s.column("WV"), WN = s.column("WN"), PN = s.column("PN"), W = s.column("WN_repulsion");
        for (std::size_t i = 0; i < s.size(); ++i)
        {
            const double t = s.time(i);
            ASSERT_NEAR(t, i * h, 1e-12) << "row " << i;
            ASSERT_NEAR(WV[i], -model_.dissipated(t)[0], 1e-12) << "row " << i;
            ASSERT_NEAR(WN[i], -model_.dissipated(t)[7], 1e-12) << "row " << i;
            ASSERT_NEAR(PN[i], -cDiff * (model_.g1(t) + model_.g2(t)) - b, 1e-12) << "row " << i;
            ASSERT_EQ(W[i], 0.0) << "row " << i;
        }
    }
    // Any other difference is still an error: an earlier file with run-time channels (WN_drag,
    // Wfriction) that the later one lacks.
    Model withDrag = model_;
    withDrag.runtimeChannels = true;
    sph::EnergySeries s = sph::readEnergyFile(write("drag.dat", withDrag.file(0, 10)));
    EXPECT_THROW(sph::mergeEnergySeries(s, sph::readEnergyFile(write("new.dat", withRepulsion(model_.file(4, 20))))), sph::IOError);
}

TEST_F(EnergyBudgetTest, BudgetTotalsAndShares)
{
    writeRestartedRun();
    const sph::EnergySeries s = sph::readEnergySeries(case_ / "postProcessing/energy");
    const sph::EnergyBudget budget = sph::computeEnergyBudget(s);
    // Works are columns: the totals are the closed forms up to the 15 digits the rows were written with.
    const double tol = 1e-11;
    const std::vector<double> d = model_.dissipated(T);
    const double total = d[0] + d[1] + d[7];
    EXPECT_NEAR(total, 5 + 1 + 1.25 + 0.24, 1e-12);  // A1 + A2, cTurb A1, cDiff (A1 + A2), b T
    EXPECT_DOUBLE_EQ(budget.tStart, 0);
    EXPECT_DOUBLE_EQ(budget.tEnd, T);
    EXPECT_NEAR(budget.wextEnd, model_.P0 * T, tol);
    EXPECT_NEAR(budget.wextMaxAbs, model_.P0 * T, tol);
    EXPECT_NEAR(budget.dissipatedTotal, total, tol);
    // The model's file is one written before the particle repulsion's WN_repulsion existed (the last
    // built-in channel): energyBudget still reads it, with every channel but that one.
    std::vector<std::string> expected = sph::dissipationChannels();
    expected.erase(std::find(expected.begin(), expected.end(), "WN_repulsion"));
    ASSERT_EQ(budget.channels.size(), expected.size());
    for (std::size_t c = 0; c < d.size(); ++c)
    {
        EXPECT_EQ(budget.channels[c].name, expected[c]);
        EXPECT_NEAR(budget.channels[c].dissipated, d[c], tol) << budget.channels[c].name;
        EXPECT_NEAR(budget.channels[c].share, d[c] / total, tol) << budget.channels[c].name;
    }
    EXPECT_NEAR(budget.dEC, model_.EC(T), tol);
    EXPECT_NEAR(budget.dEM, model_.energyChange(T) - model_.EC(T), tol);
    // The residual peaks at T / 2, a row.
    EXPECT_NEAR(budget.residualMaxAbs, r0, 1e-14);
    EXPECT_NEAR(budget.residualMaxTime, T / 2, 1e-12);
    EXPECT_EQ(budget.residualReference, "max|Wext|");
    EXPECT_NEAR(budget.residualRelative, r0 / (model_.P0 * T), 1e-12);
}

TEST_F(EnergyBudgetTest, WithoutExternalWorkTheResidualIsRelativeToTheEnergyChange)
{
    model_.P0 = 0;
    write("postProcessing/energy/0/energy.dat", model_.file(0, 1200));
    const sph::EnergyBudget budget = sph::computeEnergyBudget(sph::readEnergySeries(case_ / "postProcessing/energy"));
    EXPECT_EQ(budget.wextMaxAbs, 0);
    EXPECT_EQ(budget.residualReference, "max|EM+EC-EM0-EC0|");
    double maxChange = 0;
    for (int i = 0; i <= 1200; ++i) maxChange = std::max(maxChange, std::abs(model_.energyChange(i * h)));
    EXPECT_NEAR(budget.energyChangeMaxAbs, maxChange, 1e-11);
    EXPECT_NEAR(budget.residualRelative, r0 / maxChange, 1e-12);
}

TEST_F(EnergyBudgetTest, FindsTheTwoImpactEvents)
{
    writeRestartedRun();
    const sph::EnergySeries s = sph::readEnergySeries(case_ / "postProcessing/energy");
    const sph::EnergyBudget budget = sph::computeEnergyBudget(s);
    const sph::ImpactEvents e = sph::findImpactEvents(s, 0.1, budget);

    // The largest rate is the first peak, a row.
    EXPECT_NEAR(e.maxRate, model_.rate(mu1), 1e-12);
    EXPECT_NEAR(e.maxRateTime, mu1, 1e-12);
    const double threshold = 0.1 * model_.rate(mu1);
    EXPECT_NEAR(e.threshold, threshold, 1e-12);
    ASSERT_EQ(e.events.size(), 2u);

    const double total = budget.dissipatedTotal;
    double shareSum = 0;
    const double mus[] = {mu1, mu2};
    for (int k = 0; k < 2; ++k)
    {
        const sph::ImpactEvent& ev = e.events[static_cast<std::size_t>(k)];
        SCOPED_TRACE("event " + std::to_string(k + 1));
        // An event closes where D falls below the release level, half the threshold by default.
        const double t0 = crossing(model_, threshold, mus[k], -1), t1 = crossing(model_, 0.5 * threshold, mus[k], +1);
        // The crossings are linear between rows: off by at most h^2/8 max|D''|/|D'| there, 7e-5 s for the
        // sharper first impact (s = 0.3 s: D''/D = 40 /s^2, D'/D = -7.2 /s at 2.15 s from the peak).
        EXPECT_NEAR(ev.start, t0, 1e-4);
        EXPECT_NEAR(ev.end, t1, 1e-4);
        // The peaks are rows and the Gaussians symmetric: the parabola's vertex is the row.
        EXPECT_NEAR(ev.peakTime, mus[k], 1e-9);
        EXPECT_NEAR(ev.peakRate, model_.rate(mus[k]), 1e-12);
        EXPECT_FALSE(ev.truncated);
        // Energies are differences of works at the bounds (Hermite between rows: O(h^4)), so their error is
        // the bounds' error times the rate there: 7e-5 s x 0.47 W = 3.3e-5 J at most per bound.
        const std::vector<double> d0 = model_.dissipated(t0), d1 = model_.dissipated(t1);
        ASSERT_EQ(ev.dissipated.size(), d0.size());
        for (std::size_t c = 0; c < d0.size(); ++c)
            EXPECT_NEAR(ev.dissipated[c], d1[c] - d0[c], 1e-4) << sph::dissipationChannels()[c];
        const double expected = (d1[0] + d1[1] + d1[7]) - (d0[0] + d0[1] + d0[7]);
        EXPECT_NEAR(ev.total, expected, 1e-4);
        EXPECT_NEAR(ev.share, expected / total, 2e-5);
        shareSum += ev.share;
    }
    // The first impact alone is turbulent; the background b is dissipated between the events too.
    EXPECT_GT(e.events[0].dissipated[1], 0.9);
    EXPECT_LT(std::abs(e.events[1].dissipated[1]), 1e-6);
    EXPECT_NEAR(e.share, shareSum, 1e-14);
    EXPECT_LT(e.share, 1);

    // A higher threshold narrows the events and keeps fewer of them.
    // The second peak is 0.644 of the first.
    const sph::ImpactEvents high = sph::findImpactEvents(s, 0.7, budget);
    ASSERT_EQ(high.events.size(), 1u);
    EXPECT_NEAR(high.events[0].peakTime, mu1, 1e-9);
    EXPECT_THROW(sph::findImpactEvents(s, 1.5, budget), std::runtime_error);
    EXPECT_THROW(sph::findImpactEvents(s, 0.1, budget, 0), std::runtime_error);
    EXPECT_THROW(sph::findImpactEvents(s, 0.1, budget, 1.5), std::runtime_error);
}

TEST(EnergyBudgetEvents, RingingAroundTheThresholdIsOneEvent)
{
    // One impact whose rate rings: D = G(t) (1 + 0.3 sin(2 pi t / 0.01)), G a Gaussian peak of width
    // 0.05 s at t = 0.5 s, rows every 1e-3 s. Near the threshold (10 % of the peak) D crosses it up and
    // down with every ring; once above it, D stays above 0.7/1.3 = 0.54 of it while G rises, above the
    // release level of one half.
    sph::EnergySeries s;
    // Every column computeEnergyBudget reads; all zero but the laminar channel's work and power.
    s.columns = {"time", "EM", "EC", "residual"};
    std::vector<std::string> works = {"Wext", "WV", "WVturb", "WN"};
    for (const auto& c : sph::dissipationChannels())
        if (std::find(works.begin(), works.end(), c) == works.end()) works.push_back(c);
    for (const auto& w : works)
    {
        s.columns.push_back(w);
        s.columns.push_back("P" + w.substr(1));
    }
    const std::size_t iWV = s.index("WV"), iPV = s.index("PV");
    const double mu = 0.5, sigma = 0.05;
    auto rate = [&](double t) { return std::exp(-0.5 * std::pow((t - mu) / sigma, 2)) * (1 + 0.3 * std::sin(2 * M_PI * t / 0.01)); };
    double W = 0;
    for (int k = 0; k <= 1000; ++k)
    {
        const double t = 1e-3 * k;
        if (k > 0) W -= 0.5e-3 * (rate(t - 1e-3) + rate(t));  // trapezoidal: workAt only needs consistent rows
        std::vector<double> row(s.columns.size(), 0.0);
        row[0] = t;
        row[iWV] = W;
        row[iPV] = -rate(t);
        s.rows.push_back(row);
    }
    const sph::EnergyBudget budget = sph::computeEnergyBudget(s);
    // Without hysteresis (release 1) the ringing splits the impact into several events...
    const sph::ImpactEvents split = sph::findImpactEvents(s, 0.1, budget, 1.0);
    EXPECT_GT(split.events.size(), 2u);
    // ...with the default release level it is one, which holds nearly all of the dissipation (beyond
    // its bounds, 2.1 sigma and more from the peak, lies under 4 % of a Gaussian's area).
    const sph::ImpactEvents one = sph::findImpactEvents(s, 0.1, budget);
    ASSERT_EQ(one.events.size(), 1u);
    EXPECT_LT(one.events[0].start, mu - 2 * sigma);
    EXPECT_GT(one.events[0].end, mu + 2 * sigma);
    EXPECT_GT(one.events[0].share, 0.96);
    EXPECT_LE(one.events[0].share, 1.0 + 1e-12);
    // Merging the bursts instead (no hysteresis, merge gap of a ring period) joins them into one event
    // from the first up-crossing to the last down-crossing, with the largest burst's peak.
    const sph::ImpactEvents merged = sph::findImpactEvents(s, 0.1, budget, 1.0, 0.01);
    ASSERT_EQ(merged.events.size(), 1u);
    EXPECT_DOUBLE_EQ(merged.events[0].start, split.events.front().start);
    EXPECT_DOUBLE_EQ(merged.events[0].end, split.events.back().end);
    double peak = 0;
    for (const auto& ev : split.events) peak = std::max(peak, ev.peakRate);
    EXPECT_DOUBLE_EQ(merged.events[0].peakRate, peak);
    // Its energy is that of the whole interval, gaps included: at least the sum of the bursts'.
    double bursts = 0;
    for (const auto& ev : split.events) bursts += ev.total;
    EXPECT_GE(merged.events[0].total, bursts);
    EXPECT_THROW(sph::findImpactEvents(s, 0.1, budget, 1.0, -1), std::runtime_error);
}

TEST_F(EnergyBudgetTest, WorkAtInterpolatesWithThePowers)
{
    write("postProcessing/energy/0/energy.dat", model_.file(0, 1200));
    const sph::EnergySeries s = sph::readEnergySeries(case_ / "postProcessing/energy");
    // Between rows, where WV bends most (at the inflection of the first impact): Hermite is O(h^4).
    for (double t : {mu1 - s1 + 0.0037, mu1 + 0.0051, 7.123})
        EXPECT_NEAR(sph::workAt(s, "WV", t), -model_.dissipated(t)[0], 1e-7) << t;
    EXPECT_DOUBLE_EQ(sph::workAt(s, "WV", -1), s.rows.front()[s.index("WV")]);  // clamped
}

TEST_F(EnergyBudgetTest, MalformedRowsAreIOErrorsNamingFileAndLine)
{
    // Line 1 header, lines 2-4 rows; line 5 misses its last column.
    std::string text = model_.file(0, 2);
    std::string bad = model_.row(3 * h);
    bad.erase(bad.rfind('\t'));
    fs::path file = write("postProcessing/energy/0/energy.dat", text + bad + "\n" + model_.row(4 * h) + "\n");
    {
        const sph::IOError e = readError("a short row");
        EXPECT_EQ(fs::path(e.file()), file);
        EXPECT_EQ(e.line(), 5);
        EXPECT_NE(e.message().find("expected 24 columns"), std::string::npos) << e.what();
    }

    // Line 4: not a number in the WV column.
    std::string row = model_.row(2 * h);
    std::size_t at = 0;
    for (int k = 0; k < 6; ++k) at = row.find('\t', at) + 1;
    row.replace(at, row.find('\t', at) - at, "1.5abc");
    file = write("postProcessing/energy/0/energy.dat", model_.file(0, 1) + row + "\n");
    {
        const sph::IOError e = readError("a field that is not a number");
        EXPECT_EQ(e.line(), 4);
        EXPECT_NE(e.message().find("(WV): '1.5abc' is not a finite number"), std::string::npos) << e.what();
    }

    // No header; a time that goes back; no folder at all.
    write("postProcessing/energy/0/energy.dat", model_.row(0) + "\n");
    EXPECT_THROW(sph::readEnergySeries(case_ / "postProcessing/energy"), sph::IOError);
    write("postProcessing/energy/0/energy.dat", model_.file(5, 6) + model_.row(h) + "\n");
    EXPECT_THROW(sph::readEnergySeries(case_ / "postProcessing/energy"), sph::IOError);
    try
    {
        sph::readEnergySeries(case_ / "postProcessing/none");
        FAIL() << "no error on a missing folder";
    }
    catch (const sph::IOError& e)
    {
        EXPECT_EQ(fs::path(e.file()), case_ / "postProcessing/none");
    }
}

// What a run stopped by a full disk leaves: the last row cut short. It is dropped with a warning naming
// the file and the line; the rows before it are read as they are.
TEST_F(EnergyBudgetTest, ATornLastRowIsDroppedWithAWarning)
{
    const std::string whole = model_.file(0, 10);  // line 1 header, lines 2-12 rows
    const std::string row = model_.row(11 * h);
    struct Torn
    {
        std::string name, tail;
    };
    // Cut after 15 of the 24 columns; inside a number ("1.2e"), with and without its newline; inside the
    // last column, where the count is right but the newline is missing.
    std::size_t at = 0;
    for (int k = 0; k < 15; ++k) at = row.find('\t', at) + 1;
    const std::string inExponent = model_.row(11 * h).substr(0, at) + "1.2e";
    const std::vector<Torn> cases{{"fewerColumns", row.substr(0, at - 1)},
                                  {"fewerColumnsWithNewline", row.substr(0, at - 1) + "\n"},
                                  {"insideANumber", inExponent},
                                  {"insideANumberWithNewline", inExponent + "\n"},
                                  {"lastColumn", row.substr(0, row.size() - 3)}};
    for (const Torn& c : cases)
    {
        SCOPED_TRACE(c.name);
        const fs::path file = write("postProcessing/energy/0/energy.dat", whole + c.tail);
        sph::EnergySeries s;
        ASSERT_NO_THROW(s = sph::readEnergySeries(case_ / "postProcessing/energy"));
        ASSERT_EQ(s.size(), 11u);
        EXPECT_NEAR(s.time(10), 10 * h, 1e-12);
        ASSERT_EQ(s.warnings.size(), 1u);
        EXPECT_NE(s.warnings[0].find(file.string() + ":13: dropped the last row"), std::string::npos) << s.warnings[0];
    }
    // Blank lines after the torn row do not make it a row in the middle.
    write("postProcessing/energy/0/energy.dat", whole + row.substr(0, at - 1) + "\n\n  \n");
    EXPECT_EQ(sph::readEnergySeries(case_ / "postProcessing/energy").size(), 11u);
    // No cut leaves more columns than the header, or a bad field before the last one: errors even when last.
    write("postProcessing/energy/0/energy.dat", whole + row + "\t0\n");
    EXPECT_THROW(sph::readEnergySeries(case_ / "postProcessing/energy"), sph::IOError);
    write("postProcessing/energy/0/energy.dat", whole + "1.2e" + row.substr(row.find('\t')) + "\n");
    EXPECT_THROW(sph::readEnergySeries(case_ / "postProcessing/energy"), sph::IOError);
}

TEST_F(EnergyBudgetTest, ProgramWarnsOfATornLastRowAndGoesOn)
{
    writeRestartedRun();
    // The first run's file, cut in its last row as a full disk cuts it.
    const fs::path first = case_ / "postProcessing/energy/0/energy.dat";
    const std::string text = readFile(first);
    write("postProcessing/energy/0/energy.dat", text.substr(0, text.size() - 40));
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.err.find("Warning: " + first.string() + ":552: dropped the last row"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("Energy budget from t = 0 to 12"), std::string::npos) << r.out;
}

TEST_F(EnergyBudgetTest, ProgramWritesTheBudgetEventsAndPlots)
{
    ASSERT_TRUE(fs::exists(program)) << program << " is not built (cmake --build ... --target energyBudget)";
    writeRestartedRun();
    write("constant/g", "FoamFile { version 2.0; format ascii; class dictionary; object g; }\n"
                        "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    write("constant/motionProperties", "FoamFile { version 2.0; format ascii; class dictionary; object motionProperties; }\n"
                                       "frame tank;\nmotion { type slowdHeave; a0 58.86; lambda -0.2; omega 1.5; }\n");
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Energy budget from t = 0 to 12"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("replaces 51 rows"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nEnd\n"), std::string::npos);

    const fs::path dir = case_ / "postProcessing/energy";
    const auto budget = readBudgetCsv(dir / "budget.csv");
    const std::vector<double> d = model_.dissipated(T);
    EXPECT_NEAR(budget.at("dissipated_total"), d[0] + d[1] + d[7], 1e-8);
    EXPECT_NEAR(budget.at("dissipated_WN"), d[7], 1e-8);
    EXPECT_NEAR(budget.at("Wext_end"), model_.P0 * T, 1e-8);
    EXPECT_NEAR(budget.at("residual_relative"), r0 / (model_.P0 * T), 1e-12);

    const std::string events = readFile(dir / "events.csv");
    std::istringstream lines(events);
    std::vector<std::string> rows;
    for (std::string line; std::getline(lines, line);) rows.push_back(line);
    ASSERT_EQ(rows.size(), 3u) << events;  // header and two events
    EXPECT_EQ(rows[0].rfind("event,start,end,peakTime,peakRate,threshold,truncated,dissipated_WV", 0), 0u) << rows[0];
    EXPECT_EQ(rows[1].rfind("1,", 0), 0u);

    // The acceleration column is there (the case has a motion) and the script names both plots.
    const std::string series = readFile(dir / "budgetSeries.dat");
    EXPECT_NE(series.substr(0, series.find('\n')).find("\ta"), std::string::npos);
    const std::string script = readFile(dir / "budget.gp");
    EXPECT_NE(script.find("budget.png"), std::string::npos);
    EXPECT_NE(script.find("axes x1y2"), std::string::npos);

    if (std::system("command -v gnuplot > /dev/null 2>&1") == 0)
    {
        for (const char* png : {"budget.png", "dissipation.png"})
        {
            ASSERT_TRUE(fs::exists(dir / png)) << png << "\n" << r.err;
            EXPECT_GT(fs::file_size(dir / png), 10000u) << png;
            EXPECT_EQ(readFile(dir / png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
        }
    }
    else
    {
        EXPECT_NE(r.err.find("gnuplot not found"), std::string::npos) << r.err;
    }
}

TEST_F(EnergyBudgetTest, ProgramOptionsAndErrors)
{
    ASSERT_TRUE(fs::exists(program)) << program << " is not built (cmake --build ... --target energyBudget)";
    writeRestartedRun("sloshEnergy");
    auto r = run("-function sloshEnergy -threshold 0.7");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(case_ / "postProcessing/sloshEnergy/events.csv"));
    EXPECT_EQ(readFile(case_ / "postProcessing/sloshEnergy/events.csv").find("\n2,"), std::string::npos);  // one event

    // No output of the function object: a FATAL IO ERROR naming the folder.
    r = run("");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("FATAL IO ERROR"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find((case_ / "postProcessing/energy").string()), std::string::npos) << r.err;

    // A malformed row before the last (a short last row is a torn one, dropped): file and line.
    const fs::path file =
        write("postProcessing/energy/0/energy.dat", model_.file(0, 2) + "0.03\t1\t2\n" + model_.row(4 * h) + "\n");
    r = run("");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(file.string() + " at line 5"), std::string::npos) << r.err;

    r = run("-threshold 0");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("-threshold"), std::string::npos) << r.err;
}

// The files of a run without run-time channels are those of the program before it read the channels
// from the header: budget.csv and events.csv byte for byte as energyBudget at 38cd6c1 wrote them for
// this very run (no tolerance: the same sums in the same order).
TEST_F(EnergyBudgetTest, WithoutRunTimeChannelsTheCsvFilesAreAsBefore)
{
    ASSERT_TRUE(fs::exists(program)) << program << " is not built (cmake --build ... --target energyBudget)";
    writeRestartedRun();
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(readFile(case_ / "postProcessing/energy/budget.csv"), R"(quantity,value,share,note
tStart,0,,s
tEnd,12,,s
Wext_end,6,,external work put in at the end
Wext_maxAbs,6,,max over time of |Wext|
dissipated_WV,5,0.6675567423,
dissipated_WVturb,1,0.1335113485,
dissipated_WN_diffusion,1.25,0.1668891856,
dissipated_WN_shifting,0.24,0.03204272363,
dissipated_WN_tensile,0,0,
dissipated_WN_artificial,0,0,
dissipated_WN_wall,0,0,
dissipated_WN,1.49,0.1989319092,sum of the WN parts
dissipated_total,7.49,1,-(WV + WVturb + WN)
dEM,-1.497807302,,EM(end) - EM0
dEC,0.007807302063,,EC(end) - EC0
residual_maxAbs,0.001,,at t = 6
residual_relative,0.0001666666667,,relative to max|Wext|
)");
    EXPECT_EQ(readFile(case_ / "postProcessing/energy/events.csv"), R"(event,start,end,peakTime,peakRate,threshold,truncated,dissipated_WV,dissipated_WVturb,dissipated_WN_diffusion,dissipated_WN_shifting,dissipated_WN_tensile,dissipated_WN_artificial,dissipated_WN_wall,dissipated_WN,dissipated_total,share
1,2.35070114,3.744775946,3,4.674326605,0.4674326605,0,1.956517693,0.9782588466,0.4891294233,0.02788149613,0,0,0,0.5170109194,3.451787459,0.4608527983
2,7.025235052,9.148730946,8,3.012067103,0.4674326605,0,2.890763084,0,0.722690771,0.04246991787,0,0,0,0.7651606888,3.655923773,0.4881073128
)");
    EXPECT_NE(r.out.find("Closure: residual = (EM + EC - EM0 - EC0) - Wext - (WV + WVturb + WN)\n"), std::string::npos);
}

// A run-time pair term's channel (runtimePairTerm.H) is a pair of columns this program's registry has
// never heard of: WN_drag (numerical, a part of WN) and Wfriction (physical, beside WN) at constant
// powers. Each gets its row, its share and its events column, and the budget still closes.
TEST_F(EnergyBudgetTest, RunTimeChannelsAreReadFromTheHeader)
{
    model_.runtimeChannels = true;
    writeRestartedRun();
    const sph::EnergySeries s = sph::readEnergySeries(case_ / "postProcessing/energy");
    const std::vector<std::string> expected{"WV", "WVturb", "WN_diffusion", "WN_shifting", "WN_tensile", "WN_artificial",
                                            "WN_wall", "WN_drag", "Wfriction", "WN"};
    EXPECT_EQ(sph::dissipationChannels(s), expected);
    EXPECT_TRUE(sph::isNumericalChannel("WN_drag"));
    EXPECT_FALSE(sph::isNumericalChannel("Wfriction"));

    const sph::EnergyBudget budget = sph::computeEnergyBudget(s);
    const std::vector<double> d = model_.dissipated(T);
    const double drag = model_.qDrag * T, friction = model_.qFriction * T;
    const double total = d[0] + d[1] + d[7] + drag + friction;
    // The works are the file's columns, exact to its 15 digits.
    const double tol = 1e-9;
    ASSERT_EQ(budget.channels.size(), expected.size());
    EXPECT_NEAR(budget.channels[7].dissipated, drag, tol);
    EXPECT_NEAR(budget.channels[7].share, drag / total, tol);
    EXPECT_NEAR(budget.channels[8].dissipated, friction, tol);
    EXPECT_NEAR(budget.channels[9].dissipated, d[7] + drag, tol);  // WN holds the drag, not the friction
    EXPECT_NEAR(budget.dissipatedTotal, total, tol);
    // The closure from the table: what the energy did, less the external work, plus all that was
    // dissipated is the file's residual at the end (r0 sin(pi) = 0): a channel left out, or counted
    // twice, would leave 0.12 or 0.36 J here.
    EXPECT_NEAR(budget.dEM + budget.dEC - budget.wextEnd + budget.dissipatedTotal, model_.residual(T), tol);
    EXPECT_NEAR(budget.residualRelative, r0 / (model_.P0 * T), 1e-12);
    // D(t) carries the physical channel's power beside PN (which holds the drag's).
    const std::vector<double> D = sph::dissipationRate(s);
    EXPECT_NEAR(D[300], model_.rate(3.0) + model_.qDrag + model_.qFriction, 1e-9);

    ASSERT_TRUE(fs::exists(program)) << program << " is not built (cmake --build ... --target energyBudget)";
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("    WN_drag                         0.36    4.52 %\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("    Wfriction                       0.12    1.51 %\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("- Wext - (WV + WVturb + Wfriction + WN)\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("D(t) = -(PV + PVturb + Pfriction + PN)"), std::string::npos) << r.out;
    const auto csv = readBudgetCsv(case_ / "postProcessing/energy/budget.csv");
    EXPECT_NEAR(csv.at("dissipated_WN_drag"), drag, 1e-8);
    EXPECT_NEAR(csv.at("dissipated_Wfriction"), friction, 1e-8);
    EXPECT_NEAR(csv.at("dissipated_total"), total, 1e-8);
    const std::string events = readFile(case_ / "postProcessing/energy/events.csv");
    EXPECT_NE(events.find(",dissipated_WN_wall,dissipated_WN_drag,dissipated_Wfriction,dissipated_WN,"), std::string::npos)
        << events;
    const std::string series = readFile(case_ / "postProcessing/energy/budgetSeries.dat");
    EXPECT_NE(series.find("\t-Wfriction\t-WN\tresidual\tD\t-PV\t-PVturb\t-Pfriction\t-PN\t"), std::string::npos);
    EXPECT_NE(series.find("\t-PN_drag"), std::string::npos);
}

// A numerical channel not named WN_<term> would be counted in WN and again beside it; a work column
// without its power cannot be interpolated: both are errors naming the file, the line and the column.
TEST_F(EnergyBudgetTest, ChannelColumnsThatBreakTheNamingRuleAreIOErrors)
{
    std::string text = model_.file(0, 3);
    // WN of the third row (line 4) one larger than its parts.
    std::istringstream lines(text);
    std::vector<std::string> rows;
    for (std::string line; std::getline(lines, line);) rows.push_back(line);
    std::vector<std::string> fields;
    std::istringstream row(rows[3]);
    for (std::string f; std::getline(row, f, '\t');) fields.push_back(f);
    fields[13] = std::to_string(std::atof(fields[13].c_str()) + 1);
    rows[3].clear();
    for (std::size_t k = 0; k < fields.size(); ++k) rows[3] += (k ? "\t" : "") + fields[k];
    std::string spoiled;
    for (const auto& l : rows) spoiled += l + "\n";
    fs::path file = write("postProcessing/energy/0/energy.dat", spoiled);
    {
        const sph::IOError e = readError("a WN that is not the sum of its parts");
        EXPECT_EQ(fs::path(e.file()), file);
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.keyword(), "WN");
        EXPECT_NE(e.message().find("must be named WN_<term>"), std::string::npos) << e.what();
    }

    // Wfriction's power column missing from the header.
    model_.runtimeChannels = true;
    text = model_.file(0, 3);
    text.replace(text.find("\tPfriction"), 10, "");
    file = write("postProcessing/energy/0/energy.dat", text);
    {
        const sph::IOError e = readError("a work column without its power");
        EXPECT_EQ(e.line(), 1);
        EXPECT_EQ(e.keyword(), "Pfriction");
        EXPECT_NE(e.message().find("Wfriction has no power column Pfriction"), std::string::npos) << e.what();
    }
}

// Every channel of a device beyond the seed model (the particle repulsion) is printed under its own
// heading, after the model's channels and their total, with its share and the devices' sum; the total
// still includes it (it was booked).
TEST(EnergyBudgetDevices, ChannelsBeyondTheModelHaveTheirOwnHeading)
{
    sph::EnergyBudget b;
    b.channels = {{"WV", 1.0, 0.25}, {"WN_diffusion", 2.0, 0.5}, {"WN_repulsion", 1.0, 0.25}, {"WN", 3.0, 0.75}};
    b.dissipatedTotal = 4.0;
    std::ostringstream os;
    sph::printEnergyBudget(os, b);
    const std::string text = os.str();
    const auto heading = text.find("Devices beyond the model");
    ASSERT_NE(heading, std::string::npos) << text;
    const auto repulsion = text.find("WN_repulsion");
    EXPECT_GT(repulsion, heading) << text;  // only under the heading
    EXPECT_LT(text.find("WN_diffusion"), heading) << text;
    EXPECT_LT(text.find("total"), heading) << text;
    EXPECT_NE(text.find("devices (sum)"), std::string::npos) << text;
    EXPECT_NE(text.find("25.00 %", heading), std::string::npos) << text;
    // Without a device channel, no heading.
    b.channels.erase(b.channels.begin() + 2);
    std::ostringstream without;
    sph::printEnergyBudget(without, b);
    EXPECT_EQ(without.str().find("Devices beyond the model"), std::string::npos);
}
