// The Morton (Z-order) curve of mortonOrder.H, against the bit interleaving it is defined by, and the
// permutation of a particle set (every field moved alike).
#include "mortonOrder.H"

#include <gtest/gtest.h>

namespace
{

using namespace sph;

TEST(MortonOrder, CodesInterleaveTheCellIndicesBits)
{
    // 2D: x in the even bits, y in the odd ones.
    EXPECT_EQ(mortonCode(1, 0, 0, 2), 1u);
    EXPECT_EQ(mortonCode(0, 1, 0, 2), 2u);
    EXPECT_EQ(mortonCode(2, 0, 0, 2), 4u);
    EXPECT_EQ(mortonCode(5, 3, 0, 2), 0b011011u);  // x = 101, y = 011: y2 x2 y1 x1 y0 x0 = 0 1 1 0 1 1
    // 3D: x, y, z in bits 0, 1, 2 of each triple.
    EXPECT_EQ(mortonCode(0, 0, 1, 3), 4u);
    EXPECT_EQ(mortonCode(1, 1, 1, 3), 7u);
    EXPECT_EQ(mortonCode(2, 0, 0, 3), 8u);
    EXPECT_EQ(mortonCode(3, 5, 6, 3), 0b110101011u);  // x = 011, y = 101, z = 110: z y x per bit, 110 101 011
}

TEST(MortonOrder, AFourByFourLatticeFollowsTheZCurve)
{
    // Row by row (the generator's order): index = 4 y + x. The Z curve visits the 2 x 2 blocks in turn.
    // Cells a hair under the spacing, so that no lattice point falls on a cell face by round-off.
    std::vector<vector> x;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) x.push_back(vector(0.1 * i, 0.1 * j, 0));
    const std::vector<std::size_t> expected{0, 1, 4, 5, 2, 3, 6, 7, 8, 9, 12, 13, 10, 11, 14, 15};
    EXPECT_EQ(mortonOrder(x, 0.1 * (1 - 1e-9), 2), expected);
    // Two points in one cell keep their order.
    EXPECT_EQ(mortonOrder({vector(0.05, 0, 0), vector(0.01, 0, 0)}, 0.1, 2), (std::vector<std::size_t>{0, 1}));
    EXPECT_THROW(mortonOrder(x, 0, 2), std::invalid_argument);
}

TEST(MortonOrder, PermutedMovesEveryFieldAlike)
{
    ParticleSet set("fluid");
    for (int k = 0; k < 3; ++k)
    {
        set.positions().push_back(vector(k, 0, 0));
        set.scalarField("rho").push_back(1000 + k);
        set.labelField("id").push_back(10 + k);
    }
    const ParticleSet p = permuted(set, {2, 0, 1});
    EXPECT_EQ(p.name(), "fluid");
    EXPECT_EQ(p.positions()[0], vector(2, 0, 0));
    EXPECT_EQ(p.scalarField("rho"), (std::vector<double>{1002, 1000, 1001}));
    EXPECT_EQ(p.labelField("id"), (std::vector<label>{12, 10, 11}));
    EXPECT_THROW(permuted(set, {0, 1}), std::invalid_argument);
}

} // namespace
