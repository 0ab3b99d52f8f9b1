// sphFlow as a user runs it: restart bit-exactness and recovery of an interrupted overwrite,
// thread-count independence, stopAt writeNow and SIGTERM on a running case, the errors bad dictionaries
// and bad start folders get, and what a failed, full or unwritable case keeps.
#include "programRunner.H"
#include "dictionary.H"
#include "fieldIO.H"
#include "timeFolders.H"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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

// Starts sphFlow on `dir` in the background, stdout and stderr into `log`; returns its pid (the
// program's own, not a shell's, so that a signal sent to it reaches sphFlow).
pid_t startSphFlow(const fs::path& dir, const fs::path& log)
{
    const std::string program = bin + "/sphFlow", caseDir = dir.string();
    const pid_t pid = fork();
    if (pid == 0)
    {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) _exit(126);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        execl(program.c_str(), program.c_str(), "-case", caseDir.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

// Runs sphFlow on `dir` with every file it writes limited to `maxFileBytes` (RLIMIT_FSIZE, with SIGXFSZ
// ignored: a write past the limit then fails with EFBIG, as one on a full disk fails with ENOSPC, part
// written and the rest refused). Its output goes through a pipe, which the limit does not cover, into
// `log`. Returns the exit status, -1 when it did not exit.
int runSphFlowWithFileSizeLimit(const fs::path& dir, rlim_t maxFileBytes, const fs::path& log)
{
    const std::string program = bin + "/sphFlow", caseDir = dir.string();
    int output[2];
    if (::pipe(output) != 0) return -1;
    const pid_t pid = fork();
    if (pid == 0)
    {
        ::close(output[0]);
        ::dup2(output[1], 1);
        ::dup2(output[1], 2);
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{maxFileBytes, maxFileBytes};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(126);
        execl(program.c_str(), program.c_str(), "-case", caseDir.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    ::close(output[1]);
    std::ofstream out(log, std::ios::binary);
    char buffer[4096];
    for (ssize_t n; (n = ::read(output[0], buffer, sizeof buffer)) != 0;)
    {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        out.write(buffer, n);
    }
    ::close(output[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every file under `dir` with its bytes, to compare a folder before and after a run.
std::map<std::string, std::string> folderContents(const fs::path& dir)
{
    std::map<std::string, std::string> contents;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) contents[fs::relative(e.path(), dir).string()] = readFile(e.path());
    return contents;
}

std::string controlDict(double endTime, const std::string& extra = "")
{
    std::ostringstream os;
    os << "application sphFlow; startFrom latestTime; startTime 0; stopAt endTime; endTime " << endTime
       << "; deltaT 1e-4; writeControl adjustableRunTime; writeInterval 0.02; writeFormat binary;"
          " writePrecision 17; timeFormat general; timePrecision 6; maxCFL 1; logInterval 50;\n"
          "functions { energy { type energy; } }\n" << extra;
    return os.str();
}

// controlDict(endTime) with its writeInterval and, when given, its function objects replaced.
std::string controlDictWriting(double endTime, const std::string& writeInterval, const std::string& functions = "")
{
    std::string text = controlDict(endTime);
    text.replace(text.find("writeInterval 0.02"), 18, "writeInterval " + writeInterval);
    const std::string energyOnly = "functions { energy { type energy; } }";
    if (!functions.empty()) text.replace(text.find(energyOnly), energyOnly.size(), functions);
    return text;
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

TEST(SphFlow, AFailingRunSaysWhyAndLeavesItsStartFolderAsItWas)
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
    const auto startFolder = folderContents(dir / "0");
    // An earlier run's energy.dat of the same start time: the failed run must not truncate it.
    const fs::path energyFile = dir / "postProcessing/energy/0/energy.dat";
    writeFile(energyFile, "0\t1\n");
    const std::string energy = readFile(energyFile);
    EXPECT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 1);
    const std::string log = readFile(dir / "log.sphFlow");
    // It says where and when (here the flying particle's density goes negative before it is checked
    // against the ceiling; either is a stop).
    EXPECT_NE(log.find("the run cannot go on at time 0 (step 0)"), std::string::npos) << log;
    EXPECT_NE(log.find("particle id"), std::string::npos) << log;
    // It failed in its first step: the last good state is the start folder, which a failed run must not
    // rewrite (p recomputed, deltaT 0 in uniform/time).
    EXPECT_NE(log.find("the last good state is the start folder 0, left as it was"), std::string::npos) << log;
    EXPECT_TRUE(folderContents(dir / "0") == startFolder) << "the failed run changed the start folder 0";
    EXPECT_EQ(readFile(energyFile), energy) << "the failed run truncated the earlier run's energy.dat";
    EXPECT_EQ(sph::listTimes(dir).size(), 1u);
    fs::remove_all(dir);
}

// -- the start folder is checked before the run spends time on it, and before it writes anything

TEST(SphFlowStart, AStartFolderWithoutUniformTimeIsAnError)
{
    const fs::path dir = makeCase("noUniformTime", 0.01);
    fs::remove(dir / "0/uniform/time");
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find("FATAL"), std::string::npos) << log;
    EXPECT_NE(log.find((dir / "0/uniform/time").string()), std::string::npos) << log;
    EXPECT_NE(log.find("the start time folder 0 has no uniform/time"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / "postProcessing")) << "the run wrote output before failing";
    fs::remove_all(dir);
}

TEST(SphFlowStart, AUniformTimeValueOtherThanItsFolderNameIsAnError)
{
    // 0/ copied by hand to 0.02: its uniform/time still says 0, where the run would restart and then
    // overwrite the folders after 0.
    const fs::path dir = makeCase("valueNotName", 0.04);
    fs::copy(dir / "0", dir / "0.02", fs::copy_options::recursive);
    const auto copied = folderContents(dir / "0.02");
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find((dir / "0.02/uniform/time").string()), std::string::npos) << log;
    EXPECT_NE(log.find("value 0 is not the time of its folder 0.02"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / "postProcessing")) << "the run wrote output before failing";
    EXPECT_TRUE(folderContents(dir / "0.02") == copied);
    fs::remove_all(dir);
}

TEST(SphFlowStart, EndTimeNotAfterTheLatestTimeIsAnErrorBeforeAnythingIsWritten)
{
    const fs::path dir = makeCase("endBeforeLatest", 0.002);
    writeFile(dir / "system/controlDict", controlDictWriting(0.002, "0.002"));
    ASSERT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
    const fs::path energyFile = dir / "postProcessing/energy/0/energy.dat";
    const std::string energy = readFile(energyFile);
    ASSERT_FALSE(energy.empty());
    const auto latest = folderContents(dir / "0.002");
    for (const std::string endTime : {"0.001", "0.002"})
    {
        SCOPED_TRACE("endTime " + endTime);
        writeFile(dir / "system/controlDict", controlDictWriting(std::stod(endTime), "0.002"));
        EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow.again"), 0);
        const std::string log = readFile(dir / "log.sphFlow.again");
        EXPECT_NE(log.find("controlDict"), std::string::npos) << log;
        EXPECT_NE(log.find("endTime " + endTime + " is not after the start time 0.002"), std::string::npos) << log;
        // Nothing opened, nothing truncated: the earlier run's output is as it was.
        EXPECT_FALSE(fs::exists(dir / "postProcessing/energy/0.002"));
        EXPECT_EQ(readFile(energyFile), energy);
        EXPECT_TRUE(folderContents(dir / "0.002") == latest);
    }
    fs::remove_all(dir);
}

TEST(SphFlowStart, AParticleOutsideTheTankIsAnError)
{
    const fs::path dir = makeCase("outsideTank", 0.01);
    sph::ParticleSet fluid = sph::readTimeFolder(dir, "0")[0];
    fluid.positions()[7] = sph::vector(0.04, 0.5, 0);  // the tank's ceiling is at y = 0.08
    sph::FieldWriteOptions o;
    o.format = sph::WriteFormat::binary;
    o.location = "0/fluid";
    sph::writeVectorField(dir / "0/fluid/positions", fluid.positions(), o);
    const auto startFolder = folderContents(dir / "0");
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find((dir / "0/fluid").string()), std::string::npos) << log;
    EXPECT_NE(log.find("positions"), std::string::npos) << log;
    EXPECT_NE(log.find("above the wall yMax"), std::string::npos) << log;
    EXPECT_TRUE(folderContents(dir / "0") == startFolder);
    fs::remove_all(dir);
}

// -- stopping from outside

TEST(SphFlow, SigtermWritesTheCurrentStateAndStops)
{
    const fs::path dir = makeCase("sigterm", 100.0);
    const pid_t pid = startSphFlow(dir, dir / "log.sphFlow");
    ASSERT_GT(pid, 0);
    // Once it is well into the run (its first write), stop it as a batch system or `kill` would.
    for (int k = 0; k < 600 && !fs::exists(dir / "0.02"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(fs::exists(dir / "0.02"));
    ASSERT_EQ(::kill(pid, SIGTERM), 0);
    int status = 0;
    waitpid(pid, &status, 0);
    const std::string log = readFile(dir / "log.sphFlow");
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping: " << log;
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << log;
    // The state at the end of the step in progress, written completely, named in the log.
    const auto times = sph::listTimes(dir);
    ASSERT_GE(times.size(), 2u);
    EXPECT_GE(times.back().value, 0.02);
    EXPECT_LT(times.back().value, 100.0);
    EXPECT_NE(log.find("SIGTERM: stopped at time"), std::string::npos) << log;
    EXPECT_NE(log.find("the state is in time folder " + times.back().name + "\n"), std::string::npos) << log;
    const auto sets = sph::readTimeFolder(dir, times.back().name);
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].size(), sph::readTimeFolder(dir, "0")[0].size());
    // It is a state to go on from.
    writeFile(dir / "system/controlDict", controlDict(times.back().value + 0.002));
    EXPECT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow.restart"), 0) << readFile(dir / "log.sphFlow.restart");
    EXPECT_NE(readFile(dir / "log.sphFlow.restart").find("Starting from time " + times.back().name + " "), std::string::npos);
    fs::remove_all(dir);
}

TEST(SphFlow, AsciiBelowPrecision17WarnsThatRestartsAreNotExact)
{
    const fs::path dir = makeCase("asciiPrecision", 0.001);
    const std::string warning = "restarts from ascii time folders are exact only at writePrecision 17";
    for (const auto& [format, expectWarning] :
         std::vector<std::pair<std::string, bool>>{{"ascii; writePrecision 8", true}, {"ascii; writePrecision 17", false},
                                                   {"binary; writePrecision 8", false}})
    {
        SCOPED_TRACE("writeFormat " + format);
        std::string text = controlDictWriting(0.001, "0.001");
        text.replace(text.find("binary; writePrecision 17"), 25, format);
        writeFile(dir / "system/controlDict", text);
        fs::remove_all(dir / "0.001");
        ASSERT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
        const std::string log = readFile(dir / "log.sphFlow");
        EXPECT_EQ(log.find(warning) != std::string::npos, expectWarning) << log;
    }
    fs::remove_all(dir);
}

// -- a full disk or an unwritable case: the cause named, the earlier folders and energy.dat usable

TEST(SphFlowFullDisk, AnEnergyFileOnAFullDiskNamesTheCause)
{
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full to write to";
    const fs::path dir = makeCase("energyDiskFull", 0.04);
    const auto startFolder = folderContents(dir / "0");
    // Every write to /dev/full fails with ENOSPC.
    const fs::path energyFile = dir / "postProcessing/energy/0/energy.dat";
    fs::create_directories(energyFile.parent_path());
    fs::create_symlink("/dev/full", energyFile);
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find("FATAL"), std::string::npos) << log;
    EXPECT_NE(log.find(energyFile.string()), std::string::npos) << log;
    EXPECT_NE(log.find("No space left on device"), std::string::npos) << log;
    EXPECT_TRUE(folderContents(dir / "0") == startFolder);
    fs::remove_all(dir);
}

TEST(SphFlowFullDisk, ATimeFolderThatDoesNotFitNamesTheCauseAndKeepsTheEarlierOnes)
{
    const fs::path dir = makeCase("timeFolderDiskFull", 0.002);
    writeFile(dir / "system/controlDict", controlDictWriting(0.002, "0.002", "functions { }"));
    ASSERT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
    const auto earlier = folderContents(dir / "0.002");
    // The vector fields of 200 particles take 4800 bytes: the next folder cannot be written.
    writeFile(dir / "system/controlDict", controlDictWriting(0.004, "0.002", "functions { }"));
    EXPECT_NE(runSphFlowWithFileSizeLimit(dir, 4096, dir / "log.sphFlow.full"), 0);
    const std::string log = readFile(dir / "log.sphFlow.full");
    EXPECT_NE(log.find((dir / ".0.004.writing/fluid/").string()), std::string::npos) << log;
    EXPECT_NE(log.find("cannot write: File too large"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / "0.004")) << "a time folder was published without all of its fields";
    EXPECT_TRUE(folderContents(dir / "0.002") == earlier);
    // With space again, the run goes on from the last complete folder.
    EXPECT_EQ(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow.again"), 0) << readFile(dir / "log.sphFlow.again");
    EXPECT_NE(readFile(dir / "log.sphFlow.again").find("Starting from time 0.002 "), std::string::npos);
    EXPECT_TRUE(fs::is_directory(dir / "0.004/fluid"));
    fs::remove_all(dir);
}

TEST(SphFlowFullDisk, AnEnergyFileCutByAFullDiskStaysUsable)
{
    const fs::path dir = makeCase("energyCut", 0.02);
    writeFile(dir / "system/controlDict", controlDictWriting(0.02, "0.01"));
    // A row per step (about 450 bytes): energy.dat outgrows the limit, the fields (5 kB) fit under it.
    EXPECT_NE(runSphFlowWithFileSizeLimit(dir, 6000, dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    const fs::path energyFile = dir / "postProcessing/energy/0/energy.dat";
    EXPECT_NE(log.find(energyFile.string()), std::string::npos) << log;
    EXPECT_NE(log.find("File too large"), std::string::npos) << log;
    const std::string energy = readFile(energyFile);
    ASSERT_EQ(energy.size(), 6000u) << "the limit did not cut energy.dat";
    ASSERT_NE(energy.back(), '\n') << "cut at a row's end: no torn row to test";
    // energyBudget reads the whole rows, and says which row it dropped.
    const auto budget = sph::testing::runCaptured(bin + "/energyBudget -case " + dir.string(), dir);
    EXPECT_EQ(budget.status, 0) << budget.out << budget.err;
    EXPECT_NE(budget.err.find(energyFile.string()), std::string::npos) << budget.err;
    EXPECT_NE(budget.err.find("dropped the last row"), std::string::npos) << budget.err;
    fs::remove_all(dir);
}

TEST(SphFlowUnwritable, AReadOnlyCaseFolderNamesTheCause)
{
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into a read-only folder (APostProcessingPathThatIsAFile... tests the same as root)";
    const fs::path dir = makeCase("readOnly", 0.01);
    const auto startFolder = folderContents(dir / "0");
    const fs::path logFile = dir.string() + ".log";  // outside the read-only case
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), logFile), 0);
    fs::permissions(dir, fs::perms::owner_all);
    const std::string log = readFile(logFile);
    EXPECT_NE(log.find("FATAL"), std::string::npos) << log;
    EXPECT_NE(log.find(dir.string()), std::string::npos) << log;
    EXPECT_NE(log.find("Permission denied"), std::string::npos) << log;
    EXPECT_TRUE(folderContents(dir / "0") == startFolder);
    fs::remove(logFile);
    fs::remove_all(dir);
}

TEST(SphFlowUnwritable, APostProcessingPathThatIsAFileNamesTheCause)
{
    // What a user can do to a case as root, where a read-only folder does not stop writes: a file where
    // the function objects need a folder (ENOTDIR).
    const fs::path dir = makeCase("postProcessingFile", 0.01);
    const auto startFolder = folderContents(dir / "0");
    std::ofstream(dir / "postProcessing") << "not a folder\n";
    EXPECT_NE(run(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0);
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find("FATAL"), std::string::npos) << log;
    EXPECT_NE(log.find((dir / "postProcessing").string()), std::string::npos) << log;
    EXPECT_NE(log.find("Not a directory"), std::string::npos) << log;
    EXPECT_TRUE(folderContents(dir / "0") == startFolder);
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
