// system/controlDict: times that leave nothing to run are errors naming the file, the line and the
// keyword, rather than a run of 0 steps that still truncates the case's energy.dat.
#include "controlDict.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace
{

class ControlDictTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-controlDict-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        case_ = pattern;
        fs::create_directories(case_ / "system");
    }
    void TearDown() override { fs::remove_all(case_); }

    // endTime alone on line 4, so that the error's line is known.
    void writeControlDict(const std::string& startFrom, const std::string& startTime, const std::string& endTime)
    {
        std::ofstream(case_ / "system/controlDict")
            << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
            << "startFrom " << startFrom << ";\n"
            << "startTime " << startTime << ";\n"
            << "endTime " << endTime << ";\n"
            << "deltaT 1e-4; writeControl adjustableRunTime; writeInterval 0.05;\n";
    }

    fs::path case_;
};

void expectEndTimeError(const fs::path& caseDir)
{
    try
    {
        sph::ControlDict::read(caseDir);
        ADD_FAILURE() << "endTime not after startTime was accepted";
    }
    catch (const sph::IOError& e)
    {
        EXPECT_EQ(e.file(), (caseDir / "system/controlDict").string());
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.keyword(), "endTime");
        const std::string text = e.what();
        EXPECT_NE(text.find("controlDict"), std::string::npos) << text;
        EXPECT_NE(text.find("startTime"), std::string::npos) << text;  // says what it must exceed
    }
}

} // namespace

TEST_F(ControlDictTest, EndTimeEqualToStartTimeIsAnError)
{
    writeControlDict("startTime", "0.5", "0.5");
    expectEndTimeError(case_);
}

TEST_F(ControlDictTest, EndTimeBeforeStartTimeIsAnError)
{
    writeControlDict("startTime", "0.5", "0.2");
    expectEndTimeError(case_);
}

TEST_F(ControlDictTest, EndTimeAfterStartTimeIsRead)
{
    writeControlDict("startTime", "2e-7", "1e-6");
    const sph::ControlDict c = sph::ControlDict::read(case_);
    EXPECT_EQ(c.startFrom, sph::ControlDict::StartFrom::startTime);
    EXPECT_EQ(c.startTime, 2e-7);
    EXPECT_EQ(c.endTime, 1e-6);
}

// With latestTime the run starts from the last folder, not from startTime: only the solver, which
// knows that folder, can compare endTime with it.
TEST_F(ControlDictTest, LatestTimeIgnoresStartTime)
{
    writeControlDict("latestTime", "0.5", "0.2");
    const sph::ControlDict c = sph::ControlDict::read(case_);
    EXPECT_EQ(c.startFrom, sph::ControlDict::StartFrom::latestTime);
    EXPECT_EQ(c.endTime, 0.2);
}

// OpenFOAM's writeCompression, in each of its spellings; anything else names the valid ones.
TEST_F(ControlDictTest, WriteCompressionSwitchesGzippedFieldFiles)
{
    for (const auto& [word, compressed] : std::vector<std::pair<std::string, bool>>{
             {"on", true}, {"yes", true}, {"true", true}, {"compressed", true},
             {"off", false}, {"no", false}, {"false", false}, {"uncompressed", false}})
    {
        writeControlDict("latestTime", "0", "1");
        std::ofstream(case_ / "system/controlDict", std::ios::app) << "writeCompression " << word << ";\n";
        EXPECT_EQ(sph::ControlDict::read(case_).writeOptions.compressed, compressed) << word;
    }
    writeControlDict("latestTime", "0", "1");
    EXPECT_FALSE(sph::ControlDict::read(case_).writeOptions.compressed);  // off by default, as OpenFOAM
    std::ofstream(case_ / "system/controlDict", std::ios::app) << "writeCompression zip;\n";
    try
    {
        sph::ControlDict::read(case_);
        ADD_FAILURE() << "writeCompression zip was accepted";
    }
    catch (const sph::IOError& e)
    {
        EXPECT_EQ(e.line(), 6);
        EXPECT_NE(std::string(e.what()).find("Valid types are"), std::string::npos) << e.what();
    }
}
