// sloshSPH: the `timeStep` function object (system/controlDict, functions { dt { type timeStep; } }):
// which time-step limit binds, step by step.
//
// Writes postProcessing/<name>/<startTime>/timeStep.dat: a '#' header naming the columns, then one row
// per step (or as writeControl says): the step's start time, the deltaT taken from it, the stable step
// (the smallest limit, before clipping to maxDeltaT, write or end times), each limit of
// FlowSolver::timeStepLimits (acoustic maxCFL h/c0, viscous, densityDiffusion, force, wallApproach;
// `inf` where one does not apply) and, last, the name of the one that binds. The final call writes the
// last step if the controls skipped it. Stored time folders (sphPostProcess) have no steps: no rows.
#pragma once

#include "functionObject.H"

namespace sph
{

class TimeStepFunctionObject : public FunctionObject
{
public:
    TimeStepFunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    const std::filesystem::path& file() const { return file_.path(); }
    std::string summary() const override;
    void flush() override { file_.flush(); }

protected:
    void write(const FlowView& view) override;

private:
    FunctionObjectFile file_;
    double lastStart_ = -HUGE_VAL;  // the last step written (the final call may see it again)
    long rows_ = 0;
};

} // namespace sph
