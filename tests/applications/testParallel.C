// sphFlow -parallel under mpirun (doc/parallel.md): the tutorials' hydrostatic tank, dam break, flagship
// (slowdHeave) and circular tank (fixed wall particles) on 1, 2 and 3 processes give the serial run's
// particles bit for bit (every owned particle gathers from its neighbours in the serial order, see
// libsrc/models/parallel/haloExchange.H) and its energy budget to round-off (the works are per-process sums
// added in rank order); the particles migrate and the subdomains are re-decomposed without changing
// that; a killed process stops the job naming its rank, and the restart from the last time complete in
// every processor folder ends where the serial run does. Skipped where the build has no MPI.
#include "smallCase.H"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using sph::testing::readFile;
using sph::testing::runLogged;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;
const std::string mpiexec = SLOSHSPH_MPIEXEC;  // empty: the build has no MPI

// Open MPI refuses root without these (CI runs as root); --oversubscribe: 3 processes on 2 cores.
std::string mpirun(int n)
{
    return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 '" + mpiexec +
           "' --oversubscribe -np " + std::to_string(n) + " ";
}

std::string app(const std::string& name, const fs::path& dir) { return bin + "/" + name + " -case '" + dir.string() + "' "; }

void run(const std::string& command, const fs::path& log)
{
    ASSERT_EQ(runLogged(command, log), 0) << command << "\n" << readFile(log);
}

// The tutorial in its own folder of the test, its particles made; `edits`: sphDictionary FILE ENTRY VALUE.
fs::path tutorialCase(const std::string& tutorial, const std::string& test,
                      const std::vector<std::array<std::string, 3>>& edits, const std::string& blockArgs = "")
{
    const fs::path dir = fs::temp_directory_path() / ("sloshSPH_testParallel_" + test + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* sub : {"system", "constant"})
        fs::copy(fs::path(SLOSHSPH_SOURCE_DIR) / "tutorials" / tutorial / sub, dir / sub, fs::copy_options::recursive);
    for (const auto& [file, entry, value] : edits)
        run(bin + "/sphDictionary '" + (dir / file).string() + "' -entry " + entry + " -set '" + value + "'", dir / "log.edit");
    run(app("blockParticles", dir) + (blockArgs.empty() ? "" : "-dict '" + (dir / blockArgs).string() + "'"),
        dir / "log.blockParticles");
    return dir;
}

// A copy of the case's start (system, constant, 0) decomposed into n subdomains.
fs::path decomposedCopy(const fs::path& serial, const std::string& name, int n, const std::string& extra = "method bisection;\n")
{
    const fs::path dir = serial.string() + "_" + name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* sub : {"system", "constant", "0"}) fs::copy(serial / sub, dir / sub, fs::copy_options::recursive);
    sph::testing::writeDictionary(dir / "system/decomposeParDict",
                                  "numberOfSubdomains " + std::to_string(n) + ";\n" + extra);
    run(app("sphDecompose", dir), dir / "log.sphDecompose");
    return dir;
}

std::string latestTime(const fs::path& dir)
{
    double best = -1;
    std::string name;
    for (const auto& e : fs::directory_iterator(dir))
    {
        const std::string n = e.path().filename().string();
        char* end = nullptr;
        const double v = std::strtod(n.c_str(), &end);
        if (e.is_directory() && end && *end == '\0' && !n.empty() && v > best) { best = v; name = n; }
    }
    return name;
}

// energy.dat's columns by name.
std::map<std::string, std::vector<double>> energyColumns(const fs::path& file)
{
    std::ifstream in(file);
    std::string line;
    std::vector<std::string> names;
    std::map<std::string, std::vector<double>> columns;
    while (std::getline(in, line))
    {
        std::istringstream ls(line[0] == '#' ? line.substr(1) : line);
        if (line[0] == '#')
        {
            names.clear();
            for (std::string w; ls >> w;) names.push_back(w);
            continue;
        }
        double v;
        for (std::size_t k = 0; k < names.size() && ls >> v; ++k) columns[names[k]].push_back(v);
    }
    return columns;
}

// The parallel run's reconstructed latest time holds the serial run's fluid files byte for byte; its
// function objects' files are the serial ones' byte for byte (probes: the gathered particles in the
// serial order), but for energy.dat: there the energies (summed over the gathered particles in the
// serial order) are exact, and every work and power within 1e-11 of its column's largest value, the
// residual (a difference of the works) within 1e-11 of the largest work. The works are per-process sums
// added in rank order, so they differ from the serial sums by round-off, which energy.dat's 12
// significant digits show as a unit or two of the last digit (measured: 1.3e-12 of the largest WN_wall
// in the periodic column; slowdHeave -test 0.1 s on 3 processes: 1.3e-14 of WV, 1.9e-16 of Wext). A
// wrong halo moves the particles themselves (one support instead of three: the flagship's particles
// 0.3 mm, 0.12 dx, apart after 837 steps), which the fluid files catch.
void expectSerialResult(const fs::path& serial, const fs::path& parallel)
{
    run(app("sphReconstruct", parallel) + "-latestTime", parallel / "log.sphReconstruct");
    const std::string t = latestTime(serial);
    ASSERT_EQ(latestTime(parallel), t);
    for (const char* f : {"positions", "U", "rho", "p", "m", "id"})
        EXPECT_TRUE(readFile(serial / t / "fluid" / f) == readFile(parallel / t / "fluid" / f)) << t << "/fluid/" << f << " of " << parallel;
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(serial / "postProcessing"))
    {
        if (!e.is_regular_file()) continue;
        ++files;
        const fs::path rel = fs::relative(e.path(), serial);
        ASSERT_TRUE(fs::exists(parallel / rel)) << rel;
        if (e.path().filename() != "energy.dat")
        {
            EXPECT_TRUE(readFile(e.path()) == readFile(parallel / rel)) << rel << " of " << parallel;
            continue;
        }
        const auto a = energyColumns(e.path());
        const auto b = energyColumns(parallel / rel);
        ASSERT_EQ(a.size(), b.size());
        double largestWork = 0;
        for (const auto& [name, column] : a)
            for (double v : column)
                if (name[0] == 'W') largestWork = std::max(largestWork, std::abs(v));
        for (const auto& [name, column] : a)
        {
            ASSERT_EQ(column.size(), b.at(name).size()) << name;
            double largest = 0, diff = 0;
            for (std::size_t i = 0; i < column.size(); ++i)
            {
                largest = std::max(largest, std::abs(column[i]));
                diff = std::max(diff, std::abs(column[i] - b.at(name)[i]));
            }
            if (name == "EK" || name == "EP" || name == "EC" || name == "Time" || name == "time") EXPECT_EQ(diff, 0) << name;
            else EXPECT_LE(diff, 1e-11 * (name == "residual" ? largestWork : largest)) << name << " of " << parallel;
        }
    }
    EXPECT_GT(files, 0);
}

int redecompositions(const fs::path& log)
{
    const std::string text = readFile(log);
    const auto at = text.find("(re-decomposed ");
    return at == std::string::npos ? -1 : std::stoi(text.substr(at + 15));
}

#define SKIP_WITHOUT_MPI()                                                                                         \
    if (mpiexec.empty()) GTEST_SKIP() << "this build has no MPI (SLOSHSPH_MPI): sphFlow -parallel is not built"

// The case decomposed into n subdomains (decomposeParDict's `method` and more in `dict`), run on n
// processes, against its serial run; the parallel case's folder.
fs::path expectParallelAsSerial(const fs::path& serial, int n, const std::string& name = "",
                                const std::string& dict = "method bisection;\n")
{
    const fs::path dir = decomposedCopy(serial, name.empty() ? "np" + std::to_string(n) : name, n, dict);
    run(mpirun(n) + app("sphFlow", dir) + "-parallel", dir / "log.sphFlow");
    expectSerialResult(serial, dir);
    return dir;
}

void runSerial(const fs::path& serial) { run(app("sphFlow", serial), serial / "log.sphFlow"); }

// serial run, then 1, 2 and 3 processes
void expectSameOnOneToThreeProcesses(const fs::path& serial)
{
    runSerial(serial);
    for (int n = 1; n <= 3; ++n) expectParallelAsSerial(serial, n);
}

TEST(SphFlowParallel, HydrostaticTankAsSerialOnOneToThreeProcesses)
{
    SKIP_WITHOUT_MPI();
    // 0.2 s: 127 steps of the 1250 particles of -test
    expectSameOnOneToThreeProcesses(tutorialCase("hydrostaticTank", "hydrostatic", {{{"system/controlDict", "endTime", "0.2"}}},
                                                 "system/blockParticlesDict.test"));
}

TEST(SphFlowParallel, FlagshipAsSerialOnOneToThreeProcesses)
{
    SKIP_WITHOUT_MPI();
    // slowdHeave -test's spacing (800 particles, deltaALESPH: shifting, free surface, deltaLES), 0.03 s:
    // 241 steps
    expectSameOnOneToThreeProcesses(tutorialCase("slowdHeave", "flagship", {{{"system/caseParameters", "dx", "2.5 [mm]"}},
                                                                          {{"system/caseParameters", "endTime", "0.03"}}}));
}

TEST(SphFlowParallel, CircularTankWithWallParticlesAsSerialOnTwoProcesses)
{
    SKIP_WITHOUT_MPI();
    // Fixed wall particles across the subdomains' boundary: each process holds every wall particle,
    // extrapolated from owned and halo fluid alike. -test's spacing, 0.1 s (151 steps).
    const fs::path serial = tutorialCase("circularTankSloshing", "circular", {{{"system/controlDict", "endTime", "0.1"}}},
                                         "system/blockParticlesDict.test");
    runSerial(serial);
    expectParallelAsSerial(serial, 2);
}

// The dam break's water crosses the subdomains: particles migrate (the log counts the
// redistributions) and, above maxImbalance, the subdomains are re-decomposed; neither changes a bit.
TEST(SphFlowParallel, DamBreakMigratesAndRebalancesAsSerial)
{
    SKIP_WITHOUT_MPI();
    const fs::path serial = tutorialCase("damBreak", "damBreak", {{{"system/caseParameters", "dx", "0.0175"}},
                                                                  {{"system/caseParameters", "endTime", "0.525"}}});
    runSerial(serial);
    for (int n = 1; n <= 3; ++n)
    {
        const fs::path dir = expectParallelAsSerial(serial, n);
        // Measured: 3 re-decompositions on 3 processes at the default 1.2 (the water runs to one side).
        if (n == 3) EXPECT_GE(redecompositions(dir / "log.sphFlow"), 1) << readFile(dir / "log.sphFlow");
    }
    const fs::path fixed = expectParallelAsSerial(serial, 3, "np3fixed", "method bisection;\nmaxImbalance 1000;\n");
    EXPECT_EQ(redecompositions(fixed / "log.sphFlow"), 0);
}

// A case of the test's own: a water column in a box, `boundary` its sides, `zMax` 0 for 2D; the
// energy, the force on the floor and on the whole wall (the forces function object: the wall forces of
// every process's particles gathered) and each step's limits (timeStep: rank 0's, from the reduced
// stage maxima), compared byte for byte with the serial run's.
fs::path columnCase(const std::string& test, const std::string& boundary, double zMax, double endTime)
{
    const fs::path dir = fs::temp_directory_path() / ("sloshSPH_testParallel_" + test + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    using sph::testing::writeDictionary;
    const std::string z = std::to_string(zMax);
    writeDictionary(dir / "system/blockParticlesDict",
                    std::string("dimension ") + (zMax > 0 ? "3" : "2") + "; dx 0.004;\n"
                    "tank { min (0 0 0); max (0.08 0.06 " + z + "); boundary { " + boundary + " } }\n"
                    "regions { water { type box; min (0 0 0); max (0.04 0.04 " + z + "); } }\n");
    writeDictionary(dir / "constant/transportProperties", "rho0 1000; nu 1e-6; c0 10;\n");
    writeDictionary(dir / "constant/g", "value (0 -9.81 0);\n");
    writeDictionary(dir / "system/sphSchemes", "#includeEtc \"caseDicts/sphSchemes/deltaALESPH\"\nparticleShifting { Uref 0.6; }\n");
    writeDictionary(dir / "system/controlDict",
                    "startFrom latestTime; endTime " + std::to_string(endTime) + "; deltaT 1e-4; writeControl adjustableRunTime; "
                    "writeInterval " + std::to_string(endTime / 2) + "; writeFormat binary;\n"
                    "functions { energy { type energy; writeControl timeStep; writeInterval 1; }\n"
                    "            floor { type forces; patches (yMin wall); }\n"
                    "            steps { type timeStep; } }\n");
    run(app("blockParticles", dir), dir / "log.blockParticles");
    return dir;
}

// Periodic sides: a process at one end holds the other end's particles in its halo (the distance to
// a box is measured the shorter way round), and its own periodic images are made of owned and halo
// particles alike. The column collapses across the periodic x sides, 3 processes cut along x.
TEST(SphFlowParallel, PeriodicColumnAsSerialOnThreeProcesses)
{
    SKIP_WITHOUT_MPI();
    const fs::path serial = columnCase("periodic", "xMin periodic; xMax periodic; yMin wall; yMax wall;", 0, 0.1);
    runSerial(serial);
    expectParallelAsSerial(serial, 3);
}

// In 3D (FlowSolver<3>), hierarchical subdomains (2 2 1), the column collapsing into all four.
TEST(SphFlowParallel, Column3DAsSerialOnFourProcesses)
{
    SKIP_WITHOUT_MPI();
    const fs::path serial = columnCase("column3D", "xMin wall; xMax wall; yMin wall; yMax wall; zMin wall; zMax wall;", 0.02, 0.03);
    runSerial(serial);
    expectParallelAsSerial(serial, 4, "", "method hierarchical;\nhierarchicalCoeffs { n (2 2 1); }\n");
}

// The pid of the sphFlow process of rank `rank` running on `caseDir` (Open MPI's environment says the
// rank); 0 when none.
pid_t rankProcess(const fs::path& caseDir, int rank)
{
    for (const auto& e : fs::directory_iterator("/proc"))
    {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string cmdline = readFile(e.path() / "cmdline"), environ = readFile(e.path() / "environ");
        if (cmdline.find("sphFlow") == std::string::npos || cmdline.find(caseDir.string()) == std::string::npos) continue;
        if (environ.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos)
            return static_cast<pid_t>(std::stol(pid));
    }
    return 0;
}

TEST(SphFlowParallel, KilledProcessStopsTheJobNamingItsRankAndTheRunRestarts)
{
    SKIP_WITHOUT_MPI();
    const fs::path serial = tutorialCase("damBreak", "kill", {{{"system/caseParameters", "dx", "0.0175"}},
                                                              {{"system/caseParameters", "endTime", "0.525"}}});
    runSerial(serial);
    const fs::path dir = decomposedCopy(serial, "np2", 2);
    const fs::path log = dir / "log.sphFlow";
    const std::string command = mpirun(2) + app("sphFlow", dir) + "-parallel > '" + log.string() + "' 2>&1; echo $? > '" +
                                (dir / "status").string() + "'";
    std::thread job([&] { std::system(command.c_str()); });
    // Kill rank 1 once both processors have written a time after 0 (0.1 s of the 0.525).
    pid_t victim = 0;
    for (int k = 0; k < 1200 && victim == 0; ++k)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (fs::exists(dir / "processor0/0.0103011") && fs::exists(dir / "processor1/0.0103011")) victim = rankProcess(dir, 1);
        if (fs::exists(dir / "status")) break;
    }
    ASSERT_NE(victim, 0) << "no rank 1 found running\n" << readFile(log);
    ::kill(victim, SIGKILL);
    job.join();
    EXPECT_NE(readFile(dir / "status"), "0\n") << readFile(log);
    EXPECT_NE(readFile(log).find("rank 1"), std::string::npos) << readFile(log);
    ASSERT_FALSE(fs::exists(dir / "processor0" / latestTime(serial))) << "the job finished before the kill";
    // As if rank 1 had died while writing its latest time: processor0 is then a time ahead, and the
    // restart (startFrom latestTime) must take the latest time both processor folders have.
    const std::string ahead = latestTime(dir / "processor1");
    ASSERT_NE(ahead, "0");
    fs::remove_all(dir / "processor1" / ahead);
    const std::string common = latestTime(dir / "processor1");
    ASSERT_TRUE(fs::is_directory(dir / "processor0" / ahead));
    // The restart ends on the serial result.
    run(mpirun(2) + app("sphFlow", dir) + "-parallel", dir / "log.sphFlow.restart");
    const std::string restartLog = readFile(dir / "log.sphFlow.restart");
    EXPECT_NE(restartLog.find("Starting from time " + common + " "), std::string::npos) << restartLog;
    run(app("sphReconstruct", dir) + "-latestTime", dir / "log.sphReconstruct");
    const std::string t = latestTime(serial);
    for (const char* f : {"positions", "U", "rho"})
        EXPECT_TRUE(readFile(serial / t / "fluid" / f) == readFile(dir / t / "fluid" / f)) << f;
}

TEST(SphFlowParallel, WrongProcessCountIsAnErrorNamingTheDictionary)
{
    SKIP_WITHOUT_MPI();
    const fs::path serial = tutorialCase("hydrostaticTank", "count", {}, "system/blockParticlesDict.test");
    const fs::path dir = decomposedCopy(serial, "np3", 3);
    const auto before = sph::testing::folderContents(dir);
    const fs::path log = dir / ".log";
    EXPECT_NE(runLogged(mpirun(2) + app("sphFlow", dir) + "-parallel", log), 0);
    const std::string text = readFile(log);
    EXPECT_NE(text.find("decomposeParDict"), std::string::npos) << text;
    EXPECT_NE(text.find("numberOfSubdomains 3 for a run on 2 processes"), std::string::npos) << text;
    fs::remove(log);
    EXPECT_EQ(sph::testing::folderContents(dir), before);  // nothing written
}

TEST(SphFlowParallel, RefusedWithoutMpi)
{
    if (!mpiexec.empty()) GTEST_SKIP() << "this build has MPI";
    const fs::path serial = tutorialCase("hydrostaticTank", "noMpi", {}, "system/blockParticlesDict.test");
    const fs::path log = serial / ".log";
    EXPECT_NE(runLogged(app("sphFlow", serial) + "-parallel", log), 0);
    EXPECT_NE(readFile(log).find("built without MPI"), std::string::npos) << readFile(log);
}

} // namespace
