// sloshSPH: the `energy` function object (system/controlDict, functions { energy { type energy; } }).
//
// Writes postProcessing/<name>/<startTime>/energy.dat: a '#' header naming the columns, then one row per
// step (or as writeControl says): time, EK, EP, EC, the works integrated since the start (Wext, WV,
// WVturb, WN and its parts), residual = (EM + EC - EM0 - EC0) - Wext - (WV + WVturb + WN), and the
// instantaneous powers P_* of each channel at that time. A restart opens a new <startTime> folder and
// its works continue from the values saved in the time folder.
#pragma once

#include "functionObject.H"

#include <optional>

namespace sph
{

class EnergyFunctionObject : public FunctionObject
{
public:
    EnergyFunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    // E0: the energies at time 0 (the residual's reference).
    void setReference(const EnergyState& E0) { E0_ = E0; }
    const EnergyState& reference() const { return E0_; }

    static double residual(const EnergyState& E, const EnergyState& E0, const ChannelArray& works);
    // sphFlow warns, once, when the residual passes this share of the energy put in.
    static constexpr double openBudgetShare = 0.005;

    const std::filesystem::path& file() const { return file_.path(); }
    std::string summary() const override { return "energy budget rows in " + file_.path().string(); }
    void flush() override { file_.flush(); }

protected:
    void write(const FlowView& view) override;

private:
    void warnOfAnOpenBudget(const EnergyState& E, const ChannelArray& works, double residual);

    FunctionObjectFile file_;
    EnergyState E0_;
    double reference_ = 0;  // the energy put in so far: max |Wext|, max |EM - EM0|
    bool warned_ = false;
};

} // namespace sph
