// sloshSPH: system/controlDict, with OpenFOAM's keywords, and the time-step limits of SPH.
//
//   startFrom startTime|latestTime|firstTime; startTime 0; stopAt endTime|writeNow|noWriteNow|nextWrite;
//   endTime 1; deltaT 1e-4 (the first step's upper bound); maxDeltaT (optional);
//   writeControl timeStep|runTime|adjustableRunTime; writeInterval 0.05 (steps for timeStep);
//   writeFormat ascii|binary; writePrecision 6; writeCompression off|on (field files as name.gz); timeFormat general|fixed|scientific; timePrecision 6;
//   purgeWrite 0; runTimeModifiable yes; logInterval 100 (steps between progress lines);
//   maxCFL 1; maxViscousNumber 0.125; maxDiffusionNumber 0.125 (deltaLES density diffusion);
//   maxForceNumber 0.25; maxWallApproachNumber 0.5; maxPairApproachNumber 0.5 (the two repulsions'
//   contact limits, models/solver/flowSolver.H); minDeltaTFraction 1e-3; freezeSwitches yes (the right-hand side's switches
//   held through a step: models/terms/stepSwitches.H);
//   functions { energy { type energy; } }
#pragma once

#include "dictionary.H"
#include "fieldIO.H"
#include "timeFolders.H"

#include <filesystem>
#include <string>

namespace sph
{

struct ControlDict
{
    enum class StartFrom { firstTime, startTime, latestTime };
    enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
    enum class WriteControl { timeStep, runTime, adjustableRunTime };

    std::string application;
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;
    double maxDeltaT = HUGE_VAL;
    WriteControl writeControl = WriteControl::adjustableRunTime;
    double writeInterval = 0;
    FieldWriteOptions writeOptions;
    TimeFormat timeFormat;
    int purgeWrite = 0;
    bool runTimeModifiable = true;
    long logInterval = 100;
    double maxCFL = 1.0, maxViscousNumber = 0.125, maxDiffusionNumber = 0.125, maxForceNumber = 0.25,
           minDeltaTFraction = 1e-3, maxWallApproachNumber = 0.5, maxPairApproachNumber = 0.5;
    bool freezeSwitches = true;
    Dictionary functions;  // the function objects' sub-dictionaries, read by their owners

    std::filesystem::path file;
    std::filesystem::file_time_type modified;

    static ControlDict read(const std::filesystem::path& caseDir);
    // Re-read when the file changed on disk (runTimeModifiable); true when it did.
    bool reReadIfModified();
};

// The time folder a run starts from, as startFrom says: the first of `times`, the latest, or the one of
// startTime (by value: startTime 2e-7 is folder 2e-07). IOError naming the case when there is no time
// folder, or controlDict's startTime when none has that time.
TimeDir startTimeFolder(const std::vector<TimeDir>& times, const ControlDict& control,
                        const std::filesystem::path& caseDir);

} // namespace sph
