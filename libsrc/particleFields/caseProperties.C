#include "caseProperties.H"

#include <cmath>

namespace sph
{

namespace fs = std::filesystem;

namespace
{
Dictionary readCaseFile(const fs::path& caseDir, const std::string& relative)
{
    const fs::path file = caseDir / relative;
    if (!fs::exists(file)) throw IOError(file.string(), 0, "", "file not found (the case needs " + relative + ")");
    return Dictionary::read(file);
}

double positive(const Dictionary& d, const std::string& key)
{
    const double v = d.getScalar(key);
    if (!(v > 0)) throw IOError(d.file(), d.entry(key).line, key, "expected a positive value, found " + std::to_string(v));
    return v;
}
} // namespace

TransportProperties readTransportProperties(const fs::path& caseDir)
{
    const Dictionary d = readCaseFile(caseDir, "constant/transportProperties");
    TransportProperties t;
    t.rho0 = positive(d, "rho0");
    t.nu = d.getScalar("nu");
    if (t.nu < 0) throw IOError(d.file(), d.entry("nu").line, "nu", "expected a non-negative viscosity");
    t.c0 = positive(d, "c0");
    if (d.found("pBackground"))
    {
        t.pBackground = d.getScalar("pBackground");
        if (!std::isfinite(t.pBackground) || t.pBackground < 0)
            throw IOError(d.file(), d.entry("pBackground").line, "pBackground", "expected a non-negative background pressure");
        t.pBackgroundFile = d.file();
        t.pBackgroundLine = d.entry("pBackground").line;
    }
    d.checkUnknownKeywords();
    return t;
}

vector readGravity(const fs::path& caseDir)
{
    const Dictionary d = readCaseFile(caseDir, "constant/g");
    d.found("dimensions");  // informative, as in OpenFOAM's constant/g
    const auto v = d.getVector("value");
    d.checkUnknownKeywords();
    return vector(v[0], v[1], v[2]);
}

const std::array<std::string, 6>& tankSideNames()
{
    static const std::array<std::string, 6> names{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    return names;
}

Tank readTankBox(const Dictionary& dict, int dimension)
{
    Tank tank;
    tank.dimension = dimension;
    const auto lo = dict.getVector("min"), hi = dict.getVector("max");
    tank.min = vector(lo[0], lo[1], lo[2]);
    tank.max = vector(hi[0], hi[1], hi[2]);
    for (int a = 0; a < dimension; ++a)
    {
        if (!(tank.max[a] > tank.min[a]))
        {
            throw IOError(dict.file(), dict.entry("max").line, "max", "the tank's max must exceed its min in every direction");
        }
    }
    if (dimension == 2) tank.min[2] = tank.max[2] = 0;
    const Dictionary& b = dict.subDict("boundary");
    for (int s = 0; s < 2 * dimension; ++s)
    {
        const std::string w = b.getWordFrom(tankSideNames()[static_cast<std::size_t>(s)], {"wall", "periodic", "open"});
        tank.boundary[static_cast<std::size_t>(s)] = w == "wall" ? BoundaryType::wall : w == "periodic" ? BoundaryType::periodic : BoundaryType::open;
    }
    for (int a = 0; a < dimension; ++a)
    {
        if ((tank.side(a, false) == BoundaryType::periodic) != (tank.side(a, true) == BoundaryType::periodic))
        {
            throw IOError(b.file(), b.line(), tankSideNames()[static_cast<std::size_t>(2 * a)],
                          "periodic sides come in pairs: both " + tankSideNames()[static_cast<std::size_t>(2 * a)] + " and "
                              + tankSideNames()[static_cast<std::size_t>(2 * a + 1)] + " must be periodic");
        }
    }
    return tank;
}

Tank readTank(const fs::path& caseDir)
{
    const Dictionary d = readCaseFile(caseDir, "constant/tank");
    const long dim = d.getLabel("dimension");
    if (dim != 2 && dim != 3) throw IOError(d.file(), d.entry("dimension").line, "dimension", "expected 2 or 3");
    Tank tank = readTankDict(d, static_cast<int>(dim));
    tank.dx = positive(d, "dx");
    d.checkUnknownKeywords();
    return tank;
}

void writeTank(const fs::path& caseDir, const Tank& tank)
{
    Dictionary d;
    d.set("dimension", static_cast<long>(tank.dimension));
    d.set("dx", tank.dx);
    setTankEntries(d, tank);
    fs::create_directories(caseDir / "constant");
    FoamFileHeader h;
    h.object = "tank";
    h.location = "constant";
    writeDictionaryFile(caseDir / "constant" / "tank", d, h);
}

} // namespace sph
