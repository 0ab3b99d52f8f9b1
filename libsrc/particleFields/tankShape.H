// sloshSPH: the tank's shape, read from the `tank` dictionary of system/blockParticlesDict and of
// constant/tank (the same keywords in both):
//
//   tank { shape box; min (..); max (..); boundary { xMin wall; ... } }     // the default: no `shape`
//   tank { shape chamferedBox; chamfer 2 [cm]; min (..); max (..); boundary { ... } }
//   tank { shape circle; centre (0 0.1 0); radius 0.1 [m]; }                              // 2D
//   tank { shape cylinder; centre (0 0.1 0.05); radius 0.1; length 0.1; boundary { zMin wall; zMax wall; } }
//
// Every shape is a section in the x-y plane (gravity in that plane), extruded along z in 3D:
//   chamferedBox  the box with its four x-y corners cut at 45 degrees, `chamfer` along each side from
//                 the corner (0 < chamfer <= half the shorter side; the x and y sides must be walls);
//   circle        (2D) the circle of `radius` about `centre`, walls all round;
//   cylinder      (3D) the same circle as section, axis along z from centre z - length/2 to
//                 centre z + length/2, its ends zMin, zMax of type wall (closed) or periodic.
// The tank's min and max are then the shape's bounding box (for a circle, centre -+ radius). Only
// walls { model fixedParticles; } (blockParticles' wallParticles) can hold the fluid in a shape that is
// not a box: mirror ghosts need the box's planes.
#pragma once

#include "dictionary.H"
#include "particleSet.H"

#include <array>
#include <string>
#include <vector>

namespace sph
{

struct Tank;  // caseProperties.H

struct TankShape
{
    enum class Type { box, chamferedBox, circle };  // circle: a cylinder along z in 3D
    Type type = Type::box;
    double chamfer = 0;              // chamferedBox: the cut's length along each side
    vector centre = vector::Zero();  // circle, cylinder
    double radius = 0;
};

// "box", "chamferedBox", "circle" or "cylinder" (a circle in 3D).
std::string tankShapeName(const Tank& tank);

// The signed distance from x to the wall of the tank's x-y section, negative inside (exact for the
// chamfered box's octagon and the circle; for a box, to its four x-y sides). z is ignored.
double sectionWallDistance(const Tank& tank, const vector& x);

// The outward unit normal of the section's wall nearest x, in the x-y plane (z component 0): the
// gradient of sectionWallDistance, so that x - d n with d = sectionWallDistance(x) is the wall's point
// nearest x, and x - 2 d n the mirror image of x through the wall (FlowSolver's wall guard).
vector sectionWallNormal(const Tank& tank, const vector& x);

// The signed distance from x to the tank's wall, negative inside: the section's, and in 3D the end
// walls' too where zMin, zMax are walls (periodic ends have none).
double tankWallDistance(const Tank& tank, const vector& x);

// The chamfered box's section as a convex polygon, counter-clockwise (8 vertices; 4 for a box).
std::vector<std::array<double, 2>> sectionPolygon(const Tank& tank);

// The tank from its dictionary (the keywords above); IOError naming the file, line and keyword when a
// shape's size is impossible.
Tank readTankDict(const Dictionary& dict, int dimension);

// The entries readTankDict reads back, into d (a box's as before shapes existed: min, max, boundary).
void setTankEntries(Dictionary& d, const Tank& tank);

} // namespace sph
