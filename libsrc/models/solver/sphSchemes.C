#include "sphSchemes.H"

#include <algorithm>
#include <sstream>

namespace sph
{

SphSchemes SphSchemes::read(const Dictionary& d, double dx, int dimension, double nu, double c0)
{
    SphSchemes s;
    try
    {
        s.kernel = Kernel::kindFromName(d.getWord("kernel"));
    }
    catch (const std::invalid_argument& e)
    {
        throw IOError(d.file(), d.entry("kernel").line, "kernel", e.what());
    }
    s.hByDx = d.getScalarOr("hByDx", 2.0);
    if (!(s.hByDx >= 1)) throw IOError(d.file(), d.entry("hByDx").line, "hByDx", "expected h/dx >= 1");
    s.lengthScaleByH = d.getScalarOr("lengthScale", 0.5);
    if (!(s.lengthScaleByH > 0)) throw IOError(d.file(), d.entry("lengthScale").line, "lengthScale", "expected a positive l/h");
    // The shifting law's length is Sun et al.'s 2h and not in question; the LES terms' l is
    // (doc/validation.md), so each has its own keyword.
    s.shiftingLengthScaleByH = d.getScalarOr("shiftingLengthScale", 2.0);
    if (!(s.shiftingLengthScaleByH > 0))
        throw IOError(d.file(), d.entry("shiftingLengthScale").line, "shiftingLengthScale", "expected a positive l_s/h");
    // Results do not depend on it (testNeighbourLists); speed and memory do (tests/benchmarks/README.md).
    s.neighbourSkinByH = d.getScalarOr("neighbourSkin", 0.5);
    if (!(s.neighbourSkinByH >= 0))
        throw IOError(d.file(), d.entry("neighbourSkin").line, "neighbourSkin", "expected a skin/h of zero or more");
    s.h = s.hByDx * dx;
    const double l = s.lengthScaleByH * s.h;

    s.continuity = ContinuityTerm::read(d.subDict("continuity"));
    s.pressureGradient = PressureGradientTerm::read(d.subDict("pressureGradient"));
    s.viscosity = ViscosityTerm::read(d.subDict("viscosity"), nu, s.h, c0, dimension);
    s.turbulence = TurbulenceTerm::read(d.subDict("turbulence"), l);
    s.densityDiffusion = DensityDiffusionTerm::read(d.subDict("densityDiffusion"), s.h, c0, l);
    s.particleShifting = ParticleShiftingTerm::read(d.subDict("particleShifting"), s.shiftingLengthScaleByH * s.h);
    s.freeSurface = FreeSurfaceDetection::read(d.subDict("freeSurface"));
    const Dictionary& walls = d.subDict("walls");
    s.walls.type = walls.getWordFrom("type", {"freeSlip", "noSlip"}) == "freeSlip" ? WallCondition::Type::freeSlip
                                                                                  : WallCondition::Type::noSlip;
    s.walls.model = walls.getWordFromOr("model", {"mirrorGhosts", "fixedParticles"}, "mirrorGhosts") == "mirrorGhosts"
                        ? WallCondition::Model::mirrorGhosts
                        : WallCondition::Model::fixedParticles;
    s.walls.repulsion = walls.getBoolOr("repulsion", true);
    s.walls.quadraticRepulsion = walls.getWordFromOr("repulsionLaw", {"quadratic", "linear"}, "quadratic") == "quadratic";
    if (d.found("particleRepulsion")) s.particleRepulsion = ParticleRepulsion::read(d.subDict("particleRepulsion"));
    d.found("scheme");  // the preset's name, informative
    // Any other sub-dictionary whose type is a registered run-time term is one more term; built here once
    // to check its keywords (the solver builds it again for its dimension).
    static const std::vector<std::string> builtIn{"kernel", "hByDx", "lengthScale", "shiftingLengthScale", "neighbourSkin", "scheme", "continuity",
                                                  "pressureGradient", "viscosity", "turbulence", "densityDiffusion",
                                                  "particleShifting", "freeSurface", "walls", "particleRepulsion"};
    for (const Dictionary::Entry& e : d.entries())
    {
        if (!e.isDict() || std::find(builtIn.begin(), builtIn.end(), e.keyword) != builtIn.end()) continue;
        // Read the type without marking anything known: a sub-dictionary that is not a registered term
        // stays an unknown keyword, reported with the nearest built-in one ("viscocity": "viscosity"?).
        std::string type;
        int typeLine = e.line;
        for (const Dictionary::Entry& te : e.dict->entries())
            if (te.keyword == "type" && te.value.size() == 1)
            {
                type = te.value[0].text;
                typeLine = te.line;
            }
        if (!pairTermTypes().count(type))
        {
            // Not a term: a misspelt built-in (near one of theirs) is left to the unknown-keyword check,
            // which names the nearest; anything else with a type names the registered terms.
            if (type.empty() || !nearestWord(e.keyword, builtIn).empty()) continue;
            std::string registered;
            for (const auto& [name, unused] : pairTermTypes()) registered += (registered.empty() ? "" : ", ") + name;
            throw IOError(e.file, typeLine, "type",
                          "'" + e.keyword + "' is not a built-in sub-dictionary, and its type '" + type +
                              "' is not a registered term (registered: " + (registered.empty() ? "none" : registered) +
                              "; built-in: " + [&] {
                                  std::string b;
                                  for (const auto& k : builtIn) b += (b.empty() ? "" : ", ") + k;
                                  return b;
                              }() + "). A term of your own is registered with registerPairTerm in the file "
                                    "that is linked into the application (doc/architecture.md)");
        }
        const std::string key = e.keyword;
        const Dictionary& sub = d.subDict(key);
        sub.getWord("type");
        const PairTermType& t = pairTermTypes().at(type);
        const PairTermContext context{dimension, s.h, dx, 0.0, nu, c0};
        t.make2(sub, context, t.channel);
        sub.checkUnknownKeywords();
        s.runtimeTerms.emplace_back(key, sub);
    }
    d.checkUnknownKeywords();

    // Combinations that have no meaning.
    if (s.continuity.ale() && !s.particleShifting.enabled())
    {
        const Dictionary& c = d.subDict("continuity");
        throw IOError(c.file(), c.entry("type").line, "type",
                      "quasiLagrangian continuity needs particleShifting (its ALE terms are the shifting's corrections)");
    }
    if (s.pressureGradient.tensileControl() && !s.freeSurface.enabled())
    {
        const Dictionary& p = d.subDict("pressureGradient");
        throw IOError(p.file(), p.entry("type").line, "type",
                      "tensileControl needs freeSurface marrone: the control is switched off at the free surface");
    }
    if (s.particleRepulsion.enabled() && s.particleRepulsion.pairs == ParticleRepulsion::Pairs::nearSurface && !s.freeSurface.enabled())
    {
        const Dictionary& r = d.subDict("particleRepulsion");
        throw IOError(r.file(), r.found("pairs") ? r.entry("pairs").line : r.entry("type").line, "pairs",
                      "pairs nearSurface needs freeSurface marrone (it acts where a particle is flagged surface or band)");
    }
    return s;
}

SphSchemes SphSchemes::read(const std::filesystem::path& caseDir, double dx, int dimension, double nu, double c0)
{
    const auto file = caseDir / "system/sphSchemes";
    if (!std::filesystem::exists(file)) throw IOError(file.string(), 0, "", "file not found");
    return read(Dictionary::read(file), dx, dimension, nu, c0);
}

std::string SphSchemes::summary() const
{
    std::ostringstream os;
    auto onOff = [](bool b) { return b ? "" : " (off)"; };
    os << "    kernel            " << (kernel == Kernel::Kind::wendlandC2 ? "wendlandC2" : "cubicSpline") << ", h = "
       << h << " (h/dx = " << hByDx << "), l = " << lengthScaleByH << " h = " << lengthScaleByH * hByDx
       << " dx (LES terms), l_s = " << shiftingLengthScaleByH << " h (shifting), neighbour skin "
       << neighbourSkinByH << " h\n"
       << "    continuity        " << (continuity.ale() ? "quasiLagrangian (ALE terms)" : "lagrangian") << "\n"
       << "    pressureGradient  " << (pressureGradient.tensileControl() ? "tensileControl" : "plain") << "\n"
       << "    viscosity         "
       << (viscosity.type == ViscosityTerm::Type::none ? "none"
           : viscosity.type == ViscosityTerm::Type::laminar ? "laminar" : "artificial")
       << ", nu_eff = " << viscosity.nuEff << onOff(viscosity.enabled()) << "\n"
       << "    turbulence        " << (turbulence.enabled() ? "smagorinsky, Cs = " + std::to_string(turbulence.Cs) : "none") << "\n"
       << "    densityDiffusion  ";
    switch (densityDiffusion.type)
    {
    case DensityDiffusionTerm::Type::none: os << "none"; break;
    case DensityDiffusionTerm::Type::molteniColagrossi: os << "molteniColagrossi, delta = " << densityDiffusion.delta; break;
    case DensityDiffusionTerm::Type::antuono: os << "antuono, delta = " << densityDiffusion.delta; break;
    case DensityDiffusionTerm::Type::deltaLES:
        os << "deltaLES, Cdelta = " << densityDiffusion.Cdelta << ", nu^delta <= "
           << (densityDiffusion.maxDelta > 0 ? std::to_string(densityDiffusion.maxDelta) + " h c0" : std::string("(no cap)"));
        break;
    }
    os << "\n    particleShifting  "
       << (particleShifting.enabled() ? "deltaPlus, Uref = " + std::to_string(particleShifting.Uref) : std::string("none")) << "\n"
       << "    freeSurface       " << (freeSurface.enabled() ? "marrone" : "none") << "\n"
       << "    walls             " << (walls.type == WallCondition::Type::freeSlip ? "freeSlip" : "noSlip")
       << (walls.model == WallCondition::Model::mirrorGhosts ? " mirror ghosts" : " fixed wall particles")
       << (walls.model == WallCondition::Model::mirrorGhosts && walls.repulsion
               ? std::string(", wall repulsion ") + (walls.quadraticRepulsion ? "quadratic" : "linear")
               : std::string())
       << "\n";
    if (particleRepulsion.enabled()) os << "    particleRepulsion " << particleRepulsion.summary() << "\n";
    for (const auto& [name, dict] : runtimeTerms)
    {
        const std::string type = dict.getWord("type");
        os << "    " << name << std::string(name.size() < 18 ? 18 - name.size() : 1, ' ') << type << " (run-time term, channel "
           << channelNames()[static_cast<std::size_t>(pairTermTypes().at(type).channel)] << ")\n";
    }
    return os.str();
}

} // namespace sph
