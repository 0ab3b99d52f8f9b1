#include "energyBudget.H"

#include "caseProperties.H"
#include "dictionary.H"
#include "energyChannels.H"
#include "tankMotion.H"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sph
{

namespace fs = std::filesystem;

namespace
{

constexpr double notANumber = std::numeric_limits<double>::quiet_NaN();

// The columns the analysis needs: the built-in channels' (a run-time term registered in this program,
// e.g. by a test, is not required of a file that another program wrote).
const std::vector<std::string>& requiredColumns()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n{"time", "EM", "EC", "WN", "residual", "PN"};
        for (int c = 0; c < builtInChannels; ++c)
        {
            // Files written before the particle repulsion existed have no WN_repulsion; read from the
            // header like a run-time channel when it is there.
            if (c == int(Channel::repulsion)) continue;
            const std::string& w = channelNames()[static_cast<std::size_t>(c)];
            n.push_back(w);
            n.push_back("P" + w.substr(1));
        }
        return n;
    }();
    return names;
}

std::string powerOf(const std::string& work) { return "P" + work.substr(1); }

// The dissipation channels that count on their own beside WN (WV, WVturb, run-time physical ones).
std::vector<std::string> physicalChannels(const std::vector<std::string>& channels)
{
    std::vector<std::string> p;
    for (const auto& w : channels)
        if (w != "WN" && !isNumericalChannel(w)) p.push_back(w);
    return p;
}

// "WV + WVturb + WN" (or "PV + PVturb + PN"), the sum a closure, a total or D(t) names.
std::string dissipationSum(const std::vector<std::string>& channels, bool powers = false)
{
    std::string sum;
    for (const auto& w : physicalChannels(channels)) sum += (powers ? powerOf(w) : w) + " + ";
    return sum + (powers ? "PN" : "WN");
}

// A number that fills the whole field (strtod alone accepts "1.5abc").
bool parseNumber(const std::string& text, double& value)
{
    errno = 0;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end != text.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(value);
}

bool isBlank(const std::string& line)
{
    return line.find_first_not_of(" \t\r") == std::string::npos;
}

std::string formatNumber(double v, int precision = 10)
{
    std::ostringstream os;
    os << std::setprecision(precision) << v;
    return os.str();
}

// An empty CSV field for an undefined share.
std::string csvNumber(double v) { return std::isnan(v) ? std::string() : formatNumber(v); }

std::string percent(double share)
{
    if (std::isnan(share)) return "-";
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << 100 * share << " %";
    return os.str();
}

std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Enhanced-text titles for gnuplot (a bare '_' would subscript the rest of a word).
std::string plotTitle(const std::string& column)
{
    static const std::map<std::string, std::string> titles{
        {"WV", "-W_V"},
        {"WVturb", "-W_V^{turb}"},
        {"WN", "-W_N"},
        {"PV", "-P_V"},
        {"PVturb", "-P_V^{turb}"},
        {"PN", "-P_N"},
        {"PN_diffusion", "-P_{N,diffusion}"},
        {"PN_shifting", "-P_{N,shifting}"},
        {"PN_tensile", "-P_{N,tensile}"},
        {"PN_artificial", "-P_{N,artificial}"},
        {"PN_wall", "-P_{N,wall}"}};
    const auto it = titles.find(column);
    if (it != titles.end()) return it->second;
    if (column.rfind("PN_", 0) == 0) return "-P_{N," + column.substr(3) + "}";  // a run-time term's part
    return "-" + column;
}

} // namespace

// ------------------------------------------------------------------------------------------- series

bool EnergySeries::has(const std::string& name) const
{
    return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::size_t EnergySeries::index(const std::string& name) const
{
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::runtime_error("energy.dat has no column " + name);
    return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> EnergySeries::column(const std::string& name) const
{
    const std::size_t c = index(name);
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
}

EnergySeries readEnergyFile(const fs::path& file)
{
    std::ifstream is(file, std::ios::binary);
    if (!is) throw IOError(file.string(), 0, "", "cannot open the energy file");
    std::vector<std::string> lines;
    for (std::string line; std::getline(is, line);) lines.push_back(line);
    // The function object ends every row with its newline: a last line without one was cut short.
    is.clear();
    is.seekg(0, std::ios::end);
    const std::streamoff size = is.tellg();
    char lastChar = '\n';
    if (size > 0)
    {
        is.seekg(size - 1);
        is.get(lastChar);
    }
    const bool endsWithNewline = lastChar == '\n';
    int lastRowLine = 0;  // the last line that is not blank, 1-based
    for (std::size_t k = 0; k < lines.size(); ++k)
        if (!isBlank(lines[k])) lastRowLine = static_cast<int>(k) + 1;

    EnergySeries s;
    int lineNo = 0, headerLine = 0;
    std::vector<std::size_t> parts;  // the WN_* columns
    std::size_t iWN = 0;
    for (const std::string& line : lines)
    {
        ++lineNo;
        if (isBlank(line)) continue;
        const std::size_t first = line.find_first_not_of(" \t");
        if (headerLine == 0)
        {
            if (line[first] != '#')
                throw IOError(file.string(), lineNo, "", "expected the header line '# time EK EP ...' naming the columns");
            std::istringstream names(line.substr(first + 1));
            for (std::string name; names >> name;)
            {
                if (s.has(name)) throw IOError(file.string(), lineNo, "", "column " + name + " appears twice in the header");
                s.columns.push_back(name);
            }
            if (s.columns.empty() || s.columns[0] != "time")
                throw IOError(file.string(), lineNo, "", "the header's first column must be time");
            for (const auto& name : requiredColumns())
                if (!s.has(name)) throw IOError(file.string(), lineNo, "", "the header has no column " + name);
            for (const auto& name : s.columns)
                if (name.size() > 1 && name[0] == 'W' && !s.has(powerOf(name)))
                    throw IOError(file.string(), lineNo, powerOf(name),
                                  "the work column " + name + " has no power column " + powerOf(name)
                                      + ": each channel writes both");
            for (const auto& name : dissipationChannels(s))
                if (isNumericalChannel(name)) parts.push_back(s.index(name));
            iWN = s.index("WN");
            headerLine = lineNo;
            continue;
        }
        if (line[first] == '#') continue;  // a comment after the header

        // What a full disk or a killed writer leaves: the last row cut short, a prefix of a whole row (no
        // newline, too few columns, its last field part of a number). The rows before it are whole, so the
        // file stays usable without it; a bad row anywhere else, or any other damage, is an error.
        const bool lastRow = lineNo == lastRowLine;
        auto dropTornRow = [&](const std::string& what) {
            s.warnings.push_back(file.string() + ":" + std::to_string(lineNo) + ": dropped the last row, cut short (" + what
                                 + "): a run that stopped while writing it, e.g. on a full disk");
        };
        std::istringstream fields(line);
        std::vector<double> row;
        row.reserve(s.columns.size());
        std::size_t count = 0;
        std::string badField;  // the first field that is not a number
        for (std::string field; fields >> field; ++count)
        {
            double v = 0;
            if (count < s.columns.size() && !parseNumber(field, v))
            {
                badField = "column " + std::to_string(count + 1) + " (" + s.columns[count] + "): '" + field
                           + "' is not a finite number";
                fields >> std::ws;
                if (!lastRow || !fields.eof()) throw IOError(file.string(), lineNo, "", badField);
                ++count;
                break;
            }
            row.push_back(v);
        }
        if (count > s.columns.size())
            throw IOError(file.string(), lineNo, "",
                          "expected " + std::to_string(s.columns.size()) + " columns as in the header, found "
                              + std::to_string(count));
        if (lastRow && !endsWithNewline)
        {
            dropTornRow(badField.empty() ? "no newline at its end" : badField);
            continue;
        }
        if (!badField.empty())
        {
            dropTornRow(badField);
            continue;
        }
        if (count < s.columns.size())
        {
            const std::string what = "expected " + std::to_string(s.columns.size()) + " columns as in the header, found "
                                     + std::to_string(count);
            if (!lastRow) throw IOError(file.string(), lineNo, "", what);
            dropTornRow(what);
            continue;
        }
        // WN is the sum of its parts (to the file's printed digits: 1e-4 is safe for 5 digits and more):
        // otherwise a numerical channel not named WN_<term> would count twice in the total.
        double sum = 0, scale = std::abs(row[iWN]);
        for (std::size_t c : parts)
        {
            sum += row[c];
            scale += std::abs(row[c]);
        }
        if (std::abs(row[iWN] - sum) > 1e-4 * scale)
            throw IOError(file.string(), lineNo, "WN",
                          "WN = " + formatNumber(row[iWN]) + " is not the sum of the WN_* columns (" + formatNumber(sum)
                              + "): a numerical channel must be named WN_<term>");
        if (!s.rows.empty() && row[0] < s.rows.back()[0])
            throw IOError(file.string(), lineNo, "",
                          "time " + formatNumber(row[0]) + " goes back from " + formatNumber(s.rows.back()[0]));
        // A forced last row at the time of a regular one: the later row wins, as across restarts.
        if (!s.rows.empty() && row[0] == s.rows.back()[0]) s.rows.back() = std::move(row);
        else s.rows.push_back(std::move(row));
    }
    if (headerLine == 0) throw IOError(file.string(), lineNo, "", "empty energy file: no header line");

    EnergySource source;
    source.file = file;
    source.rows = s.rows.size();
    if (!s.rows.empty())
    {
        source.tFirst = s.rows.front()[0];
        source.tLast = s.rows.back()[0];
    }
    s.sources.push_back(source);
    return s;
}

namespace
{
// A column that files written before its channel existed lack, where its absence means the channel
// was zero: the particle repulsion's (a run started before the term and resumed after it).
bool absentMeansZero(const std::string& column)
{
    const std::string& w = channelNames()[static_cast<std::size_t>(Channel::repulsion)];
    return column == w || column == powerOf(w);
}

// `rows` of `from`'s columns rewritten in `to`'s, every column of `to` not in `from` zero; false when
// a column of `from` is not in `to`, or one of `to` is missing from `from` and may not be.
bool remapColumns(std::vector<std::vector<double>>& rows, const std::vector<std::string>& from,
                  const std::vector<std::string>& to)
{
    std::vector<std::size_t> source(to.size(), from.size());
    for (std::size_t c = 0; c < to.size(); ++c)
    {
        const auto at = std::find(from.begin(), from.end(), to[c]);
        if (at != from.end()) source[c] = static_cast<std::size_t>(at - from.begin());
        else if (!absentMeansZero(to[c])) return false;
    }
    for (const auto& name : from)
        if (std::find(to.begin(), to.end(), name) == to.end()) return false;
    for (auto& row : rows)
    {
        std::vector<double> r(to.size(), 0.0);
        for (std::size_t c = 0; c < to.size(); ++c)
            if (source[c] < from.size()) r[c] = row[source[c]];
        row = std::move(r);
    }
    return true;
}
}

void mergeEnergySeries(EnergySeries& merged, const EnergySeries& laterIn)
{
    if (merged.columns.empty()) merged.columns = laterIn.columns;
    const fs::path laterFile = laterIn.sources.empty() ? fs::path() : laterIn.sources.front().file;
    // A folder written by a build that has a channel the other lacks (absentMeansZero): both in the
    // wider set of columns, the missing channel zero.
    EnergySeries later = laterIn;
    if (later.columns != merged.columns)
    {
        if (later.columns.size() > merged.columns.size())
        {
            if (remapColumns(merged.rows, merged.columns, later.columns)) merged.columns = later.columns;
        }
        else if (remapColumns(later.rows, later.columns, merged.columns))
            later.columns = merged.columns;
    }
    if (later.columns != merged.columns)
    {
        const std::string firstFile = merged.sources.empty() ? std::string("the first file")
                                                             : merged.sources.front().file.string();
        throw IOError(laterFile.string(), 1, "", "the columns differ from those of " + firstFile);
    }
    std::size_t replaced = 0;
    if (!later.rows.empty())
    {
        // Times are printed with 12 digits: a restart time read back from its folder name may differ from
        // the accumulated time of the earlier run in the last digits.
        const double t0 = later.rows.front()[0];
        const double tol = 1e-9 * std::abs(t0);
        const auto keep = std::find_if(merged.rows.begin(), merged.rows.end(),
                                       [&](const std::vector<double>& r) { return r[0] >= t0 - tol; });
        replaced = static_cast<std::size_t>(merged.rows.end() - keep);
        merged.rows.erase(keep, merged.rows.end());
        merged.rows.insert(merged.rows.end(), later.rows.begin(), later.rows.end());
    }
    for (EnergySource source : later.sources)
    {
        source.replaced = replaced;
        replaced = 0;
        merged.sources.push_back(source);
    }
    merged.warnings.insert(merged.warnings.end(), later.warnings.begin(), later.warnings.end());
}

EnergySeries readEnergySeries(const fs::path& functionDir)
{
    if (!fs::is_directory(functionDir))
        throw IOError(functionDir.string(), 0, "",
                      "no such folder: the case has no output of an energy function object of this name "
                      "(system/controlDict: functions { <name> { type energy; } })");
    std::vector<std::pair<double, fs::path>> folders;
    for (const auto& entry : fs::directory_iterator(functionDir))
    {
        double t = 0;
        if (entry.is_directory() && parseNumber(entry.path().filename().string(), t)) folders.emplace_back(t, entry.path());
    }
    std::sort(folders.begin(), folders.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

    EnergySeries merged;
    for (const auto& [t, folder] : folders)
    {
        const fs::path file = folder / "energy.dat";
        if (!fs::exists(file))
        {
            merged.warnings.push_back("no energy.dat in " + folder.string() + ": skipped");
            continue;
        }
        mergeEnergySeries(merged, readEnergyFile(file));
    }
    if (merged.sources.empty()) throw IOError(functionDir.string(), 0, "", "no <startTime>/energy.dat in this folder");
    if (merged.rows.empty()) throw IOError(merged.sources.back().file.string(), 0, "", "no rows in the energy files");

    const auto& first = merged.rows.front();
    bool worksAtZero = true;
    for (const auto& w : dissipationChannels(merged)) worksAtZero = worksAtZero && first[merged.index(w)] == 0;
    worksAtZero = worksAtZero && first[merged.index("Wext")] == 0;
    if (!worksAtZero)
        merged.warnings.push_back("the first row (t = " + formatNumber(first[0])
                                  + ") has non-zero works: the output of the run's start is missing, so works and "
                                    "energies are taken relative to that row");
    return merged;
}

// ------------------------------------------------------------------------------------------ budget

const std::vector<std::string>& dissipationChannels()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n(channelNames().begin() + 1, channelNames().end());
        n.push_back("WN");
        return n;
    }();
    return names;
}

bool isNumericalChannel(const std::string& work) { return work.rfind("WN_", 0) == 0; }

std::vector<std::string> dissipationChannels(const EnergySeries& series)
{
    std::vector<std::string> names;
    for (const auto& c : series.columns)
        if (c.size() > 1 && c[0] == 'W' && c != "Wext" && c != "WN" && series.has(powerOf(c))) names.push_back(c);
    names.push_back("WN");
    return names;
}

EnergyBudget computeEnergyBudget(const EnergySeries& s)
{
    if (s.rows.empty()) throw std::runtime_error("the energy series has no rows");
    const auto& first = s.rows.front();
    const auto& last = s.rows.back();
    const std::size_t iWext = s.index("Wext"), iEM = s.index("EM"), iEC = s.index("EC"), iRes = s.index("residual");
    const std::vector<std::string> channels = dissipationChannels(s);

    EnergyBudget b;
    b.tStart = first[0];
    b.tEnd = last[0];
    b.wextEnd = last[iWext] - first[iWext];
    b.dEM = last[iEM] - first[iEM];
    b.dEC = last[iEC] - first[iEC];
    // first - last rather than -(last - first): a channel that is off shows 0, not -0.
    for (const auto& w : physicalChannels(channels)) b.dissipatedTotal += first[s.index(w)] - last[s.index(w)];
    b.dissipatedTotal += first[s.index("WN")] - last[s.index("WN")];
    const double E0 = first[iEM] + first[iEC];
    for (const auto& r : s.rows)
    {
        b.wextMaxAbs = std::max(b.wextMaxAbs, std::abs(r[iWext] - first[iWext]));
        b.energyChangeMaxAbs = std::max(b.energyChangeMaxAbs, std::abs(r[iEM] + r[iEC] - E0));
        if (std::abs(r[iRes]) > b.residualMaxAbs)
        {
            b.residualMaxAbs = std::abs(r[iRes]);
            b.residualMaxTime = r[0];
        }
    }
    for (const auto& name : channels)
    {
        const std::size_t c = s.index(name);
        ChannelShare ch;
        ch.name = name;
        ch.dissipated = first[c] - last[c];
        ch.share = b.dissipatedTotal != 0 ? ch.dissipated / b.dissipatedTotal : notANumber;
        b.channels.push_back(ch);
    }
    // Without external work (a tank at rest) the residual is measured against what the energy did.
    if (b.wextMaxAbs > 0)
    {
        b.residualReference = "max|Wext|";
        b.residualRelative = b.residualMaxAbs / b.wextMaxAbs;
    }
    else if (b.energyChangeMaxAbs > 0)
    {
        b.residualReference = "max|EM+EC-EM0-EC0|";
        b.residualRelative = b.residualMaxAbs / b.energyChangeMaxAbs;
    }
    else
    {
        b.residualReference = "none";
        b.residualRelative = notANumber;
    }
    return b;
}

// ------------------------------------------------------------------------------------------ events

std::vector<double> dissipationRate(const EnergySeries& s)
{
    std::vector<std::size_t> powers;
    for (const auto& w : physicalChannels(dissipationChannels(s))) powers.push_back(s.index(powerOf(w)));
    powers.push_back(s.index("PN"));
    std::vector<double> D;
    D.reserve(s.size());
    for (const auto& r : s.rows)
    {
        double sum = 0;  // in the order PV + PVturb + PN of before, to the last bit
        for (std::size_t c : powers) sum += r[c];
        D.push_back(-sum);
    }
    return D;
}

double workAt(const EnergySeries& s, const std::string& work, double t)
{
    if (s.rows.empty()) throw std::runtime_error("the energy series has no rows");
    const std::size_t w = s.index(work), p = s.index(powerOf(work));
    if (t <= s.rows.front()[0]) return s.rows.front()[w];
    if (t >= s.rows.back()[0]) return s.rows.back()[w];
    const auto next = std::upper_bound(s.rows.begin(), s.rows.end(), t,
                                       [](double value, const std::vector<double>& r) { return value < r[0]; });
    const auto& r1 = *next;
    const auto& r0 = *(next - 1);
    const double h = r1[0] - r0[0], x = (t - r0[0]) / h;
    const double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
    const double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
    return h00 * r0[w] + h10 * h * r0[p] + h01 * r1[w] + h11 * h * r1[p];
}

ImpactEvents findImpactEvents(const EnergySeries& s, double fraction, const EnergyBudget& budget, double release,
                              double mergeGap)
{
    if (!(mergeGap >= 0))
        throw std::runtime_error("the event merge gap must be a non-negative time; found " + formatNumber(mergeGap));
    if (!(fraction > 0 && fraction < 1))
        throw std::runtime_error("the event threshold must be a fraction of the largest dissipation rate, between 0 and 1; found "
                                 + formatNumber(fraction));
    if (!(release > 0 && release <= 1))
        throw std::runtime_error("the event release level must be a fraction of the threshold, in (0, 1]; found "
                                 + formatNumber(release));
    ImpactEvents result;
    result.fraction = fraction;
    result.release = release;
    result.mergeGap = mergeGap;
    result.channels = dissipationChannels(s);
    const std::vector<double> D = dissipationRate(s);
    const std::size_t n = D.size();
    if (n == 0) return result;
    const auto maxIt = std::max_element(D.begin(), D.end());
    result.maxRate = *maxIt;
    result.maxRateTime = s.time(static_cast<std::size_t>(maxIt - D.begin()));
    result.threshold = fraction * result.maxRate;
    if (!(result.maxRate > 0)) return result;  // nothing dissipates: no events
    const double thr = result.threshold, low = release * thr;

    // Where D crosses the level thr between rows a and a + 1.
    auto crossing = [&](std::size_t a, double thr) {
        const double ta = s.time(a), tb = s.time(a + 1);
        return ta + (thr - D[a]) / (D[a + 1] - D[a]) * (tb - ta);
    };
    // The vertex of the parabola through rows k - 1, k, k + 1 (any spacing).
    auto peakTime = [&](std::size_t k) {
        if (k == 0 || k + 1 >= n) return s.time(k);
        const double x1 = s.time(k - 1) - s.time(k), x3 = s.time(k + 1) - s.time(k);
        const double y1 = D[k - 1] - D[k], y3 = D[k + 1] - D[k];
        // y = A x^2 + B x through (x1, y1), (0, 0), (x3, y3).
        const double A = (y1 / x1 - y3 / x3) / (x1 - x3);
        const double B = y1 / x1 - A * x1;
        if (!(A < 0)) return s.time(k);
        const double xv = std::clamp(-B / (2 * A), x1, x3);
        return s.time(k) + xv;
    };

    for (std::size_t i = 0; i < n;)
    {
        if (!(D[i] > thr))
        {
            ++i;
            continue;
        }
        // Opens where D rises through the threshold, closes only where it falls through the lower
        // release level: an impact's ringing around the threshold stays one event.
        ImpactEvent ev;
        ev.start = i == 0 ? s.time(0) : crossing(i - 1, thr);
        std::size_t j = i, peak = i;
        for (; j < n && D[j] > low; ++j)
            if (D[j] > D[peak]) peak = j;
        ev.end = j == n ? s.time(n - 1) : crossing(j - 1, low);
        ev.truncated = i == 0 || j == n;
        ev.peakRate = D[peak];
        ev.peakTime = peakTime(peak);
        i = j;
        // Bursts closer than mergeGap to the event before are part of it.
        if (!result.events.empty() && ev.start - result.events.back().end < mergeGap)
        {
            ImpactEvent& last = result.events.back();
            last.end = ev.end;
            last.truncated = last.truncated || ev.truncated;
            if (ev.peakRate > last.peakRate)
            {
                last.peakRate = ev.peakRate;
                last.peakTime = ev.peakTime;
            }
            continue;
        }
        result.events.push_back(ev);
    }
    for (ImpactEvent& ev : result.events)
    {
        for (const auto& name : result.channels)
            ev.dissipated.push_back(workAt(s, name, ev.start) - workAt(s, name, ev.end));
        for (const auto& name : physicalChannels(result.channels))
            ev.total += workAt(s, name, ev.start) - workAt(s, name, ev.end);
        ev.total += workAt(s, "WN", ev.start) - workAt(s, "WN", ev.end);
        ev.share = budget.dissipatedTotal != 0 ? ev.total / budget.dissipatedTotal : notANumber;
        result.share += ev.share;
    }
    if (result.events.empty()) result.share = 0;
    return result;
}

// ------------------------------------------------------------------------------------------ reports

void printEnergyBudget(std::ostream& os, const EnergyBudget& b)
{
    const auto flags = os.flags();
    const auto precision = os.precision();
    os << std::setprecision(6);
    auto line = [&](const std::string& label, double value, const std::string& note = "") {
        os << "    " << std::left << std::setw(22) << label << std::right << std::setw(14) << value;
        if (!note.empty()) os << "  " << note;
        os << "\n";
    };
    os << "Energy budget from t = " << b.tStart << " to " << b.tEnd << " s (energies in J, J/m in 2D)\n\n";
    os << "External work\n";
    line("Wext(end)", b.wextEnd, "put in by the tank motion");
    line("max|Wext|", b.wextMaxAbs, "over time");
    os << "\n" << std::left << std::setw(40) << "Dissipated (-W at the end)" << std::right << std::setw(10) << "share"
       << "\n";
    auto channelLine = [&](const std::string& label, double dissipated, double share) {
        os << "    " << std::left << std::setw(22) << label << std::right << std::setw(14) << dissipated << std::setw(10)
           << percent(share) << "\n";
    };
    // The seed model's channels, then (under their own heading) the devices beyond it, which the WN sum
    // and the total include.
    double deviceSum = 0, deviceShare = 0;
    bool devices = false;
    for (const auto& ch : b.channels)
    {
        if (isDeviceChannel(ch.name))
        {
            devices = true;
            continue;
        }
        channelLine(ch.name == "WN" ? ch.name + " (sum)" : ch.name, ch.dissipated, ch.share);
    }
    channelLine("total", b.dissipatedTotal, b.dissipatedTotal != 0 ? 1.0 : notANumber);
    if (devices)
    {
        os << "\nDevices beyond the model (in WN and the total; their work is not the flow's)\n";
        for (const auto& ch : b.channels)
        {
            if (!isDeviceChannel(ch.name)) continue;
            channelLine(ch.name, ch.dissipated, ch.share);
            deviceSum += ch.dissipated;
            deviceShare += std::isnan(ch.share) ? 0 : ch.share;
        }
        channelLine("devices (sum)", deviceSum, b.dissipatedTotal != 0 ? deviceShare : notANumber);
    }
    os << "\nEnergy change\n";
    line("EM(end) - EM0", b.dEM);
    line("EC(end) - EC0", b.dEC);
    std::vector<std::string> names;
    for (const auto& ch : b.channels) names.push_back(ch.name);
    os << "\nClosure: residual = (EM + EC - EM0 - EC0) - Wext - (" << dissipationSum(names) << ")\n";
    line("max|residual|", b.residualMaxAbs, "at t = " + formatNumber(b.residualMaxTime, 6));
    if (b.residualReference == "none")
        os << "    no external work and no energy change: no reference for the residual\n";
    else
        line("relative", b.residualRelative,
             "of " + b.residualReference + (b.residualReference == "max|Wext|" ? "" : " (no external work)"));
    os.flags(flags);
    os.precision(precision);
}

void printImpactEvents(std::ostream& os, const ImpactEvents& e)
{
    const auto flags = os.flags();
    const auto precision = os.precision();
    os << std::setprecision(6);
    os << "Impact events: D(t) = -(" << dissipationSum(e.channels, true) << ") above " << e.threshold << " W (" << 100 * e.fraction
       << " % of max D = " << e.maxRate << " at t = " << e.maxRateTime << "), until it falls below "
       << e.release * e.threshold << " W" << (e.mergeGap > 0 ? ", bursts under " + formatNumber(e.mergeGap) + " s apart merged" : std::string())
       << "\n";
    if (e.events.empty())
    {
        os << "    none\n";
    }
    else
    {
        os << "    " << std::setw(3) << "#" << std::setw(12) << "start" << std::setw(12) << "end" << std::setw(12)
           << "peak" << std::setw(13) << "D(peak)" << std::setw(13) << "dissipated" << std::setw(10) << "share\n";
        for (std::size_t k = 0; k < e.events.size(); ++k)
        {
            const ImpactEvent& ev = e.events[k];
            os << "    " << std::setw(3) << k + 1 << std::setw(12) << ev.start << std::setw(12) << ev.end
               << std::setw(12) << ev.peakTime << std::setw(13) << ev.peakRate << std::setw(13) << ev.total
               << std::setw(10) << percent(ev.share)
               << (ev.truncated ? "  (cut by the start or the end of the output)" : "") << "\n";
        }
        os << "\n    dissipated per channel\n    " << std::setw(3) << "#";
        for (const auto& name : e.channels) os << std::setw(14) << name;
        os << "\n";
        for (std::size_t k = 0; k < e.events.size(); ++k)
        {
            os << "    " << std::setw(3) << k + 1;
            for (double d : e.events[k].dissipated) os << std::setw(14) << d;
            os << "\n";
        }
        os << "    all events: " << percent(e.share) << " of the dissipation\n";
    }
    os.flags(flags);
    os.precision(precision);
}

void writeBudgetCsv(const fs::path& file, const EnergyBudget& b)
{
    std::ofstream os(file);
    if (!os) throw IOError(file.string(), 0, "", "cannot open for writing");
    std::vector<std::string> names;
    for (const auto& ch : b.channels) names.push_back(ch.name);
    os << "quantity,value,share,note\n";
    os << "tStart," << formatNumber(b.tStart) << ",,s\n";
    os << "tEnd," << formatNumber(b.tEnd) << ",,s\n";
    os << "Wext_end," << formatNumber(b.wextEnd) << ",,external work put in at the end\n";
    os << "Wext_maxAbs," << formatNumber(b.wextMaxAbs) << ",,max over time of |Wext|\n";
    for (const auto& ch : b.channels)
        os << "dissipated_" << ch.name << "," << formatNumber(ch.dissipated) << "," << csvNumber(ch.share) << ","
           << (ch.name == "WN" ? "sum of the WN parts" : isDeviceChannel(ch.name) ? "a device beyond the model" : "") << "\n";
    os << "dissipated_total," << formatNumber(b.dissipatedTotal) << ","
       << csvNumber(b.dissipatedTotal != 0 ? 1.0 : notANumber) << ",-(" << dissipationSum(names) << ")\n";
    os << "dEM," << formatNumber(b.dEM) << ",,EM(end) - EM0\n";
    os << "dEC," << formatNumber(b.dEC) << ",,EC(end) - EC0\n";
    os << "residual_maxAbs," << formatNumber(b.residualMaxAbs) << ",,at t = " << formatNumber(b.residualMaxTime) << "\n";
    os << "residual_relative," << csvNumber(b.residualRelative) << ",,relative to " << b.residualReference << "\n";
    if (!os) throw IOError(file.string(), 0, "", "write failed");
}

void writeEventsCsv(const fs::path& file, const ImpactEvents& e)
{
    std::ofstream os(file);
    if (!os) throw IOError(file.string(), 0, "", "cannot open for writing");
    os << "event,start,end,peakTime,peakRate,threshold,truncated";
    for (const auto& name : e.channels) os << ",dissipated_" << name;
    os << ",dissipated_total,share\n";
    for (std::size_t k = 0; k < e.events.size(); ++k)
    {
        const ImpactEvent& ev = e.events[k];
        os << k + 1 << "," << formatNumber(ev.start) << "," << formatNumber(ev.end) << "," << formatNumber(ev.peakTime)
           << "," << formatNumber(ev.peakRate) << "," << formatNumber(e.threshold) << "," << (ev.truncated ? 1 : 0);
        for (double d : ev.dissipated) os << "," << formatNumber(d);
        os << "," << formatNumber(ev.total) << "," << csvNumber(ev.share) << "\n";
    }
    if (!os) throw IOError(file.string(), 0, "", "write failed");
}

// ------------------------------------------------------------------------------------------- plots

TankAccelerationCurve tankAcceleration(const fs::path& caseDir, const EnergySeries& s, std::vector<std::string>& warnings)
{
    TankAccelerationCurve curve;
    if (!fs::exists(caseDir / "constant/motionProperties")) return curve;
    try
    {
        const vector g = readGravity(caseDir);
        const MotionProperties props = readMotionProperties(caseDir, g);
        if (props.motion.kind() == TankMotion::Kind::none) return curve;
        const double gNorm = g.norm();
        const double scale = gNorm > 0 ? 1 / gNorm : 1;
        if (!(gNorm > 0)) curve.label = "a(t) [m/s^2]";
        curve.values.reserve(s.size());
        for (const auto& r : s.rows)
        {
            double a = notANumber;
            try
            {
                a = props.motion.acceleration(r[0]) * scale;
            }
            catch (const std::exception&)
            {
                // A time outside a tabulated motion: leave a gap in the curve.
            }
            curve.values.push_back(a);
        }
    }
    catch (const std::exception& e)
    {
        curve.values.clear();
        warnings.push_back(std::string("cannot read the tank motion, so the dissipation plot has no acceleration axis:\n")
                           + e.what());
    }
    return curve;
}

void writeBudgetPlotFiles(const fs::path& dir, const EnergySeries& s, const ImpactEvents& events,
                          const TankAccelerationCurve& acceleration)
{
    // budgetSeries.dat: the curves of both plots, merged over the restarts.
    const auto& first = s.rows.front();
    const std::size_t iEM = s.index("EM"), iEC = s.index("EC");
    const double E0 = first[iEM] + first[iEC];
    // WV, WVturb, any run-time physical channel, WN; their powers.
    const std::vector<std::string> channels = dissipationChannels(s);
    std::vector<std::string> works = physicalChannels(channels), powers;
    works.push_back("WN");
    for (const auto& w : works) powers.push_back(powerOf(w));
    // The parts of P_N that are not identically 0: a switched-off term leaves its channel at exactly 0.
    std::vector<std::string> parts;
    for (const auto& w : channels)
    {
        if (!isNumericalChannel(w)) continue;
        const std::string p = powerOf(w);
        const std::size_t i = s.index(p);
        if (std::any_of(s.rows.begin(), s.rows.end(), [&](const std::vector<double>& r) { return r[i] != 0; }))
            parts.push_back(p);
    }
    const std::vector<double> D = dissipationRate(s);
    const bool hasAcceleration = !acceleration.values.empty();

    const fs::path data = dir / "budgetSeries.dat";
    {
        std::ofstream os(data);
        if (!os) throw IOError(data.string(), 0, "", "cannot open for writing");
        os << std::setprecision(10);
        os << "# time\tdE\tWext";
        for (const auto& w : works) os << "\t-" << w;
        os << "\tresidual\tD";
        for (const auto& p : powers) os << "\t-" << p;
        for (const auto& p : parts) os << "\t-" << p;
        if (hasAcceleration) os << "\ta";
        os << "\n";
        const std::size_t iWext = s.index("Wext"), iRes = s.index("residual");
        for (std::size_t k = 0; k < s.size(); ++k)
        {
            const auto& r = s.rows[k];
            os << r[0] << "\t" << r[iEM] + r[iEC] - E0 << "\t" << r[iWext] - first[iWext];
            for (const auto& w : works) os << "\t" << -(r[s.index(w)] - first[s.index(w)]);
            os << "\t" << r[iRes] << "\t" << D[k];
            for (const auto& p : powers) os << "\t" << -r[s.index(p)];
            for (const auto& p : parts) os << "\t" << -r[s.index(p)];
            if (hasAcceleration)
            {
                const double a = acceleration.values[k];
                if (std::isnan(a)) os << "\tNaN";
                else os << "\t" << a;
            }
            os << "\n";
        }
        if (!os) throw IOError(data.string(), 0, "", "write failed");
    }

    const fs::path script = dir / "budget.gp";
    std::ofstream gp(script);
    if (!gp) throw IOError(script.string(), 0, "", "cannot open for writing");
    gp << std::setprecision(10);
    gp << "# sloshSPH energyBudget: the energy budget plots of this folder (generated; run `gnuplot budget.gp` here).\n"
       << "#   -P_ext + dE_M/dt + dE_C/dt = P_V + P_V^turb + P_N\n"
       << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
       << "    set terminal pngcairo size 1280,760 enhanced font \"Sans,12\"\n"
       << "} else {\n"
       << "    set terminal png size 1280,760\n"
       << "}\n"
       << "series = \"budgetSeries.dat\"\n"
       << "set datafile missing \"NaN\"\n"
       << "set grid\n"
       << "set key outside right top\n"
       << "set xlabel \"t [s]\"\n";
    if (s.size() > 1) gp << "set xrange [" << s.rows.front()[0] << ":" << s.rows.back()[0] << "]\n";
    // The impact events, shaded behind the curves of both plots.
    int object = 1;
    for (const ImpactEvent& ev : events.events)
        gp << "set object " << object++ << " rect from first " << ev.start << ", graph 0 to first " << ev.end
           << ", graph 1 behind fillcolor rgb \"#e8e8e8\" fillstyle solid noborder\n";

    // WV red, WVturb orange, WN green; a run-time physical channel takes the parts' colours.
    const char* colours[] = {"#d62728", "#ff7f0e"};
    const char* partColours[] = {"#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
    auto colour = [&](std::size_t k) {
        return k + 1 == works.size() ? "#2ca02c" : k < 2 ? colours[k] : partColours[(k - 2) % 5];
    };
    gp << "\nset output \"budget.png\"\n"
       << "set title \"Energy budget (shaded: impact events)\"\n"
       << "set ylabel \"energy [J] (J/m in 2D)\"\n"
       << "plot series using 1:2 with lines lw 3 lc rgb \"black\" title \"E_M + E_C - E_{M0} - E_{C0}\", \\\n"
       << "     series using 1:3 with lines lw 2 lc rgb \"#1f77b4\" title \"W_{ext}\", \\\n";
    int column = 4;
    for (std::size_t k = 0; k < works.size(); ++k, ++column)
        gp << "     series using 1:" << column << " with lines lw 2 lc rgb \"" << colour(k) << "\" title \""
           << plotTitle(works[k]) << "\", \\\n";
    gp << "     series using 1:" << column++ << " with lines lw 2 dt 2 lc rgb \"#7f7f7f\" title \"residual\"\n";
    std::string rate;  // "P_V + P_V^{turb} + P_N"
    for (const auto& p : powers) rate += (rate.empty() ? "" : " + ") + plotTitle(p).substr(1);

    gp << "\nset output \"dissipation.png\"\n"
       << "set title \"Dissipation rates (shaded: impact events, D = -(" << rate << ") above "
       << 100 * events.fraction << " % of its maximum)\"\n"
       << "set ylabel \"power [W] (W/m in 2D)\"\n";
    if (hasAcceleration)
        gp << "set ytics nomirror\n"
           << "set y2tics\n"
           << "set y2label \"" << acceleration.label << "\"\n";
    gp << "plot series using 1:" << column++ << " with lines lw 3 lc rgb \"black\" title \"D = -(" << rate << ")\"";
    for (std::size_t k = 0; k < powers.size(); ++k, ++column)
        gp << ", \\\n    series using 1:" << column << " with lines lw 2 lc rgb \""
           << colour(k) << "\" title \"" << plotTitle(powers[k]) << "\"";
    for (std::size_t k = 0; k < parts.size(); ++k, ++column)
        gp << ", \\\n    series using 1:" << column << " with lines lw 1.5 dt 2 lc rgb \"" << partColours[k % 5] << "\" title \""
           << plotTitle(parts[k]) << "\"";
    gp << ", \\\n    " << events.threshold << " with lines lw 1 dt 3 lc rgb \"#7f7f7f\" title \"threshold\"";
    if (hasAcceleration)
        gp << ", \\\n    series using 1:" << column << " axes x1y2 with lines lw 2 lc rgb \"#1f77b4\" title \""
           << acceleration.label << "\"";
    gp << "\n";
    if (!gp) throw IOError(script.string(), 0, "", "write failed");
}

GnuplotResult runGnuplot(const fs::path& dir)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return GnuplotResult::missing;
    const std::string command = "cd " + shellQuote(dir.string()) + " && gnuplot budget.gp";
    return std::system(command.c_str()) == 0 ? GnuplotResult::done : GnuplotResult::failed;
}

} // namespace sph
