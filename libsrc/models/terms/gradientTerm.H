// sloshSPH: the gradient (renormalisation) pass's hooks, and its two shared parts.
//
// A term with work in the gradient pass has these members (the force pass's are in pairTerm.H):
//
//   bool gradientActive() const;                // off: never called, costs one branch a pair
//   template<int D> struct GradientSums;        // its sums over the target's neighbours (zeroed)
//   void gradientPair(const GradientSources<D>&, const GradientTarget<D>&, const GradientGeometry<D>&,
//                     GradientSums<D>&) const;  // one neighbour j's contribution
//   void gradientFinish(const GradientTarget<D>&, const GradientSums<D>&, RenormalisedTarget<D>&,
//                       const GradientFields<D>&) const;  // the target's result, from its sums
//
// The loop driver (flowSolver.C, renormalisationPass) owns the neighbour iteration and the chunks: for
// each target it calls every active term's gradientPair for each neighbour in source order, then every
// active term's gradientFinish in the order of its tuple. The first two parts of that tuple are shared,
// not terms: `Renormalisation` finds L_i and lambda_i, `VelocityGradient` the strain rate ||D_i||; they
// leave them in RenormalisedTarget for the finishes after them. Each other part writes its own field
// (free-surface detection the normal, the density diffusion <grad rho> and nu^d, the Smagorinsky term
// nu^T, the shifting its raw velocity) into GradientFields at the target's index only, so targets run
// in parallel and no sum depends on the thread count.
#pragma once

#include "stepSwitches.H"

#include "kernel.H"

#include <Eigen/Core>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sph
{

// The source particles' fields the gradient pass reads (the fluid, its images, the walls' sources).
template<int D>
struct GradientSources
{
    using Vec = Eigen::Matrix<double, D, 1>;
    const Vec* x;
    const Vec* u;
    const double* rho;
    const double* V;
    const Kernel* kernel;
};

// The target fluid particle i.
template<int D>
struct GradientTarget
{
    using Vec = Eigen::Matrix<double, D, 1>;
    std::size_t i;
    Vec x, u;
    double rho, V;
};

// One neighbour j: x_ij = x_i - x_j, r = |x_ij|, gradVj = gradW_ij V_j.
template<int D>
struct GradientGeometry
{
    using Vec = Eigen::Matrix<double, D, 1>;
    std::size_t j;
    Vec xij;
    double r;
    Vec gradVj;
    bool ghost;  // a source of the walls (mirror ghost or wall particle), not the fluid or an image
};

// What the shared parts found of the target, for the finishes after them: the renormalisation matrix
// L_i (the identity where none is computed or lambda_i is at or below 0.2) and ||D_i|| = sqrt(2 D:D).
template<int D>
struct RenormalisedTarget
{
    using Mat = Eigen::Matrix<double, D, D>;
    Mat L = Mat::Identity();
    double strainRate = 0;
};

// The pass's per-particle results, indexed by target; each part writes its own.
template<int D>
struct GradientFields
{
    using Vec = Eigen::Matrix<double, D, 1>;
    double* lambda;
    Vec* normal;
    Vec* gradRho;
    Vec* shift;
    double* nuT;
    double* nuDelta;
    StepSwitches* switches;  // the switches a finish decides at a step's first stage and holds after
};

// Minimum eigenvalue of the symmetric part of a small matrix.
template<int D>
double minSymmetricEigenvalue(const Eigen::Matrix<double, D, D>& B)
{
    const Eigen::Matrix<double, D, D> S = 0.5 * (B + B.transpose());
    if constexpr (D == 2)
    {
        const double tr = S(0, 0) + S(1, 1);
        const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(0, 1);
        return 0.5 * tr - std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    }
    else
    {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es(S, Eigen::EigenvaluesOnly);
        return es.eigenvalues()[0];
    }
}

// B_i = sum_j x_ji (x) gradW_ij V_j, lambda_i its smallest eigenvalue, L_i = B_i^-1. A particle with
// too few neighbours (a splash, lambda at or below the free-surface threshold 0.2) keeps the plain
// gradients: there the inverse would amplify noise without bound.
struct Renormalisation
{
    bool on = false;
    bool gradientActive() const { return on; }
    template<int D>
    struct GradientSums
    {
        Eigen::Matrix<double, D, D> B = Eigen::Matrix<double, D, D>::Zero();
    };
    template<int D>
    void gradientPair(const GradientSources<D>&, const GradientTarget<D>&, const GradientGeometry<D>& g,
                      GradientSums<D>& sum) const
    {
        sum.B.noalias() -= g.xij * g.gradVj.transpose();
    }
    template<int D>
    void gradientFinish(const GradientTarget<D>& t, const GradientSums<D>& sum, RenormalisedTarget<D>& r,
                        const GradientFields<D>& out) const
    {
        const double lambda = minSymmetricEigenvalue<D>(sum.B);
        out.lambda[t.i] = lambda;
        if (lambda > 0.2) r.L = sum.B.inverse();
    }
};

// The renormalised velocity gradient <grad u>_i = [sum_j (u_j - u_i) (x) gradW_ij V_j] L_i^T and its
// strain-rate norm, for the terms whose viscosity follows the flow's strain (nu^T, nu^d).
struct VelocityGradient
{
    bool on = false;
    bool gradientActive() const { return on; }
    template<int D>
    struct GradientSums
    {
        Eigen::Matrix<double, D, D> G = Eigen::Matrix<double, D, D>::Zero();
    };
    template<int D>
    void gradientPair(const GradientSources<D>& s, const GradientTarget<D>& t, const GradientGeometry<D>& g,
                      GradientSums<D>& sum) const
    {
        sum.G.noalias() += (s.u[g.j] - t.u) * g.gradVj.transpose();
    }
    template<int D>
    void gradientFinish(const GradientTarget<D>&, const GradientSums<D>& sum, RenormalisedTarget<D>& r,
                        const GradientFields<D>&) const
    {
        using Mat = Eigen::Matrix<double, D, D>;
        const Mat gu = sum.G * r.L.transpose();
        const Mat Dm = 0.5 * (gu + gu.transpose());
        r.strainRate = std::sqrt(2 * Dm.squaredNorm());
    }
};

} // namespace sph
