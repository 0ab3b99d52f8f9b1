// sloshSPH: a named set of particles ("fluid") holding named per-particle fields.
//
// Fields are plain arrays, one per quantity, so that a model can add its own (a shifting velocity, a
// free-surface flag) and have it written with the rest. Vectors are always stored with three
// components, as OpenFOAM writes them; a 2D case keeps z = 0.
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace sph
{

using vector = Eigen::Vector3d;
using label = long;

class ParticleSet
{
public:
    explicit ParticleSet(std::string name = "fluid") : name_(std::move(name)) {}

    const std::string& name() const { return name_; }
    std::size_t size() const;  // the common length of the fields (0 when there are none)

    // The fields every set has: positions, U, rho, p, m, id.
    std::vector<vector>& positions() { return vectors_["positions"]; }
    const std::vector<vector>& positions() const { return vectors_.at("positions"); }

    std::vector<double>& scalarField(const std::string& name) { return scalars_[name]; }
    const std::vector<double>& scalarField(const std::string& name) const;
    std::vector<vector>& vectorField(const std::string& name) { return vectors_[name]; }
    const std::vector<vector>& vectorField(const std::string& name) const;
    std::vector<label>& labelField(const std::string& name) { return labels_[name]; }
    const std::vector<label>& labelField(const std::string& name) const;

    bool hasScalar(const std::string& n) const { return scalars_.count(n) != 0; }
    bool hasVector(const std::string& n) const { return vectors_.count(n) != 0; }
    bool hasLabel(const std::string& n) const { return labels_.count(n) != 0; }

    const std::map<std::string, std::vector<double>>& scalarFields() const { return scalars_; }
    const std::map<std::string, std::vector<vector>>& vectorFields() const { return vectors_; }
    const std::map<std::string, std::vector<label>>& labelFields() const { return labels_; }

    // Throws std::runtime_error naming the field when lengths differ.
    void checkSizes() const;

    bool operator==(const ParticleSet& o) const
    {
        return name_ == o.name_ && scalars_ == o.scalars_ && vectors_ == o.vectors_ && labels_ == o.labels_;
    }

private:
    std::string name_;
    std::map<std::string, std::vector<double>> scalars_;
    std::map<std::string, std::vector<vector>> vectors_;
    std::map<std::string, std::vector<label>> labels_;
};

struct Tank;  // caseProperties.H

// Checks a particle set before it is used, and throws IOError naming `where` (the folder or whatever
// the set came from) and the field when: fields have different lengths, a scalar or vector value is
// not finite, a mass (field "m") is not positive, two particles have the same "id" (both indices are
// named), or, with a tank, a particle lies outside the tank's box beyond a wall side (periodic and
// open sides do not hold particles in; 1e-9 of the box's size is allowed for rounding). Fields a set
// lacks are not checked.
void checkParticleSet(const ParticleSet& set, const std::string& where, const Tank* tank);

} // namespace sph
