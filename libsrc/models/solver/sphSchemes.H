// sloshSPH: system/sphSchemes, the kernel and every term of the model, each its own sub-dictionary
// with a `type`. Presets for the four named schemes are in etc/caseDicts/sphSchemes/ and a case
// #includeEtc's one and overrides what it needs.
//
//   kernel wendlandC2;  hByDx 2;
//   lengthScale 0.5;                                // l = lengthScale h in nu^T and nu^d (default 0.5: l = dx
//                                                   // at h = 2 dx, chosen by measurement: doc/validation.md)
//   shiftingLengthScale 2;                          // l_s = shiftingLengthScale h in the shifting law (Sun et al.)
//   neighbourSkin 0.5;                              // skin of the kept neighbour lists, in h (default 0.5);
//                                                   // 0 builds them at every evaluation and holds one list:
//                                                   // the memory-lean choice (3D: 2.8 kB less per particle)
//   continuity { type lagrangian; }                 // lagrangian | quasiLagrangian
//   pressureGradient { type plain; }                // plain | tensileControl
//   viscosity { type laminar; }                     // none | laminar | artificial (alpha)
//   turbulence { type none; }                       // none | smagorinsky (Cs)
//   densityDiffusion { type antuono; delta 0.1; }   // none | molteniColagrossi | antuono | deltaLES (Cdelta)
//   particleShifting { type none; }                 // none | deltaPlus (Uref, R, n, maxShift)
//   freeSurface { type none; }                      // none | marrone
//   walls { type freeSlip; }                        // freeSlip | noSlip (mirror ghosts); repulsion on | off; repulsionLaw quadratic | linear
//   particleRepulsion { type none; }                // none | spring (law, range, frequency, pairs, conservative); optional
#pragma once

#include "continuityTerm.H"
#include "densityDiffusionTerm.H"
#include "freeSurfaceDetection.H"
#include "kernel.H"
#include "particleRepulsion.H"
#include "particleShiftingTerm.H"
#include "pressureGradientTerm.H"
#include "runtimePairTerm.H"
#include "turbulenceTerm.H"
#include "viscosityTerm.H"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sph
{

// walls { type freeSlip | noSlip; model mirrorGhosts | fixedParticles; }
//   mirrorGhosts    the tank box's sides mirror the fluid (Colagrossi & Landrini 2003; the default, the
//                   model every result so far was measured with)
//   fixedParticles  layers of wall particles (the start folder's set `walls`) whose pressure and
//                   velocity are extrapolated from the fluid each stage (Adami, Hu & Adams 2012, JCP 231,
//                   eqs. 22-28): any tank shape, not only the box
//   repulsion       (mirror ghosts) the short-range wall repulsion that keeps particles from passing the
//                   wall (boundaries/wallRepulsion.H; on by default). Off: the old behaviour, where
//                   a particle that slips through is reflected back by the guard (booked, warned about).
//                   Measured on the 10 mm dam break, deltaSPH: off 488 reflections in 1078 steps; on
//                   with the linear law 0 in 1880 steps, with the quadratic law 0 in 1288 (doc/robustness.md)
//   repulsionLaw    quadratic (the default: acceleration k s^2/r_w at depth s, whose stiffness 2 k s/r_w
//                   holds the step only as deep as a particle goes) | linear (k s, the former law, whose
//                   constant stiffness holds the step to 1/omega as soon as a particle is in the range)
struct WallCondition
{
    enum class Type { freeSlip, noSlip };
    enum class Model { mirrorGhosts, fixedParticles };
    Type type = Type::freeSlip;
    Model model = Model::mirrorGhosts;
    bool repulsion = true;
    bool quadraticRepulsion = true;
};

struct SphSchemes
{
    Kernel::Kind kernel = Kernel::Kind::wendlandC2;
    double hByDx = 2;
    double lengthScaleByH = 0.5;
    double shiftingLengthScaleByH = 2;
    double neighbourSkinByH = 0.5;
    double h = 0;  // hByDx dx
    ContinuityTerm continuity;
    PressureGradientTerm pressureGradient;
    ViscosityTerm viscosity;
    TurbulenceTerm turbulence;
    DensityDiffusionTerm densityDiffusion;
    ParticleShiftingTerm particleShifting;
    FreeSurfaceDetection freeSurface;
    WallCondition walls;
    ParticleRepulsion particleRepulsion;  // off unless the case (or its preset) asks for it
    // Terms chosen at run time (runtimePairTerm.H): sub-dictionaries whose type is a registered pair term.
    std::vector<std::pair<std::string, Dictionary>> runtimeTerms;

    // What the right-hand side must compute besides the force loop.
    bool needsRenormalisation() const
    {
        return densityDiffusion.needsDensityGradient() || needsVelocityGradient() || freeSurface.enabled();
    }
    bool needsVelocityGradient() const
    {
        return turbulence.enabled() || densityDiffusion.type == DensityDiffusionTerm::Type::deltaLES;
    }

    // Reads and checks the dictionary (unknown keywords are errors); nu and c0 from transportProperties.
    static SphSchemes read(const Dictionary& dict, double dx, int dimension, double nu, double c0);
    static SphSchemes read(const std::filesystem::path& caseDir, double dx, int dimension, double nu, double c0);

    // One line per term, for the log ("the solver composes the terms a case asks for").
    std::string summary() const;
};

} // namespace sph
