// sloshSPH tests: a small 2D case made with blockParticles, and a snapshot of a folder's files.
#pragma once

#include "programRunner.H"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace sph::testing
{

inline void writeDictionary(const std::filesystem::path& p, const std::string& text)
{
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << "FoamFile { version 2.0; format ascii; class dictionary; object " << p.filename().string()
                     << "; }\n" << text;
}

// 2D, 200 particles at rest at dx = 4 mm in an 80 mm box, deltaALESPH (h = 2 dx), c0 = 10 m/s,
// nu = 1e-6; `controlDict` is the body of system/controlDict; `water` more of the water region's
// entries (a meniscus sets it moving), `schemes` another system/sphSchemes. In the system temporary
// folder, named after `name` and the process.
inline std::filesystem::path makeSmallCase(const std::string& name, const std::string& controlDict,
                                           const std::string& water = "",
                                           const std::string& schemes = "#includeEtc \"caseDicts/sphSchemes/deltaALESPH\"\n"
                                                                        "particleShifting { Uref 0.6; }\n")
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sloshSPH_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    writeDictionary(dir / "system/blockParticlesDict",
                    "dimension 2; dx 0.004;\n"
                    "tank { min (0 0 0); max (0.08 0.08 0); boundary { xMin wall; xMax wall; yMin wall; yMax wall; } }\n"
                    "regions { water { type box; min (0 0 0); max (0.08 0.04 0); " + water + "} }\n");
    writeDictionary(dir / "constant/transportProperties", "rho0 1000; nu 1e-6; c0 10;\n");
    writeDictionary(dir / "constant/g", "value (0 -9.81 0);\n");
    writeDictionary(dir / "system/sphSchemes", schemes);
    writeDictionary(dir / "system/controlDict", controlDict);
    EXPECT_EQ(runLogged(std::string(SLOSHSPH_BIN_DIR) + "/blockParticles -case " + dir.string(), dir / "log.blockParticles"), 0);
    fs::remove(dir / "log.blockParticles");
    return dir;
}

// Every file under `dir` with its bytes, to compare a folder before and after.
inline std::map<std::string, std::string> folderContents(const std::filesystem::path& dir)
{
    std::map<std::string, std::string> contents;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file()) contents[std::filesystem::relative(e.path(), dir).string()] = readFile(e.path());
    return contents;
}

} // namespace sph::testing
