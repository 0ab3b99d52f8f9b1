// Units in brackets: the table, compound units, and values carrying a unit in a dictionary.
#include "dictionary.H"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>

using sph::Dictionary;
using sph::IOError;
using sph::unitFactor;

namespace
{

constexpr double pi = 3.14159265358979323846;

} // namespace

TEST(Units, TableGivesTheFactorToSI)
{
    // Exact comparisons: each factor is a single literal in the table.
    EXPECT_EQ(unitFactor("m"), 1);
    EXPECT_EQ(unitFactor("mm"), 1e-3);
    EXPECT_EQ(unitFactor("cm"), 1e-2);
    EXPECT_EQ(unitFactor("km"), 1e3);
    EXPECT_EQ(unitFactor("um"), 1e-6);
    EXPECT_EQ(unitFactor("s"), 1);
    EXPECT_EQ(unitFactor("ms"), 1e-3);
    EXPECT_EQ(unitFactor("min"), 60);
    EXPECT_EQ(unitFactor("h"), 3600);
    EXPECT_EQ(unitFactor("kg"), 1);
    EXPECT_EQ(unitFactor("g"), 1e-3);
    EXPECT_EQ(unitFactor("N"), 1);
    EXPECT_EQ(unitFactor("Pa"), 1);
    EXPECT_EQ(unitFactor("kPa"), 1e3);
    EXPECT_EQ(unitFactor("MPa"), 1e6);
    EXPECT_EQ(unitFactor("bar"), 1e5);
    EXPECT_EQ(unitFactor("Hz"), 1);
    EXPECT_EQ(unitFactor("rad"), 1);
    EXPECT_EQ(unitFactor("deg"), pi / 180);
    EXPECT_EQ(unitFactor("rpm"), 2 * pi / 60);
    EXPECT_EQ(unitFactor("l"), 1e-3);
}

TEST(Units, DimensionlessForms)
{
    EXPECT_EQ(unitFactor(""), 1);
    EXPECT_EQ(unitFactor("1"), 1);
    EXPECT_EQ(unitFactor("  "), 1);
}

TEST(Units, CompoundUnitsCombineTheTable)
{
    // DOUBLE_EQ (4 ulp) where a quotient or power of inexact decimals is rounded more than once.
    EXPECT_EQ(unitFactor("m/s"), 1);
    EXPECT_EQ(unitFactor("m/s^2"), 1);
    EXPECT_EQ(unitFactor("kg/m^3"), 1);
    EXPECT_EQ(unitFactor("mm/s"), 1e-3);
    EXPECT_DOUBLE_EQ(unitFactor("g/cm^3"), 1000);
    EXPECT_DOUBLE_EQ(unitFactor("km/h"), 1 / 3.6);
    EXPECT_DOUBLE_EQ(unitFactor("mm^2/s"), 1e-6);
    EXPECT_DOUBLE_EQ(unitFactor("N*m"), 1);
    EXPECT_DOUBLE_EQ(unitFactor("kPa*m^2"), 1e3);
    EXPECT_DOUBLE_EQ(unitFactor("1/min"), 1.0 / 60);
    EXPECT_DOUBLE_EQ(unitFactor("m s^-1"), 1);
    EXPECT_DOUBLE_EQ(unitFactor("g/(cm*s)"), 0.1);
    EXPECT_DOUBLE_EQ(unitFactor("deg/s"), pi / 180);
    EXPECT_DOUBLE_EQ(unitFactor("l/min"), 1e-3 / 60);
}

TEST(Units, UnknownOrMalformedUnitsThrow)
{
    try
    {
        unitFactor("furlong/s");
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_NE(std::string(e.what()).find("unknown unit 'furlong'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("mm"), std::string::npos) << "lists the known units: " << e.what();
    }
    EXPECT_THROW(unitFactor("m/"), std::invalid_argument);
    EXPECT_THROW(unitFactor("m^"), std::invalid_argument);
    EXPECT_THROW(unitFactor("(m"), std::invalid_argument);
    EXPECT_THROW(unitFactor("m)"), std::invalid_argument);
    EXPECT_THROW(unitFactor("MM"), std::invalid_argument);  // units are case-sensitive: MM is not mm
}

TEST(Units, DictionaryValuesCarryUnits)
{
    const Dictionary d = Dictionary::parse(
        "dx 0.1 [mm];\n"
        "endTime 2 [min];\n"
        "speed 36 [km/h];\n"
        "omega 60 [rpm];\n"
        "rho 1 [g/cm^3];\n"
        "plain 0.5 [];\n"
        "nu [0 2 -1 0 0 0 0] 1e-06;\n"  // OpenFOAM's dimension exponents: the value is already SI
        "size (10 20 30) [mm];\n"
        "list (1 2) [cm];\n"
        "bad 1 [furlong];\n");
    EXPECT_DOUBLE_EQ(d.getScalar("dx"), 1e-4);  // 0.1 * 1e-3: two rounded decimals, a few ulp off 1e-4
    EXPECT_EQ(d.getScalar("endTime"), 120);
    EXPECT_DOUBLE_EQ(d.getScalar("speed"), 10);  // 36 / 3.6 rounded twice
    EXPECT_DOUBLE_EQ(d.getScalar("omega"), 2 * pi);
    EXPECT_DOUBLE_EQ(d.getScalar("rho"), 1000);
    EXPECT_EQ(d.getScalar("plain"), 0.5);
    EXPECT_EQ(d.getScalar("nu"), 1e-6);
    const auto size = d.getVector("size");
    EXPECT_DOUBLE_EQ(size[0], 0.01);  // 10 * 1e-3 rounded
    EXPECT_DOUBLE_EQ(size[2], 0.03);
    EXPECT_DOUBLE_EQ(d.getScalarList("list")[1], 0.02);

    try
    {
        d.getScalar("bad");
        FAIL() << "expected an IOError";
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), "bad");
        EXPECT_EQ(e.line(), 10);
        EXPECT_NE(e.message().find("unknown unit 'furlong'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Dictionary::parse("open 1 [mm;\n"), IOError);  // "[mm" without its ']'
}

// A '.' that does not start a number ("m.s") made the parser loop forever without advancing.
TEST(Units, DotThatStartsNoNumberIsAnError)
{
    for (const char* unit : {"m.s", "cm.m", "m.s^-1", "m."})
    {
        try
        {
            unitFactor(unit);
            ADD_FAILURE() << "expected std::invalid_argument for '" << unit << "'";
        }
        catch (const std::invalid_argument& e)
        {
            EXPECT_NE(std::string(e.what()).find("'.'"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(unit), std::string::npos) << e.what();
        }
    }
    EXPECT_DOUBLE_EQ(unitFactor(".5 m"), 0.5);  // a '.' that does start a number still reads

    const Dictionary d = Dictionary::parse("dx 0.01 [m.s];\nlength 1 [cm.m];\nc0 25 [m.s^-1];\n", "transportProperties");
    const std::pair<const char*, int> cases[] = {{"dx", 1}, {"length", 2}, {"c0", 3}};
    for (const auto& [key, line] : cases)
    {
        try
        {
            d.getScalar(key);
            ADD_FAILURE() << "expected an IOError for " << key;
        }
        catch (const IOError& e)
        {
            EXPECT_EQ(e.file(), "transportProperties");
            EXPECT_EQ(e.line(), line);
            EXPECT_EQ(e.keyword(), key);
            EXPECT_NE(e.message().find("'.' does not start a number"), std::string::npos) << e.what();
        }
    }
}
