// writeCompression on, as a user runs a case with it: sphFlow writes every field file gzipped
// (U.gz, ...), a restart from the compressed folders is bit-exact with an uncompressed run in binary,
// and particlesToVTK and sphPostProcess read the compressed folders.
#include "smallCase.H"
#include "dictionary.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::testing::makeSmallCase;
using sph::testing::readFile;
using sph::testing::runLogged;
using sph::testing::writeDictionary;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;

std::string controlDict(double endTime, const std::string& compression)
{
    return "startFrom latestTime; endTime " + std::to_string(endTime) +
           "; deltaT 1e-4; writeControl adjustableRunTime; writeInterval 0.002; writeFormat binary;"
           " writePrecision 17; writeCompression " + compression + ";\nfunctions { energy { type energy; } }\n";
}

} // namespace

TEST(WriteCompression, RestartFromCompressedFoldersIsBitExactAndPostProcessorsReadThem)
{
    const fs::path plain = makeSmallCase("testWriteCompression_plain", controlDict(0.004, "off"));
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + plain.string(), plain / "log.sphFlow"), 0) << readFile(plain / "log.sphFlow");

    const fs::path gz = makeSmallCase("testWriteCompression_gz", controlDict(0.002, "on"));
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + gz.string(), gz / "log.sphFlow"), 0) << readFile(gz / "log.sphFlow");
    EXPECT_TRUE(fs::is_regular_file(gz / "0.002/fluid/U.gz"));
    EXPECT_FALSE(fs::exists(gz / "0.002/fluid/U"));
    writeDictionary(gz / "system/controlDict", controlDict(0.004, "on"));
    ASSERT_EQ(runLogged(bin + "/sphFlow -case " + gz.string(), gz / "log.restart"), 0) << readFile(gz / "log.restart");
    for (const char* field : {"positions", "U", "rho", "p", "m", "id"})
    {
        const std::string a = readFile(plain / "0.004/fluid" / field);
        ASSERT_FALSE(a.empty()) << field;
        // Bit-exact: the decompressed file is the uncompressed run's, header and binary data alike.
        EXPECT_TRUE(sph::readTextFile(gz / "0.004/fluid" / (std::string(field) + ".gz")) == a) << field;
    }
    EXPECT_EQ(readFile(plain / "0.004/uniform/time"), readFile(gz / "0.004/uniform/time"));

    ASSERT_EQ(runLogged(bin + "/particlesToVTK -case " + gz.string() + " -latestTime", gz / "log.vtk"), 0) << readFile(gz / "log.vtk");
    std::size_t vtpFiles = 0;
    for (const auto& e : fs::recursive_directory_iterator(gz / "VTK")) vtpFiles += e.path().extension() == ".vtp";
    EXPECT_EQ(vtpFiles, 1u);
    EXPECT_NE(readFile(gz / "VTK/fluid.pvd").find("timestep=\"0.004\""), std::string::npos) << readFile(gz / "VTK/fluid.pvd");
    ASSERT_EQ(runLogged(bin + "/sphPostProcess -case " + gz.string() + " -latestTime", gz / "log.post"), 0) << readFile(gz / "log.post");
    // The row recomputed from the compressed folder is the run's own last row (the same state read back).
    const auto rows = [](const fs::path& file) {
        std::vector<std::string> out;
        std::istringstream in(readFile(file));
        for (std::string line; std::getline(in, line);)
            if (!line.empty() && line[0] != '#') out.push_back(line);
        return out;
    };
    const auto during = rows(gz / "postProcessing/energy/0.002/energy.dat");
    const auto after = rows(gz / "postProcessing/energy/0.004/energy.dat");
    ASSERT_FALSE(during.empty());
    ASSERT_EQ(after.size(), 1u);
    EXPECT_EQ(during.back(), after.front());
    fs::remove_all(plain);
    fs::remove_all(gz);
}
