// sloshSPH: the imposed motion of the tank (constant/motionProperties) and the frame the case is
// solved in.
//
//   frame  inertial: the walls move with the tank, the fluid feels gravity only;
//          tank:     the walls stay fixed, the fluid feels g - a_T(t) (rigid translation, no rotation).
//   motion none | harmonicHeave | harmonicSway | slowdHeave | tabulated, all starting from rest:
//     harmonic:   X(t) = A (1 - cos wt) d,  U = A w sin(wt) d,  a = A w^2 cos(wt) d
//     slowdHeave: a(t) = a0 exp(lambda t) cos(omega t) d  (SLOWD, Marrone et al. 2021), U and X
//                 integrated in closed form from U(0) = X(0) = 0
//     tabulated:  a(t) linear between the points of a two-column file (t a), U and X integrated
//                 exactly for that piecewise-linear a; a time outside the table is an error
//   d is the unit direction: heave is against gravity, sway along x, tabulated/explicit via `direction`.
#pragma once

#include "dictionary.H"
#include "particleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

enum class Frame { inertial, tank };

class TankMotion
{
public:
    enum class Kind { none, harmonicHeave, harmonicSway, slowdHeave, tabulated };

    TankMotion() = default;
    // Reads the `motion` sub-dictionary; `gravity` gives the heave direction; `caseDir` resolves a
    // relative table file.
    static TankMotion read(const Dictionary& motion, const vector& gravity, const std::filesystem::path& caseDir);
    static TankMotion slowdHeave(double a0, double lambda, double omega, const vector& direction);
    static TankMotion harmonic(double amplitude, double omega, const vector& direction, Kind kind);

    Kind kind() const { return kind_; }
    const vector& direction() const { return direction_; }
    double acceleration(double t) const;  // scalar along direction()
    double velocity(double t) const;
    double displacement(double t) const;

private:
    Kind kind_ = Kind::none;
    vector direction_ = vector::UnitY();
    double a0_ = 0, lambda_ = 0, omega_ = 0, amplitude_ = 0;
    std::vector<double> tt_, ta_, tu_, tx_;  // table: times, accelerations, velocities, displacements
    std::string tableFile_;
    std::size_t segment(double t) const;
};

struct MotionProperties
{
    Frame frame = Frame::tank;
    TankMotion motion;
};

MotionProperties readMotionProperties(const std::filesystem::path& caseDir, const vector& gravity);

} // namespace sph
