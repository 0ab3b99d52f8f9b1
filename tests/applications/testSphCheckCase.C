// sphCheckCase and sphFlow -dry-run as a user runs them: a good case passes, prints the particles, the
// spacing and each time-step limit at the start (the acoustic one checked against maxCFL h / c0), and
// is left exactly as it was; a bad dictionary, duplicate ids, a negative mass or a particle outside the
// tank fail with the file (and line) named.
#include "smallCase.H"
#include "fieldIO.H"
#include "timeFolders.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::testing::readFile;
using sph::testing::folderContents;
using sph::testing::makeSmallCase;
using sph::testing::runCaptured;
using sph::testing::writeDictionary;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;

const std::string controlDict = "startFrom latestTime; endTime 0.01; deltaT 1e-3; writeControl adjustableRunTime;"
                                " writeInterval 0.005; writeFormat binary; maxCFL 0.5;\n"
                                "functions { energy { type energy; } }\n";

fs::path makeCase(const std::string& name) { return makeSmallCase("testSphCheckCase_" + name, controlDict); }

// The number printed after "<limit> <rule>" in the summary; -1 when absent.
double printedLimit(const std::string& out, const std::string& limit)
{
    std::smatch m;
    if (!std::regex_search(out, m, std::regex(limit + " +[^\\n]*?([0-9.eE+-]+) s\\n"))) return -1;
    return std::stod(m[1]);
}

// Runs `command` with its output in a scratch folder beside the case (not in it).
sph::testing::ProgramOutput runBeside(const std::string& command, const fs::path& caseDir)
{
    const fs::path scratch = caseDir.string() + "_out";
    fs::create_directories(scratch);
    return runCaptured(command, scratch);
}

void expectGoodSummary(const std::string& out)
{
    EXPECT_NE(out.find("Particles: 200 fluid"), std::string::npos) << out;
    EXPECT_NE(out.find("dx = 0.004 m, h = 0.008 m"), std::string::npos) << out;
    // maxCFL h / c0 = 0.5 * 0.008 / 10, printed with 6 digits.
    EXPECT_NEAR(printedLimit(out, "acoustic"), 4e-4, 1e-9) << out;
    // The viscous limit is at most 0.125 h^2 / nu (the turbulent viscosity only adds to nu).
    const double viscous = printedLimit(out, "viscous");
    EXPECT_GT(viscous, 0) << out;
    EXPECT_LE(viscous, 0.125 * 0.008 * 0.008 / 1e-6 * (1 + 1e-5)) << out;
    const double force = printedLimit(out, "force");
    EXPECT_GT(force, 0) << out;
    // At rest the density diffusion's coefficient is zero (no density gradient): no limit.
    EXPECT_NE(out.find("h^2 / delta      does not apply"), std::string::npos) << out;
    const double diffusion = HUGE_VAL;
    // The first step is the smallest of the four and deltaT (1e-3; the run starts at step 0).
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("first step ([0-9.eE+-]+) s \\(the ([a-z]+) limit\\)"))) << out;
    EXPECT_DOUBLE_EQ(std::stod(m[1]), std::min({4e-4, viscous, diffusion, force, 1e-3})) << out;
    EXPECT_EQ(m[2], "acoustic") << out;
    EXPECT_NE(out.find("MiB peak resident"), std::string::npos) << out;
}

} // namespace

TEST(SphCheckCase, AGoodCasePassesPrintsTheLimitsAndIsLeftAsItWas)
{
    const fs::path dir = makeCase("good");
    const auto before = folderContents(dir);
    const auto r = runBeside(bin + "/sphCheckCase -case " + dir.string(), dir);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("all read"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Case OK"), std::string::npos) << r.out;
    expectGoodSummary(r.out);
    EXPECT_TRUE(folderContents(dir) == before);
    EXPECT_FALSE(fs::exists(dir / "postProcessing"));
    fs::remove_all(dir);
    fs::remove_all(dir.string() + "_out");
}

TEST(SphCheckCase, EveryUnreadableDictionaryIsNamedWithItsLine)
{
    const fs::path dir = makeCase("badDictionaries");
    writeDictionary(dir / "system/extraDict", "a 1;\nb (1 2;\n");
    writeDictionary(dir / "constant/other", "c 1\nd { e 2; }\n");
    const auto r = runBeside(bin + "/sphCheckCase -case " + dir.string(), dir);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find((dir / "system/extraDict").string() + " at line 3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find((dir / "constant/other").string() + " at line 3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2 not read"), std::string::npos) << r.out;
    fs::remove_all(dir);
    fs::remove_all(dir.string() + "_out");
}

TEST(SphCheckCase, DuplicateIdsNegativeMassesAndParticlesOutsideFail)
{
    const fs::path dir = makeCase("badParticles");
    const sph::ParticleSet original = sph::readTimeFolder(dir, "0")[0];
    sph::FieldWriteOptions o;
    o.format = sph::WriteFormat::binary;
    o.location = "0/fluid";
    struct Fault
    {
        std::string what;
        std::function<void(sph::ParticleSet&)> apply;
    };
    const std::vector<Fault> faults{
        {"the same id", [](sph::ParticleSet& s) { s.labelField("id")[5] = s.labelField("id")[3]; }},
        {"expected a positive mass", [](sph::ParticleSet& s) { s.scalarField("m")[4] = -1; }},
        {"above the wall yMax", [](sph::ParticleSet& s) { s.positions()[7] = sph::vector(0.04, 0.5, 0); }},
    };
    for (const Fault& fault : faults)
    {
        sph::ParticleSet broken = original;
        fault.apply(broken);
        sph::writeParticleSet(dir / "0/fluid", broken, o);
        const auto r = runBeside(bin + "/sphCheckCase -case " + dir.string(), dir);
        EXPECT_EQ(r.status, 1) << fault.what << "\n" << r.out << r.err;
        EXPECT_NE(r.out.find((dir / "0/fluid").string()), std::string::npos) << r.out;
        EXPECT_NE(r.out.find(fault.what), std::string::npos) << fault.what << "\n" << r.out;
    }
    fs::remove_all(dir);
    fs::remove_all(dir.string() + "_out");
}

TEST(SphFlowDryRun, AGoodCaseExitsZeroAndWritesNothing)
{
    const fs::path dir = makeCase("dryRun");
    const auto before = folderContents(dir);
    const auto r = runBeside(bin + "/sphFlow -dry-run -case " + dir.string(), dir);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    expectGoodSummary(r.out);
    EXPECT_NE(r.out.find("nothing was written"), std::string::npos) << r.out;
    EXPECT_TRUE(folderContents(dir) == before);
    EXPECT_FALSE(fs::exists(dir / "postProcessing"));
    fs::remove_all(dir);
    fs::remove_all(dir.string() + "_out");
}

TEST(SphFlowDryRun, ABadCaseFailsNamingTheFileAndLine)
{
    const fs::path dir = makeCase("dryRunBad");
    std::ofstream(dir / "system/controlDict", std::ios::app) << "\nmaxCFL fast;\n";
    const auto before = folderContents(dir);
    const auto r = runBeside(bin + "/sphFlow -dry-run -case " + dir.string(), dir);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const std::string all = r.out + r.err;
    EXPECT_NE(all.find((dir / "system/controlDict").string() + " at line 5"), std::string::npos) << all;
    EXPECT_NE(all.find("maxCFL"), std::string::npos) << all;
    EXPECT_TRUE(folderContents(dir) == before);
    fs::remove_all(dir);
    fs::remove_all(dir.string() + "_out");
}
