#include "probes.H"

#include "particleInterpolation.H"

#include <iomanip>
#include <sstream>

namespace sph
{

Probes::Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(name, dict, context)
{
    locations_ = readVectorList(dict, "probeLocations");
    fields_ = dict.getWordList("fields");
    if (fields_.empty()) failKeyword(dict, "fields", "expected at least one of p U kernelSum");
    for (const std::string& f : fields_)
    {
        if (f != "p" && f != "U" && f != "kernelSum")
        {
            failKeyword(dict, "fields", "unknown field '" + f + "': valid fields are p U kernelSum");
        }
    }
    minKernelSum_ = dict.getScalarOr("minKernelSum", 0.5);
    if (!(minKernelSum_ >= 0 && minKernelSum_ < 1))
        failKeyword(dict, "minKernelSum", "expected a value in [0, 1)");
    const auto dir = outputDir();
    for (const std::string& f : fields_)
    {
        files_.push_back(std::make_unique<FunctionObjectFile>(dir / f, context.precision));
        // The locations as the user wrote them, not at the rows' precision (0.074, not 0.073999999999999996).
        std::ostringstream os;
        os.precision(12);
        for (std::size_t k = 0; k < locations_.size(); ++k)
        {
            const vector& x = locations_[k];
            os << "# Probe " << k << " (" << x[0] << " " << x[1] << " " << x[2] << ")\n";
        }
        os << "#" << std::setw(14) << "Probe";
        for (std::size_t k = 0; k < locations_.size(); ++k) os << std::setw(15) << k;
        os << "\n#" << std::setw(14) << "Time";
        files_.back()->writeRow(os.str());
    }
}

std::string Probes::summary() const
{
    std::ostringstream os;
    os << locations_.size() << " probes of";
    for (const auto& f : fields_) os << " " << f;
    os << " in " << (context().caseDir / "postProcessing" / name() / context().startTimeName).string();
    return os.str();
}

void Probes::flush()
{
    for (auto& f : files_) f->flush();
}

void Probes::write(const FlowView& view)
{
    const ParticleInterpolation interpolation(view);
    std::vector<double> p(locations_.size(), 0.0), sum(locations_.size(), 0.0);
    std::vector<vector> U(locations_.size(), vector::Zero());
    for (std::size_t k = 0; k < locations_.size(); ++k)
    {
        // Probe locations are in the tank's frame: in the inertial frame they move with the walls.
        const vector x = locations_[k] + view.wallOffset();
        if (!interpolation.interpolate(x, minKernelSum_, p[k], U[k], sum[k]))
        {
            p[k] = 0;
            U[k].setZero();
        }
    }
    for (std::size_t f = 0; f < fields_.size(); ++f)
    {
        std::ostringstream os;
        os.precision(files_[f]->precision());
        os << std::setw(15) << std::left << view.time() << std::right;
        for (std::size_t k = 0; k < locations_.size(); ++k)
        {
            if (fields_[f] == "p") os << " " << std::setw(15) << p[k];
            else if (fields_[f] == "kernelSum") os << " " << std::setw(15) << sum[k];
            else os << " (" << U[k][0] << " " << U[k][1] << " " << U[k][2] << ")";
        }
        files_[f]->writeRow(os.str());
    }
}

} // namespace sph
