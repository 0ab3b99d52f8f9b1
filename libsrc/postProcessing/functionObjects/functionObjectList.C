#include "functionObjectList.H"

namespace sph
{

FunctionObjectList::FunctionObjectList(const Dictionary& functions, const FunctionObjectContext& context)
{
    for (const std::string& name : functions.keys())
    {
        if (!functions.isDict(name))
        {
            throw IOError(functions.file(), functions.entry(name).line, FunctionObject::scopedKeyword(functions, name),
                          "expected a function object sub-dictionary { type ...; }");
        }
        objects_.push_back(FunctionObject::New(name, functions.subDict(name), context));
    }
    functions.checkUnknownKeywords();
}

void FunctionObjectList::execute(const FlowView& view, bool final, bool timeFolderWritten)
{
    for (auto& fo : objects_) fo->execute(view, final, timeFolderWritten);
}

void FunctionObjectList::flush()
{
    for (auto& fo : objects_) fo->flush();
}

bool FunctionObjectList::needsWallForces() const
{
    for (const auto& fo : objects_)
        if (fo->needsWallForces()) return true;
    return false;
}

} // namespace sph
