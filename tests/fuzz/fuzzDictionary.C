// libFuzzer target: the dictionary parser and every typed lookup on what it parsed. Any input must
// parse or end in an IOError (file, line, cause); anything else (a crash, another exception, a hang,
// a sanitizer report) is a finding.
#include "dictionary.H"

#include <cstdint>
#include <sstream>
#include <string>

namespace
{

// Every lookup a reader could make on every entry, recursively; the errors they give are expected.
void lookUpEverything(const sph::Dictionary& dict)
{
    for (const auto& e : dict.entries())
    {
        if (e.isDict())
        {
            lookUpEverything(*e.dict);
            continue;
        }
        const std::string& k = e.keyword;
        auto expectIOError = [](auto&& lookUp) {
            try { lookUp(); }
            catch (const sph::IOError&) {}
        };
        expectIOError([&] { dict.getScalar(k); });
        expectIOError([&] { dict.getLabel(k); });
        expectIOError([&] { dict.getWord(k); });
        expectIOError([&] { dict.getBool(k); });
        expectIOError([&] { dict.getVector(k); });
        expectIOError([&] { dict.getScalarList(k); });
        expectIOError([&] { dict.getWordList(k); });
        expectIOError([&] { dict.lookupScoped(k); });
    }
    try { dict.checkUnknownKeywords(); }
    catch (const sph::IOError&) {}
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try
    {
        const sph::Dictionary dict = sph::Dictionary::parse(text, "fuzz/dictionary");
        lookUpEverything(dict);
        std::ostringstream os;
        dict.write(os);
    }
    catch (const sph::IOError&)
    {
    }
    return 0;
}
