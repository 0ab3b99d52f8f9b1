// Function objects as a user runs them: sphFlow writes probes, forces and gauges during a run;
// sphPostProcess recomputes them from the stored time folders and gets the run's own rows; and
// startFrom startTime finds a folder by its value.
#include "programRunner.H"
#include "smallCase.H"
#include "fieldIO.H"
#include "timeFolders.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;
using sph::testing::readFile;
using sph::testing::runLogged;

using sph::testing::writeDictionary;

const std::string functions =
    "functions\n{\n"
    "    energy { type energy; }\n"
    "    wallProbes { type probes; fields (p U); probeLocations ((0.04 0.01 0) (0.074 0.02 0)); }\n"
    "    floor { type forces; patches (yMin); CofR (0.04 0 0); }\n"
    "    gauges { type surfaceElevation; gaugeLocations ((0.02 0 0) (0.06 0 0)); }\n"
    "}\n";

std::string controlDict(double endTime, const std::string& startFrom = "latestTime", const std::string& write = "")
{
    std::ostringstream os;
    os << "application sphFlow; startFrom " << startFrom << "; stopAt endTime; endTime " << endTime
       << "; deltaT 1e-4; " << (write.empty() ? "writeControl adjustableRunTime; writeInterval 0.005;" : write)
       << " writeFormat binary; writePrecision 17; logInterval 50;\n" << functions;
    return os.str();
}

// A small sloshing tank (a meniscus sets the water moving), deltaSPH.
fs::path makeCase(const std::string& name)
{
    return sph::testing::makeSmallCase("testSphPostProcess_" + name, controlDict(0.01),
                                       "meniscus { height 8 [mm]; width 12 [mm]; } ",
                                       "#includeEtc \"caseDicts/sphSchemes/deltaSPH\"\n");
}

std::vector<std::string> dataRows(const fs::path& file)
{
    std::ifstream is(file);
    std::vector<std::string> rows;
    std::string line;
    while (std::getline(is, line))
        if (!line.empty() && line[0] != '#') rows.push_back(line);
    return rows;
}

TEST(SphPostProcess, RecomputesTheRunsOwnRowsFromTheTimeFolders)
{
    const fs::path dir = makeCase("rows");
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find("Function object wallProbes (probes)"), std::string::npos) << log;
    // During the run: a row a step plus the final one, with OpenFOAM's probe header.
    const auto p = dataRows(dir / "postProcessing/wallProbes/0/p");
    const auto energy = dataRows(dir / "postProcessing/energy/0/energy.dat");
    ASSERT_GT(p.size(), 10u);
    EXPECT_EQ(p.size(), energy.size());
    EXPECT_NE(readFile(dir / "postProcessing/wallProbes/0/p").find("# Probe 1 (0.074 0.02 0)"), std::string::npos);
    EXPECT_EQ(dataRows(dir / "postProcessing/floor/0/force.dat").size(), p.size());
    EXPECT_EQ(dataRows(dir / "postProcessing/floor/0/moment.dat").size(), p.size());
    EXPECT_EQ(dataRows(dir / "postProcessing/gauges/0/height").size(), p.size());

    // Afterwards, from the binary time folder at the end time: the very same rows (the same state, the
    // same evaluation of the right-hand side, the same works read back from uniform/time).
    ASSERT_EQ(runLogged(bin + "/sphPostProcess -case " + dir.string() + " -latestTime", dir / "log.sphPostProcess"), 0)
        << readFile(dir / "log.sphPostProcess");
    for (const char* file : {"wallProbes/%/p", "wallProbes/%/U", "floor/%/force.dat", "floor/%/moment.dat", "gauges/%/height",
                             "energy/%/energy.dat"})
    {
        std::string during = file, after = file;
        during.replace(during.find('%'), 1, "0");
        after.replace(after.find('%'), 1, "0.01");
        const auto a = dataRows(dir / "postProcessing" / during), b = dataRows(dir / "postProcessing" / after);
        ASSERT_EQ(b.size(), 1u) << after;
        EXPECT_EQ(a.back(), b.front()) << file;
    }
    // -func selects; an unknown name lists the known ones; existing output is never overwritten.
    EXPECT_EQ(runLogged(bin + "/sphPostProcess -case " + dir.string() + " -time 0.005 -func gauges", dir / "log.func"), 0);
    EXPECT_TRUE(fs::exists(dir / "postProcessing/gauges/0.005/height"));
    EXPECT_FALSE(fs::exists(dir / "postProcessing/wallProbes/0.005"));
    EXPECT_NE(runLogged(bin + "/sphPostProcess -case " + dir.string() + " -func probes", dir / "log.bad"), 0);
    EXPECT_NE(readFile(dir / "log.bad").find("wallProbes"), std::string::npos) << readFile(dir / "log.bad");
    const std::string before = readFile(dir / "postProcessing/gauges/0.005/height");
    EXPECT_NE(runLogged(bin + "/sphPostProcess -case " + dir.string() + " -time 0.005 -func gauges", dir / "log.again"), 0);
    EXPECT_NE(readFile(dir / "log.again").find("never overwrites"), std::string::npos);
    EXPECT_EQ(readFile(dir / "postProcessing/gauges/0.005/height"), before);
    fs::remove_all(dir);
}

// startTime 2e-7 is the folder 2e-07, not 0/ (the folder used to be chosen through std::to_string,
// six decimals: "0.000000").
TEST(SphFlow, StartFromStartTimeFindsTheFolderByValue)
{
    const fs::path dir = makeCase("startTime");
    writeDictionary(dir / "system/controlDict", controlDict(4e-7, "latestTime", "writeControl timeStep; writeInterval 1; maxDeltaT 2e-7;"));
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
    ASSERT_TRUE(fs::exists(dir / "2e-07")) << readFile(dir / "log.sphFlow");
    fs::remove_all(dir / "4e-07");
    fs::remove_all(dir / "postProcessing");
    writeDictionary(dir / "system/controlDict",
              "startTime 2e-7;\n" + controlDict(4e-7, "startTime", "writeControl timeStep; writeInterval 1; maxDeltaT 2e-7;"));
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + dir.string(), dir / "log.restart"), 0) << readFile(dir / "log.restart");
    EXPECT_NE(readFile(dir / "log.restart").find("Starting from time 2e-07"), std::string::npos) << readFile(dir / "log.restart");
    fs::remove_all(dir);
}

// A start folder's other particle sets and the fluid's extra fields were dropped by the first write;
// they are carried: the sets unchanged, the fields with their particles.
TEST(SphFlow, OtherParticleSetsAndExtraFluidFieldsAreCarried)
{
    const fs::path dir = makeCase("carried");
    sph::ParticleSet fluid = sph::readParticleSet(dir / "0/fluid");
    std::vector<double> dye(fluid.size());
    for (std::size_t i = 0; i < dye.size(); ++i) dye[i] = static_cast<double>(i % 7);
    sph::FieldWriteOptions binary;
    binary.format = sph::WriteFormat::binary;
    sph::writeScalarField(dir / "0/fluid/dye", dye, binary);
    sph::ParticleSet marks("marks");
    marks.positions() = {sph::vector(0.01, 0.07, 0), sph::vector(0.05, 0.07, 0)};
    marks.labelField("id") = {1, 2};
    fs::create_directories(dir / "0/marks");
    sph::writeParticleSet(dir / "0/marks", marks, binary);
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + dir.string(), dir / "log.sphFlow"), 0) << readFile(dir / "log.sphFlow");
    const std::string log = readFile(dir / "log.sphFlow");
    EXPECT_NE(log.find("Particle set marks (2 particles)"), std::string::npos) << log;
    EXPECT_NE(log.find("not computed: dye"), std::string::npos) << log;
    const sph::ParticleSet marksAfter = sph::readParticleSet(dir / "0.01/marks");
    EXPECT_EQ(marksAfter.positions(), marks.positions());
    EXPECT_EQ(marksAfter.labelField("id"), marks.labelField("id"));
    const sph::ParticleSet fluidAfter = sph::readParticleSet(dir / "0.01/fluid");
    ASSERT_TRUE(fluidAfter.hasScalar("dye"));
    EXPECT_EQ(fluidAfter.scalarField("dye"), dye);
    EXPECT_NE(fluidAfter.positions(), fluid.positions());  // the fluid itself moved
    fs::remove_all(dir);
}

} // namespace
