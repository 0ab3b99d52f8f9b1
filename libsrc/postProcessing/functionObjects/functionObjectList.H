// sloshSPH: the function objects of controlDict's `functions { }`, in the order written, run together.
#pragma once

#include "functionObject.H"

namespace sph
{

class FunctionObjectList
{
public:
    FunctionObjectList() = default;
    // Every entry of `functions` must be a sub-dictionary with a known `type`.
    FunctionObjectList(const Dictionary& functions, const FunctionObjectContext& context);

    void execute(const FlowView& view, bool final, bool timeFolderWritten);
    void flush();
    bool needsWallForces() const;

    const std::vector<std::unique_ptr<FunctionObject>>& objects() const { return objects_; }
    // The first function object of type T, or nullptr.
    template<class T>
    T* find() const
    {
        for (const auto& fo : objects_)
            if (auto* p = dynamic_cast<T*>(fo.get())) return p;
        return nullptr;
    }

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
};

} // namespace sph
