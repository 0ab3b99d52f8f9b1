// sloshSPH: the discrete switches of the right-hand side, decided at a step's first RK4 stage and held
// through its other three (controlDict `freezeSwitches`, default yes).
//
// Why: the budget closes to RK4's own error (dt^4) only where the right-hand side is a smooth function
// of the state over the step. Several parts of deltaALESPH are not: the free-surface flags (Marrone et
// al. 2010's lambda thresholds and scan test, and the band), the shifting's treatment (zero, tangential
// or full by lambda and the flags), its limiter, the tensile control's switch on p_i < 0, the density
// diffusion's ceiling nu^d <= maxDelta h c0. Decided anew at every stage, a switch that flips between
// two stages of one step puts a jump into the stage derivatives; the step then books a work that is not
// the energy change to O(dt) of the jump, and the residual falls only like dt (measured on the flagship,
// doc/validation.md "The budget with the preset's own ceiling"). Held through the step, each stage
// evaluates one smooth right-hand side, and the state and the booked work both see it.
//
// A particle's switches are bits of one 16-bit word, written only by the thread that owns the particle
// (not a byte: a write through a char type may alias anything, so the compiler would have to reload the
// force pass's arrays after it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph
{

class StepSwitches
{
public:
    enum Bit : std::uint16_t
    {
        shiftZero = 1,         // the shifting velocity is zero (lambda below lambdaZero)
        shiftTangential = 2,   // the shifting velocity is projected on the surface's tangent
        shiftLimited = 4,      // the shifting velocity is scaled to the limiter's maximum
        tensile = 8,           // the tensile control acts on the target (p_i < 0, away from the surface)
        diffusionCapped = 16,  // nu^d_i is held at the density diffusion's ceiling
    };

    // Before an evaluation: decide anew (a step's first stage, a lone evaluation, switches not frozen,
    // or the particle count changed), or hold what the first stage decided.
    void beginEvaluation(std::size_t N, bool laterStage, bool freeze)
    {
        deciding_ = !(freeze && laterStage && decidedFor_ == N);
        if (deciding_)
        {
            bits_.assign(N, 0);
            decidedFor_ = N;
        }
    }
    bool deciding() const { return deciding_; }

    // Switch `b` of particle i: `condition` when deciding, else what was decided.
    bool hold(std::size_t i, Bit b, bool condition)
    {
        if (!deciding_) return (bits_[i] & b) != 0;
        if (condition) bits_[i] = static_cast<std::uint16_t>(bits_[i] | b);
        return condition;
    }

private:
    std::vector<std::uint16_t> bits_;
    std::size_t decidedFor_ = 0;
    bool deciding_ = true;
};

} // namespace sph
