// A toy pair damping as a run-time pair term, du_i = k sum_j (u_j - u_i) w_ij V_j with
// w_ij = -gradW_ij . x_ij >= 0 (a kernel-shaped weight): it pulls neighbours' velocities together, so its
// power is never positive. Used by tests/solver/testRuntimeTerm.C and, built against an installed
// sloshSPH, by externalTermCheck.C; register it with registerPairTerm<RelativeDrag>(type, channel, true).
#pragma once

#include "runtimePairTerm.H"

#include <string>

namespace sph
{

template<int D>
class RelativeDrag : public RuntimePairTerm<D>
{
public:
    RelativeDrag(const Dictionary& dict, const PairTermContext&, int channel) : k_(dict.getScalar("k")), channel_(channel)
    {
        if (!(k_ >= 0)) throw IOError(dict.file(), dict.entry("k").line, "k", "expected k >= 0");
    }
    void pair(const PairSources<D>& s, const PairTarget<D>& t, const PairGeometry<D>& g, TermSums<D>& sum) const override
    {
        const double w = -g.gradW.dot(g.xij) * g.Vj;
        sum.add(g.ghost, Eigen::Matrix<double, D, 1>(w * (s.uViscous[g.j] - t.u)));
    }
    double scale(const PairTarget<D>&) const override { return k_; }
    int channel() const override { return channel_; }
    std::string summary() const override { return "relative drag, k = " + std::to_string(k_); }

private:
    double k_;
    int channel_;
};

} // namespace sph
