// The function object types built into sloshSPH: one line a type. A type defined elsewhere (an
// application, a test) registers itself with FunctionObject::addType.
#include "energyFunctionObject.H"
#include "forces.H"
#include "probes.H"
#include "surfaceElevation.H"
#include "timeStepFunctionObject.H"

namespace sph
{

namespace
{

template<class T>
FunctionObject::Constructor constructor()
{
    return [](const std::string& name, const Dictionary& dict, const FunctionObjectContext& context) {
        return std::unique_ptr<FunctionObject>(new T(name, dict, context));
    };
}

} // namespace

void registerBuiltInFunctionObjects()
{
    static const bool registered = [] {
        FunctionObject::addType("energy", constructor<EnergyFunctionObject>());
        FunctionObject::addType("probes", constructor<Probes>());
        FunctionObject::addType("forces", constructor<Forces>());
        FunctionObject::addType("surfaceElevation", constructor<SurfaceElevation>());
        FunctionObject::addType("timeStep", constructor<TimeStepFunctionObject>());
        return true;
    }();
    (void)registered;
}

} // namespace sph
