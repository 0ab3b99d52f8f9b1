#include "flowSolver.H"

#include "fixedWallParticles.H"
#include "mirrorGhosts.H"
#include "periodicImages.H"
#include "particleRepulsion.H"
#include "wallRepulsion.H"

#include <Eigen/Dense>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <tuple>
#include <utility>

namespace sph
{

namespace
{

// Reductions run over fixed chunks of particles: the sums do not depend on the thread count.
constexpr std::size_t chunkSize = 256;

std::size_t chunkCount(std::size_t n) { return (n + chunkSize - 1) / chunkSize; }

template<class Vec>
Vec toDim(const vector& v)
{
    Vec r;
    for (int a = 0; a < Vec::RowsAtCompileTime; ++a) r[a] = v[a];
    return r;
}

template<class Vec>
vector to3(const Vec& v)
{
    vector r = vector::Zero();
    for (int a = 0; a < Vec::RowsAtCompileTime; ++a) r[a] = v[a];
    return r;
}

// Resizes a list whose old contents are about to be overwritten. Growing past the capacity frees the old
// buffer first, so the peak is not old + new (a vector's resize copies into the new buffer before it
// frees the old: 1 kB per particle more in 3D, measured), and leaves 5 % of room, so that a list which
// grows by a few pairs per build does not reallocate at every one.
void resizeDiscarding(std::vector<int>& v, std::size_t n)
{
    if (n > v.capacity())
    {
        std::vector<int>().swap(v);
        v.reserve(n + n / 20);
    }
    v.resize(n);
}

// v[i] += v[i - 1] for i = 1, 2, ...: an inclusive prefix sum in place, in parallel for long lists (each
// thread's block summed, the blocks' offsets in order, then added; integers, so exactly the serial sums).
void prefixSum(std::vector<std::size_t>& v)
{
    const std::size_t n = v.size();
    const int threads = omp_get_max_threads();
    if (threads == 1 || n < 65536)
    {
        for (std::size_t i = 1; i < n; ++i) v[i] += v[i - 1];
        return;
    }
    std::vector<std::size_t> blockSum(static_cast<std::size_t>(threads) + 1, 0);
#pragma omp parallel num_threads(threads)
    {
        const std::size_t b = static_cast<std::size_t>(omp_get_thread_num()), nb = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t begin = n * b / nb, end = n * (b + 1) / nb;
        for (std::size_t i = begin + 1; i < end; ++i) v[i] += v[i - 1];
        if (end > begin) blockSum[b + 1] = v[end - 1];
#pragma omp barrier
#pragma omp single
        for (std::size_t k = 1; k <= nb; ++k) blockSum[k] += blockSum[k - 1];
        for (std::size_t i = begin; i < end; ++i) v[i] += blockSum[b];
    }
}

// Calls f(term, index) for each term of a tuple, index a compile-time constant: the pair loop is
// resolved at compile time over the terms, and a switched-off term costs one branch.
template<class Tuple, class F, std::size_t... I>
void forEachTermImpl(const Tuple& terms, F&& f, std::index_sequence<I...>)
{
    (f(std::get<I>(terms), std::integral_constant<std::size_t, I>{}), ...);
}

template<class Tuple, class F>
void forEachTerm(const Tuple& terms, F&& f)
{
    forEachTermImpl(terms, f, std::make_index_sequence<std::tuple_size_v<Tuple>>{});
}

// Calls f(sums...) with one zeroed GradientSums<D> of each part of the tuple, each a local of its own:
// the compiler then keeps them in registers, which it did not for one tuple of them (callgrind: 30 %
// more instructions in the deltaSPH gradient pass).
template<int D, std::size_t K = 0, class Tuple, class F, class... S>
void withGradientSums(const Tuple& parts, F&& f, S&... sums)
{
    if constexpr (K == std::tuple_size_v<Tuple>) f(sums...);
    else
    {
        typename std::tuple_element_t<K, Tuple>::template GradientSums<D> sum{};
        withGradientSums<D, K + 1>(parts, f, sums..., sum);
    }
}

// body(c, begin, end) for every fixed chunk c of the N fluid targets, the chunks handed out to the
// threads one at a time: a reduction summed chunk by chunk does not depend on the thread count.
template<class Body>
void forEachChunk(std::size_t N, Body&& body)
{
    const std::size_t nChunks = chunkCount(N);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t c = 0; c < nChunks; ++c) body(c, c * chunkSize, std::min(N, (c + 1) * chunkSize));
}

// Mirror ghosts mirror across the box's planes: a tank of another shape needs the fixed wall particles.
// Empty when the settings agree.
std::string tankShapeConflict(const FlowSettings& settings)
{
    if (settings.tank.shape.type == TankShape::Type::box || settings.schemes.walls.model == WallCondition::Model::fixedParticles)
        return "";
    return "the tank is a " + tankShapeName(settings.tank) + " (constant/tank), and mirror ghosts need an axis-aligned box: "
           "expected walls { model fixedParticles; } with blockParticles' wallParticles { }";
}

} // namespace

FlowSettings readFlowSettings(const std::filesystem::path& caseDir, const Tank& tank)
{
    FlowSettings settings;
    settings.tank = tank;
    settings.transport = readTransportProperties(caseDir);
    settings.gravity = readGravity(caseDir);
    settings.motion = readMotionProperties(caseDir, settings.gravity);
    settings.schemes = SphSchemes::read(caseDir, tank.dx, tank.dimension, settings.transport.nu, settings.transport.c0);
    if (const std::string why = tankShapeConflict(settings); !why.empty())
    {
        const Dictionary d = Dictionary::read(caseDir / "system/sphSchemes");
        throw IOError(d.file(), d.found("walls") ? d.entry("walls").line : 0, "walls/model", why);
    }
    return settings;
}

const char* phaseName(Phase p)
{
    switch (p)
    {
    case Phase::state: return "state, NaN check";
    case Phase::sources: return "sources (images, ghosts)";
    case Phase::neighbourBuild: return "neighbour build";
    case Phase::neighbourStage: return "neighbour stage filter";
    case Phase::walls: return "wall particles";
    case Phase::gradients: return "gradient pass";
    case Phase::freeSurface: return "free-surface pass";
    case Phase::force: return "force pass";
    case Phase::integration: return "integration";
    case Phase::count: break;
    }
    return "?";
}

void writePhaseTable(std::ostream& os, const PhaseTimes& times, const std::vector<std::pair<std::string, double>>& extra,
                     double wall)
{
    const std::ios::fmtflags flags = os.flags();
    const std::streamsize precision = os.precision();
    os << "\nPhase                        seconds   share\n";
    double booked = 0;
    auto row = [&](const std::string& name, double seconds) {
        os << std::left << std::setw(27) << name << std::right << std::fixed << std::setprecision(3) << std::setw(10)
           << seconds << std::setprecision(1) << std::setw(7) << 100 * seconds / std::max(wall, 1e-300) << " %\n";
    };
    for (int p = 0; p < static_cast<int>(Phase::count); ++p)
    {
        row(phaseName(static_cast<Phase>(p)), times.seconds[p]);
        booked += times.seconds[p];
    }
    for (const auto& [name, seconds] : extra)
    {
        row(name, seconds);
        booked += seconds;
    }
    row("other", wall - booked);
    row("total", wall);
    os.flags(flags);
    os.precision(precision);
    os << times.evaluations << " right-hand sides, " << times.neighbourBuilds << " neighbour-list builds\n";
}

template<int D>
FlowSolver<D>::FlowSolver(const FlowSettings& settings, const ParticleSet& fluid)
    : settings_(settings),
      kernel_(settings.schemes.kernel, D, settings.schemes.h),
      h_(settings.schemes.h),
      support_(kernel_.supportRadius()),
      support2_(support_ * support_)
{
    skin_ = settings.schemes.neighbourSkinByH * h_;
    if (settings.tank.dimension != D) throw std::invalid_argument("the tank's dimension does not match the solver's");
    if (const std::string why = tankShapeConflict(settings); !why.empty()) throw std::invalid_argument(why);
    const std::size_t N = fluid.size();
    m_ = fluid.scalarField("m");
    id_ = fluid.labelField("id");
    state_.x.resize(N);
    state_.u.resize(N);
    state_.rho = fluid.scalarField("rho");
    const auto& x = fluid.positions();
    const auto& U = fluid.vectorField("U");
    for (std::size_t i = 0; i < N; ++i)
    {
        state_.x[i] = toDim<Vec>(x[i]);
        state_.u[i] = toDim<Vec>(U[i]);
    }
    settings_.schemes.particleShifting.WdxInverse = 1.0 / kernel_.W(settings.tank.dx);
    const PairTermContext context{D, h_, settings.tank.dx, settings.transport.rho0, settings.transport.nu, settings.transport.c0};
    for (const auto& [name, dict] : settings.schemes.runtimeTerms)
    {
        const PairTermType& type = pairTermTypes().at(dict.getWord("type"));
        if constexpr (D == 2) runtimeTerms_.push_back(type.make2(dict, context, type.channel));
        else runtimeTerms_.push_back(type.make3(dict, context, type.channel));
    }
    // The boundary model's sources after the periodic images (a halo of another process's particles
    // would be one more provider).
    providers_.push_back(std::make_unique<PeriodicImages<D>>());
    if (settings_.schemes.walls.model == WallCondition::Model::fixedParticles)
        providers_.push_back(std::make_unique<FixedWallParticles<D>>(wallX_, wallVolume_));
    else
        providers_.push_back(std::make_unique<MirrorGhosts<D>>());
    for (auto& k : k_)
    {
        k.dx.resize(N);
        k.du.resize(N);
        k.drho.resize(N);
    }
}

template<int D>
void FlowSolver<D>::setWallParticles(const ParticleSet& walls)
{
    if (settings_.schemes.walls.model != WallCondition::Model::fixedParticles)
        throw std::invalid_argument("wall particles given, but sphSchemes' walls use mirror ghosts (model fixedParticles)");
    wallX_.clear();
    for (const vector& x : walls.positions()) wallX_.push_back(toDim<Vec>(x));
    // Across a periodic side the fluid must see the wall particles of the other end: their images,
    // made once (the wall particles are fixed in the tank's frame), within a support of either side,
    // axis by axis from what exists so far (as the fluid's images).
    const Tank& tank = settings_.tank;
    for (int a = 0; a < D; ++a)
    {
        if (tank.side(a, false) != BoundaryType::periodic) continue;
        const double lo = tank.min[a], hi = tank.max[a], period = hi - lo;
        const std::size_t existing = wallX_.size();
        for (std::size_t k = 0; k < existing; ++k)
        {
            Vec image = wallX_[k];
            if (wallX_[k][a] < lo + support_)
            {
                image[a] += period;
                wallX_.push_back(image);
                image[a] -= period;
            }
            if (wallX_[k][a] > hi - support_)
            {
                image[a] -= period;
                wallX_.push_back(image);
            }
        }
    }
    wallVolume_ = std::pow(settings_.tank.dx, D);
    listsBuilt_ = false;  // the sources change
}

template<int D>
typename FlowSolver<D>::Vec FlowSolver<D>::wallOffset(double t) const
{
    if (settings_.motion.frame == Frame::tank) return Vec::Zero();
    const auto& m = settings_.motion.motion;
    return toDim<Vec>(m.displacement(t) * m.direction());
}

template<int D>
typename FlowSolver<D>::Vec FlowSolver<D>::wallVelocity(double t) const
{
    if (settings_.motion.frame == Frame::tank) return Vec::Zero();
    const auto& m = settings_.motion.motion;
    return toDim<Vec>(m.velocity(t) * m.direction());
}

template<int D>
typename FlowSolver<D>::Vec FlowSolver<D>::bodyForce(double t) const
{
    Vec f = toDim<Vec>(settings_.gravity);
    if (settings_.motion.frame == Frame::tank)
    {
        const auto& m = settings_.motion.motion;
        f -= toDim<Vec>(m.acceleration(t) * m.direction());
    }
    return f;
}

// The force per unit mass in the walls' frame (gravity less the tank's acceleration), whatever frame
// the case is solved in: the ghosts' hydrostatic correction continues the pressure field across a wall.
template<int D>
typename FlowSolver<D>::Vec FlowSolver<D>::wallFrameForce(double t) const
{
    const auto& motion = settings_.motion.motion;
    return toDim<Vec>(settings_.gravity - motion.acceleration(t) * motion.direction());
}

// ---------------------------------------------------------------------------------------------------
// Sources: the fluid, then each source provider's (boundaries/): its periodic images, then the mirror
// ghosts of the walls (Colagrossi & Landrini 2003) or the fixed wall particles. Each provider plans at a
// neighbour build, with the skin as margin, from the sources planned before it (so corners get their
// images and double ghosts), and fills its sources at each stage, switching each on only where the rule
// without a skin would have made it: the sources that take part are those of a plan made at that stage.
template<int D>
SourceStage<D> FlowSolver<D>::sourceStage(const State& s, double t) const
{
    return SourceStage<D>{settings_.tank, wallOffset(t), wallVelocity(t), wallFrameForce(t), settings_.transport.rho0,
                          settings_.transport.c0, settings_.transport, support_, skin_,
                          settings_.schemes.walls.type == WallCondition::Type::noSlip, s.u.data(), m_.data(), p_.data()};
}

template<int D>
SourceArrays<D> FlowSolver<D>::sourceArrays()
{
    return SourceArrays<D>{xs_, us_, uvs_, origin_, rhos_, ps_, Vs_, parent_, reflect_, active_, dus_, gradRhos_, nuTs_, nuDs_};
}

template<int D>
void FlowSolver<D>::planSources(const State& s, double t)
{
    const SourceStage<D> stage = sourceStage(s, t);
    std::vector<Vec> x(s.x.begin(), s.x.end());  // the planned sources' positions
    for (auto& provider : providers_) provider->plan(stage, x);
    nImagesEnd_ = x.size();  // the first of the walls' sources
    for (auto it = providers_.rbegin(); it != providers_.rend() && (*it)->wallSources(); ++it) nImagesEnd_ = (*it)->begin();
    firstWall_ = settings_.schemes.walls.model == WallCondition::Model::fixedParticles ? providers_.back()->begin()
                                                                                      : providers_.back()->end();
}

// The sources at time t: the fluid's, then each provider's from its plan.
template<int D>
void FlowSolver<D>::fillSources(const State& s, double t)
{
    const std::size_t N = size();
    const std::size_t S = providers_.back()->end();
    for (auto* v : {&xs_, &us_, &uvs_, &origin_}) v->resize(S);
    for (auto* v : {&rhos_, &ps_, &Vs_}) v->resize(S);
    parent_.resize(S);
    reflect_.resize(S);
    active_.resize(S);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < N; ++i)
    {
        xs_[i] = s.x[i];
        us_[i] = s.u[i];
        uvs_[i] = s.u[i];
        rhos_[i] = s.rho[i];
        ps_[i] = p_[i];
        Vs_[i] = V_[i];
        origin_[i] = s.x[i];
        parent_[i] = static_cast<int>(i);
        reflect_[i] = 0;
        active_[i] = 1;
    }
    const SourceStage<D> stage = sourceStage(s, t);
    SourceArrays<D> arrays = sourceArrays();
    for (const auto& provider : providers_) provider->fill(stage, arrays);
}

// Fixed wall particles (Adami, Hu & Adams 2012, eqs. 27-28): the pressure a Shepard sum of the fluid's,
// corrected hydrostatically for the force per unit mass the walls feel (g - a_w), the velocity for the
// viscous term 2 U_w - u~ (no slip) or u~ (free slip), with u~ the Shepard sum of the fluid's; density
// from the state equation. A wall particle with no fluid in reach keeps p = 0, rho = rho0.
// Two choices make the hydrostatic state the fluid starts in (blockParticles: p = rho0 g depth, V = dx^D)
// an exact state of the wall layer, as it is of the mirror ghosts (doc/architecture.md, the still tank):
// the correction carries rho0, not Adami's rho_f (with rho_f the wall's density is not the fluid's
// linear field continued, and the density diffusion across the wall pairs is not zero: 0.45 kg/m^3/s
// in the bottom row of the still box, none with rho0); and a wall particle's volume is its lattice
// cell's, dx^D, as the fluid's is (with m_w/rho_w, m_w = rho0 dx^D, the wall's volume falls short by
// p_w/(rho0 c0^2) and the bottom row starts with a downward acceleration of 0.065 g; 0.005 g with dx^D,
// 0.0043 g of it the linear state equation's 1 - rho0/rho).
template<int D>
void FlowSolver<D>::extrapolateWallParticles(double t)
{
    const std::size_t S = xs_.size();
    if (firstWall_ == S) return;
    const double rho0 = settings_.transport.rho0, c0 = settings_.transport.c0;
    const Vec fWall = wallFrameForce(t), Uw = wallVelocity(t);
    const bool noSlip = settings_.schemes.walls.type == WallCondition::Type::noSlip;
#pragma omp parallel for schedule(static)
    for (std::size_t w = firstWall_; w < S; ++w)
    {
        double sumW = 0, sumP = 0;
        Vec sumR = Vec::Zero(), sumU = Vec::Zero();
        for (std::size_t q = wallNbrStart_[w - firstWall_]; q < wallNbrEnd_[w - firstWall_]; ++q)
        {
            const std::size_t f = static_cast<std::size_t>(wallNbrIndex_[q]);
            const Vec r = xs_[w] - xs_[f];
            const double W = kernel_.W(r.norm());
            sumW += W;
            sumP += ps_[f] * W;
            sumR += W * r;
            sumU += us_[f] * W;
        }
        double p = settings_.transport.pBackground;
        Vec uTilde = Uw;
        if (sumW > 0)
        {
            p = (sumP + rho0 * fWall.dot(sumR)) / sumW;
            uTilde = sumU / sumW;
        }
        ps_[w] = p;
        rhos_[w] = settings_.transport.density(p);
        Vs_[w] = wallVolume_;
        uvs_[w] = noSlip ? Vec(2 * Uw - uTilde) : uTilde;
    }
}

// ---------------------------------------------------------------------------------------------------
// The lists of every pair within support + skin, from a cell-linked list with cells of a
// buildCellsPerRadius-th of that radius, each target's list sorted by source index: a stage's pairs are
// then visited in source order, whichever build they come from (and whatever the cells).
template<int D>
void FlowSolver<D>::buildNeighbourLists(double t)
{
    const std::size_t N = size();
    const std::size_t S = xs_.size();
    const double radius = support_ + skin_, radius2 = radius * radius;
    const long reach = buildCellsPerRadius;
    const double cell = radius / static_cast<double>(reach);
    // A grid over the sources' bounding box (a minimum and a maximum: exact in any order).
    double loA[D], hiA[D];
    for (int a = 0; a < D; ++a) loA[a] = HUGE_VAL, hiA[a] = -HUGE_VAL;
#pragma omp parallel for schedule(static) reduction(min : loA[:D]) reduction(max : hiA[:D])
    for (std::size_t k = 0; k < S; ++k)
        for (int a = 0; a < D; ++a)
        {
            loA[a] = std::min(loA[a], xs_[k][a]);
            hiA[a] = std::max(hiA[a], xs_[k][a]);
        }
    Vec lo, hi;
    for (int a = 0; a < D; ++a) lo[a] = loA[a], hi[a] = hiA[a];
    std::array<long, 3> n{1, 1, 1};
    for (int a = 0; a < D; ++a) n[a] = std::max<long>(1, static_cast<long>((hi[a] - lo[a]) / cell) + 1);
    const long nCells = n[0] * n[1] * n[2];
    long cellsPerRadiusCell = 1;  // the bound on the grid below was set for cells of one radius
    for (int a = 0; a < D; ++a) cellsPerRadiusCell *= reach;
    if (nCells > (64 * static_cast<long>(S) + 1024) * cellsPerRadiusCell)
    {
        std::ostringstream os;
        os << "particles spread over " << (hi - lo).transpose() << ": far outside the tank";
        throw FlowFailure(os.str());
    }
    auto cellCoord = [&](double x, int a) {
        return std::min<long>(n[a] - 1, std::max<long>(0, static_cast<long>((x - lo[a]) / cell)));
    };
    auto cellIndex = [&](const Vec& x) {
        long c = 0;
        for (int a = D - 1; a >= 0; --a) c = c * n[a] + cellCoord(x[a], a);
        return c;
    };
    // Counting sort of the sources by cell: the cells found in parallel, counted and placed in order.
    cellStart_.assign(static_cast<std::size_t>(nCells) + 1, 0);
    const std::unique_ptr<int[]> cellOf(new int[S]);  // every entry written below: no zeroing
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < S; ++k) cellOf[k] = static_cast<int>(cellIndex(xs_[k]));
    for (std::size_t k = 0; k < S; ++k) ++cellStart_[static_cast<std::size_t>(cellOf[k]) + 1];
    for (long c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    cellSources_.resize(S);
    {
        std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t k = 0; k < S; ++k) cellSources_[fill[cellOf[k]]++] = static_cast<int>(k);
    }

    // The rows of cells (along x) within `reach` cells in y and z, each cut to the x-range the sphere of
    // the radius spans at the row's nearest y and z: a row or cells wholly beyond the radius are not
    // scanned. Every cut keeps a margin of 1e-7 cell against round-off in the cell coordinates, so no
    // pair within the radius is lost; the distance test then decides.
    const double margin = 1e-7 * cell;
    auto gap = [&](double x, long c, int a) {  // the distance from x to cell c's slab along axis a
        const double cLo = lo[a] + static_cast<double>(c) * cell, cHi = cLo + cell;
        return std::max(0.0, std::max(cLo - x, x - cHi) - margin);
    };
    auto forNeighbours = [&](std::size_t i, auto&& visit) {
        const Vec& xi = xs_[i];
        std::array<long, 3> c{0, 0, 0};
        for (int a = 0; a < D; ++a) c[a] = cellCoord(xi[a], a);
        const long zLo = D == 3 ? std::max<long>(0, c[2] - reach) : 0, zHi = D == 3 ? std::min<long>(n[2] - 1, c[2] + reach) : 0;
        for (long cz = zLo; cz <= zHi; ++cz)
        {
            const double dz = D == 3 ? gap(xi[D - 1], cz, D - 1) : 0.0;
            for (long cy = std::max<long>(0, c[1] - reach); cy <= std::min<long>(n[1] - 1, c[1] + reach); ++cy)
            {
                const double dy = gap(xi[1], cy, 1);
                const double rest2 = radius2 - dy * dy - dz * dz;
                if (rest2 <= 0) continue;
                const double ext = std::sqrt(rest2) + margin;
                const long row = (cz * n[1] + cy) * n[0];
                const long x0 = cellCoord(xi[0] - ext, 0), x1 = cellCoord(xi[0] + ext, 0);
                // Cells x0..x1 of one row are contiguous in the sorted order.
                for (int q = cellStart_[row + x0]; q < cellStart_[row + x1 + 1]; ++q)
                {
                    const int k = cellSources_[q];
                    if (static_cast<std::size_t>(k) == i) continue;
                    if ((xs_[k] - xi).squaredNorm() < radius2) visit(k);
                }
            }
        }
    };
    // Count, prefix sum, fill and sort: `accept` picks the sources a target gathers from.
    auto build = [&](std::size_t first, std::size_t count, auto&& accept, std::vector<std::size_t>& start,
                     std::vector<int>& index) {
        start.resize(count + 1);  // the count pass writes every entry but the first
        start[0] = 0;
#pragma omp parallel for schedule(dynamic, 256)
        for (std::size_t i = 0; i < count; ++i)
        {
            std::size_t c = 0;
            forNeighbours(first + i, [&](int k) { c += accept(k); });
            start[i + 1] = c;
        }
        prefixSum(start);
        resizeDiscarding(index, start[count]);
#pragma omp parallel for schedule(dynamic, 256)
        for (std::size_t i = 0; i < count; ++i)
        {
            std::size_t q = start[i];
            forNeighbours(first + i, [&](int k) {
                if (accept(k)) index[q++] = k;
            });
            std::sort(index.begin() + static_cast<std::ptrdiff_t>(start[i]), index.begin() + static_cast<std::ptrdiff_t>(q));
        }
    };
    // Without a skin the lists are built for one stage only: built straight into the stage lists, which
    // the stage filter then compacts in place, so one list is held instead of two (in 3D the kept list
    // alone is 1.9 kB per particle).
    const bool kept = skin_ > 0;
    build(0, N, [](int) { return true; }, nbrStart_, kept ? verletIndex_ : nbrIndex_);
    if (kept) resizeDiscarding(nbrIndex_, verletIndex_.size());
    else std::vector<int>().swap(verletIndex_);
    nbrEnd_.resize(N);
    // Fixed wall particles gather from the fluid and its images only.
    build(firstWall_, S - firstWall_, [&](int k) { return static_cast<std::size_t>(k) < nImagesEnd_; }, wallNbrStart_,
          kept ? wallVerletIndex_ : wallNbrIndex_);
    if (kept) resizeDiscarding(wallNbrIndex_, wallVerletIndex_.size());
    else std::vector<int>().swap(wallVerletIndex_);
    wallNbrEnd_.resize(S - firstWall_);
    // The sources' positions at the build, for movedBeyondSkin (which needs none without a skin).
    if (kept)
    {
        xsBuild_.resize(S);
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < S; ++k) xsBuild_[k] = xs_[k];
    }
    else std::vector<Vec>().swap(xsBuild_);
    offsetBuild_ = wallOffset(t);
    listsBuilt_ = true;
}

// Whether a source or the walls moved more than half the skin since the build: then a pair within the
// support now may have been beyond support + skin at the build. A periodic wrap is such a move.
template<int D>
bool FlowSolver<D>::movedBeyondSkin(double t) const
{
    if (!listsBuilt_ || skin_ <= 0 || xsBuild_.size() != xs_.size()) return true;
    // With a margin below skin/2 against round-off in the distances.
    const double limit2 = 0.25 * skin_ * skin_ * (1 - 1e-6);
    if ((wallOffset(t) - offsetBuild_).squaredNorm() >= limit2) return true;
    const std::size_t S = xs_.size();
    double max2 = 0;
#pragma omp parallel for schedule(static) reduction(max : max2)
    for (std::size_t k = 0; k < S; ++k) max2 = std::max(max2, (xs_[k] - xsBuild_[k]).squaredNorm());
    return max2 >= limit2;
}

// The stage's lists: the build's pairs within the support between active sources, in the build's
// (source) order, with the same distance test as a build without a skin. Without a skin the build
// wrote the stage lists themselves, compacted here in place (each pair is read before it is written).
template<int D>
void FlowSolver<D>::filterNeighbourLists()
{
    auto filter = [&](std::size_t first, std::size_t count, std::size_t sourceEnd, const std::vector<std::size_t>& start,
                      const std::vector<int>& verlet, std::vector<int>& index, std::vector<std::size_t>& end) {
#pragma omp parallel for schedule(dynamic, 256)
        for (std::size_t i = 0; i < count; ++i)
        {
            const Vec xi = xs_[first + i];
            std::size_t q = start[i];
            for (std::size_t v = start[i]; v < start[i + 1]; ++v)
            {
                const int k = verlet[v];
                if (static_cast<std::size_t>(k) < sourceEnd && active_[k] && (xs_[k] - xi).squaredNorm() < support2_)
                    index[q++] = k;
            }
            end[i] = q;
        }
    };
    const bool kept = skin_ > 0;
    filter(0, size(), xs_.size(), nbrStart_, kept ? verletIndex_ : nbrIndex_, nbrIndex_, nbrEnd_);
    filter(firstWall_, xs_.size() - firstWall_, nImagesEnd_, wallNbrStart_, kept ? wallVerletIndex_ : wallNbrIndex_,
           wallNbrIndex_, wallNbrEnd_);
}

template<int D>
std::size_t FlowSolver<D>::neighbourPairs() const
{
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < nbrEnd_.size(); ++i) pairs += nbrEnd_[i] - nbrStart_[i];
    return pairs;
}

template<int D>
std::size_t FlowSolver<D>::neighbourListEntries() const
{
    return verletIndex_.size() + nbrIndex_.size() + wallVerletIndex_.size() + wallNbrIndex_.size();
}

template<int D>
void FlowSolver<D>::setNeighbourSkin(double skin)
{
    if (!(skin >= 0)) throw std::invalid_argument("the neighbour skin must be zero or positive");
    skin_ = skin;
    listsBuilt_ = false;
}

// The pair loops' one way through a target's neighbours: the stage's list, in source order.
template<int D>
template<class F>
void FlowSolver<D>::forEachNeighbour(std::size_t i, F&& f) const
{
    const int* index = nbrIndex_.data();
    const std::size_t end = nbrEnd_[i];
    for (std::size_t q = nbrStart_[i]; q < end; ++q) f(static_cast<std::size_t>(index[q]));
}

// ---------------------------------------------------------------------------------------------------
// The gradient (renormalisation) pass: the parts of gradientTerm.H in a tuple, shared ones first (L_i and
// lambda_i, the strain rate), then each term with work here: free-surface detection (the normal), the
// density diffusion (<grad rho>, nu^d), the Smagorinsky term (nu^T), the shifting (its raw velocity);
// then the run-time terms that asked for the pass. This loop owns the neighbour iteration: each pair's
// geometry once, every active part's sum in source order, then every active part's finish in order.
template<int D>
void FlowSolver<D>::renormalisationPass(const State& s)
{
    const std::size_t N = size();
    const SphSchemes& sc = settings_.schemes;
    // Each target's fields start at their defaults, which the active parts' finishes overwrite: set in
    // the pass's own loop (or, without one, a loop of their own), by the thread that owns the target.
    for (auto* v : {&lambda_, &nuT_, &nuD_}) v->resize(N);
    for (auto* v : {&gradRho_, &normal_, &du_}) v->resize(N);
    auto defaults = [this](std::size_t i) {
        lambda_[i] = 1.0;
        gradRho_[i] = normal_[i] = du_[i] = Vec::Zero();
        nuT_[i] = nuD_[i] = 0.0;
    };
    bool runtimeRenormalisation = false;
    runtimeGradientTerms_.clear();
    for (const auto& term : runtimeTerms_)
    {
        if (!term->gradientPass()) continue;
        term->beginGradientPass(N);
        runtimeGradientTerms_.push_back(term.get());
        runtimeRenormalisation = runtimeRenormalisation || term->needsRenormalisation();
    }
    const auto terms = std::make_tuple(
        Renormalisation{sc.needsRenormalisation() || runtimeRenormalisation},
        VelocityGradient{sc.turbulence.needsVelocityGradient() || sc.densityDiffusion.needsVelocityGradient()},
        sc.freeSurface, sc.densityDiffusion, sc.turbulence, sc.particleShifting);
    const std::size_t R = runtimeGradientTerms_.size();
    bool any = R > 0;
    forEachTerm(terms, [&](const auto& term, auto) { any = any || term.gradientActive(); });
    if (!any)
    {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < N; ++i) defaults(i);
        return;
    }
    const GradientSources<D> sources{xs_.data(), us_.data(), rhos_.data(), Vs_.data(), &kernel_};
    const GradientFields<D> fields{lambda_.data(), normal_.data(), gradRho_.data(), du_.data(), nuT_.data(), nuD_.data(), &switches_};
    const std::size_t firstGhost = nImagesEnd_;

    // Without run-time terms the loop is compiled without their (virtual) calls, which would keep each
    // pair's geometry in memory (callgrind: a third more instructions in the deltaSPH gradient pass).
    auto pass = [&](auto withRuntime) {
        constexpr bool runtime = decltype(withRuntime)::value;
        forEachChunk(N, [&](std::size_t, std::size_t begin, std::size_t end) {
        thread_local std::vector<RuntimeGradientSums<D>> runtimeSums;
        for (std::size_t i = begin; i < end; ++i)
        {
            defaults(i);
            const GradientTarget<D> target{i, s.x[i], s.u[i], s.rho[i], V_[i]};
            if (runtime) runtimeSums.assign(R, RuntimeGradientSums<D>{});
            withGradientSums<D>(terms, [&](auto&... sum) {
                const auto sums = std::tie(sum...);
                forEachNeighbour(i, [&](std::size_t j) {
                    const Vec xij = target.x - sources.x[j];
                    const double r = xij.norm();
                    const GradientGeometry<D> pair{j, xij, r, Vec(kernel_.F(r) * sources.V[j] * xij), j >= firstGhost};
                    forEachTerm(terms, [&](const auto& term, auto k) {
                        if (term.gradientActive()) term.gradientPair(sources, target, pair, std::get<decltype(k)::value>(sums));
                    });
                    if constexpr (runtime)
                        for (std::size_t q = 0; q < R; ++q) runtimeGradientTerms_[q]->gradientPair(sources, target, pair, runtimeSums[q]);
                });
                RenormalisedTarget<D> renormalised;
                forEachTerm(terms, [&](const auto& term, auto k) {
                    if (term.gradientActive()) term.gradientFinish(target, std::get<decltype(k)::value>(sums), renormalised, fields);
                });
                if constexpr (runtime)
                    for (std::size_t q = 0; q < R; ++q) runtimeGradientTerms_[q]->gradientFinish(target, runtimeSums[q], renormalised);
            });
        }
        });
    };
    if (R > 0) pass(std::true_type{});
    else pass(std::false_type{});
}

// ---------------------------------------------------------------------------------------------------
// Marrone et al. 2010: lambda thresholds and the scan test; then the band within 2h of the surface;
// then the shifting velocity's free-surface treatment and its limiter.
template<int D>
void FlowSolver<D>::freeSurfacePass(const State& s)
{
    const std::size_t N = size();
    const SphSchemes& sc = settings_.schemes;
    const auto& fs = sc.freeSurface;
    // The flags are switches of the step (stepSwitches.H): decided at its first stage, then held.
    if (fs.enabled() && (switches_.deciding() || flag_.size() != N))
    {
        flag_.assign(N, SurfaceFlag::interior);
        const double hs = fs.scanRadius * h_;
        const double sqrt2hs = std::sqrt(2.0) * hs;
#pragma omp parallel for schedule(dynamic, 256)
        for (std::size_t i = 0; i < N; ++i)
        {
            const double l = lambda_[i];
            if (l <= fs.lambdaSurface) { flag_[i] = SurfaceFlag::surface; continue; }
            if (l > fs.lambdaInterior) continue;
            const Vec n = normal_[i];
            const Vec T = s.x[i] + hs * n;
            bool covered = false;
            for (std::size_t q = nbrStart_[i]; q < nbrEnd_[i] && !covered; ++q)
            {
                const int j = nbrIndex_[q];
                covered = fs.covers(Vec(xs_[j] - s.x[i]), Vec(xs_[j] - T), n, hs, sqrt2hs);
            }
            if (!covered) flag_[i] = SurfaceFlag::surface;
        }
        // The band: within one support radius (2h) of a surface particle (ghosts carry their parent's flag).
        // The surface flags are read from a copy: reading flag_ while other threads write band flags
        // into it would be a data race, even though only the surface flags matter.
        surfaceOnly_.resize(N);
        for (std::size_t i = 0; i < N; ++i) surfaceOnly_[i] = flag_[i] == SurfaceFlag::surface;
#pragma omp parallel for schedule(dynamic, 256)
        for (std::size_t i = 0; i < N; ++i)
        {
            if (surfaceOnly_[i]) continue;
            for (std::size_t q = nbrStart_[i]; q < nbrEnd_[i]; ++q)
            {
                const int parent = parent_[nbrIndex_[q]];  // -1: a fixed wall particle, never a surface
                if (parent >= 0 && surfaceOnly_[static_cast<std::size_t>(parent)]) { flag_[i] = SurfaceFlag::band; break; }
            }
        }
    }
    const auto& shifting = sc.particleShifting;
    if (!shifting.enabled()) return;
    const bool detection = fs.enabled();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < N; ++i)
        du_[i] = shifting.limited(du_[i], detection, lambda_[i], detection && flag_[i] != SurfaceFlag::interior, normal_[i],
                                  [&](StepSwitches::Bit b, bool condition) { return switches_.hold(i, b, condition); });
    if (sc.particleRepulsion.enabled() && sc.particleRepulsion.conservative) keepShiftingOffContacts(s);
}

// The particle repulsion's power is m u . a, while its pair potential Phi changes with the transport
// velocity u + du: P = -dPhi/dt - sum_i m_i a_i . du_i. Where the shifting moves a particle along its
// contact force, the spring lets go energy that no force returns to the flow (measured: the flagship's
// 14 % WN_repulsion). So the shifting velocity of a particle in contact loses its component along the
// contact acceleration a_i: du -= (du . a) a / (|a|^2 + eps^2), eps = 1e-3 k R (a smooth fade as the
// contact ends, so no switch), which leaves P = -dPhi/dt: a conservative device whose work is the
// energy its springs hold.
template<int D>
void FlowSolver<D>::keepShiftingOffContacts(const State& s)
{
    const auto& rep = settings_.schemes.particleRepulsion;
    const ParticleRepulsionLaw<D> law(rep, settings_.tank.dx, h_, settings_.transport.c0, settings_.timeStep.maxCFL,
                                      settings_.timeStep.maxPairApproachNumber);
    const double range2 = law.range * law.range, eps = 1e-3 * law.stiffness * law.range;
    const bool fsOn = settings_.schemes.freeSurface.enabled();
    const std::size_t firstGhost = nImagesEnd_;
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < size(); ++i)
    {
        Vec a = Vec::Zero();
        const bool nearI = fsOn && flag_[i] != SurfaceFlag::interior;
        for (std::size_t q = nbrStart_[i]; q < nbrEnd_[i]; ++q)
        {
            const std::size_t j = static_cast<std::size_t>(nbrIndex_[q]);
            if (j >= firstGhost) continue;
            const Vec xij = s.x[i] - xs_[j];
            const double r2 = xij.squaredNorm();
            if (!(r2 < range2 && r2 > 0)) continue;
            const std::size_t pj = static_cast<std::size_t>(parent_[j]);
            if (repulsionActs(law, nearI, pj, fsOn)) a += law.acceleration(xij, r2, m_[i], m_[pj]);
        }
        const double a2 = a.squaredNorm();
        if (a2 > 0) du_[i] -= (du_[i].dot(a) / (a2 + eps * eps)) * a;
    }
}

// The sources' share of the gradient pass: the fluid's own, then each provider's (copied from the
// parent and mirrored for ghosts; a wall particle's its own).
template<int D>
void FlowSolver<D>::updateSourceAuxiliaries(const State& s, double t)
{
    const std::size_t S = xs_.size();
    for (auto* v : {&dus_, &gradRhos_}) v->resize(S);
    for (auto* v : {&nuTs_, &nuDs_}) v->resize(S);
    const std::size_t N = size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < N; ++i)
    {
        dus_[i] = du_[i];
        gradRhos_[i] = gradRho_[i];
        nuTs_[i] = nuT_[i];
        nuDs_[i] = nuD_[i];
    }
    const SourceStage<D> stage = sourceStage(s, t);
    const FluidAuxiliaries<D> fluid{du_.data(), gradRho_.data(), nuT_.data(), nuD_.data()};
    SourceArrays<D> arrays = sourceArrays();
    for (const auto& provider : providers_) provider->copyAuxiliaries(stage, fluid, arrays);
}

// Whether the particle repulsion acts between a target (nearI: a surface or band particle) and the fluid
// particle pj (an image's own): always with `pairs all`, with `pairs nearSurface` where either is near
// the surface. The force pass and the contact pass ask the same question here.
template<int D>
bool FlowSolver<D>::repulsionActs(const ParticleRepulsionLaw<D>& law, bool nearI, std::size_t pj, bool fsOn) const
{
    return !law.nearSurfaceOnly || nearI || (fsOn && flag_[pj] != SurfaceFlag::interior);
}

// ---------------------------------------------------------------------------------------------------
// One pair of the particle repulsion (terms/particleRepulsion.H) for target i: its acceleration where
// the pair is in the range (and, with `pairs nearSurface`, either particle is a surface or band one), its
// share of the contact stiffness Omega^2, and the pair's closing speed for the step's particleRepulsion limit.
template<int D>
void FlowSolver<D>::repelPair(const ParticleRepulsionLaw<D>& law, const PairTarget<D>& t, const PairGeometry<D>& g,
                              bool shift, bool fsOn, double range2, Vec& acc, double& omega2,
                              double& maxApproach) const
{
    const std::size_t pj = static_cast<std::size_t>(parent_[g.j]);  // an image's own fluid particle
    if (!repulsionActs(law, t.nearSurface, pj, fsOn)) return;
    const double r = std::sqrt(g.r2);
    const Vec vij = shift ? Vec(t.u + t.shift - us_[g.j] - dus_[g.j]) : Vec(t.u - us_[g.j]);
    maxApproach = std::max(maxApproach, law.approachSpeed(r, -g.xij.dot(vij) / r));
    if (g.r2 >= range2) return;
    acc += law.acceleration(g.xij, g.r2, m_[t.i], m_[pj]);
    omega2 += law.contactStiffness(r);
}

// ---------------------------------------------------------------------------------------------------
// The force pass: d rho/dt, du/dt, dx/dt and each channel's power (physics.md 3.4). The terms are the
// classes of terms/ (pairTerm.H's concept), in a tuple whose order is the order of the sums; this loop
// owns the neighbour iteration, the chunked reductions and the booking of every term's power from its
// own sums, so no term writes its power by hand.
template<int D>
void FlowSolver<D>::forcePass(const State& s, double t, Derivative& out, StageInfo& info)
{
    const std::size_t N = size();
    const SphSchemes& sc = settings_.schemes;
    const double rho0 = settings_.transport.rho0;
    const double K = ViscosityTerm::K(D);
    const bool shift = sc.particleShifting.enabled();
    const bool fsOn = sc.freeSurface.enabled();
    const bool tic = sc.pressureGradient.tensileControl();
    const Vec f = bodyForce(t);
    const Vec g = toDim<Vec>(settings_.gravity);
    const std::size_t firstGhost = nImagesEnd_;
    const Vec Uw = wallVelocity(t);
    const bool tankFrame = settings_.motion.frame == Frame::tank;
    const Vec aTank = f - g;  // -a_T in the tank frame, 0 in the inertial frame

    // The terms of the case, in the order their contributions are summed.
    const auto terms = std::make_tuple(PressureForce{}, TensileControlCorrection{sc.pressureGradient.tensileControl()},
                                       ContinuityDivergence{}, sc.viscosity, sc.turbulence, sc.densityDiffusion,
                                       AleTerms{sc.continuity.ale(), rho0});
    constexpr std::size_t nTerms = std::tuple_size_v<decltype(terms)>;
    const PairSources<D> sources{us_.data(), uvs_.data(), dus_.data(), gradRhos_.data(), rhos_.data(), ps_.data(),
                                 nuTs_.data(), nuDs_.data()};

    const std::size_t nChunks = chunkCount(N);
    // Per chunk: channel powers, each term's force on the walls (for the walls' work), maxima.
    struct ChunkSums
    {
        ChannelArray power{};
        std::array<Vec, nTerms> wallForce;
        std::vector<Vec> runtimeWallForce;  // the run-time terms'
        Vec repulsionWallForce = Vec::Zero();  // the wall repulsion's force on the fluid
        double maxAcc = 0, maxNuT = 0, maxNuD = 0, maxWallApproach = 0, maxPairApproach = 0;
        ChunkSums() { wallForce.fill(Vec::Zero()); }
    };
    const std::size_t R = runtimeTerms_.size();
    // Each chunk's sums are allocated by the thread that runs it, from that thread's heap arena: made
    // here one after another, the sums of chunks c and c + 1, which the two threads run at the same
    // time, shared cache lines (their ChannelArrays are heap blocks 80 B apart), written at every
    // particle from both cores.
    std::vector<std::unique_ptr<ChunkSums>> chunks(nChunks);
    const bool record = recordWallForces_ && !insideStep_;
    if (record) wallForce_.assign(N * wallSlots * 2, Vec::Zero());
    const Tank& tank = settings_.tank;
    const Vec offset = wallOffset(t);
    const bool repel = settings_.schemes.walls.model == WallCondition::Model::mirrorGhosts && settings_.schemes.walls.repulsion;
    const WallRepulsion<D> repulsion(tank.dx, h_, settings_.transport.c0, wallRepulsionRange, wallRepulsionFrequency,
                                     settings_.timeStep.maxCFL, settings_.timeStep.maxWallApproachNumber,
                                     settings_.schemes.walls.quadraticRepulsion);
    // The particle repulsion (terms/particleRepulsion.H): fluid pairs only (images included), never ghosts.
    const ParticleRepulsionLaw<D> pairRepulsion(sc.particleRepulsion, tank.dx, h_, settings_.transport.c0,
                                                settings_.timeStep.maxCFL, settings_.timeStep.maxPairApproachNumber);
    const double pairCheck2 = std::pow(pairRepulsion.range + pairRepulsion.barrierSpeed * pairRepulsion.acousticStep, 2);
    const double pairRange2 = pairRepulsion.range * pairRepulsion.range;

    // As in the gradient pass, the loop without run-time terms is compiled without their calls.
    // The particle repulsion likewise: a run-time test per pair cost deltaSPH 10 % on one thread with
    // the term off (RHS/deltaSPH/N:100000/omp:1/lists:kept, 74 -> 82 ms, 2026-12-21).
    auto pass = [&](auto withRuntime, auto withPairRepulsion) {
        constexpr bool runtime = decltype(withRuntime)::value;
        constexpr bool repelPairs = decltype(withPairRepulsion)::value;
        forEachChunk(N, [&](std::size_t c, std::size_t begin, std::size_t end) {
        chunks[c] = std::make_unique<ChunkSums>();
        ChunkSums& chunkSums = *chunks[c];
        chunkSums.runtimeWallForce.assign(R, Vec::Zero());
        thread_local std::vector<TermSums<D>> runtimeSums;
        thread_local std::vector<double> runtimeScales;
        thread_local ChunkSums haloSums;  // a parallel run's halo targets book here, into nothing
        for (std::size_t i = begin; i < end; ++i)
        {
            if (isHalo(i)) haloSums.runtimeWallForce.resize(R, Vec::Zero());
            ChunkSums& cs = isHalo(i) ? haloSums : chunkSums;
            const double rhoi = s.rho[i];
            const bool nearSurface = fsOn && flag_[i] != SurfaceFlag::interior;
            const bool tensile = tic && switches_.hold(i, StepSwitches::tensile, sc.pressureGradient.acts(p_[i], nearSurface));
            const PairTarget<D> target{i, s.u[i], du_[i], gradRho_[i], rhoi, p_[i], nuT_[i], nuD_[i], 1.0 / rhoi,
                                       rho0 / rhoi * K, nearSurface, tensile};
            std::array<TermSums<D>, nTerms> sums;
            std::array<double, nTerms> scales{};
            if (runtime)
            {
                runtimeSums.assign(R, TermSums<D>{});
                runtimeScales.assign(R, 0.0);
            }
            // Every active term, built-in (the tuple, resolved at compile time) or run-time (one virtual
            // call): f(term, its sums, its scale, its force on the walls).
            auto forAllTerms = [&](auto&& f) {
                forEachTerm(terms, [&](const auto& term, auto k) {
                    if (term.active()) f(term, sums[k], scales[k], cs.wallForce[k]);
                });
                if constexpr (runtime)
                    for (std::size_t r = 0; r < R; ++r) f(*runtimeTerms_[r], runtimeSums[r], runtimeScales[r], cs.runtimeWallForce[r]);
            };
            forAllTerms([&](const auto& term, TermSums<D>&, double& scale, Vec&) { scale = term.scale(target); });

            // One pass over the neighbours: each pair's geometry once, every active term's contribution.
            const Vec xi = s.x[i];
            Vec repulsionAcc = Vec::Zero();
            double pairOmega2 = 0;
            forEachNeighbour(i, [&](std::size_t j) {
                const Vec xij = xi - xs_[j];
                const double r2 = xij.squaredNorm();
                const PairGeometry<D> pair{j, xij, r2, kernel_.F(std::sqrt(r2)) * xij, Vs_[j], j >= firstGhost};
                forAllTerms([&](const auto& term, TermSums<D>& sum, double&, Vec&) { term.pair(sources, target, pair, sum); });
                if constexpr (repelPairs)
                    if (!pair.ghost && r2 < pairCheck2 && r2 > 0)
                        repelPair(pairRepulsion, target, pair, shift, fsOn, pairRange2, repulsionAcc, pairOmega2, cs.maxPairApproach);
                if (record && pair.ghost)
                {
                    // The force on the wall is minus the ghost pair's force on the fluid particle.
                    Vec Fp = Vec::Zero(), Fv = Vec::Zero();
                    forAllTerms([&](const auto& term, TermSums<D>&, double& scale, Vec&) {
                        if (term.wallForcePart() == WallForcePart::none) return;
                        TermSums<D> one;
                        term.pair(sources, target, pair, one);
                        const Vec F = (-m_[i] * scale) * one.duGhost;
                        if (term.wallForcePart() == WallForcePart::pressure) Fp += F;
                        else Fv += F;
                    });
                    recordWallPair(i, j, Fp, Fv, tank, offset);
                }
            });

            // Assemble, and book each term's power from its own sums: m u . du for its momentum part,
            // m p/rho^2 drho for its continuity part; the ghost pairs' share in the term's ghost channel.
            const double mi = m_[i];
            const double e = mi * target.p * target.invRho * target.invRho;
            auto& P = cs.power;
            Vec acc = Vec::Zero();
            double drho = 0;
            forAllTerms([&](const auto& term, TermSums<D>& sum, double& scale, Vec& wallForce) {
                const Vec du = scale * sum.du, duGhost = scale * sum.duGhost;
                acc += du + duGhost;
                drho += sum.drho + sum.drhoGhost;
                if (term.channel() != conservative) P[term.channel()] += mi * target.u.dot(du) + e * sum.drho;
                if (term.ghostChannel() != conservative) P[term.ghostChannel()] += mi * target.u.dot(duGhost) + e * sum.drhoGhost;
                if (term.wallForcePart() != WallForcePart::none) wallForce += mi * duGhost;
            });
            out.dx[i] = shift ? Vec(target.u + target.shift) : target.u;
            if (repel)
            {
                // The wall repulsion (boundaries/wallRepulsion.H), booked like the ghosts' wall force.
                repulsion.apply(tank, offset, Uw, xi, out.dx[i], cs.maxWallApproach, [&](int a, int upper, double an) {
                    acc[a] += an;
                    P[int(Channel::wall)] += mi * target.u[a] * an;
                    cs.repulsionWallForce[a] += mi * an;
                    if (record)
                    {
                        wallForce_[wallSlot(i, 2 * a + upper, 0)][a] -= mi * an;
                        wallForce_[wallSlot(i, wholeWallSide, 0)][a] -= mi * an;
                    }
                });
            }
            if constexpr (repelPairs)
            {
                acc += repulsionAcc;
                P[int(Channel::repulsion)] += mi * target.u.dot(repulsionAcc);
                cs.maxPairApproach = std::max(cs.maxPairApproach, pairRepulsion.contactSpeed(pairOmega2));
            }
            acc += f;
            out.du[i] = acc;
            out.drho[i] = drho;
            // The transport velocity moves the particle through the gravity potential: -m g.du.
            if (shift) P[int(Channel::shifting)] -= mi * g.dot(target.shift);
            if (tankFrame) P[int(Channel::external)] += mi * target.u.dot(aTank);
            cs.maxAcc = std::max(cs.maxAcc, acc.norm());
            cs.maxNuT = std::max(cs.maxNuT, std::get<4>(terms).active() ? sums[4].pairMax : 0.0);
            cs.maxNuD = std::max(cs.maxNuD, std::get<5>(terms).active() ? sums[5].pairMax : 0.0);
        }
        });
    };
    const bool pairRepulsionOn = sc.particleRepulsion.enabled();
    if (R > 0 && pairRepulsionOn) pass(std::true_type{}, std::true_type{});
    else if (R > 0) pass(std::true_type{}, std::false_type{});
    else if (pairRepulsionOn) pass(std::false_type{}, std::true_type{});
    else pass(std::false_type{}, std::false_type{});

    info = StageInfo{};
    std::array<Vec, nTerms> wallForce;
    wallForce.fill(Vec::Zero());
    std::vector<Vec> runtimeWallForce(R, Vec::Zero());
    Vec repulsionWallForce = Vec::Zero();
    for (const auto& chunk : chunks)
    {
        const ChunkSums& cs = *chunk;
        for (int k = 0; k < channelCount(); ++k) info.power[k] += cs.power[k];
        for (std::size_t k = 0; k < nTerms; ++k) wallForce[k] += cs.wallForce[k];
        for (std::size_t r = 0; r < R; ++r) runtimeWallForce[r] += cs.runtimeWallForce[r];
        repulsionWallForce += cs.repulsionWallForce;
        info.maxAcceleration = std::max(info.maxAcceleration, cs.maxAcc);
        info.maxNuT = std::max(info.maxNuT, cs.maxNuT);
        info.maxNuDelta = std::max(info.maxNuDelta, cs.maxNuD);
        info.maxWallApproach = std::max(info.maxWallApproach, cs.maxWallApproach);
        info.maxPairApproach = std::max(info.maxPairApproach, cs.maxPairApproach);
    }
    if (!tankFrame)
    {
        // In the inertial frame the walls' work F.U_w is the external power; the rest of each term's
        // ghost-pair power stays in its own channel.
        forEachTerm(terms, [&](const auto& term, auto k) {
            if (!term.active() || term.wallForcePart() == WallForcePart::none) return;
            const double work = wallForce[k].dot(Uw);
            info.power[int(Channel::external)] += work;
            info.power[term.ghostChannel()] -= work;
        });
        for (std::size_t r = 0; r < R; ++r)
        {
            const auto& term = *runtimeTerms_[r];
            if (term.wallForcePart() == WallForcePart::none) continue;
            const double work = runtimeWallForce[r].dot(Uw);
            info.power[int(Channel::external)] += work;
            info.power[term.ghostChannel()] -= work;
        }
        const double work = repulsionWallForce.dot(Uw);
        info.power[int(Channel::external)] += work;
        info.power[int(Channel::wall)] -= work;
    }
}

// ---------------------------------------------------------------------------------------------------
// The pair force a ghost exerts on fluid particle i, booked on the wall(s) that made the ghost: one
// per mirrored axis, on the side the ghost lies beyond. A ghost mirrored through one wall gives that
// wall the whole force; a corner ghost, mirrored through several, gives each wall the component along
// its own normal and shares the components along no mirrored normal equally. The sum over the walls is
// the ghosts' total force, whatever the split. A fixed wall particle is booked the same way on the box
// sides it lies beyond (FixedWallParticles::fill sets those as its axes; a shaped tank's only its z
// ends). Every pair's whole force is also booked on the whole wall (wholeWallSide).
template<int D>
void FlowSolver<D>::recordWallPair(std::size_t i, std::size_t j, const Vec& Fp, const Vec& Fv, const Tank& tank,
                                   const Vec& offset)
{
    for (int c = 0; c < D; ++c)
    {
        wallForce_[wallSlot(i, wholeWallSide, 0)][c] += Fp[c];
        wallForce_[wallSlot(i, wholeWallSide, 1)][c] += Fv[c];
    }
    int sides[D];
    int n = 0;
    for (int a = 0; a < D; ++a)
    {
        if (!(reflect_[j] & (1u << a))) continue;
        const bool upper = xs_[j][a] > 0.5 * (tank.min[a] + tank.max[a]) + offset[a];
        sides[n++] = 2 * a + (upper ? 1 : 0);
    }
    for (int c = 0; c < D; ++c)
    {
        int owner = -1;
        for (int k = 0; k < n; ++k)
            if (sides[k] / 2 == c) owner = sides[k];
        for (int k = 0; k < n; ++k)
        {
            const double share = owner >= 0 ? (sides[k] == owner ? 1.0 : 0.0) : 1.0 / n;
            if (share == 0) continue;
            wallForce_[wallSlot(i, sides[k], 0)][c] += share * Fp[c];
            wallForce_[wallSlot(i, sides[k], 1)][c] += share * Fv[c];
        }
    }
}

// ---------------------------------------------------------------------------------------------------
template<int D>
void FlowSolver<D>::evaluate(const State& s, double t, Derivative& out, StageInfo& info)
{
    PhaseClock clock{phaseTimes_};
    ++phaseTimes_.evaluations;
    const std::size_t N = size();
    const double rho0 = settings_.transport.rho0, c02 = settings_.transport.c0 * settings_.transport.c0;
    p_.resize(N);
    V_.resize(N);
    out.dx.resize(N);
    out.du.resize(N);
    out.drho.resize(N);
    // A NaN or Inf in an RK4 stage would reach the neighbour search's cast to cell indices (undefined
    // behaviour): stop here, naming the stage's time and the first such particle.
    std::size_t firstNonFinite = N;
#pragma omp parallel for schedule(static) reduction(min : firstNonFinite)
    for (std::size_t i = 0; i < N; ++i)
    {
        p_[i] = settings_.transport.pressure(s.rho[i]);
        V_[i] = m_[i] / s.rho[i];
        if (!(s.x[i].allFinite() && s.u[i].allFinite() && std::isfinite(s.rho[i]))) firstNonFinite = std::min(firstNonFinite, i);
    }
    if (firstNonFinite < N)
    {
        const std::size_t i = firstNonFinite;
        std::ostringstream os;
        os << "a NaN or Inf appeared in the Runge-Kutta stage at time " << t << ": particle id " << id_[i]
           << " at (" << s.x[i].transpose() << ") with velocity (" << s.u[i].transpose() << "), density "
           << s.rho[i];
        throw FlowFailure(os.str());
    }
    clock.book(Phase::state);
    // Without a skin every evaluation builds, and the build fills the sources itself.
    if (listsBuilt_ && skin_ > 0) fillSources(s, t);
    clock.book(Phase::sources);
    if (movedBeyondSkin(t))
    {
        planSources(s, t);
        fillSources(s, t);
        buildNeighbourLists(t);
        ++phaseTimes_.neighbourBuilds;
    }
    clock.book(Phase::neighbourBuild);
    filterNeighbourLists();
    clock.book(Phase::neighbourStage);
    extrapolateWallParticles(t);
    clock.book(Phase::walls);
    switches_.beginEvaluation(N, insideStep_, settings_.timeStep.freezeSwitches);
    renormalisationPass(s);
    clock.book(Phase::gradients);
    if (settings_.schemes.freeSurface.enabled() || settings_.schemes.particleShifting.enabled()) freeSurfacePass(s);
    clock.book(Phase::freeSurface);
    updateSourceAuxiliaries(s, t);
    clock.book(Phase::sources);
    forcePass(s, t, out, info);
    clock.book(Phase::force);
    if (!insideStep_) lastPowers_ = info.power;
    if (!backgroundPressureChecked_) refuseBackgroundPressureAtAFreeSurface(s);
}

// A background pressure p_b belongs to a closed or periodic case: at a free surface p = p_b would pull
// the surface particles outwards (p = 0 is the surface's condition). A particle whose kernel sum
// sum_j W_ij V_j (the sources included: images, ghosts, wall particles) falls below 3/4 has a free
// surface within its support (1/2 at a flat surface); found once, at the first evaluation, before any
// step is taken.
template<int D>
void FlowSolver<D>::refuseBackgroundPressureAtAFreeSurface(const State& s)
{
    backgroundPressureChecked_ = true;
    const TransportProperties& tp = settings_.transport;
    if (tp.pBackground == 0) return;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (isHalo(i)) continue;
        double sum = kernel_.W(0) * V_[i];
        forEachNeighbour(i, [&](std::size_t j) {
            if (j != i) sum += kernel_.W((s.x[i] - xs_[j]).norm()) * Vs_[j];
        });
        if (sum < 0.75)
        {
            std::ostringstream os;
            os << "a background pressure needs a case without a free surface (closed or periodic): particle id " << id_[i]
               << " at (" << s.x[i].transpose() << ") has a kernel sum of " << sum
               << " (below 3/4: a free surface within its support); remove pBackground";
            throw IOError(tp.pBackgroundFile, tp.pBackgroundLine, "pBackground", os.str());
        }
    }
}

template<int D>
const char* FlowSolver<D>::limitName(TimeStepLimit l)
{
    switch (l)
    {
    case TimeStepLimit::acoustic: return "acoustic";
    case TimeStepLimit::viscous: return "viscous";
    case TimeStepLimit::diffusion: return "densityDiffusion";
    case TimeStepLimit::force: return "force";
    case TimeStepLimit::wallApproach: return "wallApproach";
    case TimeStepLimit::particleRepulsion: return "particleRepulsion";
    }
    return "?";
}

template<int D>
typename FlowSolver<D>::TimeStepLimits FlowSolver<D>::timeStepLimits(const StageInfo& info) const
{
    const auto& c = settings_.timeStep;
    TimeStepLimits L;
    L.fill(HUGE_VAL);
    L[int(TimeStepLimit::acoustic)] = c.maxCFL * h_ / settings_.transport.c0;
    const double nu = settings_.schemes.viscosity.nuEff + info.maxNuT;
    if (nu > 0) L[int(TimeStepLimit::viscous)] = c.maxViscousNumber * h_ * h_ / nu;
    if (info.maxNuDelta > 0) L[int(TimeStepLimit::diffusion)] = c.maxDiffusionNumber * h_ * h_ / info.maxNuDelta;
    if (info.maxAcceleration > 0) L[int(TimeStepLimit::force)] = c.maxForceNumber * std::sqrt(h_ / info.maxAcceleration);
    if (info.maxWallApproach > 0)
        L[int(TimeStepLimit::wallApproach)] = c.maxWallApproachNumber * wallRepulsionRange * settings_.tank.dx / info.maxWallApproach;
    if (info.maxPairApproach > 0)
        L[int(TimeStepLimit::particleRepulsion)] =
            c.maxPairApproachNumber * settings_.schemes.particleRepulsion.rangeByDx * settings_.tank.dx / info.maxPairApproach;
    return L;
}

template<int D>
double FlowSolver<D>::stableDeltaT(const StageInfo& info, TimeStepLimit* binding) const
{
    // The first limit in TimeStepLimit's order wins a tie.
    const TimeStepLimits L = timeStepLimits(info);
    int holds = 0;
    for (int k = 1; k < timeStepLimitCount; ++k)
        if (L[k] < L[holds]) holds = k;
    if (binding) *binding = TimeStepLimit(holds);
    return L[holds];
}

template<int D>
void FlowSolver<D>::checkState(const State& s, double t) const
{
    const Tank& tank = settings_.tank;
    const Vec offset = wallOffset(t);
    // What is wrong with particle i (empty: nothing); the particles are checked in parallel and the
    // first one wrong is named, as a loop in order would.
    auto problem = [&](std::size_t i) -> std::string {
        const bool finite = s.x[i].allFinite() && s.u[i].allFinite() && std::isfinite(s.rho[i]);
        auto where = [&] {
            std::ostringstream os;
            os << "particle id " << id_[i] << " at (" << s.x[i].transpose() << ") with velocity (" << s.u[i].transpose()
               << "), density " << s.rho[i] << ", at time " << t;
            return os.str();
        };
        if (!finite) return "a NaN or Inf appeared: " + where();
        if (!(s.rho[i] > 0)) return "a non-positive density appeared: " + where();
        // A tank that is not a box: its x-y wall instead of the box's sides. reflectAtWalls has put back
        // every particle less than a spacing past it, so one still a spacing past it has escaped.
        const bool shaped = tank.shape.type != TankShape::Type::box;
        if (shaped)
        {
            const double beyond = sectionWallDistance(tank, to3(Vec(s.x[i] - offset)));
            if (beyond > tank.dx)
                return "a particle left the tank through its " + tankShapeName(tank) + " wall (" +
                       std::to_string(beyond / tank.dx) + " dx beyond it): " + where();
        }
        for (int a = shaped ? 2 : 0; a < D; ++a)
        {
            if (tank.side(a, false) == BoundaryType::periodic) continue;
            // reflectAtWalls has put back every particle less than a spacing past a wall; one still
            // past it has escaped. An open side lets a splash go up to 50 support radii out.
            const double wallMargin = 0.0, openMargin = 50 * support_;
            const double lo = tank.min[a] + offset[a] - (tank.side(a, false) == BoundaryType::open ? openMargin : wallMargin);
            const double hi = tank.max[a] + offset[a] + (tank.side(a, true) == BoundaryType::open ? openMargin : wallMargin);
            if (s.x[i][a] < lo || s.x[i][a] > hi)
                return "a particle left the domain through " + tankSideNames()[2 * a + (s.x[i][a] > hi)] + ": " + where();
        }
        return "";
    };
    const std::size_t N = size();
    std::size_t first = N;
#pragma omp parallel for schedule(static) reduction(min : first)
    for (std::size_t i = 0; i < N; ++i)
        if (!isHalo(i) && !problem(i).empty()) first = std::min(first, i);  // a halo particle: its owner checks it
    if (first < N) throw FlowFailure(problem(first));
}

// A guard: the wall repulsion (boundaries/wallRepulsion.H) holds particles off the mirror-ghost walls, and no case
// measured needs this (doc/robustness.md, "The wall leak"); sphFlow warns with the count when one did.
// A particle past a wall is reflected back, as an elastic
// bounce off the wall (position mirrored, velocity relative to the wall reversed): the box's planes, or
// for a shaped tank its section's wall (mirrored through the nearest wall point, along the normal). The energy this
// changes is booked, so the budget stays closed: the impulse's work on the moving wall, J . U_w, as
// external work, and the rest (the kinetic energy relative to the wall is kept, the potential energy
// changes by the position jump) in the wall channel. A particle more than a spacing past a wall in
// one step has escaped: that is left to checkState.
template<int D>
ChannelArray FlowSolver<D>::reflectAtWalls(State& s, double t)
{
    ChannelArray work{};
    const Tank& tank = settings_.tank;
    const Vec offset = wallOffset(t), Uw = wallVelocity(t);
    const Vec g = toDim<Vec>(settings_.gravity);
    // A tank that is not a box: its x-y wall (the shape's signed distance and normal), then the z planes.
    const bool shaped = tank.shape.type != TankShape::Type::box;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (isHalo(i)) continue;  // its owner reflects it, and books the work
        auto book = [&](const Vec& x0, const Vec& u0) {
            const double mi = m_[i];
            const double dEK = 0.5 * mi * (s.u[i].squaredNorm() - u0.squaredNorm());
            const double dEP = -mi * g.dot(s.x[i] - x0);
            const double wallWork = (mi * (s.u[i] - u0)).dot(Uw);
            work[int(Channel::external)] += wallWork;
            work[int(Channel::wall)] += dEK + dEP - wallWork;
            ++reflections_;
        };
        if (shaped)
        {
            const vector local = to3(Vec(s.x[i] - offset));
            const double beyond = sectionWallDistance(tank, local);
            if (beyond > 0 && beyond <= tank.dx)
            {
                const Vec n = toDim<Vec>(sectionWallNormal(tank, local));
                const Vec x0 = s.x[i], u0 = s.u[i];
                s.x[i] -= 2 * beyond * n;
                s.u[i] -= 2 * (u0 - Uw).dot(n) * n;
                book(x0, u0);
            }
        }
        for (int a = shaped ? 2 : 0; a < D; ++a)
        {
            for (int upper = 0; upper < 2; ++upper)
            {
                if (tank.side(a, upper) != BoundaryType::wall) continue;
                const double w = (upper ? tank.max[a] : tank.min[a]) + offset[a];
                const double beyond = upper ? s.x[i][a] - w : w - s.x[i][a];
                if (beyond <= 0 || beyond > tank.dx) continue;
                const Vec x0 = s.x[i], u0 = s.u[i];
                s.x[i][a] = 2 * w - s.x[i][a];
                s.u[i][a] = 2 * Uw[a] - s.u[i][a];
                book(x0, u0);
            }
        }
    }
    return work;
}

template<int D>
void FlowSolver<D>::wrapPeriodic(State& s) const
{
    const Tank& tank = settings_.tank;
    for (int a = 0; a < D; ++a)
    {
        if (tank.side(a, false) != BoundaryType::periodic) continue;
        const double lo = tank.min[a], period = tank.max[a] - tank.min[a];
        for (auto& x : s.x)
        {
            if (x[a] < lo) x[a] += period;
            else if (x[a] >= lo + period) x[a] -= period;
        }
    }
}

template<int D>
double FlowSolver<D>::step(double t, double dtMax, const std::function<void()>& atStepStart)
{
    const std::size_t N = size();
    StageInfo info[4];
    if (stageExchange_) stageExchange_(state_);
    evaluate(state_, t, k_[0], info[0]);
    if (stageInfoReduction_) stageInfoReduction_(info[0]);
    // A limit within a millionth of dtMax takes dtMax itself, so write and end times are hit exactly
    // instead of leaving a sliver of a step.
    const double stable = stableDeltaT(info[0], &lastBindingLimit_);
    lastStableDeltaT_ = stable;
    const double dt = stable * (1 + 1e-6) >= dtMax ? dtMax : stable;
    lastLimits_ = timeStepLimits(info[0]);
    lastStepStart_ = t;
    lastDeltaT_ = dt;
    if (atStepStart) atStepStart();
    // Stages 2 to 4 leave lastPowers() and the recorded wall forces at the step's start.
    struct InsideStep
    {
        bool& flag;
        explicit InsideStep(bool& f) : flag(f) { flag = true; }
        ~InsideStep() { flag = false; }
    } insideStep(insideStep_);

    auto combine = [&](const Derivative& k, double a) {
        PhaseClock clock{phaseTimes_};
        stageState_.x.resize(N);
        stageState_.u.resize(N);
        stageState_.rho.resize(N);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < N; ++i)
        {
            stageState_.x[i] = state_.x[i] + a * k.dx[i];
            stageState_.u[i] = state_.u[i] + a * k.du[i];
            stageState_.rho[i] = state_.rho[i] + a * k.drho[i];
        }
        wrapPeriodic(stageState_);
        if (stageExchange_) stageExchange_(stageState_);
        clock.book(Phase::integration);
    };
    combine(k_[0], 0.5 * dt);
    evaluate(stageState_, t + 0.5 * dt, k_[1], info[1]);
    combine(k_[1], 0.5 * dt);
    evaluate(stageState_, t + 0.5 * dt, k_[2], info[2]);
    combine(k_[2], dt);
    evaluate(stageState_, t + dt, k_[3], info[3]);

    PhaseClock clock{phaseTimes_};
    State next;
    next.x.resize(N);
    next.u.resize(N);
    next.rho.resize(N);
    const double w1 = dt / 6, w2 = dt / 3;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < N; ++i)
    {
        next.x[i] = state_.x[i] + w1 * (k_[0].dx[i] + k_[3].dx[i]) + w2 * (k_[1].dx[i] + k_[2].dx[i]);
        next.u[i] = state_.u[i] + w1 * (k_[0].du[i] + k_[3].du[i]) + w2 * (k_[1].du[i] + k_[2].du[i]);
        next.rho[i] = state_.rho[i] + w1 * (k_[0].drho[i] + k_[3].drho[i]) + w2 * (k_[1].drho[i] + k_[2].drho[i]);
    }
    wrapPeriodic(next);
    const ChannelArray reflectionWork = reflectAtWalls(next, t + dt);
    checkState(next, t + dt);
    state_ = std::move(next);
    for (int c = 0; c < channelCount(); ++c) works_[c] += reflectionWork[c];
    // The works with the same weights as the state (physics.md 3.5).
    for (int c = 0; c < channelCount(); ++c)
    {
        works_[c] += w1 * (info[0].power[c] + info[3].power[c]) + w2 * (info[1].power[c] + info[2].power[c]);
    }
    clock.book(Phase::integration);
    return dt;
}

template<int D>
typename FlowSolver<D>::Energies fluidEnergies(const typename FlowSolver<D>::State& s, const std::vector<double>& m,
                                               const Eigen::Matrix<double, D, 1>& g, const TransportProperties& transport,
                                               const std::uint8_t* skip)
{
    using Energies = typename FlowSolver<D>::Energies;
    const std::size_t N = m.size();
    std::vector<Energies> chunks(chunkCount(N));
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < chunks.size(); ++c)
    {
        Energies e;
        for (std::size_t i = c * chunkSize; i < std::min(N, (c + 1) * chunkSize); ++i)
        {
            if (skip && skip[i]) continue;
            e.EK += 0.5 * m[i] * s.u[i].squaredNorm();
            e.EP -= m[i] * g.dot(s.x[i]);
            e.EC += m[i] * transport.compressibleEnergy(s.rho[i]);
        }
        chunks[c] = e;
    }
    Energies total;
    for (const auto& e : chunks)
    {
        total.EK += e.EK;
        total.EP += e.EP;
        total.EC += e.EC;
    }
    return total;
}

template<int D>
typename FlowSolver<D>::Energies FlowSolver<D>::energies(const State& s) const
{
    return fluidEnergies<D>(s, m_, toDim<Vec>(settings_.gravity), settings_.transport,
                            halo_.empty() ? nullptr : halo_.data());
}

template<int D>
ParticleSet FlowSolver<D>::toParticleSet(const std::string& name) const
{
    ParticleSet set(name);
    const std::size_t N = size();
    auto& x = set.positions();
    auto& U = set.vectorField("U");
    auto& rho = set.scalarField("rho");
    auto& p = set.scalarField("p");
    x.resize(N);
    U.resize(N);
    rho = state_.rho;
    p.resize(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        x[i] = to3(state_.x[i]);
        U[i] = to3(state_.u[i]);
        p[i] = settings_.transport.pressure(state_.rho[i]);
    }
    set.scalarField("m") = m_;
    set.labelField("id") = id_;
    return set;
}

template<int D>
typename FlowSolver<D>::Diagnostics FlowSolver<D>::diagnostics() const
{
    Diagnostics d;
    d.pressureScale = settings_.transport.rho0 * settings_.transport.c0 * settings_.transport.c0;
    d.pBackground = settings_.transport.pBackground;
    d.pMin = HUGE_VAL;
    d.pMax = -HUGE_VAL;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (isHalo(i)) continue;
        ++d.particles;
        const double p = settings_.transport.pressure(state_.rho[i]);
        d.pMin = std::min(d.pMin, p);
        d.pMax = std::max(d.pMax, p);
        d.UMax = std::max(d.UMax, state_.u[i].norm());
    }
    d.wallReflections = reflections_;
    // The last evaluation's neighbour lists hold every pair within a support radius of the stage it
    // was built for; the particles have since moved by less than a spacing, so every pair now closer
    // than pairedDistance dx is among them.
    if (nbrStart_.size() == size() + 1 && size() > 0)
    {
        const double r = pairedDistance * settings_.tank.dx, r2 = r * r;
        long paired = 0;
        for (std::size_t i = 0; i < size(); ++i)
        {
            if (isHalo(i)) continue;
            for (std::size_t q = nbrStart_[i]; q < nbrEnd_[i]; ++q)
            {
                const std::size_t j = static_cast<std::size_t>(nbrIndex_[q]);
                if (j < size() && (state_.x[i] - state_.x[j]).squaredNorm() < r2) { ++paired; break; }
            }
        }
        d.paired = paired;
        d.pairedShare = static_cast<double>(paired) / static_cast<double>(std::max(d.particles, 1L));
    }
    if (settings_.schemes.freeSurface.enabled() && flag_.size() == size())
    {
        d.freeSurfaceCount = 0;
        for (std::size_t i = 0; i < size(); ++i) d.freeSurfaceCount += !isHalo(i) && flag_[i] == SurfaceFlag::surface;
    }
    return d;
}

template<int D>
std::string FlowSolver<D>::cavitationWarning(const Diagnostics& d)
{
    if (!(d.pairedShare > cavitationShare)) return "";
    std::ostringstream os;
    os.precision(3);
    const double tension = d.pBackground - d.pMin;  // > 0: some particle is in tension
    auto pressure = [&](double p) {
        std::ostringstream q;
        q.precision(3);
        q << p;
        if (d.pressureScale > 0) q << " (" << p / d.pressureScale << " rho0 c0^2)";
        return q.str();
    };
    os << 100 * d.pairedShare << " % of the particles have a neighbour closer than " << pairedDistance << " dx: ";
    if (tension > 0)
        os << "numerical cavitation under tension (particles pairing and clumping; the pressure is down to "
           << pressure(d.pMin) << " in the case's units): the flow there is not resolved (a scheme with particle shifting,"
              " deltaALESPH, keeps the particles apart; where it still pairs them, system/sphSchemes' particleRepulsion"
              " { type spring; } holds them apart, at a cost in steps, impact pressures and a loss of its own:"
              " doc/robustness.md)";
    else
        os << "a squeezed lattice, not numerical cavitation: no particle is in tension (the pressure is at least "
           << pressure(d.pMin) << " in the case's units), the flow compresses rows of particles (a strain, or an"
              " impact); particle shifting (deltaALESPH) regularises the spacing";
    return os.str();
}

template class FlowSolver<2>;
template class FlowSolver<3>;
template FlowSolver<2>::Energies fluidEnergies<2>(const FlowSolver<2>::State&, const std::vector<double>&,
                                                  const Eigen::Matrix<double, 2, 1>&, const TransportProperties&, const std::uint8_t*);
template FlowSolver<3>::Energies fluidEnergies<3>(const FlowSolver<3>::State&, const std::vector<double>&,
                                                  const Eigen::Matrix<double, 3, 1>&, const TransportProperties&, const std::uint8_t*);

} // namespace sph
