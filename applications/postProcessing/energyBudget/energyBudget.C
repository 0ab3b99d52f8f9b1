// energyBudget: the energy budget of a run from the energy function object's output,
//
//   -P_ext + dE_M/dt + dE_C/dt = P_V + P_V^turb + P_N,
//
// merged over restarts from postProcessing/<function>/<startTime>/energy.dat, with the channels its
// header names (a run-time term's W<x>/P<x> too: WN_<term> a part of WN, any other physical; see
// energyBudget.H). It writes, in
// postProcessing/<function>/:
//
//   budget.csv          external work, the energy dissipated by each channel and its share, the changes
//                       of EM and EC, and the largest residual relative to the largest external work
//   events.csv          impact events: from where D(t) = -(PV + PVturb + PN) exceeds a threshold to where
//                       it falls below half of it (-release; -mergeGap joins close bursts), with the
//                       energy each channel dissipated
//   budgetSeries.dat    the plotted curves; budget.gp the gnuplot script of
//   budget.png          E_M + E_C - E_M0 - E_C0, Wext, -WV, -WVturb, -WN and the residual against time
//   dissipation.png     -PV, -PVturb, -PN and its parts, with the tank's acceleration in units of g

#include "application.H"
#include "energyBudget.H"

#include <iostream>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace
{

int energyBudget(int argc, char** argv)
{
    sph::Application app("energyBudget",
                         "Energy budget of a run: reads postProcessing/<function>/*/energy.dat (merged over\n"
                         "restarts), prints and writes budget.csv and events.csv, and plots budget.png and\n"
                         "dissipation.png with gnuplot, all in postProcessing/<function>/.",
                         false);
    app.options().add_options()
        ("function", po::value<std::string>()->default_value("energy"), "name of the energy function object")
        ("threshold", po::value<double>()->default_value(0.1, "0.1"),
         "impact events: where the dissipation rate exceeds this fraction of its maximum (0 < f < 1)")
        ("release", po::value<double>()->default_value(0.5, "0.5"),
         "impact events: an event ends where the rate falls below this fraction of the threshold (0 < r <= 1;"
         " 1 = no hysteresis)")
        ("mergeGap", po::value<double>()->default_value(0, "0"),
         "impact events: an event starting less than this time [s] after the previous one's end joins it");
    if (!app.parse(argc, argv)) return 0;

    const std::string function = app.get<std::string>("function");
    const double fraction = app.get<double>("threshold");
    const double release = app.get<double>("release");    // findImpactEvents checks the ranges
    const double mergeGap = app.get<double>("mergeGap");
    if (!(fraction > 0 && fraction < 1))
        throw std::runtime_error("-threshold must be a fraction between 0 and 1 (exclusive), found " + std::to_string(fraction));

    const fs::path dir = app.casePath() / "postProcessing" / function;
    sph::EnergySeries series = sph::readEnergySeries(dir);
    std::cout << "Reading " << (fs::path("postProcessing") / function).generic_string() << "\n";
    for (const sph::EnergySource& source : series.sources)
    {
        std::cout << "    " << fs::relative(source.file, app.casePath()).generic_string() << ": " << source.rows
                  << " rows, t = " << source.tFirst << " .. " << source.tLast;
        if (source.replaced)
            std::cout << " (replaces " << source.replaced << (source.replaced == 1 ? " row" : " rows") << " of the run before)";
        std::cout << "\n";
    }
    std::cout << "    merged: " << series.size() << " rows\n";

    const sph::EnergyBudget budget = sph::computeEnergyBudget(series);
    const sph::ImpactEvents events = sph::findImpactEvents(series, fraction, budget, release, mergeGap);
    const sph::TankAccelerationCurve acceleration = sph::tankAcceleration(app.casePath(), series, series.warnings);
    for (const std::string& w : series.warnings) std::cerr << "Warning: " << w << "\n";

    std::cout << "\n";
    sph::printEnergyBudget(std::cout, budget);
    std::cout << "\n";
    sph::printImpactEvents(std::cout, events);

    sph::writeBudgetCsv(dir / "budget.csv", budget);
    sph::writeEventsCsv(dir / "events.csv", events);
    sph::writeBudgetPlotFiles(dir, series, events, acceleration);
    const std::string prefix = (fs::path("postProcessing") / function).generic_string() + "/";
    std::cout << "\nWritten " << prefix << "budget.csv, " << prefix << "events.csv, " << prefix << "budgetSeries.dat, "
              << prefix << "budget.gp\n";
    switch (sph::runGnuplot(dir))
    {
    case sph::GnuplotResult::done:
        std::cout << "Plotted " << prefix << "budget.png, " << prefix << "dissipation.png\n";
        break;
    case sph::GnuplotResult::missing:
        std::cerr << "Warning: gnuplot not found: no plots (run `gnuplot budget.gp` in " << prefix << " later)\n";
        break;
    case sph::GnuplotResult::failed:
        std::cerr << "Warning: gnuplot failed on " << prefix << "budget.gp: the plots may be missing\n";
        break;
    }
    return app.end();
}

} // namespace

int main(int argc, char** argv)
{
    return sph::runMain([&] { return energyBudget(argc, argv); });
}
