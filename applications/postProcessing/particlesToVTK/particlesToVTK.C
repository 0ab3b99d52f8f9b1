// particlesToVTK: every particle set of the selected time folders as VTK XML PolyData, for ParaView.
//
//   VTK/<set>/<set>_<index>.vtp   index = the time's position among all times of the case
//   VTK/<set>.pvd                 every time written so far, to open as one animated dataset: the
//                                 times of this run merged into the existing collection (an entry
//                                 of the same time replaced), so -latestTime adds a time; entries
//                                 whose .vtp no longer exists are dropped
//
// The time folders stay the ground truth (and the restart); these files are for viewing only.

#include "application.H"
#include "vtkParticleWriter.H"

#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace
{

// Padded so that a plain sort of the file names is also the time order.
std::string fileIndex(std::size_t index)
{
    std::ostringstream os;
    os << std::setw(4) << std::setfill('0') << index;
    return os.str();
}

int particlesToVTK(int argc, char** argv)
{
    sph::Application app("particlesToVTK",
                         "Write the particle sets of the selected time folders to VTK/<set>/<set>_<index>.vtp\n"
                         "(binary VTK XML PolyData) and a collection VTK/<set>.pvd for ParaView.",
                         true);
    if (!app.parse(argc, argv)) return 0;

    const std::vector<sph::TimeDir> allTimes = sph::listTimes(app.casePath());
    if (allTimes.empty())
    {
        throw std::runtime_error("no time folders in case " + app.casePath().string());
    }
    const std::vector<sph::TimeDir> selected = app.selectedTimes();
    if (selected.empty())
    {
        throw std::runtime_error("no time folder of case " + app.casePath().string()
                                 + " matches the time selection (-time, -latestTime, -noZero)");
    }

    // Indices come from the full list, so that a file keeps its name whichever times are selected.
    std::map<std::string, std::size_t> indexOfTime;
    for (std::size_t i = 0; i < allTimes.size(); ++i) indexOfTime[allTimes[i].name] = i;

    const fs::path vtkDir = app.casePath() / "VTK";
    std::map<std::string, std::vector<sph::VtkCollectionEntry>> collections;  // per set
    for (const sph::TimeDir& time : selected)
    {
        std::cout << "Time = " << time.name << "\n";
        const std::vector<sph::ParticleSet> sets = sph::readTimeFolder(app.casePath(), time.name);
        if (sets.empty()) std::cout << "    no particle sets\n";
        for (const sph::ParticleSet& set : sets)
        {
            const std::string fileName = set.name() + "_" + fileIndex(indexOfTime.at(time.name)) + ".vtp";
            const fs::path relative = fs::path(set.name()) / fileName;
            fs::create_directories(vtkDir / set.name());
            sph::writeParticleVtp(vtkDir / relative, set, time.value);
            collections[set.name()].push_back({time.value, relative.generic_string()});
            std::cout << "    " << set.name() << ": " << set.size() << " particles -> "
                      << (fs::path("VTK") / relative).generic_string() << "\n";
        }
    }

    std::cout << "\n";
    for (const auto& [setName, added] : collections)
    {
        const fs::path pvd = vtkDir / (setName + ".pvd");
        std::vector<sph::VtkCollectionEntry> kept;
        for (sph::VtkCollectionEntry& entry : sph::readVtkCollection(pvd))
            if (fs::exists(vtkDir / entry.file)) kept.push_back(std::move(entry));
        const std::vector<sph::VtkCollectionEntry> entries = sph::mergeVtkCollections(std::move(kept), added);
        sph::writeVtkCollection(pvd, entries);
        std::cout << "Collection VTK/" << setName << ".pvd: " << entries.size() << " time(s), " << added.size()
                  << " written now\n";
    }
    return app.end();
}

} // namespace

int main(int argc, char** argv)
{
    return sph::runMain([&] { return particlesToVTK(argc, argv); });
}
