// sloshSPH: the watch on a run's stable time step, for a collapse that would stop the run only after
// hours. Fed the stable step of every step (before clipping to write or end times) and the limit that
// set it, it names the collapse and its limit:
//   - a floor: the step falls below minFraction of the run's first step (controlDict's
//     minDeltaTFraction, 1e-3): a fast collapse, typically an impact the limits cannot resolve;
//   - a slow collapse: the smallest step of each window of `window` steps is smaller than the last
//     window's for `windows` windows in a row, and has fallen by at least `fall` over them. A step that
//     shrinks by a steady factor per step brings the run to a time it never passes (the steps' sum
//     converges); an impact's dip recovers within a few windows and breaks the run of falling windows.
#pragma once

#include <string>

namespace sph
{

class TimeStepWatch
{
public:
    struct Settings
    {
        double minFraction = 1e-3;
        // Falling windows in a row: 20 000 steps. The flagship (slowdHeave -test) falls by 20 from its
        // acoustic step to the density diffusion's limit in 2000 steps, then holds there for 10^5 steps:
        // a fall that stops, which windows of 200 steps and 10 in a row took for a collapse (measured,
        // doc/robustness.md).
        long window = 1000;  // steps
        int windows = 20;
        double fall = 10;    // over them
    };

    explicit TimeStepWatch(const Settings& s) : s_(s) {}
    TimeStepWatch() : TimeStepWatch(Settings{}) {}

    // After each step: empty while the step is sound, else why the run must stop (the limit named).
    std::string check(double stable, const char* limit);

private:
    Settings s_;
    double first_ = -1;
    long steps_ = 0;
    double windowMin_ = 0;       // the current window's smallest step
    double previousMin_ = 0;     // the last complete window's
    double fallStart_ = 0;       // the window before the run of falling windows
    int falling_ = 0;            // falling windows in a row
};

} // namespace sph
