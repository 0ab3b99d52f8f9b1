#include "forces.H"

#include "tankShape.H"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph
{

namespace
{
// The point of side s of the box (at `offset`) under x.
vector sideFoot(const Tank& tank, int s, const vector& x, const vector& offset)
{
    const int a = s / 2;
    vector foot = x;
    foot[a] = (s % 2 ? tank.max[a] : tank.min[a]) + offset[a];
    return foot;
}

// The wall's point nearest x (in the tank's frame): on a shaped tank's section, or on the nearest
// wall side of a box (or a cylinder's end, where that is nearer).
vector wallFoot(const Tank& tank, const vector& x)
{
    vector best = x;
    double nearest = HUGE_VAL;
    if (tank.shape.type != TankShape::Type::box)
    {
        const double d = sectionWallDistance(tank, x);
        best = x - d * sectionWallNormal(tank, x);
        nearest = std::abs(d);
    }
    for (int s = tank.shape.type == TankShape::Type::box ? 0 : 4; s < 2 * tank.dimension; ++s)
    {
        if (tank.boundary[static_cast<std::size_t>(s)] != BoundaryType::wall) continue;
        const vector foot = sideFoot(tank, s, x, vector::Zero());
        if ((foot - x).norm() < nearest)
        {
            nearest = (foot - x).norm();
            best = foot;
        }
    }
    return best;
}
} // namespace

Forces::Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(name, dict, context)
{
    const auto& names = tankSideNames();
    for (const std::string& p : dict.getWordList("patches"))
    {
        if (p == wholeWallName)
        {
            sides_.push_back(wholeWallSide);
            continue;
        }
        const auto it = std::find(names.begin(), names.end(), p);
        if (it == names.end())
        {
            std::string valid;
            for (const auto& n : names) valid += " " + n;
            failKeyword(dict, "patches", "unknown patch '" + p + "': valid patches are" + valid + " " + wholeWallName);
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
    for (int s : sides_) os << " " << (s == wholeWallSide ? std::string(wholeWallName) : names[static_cast<std::size_t>(s)]);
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
    const bool shaped = tank.shape.type != TankShape::Type::box;
    for (int s : sides_)
    {
        if (s == wholeWallSide) continue;
        const std::string patch = tankSideNames()[static_cast<std::size_t>(s)];
        if (tank.boundary[static_cast<std::size_t>(s)] != BoundaryType::wall || s / 2 >= view.dimension())
            throw std::runtime_error("function object " + name() + ": patch " + patch + " is not a wall of this tank");
        if (shaped && s / 2 < 2)
            throw std::runtime_error("function object " + name() + ": patch " + patch + " is a side of the " +
                                     tankShapeName(tank) + " tank's bounding box, not of its wall: use patches (" +
                                     wholeWallName + ") (with box ((min) (max)) for a part of it)");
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
            const vector foot = s == wholeWallSide ? wallFoot(tank, xi - offset) + offset : sideFoot(tank, s, xi, offset);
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
