// Field files: ascii and binary round trips of scalar, vector and label fields and of whole particle
// sets, the FoamFile header, the uniform list form, and the errors a damaged file must raise.
#include "caseProperties.H"
#include "dictionary.H"
#include "fieldIO.H"
#include "particleSet.H"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::FieldWriteOptions;
using sph::IOError;
using sph::ParticleSet;
using sph::WriteFormat;

namespace
{

// A fresh folder per test, removed afterwards (mkdtemp: tests of several suites may run in parallel).
class FieldIOTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-fieldIO-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path dir_;
};

std::uint64_t bits(double x)
{
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

std::string readText(const fs::path& file)
{
    std::ifstream is(file, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

void writeText(const fs::path& file, const std::string& text)
{
    std::ofstream os(file, std::ios::binary);
    os << text;
}

// Values that stress a writer: not representable in decimal, signed zero, tiny, denormal, extreme.
std::vector<double> awkwardScalars()
{
    using lim = std::numeric_limits<double>;
    return {0.1, 1.0 / 3.0, -0.0, 0.0, 1e-300, lim::denorm_min(), 2.5e-310, lim::min(), lim::max(), lim::lowest(),
            -2.0 / 3.0, 1000.0 + 1e-9, std::acos(-1.0), 6.02214076e23, -1.0};
}

std::vector<sph::vector> awkwardVectors()
{
    const auto s = awkwardScalars();
    std::vector<sph::vector> v;
    for (std::size_t i = 0; i + 2 < s.size(); ++i) v.emplace_back(s[i], s[i + 1], s[i + 2]);
    return v;
}

std::vector<sph::label> awkwardLabels()
{
    return {0, 1, -1, 42, 123456789, -987654321, 1L << 40, -(1L << 40)};
}

FieldWriteOptions binaryOptions()
{
    FieldWriteOptions o;
    o.format = WriteFormat::binary;
    o.location = "0/fluid";
    return o;
}

FieldWriteOptions asciiOptions(int precision)
{
    FieldWriteOptions o;
    o.format = WriteFormat::ascii;
    o.precision = precision;
    o.location = "0/fluid";
    return o;
}

// %.{p}g rounds to p significant digits: the relative error is at most half a unit in the last
// digit, 0.5 * 10^(1-p). Denormals carry fewer bits than that, so allow their absolute spacing too.
double asciiTolerance(double x, int precision)
{
    return 0.5 * std::pow(10.0, 1 - precision) * std::abs(x) + std::numeric_limits<double>::denorm_min();
}

void expectBitwiseEqual(const std::vector<double>& expected, const std::vector<double>& actual)
{
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        EXPECT_EQ(bits(expected[i]), bits(actual[i])) << "item " << i << ": " << expected[i] << " read back as " << actual[i];
    }
}

// The FoamFile sub-dictionary of a written file, parsed from the text up to the header's '}'.
sph::Dictionary headerOf(const fs::path& file)
{
    const std::string text = readText(file);
    const auto start = text.find("FoamFile");
    const auto close = text.find('}', start);
    if (start == std::string::npos || close == std::string::npos) throw std::runtime_error("no FoamFile header in " + file.string());
    return sph::Dictionary::parse(text.substr(start, close + 1 - start), file.string()).subDict("FoamFile");
}

// A hand-written field file: a minimal header and then `body`.
std::string fieldText(const std::string& format, const std::string& className, const std::string& object,
                      const std::string& body)
{
    return "/* a hand-written field file */\nFoamFile\n{\n    version 2.0;\n    format " + format + ";\n    class "
           + className + ";\n    object " + object + ";\n}\n// * * * //\n\n" + body + "\n\n// ***** //\n";
}

// Checks that `f` throws an IOError naming `file`; returns the error for further checks.
template<class F>
IOError expectIOError(F f, const fs::path& file)
{
    try
    {
        f();
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << "message does not name the file: " << e.what();
        return e;
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "expected sph::IOError, got another exception: " << e.what();
        return IOError("", 0, "", "");
    }
    ADD_FAILURE() << "expected sph::IOError, nothing was thrown";
    return IOError("", 0, "", "");
}

} // namespace

// -- binary: bit-exact for every double, including those with no short decimal form

TEST_F(FieldIOTest, BinaryScalarRoundTripIsBitExact)
{
    // Non-finite values are refused on read (NonFiniteInBinaryListRaises).
    const std::vector<double> v = awkwardScalars();
    sph::writeScalarField(dir_ / "rho", v, binaryOptions());
    ParticleSet set;
    sph::readFieldFile(dir_ / "rho", set);
    ASSERT_TRUE(set.hasScalar("rho"));
    expectBitwiseEqual(v, set.scalarField("rho"));
}

TEST_F(FieldIOTest, BinaryVectorRoundTripIsBitExact)
{
    const std::vector<sph::vector> v = awkwardVectors();
    sph::writeVectorField(dir_ / "U", v, binaryOptions());
    ParticleSet set;
    sph::readFieldFile(dir_ / "U", set);
    ASSERT_TRUE(set.hasVector("U"));
    const auto& r = set.vectorField("U");
    ASSERT_EQ(r.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(v[i][k]), bits(r[i][k])) << "item " << i << " component " << k;
}

TEST_F(FieldIOTest, BinaryLabelRoundTripIsExact)
{
    std::vector<sph::label> v = awkwardLabels();
    v.push_back(std::numeric_limits<sph::label>::max());
    v.push_back(std::numeric_limits<sph::label>::min());
    sph::writeLabelField(dir_ / "id", v, binaryOptions());
    ParticleSet set;
    sph::readFieldFile(dir_ / "id", set);
    ASSERT_TRUE(set.hasLabel("id"));
    EXPECT_EQ(set.labelField("id"), v);
}

TEST_F(FieldIOTest, EmptyFieldsRoundTrip)
{
    for (const auto& o : {binaryOptions(), asciiOptions(6)})
    {
        sph::writeScalarField(dir_ / "p", {}, o);
        sph::writeVectorField(dir_ / "U", {}, o);
        sph::writeLabelField(dir_ / "id", {}, o);
        ParticleSet set;
        sph::readFieldFile(dir_ / "p", set);
        sph::readFieldFile(dir_ / "U", set);
        sph::readFieldFile(dir_ / "id", set);
        EXPECT_TRUE(set.scalarField("p").empty());
        EXPECT_TRUE(set.vectorField("U").empty());
        EXPECT_TRUE(set.labelField("id").empty());
    }
}

TEST_F(FieldIOTest, BinaryHeaderCarriesArchAndFormat)
{
    sph::writeScalarField(dir_ / "p", {1.0, 2.0}, binaryOptions());
    const sph::Dictionary h = headerOf(dir_ / "p");
    EXPECT_EQ(h.getWord("format"), "binary");
    EXPECT_EQ(h.getWord("class"), "scalarField");
    EXPECT_EQ(h.getWord("object"), "p");
    ASSERT_TRUE(h.found("arch"));
    ASSERT_FALSE(h.entry("arch").value.empty());
    EXPECT_EQ(h.entry("arch").value[0].text, "LSB;label=64;scalar=64");
    ASSERT_TRUE(h.found("location"));
    EXPECT_EQ(h.entry("location").value.at(0).text, "0/fluid");
}

TEST_F(FieldIOTest, AsciiHeaderHasNoArch)
{
    sph::writeVectorField(dir_ / "U", {sph::vector(1, 2, 3)}, asciiOptions(6));
    const sph::Dictionary h = headerOf(dir_ / "U");
    EXPECT_EQ(h.getWord("format"), "ascii");
    EXPECT_EQ(h.getWord("class"), "vectorField");
    EXPECT_EQ(h.getWord("object"), "U");
    EXPECT_FALSE(h.found("arch"));
}

TEST_F(FieldIOTest, FileStartsWithBannerAndEndsWithFooter)
{
    sph::writeScalarField(dir_ / "p", {1.0}, asciiOptions(6));
    const std::string text = readText(dir_ / "p");
    EXPECT_NE(text.find("-*- C++ -*-"), std::string::npos) << "the banner's editor mode line is missing";
    EXPECT_LT(text.find("-*- C++ -*-"), text.find("FoamFile"));
    EXPECT_NE(text.find("// ****"), std::string::npos) << "the closing line is missing";
    EXPECT_GT(text.rfind("// ****"), text.find("FoamFile"));
}

TEST_F(FieldIOTest, WriteLeavesNoTemporaryFile)
{
    // Files are written under a temporary name and renamed; nothing else may remain in the folder.
    sph::writeScalarField(dir_ / "p", {1.0, 2.0}, binaryOptions());
    sph::writeScalarField(dir_ / "p", {3.0}, binaryOptions());  // overwrite
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"p"});
    ParticleSet set;
    sph::readFieldFile(dir_ / "p", set);
    EXPECT_EQ(set.scalarField("p"), std::vector<double>{3.0});
}

// A write that cannot be done names the file and the cause (strerror), and leaves no partial file.
TEST_F(FieldIOTest, WriteErrorsNameThePathAndTheCause)
{
    std::ofstream(dir_ / "notAFolder") << "a file\n";
    try
    {
        sph::writeScalarField(dir_ / "notAFolder" / "p", {1.0}, binaryOptions());
        FAIL() << "no error writing under a regular file";
    }
    catch (const IOError& e)
    {
        EXPECT_NE(std::string(e.what()).find((dir_ / "notAFolder" / "p").string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
    }

    // A file larger than the process may write (RLIMIT_FSIZE, SIGXFSZ ignored) fails part-way, as on a
    // full disk: EFBIG here, ENOSPC there.
    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    const auto savedHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 1000;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try
    {
        sph::writeScalarField(dir_ / "big", std::vector<double>(1000, 1.0), binaryOptions());
    }
    catch (const IOError& e)
    {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, savedHandler);
    EXPECT_NE(message.find((dir_ / "big").string()), std::string::npos) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"notAFolder"}) << "a partial file was left";
}

// -- ascii: within the written precision

TEST_F(FieldIOTest, AsciiScalarRoundTripWithinPrecision)
{
    const std::vector<double> v = awkwardScalars();
    for (int precision : {3, 6, 10})
    {
        sph::writeScalarField(dir_ / "rho", v, asciiOptions(precision));
        ParticleSet set;
        sph::readFieldFile(dir_ / "rho", set);
        const auto& r = set.scalarField("rho");
        ASSERT_EQ(r.size(), v.size());
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            // DBL_MAX rounded up to p digits (1.8e+308 at p = 3) would overflow to infinity, which the
            // reader refuses: the writer writes it exactly instead, so it reads back.
            EXPECT_NEAR(r[i], v[i], asciiTolerance(v[i], precision)) << "item " << i << ", precision " << precision;
            EXPECT_EQ(std::signbit(r[i]), std::signbit(v[i])) << "item " << i << " lost its sign";  // -0.0 stays -0
        }
    }
}

TEST_F(FieldIOTest, AsciiAtPrecision17IsBitExact)
{
    // 17 significant digits identify every double uniquely (DBL_DECIMAL_DIG), so this must be exact.
    const std::vector<double> v = awkwardScalars();
    sph::writeScalarField(dir_ / "rho", v, asciiOptions(17));
    ParticleSet set;
    sph::readFieldFile(dir_ / "rho", set);
    expectBitwiseEqual(v, set.scalarField("rho"));
}

TEST_F(FieldIOTest, AsciiPrecisionIsHonoured)
{
    // A reader that ignored writePrecision would pass the round trips above at any precision; here
    // 1/3 at 4 digits must come back as 0.3333, not closer.
    sph::writeScalarField(dir_ / "p", {1.0 / 3.0}, asciiOptions(4));
    ParticleSet set;
    sph::readFieldFile(dir_ / "p", set);
    EXPECT_EQ(set.scalarField("p").at(0), 0.3333);
}

TEST_F(FieldIOTest, AsciiVectorRoundTripWithinPrecision)
{
    const std::vector<sph::vector> v = awkwardVectors();
    const int precision = 8;
    sph::writeVectorField(dir_ / "U", v, asciiOptions(precision));
    ParticleSet set;
    sph::readFieldFile(dir_ / "U", set);
    const auto& r = set.vectorField("U");
    ASSERT_EQ(r.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k)
        {
            if (std::abs(v[i][k]) == std::numeric_limits<double>::max()) continue;  // may overflow, see above
            EXPECT_NEAR(r[i][k], v[i][k], asciiTolerance(v[i][k], precision)) << "item " << i << " component " << k;
        }
}

TEST_F(FieldIOTest, AsciiLabelRoundTripIsExact)
{
    // Labels are integers: ascii must be exact whatever writePrecision says.
    const std::vector<sph::label> v = awkwardLabels();
    sph::writeLabelField(dir_ / "id", v, asciiOptions(3));
    ParticleSet set;
    sph::readFieldFile(dir_ / "id", set);
    EXPECT_EQ(set.labelField("id"), v);
}

TEST_F(FieldIOTest, AsciiLabelsAbove2To53AreExact)
{
    // Labels are 64-bit (arch label=64). Above 2^53 a double cannot hold every integer, so a reader
    // that goes through strtod silently rounds 2^53 + 1 to 2^53: two particles would share an id.
    const std::vector<sph::label> v{(1L << 53) + 1, (1L << 53) + 3, -((1L << 53) + 1)};
    sph::writeLabelField(dir_ / "id", v, asciiOptions(6));
    ParticleSet set;
    ASSERT_NO_THROW(sph::readFieldFile(dir_ / "id", set));
    EXPECT_EQ(set.labelField("id"), v);
}

TEST_F(FieldIOTest, AsciiExtremeLabelsRead)
{
    // LONG_MAX goes through double as 2^63, which does not fit a label (the cast back is undefined).
    const std::vector<sph::label> v{std::numeric_limits<sph::label>::max(), std::numeric_limits<sph::label>::min()};
    sph::writeLabelField(dir_ / "id", v, asciiOptions(6));
    ParticleSet set;
    ASSERT_NO_THROW(sph::readFieldFile(dir_ / "id", set));
    EXPECT_EQ(set.labelField("id"), v);
}

// -- whole particle sets

namespace
{
ParticleSet sampleSet(const std::string& name)
{
    ParticleSet s(name);
    const auto scalars = awkwardScalars();
    const std::size_t n = scalars.size() - 2;
    s.positions() = awkwardVectors();
    s.positions().resize(n);
    s.vectorField("U").assign(n, sph::vector(0.1, -0.2, 1.0 / 7.0));
    s.scalarField("rho").assign(scalars.begin(), scalars.begin() + static_cast<long>(n));
    s.scalarField("p").assign(n, 1e-300);
    s.labelField("id").resize(n);
    for (std::size_t i = 0; i < n; ++i) s.labelField("id")[i] = static_cast<sph::label>(1000 + i);
    return s;
}
} // namespace

TEST_F(FieldIOTest, BinaryParticleSetRoundTripIsExact)
{
    const ParticleSet s = sampleSet("fluid");
    fs::create_directories(dir_ / "fluid");
    sph::writeParticleSet(dir_ / "fluid", s, binaryOptions());
    for (const char* f : {"positions", "U", "rho", "p", "id"}) EXPECT_TRUE(fs::is_regular_file(dir_ / "fluid" / f)) << f;
    const ParticleSet r = sph::readParticleSet(dir_ / "fluid");
    EXPECT_EQ(r.name(), "fluid");  // named after the folder
    EXPECT_EQ(r.size(), s.size());
    EXPECT_TRUE(r == s);
    // operator== treats -0.0 == 0.0: check the bits of the field holding -0.0 as well.
    expectBitwiseEqual(s.scalarField("rho"), r.scalarField("rho"));
}

TEST_F(FieldIOTest, AsciiParticleSetRoundTripWithinPrecision)
{
    const ParticleSet s = sampleSet("fluid");
    const int precision = 12;
    fs::create_directories(dir_ / "fluid");
    sph::writeParticleSet(dir_ / "fluid", s, asciiOptions(precision));
    const ParticleSet r = sph::readParticleSet(dir_ / "fluid");
    ASSERT_EQ(r.size(), s.size());
    EXPECT_EQ(r.labelField("id"), s.labelField("id"));
    for (const auto& [name, v] : s.scalarFields())
    {
        ASSERT_TRUE(r.hasScalar(name)) << name;
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            if (std::abs(v[i]) == std::numeric_limits<double>::max()) continue;  // may overflow on rounding
            EXPECT_NEAR(r.scalarField(name)[i], v[i], asciiTolerance(v[i], precision)) << name << "[" << i << "]";
        }
    }
    for (const auto& [name, v] : s.vectorFields())
    {
        ASSERT_TRUE(r.hasVector(name)) << name;
        for (std::size_t i = 0; i < v.size(); ++i)
            for (int k = 0; k < 3; ++k)
            {
                if (std::abs(v[i][k]) == std::numeric_limits<double>::max()) continue;
                EXPECT_NEAR(r.vectorField(name)[i][k], v[i][k], asciiTolerance(v[i][k], precision)) << name << "[" << i << "]";
            }
    }
}

TEST_F(FieldIOTest, ParticleSetWithUnequalFieldsIsRefused)
{
    ParticleSet s("fluid");
    s.positions().assign(3, sph::vector::Zero());
    s.scalarField("rho").assign(2, 1000.0);
    fs::create_directories(dir_ / "fluid");
    EXPECT_THROW(sph::writeParticleSet(dir_ / "fluid", s, binaryOptions()), std::runtime_error);

    // The same mismatch made on disk is an IOError naming the folder.
    sph::writeVectorField(dir_ / "fluid" / "positions", s.positions(), binaryOptions());
    sph::writeScalarField(dir_ / "fluid" / "rho", s.scalarField("rho"), binaryOptions());
    expectIOError([&] { sph::readParticleSet(dir_ / "fluid"); }, dir_ / "fluid");
}

// -- list forms a reader must accept

TEST_F(FieldIOTest, UniformListReads)
{
    writeText(dir_ / "rho", fieldText("ascii", "scalarField", "rho", "5{998.5}"));
    writeText(dir_ / "U", fieldText("ascii", "vectorField", "U", "3{(1 -2 0.5)}"));
    writeText(dir_ / "id", fieldText("ascii", "labelField", "id", "4{7}"));
    // OpenFOAM writes the uniform value as text in binary files too.
    writeText(dir_ / "p", fieldText("binary", "scalarField", "p", "2{-1.5e3}"));
    ParticleSet set;
    for (const char* f : {"rho", "U", "id", "p"}) sph::readFieldFile(dir_ / f, set);
    EXPECT_EQ(set.scalarField("rho"), std::vector<double>(5, 998.5));
    EXPECT_EQ(set.vectorField("U"), std::vector<sph::vector>(3, sph::vector(1, -2, 0.5)));
    EXPECT_EQ(set.labelField("id"), std::vector<sph::label>(4, 7));
    EXPECT_EQ(set.scalarField("p"), std::vector<double>(2, -1500.0));
}

TEST_F(FieldIOTest, ShortListAndCommentsRead)
{
    writeText(dir_ / "rho", fieldText("ascii", "scalarField", "rho", "3(1 2.5 -3e2)"));
    writeText(dir_ / "U", fieldText("ascii", "vectorField", "U", "2\n(\n(1 2 3) // first\n/* second */ (4 5 6)\n)"));
    ParticleSet set;
    sph::readFieldFile(dir_ / "rho", set);
    sph::readFieldFile(dir_ / "U", set);
    EXPECT_EQ(set.scalarField("rho"), (std::vector<double>{1, 2.5, -300}));
    EXPECT_EQ(set.vectorField("U"), (std::vector<sph::vector>{sph::vector(1, 2, 3), sph::vector(4, 5, 6)}));
}

// -- damaged files: an IOError naming the file, never a silently short field

TEST_F(FieldIOTest, TruncatedBinaryFileRaises)
{
    std::vector<double> v(100);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.1 * static_cast<double>(i);
    const fs::path file = dir_ / "rho";
    sph::writeScalarField(file, v, binaryOptions());
    const std::string text = readText(file);
    const auto open = text.find("100\n(");
    ASSERT_NE(open, std::string::npos);
    // Cut in the middle of the raw data, as a full disk or a killed writer would.
    writeText(file, text.substr(0, open + 5 + 50 * sizeof(double) + 3));
    ParticleSet set;
    expectIOError([&] { sph::readFieldFile(file, set); }, file);
}

TEST_F(FieldIOTest, BinaryFileMissingClosingParenthesisRaises)
{
    // The data complete but the list not closed: the count and the data disagree.
    const fs::path file = dir_ / "rho";
    sph::writeScalarField(file, {1.0, 2.0, 3.0}, binaryOptions());
    const std::string text = readText(file);
    const auto open = text.find("3\n(");
    ASSERT_NE(open, std::string::npos);
    writeText(file, text.substr(0, open + 3 + 3 * sizeof(double)));
    ParticleSet set;
    expectIOError([&] { sph::readFieldFile(file, set); }, file);
}

TEST_F(FieldIOTest, WrongClassRaises)
{
    const fs::path file = dir_ / "rho";
    writeText(file, fieldText("ascii", "volScalarField", "rho", "2(1 2)"));
    ParticleSet set;
    const IOError e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
    // The message should say what the class may be.
    EXPECT_NE(std::string(e.what()).find("scalarField"), std::string::npos) << e.what();
}

TEST_F(FieldIOTest, NonNumberInAsciiListRaises)
{
    const fs::path file = dir_ / "rho";
    const std::string text = fieldText("ascii", "scalarField", "rho", "3\n(\n1\nabc\n3\n)");
    writeText(file, text);
    ParticleSet set;
    const IOError e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
    // The line of "abc", counted from the file.
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("abc")), '\n'));
    EXPECT_EQ(e.line(), line);
}

TEST_F(FieldIOTest, NonIntegerInLabelListRaises)
{
    const fs::path file = dir_ / "id";
    writeText(file, fieldText("ascii", "labelField", "id", "3(1 2.5 3)"));
    ParticleSet set;
    expectIOError([&] { sph::readFieldFile(file, set); }, file);
}

TEST_F(FieldIOTest, ShortAsciiListRaises)
{
    // Fewer items than the count says.
    const fs::path file = dir_ / "U";
    writeText(file, fieldText("ascii", "vectorField", "U", "3\n(\n(1 2 3)\n(4 5 6)\n)"));
    ParticleSet set;
    expectIOError([&] { sph::readFieldFile(file, set); }, file);
}

TEST_F(FieldIOTest, ForeignBinaryLayoutRaises)
{
    // A big-endian or 32-bit-label file must not be read as if it were ours.
    const fs::path file = dir_ / "id";
    std::string text = fieldText("binary", "labelField", "id", "0()");
    text.insert(text.find("object"), "arch \"LSB;label=32;scalar=64\";\n    ");
    writeText(file, text);
    ParticleSet set;
    expectIOError([&] { sph::readFieldFile(file, set); }, file);
}

TEST_F(FieldIOTest, MissingFileRaises)
{
    ParticleSet set;
    expectIOError([&] { sph::readFieldFile(dir_ / "nothing", set); }, dir_ / "nothing");
    expectIOError([&] { sph::readParticleSet(dir_ / "noSet"); }, dir_ / "noSet");
}

TEST(FieldIO, ParseWriteFormat)
{
    EXPECT_EQ(sph::parseWriteFormat("ascii"), WriteFormat::ascii);
    EXPECT_EQ(sph::parseWriteFormat("binary"), WriteFormat::binary);
    EXPECT_THROW(sph::parseWriteFormat("Binary"), std::invalid_argument);
}

// -- counts and values a damaged or hand-edited file may hold (issue 10)

namespace
{
int lineOfText(const std::string& text, const std::string& what)
{
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find(what)), '\n'));
}
} // namespace

// A huge binary count ended in a bare std::bad_alloc naming no file.
TEST_F(FieldIOTest, HugeListCountRaisesNamingTheFile)
{
    const fs::path file = dir_ / "rho";
    sph::writeScalarField(file, {1.0, 2.0, 3.0}, binaryOptions());
    std::string text = readText(file);
    const auto open = text.find("3\n(");
    ASSERT_NE(open, std::string::npos);
    for (const char* count : {"1000000000000000", "9223372036854775807"})
    {
        std::string edited = text;
        edited.replace(open, 1, count);
        writeText(file, edited);
        ParticleSet set;
        const IOError e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
        EXPECT_EQ(e.line(), lineOfText(edited, std::string(count) + "\n("));
        EXPECT_NE(e.message().find(std::string("count ") + count), std::string::npos) << e.what();
        EXPECT_NE(e.message().find("bytes are left in the file"), std::string::npos) << e.what();
    }
    // ascii: each item takes a byte at least.
    writeText(file, fieldText("ascii", "scalarField", "rho", "1000000000000000\n(\n1\n2\n)"));
    ParticleSet set;
    IOError e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
    EXPECT_NE(e.message().find("bytes are left in the file"), std::string::npos) << e.what();
    // A uniform list holds no items in the file: beyond what memory can index, an error naming the file.
    writeText(file, fieldText("ascii", "scalarField", "rho", "4000000000000000000{1}"));
    e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
    EXPECT_NE(e.message().find("too large"), std::string::npos) << e.what();
}

// "nan" and "inf" were read as values.
TEST_F(FieldIOTest, NonFiniteInAsciiListRaises)
{
    const fs::path file = dir_ / "rho";
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "Infinity", "1e999"})
    {
        const std::string text = fieldText("ascii", "scalarField", "rho", std::string("3\n(\n1\n") + bad + "\n3\n)");
        writeText(file, text);
        ParticleSet set;
        const IOError e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
        EXPECT_EQ(e.line(), lineOfText(text, std::string("\n") + bad) + 1) << bad;
        EXPECT_NE(e.message().find("expected a finite number, found '" + std::string(bad) + "'"), std::string::npos) << e.what();
    }
    const fs::path u = dir_ / "U";
    const std::string text = fieldText("ascii", "vectorField", "U", "2\n(\n(1 2 3)\n(4 nan 6)\n)");
    writeText(u, text);
    ParticleSet set;
    const IOError e = expectIOError([&] { sph::readFieldFile(u, set); }, u);
    EXPECT_EQ(e.line(), lineOfText(text, "(4 nan"));
    // The uniform form too.
    writeText(file, fieldText("ascii", "scalarField", "rho", "3{inf}"));
    expectIOError([&] { sph::readFieldFile(file, set); }, file);
}

TEST_F(FieldIOTest, NonFiniteInBinaryListRaises)
{
    const fs::path file = dir_ / "rho";
    sph::writeScalarField(file, {1.0, 2.0, std::numeric_limits<double>::quiet_NaN(), 4.0}, binaryOptions());
    ParticleSet set;
    IOError e = expectIOError([&] { sph::readFieldFile(file, set); }, file);
    EXPECT_NE(e.message().find("element 2 of the binary list is nan"), std::string::npos) << e.what();

    const fs::path u = dir_ / "U";
    sph::writeVectorField(u, {sph::vector(1, 2, 3), sph::vector(4, -std::numeric_limits<double>::infinity(), 6)},
                          binaryOptions());
    e = expectIOError([&] { sph::readFieldFile(u, set); }, u);
    EXPECT_NE(e.message().find("element 1 (component 1) of the binary list is -inf"), std::string::npos) << e.what();
    EXPECT_FALSE(set.hasVector("U")) << "nothing of a refused file is kept";
}

// -- checkParticleSet: a set fit for a run, or an IOError naming where it came from

namespace
{

// Three particles of a 1 x 1 2D tank, walls all round, every check passing.
ParticleSet goodSet()
{
    ParticleSet s("fluid");
    s.positions() = {sph::vector(0.25, 0.25, 0), sph::vector(0.75, 0.25, 0), sph::vector(0.5, 1.0, 0)};
    s.vectorField("U").assign(3, sph::vector::Zero());
    s.scalarField("rho").assign(3, 1000.0);
    s.scalarField("p").assign(3, 0.0);
    s.scalarField("m") = {1.0, 1.0, 0.5};
    s.labelField("id") = {0, 1, 2};
    return s;
}

sph::Tank wallTank()
{
    sph::Tank tank;
    tank.dimension = 2;
    tank.dx = 0.25;
    tank.min = sph::vector(0, 0, 0);
    tank.max = sph::vector(1, 1, 0);
    tank.boundary.fill(sph::BoundaryType::wall);
    return tank;
}

IOError checkError(const ParticleSet& s, const sph::Tank* tank)
{
    return expectIOError([&] { sph::checkParticleSet(s, "case/0/fluid", tank); }, "case/0/fluid");
}

bool says(const IOError& e, const std::string& what) { return e.message().find(what) != std::string::npos; }

} // namespace

TEST(CheckParticleSet, AcceptsAGoodSet)
{
    const sph::Tank tank = wallTank();
    EXPECT_NO_THROW(sph::checkParticleSet(goodSet(), "case/0/fluid", &tank));  // a particle on the wall is inside
    EXPECT_NO_THROW(sph::checkParticleSet(goodSet(), "case/0/fluid", nullptr));
    EXPECT_NO_THROW(sph::checkParticleSet(ParticleSet("empty"), "nowhere", &tank));
}

TEST(CheckParticleSet, MismatchedLengths)
{
    ParticleSet s = goodSet();
    s.scalarField("rho").pop_back();
    const IOError e = checkError(s, nullptr);
    EXPECT_EQ(e.keyword(), "rho");
    EXPECT_TRUE(says(e, "field 'rho' has 2 values, expected 3")) << e.what();
}

TEST(CheckParticleSet, NonFiniteValues)
{
    ParticleSet s = goodSet();
    s.scalarField("p")[1] = std::numeric_limits<double>::quiet_NaN();
    IOError e = checkError(s, nullptr);
    EXPECT_EQ(e.keyword(), "p");
    EXPECT_TRUE(says(e, "of particle 1 is nan")) << e.what();

    s = goodSet();
    s.vectorField("U")[2][1] = std::numeric_limits<double>::infinity();
    e = checkError(s, nullptr);
    EXPECT_EQ(e.keyword(), "U");
    EXPECT_TRUE(says(e, "particle 2 has component 1 = inf")) << e.what();
}

TEST(CheckParticleSet, NonPositiveMass)
{
    for (double m : {0.0, -1.0})
    {
        ParticleSet s = goodSet();
        s.scalarField("m")[2] = m;
        const IOError e = checkError(s, nullptr);
        EXPECT_EQ(e.keyword(), "m");
        EXPECT_TRUE(says(e, "the mass of particle 2")) << e.what();
        EXPECT_TRUE(says(e, "expected a positive mass")) << e.what();
    }
}

TEST(CheckParticleSet, DuplicateIdNamesBothParticles)
{
    ParticleSet s = goodSet();
    s.labelField("id") = {7, 3, 7};
    const IOError e = checkError(s, nullptr);
    EXPECT_EQ(e.keyword(), "id");
    EXPECT_TRUE(says(e, "particles 0 and 2 have the same id 7")) << e.what();
}

TEST(CheckParticleSet, OutsideTheTankWallsOnly)
{
    const sph::Tank walls = wallTank();
    ParticleSet s = goodSet();
    s.positions()[1] = sph::vector(1.01, 0.25, 0);
    IOError e = checkError(s, &walls);
    EXPECT_EQ(e.keyword(), "positions");
    EXPECT_TRUE(says(e, "particle 1 lies outside the tank")) << e.what();
    EXPECT_TRUE(says(e, "xMax")) << e.what();
    EXPECT_NO_THROW(sph::checkParticleSet(s, "case/0/fluid", nullptr)) << "no tank, no box to check";

    s.positions()[1] = sph::vector(0.25, -1e-3, 0);
    e = checkError(s, &walls);
    EXPECT_TRUE(says(e, "yMin")) << e.what();

    // Periodic and open sides do not hold particles in.
    sph::Tank periodicX = walls;
    periodicX.boundary[static_cast<std::size_t>(sph::TankSide::xMin)] = sph::BoundaryType::periodic;
    periodicX.boundary[static_cast<std::size_t>(sph::TankSide::xMax)] = sph::BoundaryType::periodic;
    periodicX.boundary[static_cast<std::size_t>(sph::TankSide::yMax)] = sph::BoundaryType::open;
    s = goodSet();
    s.positions()[0] = sph::vector(-0.1, 1.5, 0);
    EXPECT_NO_THROW(sph::checkParticleSet(s, "case/0/fluid", &periodicX));
    s.positions()[0] = sph::vector(-0.1, -0.1, 0);  // yMin is still a wall
    e = checkError(s, &periodicX);
    EXPECT_TRUE(says(e, "yMin")) << e.what();

    // Rounding of 1e-9 of the box is inside, and z does not count in 2D.
    s = goodSet();
    s.positions()[0] = sph::vector(1 + 0.5e-9, 0.5, 3.0);
    EXPECT_NO_THROW(sph::checkParticleSet(s, "case/0/fluid", &walls));
    s.positions()[0] = sph::vector(1 + 2e-9, 0.5, 0);
    checkError(s, &walls);
}

// -- writeCompression: name.gz, the same bytes once decompressed, read back transparently

TEST_F(FieldIOTest, CompressedFieldsAreGzippedAndReadBackBitExact)
{
    const ParticleSet s = sampleSet("fluid");
    for (const WriteFormat format : {WriteFormat::binary, WriteFormat::ascii})
    {
        const fs::path plainDir = dir_ / "plain" / "fluid", gzDir = dir_ / "gz" / "fluid";
        fs::create_directories(plainDir);
        fs::create_directories(gzDir);
        FieldWriteOptions o = format == WriteFormat::binary ? binaryOptions() : asciiOptions(17);
        sph::writeParticleSet(plainDir, s, o);
        o.compressed = true;
        sph::writeParticleSet(gzDir, s, o);
        for (const char* f : {"positions", "U", "rho", "p", "id"})
        {
            EXPECT_FALSE(fs::exists(gzDir / f)) << f;
            const fs::path gz = gzDir / (std::string(f) + ".gz");
            ASSERT_TRUE(fs::is_regular_file(gz)) << gz;
            // The gzip magic bytes, and the decompressed bytes are the plain file's: a gunzipped field
            // is the file OpenFOAM would have written uncompressed.
            const std::string bytes = readText(gz);
            ASSERT_GE(bytes.size(), 2u);
            EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1f);
            EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x8b);
            EXPECT_TRUE(sph::readTextFile(gz) == readText(plainDir / f)) << f;
        }
        const ParticleSet r = sph::readParticleSet(gzDir);
        EXPECT_TRUE(r == s);
        expectBitwiseEqual(s.scalarField("rho"), r.scalarField("rho"));  // ascii at 17 digits is bit-exact too
        // readFieldFile finds U.gz when asked for U.
        ParticleSet one;
        sph::readFieldFile(gzDir / "U", one);
        EXPECT_TRUE(one.vectorField("U") == s.vectorField("U"));
        fs::remove_all(dir_ / "plain");
        fs::remove_all(dir_ / "gz");
    }
}

TEST_F(FieldIOTest, AFieldBothPlainAndCompressedIsAnError)
{
    const ParticleSet s = sampleSet("fluid");
    FieldWriteOptions o = binaryOptions();
    sph::writeParticleSet(dir_, s, o);
    o.compressed = true;
    sph::writeScalarField(dir_ / "rho", s.scalarField("rho"), o);
    const IOError e = expectIOError([&] { sph::readParticleSet(dir_); }, dir_ / "rho.gz");
    EXPECT_NE(e.message().find("both rho and rho.gz"), std::string::npos) << e.what();
}

TEST_F(FieldIOTest, ATornCompressedFieldNamesTheFile)
{
    FieldWriteOptions o = binaryOptions();
    o.compressed = true;
    sph::writeScalarField(dir_ / "p", std::vector<double>(5000, 1.5), o);
    const std::string bytes = readText(dir_ / "p.gz");
    writeText(dir_ / "p.gz", bytes.substr(0, bytes.size() / 2));
    ParticleSet set;
    const IOError e = expectIOError([&] { sph::readFieldFile(dir_ / "p.gz", set); }, dir_ / "p.gz");
    EXPECT_NE(e.message().find("cannot decompress"), std::string::npos) << e.what();
}
