// sloshSPH: the `energy` function object (system/controlDict, functions { energy { type energy; } }).
//
// Writes postProcessing/<name>/<startTime>/energy.dat: a '#' header naming the columns, then one row per
// step (or every writeInterval steps): time, EK, EP, EC, the works integrated since the start (Wext, WV,
// WVturb, WN and its parts), residual = (EM + EC - EM0 - EC0) - Wext - (WV + WVturb + WN), and the
// instantaneous powers P_* of each channel at that time. A restart opens a new <startTime> folder and
// its works continue from the values saved in the time folder.
#pragma once

#include "dictionary.H"
#include "energyChannels.H"

#include <filesystem>
#include <fstream>
#include <string>

namespace sph
{

struct EnergyState
{
    double EK = 0, EP = 0, EC = 0;
};

class EnergyFunctionObject
{
public:
    // `dict` is the function object's sub-dictionary; `name` its name in `functions`.
    EnergyFunctionObject(const std::string& name, const Dictionary& dict, const std::filesystem::path& caseDir,
                         const std::string& startTimeName, int precision);

    // E0: the energies at time 0 (the residual's reference).
    void setReference(const EnergyState& E0) { E0_ = E0; }
    const EnergyState& reference() const { return E0_; }

    // One row; written only every writeInterval calls (the first and `force`d rows always).
    void write(double t, const EnergyState& E, const ChannelArray& works, const ChannelArray& powers, bool force = false);
    void flush() { os_.flush(); }

    static double residual(const EnergyState& E, const EnergyState& E0, const ChannelArray& works);

    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    std::ofstream os_;
    long interval_ = 1;
    long calls_ = 0;
    EnergyState E0_;
};

} // namespace sph
