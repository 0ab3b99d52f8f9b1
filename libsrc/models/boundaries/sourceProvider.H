// sloshSPH: a source provider, one kind of source particle that the pair loops gather from besides the
// fluid: periodic images (periodicImages.H), the walls' mirror ghosts (mirrorGhosts.H), fixed wall
// particles (fixedWallParticles.H); a later halo of another process's particles is one more.
//
// The sources are [0, N) the fluid, then each provider's [begin(), end()) in the solver's order. A
// provider
//   plan             at a neighbour build, appends the sources it may fill to the positions of all
//                    sources so far (fluid first, then earlier providers'), with the skin as margin: a
//                    later provider plans from them too (a ghost of an image, a corner's double ghost);
//   fill             at every stage, fills its sources' positions, velocities, density, pressure and
//                    volume, parent and reflection, and whether each takes part (`active`: the rule
//                    without a skin); the sources before it are filled;
//   copyAuxiliaries  after the gradient and free-surface passes, gives its sources the shifting
//                    velocity, density gradient, nu^T and nu^d: by default from their parents, or by
//                    its own rule.
// The solver sees only the filled arrays (SourceArrays), so the pair loops, the neighbour search and
// the budget do not change with the kind of source.
#pragma once

#include "caseProperties.H"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph
{

// The solver's per-source arrays, all of the sources' size.
template<int D>
struct SourceArrays
{
    using Vec = Eigen::Matrix<double, D, 1>;
    std::vector<Vec>& x;
    std::vector<Vec>& u;         // continuity and pressure velocity
    std::vector<Vec>& uViscous;  // the viscous term's (no slip: a ghost's 2 U_w - u)
    std::vector<Vec>& origin;    // where each source's mirror chain starts (hydrostatic correction)
    std::vector<double>& rho;
    std::vector<double>& p;
    std::vector<double>& V;
    std::vector<int>& parent;             // the fluid particle it copies; -1: none (a wall particle)
    std::vector<std::uint8_t>& reflect;   // bit a: mirrored across a wall normal to axis a
    std::vector<std::uint8_t>& active;    // off: planned, but not taking part this stage
    // The gradient pass's fields, filled by copyAuxiliaries.
    std::vector<Vec>& shift;
    std::vector<Vec>& gradRho;
    std::vector<double>& nuT;
    std::vector<double>& nuDelta;
};

// What a provider knows of the stage (at a build: of the build's time).
template<int D>
struct SourceStage
{
    using Vec = Eigen::Matrix<double, D, 1>;
    const Tank& tank;
    Vec offset;        // the walls' offset
    Vec wallVelocity;  // U_w
    Vec wallForce;     // g - a_w, the force per unit mass the walls feel (hydrostatic corrections)
    double rho0, c0;
    const TransportProperties& transport;  // the state equation
    double support, skin;
    bool noSlip;
    const Vec* fluidVelocity;     // the stage's state u
    const double* fluidMass;
    const double* fluidPressure;  // p = c0^2 (rho - rho0) + p_b
};

// The fluid's gradient-pass results, which images and ghosts copy.
template<int D>
struct FluidAuxiliaries
{
    using Vec = Eigen::Matrix<double, D, 1>;
    const Vec* shift;
    const Vec* gradRho;
    const double* nuT;
    const double* nuDelta;
};

// The density gradient of the hydrostatic field in the walls' frame, rho0 (g - a_w) / c0^2.
template<int D>
Eigen::Matrix<double, D, 1> hydrostaticDensityGradient(const SourceStage<D>& stage)
{
    return stage.rho0 * stage.wallForce / (stage.c0 * stage.c0);
}

template<int D>
class SourceProvider
{
public:
    using Vec = Eigen::Matrix<double, D, 1>;
    virtual ~SourceProvider() = default;

    void plan(const SourceStage<D>& stage, std::vector<Vec>& x)
    {
        begin_ = x.size();
        planSources(stage, x);
        end_ = x.size();
    }
    virtual void fill(const SourceStage<D>& stage, SourceArrays<D>& s) const = 0;
    // By default from each source's parent, mirrored across the walls it was reflected through: the
    // shifting velocity's normal component reverses, and the density field continues the hydrostatic
    // field (gradient rho0 (g - a_w) / c0^2) across the wall.
    virtual void copyAuxiliaries(const SourceStage<D>& stage, const FluidAuxiliaries<D>& fluid, SourceArrays<D>& s) const
    {
        const Vec hydrostaticGradient = hydrostaticDensityGradient(stage);
        for (std::size_t k = begin_; k < end_; ++k)
        {
            const std::size_t pk = static_cast<std::size_t>(s.parent[k]);
            Vec du = fluid.shift[pk], g = fluid.gradRho[pk];
            for (int a = 0; a < D; ++a)
            {
                if (!(s.reflect[k] & (1u << a))) continue;
                du[a] = -du[a];
                g[a] = -g[a] + 2 * hydrostaticGradient[a];
            }
            s.shift[k] = du;
            s.gradRho[k] = g;
            s.nuT[k] = fluid.nuT[pk];
            s.nuDelta[k] = fluid.nuDelta[pk];
        }
    }
    std::size_t begin() const { return begin_; }
    std::size_t end() const { return end_; }
    // Whether its sources stand for the walls: their pairs are ghost pairs (the walls' channel, the
    // `forces` function object), and they come after every provider whose sources are fluid.
    virtual bool wallSources() const = 0;

protected:
    virtual void planSources(const SourceStage<D>& stage, std::vector<Vec>& x) = 0;

    // Source g copies source k's fields (its parent, reflection and mirror origin included).
    static void copySource(SourceArrays<D>& s, std::size_t g, std::size_t k)
    {
        s.x[g] = s.x[k];
        s.u[g] = s.u[k];
        s.rho[g] = s.rho[k];
        s.p[g] = s.p[k];
        s.V[g] = s.V[k];
        s.parent[g] = s.parent[k];
        s.reflect[g] = s.reflect[k];
        s.origin[g] = s.origin[k];
    }
    std::size_t begin_ = 0, end_ = 0;
};

} // namespace sph
