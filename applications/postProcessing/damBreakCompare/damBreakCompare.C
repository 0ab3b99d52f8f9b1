// damBreakCompare: a dam break's wall pressures and surge front against the experiments of
// tutorials/damBreak/data (its README.md), in units of the column height H:
//
//   pressure  p/(rho0 g H) of a `probes` function object (postProcessing/<probes>/<startTime>/p, merged
//             over restarts) against Lobovsky et al.'s (2014) medians, lobovsky_2014_sensor<N>_y<Y>mm.csv,
//             each matched to the probe at height Y mm. Per sensor, over t sqrt(g/H) in [2, 7] (-window):
//             L1 = time mean of |p/(rho0 g H) - median| with the median interpolated linearly to the
//             probe times, raw and after a centred moving average (2 ms, -average); the arrival (first
//             p/(rho0 g H) >= 0.1, -arrival) and the first peak (the largest value within 1 of it in
//             t sqrt(g/H), -peakWindow), for the probe and the experiment alike. A probe with no data
//             file gets its peak only.
//   front     the largest x of the fluid in every time folder, plus dx/2 (so t = 0 gives the column
//             width L), as (x - L)/H against t sqrt(g/H), until it reaches the far wall; against Martin
//             & Moyce (1952) and Koshizuka & Oka (1996). Their columns are a wide and 2a tall, so
//             their Z = x/a, T = t sqrt(2g/a) map to (Z - 1)/2 and T/2 in these units: the same height
//             scaling, but not the same column (README of tutorials/damBreak).
//
// Writes postProcessing/damBreakCompare/: summary.csv (every headline number, quantity,value),
// sensors.csv, front.csv, the plotted series pressure.csv and frontSeries.csv, compare.gp, and with
// gnuplot pressure.png and front.png.

#include "application.H"
#include "caseProperties.H"
#include "fieldIO.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
namespace po = boost::program_options;
using sph::IOError;

namespace
{

const double nan = std::numeric_limits<double>::quiet_NaN();

// A curve y(t), t non-decreasing (digitised data repeat a time along a vertical stretch).
struct Series
{
    std::vector<double> t, y;

    bool empty() const { return t.empty(); }
    // Linear interpolation; false outside [t.front(), t.back()].
    bool at(double time, double& value) const
    {
        if (t.empty() || time < t.front() || time > t.back()) return false;
        if (time == t.back()) { value = y.back(); return true; }
        const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
        const double w = (time - t[i]) / (t[i + 1] - t[i]);
        value = y[i] + w * (y[i + 1] - y[i]);
        return true;
    }
};

std::string formatNumber(double v)
{
    if (!std::isfinite(v)) return "";
    std::ostringstream os;
    os << std::setprecision(6) << v;
    return os.str();
}

// Splits on whitespace.
std::vector<std::string> words(const std::string& line)
{
    std::istringstream is(line);
    std::vector<std::string> w;
    for (std::string s; is >> s;) w.push_back(s);
    return w;
}

// For std::system: single quotes, each ' written as '\''.
std::string shellQuote(const std::string& text)
{
    std::string quoted = "'";
    for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

bool parseNumber(const std::string& text, double& value)
{
    const char* begin = text.c_str();
    char* end = nullptr;
    value = std::strtod(begin, &end);
    return end != begin && *end == '\0';
}

// -- the probes' p file ---------------------------------------------------------------------------

struct ProbeData
{
    std::vector<sph::vector> locations;
    std::vector<double> t;
    std::vector<std::vector<double>> p;  // p[probe][sample]
};

ProbeData readProbeFile(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IOError(file.string(), 0, "", "cannot open the probes' p file");
    std::ostringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    const bool endsWithNewline = !all.empty() && all.back() == '\n';

    ProbeData data;
    static const std::regex probeHeader(R"(#\s*Probe\s+(\d+)\s*\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\)\s*)");
    std::istringstream lines(all);
    std::string line;
    int lineNo = 0;
    while (std::getline(lines, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (line[line.find_first_not_of(" \t")] == '#')
        {
            std::smatch m;
            if (std::regex_match(line, m, probeHeader))
            {
                sph::vector x;
                for (int a = 0; a < 3; ++a)
                    if (!parseNumber(m[a + 2].str(), x[a]))
                        throw IOError(file.string(), lineNo, "", "expected '# Probe <i> (x y z)', found '" + line + "'");
                data.locations.push_back(x);
            }
            continue;
        }
        const std::vector<std::string> w = words(line);
        const std::size_t n = data.locations.size();
        std::vector<double> row(w.size());
        bool numbers = w.size() == n + 1;
        for (std::size_t k = 0; numbers && k < w.size(); ++k) numbers = parseNumber(w[k], row[k]);
        if (!numbers)
        {
            // A run stopped during a write leaves at most a torn last row, without its newline.
            if (lines.peek() == std::char_traits<char>::eof() && !endsWithNewline)
            {
                std::cerr << "Warning: " << file.string() << ":" << lineNo << ": skipping the torn last row\n";
                break;
            }
            throw IOError(file.string(), lineNo, "",
                          "expected a time and " + std::to_string(n) + " pressures (one per '# Probe' line), found '"
                              + line + "'");
        }
        if (data.p.empty()) data.p.resize(n);
        if (!data.t.empty() && row[0] < data.t.back())
            throw IOError(file.string(), lineNo, "", "times must not decrease: " + w[0] + " after " + formatNumber(data.t.back()));
        data.t.push_back(row[0]);
        for (std::size_t k = 0; k < n; ++k) data.p[k].push_back(row[k + 1]);
    }
    if (data.locations.empty()) throw IOError(file.string(), 0, "", "no '# Probe <i> (x y z)' header lines");
    if (data.p.empty()) data.p.resize(data.locations.size());
    return data;
}

// postProcessing/<name>/<startTime>/p for every start time, later runs replacing the rows of earlier
// ones from their first time on (a restart).
ProbeData readProbes(const fs::path& caseDir, const std::string& name)
{
    const fs::path dir = caseDir / "postProcessing" / name;
    std::vector<sph::TimeDir> starts;
    if (fs::is_directory(dir))
        starts = sph::listTimes(dir);
    if (starts.empty())
        throw IOError(dir.string(), 0, name,
                      "no start-time folder holding a p file: is there a probes function object '" + name
                          + "' in system/controlDict, with p among its fields, and has the solver run?");
    ProbeData merged;
    for (const sph::TimeDir& start : starts)
    {
        const fs::path file = dir / start.name / "p";
        if (!fs::exists(file)) continue;
        ProbeData part = readProbeFile(file);
        if (merged.locations.empty()) { merged = std::move(part); continue; }
        if (part.locations.size() != merged.locations.size())
            throw IOError(file.string(), 0, "", "a different number of probes than the run before it");
        if (part.t.empty()) continue;
        std::size_t keep = 0;
        while (keep < merged.t.size() && merged.t[keep] < part.t.front()) ++keep;
        merged.t.resize(keep);
        merged.t.insert(merged.t.end(), part.t.begin(), part.t.end());
        for (std::size_t k = 0; k < merged.p.size(); ++k)
        {
            merged.p[k].resize(keep);
            merged.p[k].insert(merged.p[k].end(), part.p[k].begin(), part.p[k].end());
        }
    }
    if (merged.locations.empty()) throw IOError(dir.string(), 0, name, "no p file under any start-time folder");
    if (merged.t.size() < 2) throw IOError(dir.string(), 0, name, "fewer than two samples: run the solver longer");
    return merged;
}

// -- the experiments' CSV files --------------------------------------------------------------------

Series readCsv(const fs::path& file)
{
    std::ifstream in(file);
    if (!in) throw IOError(file.string(), 0, "", "cannot open the experimental data file");
    Series s;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 || line.find_first_not_of(" \t") == std::string::npos) continue;  // the header
        const std::size_t comma = line.find(',');
        const std::vector<std::string> first = words(line.substr(0, comma)),
                                       second = comma == std::string::npos ? std::vector<std::string>{}
                                                                           : words(line.substr(comma + 1));
        double a = 0, b = 0;
        if (first.size() != 1 || second.size() != 1 || !parseNumber(first[0], a) || !parseNumber(second[0], b))
            throw IOError(file.string(), lineNo, "", "expected two comma-separated numbers, found '" + line + "'");
        if (!s.t.empty() && a < s.t.back())
            throw IOError(file.string(), lineNo, "", "times must not decrease: " + formatNumber(a) + " after " + formatNumber(s.t.back()));
        s.t.push_back(a);
        s.y.push_back(b);
    }
    if (s.t.size() < 2) throw IOError(file.string(), lineNo, "", "expected a header line and at least two rows");
    return s;
}

// -- the pressure metrics --------------------------------------------------------------------------

// The centred moving average over `width` of the piecewise-linear curve s, at its own times (the
// window cut at the ends).
Series movingAverage(const Series& s, double width)
{
    const std::size_t n = s.t.size();
    std::vector<double> integral(n, 0.0);  // of s from t[0] to t[i], trapezoidal
    for (std::size_t i = 1; i < n; ++i) integral[i] = integral[i - 1] + 0.5 * (s.y[i] + s.y[i - 1]) * (s.t[i] - s.t[i - 1]);
    auto integralTo = [&](double time) {
        if (time <= s.t.front()) return 0.0;
        if (time >= s.t.back()) return integral.back();
        const std::size_t i = static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), time) - s.t.begin()) - 1;
        double v = 0;
        s.at(time, v);
        return integral[i] + 0.5 * (s.y[i] + v) * (time - s.t[i]);
    };
    Series out;
    out.t = s.t;
    out.y.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double lo = std::max(s.t[i] - 0.5 * width, s.t.front()), hi = std::min(s.t[i] + 0.5 * width, s.t.back());
        out.y[i] = hi > lo ? (integralTo(hi) - integralTo(lo)) / (hi - lo) : s.y[i];
    }
    return out;
}

struct L1Result
{
    double value = nan, from = nan, to = nan;
};

// Time mean of |sim - experiment| over the sim's samples in [from, to] that the experiment covers.
L1Result l1Error(const Series& sim, const Series& experiment, double from, double to)
{
    L1Result r;
    double integral = 0, previousT = nan, previousE = nan;
    for (std::size_t i = 0; i < sim.t.size(); ++i)
    {
        double e = 0;
        if (sim.t[i] < from || sim.t[i] > to || !experiment.at(sim.t[i], e)) continue;
        const double error = std::abs(sim.y[i] - e);
        if (std::isnan(r.from)) r.from = sim.t[i];
        else integral += 0.5 * (error + previousE) * (sim.t[i] - previousT);
        previousT = sim.t[i];
        previousE = error;
    }
    if (!std::isnan(r.from) && previousT > r.from)
    {
        r.to = previousT;
        r.value = integral / (r.to - r.from);
    }
    return r;
}

struct Peak
{
    double arrival = nan, value = nan, time = nan;
};

Peak firstPeak(const Series& s, double threshold, double window)
{
    Peak peak;
    for (std::size_t i = 0; i < s.t.size(); ++i)
    {
        if (std::isnan(peak.arrival))
        {
            if (s.y[i] < threshold) continue;
            peak.arrival = s.t[i];
        }
        if (s.t[i] > peak.arrival + window) break;
        if (std::isnan(peak.value) || s.y[i] > peak.value) { peak.value = s.y[i]; peak.time = s.t[i]; }
    }
    return peak;
}

// The data files of the sensors, by height in mm: lobovsky_2014_sensor<N>_y<Y>mm.csv.
struct SensorFile
{
    int sensor = 0;
    double heightMm = 0;
    fs::path file;
};

std::vector<SensorFile> sensorFiles(const fs::path& dataDir)
{
    static const std::regex pattern(R"(lobovsky_2014_sensor(\d+)_y(\d+(?:\.\d+)?)mm\.csv)");
    std::vector<SensorFile> files;
    for (const auto& e : fs::directory_iterator(dataDir))
    {
        std::smatch m;
        const std::string name = e.path().filename().string();
        if (std::regex_match(name, m, pattern)) files.push_back({std::stoi(m[1].str()), std::stod(m[2].str()), e.path()});
    }
    std::sort(files.begin(), files.end(), [](const SensorFile& a, const SensorFile& b) { return a.sensor < b.sensor; });
    return files;
}

// -- the front --------------------------------------------------------------------------------------

struct FrontSeries
{
    Series xi;                 // (x_front - L)/H against t sqrt(g/H), until the front reaches the wall
    double wallArrival = nan;  // t sqrt(g/H) of the first time folder with the front at the far wall
};

FrontSeries frontPositions(const fs::path& caseDir, const sph::Tank& tank, double L, double H, double timeScale)
{
    FrontSeries front;
    for (const sph::TimeDir& time : sph::listTimes(caseDir))
    {
        const fs::path file = caseDir / time.name / "fluid" / "positions";
        if (!fs::exists(file)) throw IOError(file.string(), 0, "", "a time folder without fluid/positions");
        sph::ParticleSet set;
        sph::readFieldFile(file, set);
        double xMax = -HUGE_VAL;
        for (const sph::vector& x : set.positions()) xMax = std::max(xMax, x[0]);
        if (set.positions().empty()) throw IOError(file.string(), 0, "", "no particles");
        // A particle is half a spacing inside the water's edge: at the wall it sits at most dx/2 off it.
        const double xFront = xMax + 0.5 * tank.dx;
        if (xFront >= tank.max[0] - 0.5 * tank.dx)
        {
            front.wallArrival = time.value * timeScale;
            break;
        }
        front.xi.t.push_back(time.value * timeScale);
        front.xi.y.push_back((xFront - tank.min[0] - L) / H);
    }
    return front;
}

struct FrontComparison
{
    std::string name, title;  // title: for the plot
    int points = 0;
    double from = nan, to = nan, rms = nan, mean = nan;
    Series experiment;  // in the case's units
};

// rms and mean of sim - experiment at the experiment's points within the simulated stretch.
FrontComparison compareFront(const std::string& name, const std::string& title, const Series& raw, const Series& sim)
{
    FrontComparison c;
    c.name = name;
    c.title = title;
    for (std::size_t i = 0; i < raw.t.size(); ++i)
    {
        // Columns a wide and 2a tall: H = 2a, so t sqrt(g/H) = T/2 and (x - a)/H = (Z - 1)/2.
        const double tau = 0.5 * raw.t[i], xi = 0.5 * (raw.y[i] - 1);
        c.experiment.t.push_back(tau);
        c.experiment.y.push_back(xi);
        double s = 0;
        if (!sim.at(tau, s)) continue;
        if (c.points == 0) { c.from = tau; c.rms = 0; c.mean = 0; }
        c.to = tau;
        c.rms += (s - xi) * (s - xi);
        c.mean += s - xi;
        ++c.points;
    }
    if (c.points > 0)
    {
        c.rms = std::sqrt(c.rms / c.points);
        c.mean /= c.points;
    }
    return c;
}

// -- output -----------------------------------------------------------------------------------------

void writeGnuplotScript(const fs::path& dir, const std::vector<std::string>& titles, const std::vector<int>& dataColumns,
                        const std::vector<fs::path>& experimentFiles, const std::vector<FrontComparison>& fronts,
                        double from, double to, double frontEnd)
{
    std::ofstream gp(dir / "compare.gp");
    if (!gp) throw IOError((dir / "compare.gp").string(), 0, "", "cannot open for writing");
    const std::size_t n = titles.size();
    gp << "# sloshSPH damBreakCompare: the plots of this folder (generated; run `gnuplot compare.gp` here).\n"
       << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
       << "    set terminal pngcairo size 1280," << 300 * n + 100 << " enhanced font \"Sans,11\"\n"
       << "} else {\n"
       << "    set terminal png size 1280," << 300 * n + 100 << "\n"
       << "}\n"
       << "set datafile separator \",\"\n"
       << "set grid\n"
       << "set key top right\n"
       << "set output \"pressure.png\"\n"
       << "set multiplot layout " << n << ",1 title \"Wall pressure (window of the L1: " << from << " to " << to << ")\"\n"
       << "set xrange [0:*]\n"
       << "set ylabel \"p/({/Symbol r}_0 g H)\"\n";
    for (std::size_t k = 0; k < n; ++k)
    {
        gp << "set title \"" << titles[k] << "\"\n";
        if (k + 1 == n) gp << "set xlabel \"t (g/H)^{1/2}\"\n";
        gp << "plot \"pressure.csv\" using 1:" << 2 + 2 * k << " with lines lw 1 lc rgb \"#b0b0b0\" title \"probe\", \\\n"
           << "     \"pressure.csv\" using 1:" << 3 + 2 * k << " with lines lw 2 lc rgb \"#1f77b4\" title \"probe, 2 ms average\"";
        if (dataColumns[k] >= 0)
            gp << ", \\\n     \"" << experimentFiles[static_cast<std::size_t>(dataColumns[k])].string()
               << "\" using 1:2 with linespoints pt 7 ps 0.5 lw 2 lc rgb \"black\" title \"Lobovsky et al. 2014, median\"";
        gp << "\n";
    }
    gp << "unset multiplot\n"
       << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
       << "    set terminal pngcairo size 900,600 enhanced font \"Sans,11\"\n"
       << "} else {\n"
       << "    set terminal png size 900,600\n"
       << "}\n"
       << "set output \"front.png\"\n"
       << "set title \"Surge front (experiments mapped by the column height H)\"\n"
       << "set xlabel \"t (g/H)^{1/2}\"\n"
       << "set ylabel \"(x_{front} - L)/H\"\n"
       << "set key top left\n"
       << "set xrange [0:" << 1.25 * frontEnd << "]\n"
       << "set yrange [0:*]\n"
       << "plot \"frontSeries.csv\" using 1:2 with lines lw 2 lc rgb \"#1f77b4\" title \"simulation\"";
    const char* points[] = {"7", "5", "9"};
    for (std::size_t k = 0; k < fronts.size(); ++k)
        gp << ", \\\n     \"front_" << fronts[k].name << ".csv\" using 1:2 with points pt " << points[k % 3]
           << " ps 1.2 title \"" << fronts[k].title << "\" noenhanced";
    gp << "\n";
}

int damBreakCompare(int argc, char** argv)
{
    sph::Application app("damBreakCompare",
                         "A dam break against the experiments: the probes' wall pressure against Lobovsky et al.'s\n"
                         "(2014) sensor medians (L1 error, raw and averaged; first peaks) and the surge front\n"
                         "against Martin & Moyce and Koshizuka & Oka. Writes postProcessing/damBreakCompare/.",
                         false);
    app.options().add_options()
        ("probes", po::value<std::string>()->default_value("wallProbes"), "name of the probes function object")
        ("data", po::value<std::string>(), "folder of the experimental CSV files (default: the case's data/, else $SLOSHSPH_DIR/tutorials/damBreak/data)")
        ("columnHeight", po::value<double>()->default_value(0.3, "0.3"), "H, the water column's height [m]")
        ("columnWidth", po::value<double>()->default_value(0.6, "0.6"), "L, its width, against the tank's xMin wall [m]")
        ("window", po::value<std::string>()->default_value("2:7"), "the L1's window in t sqrt(g/H), FROM:TO")
        ("average", po::value<double>()->default_value(2e-3, "0.002"), "width of the moving average [s]")
        ("arrival", po::value<double>()->default_value(0.1, "0.1"), "arrival: the first p/(rho0 g H) at or above this")
        ("peakWindow", po::value<double>()->default_value(1.0, "1"),
         "first peak: the largest value within this much t sqrt(g/H) after the arrival");
    if (!app.parse(argc, argv)) return 0;

    const fs::path caseDir = app.casePath();
    fs::path dataDir;
    if (app.has("data")) dataDir = app.get<std::string>("data");
    else if (fs::is_directory(caseDir / "data")) dataDir = caseDir / "data";
    else if (const char* tree = std::getenv("SLOSHSPH_DIR")) dataDir = fs::path(tree) / "tutorials" / "damBreak" / "data";
    else throw std::runtime_error("no -data folder given, no data/ in the case and SLOSHSPH_DIR is not set: give -data <folder of the CSV files>");
    if (!fs::is_directory(dataDir)) throw std::runtime_error("the data folder " + dataDir.string() + " does not exist (-data)");
    dataDir = fs::canonical(dataDir);

    const double H = app.get<double>("columnHeight"), L = app.get<double>("columnWidth");
    const double averageWidth = app.get<double>("average"), arrival = app.get<double>("arrival");
    const double peakWindow = app.get<double>("peakWindow");
    if (!(H > 0) || !(L > 0)) throw std::runtime_error("-columnHeight and -columnWidth must be positive");
    if (!(averageWidth > 0)) throw std::runtime_error("-average must be a positive time [s]");
    if (!(peakWindow > 0)) throw std::runtime_error("-peakWindow must be positive");
    double from = 0, to = 0;
    {
        const std::string w = app.get<std::string>("window");
        const std::size_t colon = w.find(':');
        if (colon == std::string::npos || !parseNumber(w.substr(0, colon), from) || !parseNumber(w.substr(colon + 1), to)
            || !(to > from))
            throw std::runtime_error("-window: expected FROM:TO with FROM < TO, found '" + w + "'");
    }

    const double rho0 = sph::readTransportProperties(caseDir).rho0;
    const double g = sph::readGravity(caseDir).norm();
    const sph::Tank tank = sph::readTank(caseDir);
    if (!(g > 0)) throw std::runtime_error("constant/g: the dam break needs gravity");
    const double timeScale = std::sqrt(g / H), pressureScale = rho0 * g * H;

    std::cout << "Column H = " << H << " m, L = " << L << " m; rho0 g H = " << pressureScale << " Pa, sqrt(H/g) = "
              << 1 / timeScale << " s\nData from " << dataDir.string() << "\n\n";

    // -- pressures
    const std::string probesName = app.get<std::string>("probes");
    const ProbeData probes = readProbes(caseDir, probesName);
    const std::vector<SensorFile> files = sensorFiles(dataDir);
    if (files.empty()) throw std::runtime_error("no lobovsky_2014_sensor<N>_y<Y>mm.csv file in " + dataDir.string());

    const fs::path outDir = caseDir / "postProcessing" / "damBreakCompare";
    fs::create_directories(outDir);
    std::ofstream sensorsCsv(outDir / "sensors.csv"), summary(outDir / "summary.csv");
    sensorsCsv << "probe,y_mm,dataFile,tFrom,tTo,L1raw,L1average,arrivalProbe,arrivalExperiment,peakRaw,tPeakRaw,"
                  "peakAverage,tPeakAverage,peakExperiment,tPeakExperiment\n";
    summary << "quantity,value\n";

    std::vector<Series> raw, averaged;
    std::vector<std::string> titles;
    std::vector<int> dataColumn;
    std::vector<fs::path> experimentFiles;
    double sumRaw = 0, sumAverage = 0;
    int compared = 0;
    std::cout << "Wall pressure p/(rho0 g H), L1 over t sqrt(g/H) in [" << from << ", " << to << "], moving average "
              << averageWidth * 1e3 << " ms:\n"
              << std::setw(6) << "probe" << std::setw(8) << "y [mm]" << std::setw(10) << "L1 raw" << std::setw(10) << "L1 avg"
              << std::setw(16) << "arrival sim/exp" << std::setw(22) << "first peak raw (at)" << std::setw(22)
              << "first peak avg (at)" << std::setw(22) << "experiment (at)\n";
    for (std::size_t k = 0; k < probes.locations.size(); ++k)
    {
        Series s;
        for (std::size_t i = 0; i < probes.t.size(); ++i)
        {
            s.t.push_back(probes.t[i] * timeScale);
            s.y.push_back(probes.p[k][i] / pressureScale);
        }
        const Series a = movingAverage(s, averageWidth * timeScale);
        const double yMm = (probes.locations[k][1] - tank.min[1]) * 1e3;
        const auto match = std::find_if(files.begin(), files.end(), [&](const SensorFile& f) { return std::abs(f.heightMm - yMm) < 0.5; });
        const Peak peakRaw = firstPeak(s, arrival, peakWindow), peakAverage = firstPeak(a, arrival, peakWindow);
        Peak peakExperiment;
        L1Result l1Raw, l1Average;
        std::string dataName;
        std::ostringstream title;
        title << "probe " << k << ", y = " << yMm << " mm";
        if (match != files.end())
        {
            const Series experiment = readCsv(match->file);
            dataName = match->file.filename().string();
            l1Raw = l1Error(s, experiment, from, to);
            l1Average = l1Error(a, experiment, from, to);
            peakExperiment = firstPeak(experiment, arrival, peakWindow);
            dataColumn.push_back(static_cast<int>(experimentFiles.size()));
            experimentFiles.push_back(match->file);
            title << " (Lobovsky sensor " << match->sensor << ")";
            if (std::isfinite(l1Raw.value) && std::isfinite(l1Average.value))
            {
                sumRaw += l1Raw.value;
                sumAverage += l1Average.value;
                ++compared;
            }
        }
        else
        {
            dataColumn.push_back(-1);
            title << " (no data)";
        }
        titles.push_back(title.str());
        raw.push_back(s);
        averaged.push_back(a);

        const auto at = [](double v, double t) { return formatNumber(v) + " (" + formatNumber(t) + ")"; };
        std::cout << std::setw(6) << k << std::setw(8) << yMm << std::setw(10)
                  << (dataName.empty() ? "-" : formatNumber(l1Raw.value)) << std::setw(10)
                  << (dataName.empty() ? "-" : formatNumber(l1Average.value)) << std::setw(16)
                  << formatNumber(peakRaw.arrival) + "/" + (dataName.empty() ? "-" : formatNumber(peakExperiment.arrival))
                  << std::setw(22) << at(peakRaw.value, peakRaw.time) << std::setw(22) << at(peakAverage.value, peakAverage.time)
                  << std::setw(22) << (dataName.empty() ? "no data" : at(peakExperiment.value, peakExperiment.time)) << "\n";
        sensorsCsv << k << "," << formatNumber(yMm) << "," << dataName << "," << formatNumber(l1Raw.from) << ","
                   << formatNumber(l1Raw.to) << "," << formatNumber(l1Raw.value) << "," << formatNumber(l1Average.value) << ","
                   << formatNumber(peakRaw.arrival) << "," << formatNumber(peakExperiment.arrival) << ","
                   << formatNumber(peakRaw.value) << "," << formatNumber(peakRaw.time) << "," << formatNumber(peakAverage.value)
                   << "," << formatNumber(peakAverage.time) << "," << formatNumber(peakExperiment.value) << ","
                   << formatNumber(peakExperiment.time) << "\n";
        // summary.csv holds only numbers that exist: a test checks that each is finite.
        const std::string key = "y" + formatNumber(yMm) + "mm_";
        if (!dataName.empty())
        {
            summary << key << "L1raw," << formatNumber(l1Raw.value) << "\n" << key << "L1average," << formatNumber(l1Average.value)
                    << "\n" << key << "L1from," << formatNumber(l1Raw.from) << "\n" << key << "L1to," << formatNumber(l1Raw.to)
                    << "\n" << key << "peakExperiment," << formatNumber(peakExperiment.value) << "\n" << key
                    << "tPeakExperiment," << formatNumber(peakExperiment.time) << "\n";
        }
        summary << key << "arrival," << formatNumber(peakRaw.arrival) << "\n" << key << "peakRaw," << formatNumber(peakRaw.value)
                << "\n" << key << "tPeakRaw," << formatNumber(peakRaw.time) << "\n" << key << "peakAverage,"
                << formatNumber(peakAverage.value) << "\n" << key << "tPeakAverage," << formatNumber(peakAverage.time) << "\n";
    }
    if (compared == 0) throw std::runtime_error("no probe height matches a sensor of " + dataDir.string() + " within the window");
    std::cout << "mean over the " << compared << " sensors with data: L1 raw " << formatNumber(sumRaw / compared)
              << ", L1 averaged " << formatNumber(sumAverage / compared) << "\n\n";
    summary << "L1rawMean," << formatNumber(sumRaw / compared) << "\nL1averageMean," << formatNumber(sumAverage / compared) << "\n";
    sensorsCsv << "mean,,,,," << formatNumber(sumRaw / compared) << "," << formatNumber(sumAverage / compared) << ",,,,,,,,\n";

    {
        std::ofstream os(outDir / "pressure.csv");
        os << "tau";
        for (std::size_t k = 0; k < raw.size(); ++k) os << ",probe" << k << ",probe" << k << "Average";
        os << "\n" << std::setprecision(8);
        for (std::size_t i = 0; i < probes.t.size(); ++i)
        {
            os << raw[0].t[i];
            for (std::size_t k = 0; k < raw.size(); ++k) os << "," << raw[k].y[i] << "," << averaged[k].y[i];
            os << "\n";
        }
    }

    // -- the front
    const FrontSeries front = frontPositions(caseDir, tank, L, H, timeScale);
    std::vector<FrontComparison> fronts;
    struct FrontFile
    {
        const char *name, *title, *file;
    };
    const FrontFile frontFiles[] = {
        {"MartinMoyce_a1.125in", "Martin & Moyce 1952, a = 1.125 in", "martin_moyce_1952_a1p125in.csv"},
        {"MartinMoyce_a2.25in", "Martin & Moyce 1952, a = 2.25 in", "martin_moyce_1952_a2p25in.csv"},
        {"KoshizukaOka", "Koshizuka & Oka 1996", "koshizuka_oka_1996_front.csv"}};
    std::cout << "Surge front (x - L)/H against t sqrt(g/H), " << front.xi.t.size() << " time folders until it reaches the wall";
    if (std::isfinite(front.wallArrival)) std::cout << " at t sqrt(g/H) = " << front.wallArrival;
    std::cout << ":\n";
    std::ofstream frontCsv(outDir / "front.csv");
    frontCsv << "experiment,points,tFrom,tTo,rmsDifference,meanDifference\n";
    for (const FrontFile& f : frontFiles)
    {
        const fs::path file = dataDir / f.file;
        if (!fs::exists(file)) { std::cerr << "Warning: no " << file.string() << ": front not compared with it\n"; continue; }
        fronts.push_back(compareFront(f.name, f.title, readCsv(file), front.xi));
        const FrontComparison& c = fronts.back();
        std::cout << "    " << std::setw(22) << std::left << c.name << std::right << c.points << " points in ["
                  << formatNumber(c.from) << ", " << formatNumber(c.to) << "]: rms difference " << formatNumber(c.rms)
                  << " H, mean (simulation - experiment) " << formatNumber(c.mean) << " H\n";
        frontCsv << c.name << "," << c.points << "," << formatNumber(c.from) << "," << formatNumber(c.to) << ","
                 << formatNumber(c.rms) << "," << formatNumber(c.mean) << "\n";
        if (c.points > 0)
            summary << "front_" << c.name << "_rms," << formatNumber(c.rms) << "\nfront_" << c.name << "_mean,"
                    << formatNumber(c.mean) << "\n";
        std::ofstream os(outDir / ("front_" + c.name + ".csv"));
        os << "tau,xi\n";
        for (std::size_t i = 0; i < c.experiment.t.size(); ++i) os << c.experiment.t[i] << "," << c.experiment.y[i] << "\n";
    }
    if (std::isfinite(front.wallArrival)) summary << "frontWallArrival," << formatNumber(front.wallArrival) << "\n";
    {
        std::ofstream os(outDir / "frontSeries.csv");
        os << "tau,xi\n" << std::setprecision(8);
        for (std::size_t i = 0; i < front.xi.t.size(); ++i) os << front.xi.t[i] << "," << front.xi.y[i] << "\n";
    }
    if (!sensorsCsv || !summary || !frontCsv) throw IOError(outDir.string(), 0, "", "write failed");

    writeGnuplotScript(outDir, titles, dataColumn, experimentFiles, fronts, from, to,
                       front.xi.empty() ? to : front.xi.t.back());
    const std::string prefix = "postProcessing/damBreakCompare/";
    std::cout << "\nWritten " << prefix << "summary.csv, sensors.csv, front.csv, pressure.csv, frontSeries.csv, compare.gp\n";
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
        std::cerr << "Warning: gnuplot not found: no plots (run `gnuplot compare.gp` in " << prefix << " later)\n";
    else if (std::system(("cd " + shellQuote(outDir.string()) + " && gnuplot compare.gp").c_str()) != 0)
        std::cerr << "Warning: gnuplot failed on " << prefix << "compare.gp: the plots may be missing\n";
    else
        std::cout << "Plotted " << prefix << "pressure.png, front.png\n";
    return app.end();
}

} // namespace

int main(int argc, char** argv)
{
    return sph::runMain([&] { return damBreakCompare(argc, argv); });
}
