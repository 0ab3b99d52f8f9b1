#include "fixedWallParticles.H"

namespace sph
{

template<int D>
void FixedWallParticles<D>::planSources(const SourceStage<D>& stage, std::vector<Vec>& x)
{
    for (const Vec& w : positions_) x.push_back(w + stage.offset);
}

namespace
{
// The axes across whose wall planes of the box a wall particle lies (in the tank's frame): the sides
// its force on the fluid is booked on (FlowSolver::recordWallPair, the `forces` patches). A shaped
// tank's section has no sides, so there only the z ends count.
template<int D>
std::uint8_t wallAxes(const Tank& tank, const Eigen::Matrix<double, D, 1>& x)
{
    std::uint8_t axes = 0;
    for (int a = tank.shape.type == TankShape::Type::box ? 0 : 2; a < D; ++a)
        if ((x[a] < tank.min[a] && tank.side(a, false) == BoundaryType::wall) ||
            (x[a] > tank.max[a] && tank.side(a, true) == BoundaryType::wall))
            axes = static_cast<std::uint8_t>(axes | (1u << a));
    return axes;
}
} // namespace

// Where the tank is now; the continuity velocity is the wall's own (Adami et al. 2012). Pressure and
// the viscous velocity are extrapolated from the fluid after the neighbour search.
template<int D>
void FixedWallParticles<D>::fill(const SourceStage<D>& stage, SourceArrays<D>& s) const
{
    for (std::size_t w = 0; w < positions_.size(); ++w)
    {
        const std::size_t g = this->begin() + w;
        s.x[g] = positions_[w] + stage.offset;
        s.u[g] = stage.wallVelocity;
        s.uViscous[g] = stage.wallVelocity;
        s.rho[g] = stage.rho0;
        s.p[g] = stage.transport.pBackground;
        s.V[g] = volume_;
        s.parent[g] = -1;
        s.reflect[g] = wallAxes(stage.tank, positions_[w]);
        s.active[g] = 1;
        s.origin[g] = s.x[g];
    }
}

// A wall particle does not shift, its density field is the hydrostatic one, and it carries no eddy
// viscosity or diffusivity (their harmonic means vanish at the wall).
template<int D>
void FixedWallParticles<D>::copyAuxiliaries(const SourceStage<D>& stage, const FluidAuxiliaries<D>&, SourceArrays<D>& s) const
{
    const Vec hydrostaticGradient = hydrostaticDensityGradient(stage);
    for (std::size_t k = this->begin(); k < this->end(); ++k)
    {
        s.shift[k] = Vec::Zero();
        s.gradRho[k] = hydrostaticGradient;
        s.nuT[k] = 0;
        s.nuDelta[k] = 0;
    }
}

template class FixedWallParticles<2>;
template class FixedWallParticles<3>;

} // namespace sph
