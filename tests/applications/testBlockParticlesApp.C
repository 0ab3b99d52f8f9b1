// The blockParticles application, run as a user runs it: -case on a temporary case, the exit code,
// the files of 0/, the "End" line, and a misspelled keyword reported with file, line and keyword.
#include "programRunner.H"
#include "fieldIO.H"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

const std::string blockParticlesBin = SLOSHSPH_BIN_DIR "/blockParticles";

const char* header(const std::string& location, const std::string& object)
{
    static std::string text;
    text = "/*--------------------------------*- C++ -*----------------------------------*\\\n"
           "  test case for blockParticles\n"
           "\\*---------------------------------------------------------------------------*/\n"
           "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    location \""
           + location + "\";\n    object " + object + ";\n}\n"
           "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return text.c_str();
}

// The dictionary of a 0.1 x 0.1 tank holding a 0.1 x 0.05 pool at dx 0.005 (200 particles), with
// `extra` as the first line after the header.
std::string blockParticlesDict(const std::string& extra = "", const std::string& dx = "0.005")
{
    return std::string(header("system", "blockParticlesDict")) + extra + "\n"
           + "dimension 2;\n"
             "dx " + dx + ";\n"
             "tank\n{\n    min (0 0 0);\n    max (0.1 0.1 0);\n"
             "    boundary { xMin wall; xMax wall; yMin wall; yMax wall; }\n}\n"
             "regions\n{\n    water { type box; min (0 0 0); max (0.1 0.05 0); }\n}\n"
             "hydrostatic yes;\n\n// ************************************************************************* //\n";
}

class BlockParticlesAppTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        ASSERT_TRUE(fs::exists(blockParticlesBin)) << blockParticlesBin << " is not built (cmake --build ... --target blockParticles)";
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-blockParticlesApp-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        case_ = pattern;
        fs::create_directories(case_ / "system");
        fs::create_directories(case_ / "constant");
        write("system/blockParticlesDict", blockParticlesDict());
        write("constant/transportProperties",
              std::string(header("constant", "transportProperties")) + "rho0 1000;\nnu 1e-6;\nc0 20;\n");
        write("constant/g", std::string(header("constant", "g")) + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    }
    void TearDown() override { fs::remove_all(case_); }

    void write(const std::string& relative, const std::string& text) const
    {
        std::ofstream os(case_ / relative, std::ios::binary);
        os << text;
    }

    // Runs blockParticles with `args`; returns the exit code, the output (stdout and stderr) in output_.
    int run(const std::string& args)
    {
        const fs::path log = case_ / "log.blockParticles";
        const int status = sph::testing::runLogged("'" + blockParticlesBin + "' " + args, log);
        output_ = sph::testing::readFile(log);
        fs::remove(log);
        return status;
    }

    std::string caseArg() const { return "-case '" + case_.string() + "'"; }
    bool printed(const std::string& what) const { return output_.find(what) != std::string::npos; }

    fs::path case_;
    std::string output_;
};

} // namespace

TEST_F(BlockParticlesAppTest, WritesTheInitialTimeFolder)
{
    ASSERT_EQ(run(caseArg()), 0) << output_;
    for (const char* f : {"positions", "U", "rho", "p", "m", "id"})
    {
        EXPECT_TRUE(fs::is_regular_file(case_ / "0" / "fluid" / f)) << "0/fluid/" << f << " missing";
    }
    EXPECT_TRUE(fs::is_regular_file(case_ / "0" / "uniform" / "time"));
    EXPECT_TRUE(fs::is_regular_file(case_ / "constant" / "tank"));
    EXPECT_TRUE(printed("\nEnd\n")) << output_;
    EXPECT_FALSE(printed("FATAL")) << output_;

    // What was written is what the library makes: 200 particles, hydrostatic at the bottom row.
    const sph::ParticleSet fluid = sph::readParticleSet(case_ / "0" / "fluid");
    ASSERT_EQ(fluid.size(), 200u);
    double pMax = 0;
    for (double p : fluid.scalarField("p")) pMax = std::max(pMax, p);
    // ascii at the default 6 digits: relative error at most 5e-6 (see testFieldIO)
    EXPECT_NEAR(pMax, 1000 * 9.81 * (0.05 - 0.0025), 5e-6 * pMax);
    // Nothing left behind by the atomic writes.
    for (const auto& e : fs::directory_iterator(case_)) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST_F(BlockParticlesAppTest, FollowsControlDictWriteFormat)
{
    write("system/controlDict", std::string(header("system", "controlDict"))
                                    + "application sphFlow;\nwriteFormat binary;\nwritePrecision 8;\n");
    ASSERT_EQ(run(caseArg()), 0) << output_;
    std::ifstream is(case_ / "0" / "fluid" / "positions", std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("binary;"), std::string::npos);
    EXPECT_NE(text.find("arch"), std::string::npos);
    EXPECT_EQ(sph::readParticleSet(case_ / "0" / "fluid").size(), 200u);
}

TEST_F(BlockParticlesAppTest, DictOptionReadsAnotherDictionary)
{
    write("system/blockParticlesDict.coarse", blockParticlesDict("", "0.01"));
    // An absolute path: how a relative -dict resolves with -case elsewhere is not pinned down here.
    ASSERT_EQ(run(caseArg() + " -dict '" + (case_ / "system/blockParticlesDict.coarse").string() + "'"), 0) << output_;
    EXPECT_EQ(sph::readParticleSet(case_ / "0" / "fluid").size(), 50u);  // 10 x 5
}

TEST_F(BlockParticlesAppTest, MisspelledKeywordFailsNamingFileLineAndKeyword)
{
    const std::string text = blockParticlesDict("hydrostatc no;");
    write("system/blockParticlesDict", text);
    const auto at = text.find("hydrostatc");
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    const int rc = run(caseArg());
    EXPECT_NE(rc, 0) << output_;
    EXPECT_TRUE(printed("FATAL")) << output_;
    EXPECT_TRUE(printed((case_ / "system" / "blockParticlesDict").string())) << "file not named:\n" << output_;
    EXPECT_TRUE(printed("line " + std::to_string(line))) << "line " << line << " not named:\n" << output_;
    EXPECT_TRUE(printed("hydrostatc")) << "keyword not named:\n" << output_;
    EXPECT_TRUE(printed("hydrostatic")) << "no suggestion:\n" << output_;
    EXPECT_FALSE(printed("\nEnd\n"));
    EXPECT_FALSE(fs::exists(case_ / "0")) << "a failed run must not write 0/";
}

TEST_F(BlockParticlesAppTest, MissingCaseFileFailsNamingIt)
{
    fs::remove(case_ / "constant" / "transportProperties");
    EXPECT_NE(run(caseArg()), 0) << output_;
    EXPECT_TRUE(printed("transportProperties")) << output_;
    EXPECT_FALSE(fs::exists(case_ / "0"));
}

TEST_F(BlockParticlesAppTest, MissingCaseDirectoryFails)
{
    EXPECT_NE(run("-case '" + (case_ / "nothing").string() + "'"), 0) << output_;
    EXPECT_TRUE(printed("nothing")) << output_;
}

TEST_F(BlockParticlesAppTest, UnknownOptionFails)
{
    EXPECT_NE(run(caseArg() + " -noSuchOption"), 0) << output_;
    EXPECT_TRUE(printed("noSuchOption")) << output_;
}

TEST_F(BlockParticlesAppTest, HelpPrintsUsage)
{
    EXPECT_EQ(run("-help"), 0) << output_;
    EXPECT_TRUE(printed("Usage")) << output_;
    EXPECT_TRUE(printed("-case")) << output_;
    EXPECT_TRUE(printed("-dict")) << output_;
    EXPECT_FALSE(fs::exists(case_ / "0"));
}

// dx = 1e-308 overflowed the lattice's counts, and the run ended with "no lattice point".
TEST_F(BlockParticlesAppTest, TinyDxFailsNamingDxAndTheCount)
{
    const std::string text = blockParticlesDict("", "1e-308");
    write("system/blockParticlesDict", text);
    EXPECT_NE(run(caseArg()), 0) << output_;
    EXPECT_TRUE(printed("FATAL")) << output_;
    EXPECT_TRUE(printed((case_ / "system" / "blockParticlesDict").string())) << output_;
    EXPECT_TRUE(printed("keyword 'dx'")) << output_;
    EXPECT_TRUE(printed("a lattice of 1e614 nodes")) << output_;
    EXPECT_FALSE(printed("no lattice point")) << output_;
    EXPECT_FALSE(fs::exists(case_ / "0"));
}

// A fluid box reaching above the tank was clipped to it without a word.
TEST_F(BlockParticlesAppTest, RegionOutsideTheTankFailsNamingRegionAndKeyword)
{
    std::string text = blockParticlesDict();
    text.replace(text.find("max (0.1 0.05 0)"), 16, "max (0.1 0.15 0)");
    write("system/blockParticlesDict", text);
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("max (0.1 0.15 0)")), '\n');
    EXPECT_NE(run(caseArg()), 0) << output_;
    EXPECT_TRUE(printed("FATAL")) << output_;
    EXPECT_TRUE(printed((case_ / "system" / "blockParticlesDict").string())) << output_;
    EXPECT_TRUE(printed("line " + std::to_string(line))) << output_;
    EXPECT_TRUE(printed("'water'")) << output_;
    EXPECT_TRUE(printed("regions/water/max")) << output_;
    EXPECT_FALSE(fs::exists(case_ / "0"));
}
