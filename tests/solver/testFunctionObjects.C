// Function objects (controlDict functions { }): the run-time selection and time controls, and the
// probes, forces and surfaceElevation types against the exact hydrostatic state of a still tank, in 2D
// and 3D, driven as sphFlow drives them (after each step's first stage, through SolverFlowView).
#include "solverTestCases.H"

#include "energyFunctionObject.H"
#include "forces.H"
#include "functionObjectList.H"
#include "probes.H"
#include "solverFlowView.H"
#include "surfaceElevation.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

namespace fs = std::filesystem;

constexpr double rho0 = 1000, g = 9.81, nu = 1e-6;

fs::path tempCase(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("sloshSPH_testFunctionObjects_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// The numeric rows of a function object file ('#' lines skipped; "(x y z)" read as three numbers).
std::vector<std::vector<double>> readRows(const fs::path& file)
{
    std::ifstream is(file);
    EXPECT_TRUE(is.good()) << file;
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#') continue;
        for (char& c : line)
            if (c == '(' || c == ')') c = ' ';
        std::istringstream ls(line);
        std::vector<double> row;
        double v;
        while (ls >> v) row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

// Column means over the rows with time > tFrom.
std::vector<double> meanAfter(const std::vector<std::vector<double>>& rows, double tFrom)
{
    std::vector<double> sum;
    long n = 0;
    for (const auto& r : rows)
    {
        if (r[0] <= tFrom) continue;
        if (sum.empty()) sum.assign(r.size(), 0.0);
        for (std::size_t k = 0; k < r.size(); ++k) sum[k] += r[k];
        ++n;
    }
    for (double& s : sum) s /= static_cast<double>(std::max(n, 1L));
    return sum;
}

// A still tank with probes, floor forces and surface gauges, run with deltaSPH to endTime.
struct StillTank
{
    double H, width, dx, c0, endTime;
    std::vector<vector> probes;
    std::vector<vector> gauges;
};

template<int D>
void runStillTank(const StillTank& c, const fs::path& dir, double& weight)
{
    const double depth = D == 3 ? c.width : 0.0;
    const Tank tank = boxTank(D, c.dx, vector::Zero(), vector(c.width, 1.6 * c.H, depth), BoundaryType::wall);
    const vector gravity(0, -g, 0);
    const ParticleSet fluid = latticeFluid(tank, vector::Zero(), vector(c.width, c.H, depth), rho0, c.c0, gravity);
    FlowSolver<D> solver(makeSettings(tank, presetText("deltaSPH"), rho0, nu, c.c0, gravity), fluid);
    weight = 0;
    for (double m : solver.mass()) weight += m * g;

    auto points = [](const std::vector<vector>& ps) {
        std::ostringstream os;
        os << "(";
        for (const auto& p : ps) os << " (" << p[0] << " " << p[1] << " " << p[2] << ")";
        os << " )";
        return os.str();
    };
    const std::string text = "still { type probes; fields (p U kernelSum); probeLocations " + points(c.probes) + "; }\n"
                             "floor { type forces; patches (yMin); }\n"
                             "walls { type forces; patches (xMin xMax); }\n"
                             "wholeWall { type forces; patches (wall); }\n"
                             "gauges { type surfaceElevation; gaugeLocations " + points(c.gauges) + "; }\n";
    FunctionObjectList fos(Dictionary::parse(text, "<functions>"), FunctionObjectContext{dir, "0", 12});
    ASSERT_TRUE(fos.needsWallForces());
    solver.setRecordWallForces(true);
    double t = 0;
    long index = 0;
    while (t < c.endTime - 1e-12)
    {
        t += solver.step(t, c.endTime - t, [&] { fos.execute(SolverFlowView<D>(solver, t, index), false, false); });
        ++index;
    }
    fos.flush();
}

template<int D>
void checkStillTank(const StillTank& c, const std::string& name)
{
    const fs::path dir = tempCase(name);
    double weight = 0;
    runStillTank<D>(c, dir, weight);
    const double rhogH = rho0 * g * c.H;
    // Averaged over the second half: acoustic waves of period 2H/c0 ride on the pressure.
    const auto p = meanAfter(readRows(dir / "postProcessing/still/0/p"), 0.5 * c.endTime);
    ASSERT_EQ(p.size(), c.probes.size() + 1);
    for (std::size_t k = 0; k < c.probes.size(); ++k)
    {
        const double exact = rho0 * g * (c.H - c.probes[k][1]);
        std::cout << "probe " << k << " at y = " << c.probes[k][1] << ": p / (rho g H) = " << p[k + 1] / rhogH
                  << ", exact " << exact / rhogH << "\n";
        // The bound, 0.5 %, of the scale rho g H: the lattice's free surface lies within a
        // fraction of dx of H, and Shepard's interpolation of a linear field is exact up to O(h^2)
        // where the support is full (the probes are more than 2h from the floor and the surface).
        EXPECT_NEAR(p[k + 1] / rhogH, exact / rhogH, 0.005);
    }
    const auto sum = meanAfter(readRows(dir / "postProcessing/still/0/kernelSum"), 0.5 * c.endTime);
    for (std::size_t k = 0; k < c.probes.size(); ++k) EXPECT_NEAR(sum[k + 1], 1.0, 0.02) << "inside the fluid";

    const auto floor = meanAfter(readRows(dir / "postProcessing/floor/0/force.dat"), 0.5 * c.endTime);
    ASSERT_EQ(floor.size(), 10u);
    std::cout << "floor force / weight = " << -floor[2] / weight << ", viscous part " << floor[8] / weight << "\n";
    // The floor carries the water's weight (0.5 %, the bound): downward, total = pressure +
    // viscous, and no net sideways push.
    EXPECT_NEAR(-floor[2] / weight, 1.0, 0.005);
    EXPECT_NEAR(floor[1] + floor[2] + floor[3], floor[4] + floor[5] + floor[6] + floor[7] + floor[8] + floor[9], 1e-9 * weight);
    EXPECT_NEAR(floor[1] / weight, 0.0, 1e-3);
    // The side walls push on the water from both sides equally: their net force is nil.
    const auto walls = meanAfter(readRows(dir / "postProcessing/walls/0/force.dat"), 0.5 * c.endTime);
    EXPECT_NEAR(walls[1] / weight, 0.0, 1e-3);
    // The patch `wall` books every ghost pair once: the sum of the sides (the lid carries nothing).
    const auto whole = meanAfter(readRows(dir / "postProcessing/wholeWall/0/force.dat"), 0.5 * c.endTime);
    for (std::size_t k = 1; k < 10; ++k) EXPECT_NEAR(whole[k], floor[k] + walls[k], 1e-9 * weight) << "column " << k;

    const auto heights = meanAfter(readRows(dir / "postProcessing/gauges/0/height"), 0.5 * c.endTime);
    for (std::size_t k = 0; k < c.gauges.size(); ++k)
    {
        std::cout << "gauge " << k << ": height / H = " << heights[k + 1] / c.H << " ((h - H)/dx = "
                  << (heights[k + 1] - c.H) / c.dx << ")\n";
        // Where the kernel sum falls through 1/2 is the free surface to within a quarter spacing on a
        // lattice whose top layer sits dx/2 below H.
        EXPECT_NEAR(heights[k + 1], c.H, 0.25 * c.dx);
    }
    fs::remove_all(dir);
}

TEST(FunctionObjects, StillTankProbesForcesAndGauges2D)
{
    // H/dx = 20, c0 = 15 m/s; 0.3 s is 22 acoustic periods 2H/c0.
    StillTank c{0.1, 0.2, 0.005, 15.0, 0.3, {}, {}};
    c.probes = {vector(0.1, 0.03, 0), vector(0.1, 0.05, 0), vector(0.05, 0.07, 0)};
    c.gauges = {vector(0.1, 0, 0), vector(0.05, 0, 0)};
    checkStillTank<2>(c, "still2D");
}

TEST(FunctionObjects, StillTankProbesForcesAndGauges3D)
{
    // 8 x 10 x 8 particles (H/dx = 10), c0 = 10 m/s; 0.15 s is 10 acoustic periods. The probe sits at
    // mid-depth, the only place more than a support radius (0.03 m) from the floor and the surface.
    StillTank c{0.075, 0.06, 0.0075, 10.0, 0.15, {}, {}};
    c.probes = {vector(0.03, 0.0375, 0.03)};
    c.gauges = {vector(0.03, 0, 0.03)};
    checkStillTank<3>(c, "still3D");
}

// ---------------------------------------------------------------------------------------------------
// The time controls and the registry, on a view whose time is set by hand.
class ClockView : public FlowView
{
public:
    double t = 0;
    double time() const override { return t; }
    long timeIndex() const override { return 0; }
    int dimension() const override { return 2; }
    const Kernel& kernel() const override { return kernel_; }
    const Tank& tank() const override { return tank_; }
    vector wallOffset() const override { return vector::Zero(); }
    std::size_t size() const override { return 0; }
    vector position(std::size_t) const override { return vector::Zero(); }
    vector velocity(std::size_t) const override { return vector::Zero(); }
    double pressure(std::size_t) const override { return 0; }
    double density(std::size_t) const override { return rho0; }
    double mass(std::size_t) const override { return 0; }
    bool hasEnergies() const override { return false; }
    EnergyState energies() const override { return {}; }
    const ChannelArray& works() const override { return zero_; }
    const ChannelArray& powers() const override { return zero_; }
    bool hasWallForces() const override { return false; }
    WallForce wallForce(std::size_t, int) const override { return {}; }

private:
    Kernel kernel_{Kernel::Kind::wendlandC2, 2, 0.01};
    Tank tank_;
    ChannelArray zero_{};
};

// A type defined here, in one file, registered with one call: what a user's own type would be.
std::vector<double>* recorded = nullptr;
class RecordTimes : public FunctionObject
{
public:
    RecordTimes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
        : FunctionObject(name, dict, context), label_(dict.getWord("label"))
    {
    }
    std::string summary() const override { return "records " + label_; }

protected:
    void write(const FlowView& view) override { recorded->push_back(view.time()); }

private:
    std::string label_;
};

const bool recordTimesRegistered = [] {
    FunctionObject::addType("recordTimes", [](const std::string& n, const Dictionary& d, const FunctionObjectContext& c) {
        return std::unique_ptr<FunctionObject>(new RecordTimes(n, d, c));
    });
    return true;
}();

std::vector<double> timesWritten(const std::string& controls, const std::vector<double>& stepTimes,
                                 const std::vector<bool>& folderWritten = {})
{
    std::vector<double> times;
    recorded = &times;
    const fs::path dir = tempCase("controls");
    FunctionObjectList fos(Dictionary::parse("r { type recordTimes; label x; " + controls + " }", "<functions>"),
                           FunctionObjectContext{dir, "0", 6});
    ClockView view;
    for (std::size_t k = 0; k < stepTimes.size(); ++k)
    {
        view.t = stepTimes[k];
        const bool last = k + 1 == stepTimes.size();
        fos.execute(view, last, k < folderWritten.size() && folderWritten[k]);
    }
    fs::remove_all(dir);
    return times;
}

TEST(FunctionObjects, RegistryListsEveryTypeAndABadTypeNamesThem)
{
    const auto types = FunctionObject::typeNames();
    for (const char* t : {"energy", "probes", "forces", "surfaceElevation", "recordTimes"})
        EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
    const fs::path dir = tempCase("registry");
    try
    {
        FunctionObjectList(Dictionary::parse("a { type probe; }", "<functions>"), FunctionObjectContext{dir, "0", 6});
        FAIL() << "an unknown type was accepted";
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), "a/type");
        EXPECT_NE(std::string(e.what()).find("probes"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("recordTimes"), std::string::npos) << e.what();
    }
    // A misspelled keyword of a type is an error, not ignored.
    EXPECT_THROW(FunctionObjectList(Dictionary::parse("r { type recordTimes; label x; writeIntervall 2; }", "<f>"),
                                    FunctionObjectContext{dir, "0", 6}),
                 IOError);
    // adjustableRunTime would change the step sequence: refused, with the reason.
    try
    {
        FunctionObjectList(Dictionary::parse("r { type recordTimes; label x; writeControl adjustableRunTime; writeInterval 0.1; }", "<f>"),
                           FunctionObjectContext{dir, "0", 6});
        FAIL() << "adjustableRunTime was accepted";
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), "r/writeControl");
        EXPECT_NE(std::string(e.what()).find("runTime"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

TEST(FunctionObjects, TimeControls)
{
    const std::vector<double> steps{0, 0.03, 0.06, 0.09, 0.12, 0.15, 0.18, 0.21};
    // timeStep: every writeInterval-th call from the first, and the final one.
    EXPECT_EQ(timesWritten("writeControl timeStep; writeInterval 3;", steps), (std::vector<double>{0, 0.09, 0.18, 0.21}));
    // runTime: the first step at or after each multiple of 0.1, at its own time; and the final one.
    EXPECT_EQ(timesWritten("writeControl runTime; writeInterval 0.1;", steps), (std::vector<double>{0, 0.12, 0.21}));
    // timeStart and timeEnd bound the samples.
    EXPECT_EQ(timesWritten("timeStart 0.05; timeEnd 0.13;", steps), (std::vector<double>{0.06, 0.09, 0.12}));
    // writeTime: when the solver wrote a time folder; onEnd: the final call only.
    EXPECT_EQ(timesWritten("writeControl writeTime;", steps, {false, false, true, false, false, true}),
              (std::vector<double>{0.06, 0.15}));
    EXPECT_EQ(timesWritten("writeControl onEnd;", steps), (std::vector<double>{0.21}));
}

TEST(FunctionObjects, ProbeLocationsAreCheckedWithFileAndLine)
{
    const fs::path dir = tempCase("badProbes");
    try
    {
        FunctionObjectList(Dictionary::parse("p\n{\n type probes; fields (p);\n probeLocations ((0 0 0) (1 2));\n"
                                             " probeLocations2 1; }", "controlDict"),
                           FunctionObjectContext{dir, "0", 6});
        FAIL();
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), "p/probeLocations2");  // the points were fine (2D points allowed)
    }
    try
    {
        FunctionObjectList(Dictionary::parse("p\n{\n type probes; fields (p);\n probeLocations ((0 0 0) (1 2 3 4));\n}",
                                             "controlDict"),
                           FunctionObjectContext{dir, "0", 6});
        FAIL();
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.file(), "controlDict");
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.keyword(), "p/probeLocations");
        EXPECT_NE(std::string(e.what()).find("4 components"), std::string::npos) << e.what();
    }
    EXPECT_THROW(FunctionObjectList(Dictionary::parse("p { type probes; fields (p rho); probeLocations ((0 0 0)); }", "c"),
                                    FunctionObjectContext{dir, "0", 6}),
                 IOError);
    EXPECT_THROW(FunctionObjectList(Dictionary::parse("f { type forces; patches (floor); }", "c"), FunctionObjectContext{dir, "0", 6}),
                 IOError);
    fs::remove_all(dir);
}

} // namespace
