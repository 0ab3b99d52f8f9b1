#include "functionObject.H"

#include <algorithm>
#include <cerrno>
#include <iomanip>
#include <sstream>

namespace sph
{

namespace fs = std::filesystem;

std::map<std::string, FunctionObject::Constructor>& FunctionObject::registry()
{
    static std::map<std::string, Constructor> types;
    return types;
}

void registerBuiltInFunctionObjects();  // functionObjectTypes.C

std::string FunctionObject::scopedKeyword(const Dictionary& dict, const std::string& key)
{
    return dict.name().empty() ? key : dict.name() + "/" + key;
}

void FunctionObject::failKeyword(const Dictionary& dict, const std::string& key, const std::string& message)
{
    const bool present = dict.found(key);
    throw IOError(present ? dict.entry(key).file : dict.file(), present ? dict.entry(key).line : dict.line(),
                  scopedKeyword(dict, key), message);
}

void FunctionObject::addType(const std::string& type, Constructor constructor)
{
    registry()[type] = std::move(constructor);
}

std::vector<std::string> FunctionObject::typeNames()
{
    registerBuiltInFunctionObjects();
    std::vector<std::string> names;
    for (const auto& [type, constructor] : registry()) names.push_back(type);
    return names;
}

std::unique_ptr<FunctionObject> FunctionObject::New(const std::string& name, const Dictionary& dict,
                                                    const FunctionObjectContext& context)
{
    const std::string type = dict.getWordFrom("type", typeNames());
    auto fo = registry().at(type)(name, dict, context);
    dict.checkUnknownKeywords();
    return fo;
}

FunctionObject::FunctionObject(std::string name, const Dictionary& dict, const FunctionObjectContext& context)
    : name_(std::move(name)), type_(dict.getWord("type")), context_(context)
{
    const std::string control =
        dict.getWordFromOr("writeControl", {"timeStep", "runTime", "writeTime", "onEnd", "adjustableRunTime"}, "timeStep");
    if (control == "adjustableRunTime")
    {
        failKeyword(dict, "writeControl", "function objects do not adjust the time step (landing on their times would change the "
                      "step sequence and the result): use runTime, which writes at the first step at or after "
                      "each interval");
    }
    control_ = control == "runTime"     ? WriteControl::runTime
               : control == "writeTime" ? WriteControl::writeTime
               : control == "onEnd"     ? WriteControl::onEnd
                                        : WriteControl::timeStep;
    if (control_ == WriteControl::timeStep)
    {
        interval_ = static_cast<double>(dict.getLabelOr("writeInterval", 1));
        if (interval_ < 1) failKeyword(dict, "writeInterval", "expected at least 1 step");
    }
    else if (control_ == WriteControl::runTime)
    {
        if (!dict.found("writeInterval"))
            failKeyword(dict, "writeInterval", "runTime needs a writeInterval in seconds");
        interval_ = dict.getScalar("writeInterval");
        if (!(interval_ > 0)) failKeyword(dict, "writeInterval", "expected a positive time");
    }
    timeStart_ = dict.getScalarOr("timeStart", -HUGE_VAL);
    timeEnd_ = dict.getScalarOr("timeEnd", HUGE_VAL);
    if (timeEnd_ < timeStart_)
        failKeyword(dict, "timeEnd", "expected timeEnd >= timeStart");
}

fs::path FunctionObject::outputDir() const
{
    const fs::path dir = context_.caseDir / "postProcessing" / name_ / context_.startTimeName;
    fs::create_directories(dir);
    return dir;
}

void FunctionObject::execute(const FlowView& view, bool final, bool timeFolderWritten)
{
    const double t = view.time();
    // A relative tolerance for "at or after the interval's time": sums of steps carry round-off.
    const double eps = 1e-12;
    if (t < timeStart_ * (1 - eps) - eps || t > timeEnd_ * (1 + eps) + eps) return;
    if (t == lastWritten_) return;  // the final call at a time a step already wrote
    bool due = false;
    switch (control_)
    {
    case WriteControl::timeStep: due = final || calls_ % static_cast<long>(interval_) == 0; break;
    case WriteControl::runTime:
    {
        const long k = static_cast<long>(std::floor(t / interval_ * (1 + eps) + eps));
        due = final || k > lastRunTimeIndex_;
        if (due) lastRunTimeIndex_ = k;
        break;
    }
    case WriteControl::writeTime: due = timeFolderWritten; break;
    case WriteControl::onEnd: due = final; break;
    }
    ++calls_;
    if (!due) return;
    write(view);
    lastWritten_ = t;
}

std::vector<vector> FunctionObject::readVectorList(const Dictionary& dict, const std::string& key)
{
    const Dictionary::Entry& e = dict.entry(key);
    const std::string expected = "a list of points ((x y z) ...)";
    auto fail = [&](const std::string& what) { throw IOError(e.file, e.line, scopedKeyword(dict, key), "expected " + expected + ", " + what); };
    const auto& v = e.value;
    auto isPunct = [&](std::size_t k, char c) {
        return k < v.size() && v[k].kind == Token::Kind::punctuation && v[k].text == std::string(1, c);
    };
    std::size_t k = 0;
    // An optional count before the list, as OpenFOAM writes lists: 2((0 0 0) (1 0 0)).
    long count = -1;
    if (k < v.size() && v[k].kind == Token::Kind::number && v[k].isInteger) count = static_cast<long>(v[k++].number);
    if (!isPunct(k, '(')) fail("found no '('");
    ++k;
    std::vector<vector> points;
    while (!isPunct(k, ')'))
    {
        if (!isPunct(k, '(')) fail(k < v.size() ? "found '" + v[k].text + "'" : "found the end of the entry");
        ++k;
        std::vector<double> c;
        while (k < v.size() && v[k].kind == Token::Kind::number) c.push_back(v[k++].number);
        if (!isPunct(k, ')')) fail(k < v.size() ? "found '" + v[k].text + "' in a point" : "found an unclosed point");
        ++k;
        if (c.size() != 2 && c.size() != 3)
            fail("found a point with " + std::to_string(c.size()) + " components (2 or 3 expected)");
        points.emplace_back(c[0], c[1], c.size() == 3 ? c[2] : 0.0);
    }
    ++k;
    if (k != v.size()) fail("found '" + v[k].text + "' after the list");
    if (points.empty()) fail("found an empty list");
    if (count >= 0 && count != static_cast<long>(points.size()))
        fail("found " + std::to_string(points.size()) + " points after the count " + std::to_string(count));
    return points;
}

// ---------------------------------------------------------------------------------------------------
FunctionObjectFile::FunctionObjectFile(const fs::path& file, int precision)
    : file_(file), precision_(std::max(precision, 12))
{
}

void FunctionObjectFile::writeRow(const std::string& row)
{
    held_ += row;
    held_ += '\n';
    ++rows_;
    // Once open, the file takes the rows as a stream's buffer would; before, only after a step (the
    // header and the first step's row are all a run failing in its first step has written).
    if ((opened_ && held_.size() >= bufferBytes) || (!opened_ && held_.size() >= holdBytes && rows_ >= 3)) writeHeld();
}

void FunctionObjectFile::writeHeld()
{
    const bool first = !opened_;
    if (first)
    {
        file_.open();
        opened_ = true;
    }
    // A failed write keeps nothing held: what reached the file stays (at most one torn row), and the
    // error stops the run.
    std::string rows;
    rows.swap(held_);
    file_.write(rows);
    if (first) syncFolder(file_.path().parent_path());
}

void FunctionObjectFile::flush()
{
    writeHeld();
    file_.sync();
}

} // namespace sph
