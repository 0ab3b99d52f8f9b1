#include "forces.H"

#include <Eigen/Geometry>

#include <algorithm>
#include <sstream>

namespace sph
{

Forces::Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(name, dict, context)
{
    const auto& names = tankSideNames();
    for (const std::string& p : dict.getWordList("patches"))
    {
        const auto it = std::find(names.begin(), names.end(), p);
        if (it == names.end())
        {
            std::string valid;
            for (const auto& n : names) valid += " " + n;
            failKeyword(dict, "patches", "unknown patch '" + p + "': valid patches are" + valid);
        }
        sides_.push_back(static_cast<int>(it - names.begin()));
    }
    if (sides_.empty()) failKeyword(dict, "patches", "expected at least one patch");
    const auto c = dict.getVectorOr("CofR", {0, 0, 0});
    CofR_ = vector(c[0], c[1], c[2]);
    if (dict.found("box"))
    {
        const auto box = readVectorList(dict, "box");
        if (box.size() != 2) failKeyword(dict, "box", "expected two points ((min) (max))");
        boxMin_ = box[0];
        boxMax_ = box[1];
        hasBox_ = true;
    }
    const auto dir = outputDir();
    forceFile_ = std::make_unique<FunctionObjectFile>(dir / "force.dat", context.precision);
    momentFile_ = std::make_unique<FunctionObjectFile>(dir / "moment.dat", context.precision);
    std::ostringstream os;
    os.precision(12);
    os << "# CofR  : (" << CofR_[0] << " " << CofR_[1] << " " << CofR_[2] << ")\n# patches :";
    for (int s : sides_) os << " " << names[static_cast<std::size_t>(s)];
    os << "\n# Time\ttotal_x\ttotal_y\ttotal_z\tpressure_x\tpressure_y\tpressure_z\tviscous_x\tviscous_y\tviscous_z";
    forceFile_->writeRow("# Force\n" + os.str());
    momentFile_->writeRow("# Moment\n" + os.str());
}

std::string Forces::summary() const
{
    return "wall forces in " + forceFile_->path().string() + " and moment.dat";
}

void Forces::flush()
{
    forceFile_->flush();
    momentFile_->flush();
}

Forces::Result Forces::compute(const FlowView& view) const
{
    if (!view.hasWallForces())
        throw std::runtime_error("function object " + name() + ": the wall forces were not recorded at time " +
                                 std::to_string(view.time()));
    const Tank& tank = view.tank();
    for (int s : sides_)
    {
        if (tank.boundary[static_cast<std::size_t>(s)] != BoundaryType::wall || s / 2 >= view.dimension())
            throw std::runtime_error("function object " + name() + ": patch " + tankSideNames()[static_cast<std::size_t>(s)] +
                                     " is not a wall of this tank");
    }
    const vector offset = view.wallOffset();
    const vector centre = CofR_ + offset;
    Result r;
    for (std::size_t i = 0; i < view.size(); ++i)
    {
        const vector xi = view.position(i);
        for (int s : sides_)
        {
            const WallForce f = view.wallForce(i, s);
            if (f.pressure.isZero(0) && f.viscous.isZero(0)) continue;
            // The foot point of the particle on the wall, in the frame of the case.
            const int a = s / 2;
            vector foot = xi;
            foot[a] = (s % 2 ? tank.max[a] : tank.min[a]) + offset[a];
            if (hasBox_)
            {
                const vector local = foot - offset;
                bool inside = true;
                for (int b = 0; b < view.dimension(); ++b) inside = inside && local[b] >= boxMin_[b] && local[b] <= boxMax_[b];
                if (!inside) continue;
            }
            r.pressure += f.pressure;
            r.viscous += f.viscous;
            r.pressureMoment += (foot - centre).cross(f.pressure);
            r.viscousMoment += (foot - centre).cross(f.viscous);
        }
    }
    return r;
}

void Forces::write(const FlowView& view)
{
    const Result r = compute(view);
    auto row = [&](const vector& p, const vector& v, std::ostream& os) {
        const vector total = p + v;
        os << view.time();
        for (const vector* w : {&total, &p, &v})
            for (int a = 0; a < 3; ++a) os << "\t" << (*w)[a];
    };
    std::ostringstream f, m;
    f.precision(forceFile_->precision());
    m.precision(momentFile_->precision());
    row(r.pressure, r.viscous, f);
    row(r.pressureMoment, r.viscousMoment, m);
    forceFile_->writeRow(f.str());
    momentFile_->writeRow(m.str());
}

} // namespace sph
