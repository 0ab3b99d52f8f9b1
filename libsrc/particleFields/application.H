// sloshSPH: what every application shares. Options -case DIR and -help, and for those that read
// time folders -time RANGES, -latestTime, -noZero (Boost.Program_options, single-dash long options
// as OpenFOAM spells them); a short header (application, case, date, host, build); "End" at the end;
// and one error handler that prints a FATAL message and exits non-zero.
#pragma once

#include "timeFolders.H"

#include <boost/program_options.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sph
{

class Application
{
public:
    Application(std::string name, std::string synopsis, bool readsTimes = false);

    // Add options before parse(): app.options().add_options()("dict", po::value<std::string>(), "...").
    boost::program_options::options_description& options() { return options_; }
    // Positional arguments (e.g. sphDictionary's FILE).
    boost::program_options::positional_options_description& positional() { return positional_; }

    // Parses the command line; on -help prints the usage and returns false. Prints the header.
    bool parse(int argc, char** argv);
    // No header (OpenFOAM's argList::noBanner), for a utility whose output is piped into scripts.
    void noBanner() { banner_ = false; }

    const std::string& name() const { return name_; }
    const std::filesystem::path& casePath() const { return case_; }
    bool has(const std::string& option) const { return vm_.count(option) != 0; }
    template<class T> T get(const std::string& option) const { return vm_[option].as<T>(); }

    // The time folders chosen by -time/-latestTime/-noZero (all of them when none is given).
    std::vector<TimeDir> selectedTimes() const;

    // Prints "End" and returns 0, for `return app.end();`.
    int end() const;

private:
    std::string name_;
    std::string synopsis_;
    bool readsTimes_;
    bool banner_ = true;
    boost::program_options::options_description options_;
    boost::program_options::positional_options_description positional_;
    boost::program_options::variables_map vm_;
    std::filesystem::path case_;
    std::string commandLine_;

    void printHeader() const;
};

// Runs `body` with the error handling every application shares: IOError, bad options and any other
// exception print a FATAL message naming what went wrong, and the return value is 1.
int runMain(const std::function<int()>& body);

// The build string printed in headers.
const char* buildString();

} // namespace sph
