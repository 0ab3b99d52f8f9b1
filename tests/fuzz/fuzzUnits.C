// libFuzzer target: the unit parser, alone (std::invalid_argument for an unknown unit, by contract)
// and as a dictionary reads a scalar with a unit in brackets (an IOError naming file, line, keyword).
#include "dictionary.H"

#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string unit(reinterpret_cast<const char*>(data), size);
    try
    {
        sph::unitFactor(unit);
    }
    catch (const std::invalid_argument&)
    {
    }
    try
    {
        sph::Dictionary::parse("x 1 [" + unit + "];", "fuzz/units").getScalar("x");
    }
    catch (const sph::IOError&)
    {
    }
    return 0;
}
