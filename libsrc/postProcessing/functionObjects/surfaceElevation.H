// sloshSPH: the `surfaceElevation` function object: the free-surface height at given horizontal
// positions, wave-gauge style, written to postProcessing/<name>/<startTime>/height (one column a gauge).
//
//   gauges
//   {
//       type            surfaceElevation;
//       gaugeLocations  ((0.1 0 0) (0.5 0 0));  // x (and z in 3D); the vertical component is ignored
//       minKernelSum    0.5;                     // the surface: where the kernel sum falls through it
//   }
//
// The vertical is y (the cases' gravity, constant/g, points along -y). Along the vertical line of each
// gauge, from the tank's floor to its top in steps of h/10, the height is the highest point where the
// kernel sum (particleInterpolation.H) is at least minKernelSum, refined by linear interpolation to the
// crossing; 0.5 is a flat free surface. A line without water gives the floor's height. Heights and
// locations are in the tank's frame.
#pragma once

#include "functionObject.H"

namespace sph
{

class SurfaceElevation : public FunctionObject
{
public:
    SurfaceElevation(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    std::string summary() const override;
    void flush() override { file_->flush(); }

    // The heights at view.time(), in gaugeLocations order.
    std::vector<double> heights(const FlowView& view) const;

protected:
    void write(const FlowView& view) override;

private:
    std::vector<vector> locations_;
    double minKernelSum_ = 0.5;
    std::unique_ptr<FunctionObjectFile> file_;
};

} // namespace sph
