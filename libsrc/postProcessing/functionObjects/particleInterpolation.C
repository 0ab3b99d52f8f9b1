#include "particleInterpolation.H"

#include <algorithm>
#include <cmath>

namespace sph
{

ParticleInterpolation::ParticleInterpolation(const FlowView& view) : view_(view), support_(view.kernel().supportRadius())
{
    const std::size_t N = view.size();
    const int D = view.dimension();
    x_.resize(N);
    V_.resize(N);
    lo_ = vector::Constant(HUGE_VAL);
    vector hi = vector::Constant(-HUGE_VAL);
    for (std::size_t j = 0; j < N; ++j)
    {
        x_[j] = view.position(j);
        V_[j] = view.mass(j) / view.density(j);
        lo_ = lo_.cwiseMin(x_[j]);
        hi = hi.cwiseMax(x_[j]);
    }
    if (N == 0) return;
    for (int a = 0; a < D; ++a) n_[a] = std::max<long>(1, static_cast<long>((hi[a] - lo_[a]) / support_) + 1);
    const std::size_t nCells = static_cast<std::size_t>(n_[0] * n_[1] * n_[2]);
    std::vector<std::size_t> cellOf(N);
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t j = 0; j < N; ++j)
    {
        std::size_t c = 0;
        for (int a = D - 1; a >= 0; --a)
            c = c * static_cast<std::size_t>(n_[a]) + static_cast<std::size_t>(std::min<long>(n_[a] - 1, static_cast<long>((x_[j][a] - lo_[a]) / support_)));
        cellOf[j] = c;
        ++cellStart_[c + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    cellParticles_.resize(N);
    std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t j = 0; j < N; ++j) cellParticles_[fill[cellOf[j]]++] = j;
}

void ParticleInterpolation::forNeighbours(const vector& x, const std::function<void(std::size_t, double)>& visit) const
{
    if (x_.empty()) return;
    const int D = view_.dimension();
    std::array<long, 3> c0{0, 0, 0}, c1{0, 0, 0};
    for (int a = 0; a < D; ++a)
    {
        const double s = (x[a] - lo_[a]) / support_;
        if (s < -1 || s > static_cast<double>(n_[a]) + 1) return;  // no particle within the support
        const long c = static_cast<long>(std::floor(s));
        c0[a] = std::max<long>(0, c - 1);
        c1[a] = std::min<long>(n_[a] - 1, c + 1);
        if (c0[a] > c1[a]) return;
    }
    const double support2 = support_ * support_;
    for (long cz = c0[2]; cz <= c1[2]; ++cz)
        for (long cy = c0[1]; cy <= c1[1]; ++cy)
            for (long cx = c0[0]; cx <= c1[0]; ++cx)
            {
                const std::size_t c = static_cast<std::size_t>((cz * n_[1] + cy) * n_[0] + cx);
                for (std::size_t q = cellStart_[c]; q < cellStart_[c + 1]; ++q)
                {
                    const std::size_t j = cellParticles_[q];
                    const double r2 = (x_[j] - x).squaredNorm();
                    if (r2 < support2) visit(j, std::sqrt(r2));
                }
            }
}

double ParticleInterpolation::kernelSum(const vector& x) const
{
    double sum = 0;
    const Kernel& W = view_.kernel();
    forNeighbours(x, [&](std::size_t j, double r) { sum += W.W(r) * V_[j]; });
    return sum;
}

bool ParticleInterpolation::interpolate(const vector& x, double minSum, double& p, vector& U, double& kernelSum) const
{
    double sum = 0, ps = 0;
    vector Us = vector::Zero();
    const Kernel& W = view_.kernel();
    forNeighbours(x, [&](std::size_t j, double r) {
        const double w = W.W(r) * V_[j];
        sum += w;
        ps += w * view_.pressure(j);
        Us += w * view_.velocity(j);
    });
    kernelSum = sum;
    if (!(sum >= minSum) || sum <= 0) return false;
    p = ps / sum;
    U = Us / sum;
    return true;
}

} // namespace sph
