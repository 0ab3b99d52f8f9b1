// Time folders: names as C++ iostreams print them, the precision bump on a collision, listing and
// selecting times, atomic writes that survive a crash, overwriting, and purgeWrite.
#include "timeFolders.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::TimeDir;
using sph::TimeFormat;
using sph::TimeFormatKind;

namespace
{

class TimeFoldersTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-timeFolders-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        case_ = pattern;
    }
    void TearDown() override { fs::remove_all(case_); }

    fs::path case_;
};

std::vector<std::string> names(const std::vector<TimeDir>& times)
{
    std::vector<std::string> n;
    for (const auto& t : times) n.push_back(t.name);
    return n;
}

sph::ParticleSet makeSet(const std::string& name, std::size_t n, double offset)
{
    sph::ParticleSet s(name);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double x = offset + 0.1 * static_cast<double>(i);
        s.positions().emplace_back(x, 1.0 / 3.0 + x, -0.0);
        s.vectorField("U").emplace_back(-x, 0.0, 1e-300);
        s.scalarField("rho").push_back(1000.0 + x);
        s.labelField("id").push_back(static_cast<sph::label>(i));
    }
    return s;
}

sph::Dictionary uniformTime(double value, const std::string& name, long index)
{
    sph::Dictionary d;
    d.set("value", value);
    d.set("name", "\"" + name + "\"");
    d.set("index", index);
    d.set("deltaT", 1e-4);
    d.set("deltaT0", 1e-4);
    return d;
}

sph::FieldWriteOptions binary()
{
    sph::FieldWriteOptions o;
    o.format = sph::WriteFormat::binary;
    return o;
}

std::vector<std::string> folderContents(const fs::path& dir)
{
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(dir)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
}

} // namespace

// -- names

TEST(TimeName, GeneralAsIostreamsPrint)
{
    const TimeFormat f{TimeFormatKind::general, 6};
    EXPECT_EQ(sph::timeName(0, f), "0");
    EXPECT_EQ(sph::timeName(0.05, f), "0.05");
    EXPECT_EQ(sph::timeName(1e-05, f), "1e-05");
    EXPECT_EQ(sph::timeName(0.000125, f), "0.000125");
    EXPECT_EQ(sph::timeName(0.1, f), "0.1");
    EXPECT_EQ(sph::timeName(0.1 + 0.2, f), "0.3");  // 0.30000000000000004 rounds to 6 digits
    EXPECT_EQ(sph::timeName(1, f), "1");
    EXPECT_EQ(sph::timeName(2.5, f), "2.5");
    EXPECT_EQ(sph::timeName(100000, f), "100000");
    EXPECT_EQ(sph::timeName(1e6, f), "1e+06");
    EXPECT_EQ(sph::timeName(1234567, f), "1.23457e+06");
    EXPECT_EQ(sph::timeName(1.0 / 3.0, TimeFormat{TimeFormatKind::general, 3}), "0.333");
    EXPECT_EQ(sph::timeName(1.0 / 3.0, TimeFormat{TimeFormatKind::general, 8}), "0.33333333");
}

TEST(TimeName, FixedAsIostreamsPrint)
{
    const TimeFormat f{TimeFormatKind::fixed, 3};
    EXPECT_EQ(sph::timeName(0.05, f), "0.050");
    EXPECT_EQ(sph::timeName(1, f), "1.000");
    EXPECT_EQ(sph::timeName(0, f), "0.000");
    EXPECT_EQ(sph::timeName(12.3456, f), "12.346");
    EXPECT_EQ(sph::timeName(0.0004, f), "0.000");
    EXPECT_EQ(sph::timeName(0.05, TimeFormat{TimeFormatKind::fixed, 0}), "0");
}

TEST(TimeName, ScientificAsIostreamsPrint)
{
    const TimeFormat f{TimeFormatKind::scientific, 3};
    EXPECT_EQ(sph::timeName(0.05, f), "5.000e-02");
    EXPECT_EQ(sph::timeName(1, f), "1.000e+00");
    EXPECT_EQ(sph::timeName(0, f), "0.000e+00");
    EXPECT_EQ(sph::timeName(123456, TimeFormat{TimeFormatKind::scientific, 2}), "1.23e+05");
}

TEST(TimeName, ParseTimeFormat)
{
    EXPECT_EQ(sph::parseTimeFormat("general"), TimeFormatKind::general);
    EXPECT_EQ(sph::parseTimeFormat("fixed"), TimeFormatKind::fixed);
    EXPECT_EQ(sph::parseTimeFormat("scientific"), TimeFormatKind::scientific);
    EXPECT_THROW(sph::parseTimeFormat("engineering"), std::invalid_argument);
}

TEST(DistinctTimeName, RaisesPrecisionOnCollision)
{
    TimeFormat f{TimeFormatKind::general, 6};
    ::testing::internal::CaptureStderr();
    // At 6 digits both print as "0.1"; 7 digits tell them apart.
    EXPECT_EQ(sph::distinctTimeName(0.1000001, 0.1, f), "0.1000001");
    const std::string warning = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(f.precision, 7);
    EXPECT_NE(warning.find("timePrecision"), std::string::npos) << "no warning on stderr: '" << warning << "'";
    EXPECT_NE(warning.find("6"), std::string::npos);
    EXPECT_NE(warning.find("7"), std::string::npos);

    // The raised precision is kept for the following times.
    EXPECT_EQ(sph::distinctTimeName(0.2, 0.1000001, f), "0.2");
    EXPECT_EQ(f.precision, 7);
}

TEST(DistinctTimeName, RaisesAsFarAsNeeded)
{
    TimeFormat f{TimeFormatKind::general, 6};
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(sph::distinctTimeName(0.10000000001, 0.1, f), "0.10000000001");
    ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(f.precision, 11);

    TimeFormat fixed{TimeFormatKind::fixed, 3};
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(sph::distinctTimeName(0.1004, 0.1, fixed), "0.1004");
    ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(fixed.precision, 4);
}

TEST(DistinctTimeName, KeepsPrecisionWithoutCollision)
{
    TimeFormat f{TimeFormatKind::general, 6};
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(sph::distinctTimeName(0.2, 0.1, f), "0.2");
    // The same time twice is no collision to resolve (and must not loop).
    EXPECT_EQ(sph::distinctTimeName(0.1, 0.1, f), "0.1");
    const std::string warning = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(f.precision, 6);
    EXPECT_EQ(warning, "");
}

// -- listing and selecting

// A crash between the two renames of an overwrite leaves only ".<name>.old". Listing leaves it where
// it is: a reader (particlesToVTK) listing a case while sphFlow overwrites 0.4 sees exactly this state
// between the writer's two renames, and a rename of its own would make the writer's second one fail.
TEST_F(TimeFoldersTest, ListTimesLeavesAnInterruptedOverwriteAlone)
{
    fs::create_directories(case_ / "0");
    fs::create_directories(case_ / ".0.4.old" / "fluid");
    fs::create_directories(case_ / ".0.4.writing");
    const auto times = sph::listTimes(case_);
    EXPECT_EQ(names(times), std::vector<std::string>{"0"});
    EXPECT_TRUE(fs::exists(case_ / ".0.4.old" / "fluid"));
    EXPECT_FALSE(fs::exists(case_ / "0.4"));
    EXPECT_TRUE(fs::exists(case_ / ".0.4.writing"));
}

// Where a run starts, nothing else writes the case: the backup is put back as the time it was.
TEST_F(TimeFoldersTest, RecoverInterruptedWritesRestoresTheBackup)
{
    fs::create_directories(case_ / "0");
    fs::create_directories(case_ / ".0.4.old" / "fluid");
    std::ofstream(case_ / ".0.4.old" / "fluid" / "rho") << "the last complete 0.4\n";
    fs::create_directories(case_ / ".0.4.writing");
    ::testing::internal::CaptureStderr();
    sph::recoverInterruptedWrites(case_);
    const std::string warning = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(warning.find("0.4"), std::string::npos) << "the restore is not reported: '" << warning << "'";
    EXPECT_EQ(names(sph::listTimes(case_)), (std::vector<std::string>{"0", "0.4"}));
    EXPECT_TRUE(fs::is_regular_file(case_ / "0.4" / "fluid" / "rho"));
    EXPECT_FALSE(fs::exists(case_ / ".0.4.old"));
}

// A backup beside its complete folder (the overwrite finished, its clean-up did not) is not put back
// over the newer folder; hidden folders that are no time's backup are left alone.
TEST_F(TimeFoldersTest, RecoverInterruptedWritesKeepsCompleteFolders)
{
    fs::create_directories(case_ / "0.1" / "newer");
    fs::create_directories(case_ / ".0.1.old" / "older");
    fs::create_directories(case_ / ".cache.old");
    fs::create_directories(case_ / ".old");
    sph::recoverInterruptedWrites(case_);
    EXPECT_TRUE(fs::exists(case_ / "0.1" / "newer"));
    EXPECT_FALSE(fs::exists(case_ / "0.1" / "older"));
    EXPECT_TRUE(fs::exists(case_ / ".0.1.old"));
    EXPECT_TRUE(fs::exists(case_ / ".cache.old"));
    EXPECT_FALSE(fs::exists(case_ / "cache"));
    EXPECT_TRUE(fs::exists(case_ / ".old"));
}

TEST_F(TimeFoldersTest, ListTimesSortsNumericallyAndSkipsOthers)
{
    for (const char* d : {"0", "0.1", "0.05", "1e-05", "10", "2", "constant", "system", "abc", "0.1abc",
                          ".0.3.writing", ".0.1.old", "VTK", "nan", "inf"})
    {
        fs::create_directories(case_ / d);
    }
    std::ofstream(case_ / "0.7") << "a file, not a time folder\n";
    const auto times = sph::listTimes(case_);
    // Sorted by value, not by name ("10" < "2" as strings, "1e-05" after "0.1"). A staging folder is
    // no time, nor is an overwrite's backup ".0.1.old".
    EXPECT_EQ(names(times), (std::vector<std::string>{"0", "1e-05", "0.05", "0.1", "2", "10"}));
    ASSERT_EQ(times.size(), 6u);
    EXPECT_TRUE(fs::exists(case_ / ".0.1.old"));  // listing is read-only
    EXPECT_EQ(times[1].value, 1e-05);
    EXPECT_EQ(times[5].value, 10.0);
}

TEST_F(TimeFoldersTest, ListTimesOfMissingCaseIsEmpty)
{
    EXPECT_TRUE(sph::listTimes(case_ / "nothing").empty());
    EXPECT_TRUE(sph::listTimes(case_).empty());
}

TEST(SelectTimes, RangesLatestAndNoZero)
{
    const std::vector<TimeDir> times{{0, "0"}, {0.1, "0.1"}, {0.2, "0.2"}, {0.3, "0.3"}, {0.4, "0.4"}};
    using v = std::vector<std::string>;
    EXPECT_EQ(names(sph::selectTimes(times, "", false, false)), (v{"0", "0.1", "0.2", "0.3", "0.4"}));
    EXPECT_EQ(names(sph::selectTimes(times, ":0.1,0.3", false, false)), (v{"0", "0.1", "0.3"}));
    EXPECT_EQ(names(sph::selectTimes(times, "0.2:", false, false)), (v{"0.2", "0.3", "0.4"}));
    EXPECT_EQ(names(sph::selectTimes(times, "0.1:0.3", false, false)), (v{"0.1", "0.2", "0.3"}));
    EXPECT_EQ(names(sph::selectTimes(times, "0.25", false, false)), v{});  // a single time matches only itself
    EXPECT_EQ(names(sph::selectTimes(times, "", true, false)), v{"0.4"});
    EXPECT_EQ(names(sph::selectTimes(times, ":0.2", true, false)), v{"0.2"});  // latest of the selection
    EXPECT_EQ(names(sph::selectTimes(times, "", false, true)), (v{"0.1", "0.2", "0.3", "0.4"}));
    EXPECT_EQ(names(sph::selectTimes(times, ":0.1,0.3", false, true)), (v{"0.1", "0.3"}));
    EXPECT_EQ(names(sph::selectTimes({{0, "0"}}, "", true, true)), v{});
}

TEST(SelectTimes, EndsMatchRoundedNames)
{
    // A folder's value is as good as its printed name: 0.1 + 0.2 is 0.30000000000000004, yet a
    // range ending at 0.3 (and the single time 0.3) must include it.
    const std::vector<TimeDir> times{{0.1, "0.1"}, {0.1 + 0.2, "0.3"}, {0.5, "0.5"}};
    using v = std::vector<std::string>;
    EXPECT_EQ(names(sph::selectTimes(times, ":0.3", false, false)), (v{"0.1", "0.3"}));
    EXPECT_EQ(names(sph::selectTimes(times, "0.3", false, false)), v{"0.3"});
    EXPECT_EQ(names(sph::selectTimes(times, "0.30000000000000004:", false, false)), (v{"0.3", "0.5"}));
}

// startTime 2e-7 names the folder 2e-07: matched by value, not through a printed form of startTime
// (std::to_string's six decimals make it "0.000000", which selects 0/).
TEST_F(TimeFoldersTest, FindTimeMatchesTheFolderByValue)
{
    for (const char* d : {"0", "2e-07", "1e-06"}) fs::create_directories(case_ / d);
    const std::vector<TimeDir> times = sph::listTimes(case_);
    ASSERT_EQ(times.size(), 3u);
    const TimeDir* found = sph::findTime(times, 2e-7);
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(found->name, "2e-07");
    ASSERT_NE(sph::findTime(times, 0.0), nullptr);
    EXPECT_EQ(sph::findTime(times, 0.0)->name, "0");
    ASSERT_NE(sph::findTime(times, 1e-6), nullptr);
    EXPECT_EQ(sph::findTime(times, 1e-6)->name, "1e-06");
    // No folder between the ones there are, and no time is near 0 but 0 itself.
    EXPECT_EQ(sph::findTime(times, 3e-7), nullptr);
    EXPECT_EQ(sph::findTime(times, 1e-300), nullptr);
    EXPECT_EQ(sph::findTime({}, 0.0), nullptr);
}

TEST(FindTime, ToleratesRoundingAndPicksTheNearest)
{
    // 0.1 + 0.2 is 0.30000000000000004: the folder "0.3" is that time.
    const std::vector<TimeDir> times{{0.1, "0.1"}, {0.3, "0.3"}};
    ASSERT_NE(sph::findTime(times, 0.1 + 0.2), nullptr);
    EXPECT_EQ(sph::findTime(times, 0.1 + 0.2)->name, "0.3");
    EXPECT_EQ(sph::findTime(times, 0.3 * (1 + 1e-9)), nullptr);  // a different time, not a rounding
    // Names that took a raised timePrecision: each value finds its own folder.
    const std::vector<TimeDir> close{{0.1, "0.1"}, {0.1000000000000001, "0.1000000000000001"}};
    ASSERT_NE(sph::findTime(close, 0.1000000000000001), nullptr);
    EXPECT_EQ(sph::findTime(close, 0.1000000000000001)->name, "0.1000000000000001");
    EXPECT_EQ(sph::findTime(close, 0.1)->name, "0.1");
}

TEST(SelectTimes, BadRangeThrows)
{
    const std::vector<TimeDir> times{{0, "0"}, {0.1, "0.1"}};
    EXPECT_THROW(sph::selectTimes(times, "abc", false, false), std::invalid_argument);
    EXPECT_THROW(sph::selectTimes(times, "0.1:x", false, false), std::invalid_argument);
    EXPECT_THROW(sph::selectTimes(times, "y:0.1", false, false), std::invalid_argument);
}

// -- writing and reading

TEST_F(TimeFoldersTest, WriteThenReadRoundTrip)
{
    const sph::ParticleSet fluid = makeSet("fluid", 7, 0.0), wall = makeSet("wall", 3, 5.0);
    sph::writeTimeFolder(case_, "0.1", {&wall, &fluid}, uniformTime(0.1, "0.1", 10), binary());

    EXPECT_TRUE(fs::is_regular_file(case_ / "0.1" / "uniform" / "time"));
    EXPECT_TRUE(fs::is_regular_file(case_ / "0.1" / "fluid" / "positions"));
    EXPECT_EQ(names(sph::listTimes(case_)), std::vector<std::string>{"0.1"});
    // Nothing but the time folder is left in the case (no staging or backup folder).
    EXPECT_EQ(folderContents(case_), std::vector<std::string>{"0.1"});

    const auto sets = sph::readTimeFolder(case_, "0.1");
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets[0].name(), "fluid");  // sorted by name
    EXPECT_EQ(sets[1].name(), "wall");
    EXPECT_TRUE(sets[0] == fluid);  // binary: exact
    EXPECT_TRUE(sets[1] == wall);

    const sph::Dictionary t = sph::Dictionary::read(case_ / "0.1" / "uniform" / "time");
    EXPECT_EQ(t.getScalar("value"), 0.1);
    EXPECT_EQ(t.getLabel("index"), 10);
    EXPECT_EQ(t.getScalar("deltaT"), 1e-4);
}

TEST_F(TimeFoldersTest, FieldHeadersNameTheirLocation)
{
    const sph::ParticleSet fluid = makeSet("fluid", 2, 0.0);
    sph::writeTimeFolder(case_, "0.25", {&fluid}, uniformTime(0.25, "0.25", 1), binary());
    std::ifstream is(case_ / "0.25" / "fluid" / "rho");
    const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("0.25/fluid"), std::string::npos) << "location of 0.25/fluid/rho not in its header";
}

TEST_F(TimeFoldersTest, OverwriteReplacesTheWholeFolder)
{
    sph::ParticleSet first = makeSet("fluid", 3, 0.0);
    first.scalarField("extra").assign(3, 1.0);
    const sph::ParticleSet stale = makeSet("gone", 2, 0.0);
    sph::writeTimeFolder(case_, "0.1", {&first, &stale}, uniformTime(0.1, "0.1", 1), binary());

    const sph::ParticleSet second = makeSet("fluid", 5, 1.0);
    sph::writeTimeFolder(case_, "0.1", {&second}, uniformTime(0.1, "0.1", 2), binary());

    const auto sets = sph::readTimeFolder(case_, "0.1");
    ASSERT_EQ(sets.size(), 1u);  // the set "gone" went with the old folder
    EXPECT_TRUE(sets[0] == second);  // and so did the field "extra"
    EXPECT_FALSE(sets[0].hasScalar("extra"));
    EXPECT_EQ(sph::Dictionary::read(case_ / "0.1" / "uniform" / "time").getLabel("index"), 2);
    EXPECT_EQ(folderContents(case_), std::vector<std::string>{"0.1"});
}

TEST_F(TimeFoldersTest, CrashLeftoverIsNotATime)
{
    // A writer killed half-way leaves its hidden staging folder, with partial files in it.
    const sph::ParticleSet fluid = makeSet("fluid", 4, 0.0);
    sph::writeTimeFolder(case_, "0.1", {&fluid}, uniformTime(0.1, "0.1", 1), binary());
    fs::create_directories(case_ / ".0.2.writing" / "fluid");
    std::ofstream(case_ / ".0.2.writing" / "fluid" / "positions") << "FoamFile { format binary; class vectorField;";

    EXPECT_EQ(names(sph::listTimes(case_)), std::vector<std::string>{"0.1"});
    EXPECT_EQ(names(sph::selectTimes(sph::listTimes(case_), "", true, false)), std::vector<std::string>{"0.1"});

    // The restarted run writes 0.2 again, over the leftover.
    const sph::ParticleSet later = makeSet("fluid", 4, 2.0);
    sph::writeTimeFolder(case_, "0.2", {&later}, uniformTime(0.2, "0.2", 2), binary());
    EXPECT_EQ(names(sph::listTimes(case_)), (std::vector<std::string>{"0.1", "0.2"}));
    EXPECT_FALSE(fs::exists(case_ / ".0.2.writing"));
    const auto sets = sph::readTimeFolder(case_, "0.2");
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_TRUE(sets[0] == later);
}

TEST_F(TimeFoldersTest, ReadTimeFolderIgnoresHiddenAndUniform)
{
    const sph::ParticleSet fluid = makeSet("fluid", 2, 0.0);
    sph::writeTimeFolder(case_, "0", {&fluid}, uniformTime(0, "0", 0), binary());
    fs::create_directories(case_ / "0" / ".fluid.tmp");
    const auto sets = sph::readTimeFolder(case_, "0");
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].name(), "fluid");
}

TEST_F(TimeFoldersTest, ReadMissingTimeFolderRaises)
{
    EXPECT_THROW(sph::readTimeFolder(case_, "0.5"), sph::IOError);
}

TEST_F(TimeFoldersTest, PurgeKeepsFirstAndLastN)
{
    for (const char* d : {"0", "1e-05", "0.0002", "0.003", "0.04", "0.5", "6", "constant", "system"}) fs::create_directories(case_ / d);
    sph::purgeTimeFolders(case_, 0);  // 0 keeps all
    EXPECT_EQ(sph::listTimes(case_).size(), 7u);
    sph::purgeTimeFolders(case_, 10);  // more than there are: nothing to do
    EXPECT_EQ(sph::listTimes(case_).size(), 7u);

    sph::purgeTimeFolders(case_, 2);
    // In time order: the initial folder, then the last two (not the last two names as strings).
    EXPECT_EQ(names(sph::listTimes(case_)), (std::vector<std::string>{"0", "0.5", "6"}));
    EXPECT_TRUE(fs::is_directory(case_ / "constant"));
    EXPECT_TRUE(fs::is_directory(case_ / "system"));

    sph::purgeTimeFolders(case_, 1);
    EXPECT_EQ(names(sph::listTimes(case_)), (std::vector<std::string>{"0", "6"}));
}

TEST_F(TimeFoldersTest, PurgeKeepsTheFirstEvenWhenItIsNotZero)
{
    // A run restarted from 0.5 with 0/ removed still keeps its first folder.
    for (const char* d : {"0.5", "0.6", "0.7", "0.8"}) fs::create_directories(case_ / d);
    sph::purgeTimeFolders(case_, 1);
    EXPECT_EQ(names(sph::listTimes(case_)), (std::vector<std::string>{"0.5", "0.8"}));
}
