#include "tankShape.H"

#include "caseProperties.H"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph
{

namespace
{
std::string number(double x)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", x);
    return text;
}

// The keyword as the errors name it: scoped by the dictionary (tank/chamfer), bare at a file's top.
std::string scoped(const Dictionary& d, const std::string& key) { return d.name().empty() ? key : d.name() + "/" + key; }

IOError badEntry(const Dictionary& d, const std::string& key, const std::string& message)
{
    return IOError(d.file(), d.entry(key).line, scoped(d, key), message);
}

// A shape's size relative to which rounding is allowed (chamfer = half the side, written and read back).
constexpr double sizeTolerance = 1e-12;

const char* boundaryName(BoundaryType b) { return b == BoundaryType::wall ? "wall" : b == BoundaryType::periodic ? "periodic" : "open"; }
} // namespace

std::string tankShapeName(const Tank& tank)
{
    switch (tank.shape.type)
    {
    case TankShape::Type::box: return "box";
    case TankShape::Type::chamferedBox: return "chamferedBox";
    case TankShape::Type::circle: return tank.dimension == 2 ? "circle" : "cylinder";
    }
    return "?";
}

std::vector<std::array<double, 2>> sectionPolygon(const Tank& tank)
{
    const double x0 = tank.min[0], y0 = tank.min[1], x1 = tank.max[0], y1 = tank.max[1];
    if (tank.shape.type != TankShape::Type::chamferedBox) return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    const double c = tank.shape.chamfer;
    return {{x0 + c, y0}, {x1 - c, y0}, {x1, y0 + c}, {x1, y1 - c}, {x1 - c, y1}, {x0 + c, y1}, {x0, y1 - c}, {x0, y0 + c}};
}

double sectionWallDistance(const Tank& tank, const vector& x)
{
    if (tank.shape.type == TankShape::Type::circle)
        return std::hypot(x[0] - tank.shape.centre[0], x[1] - tank.shape.centre[1]) - tank.shape.radius;
    // A convex polygon: inside, the nearest of the edges' lines; outside, the nearest edge segment.
    const auto v = sectionPolygon(tank);
    double inside = -HUGE_VAL, outside = HUGE_VAL;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        const auto& a = v[i];
        const auto& b = v[(i + 1) % v.size()];
        const double ex = b[0] - a[0], ey = b[1] - a[1], length = std::hypot(ex, ey);
        if (!(length > 0)) continue;  // a chamfer of half the side joins two vertices
        const double px = x[0] - a[0], py = x[1] - a[1];
        inside = std::max(inside, (px * ey - py * ex) / length);  // counter-clockwise: the outward normal is (ey, -ex)
        const double s = std::clamp((px * ex + py * ey) / (length * length), 0.0, 1.0);
        outside = std::min(outside, std::hypot(px - s * ex, py - s * ey));
    }
    return inside <= 0 ? inside : outside;
}

vector sectionWallNormal(const Tank& tank, const vector& x)
{
    if (tank.shape.type == TankShape::Type::circle)
    {
        const double rx = x[0] - tank.shape.centre[0], ry = x[1] - tank.shape.centre[1], r = std::hypot(rx, ry);
        return r > 0 ? vector(rx / r, ry / r, 0) : vector(0, -1, 0);  // the centre: any direction is nearest
    }
    // As sectionWallDistance: inside, the normal of the edge whose line is nearest; outside, from the
    // nearest point of the nearest edge segment (a vertex's region included) towards x.
    const auto v = sectionPolygon(tank);
    double inside = -HUGE_VAL, outside = HUGE_VAL;
    vector insideNormal(0, -1, 0), outsideNormal(0, -1, 0);
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        const auto& a = v[i];
        const auto& b = v[(i + 1) % v.size()];
        const double ex = b[0] - a[0], ey = b[1] - a[1], length = std::hypot(ex, ey);
        if (!(length > 0)) continue;
        const double px = x[0] - a[0], py = x[1] - a[1];
        const double lineDistance = (px * ey - py * ex) / length;
        if (lineDistance > inside)
        {
            inside = lineDistance;
            insideNormal = vector(ey / length, -ex / length, 0);
        }
        const double s = std::clamp((px * ex + py * ey) / (length * length), 0.0, 1.0);
        const double dx = px - s * ex, dy = py - s * ey, d = std::hypot(dx, dy);
        if (d < outside)
        {
            outside = d;
            outsideNormal = d > 0 ? vector(dx / d, dy / d, 0) : vector(ey / length, -ex / length, 0);
        }
    }
    return inside <= 0 ? insideNormal : outsideNormal;
}

double tankWallDistance(const Tank& tank, const vector& x)
{
    const double section = sectionWallDistance(tank, x);
    if (tank.dimension == 2 || tank.side(2, false) != BoundaryType::wall) return section;
    const double end = std::max(tank.min[2] - x[2], x[2] - tank.max[2]);
    if (section <= 0 && end <= 0) return std::max(section, end);
    return std::hypot(std::max(section, 0.0), std::max(end, 0.0));
}

Tank readTankDict(const Dictionary& dict, int dimension)
{
    const std::vector<std::string> shapes{"box", "chamferedBox", dimension == 2 ? "circle" : "cylinder"};
    const std::string shape = dict.found("shape") ? dict.getWordFrom("shape", shapes) : "box";
    if (shape == "box") return readTankBox(dict, dimension);
    if (shape == "chamferedBox")
    {
        Tank tank = readTankBox(dict, dimension);
        tank.shape.type = TankShape::Type::chamferedBox;
        tank.shape.chamfer = dict.getScalar("chamfer");
        const double half = 0.5 * std::min(tank.max[0] - tank.min[0], tank.max[1] - tank.min[1]);
        if (!(tank.shape.chamfer > 0) || tank.shape.chamfer > half * (1 + sizeTolerance))
            throw badEntry(dict, "chamfer",
                           "expected a chamfer above 0 and at most half the shorter side of the x-y section (" + number(half) +
                               "), found " + number(tank.shape.chamfer) + " (shape box for none)");
        for (int s = 0; s < 4; ++s)
            if (tank.boundary[static_cast<std::size_t>(s)] != BoundaryType::wall)
            {
                const Dictionary& b = dict.subDict("boundary");
                const std::string side = tankSideNames()[static_cast<std::size_t>(s)];
                throw badEntry(b, side, "a chamferedBox's x and y sides are its walls: expected " + side + " wall");
            }
        return tank;
    }
    Tank tank;
    tank.dimension = dimension;
    tank.shape.type = TankShape::Type::circle;
    const auto c = dict.getVector("centre");
    tank.shape.centre = vector(c[0], c[1], dimension == 3 ? c[2] : 0.0);
    tank.shape.radius = dict.getScalar("radius");
    if (!(tank.shape.radius > 0))
        throw badEntry(dict, "radius", "expected a positive radius, found " + number(tank.shape.radius));
    for (int a = 0; a < 2; ++a)
    {
        tank.min[a] = tank.shape.centre[a] - tank.shape.radius;
        tank.max[a] = tank.shape.centre[a] + tank.shape.radius;
    }
    tank.boundary.fill(BoundaryType::wall);
    if (dimension == 3)
    {
        const double length = dict.getScalar("length");
        if (!(length > 0)) throw badEntry(dict, "length", "expected a positive cylinder length, found " + number(length));
        tank.min[2] = tank.shape.centre[2] - 0.5 * length;
        tank.max[2] = tank.shape.centre[2] + 0.5 * length;
        const Dictionary& b = dict.subDict("boundary");
        for (int s = 4; s < 6; ++s)
        {
            const std::string w = b.getWordFrom(tankSideNames()[static_cast<std::size_t>(s)], {"wall", "periodic"});
            tank.boundary[static_cast<std::size_t>(s)] = w == "wall" ? BoundaryType::wall : BoundaryType::periodic;
        }
        if ((tank.side(2, false) == BoundaryType::periodic) != (tank.side(2, true) == BoundaryType::periodic))
            throw badEntry(b, "zMin", "periodic sides come in pairs: both zMin and zMax must be periodic");
    }
    return tank;
}

void setTankEntries(Dictionary& d, const Tank& tank)
{
    if (tank.shape.type == TankShape::Type::circle)
    {
        d.set("shape", tankShapeName(tank));
        d.set("centre", std::array<double, 3>{tank.shape.centre[0], tank.shape.centre[1], tank.shape.centre[2]});
        d.set("radius", tank.shape.radius);
        if (tank.dimension == 3)
        {
            d.set("length", tank.max[2] - tank.min[2]);
            Dictionary& b = d.setDict("boundary");
            for (int s = 4; s < 6; ++s)
                b.set(tankSideNames()[static_cast<std::size_t>(s)], std::string(boundaryName(tank.boundary[static_cast<std::size_t>(s)])));
        }
        return;
    }
    if (tank.shape.type == TankShape::Type::chamferedBox)
    {
        d.set("shape", tankShapeName(tank));
        d.set("chamfer", tank.shape.chamfer);
    }
    d.set("min", std::array<double, 3>{tank.min[0], tank.min[1], tank.min[2]});
    d.set("max", std::array<double, 3>{tank.max[0], tank.max[1], tank.max[2]});
    Dictionary& b = d.setDict("boundary");
    for (int s = 0; s < 2 * tank.dimension; ++s)
        b.set(tankSideNames()[static_cast<std::size_t>(s)], std::string(boundaryName(tank.boundary[static_cast<std::size_t>(s)])));
}

} // namespace sph
