// sloshSPH: the `forces` function object: the force and moment the fluid exerts on walls of the tank,
// from the same ghost-pair forces the solver applies (not re-integrated pressures), written as
// OpenFOAM's forces writes them: postProcessing/<name>/<startTime>/force.dat and moment.dat, one row
// per sample time: total, pressure and viscous parts (laminar, turbulent or artificial viscosity).
//
//   floorForce
//   {
//       type     forces;
//       patches  (yMin);                      // tank sides: xMin xMax yMin yMax zMin zMax, or wall
//       CofR     (0 0 0);                     // the moments' centre, in the tank's frame (default 0)
//       box      ((0.5 0 0) (1 0.1 0));       // optional: only the part of the walls inside this box
//   }
//
// Each ghost pair's force is booked on the wall that mirrored the ghost (flowSolver.C, recordWallPair),
// acting at the fluid particle's foot point on that wall: the point the moment arm and `box` use. A
// fixed wall particle's pair is booked on the box sides the wall particle lies beyond. The patch
// `wall` is the whole wall, every pair's force: the one patch of a shaped tank (tankShape.H: the
// chamfered box, the circle, the cylinder, whose x-y sides are no patches; a cylinder's closed ends are
// also zMin, zMax), its foot point the wall's point nearest the fluid particle, so that `box` selects a
// part of a curved wall (the bottom of a circle: box ((-1 -1 -1) (1 0.05 1))).
#pragma once

#include "functionObject.H"

namespace sph
{

class Forces : public FunctionObject
{
public:
    static constexpr const char* wholeWallName = "wall";  // the patch of every wall pair (wholeWallSide)
    Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    bool needsWallForces() const override { return true; }
    std::string summary() const override;
    void flush() override;

    struct Result
    {
        vector pressure = vector::Zero(), viscous = vector::Zero();
        vector pressureMoment = vector::Zero(), viscousMoment = vector::Zero();
    };
    Result compute(const FlowView& view) const;

protected:
    void write(const FlowView& view) override;

private:
    std::vector<int> sides_;
    vector CofR_ = vector::Zero();
    bool hasBox_ = false;
    vector boxMin_ = vector::Zero(), boxMax_ = vector::Zero();
    std::unique_ptr<FunctionObjectFile> forceFile_, momentFile_;
};

} // namespace sph
