#include "blockParticles.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

namespace sph
{

namespace
{
vector toVector(const std::array<double, 3>& a) { return vector(a[0], a[1], a[2]); }

// The lattice's node count above which dx is refused: 1e10 nodes would take some terabytes (about
// 600 bytes a particle) and the generator visits every node; beyond 2^63 a count does not even fit
// the lattice's integer indices (a dx of 1e-308 overflowed them into "no lattice point").
constexpr double maxLatticeNodes = 1e10;

// A region may touch the tank's sides, give or take rounding; beyond that it would be clipped.
constexpr double regionTolerance = 1e-9;

std::string formatCount(double count)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", count);
    return text;
}

// Empty when the tank's lattice is small enough, else what is wrong. The count is summed as logarithms,
// so that even dx = 1e-308 gives a finite count to report.
std::string tooManyLatticeNodes(const Tank& tank)
{
    double log10Nodes = 0;
    for (int a = 0; a < tank.dimension; ++a)
        log10Nodes += std::max(0.0, std::log10(tank.max[a] - tank.min[a]) - std::log10(tank.dx));
    if (!(log10Nodes > std::log10(maxLatticeNodes))) return "";
    long exponent = static_cast<long>(std::floor(log10Nodes));
    std::string mantissa = formatCount(std::pow(10.0, log10Nodes - static_cast<double>(exponent)));
    if (mantissa == "10")  // 9.9996 rounds up to the next decade
    {
        mantissa = "1";
        ++exponent;
    }
    return "dx = " + formatCount(tank.dx) + " makes a lattice of " + mantissa + "e" + std::to_string(exponent) +
           " nodes in the tank: too many particles, expected at most " + formatCount(maxLatticeNodes) +
           " nodes (a larger dx)";
}

std::string formatCoordinate(double x)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", x);
    return text;
}

std::string axisName(int axis) { return std::string(1, "xyz"[axis]); }

// Round-off in L/dx (1.61/0.0075 or 0.3/0.0075) must not lose or gain a lattice line.
constexpr double spacingTolerance = 1e-6;

bool isWholeNumberOfSpacings(double cells) { return std::abs(cells - std::round(cells)) <= spacingTolerance * cells; }

// The whole spacings that fit in `cells`: the outermost node stays at least dx/2 inside.
long wholeSpacings(double cells)
{
    return isWholeNumberOfSpacings(cells) ? std::lround(cells) : static_cast<long>(std::floor(cells));
}

// A region's extent along an axis, for its box or its bounding box.
double regionLow(const FluidRegion& r, int a) { return r.shape == FluidRegion::Shape::box ? r.min[a] : r.centre[a] - r.radius; }
double regionHigh(const FluidRegion& r, int a) { return r.shape == FluidRegion::Shape::box ? r.max[a] : r.centre[a] + r.radius; }

// A fluid region must lie in the tank: the lattice fills only the tank, so the part outside would be
// dropped without a word.
void checkRegionInTank(const Dictionary& r, const FluidRegion& region, const Tank& tank)
{
    for (int a = 0; a < tank.dimension; ++a)
    {
        const double tolerance = regionTolerance * (tank.max[a] - tank.min[a]);
        const double low = regionLow(region, a);
        const double high = regionHigh(region, a);
        const bool lowOutside = low < tank.min[a] - tolerance;
        if (!lowOutside && !(high > tank.max[a] + tolerance)) continue;
        const std::string side = lowOutside ? "below the tank's min " + axisName(a) + " = " + formatCoordinate(tank.min[a])
                                            : "above the tank's max " + axisName(a) + " = " + formatCoordinate(tank.max[a]);
        const std::string reach = "reaches " + axisName(a) + " = " + formatCoordinate(lowOutside ? low : high) + ", " + side;
        if (region.shape == FluidRegion::Shape::box)
        {
            const std::string key = lowOutside ? "min" : "max";
            throw IOError(r.entry(key).file, r.entry(key).line, r.name() + "/" + key,
                          "the fluid region '" + region.name + "' " + reach +
                              ": expected a box inside the tank (the part outside would be cut off)");
        }
        throw IOError(r.entry("radius").file, r.entry("radius").line, r.name() + "/radius",
                      "the fluid region '" + region.name + "' (centre and radius) " + reach +
                          ": expected a " + (tank.dimension == 2 ? "circle" : "sphere") +
                          " inside the tank (the part outside would be cut off)");
    }
}
// A tank that is not a box holds the fluid's nodes strictly inside its wall (a node on the wall, to
// round-off, is the wall's); the wall particles take the nodes beyond, so no pair is closer than dx.
constexpr double nodeOnWall = 1e-9;  // in dx

bool isFluidNode(const Tank& tank, const vector& x)
{
    return tank.shape.type == TankShape::Type::box || sectionWallDistance(tank, x) < -nodeOnWall * tank.dx;
}

// A region in a tank that is not a box: a circle or sphere (a drop) must lie inside the shape; a box is
// cut to the shape (that is how a depth is filled), but must hold some of it.
void checkRegionInShape(const Dictionary& r, const FluidRegion& region, const Tank& tank)
{
    if (tank.shape.type == TankShape::Type::box) return;
    const std::string shape = tankShapeName(tank);
    if (region.shape != FluidRegion::Shape::box)
    {
        const double reach = sectionWallDistance(tank, region.centre) + region.radius;
        if (reach <= regionTolerance * (tank.max[0] - tank.min[0])) return;
        throw IOError(r.entry("radius").file, r.entry("radius").line, r.name() + "/radius",
                      "the fluid region '" + region.name + "' (centre and radius) reaches " + formatCoordinate(reach) +
                          " beyond the tank's " + shape + " wall: expected a " +
                          (tank.dimension == 2 ? "circle" : "sphere") + " inside the tank");
    }
    // The box's point nearest the section's centre: for these convex, centred shapes the box overlaps
    // the fluid's part of the section if and only if that point lies in it.
    const vector centre = 0.5 * (tank.min + tank.max);
    vector nearest = centre;
    for (int a = 0; a < 2; ++a) nearest[a] = std::clamp(centre[a], region.min[a], region.max[a]);
    if (isFluidNode(tank, nearest)) return;
    throw IOError(r.entry("min").file, r.entry("min").line, r.name() + "/min",
                  "the fluid region '" + region.name + "' lies outside the tank's " + shape +
                      " (a box is cut to the tank's shape): expected a box that overlaps the tank");
}

// Wall particles of a tank that is not a box: the fluid's lattice continued beyond the wall, every
// node from the wall out to `layers` spacings beyond it. Fluid and wall particles then make one
// uniform lattice, as in the box: the fluid next to the wall feels at t = 0 what it feels inside (the
// wall a staircase within dx/2 of the shape). Wall rings following the curve at spacing dx instead
// leave the lattice cut by the wall with gaps of up to 1.2 dx, and the water did not stay still:
// measured in the chamfered box of testWallParticles, rms speed growing to 0.03 sqrt(gH) in 1 s.
ParticleSet shapedWallParticles(const BlockParticlesSpec& spec)
{
    const Tank& tank = spec.tank;
    const double dx = tank.dx, thickness = spec.wallLayers * dx;
    const FluidLattice lattice = fluidLattice(spec);
    std::array<long, 3> lo{0, 0, 0}, hi{1, 1, 1};
    for (int a = 0; a < tank.dimension; ++a)
    {
        const bool walls = a < 2 || tank.side(a, false) == BoundaryType::wall;
        lo[static_cast<std::size_t>(a)] = walls ? -spec.wallLayers : 0;
        hi[static_cast<std::size_t>(a)] = lattice.count[static_cast<std::size_t>(a)] + (walls ? spec.wallLayers : 0);
    }
    ParticleSet walls("walls");
    for (long k = lo[2]; k < hi[2]; ++k)
        for (long j = lo[1]; j < hi[1]; ++j)
            for (long i = lo[0]; i < hi[0]; ++i)
            {
                vector p = lattice.origin + dx * vector(i + 0.5, j + 0.5, k + 0.5);
                if (tank.dimension == 2) p[2] = 0;
                const double d = tankWallDistance(tank, p);
                if (d >= -nodeOnWall * dx && d < thickness) walls.positions().push_back(p);
            }
    return walls;
}

// The box's wall particles: the fluid's lattice continued beyond every wall side, corners filled.
ParticleSet boxWallParticles(const BlockParticlesSpec& spec)
{
    ParticleSet walls("walls");
    const Tank& tank = spec.tank;
    const int dim = tank.dimension;
    const double dx = tank.dx;
    const FluidLattice lattice = fluidLattice(spec);
    // Per axis: the fluid lattice's coordinates, with the layers before and after it on a wall side
    // (counted from the face, so that a tank that is no whole number of spacings keeps them dx/2 out).
    std::array<std::vector<std::pair<double, bool>>, 3> coordinates;  // (x, outside the tank)
    for (int a = 0; a < 3; ++a)
    {
        auto& c = coordinates[static_cast<std::size_t>(a)];
        if (a >= dim)
        {
            c.push_back({0.0, false});
            continue;
        }
        const int L = spec.wallLayers;
        if (tank.side(a, false) == BoundaryType::wall)
            for (int k = L - 1; k >= 0; --k) c.push_back({tank.min[a] - (k + 0.5) * dx, true});
        for (long i = 0; i < lattice.count[static_cast<std::size_t>(a)]; ++i)
            c.push_back({lattice.origin[a] + (static_cast<double>(i) + 0.5) * dx, false});
        if (tank.side(a, true) == BoundaryType::wall)
            for (int k = 0; k < L; ++k) c.push_back({tank.max[a] + (k + 0.5) * dx, true});
    }
    for (const auto& [z, zOut] : coordinates[2])
        for (const auto& [y, yOut] : coordinates[1])
            for (const auto& [x, xOut] : coordinates[0])
                if (xOut || yOut || zOut) walls.positions().push_back(vector(x, y, z));
    return walls;
}

} // namespace

int wallLayersForSupport(double hByDx) { return static_cast<int>(std::ceil(2 * hByDx - 1e-9)); }

ParticleSet generateWallParticles(const BlockParticlesSpec& spec)
{
    if (spec.wallLayers <= 0) return ParticleSet("walls");
    ParticleSet walls = spec.tank.shape.type == TankShape::Type::box ? boxWallParticles(spec) : shapedWallParticles(spec);
    auto& id = walls.labelField("id");
    id.resize(walls.size());
    for (std::size_t i = 0; i < walls.size(); ++i) id[i] = static_cast<label>(i);
    return walls;
}


double meniscusRise(double d, double height, double width)
{
    if (width <= 0 || d >= width || d < 0) return 0;
    const double s = 1 - d / width;
    return height * s * s;
}

BlockParticlesSpec readBlockParticlesDict(const Dictionary& dict)
{
    BlockParticlesSpec spec;
    const long dim = dict.getLabel("dimension");
    if (dim != 2 && dim != 3) throw IOError(dict.file(), dict.entry("dimension").line, "dimension", "expected 2 or 3");
    spec.tank = readTankDict(dict.subDict("tank"), static_cast<int>(dim));
    spec.tank.dx = dict.getScalar("dx");
    if (!(spec.tank.dx > 0)) throw IOError(dict.file(), dict.entry("dx").line, "dx", "expected a positive particle spacing");
    // The count first: a tiny dx makes per-axis counts that overflow the lattice's indices.
    if (const std::string tooMany = tooManyLatticeNodes(spec.tank); !tooMany.empty())
        throw IOError(dict.entry("dx").file, dict.entry("dx").line, "dx", tooMany);
    for (int a = 0; a < dim; ++a)
    {
        if (spec.tank.side(a, false) != BoundaryType::periodic) continue;
        // A periodic axis's images continue the lattice across the period only if it tiles it.
        const double cells = (spec.tank.max[a] - spec.tank.min[a]) / spec.tank.dx;
        if (!isWholeNumberOfSpacings(cells))
        {
            throw IOError(dict.file(), dict.entry("dx").line, "dx",
                          "the tank size in the periodic direction " + axisName(a) + " (" + std::to_string(cells)
                              + " spacings) must be a whole number of particle spacings");
        }
    }
    spec.hydrostatic = dict.getBoolOr("hydrostatic", true);
    if (dict.found("wallParticles"))
    {
        const Dictionary& w = dict.subDict("wallParticles");
        const long layers = w.getLabelOr("layers", wallLayersForSupport(2));
        if (layers < 1 || layers > 100)
            throw IOError(w.file(), w.entry("layers").line, "wallParticles/layers",
                          "expected between 1 and 100 layers of wall particles (" + std::to_string(wallLayersForSupport(2))
                              + " cover the kernel's support at hByDx 2), found " + std::to_string(layers));
        bool anyWall = false;
        for (int a = 0; a < dim; ++a) anyWall = anyWall || spec.tank.side(a, false) == BoundaryType::wall
                                                || spec.tank.side(a, true) == BoundaryType::wall;
        if (!anyWall)
            throw IOError(w.file(), w.line(), "wallParticles",
                          "the tank has no side of type wall (tank/boundary): expected at least one for wall particles");
        spec.wallLayers = static_cast<int>(layers);
    }
    else if (spec.tank.shape.type != TankShape::Type::box)
    {
        const Dictionary& t = dict.subDict("tank");
        throw IOError(t.file(), t.entry("shape").line, "tank/shape",
                      "a " + tankShapeName(spec.tank) + " tank is held by wall particles only (mirror ghosts need a box): "
                      "expected wallParticles { } beside it");
    }

    const Dictionary& regions = dict.subDict("regions");
    for (const std::string& name : regions.keys())
    {
        if (!regions.isDict(name)) throw IOError(regions.file(), regions.entry(name).line, name, "expected a region sub-dictionary");
        const Dictionary& r = regions.subDict(name);
        FluidRegion region;
        region.name = name;
        const std::vector<std::string> shapes = dim == 2 ? std::vector<std::string>{"box", "circle"}
                                                         : std::vector<std::string>{"box", "sphere"};
        const std::string type = r.getWordFrom("type", shapes);
        if (type == "box")
        {
            region.shape = FluidRegion::Shape::box;
            region.min = toVector(r.getVector("min"));
            region.max = toVector(r.getVector("max"));
            if (r.found("meniscus"))
            {
                const Dictionary& m = r.subDict("meniscus");
                region.meniscusHeight = m.getScalar("height");
                region.meniscusWidth = m.getScalar("width");
                if (region.meniscusHeight < 0 || !(region.meniscusWidth > 0))
                {
                    throw IOError(m.file(), m.line(), "meniscus", "expected height >= 0 and width > 0");
                }
            }
        }
        else
        {
            region.shape = type == "circle" ? FluidRegion::Shape::circle : FluidRegion::Shape::sphere;
            region.centre = toVector(r.getVector("centre"));
            region.radius = r.getScalar("radius");
            if (!(region.radius > 0)) throw IOError(r.file(), r.entry("radius").line, "radius", "expected a positive radius");
        }
        checkRegionInTank(r, region, spec.tank);
        checkRegionInShape(r, region, spec.tank);
        spec.regions.push_back(region);
    }
    if (spec.regions.empty()) throw IOError(regions.file(), regions.line(), "regions", "expected at least one fluid region");
    dict.checkUnknownKeywords();
    return spec;
}

FluidLattice fluidLattice(const BlockParticlesSpec& spec)
{
    const Tank& tank = spec.tank;
    if (const std::string tooMany = tooManyLatticeNodes(tank); !tooMany.empty()) throw std::invalid_argument(tooMany);
    FluidLattice lattice;
    lattice.origin = tank.min;
    for (int a = 0; a < tank.dimension; ++a)
    {
        const double length = tank.max[a] - tank.min[a];
        const double cells = length / tank.dx;
        if (tank.side(a, false) == BoundaryType::periodic && !isWholeNumberOfSpacings(cells))
        {
            throw std::invalid_argument("the periodic direction " + axisName(a) + " is " + std::to_string(cells) +
                                        " spacings long: expected a whole number");
        }
        const long n = wholeSpacings(cells);
        lattice.count[static_cast<std::size_t>(a)] = n;
        // Fluid against the max side only (a column at the right wall): start the lattice there, so
        // that the spare fraction of a spacing lies at the side the fluid does not touch.
        const double tolerance = regionTolerance * length;
        bool touchesMin = false, touchesMax = false;
        for (const FluidRegion& r : spec.regions)
        {
            touchesMin = touchesMin || regionLow(r, a) <= tank.min[a] + tolerance;
            touchesMax = touchesMax || regionHigh(r, a) >= tank.max[a] - tolerance;
        }
        if (touchesMax && !touchesMin) lattice.origin[a] = tank.max[a] - static_cast<double>(n) * tank.dx;
    }
    return lattice;
}

BlockParticlesResult generateParticles(const BlockParticlesSpec& spec, const TransportProperties& transport,
                                       const vector& g)
{
    const Tank& tank = spec.tank;
    const int dim = tank.dimension;
    const double dx = tank.dx;
    int up = 1;  // vertical axis: the one gravity acts along
    if (spec.hydrostatic)
    {
        int nonZero = 0;
        for (int a = 0; a < 3; ++a)
            if (g[a] != 0) { up = a; ++nonZero; }
        if (nonZero != 1 || up >= dim)
        {
            throw std::invalid_argument("hydrostatic initialisation needs gravity along one axis of the case");
        }
    }
    const FluidLattice lattice = fluidLattice(spec);
    const std::array<long, 3>& n = lattice.count;
    // A tank that is no whole number of spacings between two walls leaves the lattice dx/2 from one of
    // them only: at the other the particles sit further out, and mirror ghosts see a gap there (a
    // density deficit at the wall). Measured on the flagship's first 0.1 s at dx = 3 mm (0.1 m = 33.3 dx):
    // the energy budget's residual reached 15 % of the work put in, against 3e-4 to 5e-4 at 4 and 5 mm,
    // which divide the tank's width (doc/robustness.md). Allowed (any dx is asked for), but said.
    for (int a = 0; a < dim; ++a)
    {
        if (tank.side(a, false) != BoundaryType::wall || tank.side(a, true) != BoundaryType::wall) continue;
        if (tank.shape.type != TankShape::Type::box && a < 2) continue;  // no mirror walls there
        const double cells = (tank.max[a] - tank.min[a]) / dx;
        if (isWholeNumberOfSpacings(cells)) continue;
        const double farGap = lattice.origin[a] == tank.min[a]
                                  ? (tank.max[a] - tank.min[a]) / dx - static_cast<double>(n[static_cast<std::size_t>(a)]) + 0.5
                                  : (lattice.origin[a] - tank.min[a]) / dx + 0.5;
        std::cerr << "--> sloshSPH Warning: the tank is " << cells << " spacings along " << axisName(a)
                  << ", not a whole number: the particles next to its " << axisName(a)
                  << (lattice.origin[a] == tank.min[a] ? "Max" : "Min") << " wall sit " << farGap
                  << " dx from it, not 0.5 dx (a gap the mirror walls see wherever the fluid touches that wall;"
                     " choose a dx that divides the tank if it does)\n";
    }

    // Distance from a point to the nearest side wall (walls normal to a horizontal axis).
    auto sideWallDistance = [&](const vector& x) {
        double d = HUGE_VAL;
        for (int a = 0; a < dim; ++a)
        {
            if (a == up) continue;
            if (tank.side(a, false) == BoundaryType::wall) d = std::min(d, x[a] - tank.min[a]);
            if (tank.side(a, true) == BoundaryType::wall) d = std::min(d, tank.max[a] - x[a]);
        }
        return d;
    };
    auto inside = [&](const FluidRegion& r, const vector& x) {
        if (r.shape != FluidRegion::Shape::box) return (x - r.centre).head(dim).squaredNorm() < r.radius * r.radius;
        for (int a = 0; a < dim; ++a)
        {
            if (x[a] < r.min[a] || x[a] >= r.max[a]) return false;
        }
        return true;
    };

    // A meniscus stretches each column of its box vertically, so that the column's top face (its top
    // node plus half its spacing) sits exactly at depth + rise: the seed has the height asked for at
    // any resolution (cutting the lattice at the profile would add no node while rise < dx).
    auto columnStretch = [&](const FluidRegion& r, const vector& x) {
        if (r.shape != FluidRegion::Shape::box || !(r.meniscusHeight > 0)) return 1.0;
        const double height = r.max[up] - r.min[up];
        return (height + meniscusRise(sideWallDistance(x), r.meniscusHeight, r.meniscusWidth)) / height;
    };

    BlockParticlesResult result;
    result.regionCounts.assign(spec.regions.size(), 0);
    auto& x = result.fluid.positions();
    std::vector<double> stretch;  // each particle's vertical spacing, in dx
    for (long k = 0; k < n[2]; ++k)
        for (long j = 0; j < n[1]; ++j)
            for (long i = 0; i < n[0]; ++i)
            {
                vector p = lattice.origin + dx * vector(i + 0.5, j + 0.5, dim == 3 ? k + 0.5 : 0.0);
                if (dim == 2) p[2] = 0;
                if (!isFluidNode(tank, p)) continue;
                for (std::size_t r = 0; r < spec.regions.size(); ++r)
                {
                    if (inside(spec.regions[r], p))
                    {
                        const double s = columnStretch(spec.regions[r], p);
                        p[up] = spec.regions[r].min[up] + s * (p[up] - spec.regions[r].min[up]);
                        x.push_back(p);
                        stretch.push_back(s);
                        ++result.regionCounts[r];
                        break;
                    }
                }
            }

    const std::size_t N = x.size();
    auto& U = result.fluid.vectorField("U");
    auto& rho = result.fluid.scalarField("rho");
    auto& p = result.fluid.scalarField("p");
    auto& m = result.fluid.scalarField("m");
    auto& id = result.fluid.labelField("id");
    U.assign(N, vector::Zero());
    rho.assign(N, transport.rho0);
    p.assign(N, 0.0);
    m.assign(N, 0.0);
    id.resize(N);

    if (spec.hydrostatic)
    {
        // The free surface above each column of the lattice: the highest particle plus half a spacing.
        const double gmag = std::abs(g[up]);
        const double sign = g[up] < 0 ? 1.0 : -1.0;  // "up" points against gravity
        auto columnKey = [&](const vector& q) {
            std::array<long, 2> key{0, 0};
            int c = 0;
            for (int a = 0; a < dim; ++a)
                if (a != up) key[static_cast<std::size_t>(c++)] = std::lround((q[a] - lattice.origin[a]) / dx - 0.5);
            return key;
        };
        // Each particle feels the water above it up to the surface of its own run of filled nodes: a
        // drop held above a pool does not load the pool.
        std::map<std::array<long, 2>, std::vector<std::pair<double, std::size_t>>> columns;
        for (std::size_t i = 0; i < N; ++i) columns[columnKey(x[i])].push_back({sign * x[i][up], i});
        for (auto& [key, members] : columns)
        {
            std::sort(members.begin(), members.end());
            std::size_t runStart = 0;
            for (std::size_t k = 0; k < members.size(); ++k)
            {
                const std::size_t top = members[k].second;
                const bool runEnds =
                    k + 1 == members.size() || members[k + 1].first - members[k].first > 1.5 * dx * stretch[top];
                if (!runEnds) continue;
                const double surface = members[k].first + 0.5 * dx * stretch[top];
                for (std::size_t q = runStart; q <= k; ++q)
                {
                    const std::size_t i = members[q].second;
                    p[i] = transport.rho0 * gmag * (surface - members[q].first);
                    rho[i] = transport.density(p[i]);
                }
                runStart = k + 1;
            }
        }
    }
    const double cellVolume = std::pow(dx, dim);
    for (std::size_t i = 0; i < N; ++i)
    {
        m[i] = rho[i] * cellVolume * stretch[i];
        id[i] = static_cast<label>(i);
    }
    result.walls = generateWallParticles(spec);
    return result;
}

} // namespace sph
