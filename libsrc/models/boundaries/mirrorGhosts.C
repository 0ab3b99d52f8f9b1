#include "mirrorGhosts.H"

namespace sph
{

// A ghost for every source within support + skin in front of a wall, or up to a skin behind it (a
// particle may cross the wall plane before the next build; the stage's rule switches it off there).
template<int D>
void MirrorGhosts<D>::planSources(const SourceStage<D>& stage, std::vector<Vec>& x)
{
    from_.clear();
    axis_.clear();
    upper_.clear();
    const double reach = stage.support + stage.skin;
    for (int a = 0; a < D; ++a)
    {
        const std::size_t existing = x.size();
        for (int upper = 0; upper < 2; ++upper)
        {
            if (stage.tank.side(a, upper) != BoundaryType::wall) continue;
            const double w = (upper ? stage.tank.max[a] : stage.tank.min[a]) + stage.offset[a];
            for (std::size_t k = 0; k < existing; ++k)
            {
                const double d = upper ? w - x[k][a] : x[k][a] - w;
                if (d >= reach || d < -stage.skin) continue;
                from_.push_back(static_cast<int>(k));
                axis_.push_back(static_cast<std::uint8_t>(a));
                upper_.push_back(static_cast<std::uint8_t>(upper));
                x.push_back(x[k]);
                x.back()[a] = 2 * w - x[k][a];
            }
        }
    }
}

// Active where the rule without a skin would make it: its source active and within the support in
// front of the wall.
template<int D>
void MirrorGhosts<D>::fill(const SourceStage<D>& stage, SourceArrays<D>& s) const
{
    const Vec& Uw = stage.wallVelocity;
    for (std::size_t g = this->begin(); g < this->end(); ++g)
    {
        const std::size_t n = g - this->begin();
        const std::size_t k = static_cast<std::size_t>(from_[n]);
        const int a = axis_[n];
        const bool upper = upper_[n] == 1;
        const double w = (upper ? stage.tank.max[a] : stage.tank.min[a]) + stage.offset[a];
        const double d = upper ? w - s.x[k][a] : s.x[k][a] - w;
        this->copySource(s, g, k);
        s.x[g][a] = 2 * w - s.x[k][a];
        // Free slip: the normal velocity relative to the wall reverses.
        s.u[g][a] = 2 * Uw[a] - s.u[k][a];
        s.reflect[g] = static_cast<std::uint8_t>(s.reflect[k] | (1u << a));
        s.active[g] = s.active[k] && d < stage.support && d >= 0;
        ghostValues(stage, s, g);
    }
}

// The parent's pressure, corrected hydrostatically across the wall (Marrone et al. 2011); density from
// the state equation. No slip: the ghost's viscous velocity is 2 U_w - u.
template<int D>
void MirrorGhosts<D>::ghostValues(const SourceStage<D>& stage, SourceArrays<D>& s, std::size_t g)
{
    const std::size_t k = static_cast<std::size_t>(s.parent[g]);
    s.p[g] = stage.fluidPressure[k] + stage.rho0 * stage.wallForce.dot(s.x[g] - s.origin[g]);
    s.rho[g] = stage.transport.density(s.p[g]);
    s.V[g] = stage.fluidMass[k] / s.rho[g];
    s.uViscous[g] = stage.noSlip ? Vec(2 * stage.wallVelocity - stage.fluidVelocity[k]) : s.u[g];
}

template class MirrorGhosts<2>;
template class MirrorGhosts<3>;

} // namespace sph
