// Tank motion laws: the closed-form velocity and displacement of each law are the integrals of its
// acceleration from rest (checked by fine quadrature), and a tabulated signal is integrated exactly.
#include "tankMotion.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{

using sph::TankMotion;

// Velocity and displacement by the composite Simpson rule on 20000 intervals: error ~ h^4 a'''' ,
// far below the 1e-9 relative tolerance used.
void expectIntegralsMatch(const TankMotion& m, double tEnd)
{
    const int n = 20000;
    const double h = tEnd / n;
    double u = 0, x = 0;
    for (int k = 0; k < n; ++k)
    {
        const double t0 = k * h, t1 = t0 + h, tm = t0 + 0.5 * h;
        const double du = h / 6 * (m.acceleration(t0) + 4 * m.acceleration(tm) + m.acceleration(t1));
        x += h / 6 * (m.velocity(t0) + 4 * m.velocity(tm) + m.velocity(t1));
        u += du;
    }
    const double scale = std::abs(m.velocity(tEnd)) + std::abs(u) + 1e-12;
    EXPECT_NEAR(m.velocity(tEnd), u, 1e-9 * scale);
    EXPECT_NEAR(m.displacement(tEnd), x, 1e-9 * (std::abs(x) + 1e-12));
    EXPECT_EQ(m.velocity(0), 0.0);
    EXPECT_EQ(m.displacement(0), 0.0);
}

TEST(TankMotion, SlowdHeaveIntegratesItsAcceleration)
{
    const TankMotion m = TankMotion::slowdHeave(6 * 9.81, -2, 2 * M_PI * 6, sph::vector::UnitY());
    EXPECT_DOUBLE_EQ(m.acceleration(0), 6 * 9.81);
    EXPECT_NEAR(m.acceleration(1.0 / 12), -6 * 9.81 * std::exp(-2.0 / 12), 1e-12);  // half a period: downward
    expectIntegralsMatch(m, 0.4);
}

TEST(TankMotion, HarmonicStartsFromRest)
{
    const TankMotion m = TankMotion::harmonic(0.01, 5.0, sph::vector::UnitX(), TankMotion::Kind::harmonicSway);
    expectIntegralsMatch(m, 2.0);
    EXPECT_NEAR(m.displacement(M_PI / 5), 0.02, 1e-15);  // X = A (1 - cos wt): 2A at wt = pi
}

TEST(TankMotion, TabulatedIsIntegratedExactlyAndRefusesTimesOutsideItsTable)
{
    const auto dir = std::filesystem::temp_directory_path() / "sloshSPH_testTankMotion";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "a.dat") << "# t a\n0 0\n0.1 2\n0.3 -1   # a comment\n0.5 0\n";
    const sph::Dictionary d = sph::Dictionary::parse("type tabulated; file \"a.dat\";", (dir / "motionProperties").string());
    const TankMotion m = TankMotion::read(d, sph::vector(0, -9.81, 0), dir);
    EXPECT_EQ(m.direction(), sph::vector::UnitY());  // heave: against gravity
    EXPECT_DOUBLE_EQ(m.acceleration(0.05), 1.0);
    // Piecewise-linear a: the velocity is piecewise quadratic and Simpson is exact for it.
    expectIntegralsMatch(m, 0.5);
    EXPECT_NEAR(m.velocity(0.1), 0.1, 1e-15);  // the triangle's area
    EXPECT_THROW(m.acceleration(0.6), std::runtime_error);
    std::filesystem::remove_all(dir);
}

} // namespace
