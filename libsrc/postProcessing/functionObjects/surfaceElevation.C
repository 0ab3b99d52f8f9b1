#include "surfaceElevation.H"

#include "particleInterpolation.H"

#include <iomanip>
#include <sstream>

namespace sph
{

SurfaceElevation::SurfaceElevation(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(name, dict, context)
{
    locations_ = readVectorList(dict, "gaugeLocations");
    minKernelSum_ = dict.getScalarOr("minKernelSum", 0.5);
    if (!(minKernelSum_ > 0 && minKernelSum_ < 1))
        failKeyword(dict, "minKernelSum", "expected a value in (0, 1)");
    file_ = std::make_unique<FunctionObjectFile>(outputDir() / "height", context.precision);
    std::ostringstream os;
    os.precision(12);  // the locations as the user wrote them
    for (std::size_t k = 0; k < locations_.size(); ++k)
        os << "# Gauge " << k << " (" << locations_[k][0] << " " << locations_[k][2] << ")\n";
    os << "#" << std::setw(14) << "Gauge";
    for (std::size_t k = 0; k < locations_.size(); ++k) os << std::setw(15) << k;
    os << "\n#" << std::setw(14) << "Time";
    file_->writeRow(os.str());
}

std::string SurfaceElevation::summary() const
{
    return std::to_string(locations_.size()) + " surface gauges in " + file_->path().string();
}

std::vector<double> SurfaceElevation::heights(const FlowView& view) const
{
    const ParticleInterpolation interpolation(view);
    const Tank& tank = view.tank();
    const vector offset = view.wallOffset();
    const double dy = view.kernel().h() / 10;
    const double y0 = tank.min[1], y1 = tank.max[1];
    const long n = static_cast<long>(std::ceil((y1 - y0) / dy));
    std::vector<double> result;
    for (const vector& g : locations_)
    {
        double height = y0;
        vector x = g + offset;
        double above = 0;  // the kernel sum one sample higher
        // From the top down: the first sample at or over the threshold is the highest one.
        for (long k = n; k >= 0; --k)
        {
            const double y = std::min(y1, y0 + static_cast<double>(k) * dy);
            x[1] = y + offset[1];
            const double s = interpolation.kernelSum(x);
            if (s >= minKernelSum_)
            {
                // The crossing between this sample and the one above it (none above the top).
                height = k == n ? y : y + dy * (s - minKernelSum_) / (s - above);
                break;
            }
            above = s;
        }
        result.push_back(height);
    }
    return result;
}

void SurfaceElevation::write(const FlowView& view)
{
    const auto h = heights(view);
    std::ostringstream os;
    os.precision(file_->precision());
    os << std::setw(15) << std::left << view.time() << std::right;
    for (double y : h) os << " " << std::setw(15) << y;
    file_->writeRow(os.str());
}

} // namespace sph
