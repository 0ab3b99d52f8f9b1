// sloshSPH: function objects, as OpenFOAM's: named entries of controlDict's `functions { }`, each with
// a `type`, run by the solver at every step (and by sphPostProcess over stored time folders), writing
// under postProcessing/<name>/<startTime>/.
//
//   functions
//   {
//       wallProbes
//       {
//           type            probes;        // energy | probes | forces | surfaceElevation | timeStep
//           writeControl    timeStep;      // timeStep | runTime | writeTime | onEnd
//           writeInterval   1;             // steps (timeStep) or seconds (runTime)
//           timeStart       0;             // optional: sample only within [timeStart, timeEnd]
//           timeEnd         1e30;
//           ...                            // the type's own keywords
//       }
//   }
//
// A function object never changes the time step: `adjustableRunTime` is refused, because landing on
// its times would change the step sequence and so the result. With `runTime` a row is written at the
// first step at or after each multiple of writeInterval, at that step's exact time.
//
// A new type is one class in its own file pair deriving from FunctionObject, plus one line in
// functionObjectTypes.C (or, from an application or a test, one FunctionObject::addType call).
#pragma once

#include "dictionary.H"
#include "durableFile.H"
#include "flowView.H"

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

// What every function object is built with, besides its own dictionary.
struct FunctionObjectContext
{
    std::filesystem::path caseDir;
    std::string startTimeName = "0";  // output goes to postProcessing/<name>/<startTimeName>/
    int precision = 6;                // controlDict's writePrecision
};

class FunctionObject
{
public:
    using Constructor = std::function<std::unique_ptr<FunctionObject>(const std::string& name, const Dictionary& dict,
                                                                      const FunctionObjectContext& context)>;

    FunctionObject(std::string name, const Dictionary& dict, const FunctionObjectContext& context);
    virtual ~FunctionObject() = default;
    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    const std::string& name() const { return name_; }
    const std::string& type() const { return type_; }
    // postProcessing/<name>/<startTime>/: created on first use.
    std::filesystem::path outputDir() const;

    // Called at every step's start time (and once at the end, `final`); writes when the controls say so.
    // `timeFolderWritten`: the solver has just written a time folder at view.time() (writeTime).
    void execute(const FlowView& view, bool final, bool timeFolderWritten);

    // What the type needs from the solver.
    virtual bool needsWallForces() const { return false; }
    // A line for the log: what it writes, where.
    virtual std::string summary() const = 0;
    virtual void flush() {}

    // -- run-time selection
    static void addType(const std::string& type, Constructor constructor);
    static std::vector<std::string> typeNames();
    static std::unique_ptr<FunctionObject> New(const std::string& name, const Dictionary& dict,
                                               const FunctionObjectContext& context);
    static std::string scopedKeyword(const Dictionary& dict, const std::string& key);

protected:
    // One row (or one sample) at view.time().
    virtual void write(const FlowView& view) = 0;

    const FunctionObjectContext& context() const { return context_; }
    // A list of vectors ((x y z) (x y z) ...), or of points (x y) in 2D, with a unit in brackets allowed
    // after each; errors name the file, line and keyword.
    static std::vector<vector> readVectorList(const Dictionary& dict, const std::string& key);
    // An IOError at `key`'s entry (the dictionary's own line when it is missing), named as the
    // dictionary names its keywords (scopedKeyword: "wallProbes/fields").
    [[noreturn]] static void failKeyword(const Dictionary& dict, const std::string& key, const std::string& message);

private:
    enum class WriteControl { timeStep, runTime, writeTime, onEnd };
    std::string name_, type_;
    FunctionObjectContext context_;
    WriteControl control_ = WriteControl::timeStep;
    double interval_ = 1;
    double timeStart_ = -HUGE_VAL, timeEnd_ = HUGE_VAL;
    long calls_ = 0;
    long lastRunTimeIndex_ = -1;  // runTime: the last interval index written
    double lastWritten_ = -HUGE_VAL;

    static std::map<std::string, Constructor>& registry();
};

// A file of rows for a function object: a header, then whole rows (each written with one call, so an
// interrupted write leaves at most one torn last row). The file is created, or an existing one
// truncated, only at the first flush(), or once the rows held exceed holdBytes after at least one step
// (two rows after the header): a run that fails before its first step leaves the file of an earlier
// run from the same start time as it was. flush() writes the rows held and fsyncs the file; the solver
// calls it at every time-folder write, so that after a crash of the machine the rows up to the last
// complete time folder are on the disk. Rows not flushed when the object is destroyed are dropped:
// they belong to steps after the last time folder.
class FunctionObjectFile
{
public:
    FunctionObjectFile(const std::filesystem::path& file, int precision);
    int precision() const { return precision_; }
    const std::filesystem::path& path() const { return file_.path(); }
    void writeRow(const std::string& row);  // row without the newline
    void flush();

    static constexpr std::size_t holdBytes = std::size_t(1) << 20;  // the most held before the file is opened
    static constexpr std::size_t bufferBytes = std::size_t(1) << 16;  // written out once open

private:
    DurableFile file_;
    int precision_;
    std::string held_;   // rows not yet written to the file
    long rows_ = 0;      // rows written with writeRow, the header included
    bool opened_ = false;
    void writeHeld();
};

} // namespace sph
