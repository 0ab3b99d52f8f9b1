#include "tankMotion.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sph
{

namespace fs = std::filesystem;

TankMotion TankMotion::slowdHeave(double a0, double lambda, double omega, const vector& direction)
{
    TankMotion m;
    m.kind_ = Kind::slowdHeave;
    m.a0_ = a0;
    m.lambda_ = lambda;
    m.omega_ = omega;
    m.direction_ = direction.normalized();
    return m;
}

TankMotion TankMotion::harmonic(double amplitude, double omega, const vector& direction, Kind kind)
{
    TankMotion m;
    m.kind_ = kind;
    m.amplitude_ = amplitude;
    m.omega_ = omega;
    m.direction_ = direction.normalized();
    return m;
}

TankMotion TankMotion::read(const Dictionary& d, const vector& gravity, const fs::path& caseDir)
{
    const std::string type = d.getWordFrom("type", {"none", "harmonicHeave", "harmonicSway", "slowdHeave", "tabulated"});
    const vector up = gravity.norm() > 0 ? vector(-gravity.normalized()) : vector(vector::UnitY());
    auto directionOr = [&](const vector& fallback) {
        if (!d.found("direction")) return fallback;
        const auto v = d.getVector("direction");
        const vector dir(v[0], v[1], v[2]);
        if (dir.norm() == 0) throw IOError(d.file(), d.entry("direction").line, "direction", "expected a non-zero vector");
        return vector(dir.normalized());
    };
    TankMotion m;
    if (type == "none") return m;
    if (type == "harmonicHeave" || type == "harmonicSway")
    {
        const Kind k = type == "harmonicHeave" ? Kind::harmonicHeave : Kind::harmonicSway;
        m = harmonic(d.getScalar("amplitude"), d.getScalar("omega"), directionOr(k == Kind::harmonicHeave ? up : vector(vector::UnitX())), k);
    }
    else if (type == "slowdHeave")
    {
        m = slowdHeave(d.getScalar("a0"), d.getScalar("lambda"), d.getScalar("omega"), directionOr(up));
    }
    else
    {
        m.kind_ = Kind::tabulated;
        m.direction_ = directionOr(up);
        fs::path file = d.getWord("file");
        if (file.is_relative()) file = caseDir / file;
        m.tableFile_ = file.string();
        std::ifstream is(file);
        if (!is) throw IOError(d.file(), d.entry("file").line, "file", "cannot open the acceleration table " + file.string());
        std::string line;
        int lineNo = 0;
        while (std::getline(is, line))
        {
            ++lineNo;
            const auto hash = line.find('#');
            if (hash != std::string::npos) line.erase(hash);
            std::istringstream ls(line);
            double t, a;
            if (!(ls >> t)) continue;
            if (!(ls >> a)) throw IOError(file.string(), lineNo, "", "expected two columns: time acceleration");
            if (!m.tt_.empty() && t <= m.tt_.back()) throw IOError(file.string(), lineNo, "", "times must increase");
            m.tt_.push_back(t);
            m.ta_.push_back(a);
        }
        if (m.tt_.size() < 2) throw IOError(file.string(), lineNo, "", "the table needs at least two points");
        // Integrate the piecewise-linear acceleration exactly: velocity by the trapezoid rule,
        // displacement by the matching cubic.
        m.tu_.assign(m.tt_.size(), 0.0);
        m.tx_.assign(m.tt_.size(), 0.0);
        for (std::size_t k = 1; k < m.tt_.size(); ++k)
        {
            const double h = m.tt_[k] - m.tt_[k - 1];
            m.tu_[k] = m.tu_[k - 1] + 0.5 * h * (m.ta_[k - 1] + m.ta_[k]);
            m.tx_[k] = m.tx_[k - 1] + m.tu_[k - 1] * h + h * h * (m.ta_[k - 1] / 3 + m.ta_[k] / 6);
        }
    }
    return m;
}

std::size_t TankMotion::segment(double t) const
{
    if (t < tt_.front() || t > tt_.back())
    {
        throw std::runtime_error("time " + std::to_string(t) + " is outside the acceleration table " + tableFile_ + " ["
                                 + std::to_string(tt_.front()) + ", " + std::to_string(tt_.back()) + "]");
    }
    const auto it = std::upper_bound(tt_.begin(), tt_.end(), t);
    return std::min<std::size_t>(static_cast<std::size_t>(it - tt_.begin()), tt_.size() - 1) - 1;
}

double TankMotion::acceleration(double t) const
{
    switch (kind_)
    {
    case Kind::none: return 0;
    case Kind::harmonicHeave:
    case Kind::harmonicSway: return amplitude_ * omega_ * omega_ * std::cos(omega_ * t);
    case Kind::slowdHeave: return a0_ * std::exp(lambda_ * t) * std::cos(omega_ * t);
    case Kind::tabulated:
    {
        const std::size_t k = segment(t);
        const double s = (t - tt_[k]) / (tt_[k + 1] - tt_[k]);
        return (1 - s) * ta_[k] + s * ta_[k + 1];
    }
    }
    return 0;
}

double TankMotion::velocity(double t) const
{
    switch (kind_)
    {
    case Kind::none: return 0;
    case Kind::harmonicHeave:
    case Kind::harmonicSway: return amplitude_ * omega_ * std::sin(omega_ * t);
    case Kind::slowdHeave:
    {
        // integral of a0 e^{lt} cos(wt) from 0: a0 [e^{lt}(l cos + w sin) - l] / (l^2 + w^2)
        const double l = lambda_, w = omega_, s = l * l + w * w;
        return a0_ * (std::exp(l * t) * (l * std::cos(w * t) + w * std::sin(w * t)) - l) / s;
    }
    case Kind::tabulated:
    {
        const std::size_t k = segment(t);
        const double tau = t - tt_[k], h = tt_[k + 1] - tt_[k];
        const double slope = (ta_[k + 1] - ta_[k]) / h;
        return tu_[k] + ta_[k] * tau + 0.5 * slope * tau * tau;
    }
    }
    return 0;
}

double TankMotion::displacement(double t) const
{
    switch (kind_)
    {
    case Kind::none: return 0;
    case Kind::harmonicHeave:
    case Kind::harmonicSway: return amplitude_ * (1 - std::cos(omega_ * t));
    case Kind::slowdHeave:
    {
        // integral of the velocity above from 0
        const double l = lambda_, w = omega_, s = l * l + w * w;
        const double e = std::exp(l * t), c = std::cos(w * t), sn = std::sin(w * t);
        return a0_ / s * ((e * ((l * l - w * w) * c + 2 * l * w * sn) - (l * l - w * w)) / s - l * t);
    }
    case Kind::tabulated:
    {
        const std::size_t k = segment(t);
        const double tau = t - tt_[k], h = tt_[k + 1] - tt_[k];
        const double slope = (ta_[k + 1] - ta_[k]) / h;
        return tx_[k] + tu_[k] * tau + 0.5 * ta_[k] * tau * tau + slope * tau * tau * tau / 6;
    }
    }
    return 0;
}

MotionProperties readMotionProperties(const fs::path& caseDir, const vector& gravity)
{
    MotionProperties props;
    const fs::path file = caseDir / "constant/motionProperties";
    if (!fs::exists(file)) return props;  // no file: a tank at rest, solved in its own frame
    const Dictionary d = Dictionary::read(file);
    props.frame = d.getWordFrom("frame", {"inertial", "tank"}) == "inertial" ? Frame::inertial : Frame::tank;
    props.motion = TankMotion::read(d.subDict("motion"), gravity, caseDir);
    d.checkUnknownKeywords();
    return props;
}

} // namespace sph
