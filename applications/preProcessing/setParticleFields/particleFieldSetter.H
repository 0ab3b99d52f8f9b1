// sloshSPH: what setParticleFields does, OpenFOAM's setFields for particles.
//
// system/setParticleFieldsDict:
//   variables { H 1; k "pi/H"; omega "sqrt(g*k*tanh(k*H))"; }   // optional, in order, each may use the earlier
//   defaultFieldValues { U (0 0 0); }                             // applied to every particle first
//   regions
//   {
//       lid   { type box; min (0 0.9 0); max (2 1 0); fieldValues { U ("0.1*sin(k*x)" 0 0); } }
//       drop  { type circle; centre (1 0.5 0); radius 0.1; fieldValues { p 100; } }   // sphere in 3D
//       lower { type halfSpace; point (0 0.5 0); normal (0 -1 0); fieldValues { rho "rho0*1.001"; } }
//   }
//
// A value is a number (with a unit in brackets if wanted) or a quoted muparser expression; U's
// components each one or the other. Expressions see
//   x y z            the particle's position
//   Ux Uy Uz p rho   its values before this block (defaults first, then each region in file order)
//   tankMinX ... tankMaxZ, Lx Ly Lz, dx    the tank (constant/tank)
//   rho0 c0 nu       constant/transportProperties;  gx gy gz and g = |g| (constant/g);  t the folder's time
//   pi, and the variables above.
// Regions select: box min <= x <= max; circle/sphere |x - centre| <= radius; halfSpace the side the
// normal points to, (x - point) . normal >= 0. Later regions override earlier ones.
//
// p and rho stay consistent through the linear state equation p = c0^2 (rho - rho0): a block sets
// one of them, the other follows; both in one block is an error. The mass follows rho, m = rho V with
// each particle's volume V = m / rho kept (its lattice cell), as blockParticles makes it.
#pragma once

#include "caseProperties.H"
#include "dictionary.H"
#include "particleSet.H"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sph
{

// One value: a constant or an expression, with where it was written (for errors).
struct FieldExpression
{
    bool isExpression = false;
    double constant = 0;
    std::string text;  // the expression
    std::string file;
    int line = 0;
    std::string keyword;  // scoped, e.g. "regions/lid/fieldValues/U" with the component
};

struct FieldValues
{
    std::optional<std::array<FieldExpression, 3>> U;
    std::optional<FieldExpression> p, rho;
    bool empty() const { return !U && !p && !rho; }
};

struct SelectionRegion
{
    enum class Shape { box, circle, sphere, halfSpace };
    std::string name;
    Shape shape = Shape::box;
    vector min = vector::Zero(), max = vector::Zero();  // box
    vector centre = vector::Zero();                       // circle, sphere
    double radius = 0;
    vector point = vector::Zero(), normal = vector::Zero();  // halfSpace (normal of unit length)
    FieldValues values;

    bool contains(const vector& x, int dimension) const;
};

struct SetParticleFieldsSpec
{
    std::vector<std::pair<std::string, FieldExpression>> variables;  // in file order
    FieldValues defaults;
    std::vector<SelectionRegion> regions;
};

// Reads the dictionary; `dimension` decides circle or sphere and that a 2D U has no z component.
SetParticleFieldsSpec readSetParticleFieldsDict(const Dictionary& dict, int dimension);

// What the expressions may refer to besides the particle's own values.
struct ExpressionConstants
{
    Tank tank;
    TransportProperties transport;
    vector g = vector::Zero();
    double time = 0;
};

struct SetParticleFieldsResult
{
    std::size_t defaulted = 0;               // particles the defaults were applied to (all of them)
    std::vector<std::size_t> regionCounts;  // particles each region selected
};

// Applies the defaults and the regions to `set` (fields U, p, rho, m, positions). Every expression is
// parsed before any value changes; a bad one, or one that gives a value that is not finite (or a
// density that is not positive) at some particle, throws IOError naming the file, the line and the
// keyword, with muparser's message.
SetParticleFieldsResult applyParticleFields(const SetParticleFieldsSpec& spec, const ExpressionConstants& constants,
                                            ParticleSet& set);

} // namespace sph
