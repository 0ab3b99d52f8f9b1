// sloshSPH: system/decomposeParDict and the partition of a case's particles into subdomains, for
// sphDecompose, sphReconstruct and (later) sphFlow -parallel.
//
//   numberOfSubdomains 4;
//   method simple;          // simple | hierarchical | bisection (scotch is read as bisection, with a warning)
//   simpleCoeffs { n (2 2 1); }                  // also spelt coeffs { } or simple { } (OpenFOAM-dev)
//   hierarchicalCoeffs { n (2 2 1); order xyz; }
//   maxImbalance 1.2;       // sphFlow -parallel: re-decompose above this max/mean particles per subdomain
//
// Every method cuts space with planes normal to the axes, so that a subdomain is a box (sides at
// infinity where no cut bounds it) and a particle that moves is assigned by its position alone:
//   simple        OpenFOAM's: n (nx ny nz) slabs per axis, each axis's planes at the quantiles of all
//                 particles' coordinates (equal counts per slab of one axis, not per subdomain);
//   hierarchical  OpenFOAM's: the same slabs, but cut one axis after the other (order), each slab's
//                 planes at the quantiles of its own particles: balanced counts with n given;
//   bisection     recursive coordinate bisection: the longest side of the particles' bounding box cut
//                 at the quantile that splits the subdomains in two halves (P = floor(P/2) + ceil(P/2)),
//                 recursively; balanced counts for any numberOfSubdomains, no n to give. OpenFOAM has no
//                 such method by name; its scotch (a graph partitioner of meshes, where particles have
//                 none) is what its users pick for "balanced, automatic", so `scotch` selects it too.
// A plane lies midway between two distinct coordinates (particles on a lattice share them), at the gap
// nearest to the exact quantile: counts are balanced to within one lattice row per cut.
#pragma once

#include "particleSet.H"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

enum class DecompositionMethod { simple, hierarchical, bisection };

struct DecomposeParDict
{
    int numberOfSubdomains = 1;
    DecompositionMethod method = DecompositionMethod::simple;
    std::array<int, 3> n{{1, 1, 1}};       // simple, hierarchical: subdomains along x, y, z
    std::array<int, 3> order{{0, 1, 2}};   // hierarchical: the axes in the order they are cut
    // sphFlow -parallel re-decomposes when the largest subdomain holds more than this over the mean
    double maxImbalance = 1.2;
    std::filesystem::path file;
};

const char* methodName(DecompositionMethod method);

// Reads and checks `file` (system/decomposeParDict): IOError naming the file, line and keyword for a
// missing or bad entry, n's product other than numberOfSubdomains, n > 1 along z in a 2D case
// (`dimension` 2), an unknown keyword.
DecomposeParDict readDecomposeParDict(const std::filesystem::path& file, int dimension);

// An axis-aligned box [min, max) in every direction; +-HUGE_VAL where no plane bounds it.
struct SubdomainBox
{
    vector min, max;
    bool contains(const vector& p) const
    {
        return (p.array() >= min.array()).all() && (p.array() < max.array()).all();
    }
};

class Decomposition
{
public:
    // The planes of `dict`'s method, placed from `points` (the positions of every set together).
    Decomposition(const DecomposeParDict& dict, const std::vector<vector>& points);

    int size() const { return static_cast<int>(boxes_.size()); }
    // The subdomain of a position: the box that contains it (every position is in exactly one).
    int subdomain(const vector& p) const;
    std::vector<int> assign(const std::vector<vector>& points) const;
    // The box of each subdomain, in subdomain order.
    const std::vector<SubdomainBox>& boxes() const { return boxes_; }

private:
    // A node cuts along `axis` at the increasing `cuts`: child k holds cuts[k-1] <= x < cuts[k].
    // A child >= 0 is a node's index; a child < 0 is the subdomain -child - 1.
    struct Node
    {
        int axis = 0;
        std::vector<double> cuts;
        std::vector<int> children;
    };
    std::vector<Node> nodes_;
    int root_ = -1;  // a node, or (numberOfSubdomains 1) the subdomain 0 as -1
    std::vector<SubdomainBox> boxes_;

    int addNode(int axis, std::vector<double> cuts);
    void buildGrid(const DecomposeParDict& dict, const std::vector<vector>& points, std::vector<std::size_t> subset,
                   int level, int subdomain, int parent, int childSlot);
    void buildBisection(const std::vector<vector>& points, std::vector<std::size_t> subset, int first, int count,
                        int parent, int childSlot);
    void setChild(int parent, int childSlot, int child);
    void setBoxes(int child, SubdomainBox box);
};

// max over subdomains of the count, over the mean count (1 is perfect balance).
double imbalance(const std::vector<int>& owners, int nSubdomains);

// For each subdomain, the particles of the others within `width` of its box (Euclidean distance to
// the box, that distance included): the halo a parallel run copies to it, for a halo `width` of the
// interaction range plus the neighbour lists' skin.
std::vector<long> haloCounts(const Decomposition& decomposition, const std::vector<vector>& points,
                             const std::vector<int>& owners, double width);

// The particles of `set` whose owner is k, for every k in [0, nSubdomains), in their order in `set`;
// every field is split (an empty part keeps every field, of length 0).
std::vector<ParticleSet> splitParticleSet(const ParticleSet& set, const std::vector<int>& owners, int nSubdomains);

// The parts concatenated and ordered by the label field "id". IOError naming `where` (a time folder)
// when a part lacks "id", when the parts hold different fields, or when two particles share an id.
ParticleSet mergeById(const std::vector<ParticleSet>& parts, const std::string& where);

// Writes each field of `set` into `dir` with the options its file in `like` was written with (format,
// compression, FoamFile location) and `precision` for ascii (a file does not record it): the bytes a
// writer with those options writes.
void writeParticleSetLike(const std::filesystem::path& dir, const ParticleSet& set, const std::filesystem::path& like,
                          int precision);

// The processor<N> folders of a case, by N: throws IOError when the numbers are not 0 to K-1.
std::vector<std::filesystem::path> processorDirs(const std::filesystem::path& caseDir);

// Copies every file under `from` (recursively, byte for byte, fsync'ed) into `to`, which is created.
void copyFolderDurably(const std::filesystem::path& from, const std::filesystem::path& to);

// processor<N>/constant/decomposition: the method, this subdomain's number and every subdomain's box,
// for a parallel run to know where the particles that leave its box go.
void writeDecompositionFile(const std::filesystem::path& file, const DecomposeParDict& dict,
                            const Decomposition& decomposition, int subdomain);

} // namespace sph
