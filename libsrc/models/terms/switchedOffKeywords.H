// sloshSPH: keywords of a term that is switched off (`type none`).
//
// A case that changes only its preset line (deltaALESPH to deltaSPH, say) keeps its overrides, such as
// `particleShifting { Uref 4; }`. With the term off they mean nothing; rejecting them as unknown would
// make the preset switch a multi-line edit, accepting them silently would hide a typo's effect. So each
// is marked read and named in a warning with its file and line.
#pragma once

#include "dictionary.H"

#include <initializer_list>
#include <iostream>
#include <string>

namespace sph
{

inline void warnSwitchedOffKeywords(const Dictionary& d, std::initializer_list<const char*> keywords)
{
    for (const char* k : keywords)
    {
        if (!d.found(k)) continue;
        std::cerr << "--> sloshSPH Warning: " << d.file() << ":" << d.entry(k).line << ": keyword '" << k
                  << "' ignored: this term is off (type none)\n";
    }
}

} // namespace sph
