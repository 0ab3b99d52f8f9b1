#include "particleFieldSetter.H"

#include <muParser.h>

#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace sph
{

namespace
{

vector toVector(const std::array<double, 3>& a) { return vector(a[0], a[1], a[2]); }

std::string scoped(const Dictionary& d, const std::string& key) { return d.name().empty() ? key : d.name() + "/" + key; }

const char* componentNames[] = {"x", "y", "z"};

// A scalar entry: one quoted string is an expression, anything else a number (units allowed).
FieldExpression readScalarValue(const Dictionary& d, const std::string& key)
{
    const Dictionary::Entry& e = d.entry(key);
    FieldExpression v;
    v.file = e.file;
    v.line = e.line;
    v.keyword = scoped(d, key);
    if (e.value.size() == 1 && e.value[0].kind == Token::Kind::string)
    {
        v.isExpression = true;
        v.text = e.value[0].text;
    }
    else
    {
        v.constant = d.getScalar(key);
    }
    return v;
}

// U: (a b c) or (a b), each component a number or a quoted expression.
std::array<FieldExpression, 3> readVectorValue(const Dictionary& d, const std::string& key, int dimension)
{
    const Dictionary::Entry& e = d.entry(key);
    std::array<FieldExpression, 3> v;
    for (int c = 0; c < 3; ++c)
    {
        v[c].file = e.file;
        v[c].line = e.line;
        v[c].keyword = scoped(d, key) + " (" + componentNames[c] + " component)";
    }
    bool hasExpression = false;
    for (const Token& t : e.value) hasExpression = hasExpression || t.kind == Token::Kind::string;
    if (!hasExpression)
    {
        const vector u = toVector(d.getVector(key));
        for (int c = 0; c < 3; ++c) v[c].constant = u[c];
    }
    else
    {
        const std::string expected = "a vector (x y z) of numbers or quoted expressions, e.g. (\"sin(x)\" 0 0)";
        const bool bracketed = e.value.size() >= 2 && e.value.front().kind == Token::Kind::punctuation &&
                               e.value.front().text == "(" && e.value.back().kind == Token::Kind::punctuation &&
                               e.value.back().text == ")";
        const std::size_t items = bracketed ? e.value.size() - 2 : 0;
        if (!bracketed || (items != 2 && items != 3))
            throw IOError(e.file, e.line, scoped(d, key), "expected " + expected);
        for (std::size_t c = 0; c < items; ++c)
        {
            const Token& t = e.value[c + 1];
            v[c].line = t.line;
            if (t.kind == Token::Kind::string)
            {
                v[c].isExpression = true;
                v[c].text = t.text;
            }
            else if (t.kind == Token::Kind::number)
            {
                v[c].constant = t.number;
            }
            else
            {
                throw IOError(e.file, t.line, v[c].keyword, "found '" + t.text + "': expected " + expected);
            }
        }
    }
    // A 2D case keeps z = 0 (positions and velocities): a z velocity would be written and then ignored.
    if (dimension == 2 && (v[2].isExpression || v[2].constant != 0))
        throw IOError(v[2].file, v[2].line, v[2].keyword, "a 2D case has no z velocity: expected 0");
    return v;
}

FieldValues readFieldValues(const Dictionary& d, int dimension)
{
    FieldValues values;
    if (d.found("U")) values.U = readVectorValue(d, "U", dimension);
    if (d.found("p")) values.p = readScalarValue(d, "p");
    if (d.found("rho")) values.rho = readScalarValue(d, "rho");
    if (values.p && values.rho)
    {
        throw IOError(values.rho->file, values.rho->line, values.rho->keyword,
                      "both p and rho are given: the state equation p = c0^2 (rho - rho0) makes one follow from the "
                      "other; expected one of them");
    }
    d.checkUnknownKeywords();
    if (values.empty())
        throw IOError(d.file(), d.line(), d.name(), "no field value: expected U, p or rho");
    return values;
}

double positiveLength(const Dictionary& d, const std::string& key)
{
    const double r = d.getScalar(key);
    if (!(r > 0)) throw IOError(d.entry(key).file, d.entry(key).line, scoped(d, key), "expected a positive radius");
    return r;
}

} // namespace

bool SelectionRegion::contains(const vector& x, int dimension) const
{
    switch (shape)
    {
    case Shape::box:
        for (int a = 0; a < dimension; ++a)
            if (x[a] < min[a] || x[a] > max[a]) return false;
        return true;
    case Shape::circle:
    case Shape::sphere: return (x - centre).head(dimension).squaredNorm() <= radius * radius;
    case Shape::halfSpace: return (x - point).head(dimension).dot(normal.head(dimension)) >= 0;
    }
    return false;
}

SetParticleFieldsSpec readSetParticleFieldsDict(const Dictionary& dict, int dimension)
{
    SetParticleFieldsSpec spec;
    if (dict.found("variables"))
    {
        const Dictionary& v = dict.subDict("variables");
        for (const std::string& name : v.keys())
        {
            if (v.isDict(name))
                throw IOError(v.file(), v.entry(name).line, scoped(v, name), "expected a number or a quoted expression");
            spec.variables.emplace_back(name, readScalarValue(v, name));
        }
    }
    if (dict.found("defaultFieldValues")) spec.defaults = readFieldValues(dict.subDict("defaultFieldValues"), dimension);
    if (dict.found("regions"))
    {
        const Dictionary& regions = dict.subDict("regions");
        const std::vector<std::string> shapes = dimension == 2 ? std::vector<std::string>{"box", "circle", "halfSpace"}
                                                               : std::vector<std::string>{"box", "sphere", "halfSpace"};
        for (const std::string& name : regions.keys())
        {
            if (!regions.isDict(name))
                throw IOError(regions.file(), regions.entry(name).line, scoped(regions, name), "expected a region sub-dictionary");
            const Dictionary& r = regions.subDict(name);
            SelectionRegion region;
            region.name = name;
            const std::string type = r.getWordFrom("type", shapes);
            if (type == "box")
            {
                region.shape = SelectionRegion::Shape::box;
                region.min = toVector(r.getVector("min"));
                region.max = toVector(r.getVector("max"));
                for (int a = 0; a < dimension; ++a)
                    if (!(region.min[a] <= region.max[a]))
                        throw IOError(r.entry("max").file, r.entry("max").line, scoped(r, "max"),
                                      std::string("the box's max ") + componentNames[a] + " is below its min: expected min <= max");
            }
            else if (type == "halfSpace")
            {
                region.shape = SelectionRegion::Shape::halfSpace;
                region.point = toVector(r.getVector("point"));
                region.normal = toVector(r.getVector("normal"));
                if (dimension == 2) region.normal[2] = 0;
                const double n = region.normal.norm();
                if (!(n > 0) || !std::isfinite(n))
                    throw IOError(r.entry("normal").file, r.entry("normal").line, scoped(r, "normal"),
                                  "expected a non-zero normal (in the case's plane in 2D)");
                region.normal /= n;
            }
            else
            {
                region.shape = type == "circle" ? SelectionRegion::Shape::circle : SelectionRegion::Shape::sphere;
                region.centre = toVector(r.getVector("centre"));
                region.radius = positiveLength(r, "radius");
            }
            if (!r.isDict("fieldValues"))
            {
                r.checkUnknownKeywords();  // a misspelled fieldValues gets the right name suggested
                throw IOError(r.file(), r.line(), scoped(r, "fieldValues"), "missing: expected fieldValues { U ...; p ...; }");
            }
            region.values = readFieldValues(r.subDict("fieldValues"), dimension);
            spec.regions.push_back(region);
        }
    }
    dict.checkUnknownKeywords();
    if (spec.defaults.empty() && spec.regions.empty())
        throw IOError(dict.file(), 0, "defaultFieldValues", "nothing to set: expected defaultFieldValues or regions");
    return spec;
}

namespace
{

// The values an expression may read: one block of doubles whose addresses muparser keeps.
struct ExpressionScope
{
    double x = 0, y = 0, z = 0, Ux = 0, Uy = 0, Uz = 0, p = 0, rho = 0;
    std::map<std::string, double> constants;  // fixed before any expression is compiled
};

// One compiled expression, or a constant.
class CompiledValue
{
public:
    CompiledValue(const FieldExpression& value, ExpressionScope& scope) : value_(value)
    {
        if (!value.isExpression) return;
        parser_ = std::make_unique<mu::Parser>();
        try
        {
            parser_->DefineVar("x", &scope.x);
            parser_->DefineVar("y", &scope.y);
            parser_->DefineVar("z", &scope.z);
            parser_->DefineVar("Ux", &scope.Ux);
            parser_->DefineVar("Uy", &scope.Uy);
            parser_->DefineVar("Uz", &scope.Uz);
            parser_->DefineVar("p", &scope.p);
            parser_->DefineVar("rho", &scope.rho);
            for (auto& [name, v] : scope.constants) parser_->DefineConst(name, v);
            parser_->SetExpr(value.text);
            parser_->Eval();  // muparser parses on the first evaluation: a syntax error shows here
        }
        catch (const mu::Parser::exception_type& e)
        {
            throw IOError(value.file, value.line, value.keyword,
                          "bad expression \"" + value.text + "\": " + e.GetMsg());
        }
    }

    // The value at the scope's current particle; `where` describes the particle for errors.
    double evaluate(const std::string& where) const
    {
        if (!parser_) return value_.constant;
        double v = 0;
        try
        {
            v = parser_->Eval();
        }
        catch (const mu::Parser::exception_type& e)
        {
            throw IOError(value_.file, value_.line, value_.keyword,
                          "expression \"" + value_.text + "\" at " + where + ": " + e.GetMsg());
        }
        if (!std::isfinite(v))
        {
            std::ostringstream os;
            os << "expression \"" << value_.text << "\" is " << v << " at " << where << ": expected a finite value";
            throw IOError(value_.file, value_.line, value_.keyword, os.str());
        }
        return v;
    }

    const FieldExpression& source() const { return value_; }

private:
    FieldExpression value_;
    std::unique_ptr<mu::Parser> parser_;
};

struct CompiledFieldValues
{
    std::vector<CompiledValue> U;  // empty or 3
    std::unique_ptr<CompiledValue> p, rho;

    CompiledFieldValues(const FieldValues& values, ExpressionScope& scope)
    {
        if (values.U)
            for (const FieldExpression& c : *values.U) U.emplace_back(c, scope);
        if (values.p) p = std::make_unique<CompiledValue>(*values.p, scope);
        if (values.rho) rho = std::make_unique<CompiledValue>(*values.rho, scope);
    }
};

std::string describeParticle(std::size_t i, const vector& x)
{
    std::ostringstream os;
    os << "particle " << i << " (" << x[0] << " " << x[1] << " " << x[2] << ")";
    return os.str();
}

// Sets one block's values on particle i: all expressions see the values from before the block.
void applyBlock(const CompiledFieldValues& block, std::size_t i, ExpressionScope& scope, const TransportProperties& tp,
                ParticleSet& set)
{
    auto& x = set.positions();
    auto& U = set.vectorField("U");
    auto& p = set.scalarField("p");
    auto& rho = set.scalarField("rho");
    auto& m = set.scalarField("m");
    scope.x = x[i][0];
    scope.y = x[i][1];
    scope.z = x[i][2];
    scope.Ux = U[i][0];
    scope.Uy = U[i][1];
    scope.Uz = U[i][2];
    scope.p = p[i];
    scope.rho = rho[i];
    const std::string where = describeParticle(i, x[i]);
    if (!block.U.empty())
    {
        vector u;
        for (int c = 0; c < 3; ++c) u[c] = block.U[static_cast<std::size_t>(c)].evaluate(where);
        U[i] = u;
    }
    const CompiledValue* densitySource = nullptr;
    double newRho = rho[i];
    if (block.p)
    {
        newRho = tp.rho0 + block.p->evaluate(where) / (tp.c0 * tp.c0);
        densitySource = block.p.get();
    }
    if (block.rho)
    {
        newRho = block.rho->evaluate(where);
        densitySource = block.rho.get();
    }
    if (!densitySource) return;
    if (!(newRho > 0))
    {
        std::ostringstream os;
        os << "gives rho = " << newRho << " at " << where << ": expected a positive density (p > -rho0 c0^2 = "
           << -tp.rho0 * tp.c0 * tp.c0 << ")";
        const FieldExpression& s = densitySource->source();
        throw IOError(s.file, s.line, s.keyword, os.str());
    }
    // Each particle keeps its volume m / rho, the lattice cell it stands for.
    m[i] *= newRho / rho[i];
    rho[i] = newRho;
    p[i] = tp.pressure(newRho);
}

} // namespace

SetParticleFieldsResult applyParticleFields(const SetParticleFieldsSpec& spec, const ExpressionConstants& constants,
                                            ParticleSet& set)
{
    const TransportProperties& tp = constants.transport;
    const Tank& tank = constants.tank;
    const bool setsDensity = [&] {
        if (spec.defaults.p || spec.defaults.rho) return true;
        for (const auto& r : spec.regions)
            if (r.values.p || r.values.rho) return true;
        return false;
    }();
    if (setsDensity && !(tp.c0 > 0))
        throw std::invalid_argument("constant/transportProperties: c0 must be positive to relate p and rho");
    for (const char* f : {"U", "p", "rho", "m"})
        if (!set.hasScalar(f) && !set.hasVector(f))
            throw std::invalid_argument("particle set '" + set.name() + "' has no field " + f);
    set.checkSizes();

    ExpressionScope scope;
    auto& c = scope.constants;
    c["pi"] = std::acos(-1.0);
    c["t"] = constants.time;
    c["rho0"] = tp.rho0;
    c["c0"] = tp.c0;
    c["nu"] = tp.nu;
    c["gx"] = constants.g[0];
    c["gy"] = constants.g[1];
    c["gz"] = constants.g[2];
    c["g"] = constants.g.norm();
    c["dx"] = tank.dx;
    for (int a = 0; a < 3; ++a)
    {
        const std::string axis(1, static_cast<char>('X' + a));
        c["tankMin" + axis] = tank.min[a];
        c["tankMax" + axis] = tank.max[a];
        c[std::string("L") + static_cast<char>('x' + a)] = tank.max[a] - tank.min[a];
    }
    // Variables: each evaluated once, in file order, and then a constant for what follows.
    for (const auto& [name, value] : spec.variables)
    {
        if (c.count(name) || name == "x" || name == "y" || name == "z" || name == "Ux" || name == "Uy" ||
            name == "Uz" || name == "p" || name == "rho")
            throw IOError(value.file, value.line, value.keyword, "'" + name + "' is a built-in name: expected another name");
        const CompiledValue compiled(value, scope);
        c[name] = compiled.evaluate("(variables are evaluated once, not per particle)");
    }

    // Everything compiled first: a bad expression anywhere changes nothing.
    std::unique_ptr<CompiledFieldValues> defaults;
    if (!spec.defaults.empty()) defaults = std::make_unique<CompiledFieldValues>(spec.defaults, scope);
    std::vector<std::unique_ptr<CompiledFieldValues>> regions;
    for (const auto& r : spec.regions) regions.push_back(std::make_unique<CompiledFieldValues>(r.values, scope));

    SetParticleFieldsResult result;
    result.regionCounts.assign(spec.regions.size(), 0);
    const std::size_t N = set.size();
    const auto& x = set.positions();
    for (std::size_t i = 0; i < N; ++i)
    {
        if (defaults)
        {
            applyBlock(*defaults, i, scope, tp, set);
            ++result.defaulted;
        }
        for (std::size_t r = 0; r < spec.regions.size(); ++r)
        {
            if (!spec.regions[r].contains(x[i], tank.dimension)) continue;
            applyBlock(*regions[r], i, scope, tp, set);
            ++result.regionCounts[r];
        }
    }
    return result;
}

} // namespace sph
