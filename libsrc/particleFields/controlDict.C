#include "controlDict.H"

#include <iomanip>
#include <iostream>
#include <sstream>

namespace sph
{

namespace fs = std::filesystem;

namespace
{
double positiveScalar(const Dictionary& d, const std::string& key)
{
    const double v = d.getScalar(key);
    if (!(v > 0)) throw IOError(d.file(), d.entry(key).line, key, "expected a positive value");
    return v;
}
double positiveScalarOr(const Dictionary& d, const std::string& key, double fallback)
{
    return d.found(key) ? positiveScalar(d, key) : fallback;
}
void markAllKnown(const Dictionary& d)
{
    for (const std::string& k : d.keys())
    {
        d.markKnown(k);
        if (d.isDict(k)) markAllKnown(d.subDict(k));
    }
}
} // namespace

ControlDict ControlDict::read(const fs::path& caseDir)
{
    ControlDict c;
    c.file = caseDir / "system/controlDict";
    if (!fs::exists(c.file)) throw IOError(c.file.string(), 0, "", "file not found");
    c.modified = fs::last_write_time(c.file);
    const Dictionary d = Dictionary::read(c.file);
    c.application = d.getWordOr("application", "");
    const std::string from = d.getWordFromOr("startFrom", {"firstTime", "startTime", "latestTime"}, "latestTime");
    c.startFrom = from == "firstTime" ? StartFrom::firstTime : from == "startTime" ? StartFrom::startTime : StartFrom::latestTime;
    c.startTime = d.getScalarOr("startTime", 0.0);
    const std::string stop = d.getWordFromOr("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    c.stopAt = stop == "endTime" ? StopAt::endTime : stop == "writeNow" ? StopAt::writeNow
             : stop == "noWriteNow" ? StopAt::noWriteNow : StopAt::nextWrite;
    c.endTime = d.getScalar("endTime");
    // A run from startTime to an endTime not after it would take no step, yet still open (and so
    // truncate) its energy.dat. With latestTime the start is the last folder, which the solver checks.
    if (c.startFrom == StartFrom::startTime && !(c.endTime > c.startTime))
    {
        std::ostringstream message;
        message << std::setprecision(17) << "endTime " << c.endTime << " is not after startTime " << c.startTime
                << " (startFrom startTime): nothing to run";
        throw IOError(d.file(), d.entry("endTime").line, "endTime", message.str());
    }
    c.deltaT = positiveScalar(d, "deltaT");
    c.maxDeltaT = positiveScalarOr(d, "maxDeltaT", HUGE_VAL);
    const std::string wc = d.getWordFrom("writeControl", {"timeStep", "runTime", "adjustableRunTime"});
    c.writeControl = wc == "timeStep" ? WriteControl::timeStep : wc == "runTime" ? WriteControl::runTime : WriteControl::adjustableRunTime;
    c.writeInterval = positiveScalar(d, "writeInterval");
    if (c.writeControl == WriteControl::timeStep && c.writeInterval != std::floor(c.writeInterval))
    {
        throw IOError(d.file(), d.entry("writeInterval").line, "writeInterval", "expected a whole number of steps for writeControl timeStep");
    }
    c.writeOptions.format = parseWriteFormat(d.getWordFromOr("writeFormat", {"ascii", "binary"}, "ascii"));
    c.writeOptions.precision = static_cast<int>(d.getLabelOr("writePrecision", 6));
    // OpenFOAM's spellings of a switch, and its own compressed/uncompressed.
    const std::string compression = d.getWordFromOr(
        "writeCompression", {"on", "off", "yes", "no", "true", "false", "compressed", "uncompressed"}, "off");
    c.writeOptions.compressed = compression == "on" || compression == "yes" || compression == "true" || compression == "compressed";
    c.timeFormat.kind = parseTimeFormat(d.getWordFromOr("timeFormat", {"general", "fixed", "scientific"}, "general"));
    c.timeFormat.precision = static_cast<int>(d.getLabelOr("timePrecision", 6));
    c.purgeWrite = static_cast<int>(d.getLabelOr("purgeWrite", 0));
    c.runTimeModifiable = d.getBoolOr("runTimeModifiable", true);
    c.logInterval = d.getLabelOr("logInterval", 100);
    if (c.logInterval < 1) throw IOError(d.file(), d.entry("logInterval").line, "logInterval", "expected at least 1");
    c.maxCFL = positiveScalarOr(d, "maxCFL", 1.0);
    c.maxViscousNumber = positiveScalarOr(d, "maxViscousNumber", 0.125);
    c.maxDiffusionNumber = positiveScalarOr(d, "maxDiffusionNumber", 0.125);
    c.maxForceNumber = positiveScalarOr(d, "maxForceNumber", 0.25);
    c.minDeltaTFraction = positiveScalarOr(d, "minDeltaTFraction", 1e-3);
    c.maxWallApproachNumber = positiveScalarOr(d, "maxWallApproachNumber", 0.5);
    c.maxPairApproachNumber = positiveScalarOr(d, "maxPairApproachNumber", 0.5);
    c.freezeSwitches = d.getBoolOr("freezeSwitches", true);
    if (d.found("functions"))
    {
        // The function objects check their own keywords: copy them out, then mark them known here.
        c.functions = d.subDict("functions");
        markAllKnown(d.subDict("functions"));
    }
    d.checkUnknownKeywords();
    return c;
}

bool ControlDict::reReadIfModified()
{
    if (!runTimeModifiable) return false;
    std::error_code ec;
    const auto now = fs::last_write_time(file, ec);
    if (ec || now == modified) return false;
    const fs::path caseDir = file.parent_path().parent_path();
    try
    {
        *this = read(caseDir);
    }
    catch (const IOError& e)
    {
        // A half-edited file must not stop a long run: keep the previous settings and say why.
        modified = now;
        std::cerr << "--> sloshSPH Warning: system/controlDict changed but cannot be read; keeping the old settings:\n"
                  << e.what() << "\n";
        return false;
    }
    std::cout << "Re-read system/controlDict\n";
    return true;
}

TimeDir startTimeFolder(const std::vector<TimeDir>& times, const ControlDict& control, const fs::path& caseDir)
{
    if (times.empty()) throw IOError(caseDir.string(), 0, "", "no time folder to start from (run blockParticles first)");
    if (control.startFrom == ControlDict::StartFrom::latestTime) return times.back();
    if (control.startFrom == ControlDict::StartFrom::firstTime) return times.front();
    const TimeDir* match = findTime(times, control.startTime);
    if (!match)
    {
        std::ostringstream os;
        os << "no time folder for startTime " << std::setprecision(17) << control.startTime;
        throw IOError(control.file.string(), 0, "startTime", os.str());
    }
    return *match;
}

} // namespace sph
