#include "energyFunctionObject.H"

#include <algorithm>
#include <cmath>
#include <iostream>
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
    const double r = residual(E, E0_, works);
    os << "\t" << WN << "\t" << r;
    warnOfAnOpenBudget(E, works, r);
    for (double p : powers) os << "\t" << p;
    os << "\t" << PN;
    file_.writeRow(os.str());
}

// Once a run: the residual past 0.5 % of the energy put in (max |Wext|, or where nothing is put in the
// largest change of EM), naming the physical channels whose work has the wrong sign (their power is
// never positive, physics.md 3.4), else the two usual causes.
void EnergyFunctionObject::warnOfAnOpenBudget(const EnergyState& E, const ChannelArray& works, double r)
{
    reference_ = std::max({reference_, std::abs(works[int(Channel::external)]),
                           std::abs(E.EK + E.EP - E0_.EK - E0_.EP)});
    if (warned_ || !(reference_ > 0) || !(std::abs(r) > openBudgetShare * reference_)) return;
    warned_ = true;
    std::ostringstream os;
    os.precision(3);
    os << "--> sloshSPH Warning: energy: the budget's residual " << r << " is " << 100 * std::abs(r) / reference_
       << " % of the energy put in (" << reference_ << "), past " << 100 * openBudgetShare << " %: ";
    std::string wrongSign;
    for (int c : {int(Channel::viscous), int(Channel::turbulent)})
        if (works[c] > 0) wrongSign += " " + channelNames()[c];
    if (!wrongSign.empty())
        os << "a dissipation channel gave energy to the flow (" << wrongSign.substr(1) << " > 0): its booking is suspect";
    else
        os << "no physical channel has the wrong sign; the time step (the residual of RK4 falls like dt^4: try half"
              " maxCFL) or a term whose power is booked nowhere (a residual that does not fall with the step)";
    std::cerr << os.str() << std::endl;
}

} // namespace sph
