// sphFlow as a user runs it: restart bit-exactness and recovery of an interrupted overwrite,
// thread-count independence, stopAt writeNow on a running case, and the errors bad dictionaries get.
#include "programRunner.H"
#include "dictionary.H"
#include "fieldIO.H"
#include "timeFolders.H"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;

using sph::testing::readFile;

void writeFile(const fs::path& p, const std::string& text)
{
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "FoamFile { version 2.0; format ascii; class dictionary; object " << p.filename().string()
                     << "; }\n" << text;
}

// Runs a command; returns its exit status. Output goes to `log`.
int run(const std::string& command, const fs::path& log) { return sph::testing::runLogged(command, log); }

std::string controlDict(double endTime, const std::string& extra = "")
{
    std::ostringstream os;
    os << "application sphFlow; startFrom latestTime; startTime 0; stopAt endTime; endTime " << endTime
       << "; deltaT 1e-4; writeControl adjustableRunTime; writeInterval 0.02; writeFormat binary;"
          " writePrecision 17; timeFormat general; timePrecision 6; maxCFL 1; logInterval 50;\n"
          "functions { energy { type energy; } }\n" << extra;
    return os.str();
}

// A small tank (200 particles) with a meniscus, so that the flow is not at rest.
const std::string smallTank =
    "dimension 2; dx 0.004;\n"
    "tank { min (0 0 0); max (0.08 0.08 0); boundary { xMin wall; xMax wall; yMin wall; yMax wall; } }\n"
    "regions { water { type box; min (0 0 0); max (0.08 0.04 0); meniscus { height 8 [mm]; width 12 [mm]; } } }\n";

// The tank with the full deltaALESPH model.
fs::path makeCase(const std::string& name, double endTime, const std::string& blockParticlesDict = smallTank)
{
    const fs::path dir = fs::temp_directory_path() / ("sloshSPH_testSphFlow_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    writeFile(dir / "system/blockParticlesDict", blockParticlesDict);
    writeFile(dir / "constant/transportProperties", "rho0 1000; nu 1e-6; c0 10;\n");
    writeFile(dir / "constant/g", "value (0 -9.81 0);\n");
    writeFile(dir / "system/sphSchemes", "#includeEtc \"caseDicts/sphSchemes/deltaALESPH\"\nparticleShifting { Uref 0.6; }\n");
    writeFile(dir / "system/controlDict", controlDict(endTime));
    EXPECT_EQ(run(bin + "/blockParticles -case " + dir.string(), dir / "log.blockParticles"), 0);
    return dir;
}

void expectSameFields(const fs::path& a, const fs::path& b)
{
    for (const char* field : {"positions", "U", "rho", "p", "m", "id"})
    {
        const std::string fa = readFile(a / field), fb = readFile(b / field);
        ASSERT_FALSE(fa.empty()) << (a / field);
        // Bit-exact: the binary files, headers and all, are identical.
        EXPECT_TRUE(fa == fb) << field << " differs between " << a << " and " << b;
    }
}

TEST(SphFlow, RestartIsBitExact)
{
    const fs::path whole = makeCase("whole", 0.06);
    ASSERT_EQ(run(bin + "/sphFlow -case " + whole.string(), whole / "log.sphFlow"), 0) << readFile(whole / "log.sphFlow");

    const fs::path split = makeCase("split", 0.04);
    ASSERT_EQ(run(bin + "/sphFlow -case " + split.string(), split / "log.sphFlow"), 0);
    writeFile(split / "system/controlDict", controlDict(0.06));
    ASSERT_EQ(run(bin + "/sphFlow -case " + split.string(), split / "log.sphFlow.restart"), 0)
        << readFile(split / "log.sphFlow.restart");
    expectSameFields(whole / "0.06/fluid", split / "0.06/fluid");
    // The integrated works continue across the restart: the same uniform/time, energies and all.
    EXPECT_EQ(readFile(whole / "0.06/uniform/time"), readFile(split / "0.06/uniform/time"));
    // A restart opens its own postProcessing folder.
    EXPECT_TRUE(fs::exists(split / "postProcessing/energy/0/energy.dat"));
    EXPECT_TRUE(fs::exists(split / "postProcessing/energy/0.04/energy.dat"));
    fs::remove_all(whole);
    fs::remove_all(split);
}

// A crash between the two renames of an overwrite leaves only ".0.002.old": the restart puts it back
// and starts from it (listing alone would not see 0.002, and would start from 0).
TEST(SphFlow, RestartRecoversAnInterruptedOverwrite)
{
    // A few steps each way: what is tested is where the restart starts from.
    auto shortRun = [](double endTime) {
        return controlDict(endTime).replace(controlDict(endTime).find("writeInterval 0.02"), 18, "writeInterval 0.002");
    };
    const fs::path dir = makeCase("recover", 0.002);
    writeFile(dir / "system/controlDict", shortRun(0.002));
    ASSERT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
    fs::rename(dir / "0.002", dir / ".0.002.old");
    writeFile(dir / "system/controlDict", shortRun(0.004));
    ASSERT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow.restart"), 0)
        << readFile(dir / "log.sphFlow.restart");
    const std::string log = readFile(dir / "log.sphFlow.restart");
    EXPECT_NE(log.find("Starting from time 0.002 "), std::string::npos) << log;
    EXPECT_TRUE(fs::is_directory(dir / "0.002/fluid"));
    EXPECT_FALSE(fs::exists(dir / ".0.002.old"));
    EXPECT_TRUE(fs::is_directory(dir / "0.004/fluid"));
    fs::remove_all(dir);
}

TEST(SphFlow, ResultsDoNotDependOnTheThreadCount)
{
    // The solver hands out work in chunks of 256 particles: with fewer, every thread count runs on one
    // thread. 64 x 20 = 1280 particles are five chunks, which three threads cannot share evenly.
    const std::string tank =
        "dimension 2; dx 0.002;\n"
        "tank { min (0 0 0); max (0.128 0.08 0); boundary { xMin wall; xMax wall; yMin wall; yMax wall; } }\n"
        "regions { water { type box; min (0 0 0); max (0.128 0.04 0); meniscus { height 8 [mm]; width 12 [mm]; } } }\n";
    const double endTime = 0.004;  // a few steps: the sums differ from the first step if they depend on threads
    const int threadCounts[] = {1, 2, 3};
    std::vector<fs::path> cases;
    for (const int threads : threadCounts)
    {
        const fs::path dir = makeCase("threads" + std::to_string(threads), endTime, tank);
        writeFile(dir / "system/controlDict",
                  controlDict(endTime).replace(controlDict(endTime).find("writeInterval 0.02"), 18, "writeInterval 0.004"));
        // Passive waiting: the threads must not spin against other tests on a loaded machine.
        ASSERT_EQ(run("OMP_WAIT_POLICY=passive OMP_NUM_THREADS=" + std::to_string(threads) + " " + bin + "/sphFlow -case " +
                          dir.string(), dir / "log.sphFlow"), 0)
            << readFile(dir / "log.sphFlow");
        EXPECT_NE(readFile(dir / "log.sphFlow").find(" " + std::to_string(threads) + " threads)"), std::string::npos)
            << readFile(dir / "log.sphFlow");
        cases.push_back(dir);
    }
    ASSERT_GE(sph::readTimeFolder(cases[0], "0")[0].size(), 4u * 256u) << "too few particles for several chunks";
    // Every particle gathers its sums in a fixed order and reductions run over fixed chunks, so the
    // results are identical, not merely close: the fields, the integrated works and the energy series.
    for (std::size_t k = 1; k < cases.size(); ++k)
    {
        expectSameFields(cases[0] / "0.004/fluid", cases[k] / "0.004/fluid");
        EXPECT_EQ(readFile(cases[0] / "0.004/uniform/time"), readFile(cases[k] / "0.004/uniform/time"));
        const std::string energy = readFile(cases[0] / "postProcessing/energy/0/energy.dat");
        EXPECT_FALSE(energy.empty());
        EXPECT_TRUE(energy == readFile(cases[k] / "postProcessing/energy/0/energy.dat"))
            << "energy.dat differs between 1 and " << threadCounts[k] << " threads";
    }
    for (const auto& dir : cases) fs::remove_all(dir);
}

TEST(SphFlow, StopAtWriteNowWritesAndStops)
{
    const fs::path dir = makeCase("writeNow", 100.0);
    const std::string command = bin + "/sphFlow -case " + dir.string() + " > " + (dir / "log.sphFlow").string() + " 2>&1";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait for the first write, then ask the running case to stop, as a user edits its controlDict.
    for (int k = 0; k < 600 && !fs::exists(dir / "0.02"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(fs::exists(dir / "0.02"));
    writeFile(dir / "system/controlDict", controlDict(100.0).replace(controlDict(100.0).find("stopAt endTime"), 14, "stopAt writeNow"));
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << readFile(dir / "log.sphFlow");
    const auto times = sph::listTimes(dir);
    ASSERT_GE(times.size(), 2u);
    // The last folder is the time it stopped at, written completely, well before the end time.
    EXPECT_LT(times.back().value, 100.0);
    const auto sets = sph::readTimeFolder(dir, times.back().name);
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].size(), sph::readTimeFolder(dir, "0")[0].size());
    EXPECT_NE(readFile(dir / "log.sphFlow").find("stopAt writeNow"), std::string::npos);
    fs::remove_all(dir);
}

TEST(SphFlow, AFailingRunSaysWhyAndKeepsItsLastGoodState)
{
    const fs::path dir = makeCase("blowUp", 0.04);
    // One particle shot upward at 1000 m/s: in its first step it passes the ceiling by far more than a
    // spacing, which no wall reflection can take back. Standard SPH, whose small artificial viscosity
    // cannot stop it within the step (the eddy viscosity of deltaALESPH would).
    writeFile(dir / "system/sphSchemes", "#includeEtc \"caseDicts/sphSchemes/standardSPH\"\n");
    sph::ParticleSet fluid = sph::readTimeFolder(dir, "0")[0];
    fluid.vectorField("U")[fluid.size() - 1] = sph::vector(0, 1000, 0);
    sph::FieldWriteOptions o;
    o.location = "0/fluid";
    sph::writeVectorField(dir / "0/fluid/U", fluid.vectorField("U"), o);
    EXPECT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 1);
    const std::string log = readFile(dir / "log.sphFlow");
    // It says where and when (here the flying particle's density goes negative before it is checked
    // against the ceiling; either is a stop).
    EXPECT_NE(log.find("the run cannot go on at time 0 (step 0)"), std::string::npos) << log;
    EXPECT_NE(log.find("particle id"), std::string::npos) << log;
    EXPECT_NE(log.find("the last good state is in time folder 0"), std::string::npos) << log;
    // The state written is the last good one: the start, with its particles all there.
    const auto sets = sph::readTimeFolder(dir, sph::listTimes(dir).back().name);
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].size(), fluid.size());
    EXPECT_EQ(sets[0].vectorField("U")[fluid.size() - 1][1], 1000.0);
    fs::remove_all(dir);
}

// Each bad value: non-zero exit and an error naming the file and the keyword.
struct BadInput
{
    std::string name, file, text, expectInMessage;
};

class SphFlowBadInput : public ::testing::TestWithParam<BadInput>
{
};

TEST_P(SphFlowBadInput, ErrorNamesFileAndKeyword)
{
    const BadInput b = GetParam();
    const fs::path dir = makeCase("bad_" + b.name, 0.01);
    writeFile(dir / b.file, b.text);
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find("FATAL"), std::string::npos) << log;
    EXPECT_NE(log.find(fs::path(b.file).filename().string()), std::string::npos) << log;
    EXPECT_NE(log.find(b.expectInMessage), std::string::npos) << log;
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Dictionaries, SphFlowBadInput,
    ::testing::Values(
        BadInput{"viscosityType", "system/sphSchemes",
                 "#includeEtc \"caseDicts/sphSchemes/deltaSPH\"\nviscosity { type laminarr; }\n", "laminar"},
        BadInput{"misspelledTerm", "system/sphSchemes",
                 "#includeEtc \"caseDicts/sphSchemes/deltaSPH\"\ndensityDifusion { type none; }\n", "densityDiffusion"},
        BadInput{"missingUref", "system/sphSchemes", "#includeEtc \"caseDicts/sphSchemes/deltaALESPH\"\n", "Uref"},
        BadInput{"ticWithoutSurface", "system/sphSchemes",
                 "#includeEtc \"caseDicts/sphSchemes/deltaSPH\"\npressureGradient { type tensileControl; }\n", "freeSurface"},
        BadInput{"endTimeTypo", "system/controlDict", controlDict(0.01, "endTimee 2;\n"), "endTime"},
        // Nothing to run: refused before the run opens (and so truncates) its energy.dat.
        BadInput{"endTimeNotAfterStartTime", "system/controlDict",
                 "application sphFlow; startFrom startTime; startTime 0; endTime 0; deltaT 1e-4;"
                 " writeControl adjustableRunTime; writeInterval 0.05;\n", "endTime 0 is not after startTime 0"},
        BadInput{"writeControl", "system/controlDict",
                 "application sphFlow; endTime 0.1; deltaT 1e-4; writeControl sometimes; writeInterval 0.05;\n", "adjustableRunTime"},
        BadInput{"negativeSpeedOfSound", "constant/transportProperties", "rho0 1000; nu 1e-6; c0 -10;\n", "c0"},
        BadInput{"frame", "constant/motionProperties", "frame moving; motion { type none; }\n", "inertial"},
        BadInput{"heaveWithoutOmega", "constant/motionProperties",
                 "frame tank; motion { type slowdHeave; a0 58.86; lambda -2; }\n", "omega"}),
    [](const auto& info) { return info.param.name; });

} // namespace
