#include "haloExchange.H"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sph
{

template<int D>
HaloExchange<D>::HaloExchange(const Communicator& comm, const Tank& tank, double width, double skin)
    : comm_(comm), tank_(tank), width_(width), skin_(skin)
{
}

template<int D>
void HaloExchange<D>::placeBoxes(const DecomposeParDict& dict, const std::vector<Particle>& owned,
                                 const std::vector<vector>& fixed)
{
    std::vector<char> mine;
    for (const Particle& p : owned)
    {
        vector x = vector::Zero();
        for (int a = 0; a < D; ++a) x[a] = p.x[a];
        appendBytes(mine, x);
    }
    std::vector<vector> points;
    for (const auto& part : comm_.allGather(mine))
        for (const vector& x : fromBytes<vector>(part)) points.push_back(x);
    points.insert(points.end(), fixed.begin(), fixed.end());
    decomposition_ = std::make_unique<Decomposition>(dict, points);
}

// The distance from x to the box, the shorter way round along a periodic axis.
template<int D>
double HaloExchange<D>::boxDistance(const Vec& x, const SubdomainBox& box) const
{
    double d2 = 0;
    for (int a = 0; a < D; ++a)
    {
        auto along = [&](double xa) { return std::max({box.min[a] - xa, 0.0, xa - box.max[a]}); };
        double d = along(x[a]);
        if (tank_.side(a, false) == BoundaryType::periodic)
        {
            const double period = tank_.max[a] - tank_.min[a];
            d = std::min({d, along(x[a] + period), along(x[a] - period)});
        }
        d2 += d * d;
    }
    return std::sqrt(d2);
}

// |x - y|, the shorter way round along a periodic axis (a particle wrapped across it has not jumped).
template<int D>
double HaloExchange<D>::periodicDistance(const Vec& x, const Vec& y) const
{
    Vec d = x - y;
    for (int a = 0; a < D; ++a)
    {
        if (tank_.side(a, false) != BoundaryType::periodic) continue;
        const double period = tank_.max[a] - tank_.min[a];
        d[a] -= period * std::round(d[a] / period);
    }
    return d.norm();
}

template<int D>
void HaloExchange<D>::distribute(std::vector<Particle> owned)
{
    const int P = comm_.size(), me = comm_.rank();
    // Migration: each particle to the process whose box holds it.
    std::vector<std::vector<char>> send(P);
    for (const Particle& p : owned)
    {
        vector x = vector::Zero();
        for (int a = 0; a < D; ++a) x[a] = p.x[a];
        appendBytes(send[decomposition_->subdomain(x)], p);
    }
    owned.clear();
    for (const auto& part : comm_.exchange(send))
        for (const Particle& p : fromBytes<Particle>(part)) owned.push_back(p);
    std::sort(owned.begin(), owned.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });

    // The halo: copies of the owned particles within the width of another process's box.
    const auto& boxes = decomposition_->boxes();
    std::vector<std::vector<int>> sent(P);  // indices into owned
    for (auto& s : send) s.clear();
    for (std::size_t i = 0; i < owned.size(); ++i)
    {
        Vec x;
        for (int a = 0; a < D; ++a) x[a] = owned[i].x[a];
        for (int q = 0; q < P; ++q)
        {
            if (q == me || boxDistance(x, boxes[q]) >= width_) continue;
            sent[q].push_back(static_cast<int>(i));
            appendBytes(send[q], owned[i]);
        }
    }
    const auto received = comm_.exchange(send);

    // Owned and halo in id order; where each sent and received particle is.
    struct Entry
    {
        label id;
        int from, index;  // from: -1 owned, else the process it came from; index in that list
    };
    std::vector<Entry> entries;
    std::vector<std::vector<Particle>> haloFrom(P);
    for (std::size_t i = 0; i < owned.size(); ++i) entries.push_back({owned[i].id, -1, static_cast<int>(i)});
    for (int q = 0; q < P; ++q)
    {
        haloFrom[q] = fromBytes<Particle>(received[q]);
        for (std::size_t k = 0; k < haloFrom[q].size(); ++k) entries.push_back({haloFrom[q][k].id, q, static_cast<int>(k)});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.id < b.id; });
    local_.resize(entries.size());
    halo_.assign(entries.size(), 0);
    std::vector<int> ownedAt(owned.size());
    recvIndex_.assign(P, {});
    for (int q = 0; q < P; ++q) recvIndex_[q].resize(haloFrom[q].size());
    for (std::size_t n = 0; n < entries.size(); ++n)
    {
        const Entry& e = entries[n];
        if (e.from < 0)
        {
            local_[n] = owned[e.index];
            ownedAt[e.index] = static_cast<int>(n);
        }
        else
        {
            local_[n] = haloFrom[e.from][e.index];
            halo_[n] = 1;
            recvIndex_[e.from][e.index] = static_cast<int>(n);
        }
    }
    haloCount_ = entries.size() - owned.size();
    sendIndex_.assign(P, {});
    for (int q = 0; q < P; ++q)
        for (int i : sent[q]) sendIndex_[q].push_back(ownedAt[i]);
    xDistributed_.resize(local_.size());
    for (std::size_t n = 0; n < local_.size(); ++n)
        for (int a = 0; a < D; ++a) xDistributed_[n][a] = local_[n].x[a];
    xLast_ = xDistributed_;
}

template<int D>
ParticleSet HaloExchange<D>::localSet() const
{
    ParticleSet set("fluid");
    auto& x = set.positions();
    auto& U = set.vectorField("U");
    auto& rho = set.scalarField("rho");
    auto& m = set.scalarField("m");
    auto& id = set.labelField("id");
    for (const Particle& p : local_)
    {
        vector xp = vector::Zero(), up = vector::Zero();
        for (int a = 0; a < D; ++a)
        {
            xp[a] = p.x[a];
            up[a] = p.u[a];
        }
        x.push_back(xp);
        U.push_back(up);
        rho.push_back(p.rho);
        m.push_back(p.m);
        id.push_back(p.id);
    }
    return set;
}

template<int D>
std::vector<typename HaloExchange<D>::Particle> HaloExchange<D>::owned(const State& s, const std::vector<double>& m,
                                                                       const std::vector<label>& id) const
{
    std::vector<Particle> out;
    for (std::size_t i = 0; i < s.x.size(); ++i)
    {
        if (halo_[i]) continue;
        Particle p;
        for (int a = 0; a < D; ++a)
        {
            p.x[a] = s.x[i][a];
            p.u[a] = s.u[i][a];
        }
        p.rho = s.rho[i];
        p.m = m[i];
        p.id = id[i];
        out.push_back(p);
    }
    return out;
}

template<int D>
void HaloExchange<D>::refreshHalo(State& s) const
{
    struct Values
    {
        double x[D], u[D], rho;
    };
    const int P = comm_.size();
    std::vector<std::vector<char>> send(P);
    for (int q = 0; q < P; ++q)
    {
        send[q].reserve(sendIndex_[q].size() * sizeof(Values));
        for (int i : sendIndex_[q])
        {
            Values v;
            for (int a = 0; a < D; ++a)
            {
                v.x[a] = s.x[i][a];
                v.u[a] = s.u[i][a];
            }
            v.rho = s.rho[i];
            appendBytes(send[q], v);
        }
    }
    const auto received = comm_.exchange(send);
    for (int q = 0; q < P; ++q)
    {
        const std::vector<Values> values = fromBytes<Values>(received[q]);
        for (std::size_t k = 0; k < values.size(); ++k)
        {
            const int i = recvIndex_[q][k];
            for (int a = 0; a < D; ++a)
            {
                s.x[i][a] = values[k].x[a];
                s.u[i][a] = values[k].u[a];
            }
            s.rho[i] = values[k].rho;
        }
    }
}

template<int D>
std::pair<double, double> HaloExchange<D>::maxDisplacement(const State& s)
{
    double d[2] = {0, 0};
    for (std::size_t i = 0; i < s.x.size(); ++i)
    {
        if (halo_[i]) continue;
        d[0] = std::max(d[0], periodicDistance(s.x[i], xDistributed_[i]));
        d[1] = std::max(d[1], periodicDistance(s.x[i], xLast_[i]));
        xLast_[i] = s.x[i];
    }
    comm_.maxAll(d, 2);
    return {d[0], d[1]};
}

template<int D>
double HaloExchange<D>::imbalance() const
{
    const double mine = static_cast<double>(ownedCount());
    const double largest = comm_.maxAll(mine);
    const long total = comm_.sumAll(static_cast<long>(ownedCount()));
    return total > 0 ? largest * comm_.size() / static_cast<double>(total) : 1.0;
}

template class HaloExchange<2>;
template class HaloExchange<3>;

} // namespace sph
