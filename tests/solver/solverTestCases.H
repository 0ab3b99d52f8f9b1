// Shared set-ups for the solver tests: settings from a preset plus overrides, and particle sets.
#pragma once

#include "blockParticles.H"
#include "caseProperties.H"
#include "dictionary.H"
#include "flowSolver.H"
#include "sphSchemes.H"

#include <fstream>
#include <sstream>
#include <string>

namespace sph::testing
{

// The text of a preset from etc/caseDicts/sphSchemes, with `overrides` appended (later sub-dictionaries
// merge into the preset's).
inline std::string presetText(const std::string& preset, const std::string& overrides = "")
{
    const std::string file = std::string(SLOSHSPH_SOURCE_DIR) + "/etc/caseDicts/sphSchemes/" + preset;
    std::ifstream is(file);
    if (!is) throw std::runtime_error("cannot open " + file);
    std::stringstream ss;
    ss << is.rdbuf() << "\n" << overrides << "\n";
    return ss.str();
}

inline Tank boxTank(int dim, double dx, const vector& min, const vector& max, BoundaryType type)
{
    Tank t;
    t.dimension = dim;
    t.dx = dx;
    t.min = min;
    t.max = max;
    t.boundary.fill(type);
    return t;
}

inline FlowSettings makeSettings(const Tank& tank, const std::string& schemesText, double rho0, double nu, double c0,
                                 const vector& g)
{
    FlowSettings s;
    s.tank = tank;
    s.transport.rho0 = rho0;
    s.transport.nu = nu;
    s.transport.c0 = c0;
    s.gravity = g;
    s.schemes = SphSchemes::read(Dictionary::parse(schemesText, "<sphSchemes>"), tank.dx, tank.dimension, nu, c0);
    return s;
}

// Lattice particles filling boxes of the tank (blockParticles' generator), hydrostatic when g != 0.
inline ParticleSet latticeFluid(const Tank& tank, const vector& fluidMin, const vector& fluidMax, double rho0, double c0,
                                const vector& g)
{
    BlockParticlesSpec spec;
    spec.tank = tank;
    FluidRegion r;
    r.name = "fluid";
    r.min = fluidMin;
    r.max = fluidMax;
    spec.regions.push_back(r);
    spec.hydrostatic = g.norm() > 0;
    TransportProperties tp;
    tp.rho0 = rho0;
    tp.c0 = c0;
    return generateParticles(spec, tp, g).fluid;
}

} // namespace sph::testing
