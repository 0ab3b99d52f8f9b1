#include "kernel.H"

#include <stdexcept>

namespace sph
{

Kernel::Kernel(Kind kind, int dimension, double h) : kind_(kind), dim_(dimension), h_(h), invH_(1 / h)
{
    if (dimension != 2 && dimension != 3) throw std::invalid_argument("kernel dimension must be 2 or 3");
    if (!(h > 0)) throw std::invalid_argument("kernel smoothing length must be positive");
    const double pi = M_PI;
    if (kind == Kind::wendlandC2) norm_ = dimension == 2 ? 7 / (4 * pi * h * h) : 21 / (16 * pi * h * h * h);
    else norm_ = dimension == 2 ? 10 / (7 * pi * h * h) : 1 / (pi * h * h * h);
}

Kernel::Kind Kernel::kindFromName(const std::string& name)
{
    if (name == "wendlandC2") return Kind::wendlandC2;
    if (name == "cubicSpline") return Kind::cubicSpline;
    throw std::invalid_argument("unknown kernel '" + name + "'. Valid kernels are: (wendlandC2 cubicSpline)");
}

} // namespace sph
