// sloshSPH: units in brackets ("0.1 [mm]"), converted to SI. A small table of named units, combined
// with '*', '/', '^n' and parentheses ("m/s^2", "kg/m^3", "kg/(m*s)"); juxtaposition multiplies.
#include "dictionary.H"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sph
{

namespace
{

struct NamedUnit
{
    const char* name;
    double factor;  // value in this unit times factor = value in SI
};

constexpr double pi = 3.14159265358979323846;

constexpr NamedUnit unitTable[] = {
    {"m", 1},       {"mm", 1e-3},  {"cm", 1e-2},         {"km", 1e3},          {"um", 1e-6},
    {"s", 1},       {"ms", 1e-3},  {"min", 60},          {"h", 3600},          {"kg", 1},
    {"g", 1e-3},    {"N", 1},      {"Pa", 1},            {"kPa", 1e3},         {"MPa", 1e6},
    {"bar", 1e5},   {"Hz", 1},     {"rad", 1},           {"deg", pi / 180},    {"rpm", 2 * pi / 60},
    {"l", 1e-3},    {"K", 1},      {"J", 1},             {"W", 1},
};

std::string knownUnits()
{
    std::string list;
    for (const NamedUnit& u : unitTable) list += (list.empty() ? "" : " ") + std::string(u.name);
    return list;
}

// expression := factor { ('*' | '/' | juxtaposition) factor }
// factor     := primary [ '^' exponent ]
// primary    := name | number | '(' expression ')'
class UnitParser
{
public:
    explicit UnitParser(const std::string& text) : text_(text) {}

    double parse()
    {
        const double factor = expression();
        skipSpace();
        if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
        return factor;
    }

private:
    const std::string& text_;
    std::size_t pos_ = 0;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::invalid_argument("malformed unit '" + text_ + "': " + what);
    }

    void skipSpace()
    {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }

    char peek()
    {
        skipSpace();
        return pos_ < text_.size() ? text_[pos_] : '\0';
    }

    static bool startsPrimary(char c)
    {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '(' || c == '.';
    }

    double expression()
    {
        double value = factor();
        while (true)
        {
            const char c = peek();
            if (c == '*')
            {
                ++pos_;
                value *= factor();
            }
            else if (c == '/')
            {
                ++pos_;
                value /= factor();
            }
            else if (startsPrimary(c))
            {
                value *= factor();  // "kg m^-3"
            }
            else
            {
                return value;
            }
        }
    }

    double factor()
    {
        const double base = primary();
        if (peek() != '^') return base;
        ++pos_;
        skipSpace();
        const char* start = text_.c_str() + pos_;
        char* end = nullptr;
        const double exponent = std::strtod(start, &end);
        if (end == start) fail("expected an exponent after '^'");
        pos_ += static_cast<std::size_t>(end - start);
        return std::pow(base, exponent);
    }

    double primary()
    {
        const char c = peek();
        if (c == '(')
        {
            ++pos_;
            const double value = expression();
            if (peek() != ')') fail("missing ')'");
            ++pos_;
            return value;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.')
        {
            const char* start = text_.c_str() + pos_;
            char* end = nullptr;
            const double value = std::strtod(start, &end);
            // strtod reads nothing from "." followed by a letter ("m.s"): without this the parser would
            // not advance and loop forever.
            if (end == start)
                fail("'.' does not start a number here; to multiply units write '*' or a space, as in 'm*s'");
            pos_ += static_cast<std::size_t>(end - start);
            return value;  // "1/s"
        }
        const std::size_t start = pos_;
        while (pos_ < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
        if (pos_ == start) fail(c ? "unexpected '" + std::string(1, c) + "'" : std::string("a unit is missing"));
        const std::string name = text_.substr(start, pos_ - start);
        for (const NamedUnit& u : unitTable)
            if (name == u.name) return u.factor;
        throw std::invalid_argument("unknown unit '" + name + "' in '" + text_ + "'; known units are: " + knownUnits());
    }
};

} // namespace

double unitFactor(const std::string& unit)
{
    const auto first = unit.find_first_not_of(" \t");
    if (first == std::string::npos) return 1;  // "[]": dimensionless
    return UnitParser(unit).parse();
}

} // namespace sph
