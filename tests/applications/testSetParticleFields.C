// The setParticleFields application, run as a user runs it on a case blockParticles made: regions set
// their values and nothing else, an expression sets a sinusoidal field exactly, rho follows p (and p
// rho) through the state equation with the masses keeping each particle's volume, and a bad
// expression is an error naming the file, the line, the keyword and muparser's message, leaving the
// folder as it was.
#include "programRunner.H"
#include "dictionary.H"
#include "fieldIO.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;
const double rho0 = 1000, c0 = 20, pi = std::acos(-1.0);

std::string header(const std::string& object)
{
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object " + object + ";\n}\n";
}

class SetParticleFieldsTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        for (const char* app : {"blockParticles", "setParticleFields"})
            ASSERT_TRUE(fs::exists(bin + "/" + app)) << bin << "/" << app << " is not built";
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-setParticleFields-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        case_ = pattern;
        // A 0.2 x 0.1 tank (walls all round), water 0.05 deep at dx = 0.005: 40 x 10 particles. The
        // tank is 0.2 long so that Lx is not 1 in the expressions.
        write("system/blockParticlesDict", header("blockParticlesDict") +
                                               "dimension 2;\ndx 0.005;\n"
                                               "tank { min (0 0 0); max (0.2 0.1 0); boundary { xMin wall; xMax wall; yMin wall; yMax wall; } }\n"
                                               "regions { water { type box; min (0 0 0); max (0.2 0.05 0); } }\n");
        write("constant/transportProperties", header("transportProperties") + "rho0 1000;\nnu 1e-6;\nc0 20;\n");
        write("constant/g", header("g") + "value (0 -9.81 0);\n");
        // Binary: what is read back is exactly what was computed.
        write("system/controlDict", header("controlDict") +
                                        "application sphFlow;\nstartFrom latestTime;\nendTime 0.1;\ndeltaT 1e-4;\n"
                                        "writeControl runTime;\nwriteInterval 0.05;\nwriteFormat binary;\n");
        ASSERT_EQ(run("blockParticles"), 0) << output_;
        before_ = sph::readParticleSet(case_ / "0" / "fluid");
        ASSERT_EQ(before_.size(), 400u);
    }
    void TearDown() override { fs::remove_all(case_); }

    void write(const std::string& relative, const std::string& text) const
    {
        fs::create_directories((case_ / relative).parent_path());
        std::ofstream(case_ / relative, std::ios::binary) << text;
    }

    int run(const std::string& app)
    {
        const fs::path log = case_ / ("log." + app);
        const int status = sph::testing::runLogged("'" + bin + "/" + app + "' -case '" + case_.string() + "'", log);
        output_ = sph::testing::readFile(log);
        fs::remove(log);
        return status;
    }

    // Writes system/setParticleFieldsDict with `body` after its header and runs the application.
    int setFields(const std::string& body)
    {
        write("system/setParticleFieldsDict", header("setParticleFieldsDict") + body);
        return run("setParticleFields");
    }

    sph::ParticleSet after() const { return sph::readParticleSet(case_ / "0" / "fluid"); }
    bool printed(const std::string& what) const { return output_.find(what) != std::string::npos; }

    fs::path case_;
    std::string output_;
    sph::ParticleSet before_;
};

} // namespace

TEST_F(SetParticleFieldsTest, RegionsSetTheirValuesAndNothingElse)
{
    ASSERT_EQ(setFields("regions\n{\n"
                        "    left  { type box; min (0 0 0); max (0.05 0.05 0); fieldValues { U (1 2 0); } }\n"
                        "    drop  { type circle; centre (0.15 0.025 0); radius 0.012; fieldValues { U (0 -3 0); } }\n"
                        "    upper { type halfSpace; point (0 0.04 0); normal (0 1 0); fieldValues { p 50 [Pa]; } }\n"
                        "}\n"),
              0)
        << output_;
    EXPECT_TRUE(printed("\nEnd\n")) << output_;
    const sph::ParticleSet s = after();
    ASSERT_EQ(s.size(), before_.size());
    std::size_t inLeft = 0, inDrop = 0, inUpper = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const sph::vector& x = s.positions()[i];
        EXPECT_EQ(x, before_.positions()[i]);  // particles are never moved
        const bool left = x[0] <= 0.05 && x[1] <= 0.05;
        const bool drop = (x - sph::vector(0.15, 0.025, 0)).norm() <= 0.012;
        const bool upper = x[1] >= 0.04;
        inLeft += left;
        inDrop += drop;
        inUpper += upper;
        const sph::vector U = left ? sph::vector(1, 2, 0) : drop ? sph::vector(0, -3, 0) : sph::vector::Zero();
        EXPECT_EQ(s.vectorField("U")[i], U) << x.transpose();
        if (upper)
        {
            EXPECT_EQ(s.scalarField("p")[i], 50.0) << x.transpose();
        }
        else
        {
            EXPECT_EQ(s.scalarField("p")[i], before_.scalarField("p")[i]) << x.transpose();
            EXPECT_EQ(s.scalarField("rho")[i], before_.scalarField("rho")[i]);
            EXPECT_EQ(s.scalarField("m")[i], before_.scalarField("m")[i]);
        }
        EXPECT_EQ(s.labelField("id")[i], before_.labelField("id")[i]);
    }
    EXPECT_EQ(inLeft, 10u * 10u);
    EXPECT_EQ(inUpper, 40u * 2u);  // rows at y = 0.0425 and 0.0475
    EXPECT_GT(inDrop, 0u);
    EXPECT_TRUE(printed("region left: 100 particles")) << output_;
    EXPECT_TRUE(printed("region upper: 80 particles")) << output_;
    // The folder was rewritten in place, through a hidden one, and kept its uniform/time.
    EXPECT_TRUE(fs::is_regular_file(case_ / "0" / "uniform" / "time"));
    EXPECT_EQ(sph::Dictionary::read(case_ / "0" / "uniform" / "time").getScalar("value"), 0.0);
    for (const auto& e : fs::directory_iterator(case_)) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST_F(SetParticleFieldsTest, LaterRegionsOverrideEarlierOnesAndTheDefaults)
{
    ASSERT_EQ(setFields("defaultFieldValues { U (0.5 0 0); }\n"
                        "regions { a { type box; min (0 0 0); max (0.1 0.1 0); fieldValues { U (1 0 0); } }\n"
                        "          b { type box; min (0 0 0); max (0.05 0.1 0); fieldValues { U (2 0 0); } } }\n"),
              0)
        << output_;
    const sph::ParticleSet s = after();
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const double x = s.positions()[i][0];
        EXPECT_EQ(s.vectorField("U")[i][0], x <= 0.05 ? 2.0 : x <= 0.1 ? 1.0 : 0.5) << x;
    }
}

TEST_F(SetParticleFieldsTest, ExpressionSetsASinusoidalFieldExactly)
{
    // A standing wave's horizontal velocity, with the tank's length and a variable.
    ASSERT_EQ(setFields("variables { amplitude 0.3; k \"2*pi/Lx\"; }\n"
                        "defaultFieldValues { U (\"amplitude*sin(k*x)*cosh(k*y)\" \"-amplitude*cos(k*x)*sinh(k*y)\" 0); }\n"),
              0)
        << output_;
    const sph::ParticleSet s = after();
    const double k = 2 * pi / 0.2;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const sph::vector& x = s.positions()[i];
        // Double precision, up to the rounding of the evaluation order (a few ulps).
        EXPECT_DOUBLE_EQ(s.vectorField("U")[i][0], 0.3 * std::sin(k * x[0]) * std::cosh(k * x[1])) << x.transpose();
        EXPECT_DOUBLE_EQ(s.vectorField("U")[i][1], -0.3 * std::cos(k * x[0]) * std::sinh(k * x[1])) << x.transpose();
        EXPECT_EQ(s.vectorField("U")[i][2], 0.0);
    }
}

TEST_F(SetParticleFieldsTest, RhoFollowsPThroughTheStateEquation)
{
    // Hydrostatic pressure plus a sinusoidal perturbation, written in the tank's names.
    ASSERT_EQ(setFields("defaultFieldValues { p \"rho0*g*(0.05 - y) + 10*cos(pi*x/Lx)\"; }\n"), 0) << output_;
    const sph::ParticleSet s = after();
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const sph::vector& x = s.positions()[i];
        const double p = rho0 * 9.81 * (0.05 - x[1]) + 10 * std::cos(pi * x[0] / 0.2);
        EXPECT_NEAR(s.scalarField("p")[i], p, 1e-12 * rho0 * 9.81 * 0.05);
        EXPECT_NEAR(s.scalarField("rho")[i], rho0 + p / (c0 * c0), 1e-12 * rho0);
        // p is recomputed from rho, so the two agree to rounding.
        EXPECT_NEAR(s.scalarField("p")[i], c0 * c0 * (s.scalarField("rho")[i] - rho0), 1e-9);
        // The mass follows rho: each particle keeps its volume m / rho.
        const double volume = before_.scalarField("m")[i] / before_.scalarField("rho")[i];
        EXPECT_NEAR(s.scalarField("m")[i] / s.scalarField("rho")[i], volume, 1e-12 * volume);
    }
}

TEST_F(SetParticleFieldsTest, PFollowsRho)
{
    ASSERT_EQ(setFields("regions { all { type box; min (0 0 0); max (0.2 0.1 0); fieldValues { rho \"rho0*(1 + 0.001*x/Lx)\"; } } }\n"), 0)
        << output_;
    const sph::ParticleSet s = after();
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const double rho = rho0 * (1 + 0.001 * s.positions()[i][0] / 0.2);
        EXPECT_NEAR(s.scalarField("rho")[i], rho, 1e-12 * rho0);
        EXPECT_NEAR(s.scalarField("p")[i], c0 * c0 * (rho - rho0), 1e-8);
    }
}

TEST_F(SetParticleFieldsTest, BadExpressionNamesFileLineKeywordAndMuparsersMessage)
{
    const std::string body = "defaultFieldValues\n{\n    U (0 0 0);\n    p \"rho0*g*(0.05 - y\";\n}\n";
    EXPECT_NE(setFields(body), 0) << output_;
    EXPECT_TRUE(printed("FATAL")) << output_;
    EXPECT_TRUE(printed("setParticleFieldsDict")) << output_;
    const int line = 7 + 4;  // the header's 7 lines, then p on the body's 4th
    EXPECT_TRUE(printed("line " + std::to_string(line))) << output_;
    EXPECT_TRUE(printed("defaultFieldValues/p")) << output_;
    EXPECT_TRUE(printed("Missing parenthesis")) << output_;  // muparser's own words
    EXPECT_FALSE(printed("\nEnd\n")) << output_;
    // Nothing was written.
    EXPECT_TRUE(after() == before_);
}

TEST_F(SetParticleFieldsTest, UnknownNameInAnExpressionIsAnError)
{
    EXPECT_NE(setFields("defaultFieldValues { U (\"sin(kx)\" 0 0); }\n"), 0) << output_;
    EXPECT_TRUE(printed("defaultFieldValues/U (x component)")) << output_;
    EXPECT_TRUE(printed("kx")) << output_;
    EXPECT_TRUE(after() == before_);
}

TEST_F(SetParticleFieldsTest, NonFiniteValueNamesTheParticle)
{
    EXPECT_NE(setFields("defaultFieldValues { p \"1/(x - x)\"; }\n"), 0) << output_;
    EXPECT_TRUE(printed("expected a finite value")) << output_;
    EXPECT_TRUE(printed("particle 0")) << output_;
    EXPECT_TRUE(after() == before_);
}

TEST_F(SetParticleFieldsTest, BothPAndRhoIsAnError)
{
    EXPECT_NE(setFields("defaultFieldValues { p 1; rho 1000; }\n"), 0) << output_;
    EXPECT_TRUE(printed("both p and rho")) << output_;
}

TEST_F(SetParticleFieldsTest, ZVelocityIn2DIsAnError)
{
    EXPECT_NE(setFields("defaultFieldValues { U (0 0 1); }\n"), 0) << output_;
    EXPECT_TRUE(printed("no z velocity")) << output_;
}

TEST_F(SetParticleFieldsTest, MisspelledKeywordIsAnError)
{
    EXPECT_NE(setFields("defaultFieldValues { U (0 0 0); }\nregions { a { type box; min (0 0 0); max (1 1 0); fieldValue { p 1; } } }\n"), 0)
        << output_;
    EXPECT_TRUE(printed("fieldValue")) << output_;
}
