#include "timeStepWatch.H"

#include <algorithm>
#include <sstream>

namespace sph
{

std::string TimeStepWatch::check(double stable, const char* limit)
{
    if (first_ < 0) first_ = stable;
    std::ostringstream os;
    os.precision(4);
    if (stable < s_.minFraction * first_)
    {
        os << "the stable time step collapsed to " << stable << " (the " << limit << " limit), below "
           << s_.minFraction << " of the first step " << first_;
        return os.str();
    }
    windowMin_ = steps_ % s_.window == 0 ? stable : std::min(windowMin_, stable);
    if (++steps_ % s_.window != 0) return "";
    const long completed = steps_ / s_.window;
    if (completed > 1 && windowMin_ < previousMin_)
    {
        if (falling_++ == 0) fallStart_ = previousMin_;
    }
    else falling_ = 0;
    previousMin_ = windowMin_;
    if (falling_ >= s_.windows && windowMin_ * s_.fall <= fallStart_)
    {
        os << "the stable time step is collapsing: it has fallen for " << falling_ * s_.window
           << " steps without recovering, from " << fallStart_ << " to " << windowMin_ << " (the " << limit
           << " limit); at that trend the steps would add up to a time the run never passes";
        return os.str();
    }
    return "";
}

} // namespace sph
