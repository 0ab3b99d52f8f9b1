// sloshSPH: the physical properties of a case, read in one place for every application.
//
//   constant/transportProperties   rho0, nu, c0 (the speed of sound of the linear state equation)
//   constant/g                     value (gx gy gz)
//   constant/tank                  written by blockParticles: dimension, dx, the tank box and its walls
//                                  (or another shape, tankShape.H)
#pragma once

#include <cmath>
#include <string>

#include "dictionary.H"
#include "particleSet.H"
#include "tankShape.H"

#include <array>
#include <filesystem>
#include <string>

namespace sph
{

struct TransportProperties
{
    double rho0 = 1000;  // reference density [kg/m^3]
    double nu = 0;       // kinematic viscosity [m^2/s]
    double c0 = 0;       // speed of sound [m/s], p = c0^2 (rho - rho0) + pBackground
    double pBackground = 0;  // p_b [Pa]: optional, for closed and periodic cases (refused with a free surface)
    // Where pBackground was set (for the refusal's message); empty when it was not.
    std::string pBackgroundFile;
    int pBackgroundLine = 0;

    // The linear state equation and its inverse: the one place they are written.
    double pressure(double rho) const { return c0 * c0 * (rho - rho0) + pBackground; }
    double density(double p) const { return rho0 + (p - pBackground) / (c0 * c0); }
    // The compressible energy per unit mass, e(rho) = integral from rho0 to rho of p/rho'^2 drho'
    // (physics.md 3.1): c0^2 [ln(rho/rho0) + rho0/rho - 1] + p_b (1/rho0 - 1/rho).
    double compressibleEnergy(double rho) const
    {
        const double ratio = rho0 / rho;
        return c0 * c0 * (-std::log(ratio) + ratio - 1) + pBackground * (1 - ratio) / rho0;
    }
};

TransportProperties readTransportProperties(const std::filesystem::path& caseDir);
vector readGravity(const std::filesystem::path& caseDir);

enum class TankSide { xMin, xMax, yMin, yMax, zMin, zMax };
enum class BoundaryType { wall, periodic, open };

struct Tank
{
    int dimension = 2;
    double dx = 0;
    vector min = vector::Zero(), max = vector::Zero();
    std::array<BoundaryType, 6> boundary{};  // indexed by TankSide
    TankShape shape;  // a box unless constant/tank says otherwise (tankShape.H); min, max its bounding box

    BoundaryType side(int axis, bool upper) const { return boundary[static_cast<std::size_t>(2 * axis + (upper ? 1 : 0))]; }
};

const std::array<std::string, 6>& tankSideNames();
// Reads min, max and the boundary sub-dictionary (one entry per side of the box: wall|periodic|open)
// from `dict`; `dimension` limits the sides to those that exist.
Tank readTankBox(const Dictionary& dict, int dimension);
// constant/tank as blockParticles writes it.
Tank readTank(const std::filesystem::path& caseDir);
void writeTank(const std::filesystem::path& caseDir, const Tank& tank);

} // namespace sph
