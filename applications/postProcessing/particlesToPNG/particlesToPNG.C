// particlesToPNG: pictures of the particles coloured by a field, for the selected time folders.
//
//   postProcessing/images/<time>/<field>.png    one per time and field, via gnuplot
//   postProcessing/images/<field>.mp4           with -movie, the frames in time order, via ffmpeg
//
// Each particle is a disc of diameter dx (constant/tank) in the plane x-y (3D: the layer of
// particles within dx/2 of the tank's mid-plane in z), with the tank's outline (moved with the tank in
// the inertial frame) and a colour bar. A field's colour range is its range over all the selected
// times, so frames of one field compare. Sets other than fluid (fixed wall particles) are drawn grey.
#include "application.H"
#include "caseProperties.H"
#include "tankMotion.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace fs = std::filesystem;
using namespace sph;

namespace
{

// The fields drawn without -field/-fields: these, and the free-surface flag when a run wrote it.
const std::vector<std::string> defaultFields{"p", "U", "rho"};
const std::string freeSurfaceField = "freeSurface";

std::string colourBarLabel(const std::string& field)
{
    static const std::map<std::string, std::string> labels{{"p", "p [Pa]"}, {"U", "|U| [m/s]"}, {"rho", "rho [kg/m^3]"}};
    const auto it = labels.find(field);
    return it != labels.end() ? it->second : field;
}

// Names that can be drawn: every scalar and label field, and the magnitude of every vector but positions.
std::vector<std::string> drawableFields(const ParticleSet& set)
{
    std::vector<std::string> names;
    for (const auto& [n, f] : set.scalarFields()) names.push_back(n);
    for (const auto& [n, f] : set.labelFields()) names.push_back(n);
    for (const auto& [n, f] : set.vectorFields())
        if (n != "positions") names.push_back(n);
    return names;
}

// The field's value per particle (a vector's magnitude); throws IOError naming the set's folder.
std::vector<double> fieldValues(const ParticleSet& set, const std::string& name, const fs::path& folder)
{
    std::vector<double> v;
    if (set.hasScalar(name)) return set.scalarField(name);
    if (set.hasLabel(name))
        for (const label l : set.labelField(name)) v.push_back(static_cast<double>(l));
    else if (set.hasVector(name) && name != "positions")
        for (const vector& u : set.vectorField(name)) v.push_back(u.norm());
    else
    {
        std::string known;
        for (const std::string& n : drawableFields(set)) known += (known.empty() ? "" : ", ") + n;
        throw IOError(folder.string(), 0, "-field",
                      "no field '" + name + "' in particle set " + set.name() + ": expected one of " + known + ", or all");
    }
    return v;
}

// The words of "(p U)", "p U" or "p,U".
std::vector<std::string> words(std::string text)
{
    for (char& c : text)
        if (c == '(' || c == ')' || c == ',') c = ' ';
    std::istringstream is(text);
    std::vector<std::string> out;
    for (std::string w; is >> w;) out.push_back(w);
    return out;
}

bool onPath(const std::string& program) { return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0; }

// pngcairo (antialiased) where this gnuplot has it, else libgd's png.
std::string pngTerminal()
{
    if (!onPath("gnuplot"))
        throw std::runtime_error("gnuplot is not installed (not on PATH): particlesToPNG draws with it "
                                 "(Debian: apt-get install gnuplot-nox)");
    return std::system("gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1") == 0 ? "pngcairo" : "png";
}

// A string inside gnuplot's single quotes (a quote is doubled).
std::string quoted(const std::string& s)
{
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

// Runs argv[0] from PATH with these arguments, no shell between (so no quoting); its exit status.
int runProgram(const std::vector<std::string>& args)
{
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (::posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
    int status = 0;
    if (::waitpid(pid, &status, 0) < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Frame2D
{
    vector min, max;  // the drawn box: the tank's, moved with it in the inertial frame
};

struct Picture
{
    std::string terminal, title, label;
    double lo = 0, hi = 1;  // colour range
    Frame2D box;
    double radius = 0;
    int plotPixels = 640;
};

// The canvas: the plot (its longer side `plotPixels`, -size) and room for the axes' labels, the title
// and the colour bar.
constexpr int marginX = 220, marginY = 120;

std::pair<int, int> canvasSize(const Frame2D& box, int plotPixels)
{
    const double aspect = (box.max[1] - box.min[1]) / (box.max[0] - box.min[0]);
    const int w = aspect <= 1 ? plotPixels : static_cast<int>(std::lround(plotPixels / aspect));
    const int h = aspect <= 1 ? static_cast<int>(std::lround(plotPixels * aspect)) : plotPixels;
    return {std::max(w, plotPixels / 4) + marginX, std::max(h, plotPixels / 4) + marginY};  // a sliver stays visible
}

// Draws `points` (x y value) and the grey `others` (x y) into `file` with gnuplot.
void draw(const Picture& pic, const std::vector<std::array<double, 3>>& points, const std::vector<std::array<double, 2>>& others,
          const fs::path& file)
{
    const auto [w, h] = canvasSize(pic.box, pic.plotPixels);
    std::ostringstream gp;
    gp << std::setprecision(9);
    gp << "set terminal " << pic.terminal << " size " << w << "," << h << (pic.terminal == "pngcairo" ? " font 'sans,11'" : "")
       << "\nset output " << quoted(file.string()) << "\n"
       << "set title " << quoted(pic.title) << " noenhanced\nset size ratio -1\nunset key\n"
       << "set xrange [" << pic.box.min[0] << ":" << pic.box.max[0] << "]\nset yrange [" << pic.box.min[1] << ":"
       << pic.box.max[1] << "]\n"
       << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset cblabel " << quoted(pic.label) << " noenhanced\n"
       << "set cbrange [" << pic.lo << ":" << pic.hi << "]\n"
       // viridis: ordered in lightness, readable in grey and by colour-blind readers
       << "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n"
       << "set object 1 rect from " << pic.box.min[0] << "," << pic.box.min[1] << " to " << pic.box.max[0] << ","
       << pic.box.max[1] << " fs empty border lc rgb 'black' lw 2 front\n";
    gp << "$fluid << EOD\n";
    for (const auto& p : points) gp << p[0] << " " << p[1] << " " << p[2] << "\n";
    gp << "EOD\n$others << EOD\n";
    for (const auto& p : others) gp << p[0] << " " << p[1] << "\n";
    // An empty datablock is an error in plot: a point far outside the range stands in for none.
    if (others.empty()) gp << "1e30 1e30\n";
    gp << "EOD\nplot $others using 1:2:(" << pic.radius << ") with circles fill solid noborder lc rgb 'grey70', "
       << "$fluid using 1:2:(" << pic.radius << "):3 with circles fill solid noborder lc palette\n";
    FILE* pipe = ::popen("gnuplot", "w");
    if (!pipe) throw std::runtime_error("cannot start gnuplot");
    const std::string script = gp.str();
    std::fwrite(script.data(), 1, script.size(), pipe);
    const int status = ::pclose(pipe);
    if (status != 0 || !fs::exists(file))
        throw std::runtime_error("gnuplot failed drawing " + file.string() + " (its message is above)");
}

int particlesToPNG(int argc, char** argv)
{
    Application app("particlesToPNG",
                    "Draw the particles of the selected time folders coloured by a field, with the tank's outline and\n"
                    "a colour bar (gnuplot): postProcessing/images/<time>/<field>.png. Fields: p, U (its\n"
                    "magnitude), rho, and freeSurface when written (default), any field of the set, or all.",
                    true);
    namespace po = boost::program_options;
    app.options().add_options()
        ("field", po::value<std::vector<std::string>>(), "a field to draw (repeatable): p, U, rho, any field of the set, all")
        ("fields", po::value<std::string>(), "fields to draw, OpenFOAM's list form: '(p U)'")
        ("movie", "also assemble each field's frames into postProcessing/images/<field>.mp4 (ffmpeg)")
        ("fps", po::value<double>()->default_value(10), "frames per second of -movie")
        ("size", po::value<int>()->default_value(640), "the plot's longer side in pixels (the picture adds 220 x 120 for labels and colour bar)");
    if (!app.parse(argc, argv)) return 0;

    // Everything that can fail is checked before the first picture is drawn.
    const bool movie = app.has("movie");
    const double fps = app.get<double>("fps");
    if (!(fps > 0)) throw std::invalid_argument("-fps: expected a positive number of frames per second");
    const int plotPixels = app.get<int>("size");
    if (plotPixels < 100 || plotPixels > 8000) throw std::invalid_argument("-size: expected 100 to 8000 pixels");
    if (movie && !onPath("ffmpeg"))
        throw std::runtime_error("-movie: ffmpeg is not installed (not on PATH); the frames alone need no -movie "
                                 "(Debian: apt-get install ffmpeg)");
    const std::string terminal = pngTerminal();
    const fs::path caseDir = app.casePath();
    const Tank tank = readTank(caseDir);
    const MotionProperties motion = readMotionProperties(caseDir, readGravity(caseDir));
    const std::vector<TimeDir> times = app.selectedTimes();
    if (times.empty())
        throw std::runtime_error("no time folder of case " + caseDir.string() + " matches the time selection (-time, -latestTime, -noZero)");

    std::vector<std::string> requested;
    if (app.has("field")) requested = app.get<std::vector<std::string>>("field");
    if (app.has("fields"))
        for (const std::string& w : words(app.get<std::string>("fields"))) requested.push_back(w);

    // The 3D layer drawn: within dx/2 of the mid-plane.
    const double zMid = 0.5 * (tank.min[2] + tank.max[2]);
    auto drawn = [&](const vector& x) { return tank.dimension == 2 || std::abs(x[2] - zMid) <= 0.5 * tank.dx; };

    // Pass 1: the fields of each time, checked, and their ranges over all the times.
    std::vector<std::string> fields;
    std::map<std::string, std::pair<double, double>> range;
    for (const TimeDir& time : times)
    {
        const fs::path folder = caseDir / time.name / "fluid";
        const auto sets = readTimeFolder(caseDir, time.name);
        const auto fluid = std::find_if(sets.begin(), sets.end(), [](const ParticleSet& s) { return s.name() == "fluid"; });
        if (fluid == sets.end()) throw IOError((caseDir / time.name).string(), 0, "fluid", "no particle set 'fluid'");
        std::vector<std::string> these = requested;
        if (these.empty())
        {
            these = defaultFields;
            const std::vector<std::string> present = drawableFields(*fluid);
            if (std::find(present.begin(), present.end(), freeSurfaceField) != present.end()) these.push_back(freeSurfaceField);
        }
        if (std::find(these.begin(), these.end(), "all") != these.end()) these = drawableFields(*fluid);
        for (const std::string& f : these)
        {
            if (std::find(fields.begin(), fields.end(), f) == fields.end()) fields.push_back(f);
            const std::vector<double> v = fieldValues(*fluid, f, folder);
            auto& [lo, hi] = range.try_emplace(f, HUGE_VAL, -HUGE_VAL).first->second;
            for (std::size_t i = 0; i < v.size(); ++i)
                if (drawn(fluid->positions()[i])) { lo = std::min(lo, v[i]); hi = std::max(hi, v[i]); }
        }
    }

    // Pass 2: the pictures.
    const fs::path images = caseDir / "postProcessing" / "images";
    std::map<std::string, std::vector<fs::path>> frames;
    const std::string caseName = fs::weakly_canonical(caseDir).filename().string();
    for (const TimeDir& time : times)
    {
        std::cout << "Time = " << time.name << "\n";
        const auto sets = readTimeFolder(caseDir, time.name);
        const ParticleSet* fluid = nullptr;
        std::vector<std::array<double, 2>> others;
        for (const ParticleSet& s : sets)
        {
            if (s.name() == "fluid") { fluid = &s; continue; }
            for (const vector& x : s.positions())
                if (drawn(x)) others.push_back({x[0], x[1]});
        }
        Picture pic;
        pic.terminal = terminal;
        pic.radius = 0.5 * tank.dx;
        pic.plotPixels = plotPixels;
        // In the inertial frame the walls, and so the outline, move with the tank.
        const vector shift = motion.frame == sph::Frame::inertial
                                 ? vector(motion.motion.displacement(time.value) * motion.motion.direction())
                                 : vector(vector::Zero());
        pic.box = Frame2D{tank.min + shift, tank.max + shift};
        fs::create_directories(images / time.name);
        std::vector<std::array<double, 3>> points;
        for (const std::string& f : fields)
        {
            const std::vector<double> v = fieldValues(*fluid, f, caseDir / time.name / "fluid");
            points.clear();
            for (std::size_t i = 0; i < v.size(); ++i)
                if (drawn(fluid->positions()[i])) points.push_back({fluid->positions()[i][0], fluid->positions()[i][1], v[i]});
            std::tie(pic.lo, pic.hi) = range.at(f);
            if (!(pic.hi > pic.lo)) { pic.lo -= 0.5; pic.hi += 0.5; }  // a uniform field: one colour, mid-bar
            pic.label = colourBarLabel(f);
            pic.title = caseName + "   t = " + time.name + " s   " + pic.label + (tank.dimension == 3 ? "   (mid-plane z layer)" : "");
            const fs::path file = images / time.name / (f + ".png");
            draw(pic, points, others, file);
            frames[f].push_back(file);
            const auto [w, h] = canvasSize(pic.box, pic.plotPixels);
            std::cout << "    " << f << ": " << points.size() << " particles, range [" << pic.lo << ", " << pic.hi << "] -> "
                      << fs::relative(file, caseDir).generic_string() << " (" << w << " x " << h << ")\n";
        }
    }

    if (movie)
        for (const auto& [f, files] : frames)
        {
            // ffmpeg's concat list beside the time folders, naming the frames relative to itself (time and
            // field names hold no quote), each shown 1/fps s.
            const fs::path list = images / (f + ".frames"), mp4 = images / (f + ".mp4");
            std::ofstream os(list);
            for (const fs::path& file : files)
                os << "file '" << fs::relative(file, images).generic_string() << "'\nduration " << 1 / fps << "\n";
            os << "file '" << fs::relative(files.back(), images).generic_string() << "'\n";  // concat drops the last duration
            os.close();
            // yuv420p (what players expect) needs even sizes.
            const std::vector<std::string> command{"ffmpeg", "-y", "-loglevel", "error", "-f", "concat", "-safe", "0",
                                                   "-i", list.string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
                                                   "-pix_fmt", "yuv420p", mp4.string()};
            if (runProgram(command) != 0) throw std::runtime_error("ffmpeg failed making " + mp4.string() + " from " + list.string());
            std::cout << "Movie " << fs::relative(mp4, caseDir).generic_string() << ": " << files.size() << " frames\n";
        }
    return app.end();
}

} // namespace

int main(int argc, char** argv)
{
    return runMain([&] { return particlesToPNG(argc, argv); });
}
