// sloshSPH: the `probes` function object: p and U at given points, kernel-interpolated over the fluid
// particles with Shepard normalisation (particleInterpolation.H), written as OpenFOAM's probes write
// them: postProcessing/<name>/<startTime>/p and U, '# Probe i (x y z)' header lines, then one row per
// sample time.
//
//   wallProbes
//   {
//       type            probes;
//       fields          (p U);                  // p, U, kernelSum (the Shepard denominator)
//       probeLocations  ((1.61 0.003 0) (1.61 0.015 0));
//       minKernelSum    0.5;                    // below it the probe is in air: p = 0 (gauge), U = 0
//       writeControl    timeStep;               // and the other time controls (functionObject.H)
//       writeInterval   1;
//   }
//
// minKernelSum: the kernel sum is 1 inside the fluid and 1/2 on a flat free surface, so the default
// 0.5 reports air above the surface and in a spray thinner than half a support. A probe on a wall sees
// at most 1/2 (no fluid beyond): put wall pressure probes a little inside the fluid, or lower it.
#pragma once

#include "functionObject.H"

namespace sph
{

class Probes : public FunctionObject
{
public:
    Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    std::string summary() const override;
    void flush() override;
    const std::vector<vector>& locations() const { return locations_; }

protected:
    void write(const FlowView& view) override;

private:
    std::vector<vector> locations_;
    double minKernelSum_ = 0.5;
    std::vector<std::string> fields_;
    std::vector<std::unique_ptr<FunctionObjectFile>> files_;  // one per field, in fields_ order
};

} // namespace sph
