// sloshSPH: the energy channels of the budget (physics.md section 3).
//
//   -P_ext + dE_M/dt + dE_C/dt = P_V + P_V^turb + P_N,   P_N = the sum of the numerical channels
//
// Each power is the contraction of one term's contribution to du/dt and drho/dt with m u and
// m p/rho^2, taken in the same pair loop and at the same RK stage as the right-hand side, so the
// budget closes to the time integration's error. A term that is switched off leaves its channel at
// exactly 0 because nothing was computed.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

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
    repulsion,            // the particle repulsion (terms/particleRepulsion.H); 0 when it is off
    count
};

constexpr int builtInChannels = static_cast<int>(Channel::count);

// The channels of this program: the built-in ones, then those that run-time terms registered (each a
// numerical or a physical dissipation channel of its own). Registration happens at static
// initialisation, before any ChannelArray exists (registerChannel refuses later calls).
struct ChannelRegistry
{
    std::vector<std::string> names{"Wext", "WV", "WVturb", "WN_diffusion", "WN_shifting", "WN_tensile", "WN_artificial",
                                   "WN_wall", "WN_repulsion"};
    std::vector<bool> numerical{false, false, false, true, true, true, true, true, true};
    bool frozen = false;  // set when the first ChannelArray is made

    static ChannelRegistry& instance()
    {
        static ChannelRegistry r;
        return r;
    }
};

// Adds a channel named `name` ("WN_<term>" for a numerical one, "WV<term>" for a physical one) and
// returns its index; the same name twice returns the same index.
inline int registerChannel(const std::string& name, bool numerical)
{
    ChannelRegistry& r = ChannelRegistry::instance();
    for (std::size_t c = 0; c < r.names.size(); ++c)
        if (r.names[c] == name) return static_cast<int>(c);
    if (r.frozen) throw std::logic_error("channel " + name + " registered after the first ChannelArray was made");
    r.names.push_back(name);
    r.numerical.push_back(numerical);
    return static_cast<int>(r.names.size() - 1);
}

// A channel of a device beyond the seed model (physics.md's decisions: the SLOWD slides' model is the
// specification; a remedy outside it is a device, its work shown apart so that a reader sees how much
// of the answer is not the flow's): the particle repulsion.
inline bool isDeviceChannel(const std::string& name) { return name == "WN_repulsion"; }

inline int channelCount() { return static_cast<int>(ChannelRegistry::instance().names.size()); }
inline const std::vector<std::string>& channelNames() { return ChannelRegistry::instance().names; }
inline bool isNumerical(int c) { return ChannelRegistry::instance().numerical[static_cast<std::size_t>(c)]; }

// One value per channel (works or powers), zero at construction.
class ChannelArray
{
public:
    ChannelArray() : v_(static_cast<std::size_t>(channelCount()), 0.0) { ChannelRegistry::instance().frozen = true; }
    double& operator[](int c) { return v_[static_cast<std::size_t>(c)]; }
    double operator[](int c) const { return v_[static_cast<std::size_t>(c)]; }
    std::size_t size() const { return v_.size(); }
    auto begin() { return v_.begin(); }
    auto end() { return v_.end(); }
    auto begin() const { return v_.begin(); }
    auto end() const { return v_.end(); }
    void fill(double x) { std::fill(v_.begin(), v_.end(), x); }
    bool operator==(const ChannelArray& o) const { return v_ == o.v_; }

private:
    std::vector<double> v_;
};

// The mechanical and compressible energies of a state: kinetic, potential (gravity), compressible.
struct EnergyState
{
    double EK = 0, EP = 0, EC = 0;
};

} // namespace sph
