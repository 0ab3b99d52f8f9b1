// Kernels: normalisation, derivative and gradient consistency, in 2D and 3D.
#include "kernel.H"

#include <gtest/gtest.h>

#include <Eigen/Core>

using sph::Kernel;

namespace
{

struct KernelCase
{
    Kernel::Kind kind;
    int dim;
};

class KernelTest : public ::testing::TestWithParam<KernelCase>
{
};

// Integral of W over its support by the midpoint rule on a fine lattice (spacing h/40).
double integrate(const Kernel& k, int dim, double spacing)
{
    const int n = static_cast<int>(std::ceil(k.supportRadius() / spacing));
    double sum = 0;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int l = (dim == 3 ? -n : 0); l <= (dim == 3 ? n : 0); ++l)
            {
                const double r = spacing * std::sqrt(double(i * i + j * j + l * l));
                sum += k.W(r);
            }
    return sum * std::pow(spacing, dim);
}

TEST_P(KernelTest, IntegratesToOne)
{
    const auto c = GetParam();
    const Kernel k(c.kind, c.dim, 0.7);
    // Lattice quadrature of a C2 function with spacing h/20: error far below 1e-4.
    EXPECT_NEAR(integrate(k, c.dim, 0.7 / 20), 1.0, 1e-4);
}

TEST_P(KernelTest, DerivativeMatchesFiniteDifference)
{
    const auto c = GetParam();
    const Kernel k(c.kind, c.dim, 1.3);
    for (double r = 0.05; r < 2.6; r += 0.1)
    {
        const double e = 1e-6;
        const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
        // Central difference error ~ e^2 W''' ~ 1e-12; 1e-7 relative leaves room for round-off.
        EXPECT_NEAR(k.dWdr(r), fd, 1e-7 * std::abs(k.W(0)) + 1e-9) << "r = " << r;
    }
    EXPECT_LE(k.F(0.0), 0.0);
    EXPECT_TRUE(std::isfinite(k.F(0.0)));
    EXPECT_EQ(k.W(2.6), 0.0);
    EXPECT_EQ(k.F(2.6), 0.0);
}

// On a regular lattice of spacing dx with h = 2 dx, sum_j (x_j - x_i) (x) gradW_ij V_j = I and
// sum_j gradW_ij V_j = 0 (first-order consistency of the kernel gradient).
TEST_P(KernelTest, GradientConsistencyOnLattice)
{
    const auto c = GetParam();
    const double dx = 0.01;
    const Kernel k(c.kind, c.dim, 2 * dx);
    const int n = 5;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double V = std::pow(dx, c.dim);
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int l = (c.dim == 3 ? -n : 0); l <= (c.dim == 3 ? n : 0); ++l)
            {
                const Eigen::Vector3d xji(i * dx, j * dx, l * dx);
                const double r = xji.norm();
                if (r == 0) continue;
                const Eigen::Vector3d gradW = k.F(r) * (-xji);  // gradient with respect to x_i
                M += xji * gradW.transpose() * V;
                g += gradW * V;
            }
    // sum (x_j - x_i) (x) grad_i W V = identity for a full support; the lattice sum converges to
    // it to within 1 % at h/dx = 2 for both kernels (the known discretisation error of that ratio).
    for (int a = 0; a < c.dim; ++a)
        for (int b = 0; b < c.dim; ++b) EXPECT_NEAR(M(a, b), a == b ? 1.0 : 0.0, 1e-2) << a << b;
    // Symmetric lattice: the gradient sum cancels to round-off.
    EXPECT_NEAR(g.norm(), 0.0, 1e-9 / dx);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Values(KernelCase{Kernel::Kind::wendlandC2, 2}, KernelCase{Kernel::Kind::wendlandC2, 3},
                                           KernelCase{Kernel::Kind::cubicSpline, 2},
                                           KernelCase{Kernel::Kind::cubicSpline, 3}),
                         [](const auto& info) {
                             return std::string(info.param.kind == Kernel::Kind::wendlandC2 ? "wendlandC2" : "cubicSpline")
                                    + std::to_string(info.param.dim) + "D";
                         });

TEST(Kernel, UnknownNameListsValidKernels)
{
    try
    {
        Kernel::kindFromName("wendland");
        FAIL() << "expected an error";
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_NE(std::string(e.what()).find("wendlandC2 cubicSpline"), std::string::npos);
    }
}

} // namespace
