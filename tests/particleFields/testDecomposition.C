// system/decomposeParDict and the decomposition methods: counts per subdomain against the exact ones
// of lattices and of point sets built for it, the boxes tiling space, the split and the merge by id.
#include "decomposition.H"
#include "dictionary.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

class DecomposeParDictTest : public ::testing::Test
{
protected:
    fs::path file_ = fs::temp_directory_path() / ("sloshSPH-decomposeParDict-" + std::to_string(::getpid()));
    void TearDown() override { fs::remove(file_); }

    DecomposeParDict read(const std::string& body, int dimension = 3)
    {
        std::ofstream(file_) << "FoamFile { format ascii; class dictionary; object decomposeParDict; }\n" << body;
        return readDecomposeParDict(file_, dimension);
    }
    // The IOError's text for `body` (empty when none is thrown).
    std::string error(const std::string& body, int dimension = 3)
    {
        try { read(body, dimension); }
        catch (const IOError& e) { return e.what(); }
        return "";
    }
};

std::vector<long> countsOf(const Decomposition& d, const std::vector<vector>& points)
{
    std::vector<long> c(static_cast<std::size_t>(d.size()), 0);
    for (int k : d.assign(points)) ++c[static_cast<std::size_t>(k)];
    return c;
}

// nx x ny (x nz) lattice points at unit spacing from the origin.
std::vector<vector> lattice(int nx, int ny, int nz = 1)
{
    std::vector<vector> p;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) p.emplace_back(i, j, k);
    return p;
}

DecomposeParDict grid(DecompositionMethod m, int nx, int ny, int nz)
{
    DecomposeParDict d;
    d.method = m;
    d.n = {{nx, ny, nz}};
    d.numberOfSubdomains = nx * ny * nz;
    return d;
}

DecomposeParDict bisection(int n)
{
    DecomposeParDict d;
    d.method = DecompositionMethod::bisection;
    d.numberOfSubdomains = n;
    return d;
}

} // namespace

TEST_F(DecomposeParDictTest, ReadsOpenFoamSpellings)
{
    auto d = read("numberOfSubdomains 4; method simple; simpleCoeffs { n (2 2 1); delta 0.001; }\n"
                  "hierarchicalCoeffs { n (1 1 4); order xyz; } scotchCoeffs { } distributed no; roots ( );\n");
    EXPECT_EQ(d.method, DecompositionMethod::simple);
    EXPECT_EQ(d.n, (std::array<int, 3>{{2, 2, 1}}));
    d = read("numberOfSubdomains 6; method hierarchical; coeffs { n (3 2 1); order yxz; }\n");  // OpenFOAM.com
    EXPECT_EQ(d.method, DecompositionMethod::hierarchical);
    EXPECT_EQ(d.order, (std::array<int, 3>{{1, 0, 2}}));
    d = read("numberOfSubdomains 2; method simple; simple { n (2 1 1); }\n");  // OpenFOAM-dev
    EXPECT_EQ(d.n, (std::array<int, 3>{{2, 1, 1}}));
    d = read("numberOfSubdomains 5; method bisection;\n");
    EXPECT_EQ(d.method, DecompositionMethod::bisection);
    EXPECT_EQ(d.numberOfSubdomains, 5);
    d = read("numberOfSubdomains 5; method scotch;\n");  // what OpenFOAM users write for "balanced"
    EXPECT_EQ(d.method, DecompositionMethod::bisection);
    EXPECT_EQ(d.maxImbalance, 1.2);  // sphFlow -parallel's default (doc/parallel.md)
    EXPECT_EQ(read("numberOfSubdomains 2; method bisection; maxImbalance 1.5;\n").maxImbalance, 1.5);
}

TEST_F(DecomposeParDictTest, BadInputNamesFileLineAndKeyword)
{
    const std::string product = error("numberOfSubdomains 4;\nmethod simple;\nsimpleCoeffs\n{\n    n (2 3 1);\n}\n");
    EXPECT_NE(product.find("makes 6 subdomains"), std::string::npos) << product;
    EXPECT_NE(product.find("numberOfSubdomains 4"), std::string::npos) << product;
    EXPECT_NE(product.find(file_.string() + " at line 6, keyword 'n'"), std::string::npos) << product;  // the header is line 1

    const std::string z = error("numberOfSubdomains 2; method simple; simpleCoeffs { n (1 1 2); }\n", 2);
    EXPECT_NE(z.find("expected nz = 1"), std::string::npos) << z;

    const std::string missing = error("numberOfSubdomains 2;\nmethod hierarchical;\n");
    EXPECT_NE(missing.find("keyword 'hierarchicalCoeffs'"), std::string::npos) << missing;
    EXPECT_NE(missing.find("line 3"), std::string::npos) << missing;

    const std::string method = error("numberOfSubdomains 2; method metis;\n");
    EXPECT_NE(method.find("bisection"), std::string::npos) << method;  // the valid methods are listed
    EXPECT_NE(method.find("keyword 'method'"), std::string::npos) << method;

    EXPECT_NE(error("numberOfSubdomains 0; method bisection;\n").find("keyword 'numberOfSubdomains'"), std::string::npos);
    EXPECT_NE(error("numberOfSubdomains 2; method simple; simpleCoeffs { n (2 1.5 1); }\n").find("three positive integers"),
              std::string::npos);
    EXPECT_NE(error("numberOfSubdomains 2; method simple; simpleCoeffs { n (2 1); }\n").find("keyword 'n'"), std::string::npos);
    EXPECT_NE(error("numberOfSubdomains 2; method hierarchical; hierarchicalCoeffs { n (2 1 1); order xxz; }\n").find("keyword 'order'"),
              std::string::npos);
    EXPECT_NE(error("numberOfSubdomains 2; method bisection; distributed yes;\n").find("keyword 'distributed'"), std::string::npos);
    // A misspelled keyword is an error, never a silent default (here inside the coefficients).
    const std::string typo = error("numberOfSubdomains 2; method simple; simpleCoeffs { n (2 1 1); ordr xyz; }\n");
    EXPECT_NE(typo.find("ordr"), std::string::npos) << typo;
    const std::string twice = error("numberOfSubdomains 2; method simple; coeffs { n (2 1 1); } simpleCoeffs { n (2 1 1); }\n");
    EXPECT_NE(twice.find("both as"), std::string::npos) << twice;
    EXPECT_NE(error("numberOfSubdomain 2; method bisection;\n").find("numberOfSubdomain"), std::string::npos);
    // The largest over the mean is never below 1: 0.8 would re-decompose at every chance.
    const std::string imbalance = error("numberOfSubdomains 2; method bisection;\nmaxImbalance 0.8;\n");
    EXPECT_NE(imbalance.find(file_.string() + " at line 3, keyword 'maxImbalance'"), std::string::npos) << imbalance;
}

// A 40 x 20 lattice cut (2 2 1): every plane falls in a gap of the lattice, so the counts are exact
// (200 each), and the numbering is OpenFOAM's (x fastest).
TEST(Decomposition, SimpleSplitsALatticeExactlyAndNumbersXFastest)
{
    const auto p = lattice(40, 20);
    const Decomposition d(grid(DecompositionMethod::simple, 2, 2, 1), p);
    EXPECT_EQ(countsOf(d, p), (std::vector<long>{200, 200, 200, 200}));
    EXPECT_EQ(d.subdomain(vector(0, 0, 0)), 0);
    EXPECT_EQ(d.subdomain(vector(39, 0, 0)), 1);
    EXPECT_EQ(d.subdomain(vector(0, 19, 0)), 2);
    EXPECT_EQ(d.subdomain(vector(39, 19, 0)), 3);
    EXPECT_DOUBLE_EQ(d.boxes()[0].max[0], 19.5);  // midway between the 20th and 21st column
}

// Left half of the particles low, right half high: simple's y plane is the median of all particles
// (OpenFOAM's simple), so two subdomains hold everything (imbalance exactly 2); hierarchical places
// each slab's plane at that slab's median: exactly 1.
TEST(Decomposition, HierarchicalBalancesWhereSimpleCannot)
{
    std::vector<vector> p;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
        {
            p.emplace_back(i, j, 0);           // x < 10: y in [0, 10)
            p.emplace_back(10 + i, 10 + j, 0);  // x >= 10: y in [10, 20)
        }
    const Decomposition simple(grid(DecompositionMethod::simple, 2, 2, 1), p);
    EXPECT_EQ(countsOf(simple, p), (std::vector<long>{100, 0, 0, 100}));
    EXPECT_DOUBLE_EQ(imbalance(simple.assign(p), 4), 2.0);
    const Decomposition hierarchical(grid(DecompositionMethod::hierarchical, 2, 2, 1), p);
    EXPECT_EQ(countsOf(hierarchical, p), (std::vector<long>{50, 50, 50, 50}));
    EXPECT_DOUBLE_EQ(imbalance(hierarchical.assign(p), 4), 1.0);
}

// 7000 random points (distinct coordinates): 7 = 3 + 4, 3 = 1 + 2, 4 = 2 + 2, ... every quantile is a
// whole number of points, so every subdomain holds exactly 1000.
TEST(Decomposition, BisectionBalancesAnyNumberOfSubdomainsExactly)
{
    std::mt19937_64 random(12);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<vector> p;
    for (int i = 0; i < 7000; ++i) p.emplace_back(4 * u(random), u(random), 2 * u(random));
    const Decomposition d(bisection(7), p);
    EXPECT_EQ(countsOf(d, p), std::vector<long>(7, 1000));
    // 3D: the first cut is along x, the longest side.
    EXPECT_LT(d.boxes()[0].max[0], 4.0);
    EXPECT_EQ(d.boxes()[0].min[0], -HUGE_VAL);
}

// A 2D lattice 30 x 10 into 3: x is the longest side (29 against 9); the planes at 10 and 20 columns
// fall in gaps, so 100 each; the z extent is 0 and is never cut.
TEST(Decomposition, BisectionNeverCutsTheAbsentAxisOf2D)
{
    const auto p = lattice(30, 10);
    const Decomposition d(bisection(3), p);
    EXPECT_EQ(countsOf(d, p), (std::vector<long>{100, 100, 100}));
    for (const auto& b : d.boxes())
    {
        EXPECT_EQ(b.min[2], -HUGE_VAL);
        EXPECT_EQ(b.max[2], HUGE_VAL);
    }
}

// Three columns of ten particles into two: the median (15) lies inside the middle column, whose
// particles share x; the plane goes to the nearest gap (10, the lower on the tie with 20), so the counts
// are 10 and 20 (within one lattice column of the quantile, as decomposition.H states).
TEST(Decomposition, APlaneNeverSplitsParticlesOfOneCoordinate)
{
    const auto p = lattice(3, 10);
    DecomposeParDict d = grid(DecompositionMethod::simple, 2, 1, 1);
    EXPECT_EQ(countsOf(Decomposition(d, p), p), (std::vector<long>{10, 20}));
}

// Every point lies in exactly one box, the box of its subdomain, far outside the particles too: the
// boxes tile space.
TEST(Decomposition, TheBoxesTileSpace)
{
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<vector> p;
    for (int i = 0; i < 500; ++i) p.emplace_back(u(random), 3 * u(random), u(random));
    for (const auto& dict : {bisection(5), grid(DecompositionMethod::simple, 2, 3, 2), grid(DecompositionMethod::hierarchical, 3, 1, 2)})
    {
        const Decomposition d(dict, p);
        std::vector<vector> probes = p;
        for (int i = 0; i < 500; ++i) probes.emplace_back(1e6 * (u(random) - 0.5), 1e6 * (u(random) - 0.5), 1e6 * (u(random) - 0.5));
        for (const auto& x : probes)
        {
            int inside = 0;
            for (const auto& b : d.boxes()) inside += b.contains(x);
            ASSERT_EQ(inside, 1) << "at (" << x.transpose() << ") with method " << methodName(dict.method);
            ASSERT_TRUE(d.boxes()[static_cast<std::size_t>(d.subdomain(x))].contains(x));
        }
    }
}

// Ten particles on a line at x = 0 ... 9 in two subdomains (plane at 4.5): within 1.5 of the lower box
// are x = 5 (0.5 away) and 6 (1.5, the width itself included), and x = 3, 4 of the upper: 2 each.
TEST(Decomposition, HaloCountsTheOthersParticlesWithinTheWidth)
{
    const auto p = lattice(10, 1);
    const Decomposition d(bisection(2), p);
    EXPECT_EQ(haloCounts(d, p, d.assign(p), 1.5), (std::vector<long>{2, 2}));
    EXPECT_EQ(haloCounts(d, p, d.assign(p), 0.4), (std::vector<long>{0, 0}));
}

TEST(Decomposition, OneSubdomainHoldsEverything)
{
    const auto p = lattice(5, 5);
    const Decomposition d(bisection(1), p);
    EXPECT_EQ(countsOf(d, p), (std::vector<long>{25}));
    EXPECT_EQ(d.subdomain(vector(1e9, -1e9, 0)), 0);
}

namespace
{
ParticleSet numbered(int n)
{
    ParticleSet s("fluid");
    for (int i = 0; i < n; ++i)
    {
        s.positions().emplace_back(i, 0, 0);
        s.scalarField("rho").push_back(1000 + i);
        s.labelField("id").push_back(i);
    }
    return s;
}
} // namespace

// Split by owners and merged back in another order of the parts: the original, ordered by id.
TEST(Decomposition, MergeByIdUndoesASplit)
{
    const ParticleSet s = numbered(10);
    const std::vector<int> owners{2, 0, 1, 2, 0, 0, 1, 2, 2, 1};
    auto parts = splitParticleSet(s, owners, 4);
    ASSERT_EQ(parts.size(), 4u);
    EXPECT_EQ(parts[0].labelField("id"), (std::vector<label>{1, 4, 5}));
    EXPECT_EQ(parts[3].size(), 0u);
    EXPECT_TRUE(parts[3].hasScalar("rho"));  // an empty part keeps the fields
    std::swap(parts[0], parts[2]);
    EXPECT_EQ(mergeById(parts, "t"), s);
}

TEST(Decomposition, MergeByIdRefusesWhatCannotBeOrdered)
{
    auto message = [](const std::vector<ParticleSet>& parts) {
        try { mergeById(parts, "processor*/0.1/fluid"); }
        catch (const IOError& e) { return std::string(e.what()); }
        return std::string();
    };
    std::vector<ParticleSet> twice{numbered(3), numbered(2)};
    EXPECT_NE(message(twice).find("id 0 is held by two particles"), std::string::npos) << message(twice);
    ParticleSet noId("fluid");
    noId.scalarField("rho") = {1};
    EXPECT_NE(message({noId}).find("has no field id"), std::string::npos);
    ParticleSet other = numbered(2);
    other.scalarField("p") = {0, 0};
    EXPECT_NE(message({numbered(2), other}).find("expected the same fields"), std::string::npos) << message({numbered(2), other});
}
