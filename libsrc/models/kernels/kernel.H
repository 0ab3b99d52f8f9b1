// sloshSPH: smoothing kernels, in 2D and 3D, with support radius 2h.
//
//   wendlandC2  W = a_d (1 - q/2)^4 (2q + 1),  a_2 = 7/(4 pi h^2), a_3 = 21/(16 pi h^3)
//               (Wendland 1995; the CNR-INM group's choice, physics.md section 0)
//   cubicSpline W = s_d [1 - 3/2 q^2 + 3/4 q^3] (q < 1), s_d/4 (2 - q)^3 (1 <= q < 2),
//               s_2 = 10/(7 pi h^2), s_3 = 1/(pi h^3)  (Monaghan & Lattanzio 1985)
//
// q = r/h. gradW(x_i - x_j) = F(r) (x_i - x_j) with F = W'(r)/r <= 0, so the gradient with respect to
// x_i is antisymmetric in i, j. The kind is a run-time choice; the switch is cheap next to a pair's work.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace sph
{

class Kernel
{
public:
    enum class Kind { wendlandC2, cubicSpline };

    Kernel(Kind kind, int dimension, double h);
    // Selection by name, as the case writes it; throws std::invalid_argument listing the valid names.
    static Kind kindFromName(const std::string& name);
    static std::vector<std::string> names() { return {"wendlandC2", "cubicSpline"}; }

    Kind kind() const { return kind_; }
    int dimension() const { return dim_; }
    double h() const { return h_; }
    double supportRadius() const { return 2 * h_; }

    double W(double r) const
    {
        const double q = r * invH_;
        if (q >= 2) return 0;
        if (kind_ == Kind::wendlandC2)
        {
            const double a = 1 - 0.5 * q;
            const double a2 = a * a;
            return norm_ * a2 * a2 * (2 * q + 1);
        }
        if (q < 1) return norm_ * (1 - 1.5 * q * q + 0.75 * q * q * q);
        const double b = 2 - q;
        return norm_ * 0.25 * b * b * b;
    }

    // F(r) = (dW/dr)/r, finite at r = 0 for both kernels.
    double F(double r) const
    {
        const double q = r * invH_;
        if (q >= 2) return 0;
        if (kind_ == Kind::wendlandC2)
        {
            const double a = 1 - 0.5 * q;
            return -5 * norm_ * invH_ * invH_ * a * a * a;  // dW/dr = -5 a_d q/h (1 - q/2)^3
        }
        if (q < 1) return norm_ * invH_ * invH_ * (-3 + 2.25 * q);
        const double b = 2 - q;
        return -0.75 * norm_ * b * b * invH_ / r;
    }

    double dWdr(double r) const { return F(r) * r; }

private:
    Kind kind_;
    int dim_;
    double h_, invH_, norm_;
};

} // namespace sph
