#include "energyFunctionObject.H"

#include <sstream>

namespace sph
{

EnergyFunctionObject::EnergyFunctionObject(const std::string& name, const Dictionary& dict,
                                           const FunctionObjectContext& context)
    : FunctionObject(name, dict, context),
      file_(outputDir() / "energy.dat", context.precision)
{
    std::ostringstream os;
    os << "# time\tEK\tEP\tEC\tEM\t";
    for (const auto& n : channelNames()) os << n << "\t";
    os << "WN\tresidual";
    for (const auto& n : channelNames()) os << "\tP" << n.substr(1);
    os << "\tPN";
    file_.writeRow(os.str());
}

double EnergyFunctionObject::residual(const EnergyState& E, const EnergyState& E0, const ChannelArray& works)
{
    double dissipated = 0;
    for (int c = 1; c < channelCount(); ++c) dissipated += works[c];
    return (E.EK + E.EP + E.EC) - (E0.EK + E0.EP + E0.EC) - works[int(Channel::external)] - dissipated;
}

void EnergyFunctionObject::write(const FlowView& view)
{
    if (!view.hasEnergies()) return;  // stored time folders carry no works
    const EnergyState E = view.energies();
    const ChannelArray& works = view.works();
    const ChannelArray& powers = view.powers();
    double WN = 0, PN = 0;
    for (int c = 0; c < channelCount(); ++c)
        if (isNumerical(c)) { WN += works[c]; PN += powers[c]; }
    std::ostringstream os;
    os.precision(file_.precision());
    os << view.time() << "\t" << E.EK << "\t" << E.EP << "\t" << E.EC << "\t" << E.EK + E.EP;
    for (double w : works) os << "\t" << w;
    os << "\t" << WN << "\t" << residual(E, E0_, works);
    for (double p : powers) os << "\t" << p;
    os << "\t" << PN;
    file_.writeRow(os.str());
}

} // namespace sph
