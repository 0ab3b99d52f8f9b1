#include "application.H"

#include "dictionary.H"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <iostream>

namespace sph
{

namespace po = boost::program_options;
namespace fs = std::filesystem;

const char* buildString() { return SLOSHSPH_BUILD; }

Application::Application(std::string name, std::string synopsis, bool readsTimes)
    : name_(std::move(name)), synopsis_(std::move(synopsis)), readsTimes_(readsTimes), options_("Options")
{
    options_.add_options()
        ("case", po::value<std::string>()->default_value("."), "case directory (default: current directory)")
        ("help", "print this usage and exit");
    if (readsTimes_)
    {
        options_.add_options()
            ("time", po::value<std::string>(), "times to select, e.g. ':0.1,0.2,0.3:0.5' (ranges inclusive)")
            ("latestTime", "select the latest time only")
            ("noZero", "exclude time 0");
    }
}

bool Application::parse(int argc, char** argv)
{
    for (int i = 0; i < argc; ++i) commandLine_ += (i ? " " : "") + std::string(argv[i]);
    const auto style = po::command_line_style::default_style | po::command_line_style::allow_long_disguise;
    po::store(po::command_line_parser(argc, argv).options(options_).positional(positional_).style(style).run(), vm_);
    if (vm_.count("help"))
    {
        std::cout << "Usage: " << name_ << " [OPTIONS]\n\n" << synopsis_ << "\n\n" << options_ << "\n";
        return false;
    }
    po::notify(vm_);
    case_ = fs::absolute(vm_["case"].as<std::string>()).lexically_normal();
    if (case_.has_parent_path() && case_.filename().empty()) case_ = case_.parent_path();  // no trailing '/'

    if (!fs::is_directory(case_)) throw std::runtime_error("case directory " + case_.string() + " does not exist");
    if (banner_) printHeader();
    return true;
}

void Application::printHeader() const
{
    const std::time_t now = std::time(nullptr);
    char date[64], clock[16], host[256] = "unknown";
    std::strftime(date, sizeof date, "%b %d %Y", std::localtime(&now));
    std::strftime(clock, sizeof clock, "%H:%M:%S", std::localtime(&now));
    ::gethostname(host, sizeof host);
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  sloshSPH: SPH for violent sloshing          | Version: " << SLOSHSPH_BUILD << "\n"
              << "\\*---------------------------------------------------------------------------*/\n"
              << "Application : " << name_ << "\n"
              << "Exec        : " << commandLine_ << "\n"
              << "Date        : " << date << "\n"
              << "Time        : " << clock << "\n"
              << "Host        : " << host << "\n"
              << "PID         : " << ::getpid() << "\n"
              << "Case        : " << case_.string() << "\n"
              << "Threads     : " << omp_get_max_threads() << " (OpenMP)\n"
              << "Build       : " << SLOSHSPH_BUILD << "\n"
              << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

std::vector<TimeDir> Application::selectedTimes() const
{
    const std::string ranges = vm_.count("time") ? vm_["time"].as<std::string>() : "";
    return selectTimes(listTimes(case_), ranges, vm_.count("latestTime") != 0, vm_.count("noZero") != 0);
}

int Application::end() const
{
    std::cout << "\nEnd\n";
    return 0;
}

int runMain(const std::function<int()>& body)
{
    try
    {
        return body();
    }
    catch (const IOError& e)
    {
        std::cerr << "\n--> sloshSPH FATAL IO ERROR:\n" << e.what() << "\n\nsloshSPH exiting\n";
    }
    catch (const po::error& e)
    {
        std::cerr << "\n--> sloshSPH FATAL ERROR:\n" << e.what() << "\n(use -help for the options)\n";
    }
    catch (const std::exception& e)
    {
        std::cerr << "\n--> sloshSPH FATAL ERROR:\n" << e.what() << "\n";
    }
    return 1;
}

} // namespace sph
