// The right-hand side's switches held through an RK4 step (terms/stepSwitches.H, controlDict
// `freezeSwitches`): the class's semantics. The property it exists for, the flagship's budget residual
// falling like RK4's error on halving the step (and not with the switches decided per stage), is
// tests/energy/runSwitchConvergence (ctest energy.switchesHeldThroughTheStep): a coarse flagship in
// process (H/dx 10) flips too few switches to tell the two apart (measured: 5.1e-4 -> 7.7e-5 of
// max|Wext| either way).
#include "stepSwitches.H"

#include <gtest/gtest.h>


namespace
{

using namespace sph;

TEST(StepSwitches, LaterStagesHoldWhatTheFirstDecided)
{
    StepSwitches s;
    s.beginEvaluation(3, false, true);
    EXPECT_TRUE(s.deciding());
    EXPECT_TRUE(s.hold(0, StepSwitches::tensile, true));
    EXPECT_FALSE(s.hold(1, StepSwitches::tensile, false));
    EXPECT_TRUE(s.hold(1, StepSwitches::shiftZero, true));
    // A later stage: the conditions are ignored, the first stage's decisions returned, bit by bit.
    s.beginEvaluation(3, true, true);
    EXPECT_FALSE(s.deciding());
    EXPECT_TRUE(s.hold(0, StepSwitches::tensile, false));
    EXPECT_FALSE(s.hold(1, StepSwitches::tensile, true));
    EXPECT_TRUE(s.hold(1, StepSwitches::shiftZero, false));
    EXPECT_FALSE(s.hold(2, StepSwitches::diffusionCapped, true));
    // The next step's first stage decides anew.
    s.beginEvaluation(3, false, true);
    EXPECT_TRUE(s.deciding());
    EXPECT_FALSE(s.hold(0, StepSwitches::tensile, false));
}

TEST(StepSwitches, DecidedAnewWhenNotFrozenOrTheParticlesChanged)
{
    StepSwitches s;
    s.beginEvaluation(2, false, false);
    s.hold(0, StepSwitches::tensile, true);
    s.beginEvaluation(2, true, false);  // freezeSwitches no: every stage decides
    EXPECT_TRUE(s.deciding());
    EXPECT_FALSE(s.hold(0, StepSwitches::tensile, false));
    s.beginEvaluation(2, false, true);
    s.hold(0, StepSwitches::tensile, true);
    s.beginEvaluation(5, true, true);  // another particle count: nothing to hold
    EXPECT_TRUE(s.deciding());
    EXPECT_FALSE(s.hold(4, StepSwitches::tensile, false));
}

} // namespace

