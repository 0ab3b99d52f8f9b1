// sloshSPH: dictionaries in OpenFOAM syntax, read and written by our own parser.
//
// Supported: banner and FoamFile header, // and /* */ comments, nested dictionaries, lists and
// vectors, $macro substitution (scope separator '/', as OpenFOAM-dev: $a/b, $../x, $/top; and '.',
// as OpenFOAM.com: $a.b, $..x (the parent's x; each further '.' one level up), ${..a.b}, $:top.x),
// #include "file" (relative to the including file), #includeIfPresent and its alias #sinclude,
// #includeEtc "caseDicts/..." (from sloshSPH's etc/, never OpenFOAM's), #remove keyword /
// #remove (k1 k2), verbatim blocks #{ ... #} (an opaque string value under any keyword), and values
// carrying a unit in brackets (0.1 [mm]).
// Include paths may start with <case>/, <system>/ or <constant>/. The case directory is the parent of
// the nearest system/ or constant/ folder above the including file; when that file is in neither (an
// etc/ file), the top-level file's is used, and when neither is, the tag is an error.
// A file that exists only gzipped (name.gz) is read transparently, for #include as for read().
// An undefined $macro in place of a keyword ($p; as OpenFOAM's tutorials leave them) expands to
// nothing, with a warning on stderr naming the file and line; inside a value it is an error.
// Limits, each an IOError naming file and line: sub-dictionaries, brackets and #include files nest at
// most 256 levels; a quoted (regular expression) keyword is matched only against keywords whose
// length times (1 + the pattern's groups and alternatives) is at most 8192 (std::regex recurses per
// character).
//
// Every lookup records the keyword as "known" to this dictionary, whether it was present or not.
// checkUnknownKeywords() then reports any keyword present in the file that no reader asked for, with
// the nearest known keyword suggested: a misspelled keyword is an error, never a silent default.
#pragma once

#include <array>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph
{

// An error in an input file: names the file, the line, the keyword and what was expected.
class IOError : public std::runtime_error
{
public:
    IOError(std::string file, int line, std::string keyword, std::string message);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& keyword() const { return keyword_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    int line_;
    std::string keyword_;
    std::string message_;
};

struct Token
{
    enum class Kind { word, string, number, punctuation };
    Kind kind = Kind::word;
    std::string text;     // as written (for a string: without the quotes)
    double number = 0;    // for numbers
    bool isInteger = false;
    bool verbatim = false;  // a string written as #{ ... #} (written back the same way)
    int line = 0;
    // Byte offsets [begin, end) in the file the token was read from; -1 when substituted from elsewhere.
    long begin = -1, end = -1;
};

class Dictionary
{
public:
    struct Entry
    {
        std::string keyword;
        std::vector<Token> value;          // the tokens before ';' (empty for a sub-dictionary)
        std::unique_ptr<Dictionary> dict;  // set for a sub-dictionary
        std::string file;                  // where the entry was written
        int line = 0;
        // Byte span of the whole entry (keyword to ';' or '}') in `file`, and of its value, or -1
        // when the entry came from an #include or a macro (sphDictionary -set edits in place with these).
        long entryBegin = -1, entryEnd = -1, valueBegin = -1, valueEnd = -1;

        bool isDict() const { return static_cast<bool>(dict); }
        Entry() = default;
        Entry(const Entry&);
        Entry& operator=(const Entry&);
        Entry(Entry&&) = default;
        Entry& operator=(Entry&&) = default;
    };

    Dictionary() = default;
    Dictionary(std::string name, std::string file, int line = 0);
    Dictionary(const Dictionary&);
    Dictionary& operator=(const Dictionary&);
    Dictionary(Dictionary&&) = default;
    Dictionary& operator=(Dictionary&&) = default;

    // Read a file: includes expanded, macros substituted, #remove applied. The FoamFile header, if
    // any, is kept as the sub-dictionary "FoamFile" (never reported as unknown).
    static Dictionary read(const std::filesystem::path& file);
    // Parse text; fileName is used in messages and as the base for relative #include.
    static Dictionary parse(const std::string& text, const std::string& fileName = "<string>");

    // Where #includeEtc looks: $SLOSHSPH_ETC if set, else the installed etc/ beside the running
    // program's bin/ (<prefix>/etc, when it has caseDicts/), else the etc/ folder of the source tree.
    static std::filesystem::path etcDir();

    // -- identity
    const std::string& name() const { return name_; }  // scoped name, "tank/max" style
    const std::string& file() const { return file_; }
    int line() const { return line_; }

    // -- queries (each marks `key` as known)
    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    const Entry& entry(const std::string& key) const;  // IOError when missing
    const Dictionary& subDict(const std::string& key) const;
    Dictionary& subDict(const std::string& key);
    std::vector<std::string> keys() const;             // in file order, FoamFile excluded
    const std::vector<Entry>& entries() const { return entries_; }

    // Typed lookups. Scalars accept integers and a unit in brackets ("0.1 [mm]" -> 1e-4).
    // Errors name file, line, keyword and the expected form.
    double getScalar(const std::string& key) const;
    double getScalarOr(const std::string& key, double fallback) const;
    long getLabel(const std::string& key) const;
    long getLabelOr(const std::string& key, long fallback) const;
    std::string getWord(const std::string& key) const;
    std::string getWordOr(const std::string& key, const std::string& fallback) const;
    // A word that must be one of `allowed`; otherwise "Valid types are: ..." (OpenFOAM style).
    std::string getWordFrom(const std::string& key, const std::vector<std::string>& allowed) const;
    std::string getWordFromOr(const std::string& key, const std::vector<std::string>& allowed,
                              const std::string& fallback) const;
    bool getBool(const std::string& key) const;  // yes/no, on/off, true/false, 1/0
    bool getBoolOr(const std::string& key, bool fallback) const;
    std::array<double, 3> getVector(const std::string& key) const;  // (x y z); (x y) allowed, z = 0
    std::array<double, 3> getVectorOr(const std::string& key, const std::array<double, 3>& fallback) const;
    std::vector<double> getScalarList(const std::string& key) const;  // ( a b c )
    std::vector<std::string> getWordList(const std::string& key) const;

    // The first present keyword no reader asked for, recursively into sub-dictionaries that were
    // looked up; throws IOError with the nearest known keyword suggested. Sub-dictionaries never
    // looked up are themselves unknown keywords.
    void checkUnknownKeywords() const;
    // Mark a keyword as known without reading it (e.g. "type" read by a selector elsewhere).
    void markKnown(const std::string& key) const;

    // -- modification (used by writers and sphDictionary)
    void set(const std::string& key, const std::string& valueText);  // parses valueText as tokens
    void set(const std::string& key, double value);
    void set(const std::string& key, long value);
    void set(const std::string& key, const std::array<double, 3>& value);
    Dictionary& setDict(const std::string& key);  // adds (or returns) a sub-dictionary
    void setDict(const std::string& key, const Dictionary& value);
    bool remove(const std::string& key);

    // Scoped lookup with '/' ("tank/max"); nullptr when absent.
    const Entry* lookupScoped(const std::string& path) const;

    // -- output: body only (entries, nested, one per line, 4-space indent).
    void write(std::ostream& os, int indentLevel = 0) const;
    std::string str() const;

    // Structural equality: same keywords in the same order, same token texts, same sub-dictionaries.
    bool operator==(const Dictionary& other) const;
    bool operator!=(const Dictionary& other) const { return !(*this == other); }

private:
    std::string name_;
    std::string file_;
    int line_ = 0;
    std::vector<Entry> entries_;
    const Dictionary* parent_ = nullptr;  // for $../x macros while parsing; null once read
    mutable std::set<std::string> known_;
    // Entries referred to by a $macro: used, so not unknown, but their contents are not checked.
    mutable std::set<std::string> macroSources_;

    friend class DictionaryParser;
    Entry* findEntry(const std::string& key);
    const Entry* findEntry(const std::string& key) const;
    const Entry* markAndFind(const std::string& key) const;  // findEntry, recording the key as known
};

// The FoamFile header written before each file's body.
struct FoamFileHeader
{
    std::string format = "ascii";       // ascii | binary
    std::string className = "dictionary";
    std::string location;               // e.g. "0/fluid"; omitted when empty
    std::string object;                 // file name
    std::string arch;                   // binary files: "LSB;label=64;scalar=64"
};

// Banner (with the -*- C++ -*- mode line and a Version line), FoamFile header and divider.
void writeFoamFileHeader(std::ostream& os, const FoamFileHeader& header);
// The closing line "// ****...**** //".
void writeFoamFileFooter(std::ostream& os);
// Write a whole dictionary file (header, body, footer); written to a temporary name and renamed,
// so an interrupted write never leaves a half-written file.
void writeDictionaryFile(const std::filesystem::path& file, const Dictionary& dict,
                         const FoamFileHeader& header);

// `file` itself, else `file`.gz when only the compressed one exists (OpenFOAM reads either).
std::filesystem::path plainOrGzipped(const std::filesystem::path& file);
// The bytes of `file`, decompressed when its name ends in .gz; IOError naming it when it cannot be read
// (a torn gzip file included).
std::string readTextFile(const std::filesystem::path& file);

// Levenshtein-nearest of `candidates` to `word` (empty when none is close).
std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates);

// Units in brackets: the factor that converts a value in `unit` to SI ("mm" -> 1e-3). Compound
// units like "m/s", "kg/m^3" are products of table entries. Throws std::invalid_argument when unknown.
double unitFactor(const std::string& unit);

} // namespace sph
