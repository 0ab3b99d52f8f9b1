// sloshSPH: the energy channels of the budget (physics.md section 3).
//
//   -P_ext + dE_M/dt + dE_C/dt = P_V + P_V^turb + P_N,   P_N = the sum of the numerical channels
//
// Each power is the contraction of one term's contribution to du/dt and drho/dt with m u and
// m p/rho^2, taken in the same pair loop and at the same RK stage as the right-hand side, so the
// budget closes to the time integration's error. A term that is switched off leaves its channel at
// exactly 0 because nothing was computed.
#pragma once

#include <array>
#include <string>

namespace sph
{

enum class Channel : int
{
    external = 0,         // P_ext: the inertial force (tank frame) or the moving walls (inertial frame)
    viscous,              // P_V: laminar viscosity
    turbulent,            // P_V^turb: Smagorinsky eddy viscosity
    densityDiffusion,     // P_N parts from here on
    shifting,             // ALE/shifting terms, incl. -m g.du of the transport velocity
    tensileControl,       // what the TIC pressure leaves over
    artificialViscosity,  // Monaghan's artificial viscosity
    wall,                 // the mirror ghosts' pressure and density-diffusion power not delivered as wall work
    count
};

constexpr int nChannels = static_cast<int>(Channel::count);
using ChannelArray = std::array<double, nChannels>;

inline const std::array<std::string, nChannels>& channelNames()
{
    static const std::array<std::string, nChannels> names{"Wext", "WV", "WVturb", "WN_diffusion", "WN_shifting",
                                                          "WN_tensile", "WN_artificial", "WN_wall"};
    return names;
}

inline bool isNumerical(int c) { return c >= static_cast<int>(Channel::densityDiffusion); }

// The mechanical and compressible energies of a state: kinetic, potential (gravity), compressible.
struct EnergyState
{
    double EK = 0, EP = 0, EC = 0;
};

} // namespace sph
