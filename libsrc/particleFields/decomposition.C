#include "decomposition.H"

#include "dictionary.H"
#include "durableFile.H"
#include "fieldIO.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

namespace sph
{

namespace fs = std::filesystem;

const char* methodName(DecompositionMethod method)
{
    switch (method)
    {
        case DecompositionMethod::simple: return "simple";
        case DecompositionMethod::hierarchical: return "hierarchical";
        case DecompositionMethod::bisection: return "bisection";
    }
    return "?";
}

namespace
{

// OpenFOAM's methods whose coefficient dictionaries an OpenFOAM decomposeParDict carries for the
// methods it does not select: known keywords, never read.
const std::vector<std::string> openfoamMethods = {"simple", "hierarchical", "scotch", "ptscotch", "metis",
                                                  "kahip", "manual", "multiLevel", "structured", "bisection"};

[[noreturn]] void failEntry(const Dictionary& dict, const std::string& key, const std::string& message)
{
    const auto& e = dict.entry(key);
    throw IOError(e.file.empty() ? dict.file() : e.file, e.line, key, message);
}

// Every keyword of `dict` and of its sub-dictionaries known: a dictionary kept, never read.
void markAllKnown(const Dictionary& dict)
{
    for (const auto& key : dict.keys())
    {
        dict.markKnown(key);
        if (dict.isDict(key)) markAllKnown(dict.subDict(key));
    }
}

// n (nx ny nz): three positive integers.
std::array<int, 3> readN(const Dictionary& coeffs)
{
    const std::string expected = "expected n (nx ny nz), three positive integers";
    const auto& v = coeffs.entry("n").value;
    if (v.size() != 5 || v[0].text != "(" || v[4].text != ")") failEntry(coeffs, "n", expected);
    std::array<int, 3> n{};
    for (int k = 0; k < 3; ++k)
    {
        const Token& t = v[static_cast<std::size_t>(k + 1)];
        if (t.kind != Token::Kind::number || !t.isInteger || t.number < 1 || t.number > 1e6)
            failEntry(coeffs, "n", expected + ", found '" + t.text + "'");
        n[static_cast<std::size_t>(k)] = static_cast<int>(t.number);
    }
    return n;
}

// order xyz (any permutation of x, y and z): the axes in the order hierarchical cuts them.
std::array<int, 3> readOrder(const Dictionary& coeffs)
{
    const std::string word = coeffs.getWord("order");
    std::array<int, 3> order{};
    std::string sorted = word;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != "xyz") failEntry(coeffs, "order", "expected a permutation of xyz (xyz, yxz, zyx, ...), found '" + word + "'");
    for (int k = 0; k < 3; ++k) order[static_cast<std::size_t>(k)] = word[static_cast<std::size_t>(k)] - 'x';
    return order;
}

// The coefficients of `method`: coeffs { }, <method>Coeffs { } (OpenFOAM.com, older Foundation) or
// <method> { } (OpenFOAM-dev); exactly one of them.
const Dictionary& methodCoeffs(const Dictionary& dict, const std::string& method)
{
    const std::vector<std::string> spellings = {"coeffs", method + "Coeffs", method};
    std::vector<std::string> present;
    for (const auto& s : spellings)
        if (dict.isDict(s)) present.push_back(s);
    if (present.empty())
        throw IOError(dict.file(), dict.entry("method").line, method + "Coeffs",
                      "method " + method + " needs its coefficients: expected " + method + "Coeffs { n (nx ny nz); }");
    if (present.size() > 1)
        failEntry(dict, present[1], "the coefficients of method " + method + " are given both as " + present[0] +
                                        " and as " + present[1] + ": expected one of them");
    return dict.subDict(present[0]);
}

// Where the plane between the sorted values `v` lies for `k` of them below it: at the gap between two
// distinct values nearest to k (the lower one on a tie), midway, so that every value is strictly on one
// side of it; below all values for k = 0, above all for k = v.size().
double planeAt(const std::vector<double>& v, std::size_t k)
{
    const std::size_t m = v.size();
    if (m == 0) return HUGE_VAL;
    auto isGap = [&](std::size_t g) { return g == 0 || g == m || v[g - 1] < v[g]; };
    std::size_t g = k;
    for (std::size_t d = 0; d <= m; ++d)
    {
        if (d <= k && isGap(k - d)) { g = k - d; break; }
        if (k + d <= m && isGap(k + d)) { g = k + d; break; }
    }
    if (g == 0) return v[0];
    if (g == m) return std::nextafter(v[m - 1], HUGE_VAL);
    const double mid = 0.5 * (v[g - 1] + v[g]);
    return v[g - 1] < mid ? mid : v[g];  // adjacent doubles: the midpoint rounds to one of them
}

// Planes splitting `subset` along `axis` into parts of relative sizes `weights`.
std::vector<double> quantilePlanes(const std::vector<vector>& points, const std::vector<std::size_t>& subset, int axis,
                                   const std::vector<int>& weights)
{
    std::vector<double> v;
    v.reserve(subset.size());
    for (std::size_t i : subset) v.push_back(points[i][axis]);
    std::sort(v.begin(), v.end());
    const long total = std::accumulate(weights.begin(), weights.end(), 0L);
    std::vector<double> planes;
    long cumulative = 0;
    for (std::size_t j = 0; j + 1 < weights.size(); ++j)
    {
        cumulative += weights[j];
        const auto k = static_cast<std::size_t>((static_cast<long>(v.size()) * cumulative + total / 2) / total);
        planes.push_back(planeAt(v, k));
    }
    return planes;
}

int slot(const std::vector<double>& cuts, double x)
{
    return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin());
}

std::vector<std::vector<std::size_t>> partition(const std::vector<vector>& points, const std::vector<std::size_t>& subset,
                                                int axis, const std::vector<double>& cuts)
{
    std::vector<std::vector<std::size_t>> parts(cuts.size() + 1);
    for (std::size_t i : subset) parts[static_cast<std::size_t>(slot(cuts, points[i][axis]))].push_back(i);
    return parts;
}

std::vector<std::size_t> allIndices(std::size_t n)
{
    std::vector<std::size_t> all(n);
    std::iota(all.begin(), all.end(), std::size_t{0});
    return all;
}

} // namespace

DecomposeParDict readDecomposeParDict(const fs::path& file, int dimension)
{
    if (!fs::exists(plainOrGzipped(file)))
        throw IOError(file.string(), 0, "", "not found: expected numberOfSubdomains and method (etc/caseDicts has none; see doc/parallel.md)");
    const Dictionary dict = Dictionary::read(file);
    DecomposeParDict d;
    d.file = file;
    const long n = dict.getLabel("numberOfSubdomains");
    if (n < 1 || n > 1000000) failEntry(dict, "numberOfSubdomains", "expected a positive integer (at most 1000000), found " + std::to_string(n));
    d.numberOfSubdomains = static_cast<int>(n);
    std::string method = dict.getWordFrom("method", {"simple", "hierarchical", "bisection", "scotch"});
    if (method == "scotch")
    {
        std::cerr << "--> sloshSPH Warning: " << file.string() << " line " << dict.entry("method").line
                  << ": method scotch partitions a mesh's graph, and particles have none: using bisection "
                     "(recursive coordinate bisection), which balances the counts as automatically\n";
        method = "bisection";
    }
    if (dict.found("distributed") && dict.getBool("distributed"))
        failEntry(dict, "distributed", "distributed yes (processor folders on other roots) is not supported: expected no");
    dict.markKnown("roots");
    if (dict.found("maxImbalance"))
    {
        d.maxImbalance = dict.getScalar("maxImbalance");
        if (!(d.maxImbalance >= 1))
            failEntry(dict, "maxImbalance", "expected the largest subdomain's particles over the mean, a number >= 1, found " +
                                                std::to_string(d.maxImbalance));
    }
    if (method == "bisection")
    {
        d.method = DecompositionMethod::bisection;
        // No coefficients: an empty bisectionCoeffs is fine, and the coeffs { } of a scotch it replaces is kept.
        if (dict.isDict("bisectionCoeffs")) dict.subDict("bisectionCoeffs");
        if (dict.isDict("coeffs")) markAllKnown(dict.subDict("coeffs"));
    }
    else
    {
        d.method = method == "simple" ? DecompositionMethod::simple : DecompositionMethod::hierarchical;
        const Dictionary& coeffs = methodCoeffs(dict, method);
        d.n = readN(coeffs);
        coeffs.markKnown("delta");  // OpenFOAM's rotation tolerance: no rotation here
        if (d.method == DecompositionMethod::hierarchical && coeffs.found("order")) d.order = readOrder(coeffs);
        const long product = static_cast<long>(d.n[0]) * d.n[1] * d.n[2];
        if (product != d.numberOfSubdomains)
        {
            failEntry(coeffs, "n", "n (" + std::to_string(d.n[0]) + " " + std::to_string(d.n[1]) + " " +
                                       std::to_string(d.n[2]) + ") makes " + std::to_string(product) +
                                       " subdomains: expected their product to be numberOfSubdomains " +
                                       std::to_string(d.numberOfSubdomains));
        }
        if (dimension == 2 && d.n[2] != 1)
            failEntry(coeffs, "n", "a 2D case has no extent along z: expected nz = 1, found " + std::to_string(d.n[2]));
        coeffs.checkUnknownKeywords();
    }
    // The other methods' coefficients (OpenFOAM's files carry several): kept, never read.
    for (const auto& m : openfoamMethods)
        for (const std::string& key : {m + "Coeffs", m})
            if (dict.isDict(key) && key != method && key != method + "Coeffs") markAllKnown(dict.subDict(key));
    dict.checkUnknownKeywords();
    return d;
}

Decomposition::Decomposition(const DecomposeParDict& dict, const std::vector<vector>& points)
    : boxes_(static_cast<std::size_t>(dict.numberOfSubdomains))
{
    if (dict.method == DecompositionMethod::bisection)
        buildBisection(points, allIndices(points.size()), 0, dict.numberOfSubdomains, -1, 0);
    else
        buildGrid(dict, points, allIndices(points.size()), 0, 0, -1, 0);
    const SubdomainBox everywhere{vector::Constant(-HUGE_VAL), vector::Constant(HUGE_VAL)};
    setBoxes(root_, everywhere);
}

int Decomposition::addNode(int axis, std::vector<double> cuts)
{
    Node node;
    node.axis = axis;
    node.children.assign(cuts.size() + 1, 0);
    node.cuts = std::move(cuts);
    nodes_.push_back(std::move(node));
    return static_cast<int>(nodes_.size()) - 1;
}

void Decomposition::setChild(int parent, int childSlot, int child)
{
    if (parent < 0) root_ = child;
    else nodes_[static_cast<std::size_t>(parent)].children[static_cast<std::size_t>(childSlot)] = child;
}

// Level L cuts the axis order[L] into n[order[L]] slabs; subdomain = i0 + n0 (i1 + n1 i2) over the
// slab indices i along x, y, z (OpenFOAM's numbering of simple).
void Decomposition::buildGrid(const DecomposeParDict& dict, const std::vector<vector>& points,
                              std::vector<std::size_t> subset, int level, int subdomain, int parent, int childSlot)
{
    if (level == 3)
    {
        setChild(parent, childSlot, -subdomain - 1);
        return;
    }
    const int axis = dict.order[static_cast<std::size_t>(level)];
    const int parts = dict.n[static_cast<std::size_t>(axis)];
    // x fastest in the numbering, whatever the order of the cuts.
    int axisStride = 1;
    for (int a = 0; a < axis; ++a) axisStride *= dict.n[static_cast<std::size_t>(a)];
    if (parts == 1)
    {
        buildGrid(dict, points, std::move(subset), level + 1, subdomain, parent, childSlot);
        return;
    }
    // simple: the planes of all particles along the axis; hierarchical: those of this slab's.
    const std::vector<double> cuts = quantilePlanes(
        points, dict.method == DecompositionMethod::simple ? allIndices(points.size()) : subset, axis,
        std::vector<int>(static_cast<std::size_t>(parts), 1));
    const int node = addNode(axis, cuts);
    setChild(parent, childSlot, node);
    auto children = partition(points, subset, axis, cuts);
    for (int k = 0; k < parts; ++k)
        buildGrid(dict, points, std::move(children[static_cast<std::size_t>(k)]), level + 1, subdomain + k * axisStride,
                  node, k);
}

void Decomposition::buildBisection(const std::vector<vector>& points, std::vector<std::size_t> subset, int first,
                                   int count, int parent, int childSlot)
{
    if (count == 1)
    {
        setChild(parent, childSlot, -first - 1);
        return;
    }
    // The longest side of these particles' bounding box (the first such axis on a tie; an empty subset
    // is cut along x).
    int axis = 0;
    if (!subset.empty())
    {
        vector lo = points[subset[0]], hi = lo;
        for (std::size_t i : subset)
        {
            lo = lo.cwiseMin(points[i]);
            hi = hi.cwiseMax(points[i]);
        }
        const vector extent = hi - lo;
        for (int a = 1; a < 3; ++a)
            if (extent[a] > extent[axis]) axis = a;
    }
    const int lower = count / 2, upper = count - lower;
    const std::vector<double> cuts = quantilePlanes(points, subset, axis, {lower, upper});
    const int node = addNode(axis, cuts);
    setChild(parent, childSlot, node);
    auto children = partition(points, subset, axis, cuts);
    buildBisection(points, std::move(children[0]), first, lower, node, 0);
    buildBisection(points, std::move(children[1]), first + lower, upper, node, 1);
}

void Decomposition::setBoxes(int child, SubdomainBox box)
{
    if (child < 0)
    {
        boxes_[static_cast<std::size_t>(-child - 1)] = box;
        return;
    }
    const Node& node = nodes_[static_cast<std::size_t>(child)];
    for (std::size_t k = 0; k < node.children.size(); ++k)
    {
        SubdomainBox b = box;
        if (k > 0) b.min[node.axis] = node.cuts[k - 1];
        if (k < node.cuts.size()) b.max[node.axis] = node.cuts[k];
        setBoxes(node.children[k], b);
    }
}

int Decomposition::subdomain(const vector& p) const
{
    int child = root_;
    while (child >= 0)
    {
        const Node& node = nodes_[static_cast<std::size_t>(child)];
        child = node.children[static_cast<std::size_t>(slot(node.cuts, p[node.axis]))];
    }
    return -child - 1;
}

std::vector<int> Decomposition::assign(const std::vector<vector>& points) const
{
    std::vector<int> owners(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) owners[i] = subdomain(points[i]);
    return owners;
}

double imbalance(const std::vector<int>& owners, int nSubdomains)
{
    if (owners.empty()) return 1;
    std::vector<long> counts(static_cast<std::size_t>(nSubdomains), 0);
    for (int k : owners) ++counts[static_cast<std::size_t>(k)];
    const double mean = static_cast<double>(owners.size()) / nSubdomains;
    return static_cast<double>(*std::max_element(counts.begin(), counts.end())) / mean;
}

std::vector<long> haloCounts(const Decomposition& decomposition, const std::vector<vector>& points,
                             const std::vector<int>& owners, double width)
{
    std::vector<long> halo(static_cast<std::size_t>(decomposition.size()), 0);
    for (std::size_t k = 0; k < halo.size(); ++k)
    {
        const SubdomainBox& box = decomposition.boxes()[k];
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            if (owners[i] == static_cast<int>(k)) continue;
            const vector outside = (box.min - points[i]).cwiseMax(points[i] - box.max).cwiseMax(vector::Zero());
            if (outside.squaredNorm() <= width * width) ++halo[k];
        }
    }
    return halo;
}

namespace
{

// Applies `f(name, field, partsField)` to each field of one kind of `set`.
template<class Fields, class Get>
void splitFields(const Fields& fields, const std::vector<int>& owners, std::vector<ParticleSet>& parts, Get get)
{
    for (const auto& [name, values] : fields)
    {
        for (auto& part : parts) get(part, name).clear();
        for (std::size_t i = 0; i < values.size(); ++i)
            get(parts[static_cast<std::size_t>(owners[i])], name).push_back(values[i]);
    }
}

template<class T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<std::size_t>& order)
{
    std::vector<T> out;
    out.reserve(order.size());
    for (std::size_t i : order) out.push_back(v[i]);
    return out;
}

template<class Map>
std::vector<std::string> keysOf(const Map& m)
{
    std::vector<std::string> keys;
    for (const auto& kv : m) keys.push_back(kv.first);
    return keys;
}

std::string joined(const std::vector<std::string>& words)
{
    std::string s = "(";
    for (const auto& w : words) s += (s.size() > 1 ? " " : "") + w;
    return s + ")";
}

std::string rawBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IOError(file.string(), 0, "", "cannot read: " + lastErrorCause());
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

} // namespace

std::vector<ParticleSet> splitParticleSet(const ParticleSet& set, const std::vector<int>& owners, int nSubdomains)
{
    set.checkSizes();
    std::vector<ParticleSet> parts(static_cast<std::size_t>(nSubdomains), ParticleSet(set.name()));
    splitFields(set.scalarFields(), owners, parts, [](ParticleSet& p, const std::string& n) -> auto& { return p.scalarField(n); });
    splitFields(set.vectorFields(), owners, parts, [](ParticleSet& p, const std::string& n) -> auto& { return p.vectorField(n); });
    splitFields(set.labelFields(), owners, parts, [](ParticleSet& p, const std::string& n) -> auto& { return p.labelField(n); });
    return parts;
}

ParticleSet mergeById(const std::vector<ParticleSet>& parts, const std::string& where)
{
    if (parts.empty()) throw IOError(where, 0, "", "no parts to merge");
    const ParticleSet& first = parts.front();
    const std::string name = first.name();
    for (std::size_t k = 1; k < parts.size(); ++k)
    {
        const ParticleSet& p = parts[k];
        if (keysOf(p.scalarFields()) != keysOf(first.scalarFields()) || keysOf(p.vectorFields()) != keysOf(first.vectorFields()) ||
            keysOf(p.labelFields()) != keysOf(first.labelFields()))
        {
            auto all = [](const ParticleSet& s) {
                auto k = keysOf(s.scalarFields());
                for (const auto& n : keysOf(s.vectorFields())) k.push_back(n);
                for (const auto& n : keysOf(s.labelFields())) k.push_back(n);
                return joined(k);
            };
            throw IOError(where, 0, "", "set " + name + ": part " + std::to_string(k) + " holds the fields " + all(p) +
                                            ", part 0 holds " + all(first) + ": expected the same fields in every part");
        }
    }
    if (!first.hasLabel("id"))
        throw IOError(where, 0, "id", "set " + name + " has no field id: the particles cannot be ordered as a serial run writes them");
    ParticleSet merged(name);
    for (const auto& p : parts)
    {
        for (const auto& [n, v] : p.scalarFields()) merged.scalarField(n).insert(merged.scalarField(n).end(), v.begin(), v.end());
        for (const auto& [n, v] : p.vectorFields()) merged.vectorField(n).insert(merged.vectorField(n).end(), v.begin(), v.end());
        for (const auto& [n, v] : p.labelFields()) merged.labelField(n).insert(merged.labelField(n).end(), v.begin(), v.end());
    }
    merged.checkSizes();
    const std::vector<label>& ids = merged.labelField("id");
    std::vector<std::size_t> order = allIndices(ids.size());
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    for (std::size_t i = 1; i < order.size(); ++i)
        if (ids[order[i]] == ids[order[i - 1]])
            throw IOError(where, 0, "id", "set " + name + ": id " + std::to_string(ids[order[i]]) +
                                              " is held by two particles: expected every id once over all processors");
    ParticleSet sorted(name);
    for (const auto& [n, v] : merged.scalarFields()) sorted.scalarField(n) = permuted(v, order);
    for (const auto& [n, v] : merged.vectorFields()) sorted.vectorField(n) = permuted(v, order);
    for (const auto& [n, v] : merged.labelFields()) sorted.labelField(n) = permuted(v, order);
    return sorted;
}

void writeParticleSetLike(const fs::path& dir, const ParticleSet& set, const fs::path& like, int precision)
{
    set.checkSizes();
    auto options = [&](const std::string& name) { return fieldFileOptions(like / name, precision); };
    for (const auto& [name, v] : set.scalarFields()) writeScalarField(dir / name, v, options(name));
    for (const auto& [name, v] : set.vectorFields()) writeVectorField(dir / name, v, options(name));
    for (const auto& [name, v] : set.labelFields()) writeLabelField(dir / name, v, options(name));
}

std::vector<fs::path> processorDirs(const fs::path& caseDir)
{
    std::map<long, fs::path> found;
    if (fs::is_directory(caseDir))
    {
        for (const auto& e : fs::directory_iterator(caseDir))
        {
            const std::string n = e.path().filename().string();
            const std::string prefix = "processor";
            if (!e.is_directory() || n.size() <= prefix.size() || n.compare(0, prefix.size(), prefix) != 0) continue;
            const std::string digits = n.substr(prefix.size());
            if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
                continue;
            found[std::stol(digits)] = e.path();
        }
    }
    std::vector<fs::path> dirs;
    for (const auto& [k, p] : found)
    {
        if (k != static_cast<long>(dirs.size()))
            throw IOError(caseDir.string(), 0, "", "processor" + std::to_string(dirs.size()) + " is missing (" +
                                                       p.filename().string() + " exists): expected processor0 to processor" +
                                                       std::to_string(found.size() - 1));
        dirs.push_back(p);
    }
    return dirs;
}

void copyFolderDurably(const fs::path& from, const fs::path& to)
{
    fs::create_directories(to);
    for (const auto& e : fs::directory_iterator(from))
    {
        const fs::path target = to / e.path().filename();
        if (e.is_directory()) copyFolderDurably(e.path(), target);
        else if (e.is_regular_file()) writeFileDurably(target, rawBytes(e.path()));
    }
    syncFolder(to);
}

void writeDecompositionFile(const fs::path& file, const DecomposeParDict& dict, const Decomposition& decomposition,
                            int subdomain)
{
    // +-1e300 for a side no plane bounds (the dictionary format has no infinity).
    auto number = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(x) ? x : (x > 0 ? 1e300 : -1e300));
        return std::string(buf);
    };
    auto point = [&](const vector& p) { return "(" + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + ")"; };
    std::string boxes = "(\n";
    for (const auto& b : decomposition.boxes()) boxes += "    (" + point(b.min) + " " + point(b.max) + ")\n";
    boxes += ")";
    Dictionary d;
    d.set("numberOfSubdomains", static_cast<long>(dict.numberOfSubdomains));
    d.set("method", std::string(methodName(dict.method)));
    d.set("subdomain", static_cast<long>(subdomain));
    d.set("boxes", boxes);
    FoamFileHeader header;
    header.object = "decomposition";
    header.location = "constant";
    writeDictionaryFile(file, d, header);
}

} // namespace sph
