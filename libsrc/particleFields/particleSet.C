#include "particleSet.H"

#include <stdexcept>

namespace sph
{

namespace
{
template<class Map>
const typename Map::mapped_type& findField(const Map& fields, const std::string& set, const std::string& name)
{
    auto it = fields.find(name);
    if (it == fields.end())
    {
        throw std::runtime_error("particle set '" + set + "' has no field '" + name + "'");
    }
    return it->second;
}
} // namespace

const std::vector<double>& ParticleSet::scalarField(const std::string& n) const { return findField(scalars_, name_, n); }
const std::vector<vector>& ParticleSet::vectorField(const std::string& n) const { return findField(vectors_, name_, n); }
const std::vector<label>& ParticleSet::labelField(const std::string& n) const { return findField(labels_, name_, n); }

std::size_t ParticleSet::size() const
{
    if (!vectors_.empty()) return vectors_.begin()->second.size();
    if (!scalars_.empty()) return scalars_.begin()->second.size();
    if (!labels_.empty()) return labels_.begin()->second.size();
    return 0;
}

void ParticleSet::checkSizes() const
{
    const std::size_t n = size();
    auto check = [&](const std::string& field, std::size_t len) {
        if (len != n)
        {
            throw std::runtime_error("particle set '" + name_ + "': field '" + field + "' has "
                                     + std::to_string(len) + " values, expected " + std::to_string(n));
        }
    };
    for (const auto& [k, v] : scalars_) check(k, v.size());
    for (const auto& [k, v] : vectors_) check(k, v.size());
    for (const auto& [k, v] : labels_) check(k, v.size());
}

} // namespace sph
