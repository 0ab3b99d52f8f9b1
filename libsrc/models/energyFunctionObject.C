#include "energyFunctionObject.H"

#include <iomanip>

namespace sph
{

namespace fs = std::filesystem;

EnergyFunctionObject::EnergyFunctionObject(const std::string& name, const Dictionary& dict, const fs::path& caseDir,
                                           const std::string& startTimeName, int precision)
{
    dict.getWordFrom("type", {"energy"});
    dict.getWordFromOr("writeControl", {"timeStep"}, "timeStep");  // rows are per step (or every writeInterval steps)
    interval_ = dict.getLabelOr("writeInterval", 1);
    if (interval_ < 1) throw IOError(dict.file(), dict.entry("writeInterval").line, "writeInterval", "expected at least 1 step");
    dict.checkUnknownKeywords();
    const fs::path dir = caseDir / "postProcessing" / name / startTimeName;
    fs::create_directories(dir);
    file_ = dir / "energy.dat";
    os_.open(file_);
    if (!os_) throw IOError(file_.string(), 0, "", "cannot open for writing");
    os_ << std::setprecision(std::max(precision, 12));
    os_ << "# time\tEK\tEP\tEC\tEM\t";
    for (const auto& n : channelNames()) os_ << n << "\t";
    os_ << "WN\tresidual";
    for (const auto& n : channelNames()) os_ << "\tP" << n.substr(1);
    os_ << "\tPN\n";
}

double EnergyFunctionObject::residual(const EnergyState& E, const EnergyState& E0, const ChannelArray& works)
{
    double dissipated = 0;
    for (int c = 1; c < nChannels; ++c) dissipated += works[c];
    return (E.EK + E.EP + E.EC) - (E0.EK + E0.EP + E0.EC) - works[int(Channel::external)] - dissipated;
}

void EnergyFunctionObject::write(double t, const EnergyState& E, const ChannelArray& works, const ChannelArray& powers,
                                 bool force)
{
    if (!force && calls_++ % interval_ != 0) return;
    double WN = 0, PN = 0;
    for (int c = 0; c < nChannels; ++c)
        if (isNumerical(c)) { WN += works[c]; PN += powers[c]; }
    os_ << t << "\t" << E.EK << "\t" << E.EP << "\t" << E.EC << "\t" << E.EK + E.EP;
    for (double w : works) os_ << "\t" << w;
    os_ << "\t" << WN << "\t" << residual(E, E0_, works);
    for (double p : powers) os_ << "\t" << p;
    os_ << "\t" << PN << "\n";
}

} // namespace sph
