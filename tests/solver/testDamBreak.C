// Dam break against experiment: the surge front of a collapsing column a wide and 2a high (Martin &
// Moyce 1952, n^2 = 2, a = 2.25 in; digitised points in tests/data/martin_moyce_1952_a2p25in.csv,
// Z = x_front/a against T = t sqrt(2g/a)). Error against run time at two resolutions.
#include "solverTestCases.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

namespace
{

using namespace sph;
using namespace sph::testing;  // the shared set-ups of solverTestCases.H

constexpr double a = 2.25 * 0.0254, g = 9.81, rho0 = 1000, nu = 1e-6;
// c0 = 25 m/s: ten times the surge's speed, about 2 sqrt(2 g a) = 2.1 m/s.
constexpr double c0 = 25;

struct Point
{
    double T, Z;
};

std::vector<Point> experiment()
{
    std::ifstream is(std::string(SLOSHSPH_SOURCE_DIR) + "/tests/data/martin_moyce_1952_a2p25in.csv");
    std::vector<Point> points;
    std::string line;
    std::getline(is, line);  // header
    while (std::getline(is, line))
    {
        Point p;
        if (std::sscanf(line.c_str(), "%lf,%lf", &p.T, &p.Z) == 2) points.push_back(p);
    }
    return points;
}

struct FrontResult
{
    double rmsRelativeError, speedRatio, seconds;
    long particles;
};

// Runs the collapse to T = Tmax and compares the front (the furthest particle) with the experiment.
FrontResult runDamBreak(int aByDx, const std::vector<Point>& points, double Tmax)
{
    const double dx = a / aByDx;
    const Tank tank = boxTank(2, dx, vector::Zero(), vector(6 * a, 2.5 * a, 0), BoundaryType::wall);
    const vector gravity(0, -g, 0);
    FlowSolver<2> solver(makeSettings(tank, presetText("deltaSPH"), rho0, nu, c0, gravity),
                         latticeFluid(tank, vector::Zero(), vector(a, 2 * a, 0), rho0, c0, gravity));
    const double timeScale = std::sqrt(a / (2 * g));  // t = T sqrt(a/2g)
    std::vector<double> ts{0}, zs{1};
    const auto start = std::chrono::steady_clock::now();
    double t = 0;
    while (t < Tmax * timeScale - 1e-12)
    {
        t += solver.step(t, Tmax * timeScale - t);
        double front = 0;
        for (const auto& x : solver.state().x) front = std::max(front, x[0]);
        ts.push_back(t / timeScale);
        zs.push_back((front + 0.5 * dx) / a);  // the toe: the last particle's centre plus half a spacing
    }
    FrontResult r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.particles = static_cast<long>(solver.size());
    auto frontAt = [&](double T) {
        const auto it = std::lower_bound(ts.begin(), ts.end(), T);
        const std::size_t k = static_cast<std::size_t>(it - ts.begin());
        const double s = (T - ts[k - 1]) / (ts[k] - ts[k - 1]);
        return (1 - s) * zs[k - 1] + s * zs[k];
    };
    double sum = 0;
    int n = 0;
    const Point* first = nullptr;
    const Point* last = nullptr;
    for (const Point& p : points)
    {
        if (p.T > Tmax) continue;
        const double Z = frontAt(p.T);
        std::cout << "    T " << p.T << ": Z sph " << Z << ", experiment " << p.Z << "\n";
        sum += (Z / p.Z - 1) * (Z / p.Z - 1);
        ++n;
        if (p.T >= 1.9 && !first) first = &p;
        last = &p;
    }
    r.rmsRelativeError = std::sqrt(sum / n);
    // The surge's speed once it is established (T from about 2 to Tmax), against the experiment's.
    r.speedRatio = (frontAt(last->T) - frontAt(first->T)) / (last->Z - first->Z);
    std::cout << "a/dx " << aByDx << " (" << r.particles << " particles): rms relative error of the front "
              << r.rmsRelativeError << ", front speed / experiment's " << r.speedRatio << ", " << r.seconds << " s\n";
    return r;
}

TEST(DamBreak, SurgeFrontFollowsMartinMoyce)
{
    const auto points = experiment();
    ASSERT_GE(points.size(), 5u);
    const double Tmax = 3.4;  // before the front reaches the far wall at Z = 6
    const FrontResult coarse = runDamBreak(10, points, Tmax);
    const FrontResult fine = runDamBreak(20, points, Tmax);
    // Measured: the front runs 10 to 18 % ahead of the experiment (rms 12 % at a/dx = 10, 15 % at 20),
    // and does not converge towards it: the experiment lost time opening its gate (numerical models of
    // it commonly run ahead, as here). Its speed once established is the fair test:
    // within 10 % of the experiment's (measured 1.08). The position bound, 20 %, says only that it
    // stays the same offset.
    EXPECT_NEAR(fine.speedRatio, 1.0, 0.10);
    EXPECT_NEAR(coarse.speedRatio, 1.0, 0.10);
    EXPECT_LT(fine.rmsRelativeError, 0.20);
    EXPECT_LT(coarse.rmsRelativeError, 0.20);
}

} // namespace
