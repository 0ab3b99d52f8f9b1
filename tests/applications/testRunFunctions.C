// etc/RunFunctions as the tutorials' Allclean use it: cleanCase removes time folders and output, and
// restores what a script kept as an original (0.orig, <file>.orig).
#include "programRunner.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

const std::string sourceDir = SLOSHSPH_SOURCE_DIR;

using sph::testing::readFile;

class RunFunctionsTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-runFunctions-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        case_ = pattern;
    }
    void TearDown() override { fs::remove_all(case_); }

    static void writeText(const fs::path& file, const std::string& text)
    {
        fs::create_directories(file.parent_path());
        std::ofstream(file) << text;
    }

    // Runs `function` in the case with RunFunctions sourced; returns its exit status.
    int runInCase(const std::string& function)
    {
        const std::string command = "bash -c 'source \"" + sourceDir + "/etc/RunFunctions\" && cd \"" + case_.string() +
                                    "\" && " + function + "'";
        const fs::path log = case_.string() + ".log";  // beside the case: cleanCase removes log.* in it
        const int status = sph::testing::runLogged(command, log);
        fs::remove(log);
        return status;
    }

    fs::path case_;
};

} // namespace

TEST_F(RunFunctionsTest, CleanCaseRestoresZeroFromZeroOrig)
{
    writeText(case_ / "0.orig/fluid/U", "pristine U\n");
    writeText(case_ / "0/fluid/U", "U a script changed\n");
    writeText(case_ / "0/fluid/extra", "a field the script added\n");
    writeText(case_ / "0.5/fluid/U", "a later time\n");
    writeText(case_ / "1e-05/fluid/U", "an early time\n");
    writeText(case_ / ".0.7.writing/fluid/U", "a staging folder\n");
    writeText(case_ / "log.sphFlow", "a log\n");
    writeText(case_ / "system/controlDict", "the case's own\n");

    ASSERT_EQ(runInCase("cleanCase"), 0);

    // 0.orig is the original that 0 is restored from: it must survive, and 0 must equal it.
    ASSERT_TRUE(fs::is_directory(case_ / "0.orig")) << "cleanCase removed 0.orig";
    EXPECT_EQ(readFile(case_ / "0.orig/fluid/U"), "pristine U\n");
    ASSERT_TRUE(fs::is_directory(case_ / "0"));
    EXPECT_EQ(readFile(case_ / "0/fluid/U"), "pristine U\n");
    EXPECT_FALSE(fs::exists(case_ / "0/fluid/extra"));

    EXPECT_FALSE(fs::exists(case_ / "0.5"));
    EXPECT_FALSE(fs::exists(case_ / "1e-05"));
    EXPECT_FALSE(fs::exists(case_ / ".0.7.writing"));
    EXPECT_FALSE(fs::exists(case_ / "log.sphFlow"));
    EXPECT_EQ(readFile(case_ / "system/controlDict"), "the case's own\n");
}

TEST_F(RunFunctionsTest, CleanCaseRemovesOnlyTimeFolders)
{
    writeText(case_ / "0/fluid/U", "generated\n");
    writeText(case_ / "0.25/fluid/U", "a time\n");
    writeText(case_ / "2e-07/fluid/U", "a time\n");
    writeText(case_ / "1.5e+06/fluid/U", "a time\n");
    writeText(case_ / "-0.1/fluid/U", "a time before 0\n");
    writeText(case_ / "2D/notes", "a folder whose name starts with a digit, not a time\n");
    writeText(case_ / "3.0.backup/notes", "not a time either\n");

    ASSERT_EQ(runInCase("cleanCase"), 0);

    EXPECT_EQ(readFile(case_ / "0/fluid/U"), "generated\n");  // no 0.orig: 0 stays
    EXPECT_FALSE(fs::exists(case_ / "0.25"));
    EXPECT_FALSE(fs::exists(case_ / "2e-07"));
    EXPECT_FALSE(fs::exists(case_ / "1.5e+06"));
    EXPECT_FALSE(fs::exists(case_ / "-0.1"));
    EXPECT_TRUE(fs::exists(case_ / "2D/notes"));
    EXPECT_TRUE(fs::exists(case_ / "3.0.backup/notes"));
}

TEST_F(RunFunctionsTest, CleanCaseRestoresKeptOriginals)
{
    writeText(case_ / "system/controlDict", "edited by a script\n");
    ASSERT_EQ(runInCase("keepOriginal system/controlDict"), 0);
    EXPECT_EQ(readFile(case_ / "system/controlDict.orig"), "edited by a script\n");
    writeText(case_ / "system/controlDict", "edited again\n");
    ASSERT_EQ(runInCase("keepOriginal system/controlDict"), 0);  // once: the first original is kept
    EXPECT_EQ(readFile(case_ / "system/controlDict.orig"), "edited by a script\n");

    ASSERT_EQ(runInCase("cleanCase"), 0);
    EXPECT_EQ(readFile(case_ / "system/controlDict"), "edited by a script\n");
    EXPECT_FALSE(fs::exists(case_ / "system/controlDict.orig"));
}
