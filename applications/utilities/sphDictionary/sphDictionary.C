// sphDictionary: print and edit dictionary files from the shell, as OpenFOAM's foamDictionary.
//
//   sphDictionary FILE                          the dictionary, includes and macros expanded
//   sphDictionary FILE -entry tank/max [-value] one entry (or just its value)
//   sphDictionary FILE [-entry tank] -keywords  the keywords of the top level or of a sub-dictionary
//   sphDictionary FILE -entry tank/max -set "(1 2 3)"   set (or add) a value in place
//   sphDictionary FILE -set "tank/max=(1 2 3)"          the same, in one argument
//   sphDictionary FILE -entry tank/max -remove          remove an entry in place
//
// Edits change only the bytes of the entry concerned (found through the parser's byte spans), so
// comments, layout and the other entries stay exactly as they were.
//
// It uses sph::runMain for errors but not sph::Application: Application prints a header on stdout,
// and "-entry x -value" must print nothing but the value, for scripts to read.
#include "application.H"
#include "dictionary.H"

#include <boost/program_options.hpp>

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace po = boost::program_options;
namespace fs = std::filesystem;
using sph::Dictionary;
using sph::IOError;
using Entry = sph::Dictionary::Entry;

namespace
{

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IOError(file.string(), 0, "", "cannot open file for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Written beside the file and renamed over it, so an interrupted edit never leaves half a file.
void replaceFile(const fs::path& file, const std::string& text)
{
    const fs::path temporary = file.string() + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw IOError(file.string(), 0, "", "cannot write " + temporary.string());
    }
    fs::permissions(temporary, fs::status(file).permissions());
    fs::rename(temporary, file);
}

bool isBlank(const std::string& text, std::size_t begin, std::size_t end)
{
    for (std::size_t i = begin; i < end; ++i)
        if (!std::isspace(static_cast<unsigned char>(text[i]))) return false;
    return true;
}

std::size_t lineStartOf(const std::string& text, std::size_t pos)
{
    const std::size_t newline = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
    return newline == std::string::npos ? 0 : newline + 1;
}

// "/tank/max/" -> "tank/max": scoped names are relative to the top level either way.
std::string trimSlashes(const std::string& path)
{
    const std::size_t first = path.find_first_not_of('/');
    if (first == std::string::npos) return "";
    return path.substr(first, path.find_last_not_of('/') - first + 1);
}

std::string parentOf(const std::string& path)
{
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string lastComponentOf(const std::string& path)
{
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

const Entry& requireEntry(const Dictionary& dict, const std::string& path, const fs::path& file)
{
    const Entry* e = dict.lookupScoped(path);
    if (!e) throw IOError(file.string(), 0, path, "entry '" + path + "' not found");
    return *e;
}

// Only entries written in the file's own text can be edited in place.
void requireOwnText(const Entry& e, const std::string& path, const fs::path& file)
{
    if (e.entryBegin >= 0) return;
    throw IOError(file.string(), 0, path,
                  "entry '" + path + "' is not written in this file's own text: it comes from an #include or a "
                  "$macro (defined in " + e.file + " at line " + std::to_string(e.line) + "); edit it there");
}

// The entry alone, as the writer prints it: a copy of its dictionary with everything else removed.
std::string entryText(const Dictionary& parent, const Entry& e)
{
    Dictionary single(parent);
    for (const std::string& key : parent.keys())
        if (key != e.keyword) single.remove(key);
    if (e.keyword != "FoamFile") single.remove("FoamFile");
    return single.str();
}

// "keyword value;\n" -> "value"
std::string valueText(const Dictionary& parent, const Entry& e)
{
    const std::string text = entryText(parent, e);
    const std::size_t skip = e.keyword.size() + 1;
    return text.size() > skip + 1 ? text.substr(skip, text.size() - skip - 2) : "";
}

bool sameValue(const Entry& a, const Entry& b)
{
    if (a.isDict() || b.isDict()) return a.isDict() && b.isDict() && *a.dict == *b.dict;
    if (a.value.size() != b.value.size()) return false;
    for (std::size_t i = 0; i < a.value.size(); ++i)
        if (a.value[i].kind != b.value[i].kind || a.value[i].text != b.value[i].text) return false;
    return true;
}

// Where a new top-level entry goes: the end of the file, but before a closing "// ****" line.
std::size_t topLevelInsertionPoint(const std::string& text)
{
    const std::size_t footer = text.rfind("// ****");
    if (footer == std::string::npos || lineStartOf(text, footer) != footer) return text.size();
    const std::size_t footerEnd = text.find('\n', footer);
    if (footerEnd != std::string::npos && !isBlank(text, footerEnd, text.size())) return text.size();
    return footer;
}

// The value of -set goes between the keyword and its ';'. A ';' of its own would end the entry early
// and make the rest further entries ("-set '1; stopAt nextWrite'" wrote a second stopAt), an unbalanced
// bracket or a comment would swallow what follows. A ';' inside '{ }' ends an entry of a sub-dictionary
// value ("{ a 1; }"), which is one value.
void requireOneValue(const std::string& value, const Dictionary& dict, const fs::path& file, const std::string& path)
{
    const Entry* existing = dict.lookupScoped(path);
    const int line = existing && existing->file == file.string() ? existing->line : 0;  // 0: not written here
    auto fail = [&](const std::string& what) {
        throw IOError(file.string(), line, path,
                      "-set: the value '" + value + "' " + what +
                          ": expected one entry value, without its ';' (set each entry with its own -set); the file was "
                          "not changed");
    };
    std::vector<char> open;  // brackets not yet closed
    bool inString = false;
    for (std::size_t i = 0; i < value.size(); ++i)
    {
        const char c = value[i];
        const char next = i + 1 < value.size() ? value[i + 1] : '\0';
        if (inString)
        {
            if (c == '\\' && (next == '"' || next == '\\'))
                ++i;  // the parser's only escapes
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"')
            inString = true;
        else if (c == ';' && (open.empty() || open.back() != '{'))
            fail("holds a ';' outside a quoted string");
        else if (c == '/' && (next == '/' || next == '*'))
            fail("holds a comment, which would hide the entry's ';'");
        else if (c == '(' || c == '[' || c == '{')
            open.push_back(c);
        else if (c == ')' || c == ']' || c == '}')
        {
            const char opener = c == ')' ? '(' : c == ']' ? '[' : '{';
            if (open.empty() || open.back() != opener)
                fail(std::string("has unbalanced brackets: a '") + c + "' that closes no '" + opener + "'");
            open.pop_back();
        }
    }
    if (inString) fail("has a string without its closing '\"'");
    if (!open.empty()) fail(std::string("has unbalanced brackets: a '") + open.back() + "' that is not closed");
}

std::string setInPlace(std::string text, const Dictionary& dict, const fs::path& file, const std::string& path,
                       const std::string& value)
{
    if (lastComponentOf(path).empty()) throw IOError(file.string(), 0, path, "-set needs an entry name");
    requireOneValue(value, dict, file, path);
    // The value read on its own: it must be one well-formed value. A $macro that only the file can
    // resolve fails here, so then the file read back after the edit decides.
    std::optional<Entry> expected;
    std::optional<IOError> valueError;
    try
    {
        Dictionary probe;
        probe.set("value", value);
        expected = probe.entry("value");
    }
    catch (const IOError& error)
    {
        valueError = error;
    }

    if (const Entry* e = dict.lookupScoped(path))
    {
        requireOwnText(*e, path, file);
        const auto begin = static_cast<std::size_t>(e->isDict() ? e->entryBegin : e->valueBegin);
        const auto end = static_cast<std::size_t>(e->isDict() ? e->entryEnd : e->valueEnd);
        if (e->isDict())
            text.replace(begin, end - begin, e->keyword + " " + value + ";");
        else if (begin == end)
            text.insert(begin, " " + value);  // "flag;" becomes "flag value;"
        else
            text.replace(begin, end - begin, value);
    }
    else
    {
        const std::string key = lastComponentOf(path);
        const std::string parentPath = parentOf(path);
        const std::string line = key + " " + value + ";";
        if (parentPath.empty())
        {
            const std::size_t at = topLevelInsertionPoint(text);
            std::string insert = (at > 0 && text[at - 1] != '\n' ? "\n" : "") + line + "\n";
            if (at != text.size()) insert += "\n";  // a blank line before the footer, as written
            text.insert(at, insert);
        }
        else
        {
            const Entry* parent = dict.lookupScoped(parentPath);
            if (!parent || !parent->isDict())
                throw IOError(file.string(), 0, path, "no sub-dictionary '" + parentPath + "' to add '" + key + "' to");
            requireOwnText(*parent, parentPath, file);
            const auto brace = static_cast<std::size_t>(parent->entryEnd - 1);
            if (text[brace] != '}')
                throw IOError(file.string(), parent->line, parentPath,
                              "'" + parentPath + "' is copied from a $macro; add '" + key + "' where it is written");
            const std::size_t lineStart = lineStartOf(text, brace);
            if (isBlank(text, lineStart, brace))
                text.insert(lineStart, text.substr(lineStart, brace - lineStart) + "    " + line + "\n");
            else
                text.insert(brace, (std::isspace(static_cast<unsigned char>(text[brace - 1])) ? "" : " ") + line + " ");
        }
    }

    // The edit must read back as the value asked for, or the file is left alone.
    Dictionary edited;
    try
    {
        edited = Dictionary::parse(text, file.string());
    }
    catch (const IOError&)
    {
        if (valueError) throw *valueError;  // the value's own error says more than the edited file's
        throw;
    }
    const Entry* check = edited.lookupScoped(path);
    if (!check || (expected && !sameValue(*check, *expected)))
        throw IOError(file.string(), 0, path, "the edited file does not read back with '" + path + "' = " + value +
                                                  "; the file was not changed");
    return text;
}

// Removes [begin, end), and the whole line when the entry is alone on it; a "//" comment after the
// entry on its line describes the entry, so it goes too.
void eraseEntryText(std::string& text, std::size_t begin, std::size_t end)
{
    const std::size_t lineStart = lineStartOf(text, begin);
    std::size_t lineEnd = text.find('\n', end);
    lineEnd = lineEnd == std::string::npos ? text.size() : lineEnd + 1;
    std::size_t rest = end;
    while (rest < lineEnd && (text[rest] == ' ' || text[rest] == '\t')) ++rest;
    const bool onlyComment = text.compare(rest, 2, "//") == 0;
    if (isBlank(text, lineStart, begin) && (onlyComment || isBlank(text, end, lineEnd)))
        text.erase(lineStart, lineEnd - lineStart);
    else
        text.erase(begin, end - begin + (end < text.size() && text[end] == ' ' ? 1 : 0));
}

std::string removeInPlace(std::string text, const fs::path& file, const std::string& path)
{
    Dictionary current = Dictionary::parse(text, file.string());
    const Entry* e = &requireEntry(current, path, file);
    // A keyword written twice is removed twice: otherwise the earlier one would take over.
    while (e)
    {
        requireOwnText(*e, path, file);
        eraseEntryText(text, static_cast<std::size_t>(e->entryBegin), static_cast<std::size_t>(e->entryEnd));
        current = Dictionary::parse(text, file.string());
        e = current.lookupScoped(path);
    }
    return text;
}

void printKeywords(const Dictionary& dict)
{
    for (const std::string& key : dict.keys()) std::cout << key << '\n';
}

int run(int argc, char** argv)
{
    po::options_description options("Options");
    options.add_options()
        ("case", po::value<std::string>()->default_value("."), "case directory: a relative FILE is read from there")
        ("entry", po::value<std::string>(), "the entry to print or edit, scoped with '/' (e.g. tank/max)")
        ("value", "print only the value of -entry")
        ("keywords", "list the keywords of the top level, or of the -entry sub-dictionary")
        ("set", po::value<std::string>(), "set -entry to this value in place (adding it when absent); or KEY=VALUE")
        ("remove", "remove -entry in place")
        ("help", "print this usage and exit");
    po::options_description hidden;
    hidden.add_options()("file", po::value<std::string>());
    po::options_description all;
    all.add(options).add(hidden);
    po::positional_options_description positional;
    positional.add("file", 1);

    po::variables_map vm;
    const auto style = po::command_line_style::default_style | po::command_line_style::allow_long_disguise;
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).style(style).run(), vm);
    if (vm.count("help"))
    {
        std::cout << "Usage: sphDictionary FILE [OPTIONS]\n\n"
                  << "Print a dictionary with includes and macros expanded, print one entry, or set or\n"
                  << "remove an entry in place (the rest of the file is kept byte for byte).\n\n"
                  << options << "\n";
        return 0;
    }
    po::notify(vm);
    if (!vm.count("file")) throw std::invalid_argument("no FILE given (use -help for the usage)");

    fs::path file = vm["file"].as<std::string>();
    if (file.is_relative()) file = fs::path(vm["case"].as<std::string>()) / file;
    std::string entryPath = vm.count("entry") ? trimSlashes(vm["entry"].as<std::string>()) : "";
    const bool setting = vm.count("set") != 0;
    const bool removing = vm.count("remove") != 0;
    if (setting && removing) throw std::invalid_argument("-set and -remove cannot be used together");

    if (setting)
    {
        std::string value = vm["set"].as<std::string>();
        if (entryPath.empty())
        {
            const std::size_t equals = value.find('=');
            if (equals == std::string::npos)
                throw std::invalid_argument("-set needs -entry, or the form -set \"KEY=VALUE\"");
            entryPath = trimSlashes(value.substr(0, equals));
            value = value.substr(equals + 1);
        }
        const Dictionary dict = Dictionary::read(file);
        replaceFile(file, setInPlace(readText(file), dict, file, entryPath, value));
        return 0;
    }
    if (removing)
    {
        if (entryPath.empty()) throw std::invalid_argument("-remove needs -entry");
        replaceFile(file, removeInPlace(readText(file), file, entryPath));
        return 0;
    }

    const Dictionary dict = Dictionary::read(file);
    if (entryPath.empty())
    {
        if (vm.count("keywords"))
            printKeywords(dict);
        else
            dict.write(std::cout);
        return 0;
    }
    const Entry& e = requireEntry(dict, entryPath, file);
    if (vm.count("keywords"))
    {
        if (!e.isDict()) throw IOError(e.file, e.line, entryPath, "-keywords: '" + entryPath + "' is not a sub-dictionary");
        printKeywords(*e.dict);
        return 0;
    }
    const std::string parentPath = parentOf(entryPath);
    const Dictionary& parent = parentPath.empty() ? dict : *dict.lookupScoped(parentPath)->dict;
    if (vm.count("value"))
    {
        if (e.isDict())
            e.dict->write(std::cout);
        else
            std::cout << valueText(parent, e) << '\n';
    }
    else
    {
        std::cout << entryText(parent, e);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sph::runMain([&] { return run(argc, argv); });
}
