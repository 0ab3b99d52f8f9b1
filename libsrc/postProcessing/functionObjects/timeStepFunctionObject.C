#include "timeStepFunctionObject.H"

#include "flowSolver.H"

#include <sstream>

namespace sph
{

namespace
{

// The limits' names are the solver's (the log's), the same in 2D and 3D.
const char* limitName(int k)
{
    return FlowSolver<2>::limitName(FlowSolver<2>::TimeStepLimit(k));
}

} // namespace

TimeStepFunctionObject::TimeStepFunctionObject(const std::string& name, const Dictionary& dict,
                                               const FunctionObjectContext& context)
    : FunctionObject(name, dict, context),
      file_(outputDir() / "timeStep.dat", context.precision)
{
    static_assert(FlowSolver<2>::timeStepLimitCount == TimeStepRecord::count, "one column per limit");
    std::ostringstream os;
    os << "# time\tdeltaT\tstable";
    for (int k = 0; k < TimeStepRecord::count; ++k) os << "\t" << limitName(k);
    os << "\tbinding";
    file_.writeRow(os.str());
}

std::string TimeStepFunctionObject::summary() const
{
    return "time-step limits per step in " + file_.path().string() +
           (rows_ == 0 ? " (no rows: only a running solver takes steps)" : "");
}

void TimeStepFunctionObject::write(const FlowView& view)
{
    if (!view.hasTimeStep()) return;
    const TimeStepRecord r = view.timeStep();
    if (r.startTime == lastStart_) return;  // the final call after a step already written
    std::ostringstream os;
    os.precision(file_.precision());
    os << r.startTime << "\t" << r.deltaT << "\t" << r.stable;
    for (double l : r.limits) os << "\t" << l;
    os << "\t" << limitName(r.binding);
    file_.writeRow(os.str());
    lastStart_ = r.startTime;
    ++rows_;
}

} // namespace sph
