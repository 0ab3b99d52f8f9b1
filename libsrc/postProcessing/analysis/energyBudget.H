// sloshSPH: reading and analysing the energy function object's output (energyFunctionObject.H), for the
// energyBudget utility and its tests.
//
//   -P_ext + dE_M/dt + dE_C/dt = P_V + P_V^turb + P_N    (physics.md section 3)
//
// readEnergySeries merges postProcessing/<name>/<startTime>/energy.dat over the restarts: folders in
// numerical order of their start time, the rows of a later folder replacing those of an earlier one from
// its first time on. The analysis integrates nothing: the works are columns of the file, so a dissipated
// energy is a difference of works. Between rows a work is interpolated with the cubic Hermite polynomial
// that also matches the powers (its derivatives), which is as accurate as the integrator that wrote it.
//
// The channels are read from the file's header, not from this program's registry: a run-time pair term
// (runtimePairTerm.H) registered in the solver that wrote the file books its own W<name>/P<name> pair of
// columns, which this program has never heard of. The rule that places a channel in the budget is its
// name, the one registerChannel documents: a work column W<x> with its power column P<x> (x not "ext",
// not "N") is a dissipation channel; one named WN_<term> is numerical, a part of the WN column; any other
// (WV, WVturb, a run-time physical W<term>) is physical and counts beside WN. The reader checks that WN
// is the sum of the WN_* columns, so a numerical channel with another name cannot be counted twice.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sph
{

// Where the merged rows came from: one entry per file read.
struct EnergySource
{
    std::filesystem::path file;
    std::size_t rows = 0;      // rows of the file (all kept: a later file may drop some of them again)
    double tFirst = 0, tLast = 0;
    std::size_t replaced = 0;  // rows of the earlier files this one replaced
};

// The merged rows of energy.dat, one vector per row, columns as the header names them.
struct EnergySeries
{
    std::vector<std::string> columns;        // "time" first
    std::vector<std::vector<double>> rows;   // increasing time
    std::vector<EnergySource> sources;       // in merge order
    std::vector<std::string> warnings;       // for the application to print

    std::size_t size() const { return rows.size(); }
    bool has(const std::string& name) const;
    std::size_t index(const std::string& name) const;  // throws std::runtime_error when absent
    std::vector<double> column(const std::string& name) const;
    double time(std::size_t row) const { return rows[row][0]; }
};

// One energy.dat. A header line that does not start with '#', a missing column, a work column W<x>
// without its power column P<x>, a WN that is not the sum of the WN_* columns (relative 1e-4), a row with the wrong
// number of columns, a field that is not a finite number or a time that goes back is an IOError naming
// the file and the line. A row at the same time as the one before replaces it. The last row, when cut
// short (no newline at its end, too few columns, a field that is not a number: what a run stopped by a
// full disk leaves), is dropped with a warning naming the file and line, in `warnings`.
EnergySeries readEnergyFile(const std::filesystem::path& file);

// Appends `later` to `merged`, dropping the rows of `merged` at or after the first time of `later`.
// Different columns are an IOError naming the later file.
void mergeEnergySeries(EnergySeries& merged, const EnergySeries& later);

// Every <functionDir>/<startTime>/energy.dat, sorted by start time numerically (folders whose names are
// not numbers are ignored). A missing folder, or one without any energy.dat or rows, is an IOError.
EnergySeries readEnergySeries(const std::filesystem::path& functionDir);

// The built-in dissipation channels, in the order of the reports: WV, WVturb, each WN part, then WN (their sum).
const std::vector<std::string>& dissipationChannels();

// The dissipation channels of a series: its work columns in the header's order (built-in and run-time
// ones), Wext and WN left out, then WN.
std::vector<std::string> dissipationChannels(const EnergySeries& series);

// WN_<term>: a part of P_N (and of the WN column); any other dissipation channel is physical.
bool isNumericalChannel(const std::string& work);

struct ChannelShare
{
    std::string name;       // work column, e.g. "WN_diffusion"
    double dissipated = 0;  // -(W(end) - W(start)), > 0 for a dissipative channel
    double share = 0;       // of the total dissipation; NaN when nothing is dissipated
};

struct EnergyBudget
{
    double tStart = 0, tEnd = 0;
    double wextEnd = 0;     // Wext(end) - Wext(start)
    double wextMaxAbs = 0;  // max over time of |Wext - Wext(start)|
    std::vector<ChannelShare> channels;  // dissipationChannels(series) order
    double dissipatedTotal = 0;          // -(dWN + each physical channel's dW)
    double dEM = 0, dEC = 0;             // EM(end) - EM0, EC(end) - EC0 (EM0, EC0: the first row)
    double energyChangeMaxAbs = 0;       // max over time of |EM + EC - EM0 - EC0|
    double residualMaxAbs = 0;           // max over time of |residual| (the file's column)
    double residualMaxTime = 0;          // where it is largest
    double residualRelative = 0;         // residualMaxAbs / reference; NaN when the reference is 0
    std::string residualReference;       // "max|Wext|", "max|EM+EC-EM0-EC0|" (no external work) or "none"
};

// Works are taken relative to the first row, which is time 0 (works 0) for a run that started there.
EnergyBudget computeEnergyBudget(const EnergySeries& series);

struct ImpactEvent
{
    double start = 0, end = 0;  // where D(t) rises through the threshold, falls through the release level (linear between rows)
    double peakTime = 0;        // vertex of the parabola through the largest row and its neighbours
    double peakRate = 0;        // max D over the rows of the event
    bool truncated = false;     // D is above the threshold at the first or the last row
    std::vector<double> dissipated;  // per ImpactEvents::channels: -(W(end) - W(start))
    double total = 0;           // -(dWN + each physical channel's dW) across the event
    double share = 0;           // of the whole run's dissipation; NaN when that is 0
};

struct ImpactEvents
{
    double fraction = 0.1;  // threshold / max D
    double release = 0.5;   // an event ends where D falls below release x threshold
    double mergeGap = 0;    // events closer than this [s] are one
    double threshold = 0;
    double maxRate = 0;     // max D over the run
    double maxRateTime = 0;
    std::vector<std::string> channels;  // dissipationChannels(series)
    std::vector<ImpactEvent> events;
    double share = 0;       // of the whole run's dissipation, all events together
};

// D(t) = -(PN + each physical channel's power; PV + PVturb + PN when there is none other), the total
// dissipation rate, at each row.
std::vector<double> dissipationRate(const EnergySeries& series);

// The impact events: each starts where D rises above `fraction` of its largest value (0 < fraction < 1)
// and ends where it next falls below `release` times that threshold (0 < release <= 1; 1: no hysteresis).
// An event that starts less than `mergeGap` (>= 0, seconds) after the one before ends joins it.
ImpactEvents findImpactEvents(const EnergySeries& series, double fraction, const EnergyBudget& budget,
                              double release = 0.5, double mergeGap = 0);

// Work column `work` at time t (clamped to the rows), Hermite-interpolated between rows with its power
// column (P + the name without its leading W) as the derivative.
double workAt(const EnergySeries& series, const std::string& work, double t);

void printEnergyBudget(std::ostream& os, const EnergyBudget& budget);
void printImpactEvents(std::ostream& os, const ImpactEvents& events);
void writeBudgetCsv(const std::filesystem::path& file, const EnergyBudget& budget);
void writeEventsCsv(const std::filesystem::path& file, const ImpactEvents& events);

// The tank's acceleration for the dissipation plot's second axis, at the rows of `series`.
struct TankAccelerationCurve
{
    std::vector<double> values;        // empty: no motion (no second axis); NaN: no value at that row
    std::string label = "a(t) / g";
};

// From constant/motionProperties (readMotionProperties) and constant/g (readGravity), along the motion's
// direction, in units of |g|. No motionProperties or motion none: no curve. A file that cannot be read
// leaves the curve empty with a warning in `warnings`: the budget does not need it.
TankAccelerationCurve tankAcceleration(const std::filesystem::path& caseDir, const EnergySeries& series,
                                       std::vector<std::string>& warnings);

// budgetSeries.dat (the merged curves, tab-separated) and budget.gp (budget.png and dissipation.png,
// terminal pngcairo when gnuplot has it, else png) in `dir`.
void writeBudgetPlotFiles(const std::filesystem::path& dir, const EnergySeries& series, const ImpactEvents& events,
                          const TankAccelerationCurve& acceleration);

enum class GnuplotResult { done, missing, failed };

// Runs `gnuplot budget.gp` in `dir`; `missing` when there is no gnuplot on PATH.
GnuplotResult runGnuplot(const std::filesystem::path& dir);

} // namespace sph
