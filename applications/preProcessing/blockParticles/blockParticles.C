// blockParticles: fills the fluid regions of system/blockParticlesDict with particles on a regular
// lattice and writes the 0/ time folder (and constant/tank, the box and walls the solver reads); with
// wallParticles { layers 4; } also the set 0/walls of fixed wall particles outside the tank's walls.
#include "application.H"
#include "blockParticles.H"
#include "caseProperties.H"
#include "tankMotion.H"
#include "timeFolders.H"

#include <Eigen/Geometry>

#include <filesystem>
#include <iomanip>
#include <iostream>

namespace fs = std::filesystem;
using namespace sph;

int main(int argc, char** argv)
{
    return runMain([&] {
        Application app("blockParticles",
                        "Generate particles on a lattice from system/blockParticlesDict; writes 0/<set>/ and constant/tank.");
        app.options().add_options()("dict", boost::program_options::value<std::string>(),
                                    "dictionary to read instead of system/blockParticlesDict");
        if (!app.parse(argc, argv)) return 0;
        const fs::path caseDir = app.casePath();
        const fs::path dictFile = app.has("dict") ? fs::path(app.get<std::string>("dict")) : caseDir / "system/blockParticlesDict";
        if (!fs::exists(dictFile)) throw IOError(dictFile.string(), 0, "", "file not found");

        const BlockParticlesSpec spec = readBlockParticlesDict(Dictionary::read(dictFile));
        const TransportProperties transport = readTransportProperties(caseDir);
        // The fluid starts in equilibrium with what it feels at t = 0: gravity less the tank's initial
        // acceleration (constant/motionProperties, if any). A heave law with a(0) != 0 would otherwise
        // start with an acoustic shock of the whole column.
        vector g = vector::Zero();
        if (spec.hydrostatic)
        {
            g = readGravity(caseDir);
            const MotionProperties motion = readMotionProperties(caseDir, g);
            const vector a0 = motion.motion.acceleration(0.0) * motion.motion.direction();
            if (a0.norm() > 0 && a0.cross(g).norm() > 1e-12 * a0.norm() * g.norm())
            {
                std::cout << "Warning: the tank's initial acceleration is not along gravity; the hydrostatic\n"
                          << "    initial state is for gravity alone.\n";
            }
            else if (a0.norm() > 0)
            {
                std::cout << "Hydrostatic initial state for the body force at t = 0, g - a(0) = (" << (g - a0).transpose()
                          << ")\n";
                g -= a0;
            }
        }
        const BlockParticlesResult result = generateParticles(spec, transport, g);
        const ParticleSet& fluid = result.fluid;
        if (fluid.size() == 0) throw IOError(dictFile.string(), 0, "regions", "the fluid regions hold no lattice point");

        // Output format as the solver will write: controlDict's writeFormat/writePrecision when present.
        FieldWriteOptions options;
        const fs::path controlDict = caseDir / "system/controlDict";
        if (fs::exists(controlDict))
        {
            const Dictionary cd = Dictionary::read(controlDict);
            options.format = parseWriteFormat(cd.getWordFromOr("writeFormat", {"ascii", "binary"}, "ascii"));
            options.precision = static_cast<int>(cd.getLabelOr("writePrecision", 6));
        }
        Dictionary uniformTime;
        uniformTime.set("value", 0.0);
        uniformTime.set("name", "\"0\"");
        uniformTime.set("index", 0L);
        uniformTime.set("deltaT", 0.0);
        uniformTime.set("deltaT0", 0.0);
        std::vector<const ParticleSet*> sets{&fluid};
        if (result.walls.size() > 0) sets.push_back(&result.walls);
        writeTimeFolder(caseDir, "0", sets, uniformTime, options);
        writeTank(caseDir, spec.tank);

        // What was made.
        vector lo = vector::Constant(HUGE_VAL), hi = vector::Constant(-HUGE_VAL);
        for (const auto& x : fluid.positions())
        {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        double mass = 0;
        for (double m : fluid.scalarField("m")) mass += m;
        const double pMax = *std::max_element(fluid.scalarField("p").begin(), fluid.scalarField("p").end());
        std::cout << "Particle set 'fluid': " << fluid.size() << " particles, spacing dx = " << spec.tank.dx << "\n";
        for (std::size_t r = 0; r < spec.regions.size(); ++r)
        {
            std::cout << "    region " << spec.regions[r].name << ": " << result.regionCounts[r] << " particles, volume "
                      << result.regionCounts[r] * std::pow(spec.tank.dx, spec.tank.dimension) << "\n";
        }
        std::cout << "    bounding box of particle centres: (" << lo.transpose() << ") (" << hi.transpose() << ")\n"
                  << "    total mass: " << std::setprecision(10) << mass << (spec.tank.dimension == 2 ? " (per unit depth)" : "")
                  << "\n"
                  << "    max initial pressure: " << pMax << "\n";
        if (result.walls.size() > 0)
            std::cout << "Particle set 'walls': " << result.walls.size() << " wall particles, " << spec.wallLayers
                      << " layers (for sphSchemes' walls { model fixedParticles; })\n";
        std::cout << "Written " << (caseDir / "0" / fluid.name()).string()
                  << (result.walls.size() > 0 ? ", " + (caseDir / "0" / result.walls.name()).string() : std::string())
                  << " and constant/tank\n";
        return app.end();
    });
}
