// libFuzzer target: the field-file readers (ascii and binary scalar, vector and label fields, headers
// included), through the file the input is written to. Any input must be read or end in an IOError.
#include "dictionary.H"
#include "fieldIO.H"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // One file per process (runFuzz may run several targets at once), rewritten for every input.
    static const fs::path file = fs::temp_directory_path() / ("sloshSPH_fuzzFieldFile_" + std::to_string(::getpid())) / "U";
    static const bool made = fs::create_directories(file.parent_path()) || true;
    (void)made;
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    try
    {
        sph::ParticleSet set("fluid");
        sph::readFieldFile(file, set);
    }
    catch (const sph::IOError&)
    {
    }
    return 0;
}
