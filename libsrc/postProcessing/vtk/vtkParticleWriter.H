// sloshSPH: particle sets as VTK XML PolyData (.vtp), and the ParaView collections (.pvd) that
// animate them.
//
//   .vtp  positions as points, one vertex cell per particle, every scalar, vector and label field
//         as point data (vectors: 3-component double arrays; labels: 64-bit integers), the time in
//         FieldData as "TimeValue". Binary: appended raw (not base64), header UInt64, no
//         compression, little endian.
//   .pvd  <VTKFile type="Collection"> with one <DataSet timestep=".." group="" part="0" file=".."/>
//         per time.
//
// Both are written to a temporary name and renamed, so a reader never sees a half-written file.
// No VTK header is included here: only this library's sources depend on VTK.
#pragma once

#include "particleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

// Write `set` at time `time` to `file` (the folder must exist). The "positions" field becomes the
// points and is not repeated as point data. Throws std::runtime_error when the set has no positions,
// when its fields differ in length, or when VTK cannot write the file.
void writeParticleVtp(const std::filesystem::path& file, const ParticleSet& set, double time);

struct VtkCollectionEntry
{
    double time = 0;
    std::string file;  // as the .pvd should name it, normally relative to the .pvd's folder
};

// Write a .pvd listing `entries` in the given order. Throws std::runtime_error when it cannot.
void writeVtkCollection(const std::filesystem::path& file, const std::vector<VtkCollectionEntry>& entries);

// The <DataSet> entries of a .pvd as written above (empty when the file does not exist). A file that
// is not such a collection is an error naming the file, the line, the attribute and what was expected.
std::vector<VtkCollectionEntry> readVtkCollection(const std::filesystem::path& file);

// `existing` with `added` merged in by time: an added entry replaces one of the same time (relative
// tolerance 1e-12: both come from the same folder names), the result sorted by time. So a run over
// some times (-latestTime) adds to the collection of earlier runs instead of replacing it.
std::vector<VtkCollectionEntry> mergeVtkCollections(std::vector<VtkCollectionEntry> existing,
                                                    const std::vector<VtkCollectionEntry>& added);

} // namespace sph
