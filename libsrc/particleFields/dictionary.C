// sloshSPH: the dictionary reader and writer (OpenFOAM syntax). See dictionary.H for what is supported.
#include "dictionary.H"

#include "durableFile.H"

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <ostream>
#include <regex>
#include <sstream>
#include <utility>

#ifndef SLOSHSPH_SOURCE_ETC
#define SLOSHSPH_SOURCE_ETC "etc"
#endif
#ifndef SLOSHSPH_BUILD
#define SLOSHSPH_BUILD "unknown"
#endif

namespace sph
{

namespace fs = std::filesystem;
using Entry = Dictionary::Entry;

// ---------------------------------------------------------------------------------------- IOError

namespace
{

// OpenFOAM's layout: the problem first, then where it is.
std::string ioErrorText(const std::string& file, int line, const std::string& keyword, const std::string& message)
{
    std::string text = message + "\n\nfile: " + (file.empty() ? std::string("<unknown>") : file);
    if (line > 0) text += " at line " + std::to_string(line);
    if (!keyword.empty()) text += ", keyword '" + keyword + "'";
    return text + ".";
}

} // namespace

IOError::IOError(std::string file, int line, std::string keyword, std::string message)
    : std::runtime_error(ioErrorText(file, line, keyword, message)),
      file_(std::move(file)),
      line_(line),
      keyword_(std::move(keyword)),
      message_(std::move(message))
{
}

// ------------------------------------------------------------------------------ token utilities

namespace
{

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isPunctuationChar(char c)
{
    return c == '{' || c == '}' || c == '(' || c == ')' || c == ';' || c == '[' || c == ']';
}
bool isPunct(const Token& t, char c) { return t.kind == Token::Kind::punctuation && t.text[0] == c; }
bool isWordOrString(const Token& t) { return t.kind == Token::Kind::word || t.kind == Token::Kind::string; }
bool isPattern(const std::string& keyword) { return keyword.size() >= 2 && keyword.front() == '"' && keyword.back() == '"'; }

char closerOf(char opener) { return opener == '(' ? ')' : opener == '[' ? ']' : '}'; }
char openerOf(char closer) { return closer == ')' ? '(' : closer == ']' ? '[' : '{'; }

std::string quoted(const std::string& text)
{
    std::string out = "\"";
    for (char c : text)
    {
        if (c == '"') out += '\\';
        out += c;
    }
    return out + '"';
}

std::string childName(const std::string& parentName, const std::string& key)
{
    return parentName.empty() ? key : parentName + "/" + key;
}

// The writer's spacing: single spaces, none inside brackets, "N{v}" kept together.
bool spaceBetween(const Token& previous, const Token& next)
{
    if (isPunct(previous, '(') || isPunct(previous, '[') || isPunct(previous, '{')) return false;
    if (isPunct(next, ')') || isPunct(next, ']') || isPunct(next, '}') || isPunct(next, ';')) return false;
    if (isPunct(next, '{') && previous.kind == Token::Kind::number && previous.isInteger) return false;
    return true;
}

std::string tokensText(const std::vector<Token>& tokens)
{
    std::string out;
    for (std::size_t i = 0; i < tokens.size(); ++i)
    {
        if (i > 0 && spaceBetween(tokens[i - 1], tokens[i])) out += ' ';
        if (tokens[i].verbatim)
            out += "#{" + tokens[i].text + "#}";
        else
            out += tokens[i].kind == Token::Kind::string ? quoted(tokens[i].text) : tokens[i].text;
    }
    return out;
}

// "'(1 2)'" for messages, or "an empty value".
std::string describeValue(const std::vector<Token>& tokens)
{
    return tokens.empty() ? std::string("an empty value") : "'" + tokensText(tokens) + "'";
}

Token numberToken(const std::string& text, double value, bool isInteger)
{
    Token t;
    t.kind = Token::Kind::number;
    t.text = text;
    t.number = value;
    t.isInteger = isInteger;
    return t;
}

Token punctuationToken(char c)
{
    Token t;
    t.kind = Token::Kind::punctuation;
    t.text = std::string(1, c);
    return t;
}

// ---------------------------------------------------------------------------------- tokenizer

struct TokenList
{
    std::vector<Token> tokens;
    int lastLine = 1;  // the file's last line, where an unexpected end of file is reported
};

class Tokenizer
{
public:
    Tokenizer(const std::string& text, const std::string& file) : text_(text), file_(file) {}

    TokenList run()
    {
        TokenList out;
        Token t;
        while (next(t)) out.tokens.push_back(t);
        out.lastLine = 1 + static_cast<int>(std::count(text_.begin(), text_.end(), '\n'));
        if (!text_.empty() && text_.back() == '\n') --out.lastLine;
        return out;
    }

private:
    const std::string& text_;
    const std::string& file_;
    std::size_t pos_ = 0;
    int line_ = 1;

    char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

    [[noreturn]] void fail(int line, const std::string& message) const { throw IOError(file_, line, "", message); }

    void advanceTo(std::size_t end)
    {
        for (; pos_ < end; ++pos_)
            if (text_[pos_] == '\n') ++line_;
    }

    void skipSpaceAndComments()
    {
        while (pos_ < text_.size())
        {
            const char c = text_[pos_];
            if (isSpace(c))
            {
                advanceTo(pos_ + 1);
            }
            else if (c == '/' && at(pos_ + 1) == '/')
            {
                const std::size_t eol = text_.find('\n', pos_);
                advanceTo(eol == std::string::npos ? text_.size() : eol);
            }
            else if (c == '/' && at(pos_ + 1) == '*')
            {
                const std::size_t close = text_.find("*/", pos_ + 2);
                if (close == std::string::npos) fail(line_, "unterminated /* comment: end of file reached before '*/'");
                advanceTo(close + 2);
            }
            else
            {
                break;
            }
        }
    }

    bool startsNumber() const
    {
        const char c = at(pos_), n = at(pos_ + 1);
        if (isDigit(c)) return true;
        if (c == '-' || c == '+') return isDigit(n) || (n == '.' && isDigit(at(pos_ + 2)));
        return c == '.' && isDigit(n);
    }

    // A word ends at white space, a quote, ; { } [ ] or a comment. Parentheses inside a word are
    // part of it when balanced, as in OpenFOAM's "div(phi,U)".
    bool endsWord(char c, char following, int depth) const
    {
        if (isSpace(c) || c == '"' || c == ';' || c == '{' || c == '}' || c == '[' || c == ']') return true;
        if (c == '/' && (following == '/' || following == '*')) return true;
        return c == ')' && depth == 0;
    }

    void readWordFrom(std::size_t start, Token& t)
    {
        std::size_t end = start;
        if (text_.compare(start, 2, "${") == 0)
        {
            // Braces balanced: ${_${FOAM_EXECUTABLE}} is one macro whose name holds another.
            int open = 0;
            for (; end < text_.size(); ++end)
            {
                if (text_[end] == '{') ++open;
                if (text_[end] == '}' && --open == 0) break;
                if (text_[end] == '\n') break;  // a macro name never spans lines
            }
            if (end >= text_.size() || text_[end] != '}') fail(line_, "unterminated macro '${': missing '}'");
            ++end;
        }
        else
        {
            int depth = 0;
            for (; end < text_.size() && !endsWord(text_[end], at(end + 1), depth); ++end)
            {
                if (text_[end] == '(') ++depth;
                if (text_[end] == ')') --depth;
            }
        }
        t.kind = Token::Kind::word;
        t.text = text_.substr(start, end - start);
        advanceTo(end);
    }

    void readNumberOrWord(Token& t)
    {
        const std::size_t start = pos_;
        std::size_t end = pos_;
        while (end < text_.size() && (isDigit(text_[end]) || std::strchr(".eE+-", text_[end]))) ++end;
        // "2D" or "1/s" go on as words.
        if (end < text_.size() && !endsWord(text_[end], at(end + 1), 0) && !isPunctuationChar(text_[end]))
        {
            readWordFrom(start, t);
            return;
        }
        const std::string text = text_.substr(start, end - start);
        char* parsedEnd = nullptr;
        const double value = std::strtod(text.c_str(), &parsedEnd);
        if (parsedEnd != text.c_str() + text.size())
        {
            readWordFrom(start, t);  // e.g. "1-2": not a number
            return;
        }
        t.kind = Token::Kind::number;
        t.text = text;
        t.number = value;
        const std::size_t firstDigit = (text[0] == '-' || text[0] == '+') ? 1 : 0;
        t.isInteger = std::all_of(text.begin() + static_cast<long>(firstDigit), text.end(), isDigit);
        advanceTo(end);
    }

    void readString(Token& t)
    {
        const int startLine = line_;
        std::string value;
        std::size_t i = pos_ + 1;
        for (;; ++i)
        {
            if (i >= text_.size()) fail(startLine, "unterminated string: missing the closing '\"'");
            const char c = text_[i];
            if (c == '"') break;
            // Only \" is an escape; other backslashes are kept, as OpenFOAM keeps them.
            if (c == '\\' && (at(i + 1) == '"' || at(i + 1) == '\\'))
            {
                if (at(i + 1) == '\\') value += '\\';
                value += at(++i);
                continue;
            }
            value += c;
        }
        t.kind = Token::Kind::string;
        t.text = value;
        advanceTo(i + 1);
    }

    // #{ ... #}: OpenFOAM's verbatim string (C++ code, shell lines); nothing inside is interpreted.
    void readVerbatim(Token& t)
    {
        const std::size_t close = text_.find("#}", pos_ + 2);
        if (close == std::string::npos)
            fail(line_, "unterminated verbatim block '#{': end of file reached before '#}'");
        t.kind = Token::Kind::string;
        t.verbatim = true;
        t.text = text_.substr(pos_ + 2, close - pos_ - 2);
        advanceTo(close + 2);
    }

    bool next(Token& t)
    {
        skipSpaceAndComments();
        if (pos_ >= text_.size()) return false;
        t = Token{};
        t.line = line_;
        t.begin = static_cast<long>(pos_);
        const char c = text_[pos_];
        if (c == '#' && at(pos_ + 1) == '{')
        {
            readVerbatim(t);
        }
        else if (isPunctuationChar(c))
        {
            t.kind = Token::Kind::punctuation;
            t.text = std::string(1, c);
            advanceTo(pos_ + 1);
        }
        else if (c == '"')
        {
            readString(t);
        }
        else if (startsNumber())
        {
            readNumberOrWord(t);
        }
        else
        {
            readWordFrom(pos_, t);
        }
        t.end = static_cast<long>(pos_);
        return true;
    }
};

bool isGzipped(const fs::path& file) { return file.extension() == ".gz"; }

std::string readGzippedText(const fs::path& file, const std::string& where, int fromLine)
{
    gzFile in = gzopen(file.c_str(), "rb");
    if (!in) throw IOError(where, fromLine, "", "cannot open file '" + file.string() + "' for reading: " + std::strerror(errno));
    std::string text;
    std::array<char, 65536> buffer{};
    int count = 0;
    while ((count = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0)
        text.append(buffer.data(), static_cast<std::size_t>(count));
    // A torn file reads as a short one with Z_BUF_ERROR set, not as a failed read.
    int status = Z_OK;
    std::string cause = gzerror(in, &status);
    const std::string pathPrefix = file.string() + ": ";  // zlib names the file itself
    if (cause.compare(0, pathPrefix.size(), pathPrefix) == 0) cause.erase(0, pathPrefix.size());
    gzclose(in);
    if (count < 0 || status != Z_OK)
        throw IOError(where, fromLine, "",
                      "cannot decompress '" + file.string() + "': " + cause + " (expected a complete gzip file)");
    return text;
}

std::string readFileText(const fs::path& file, const std::string& fromFile, int fromLine)
{
    // Reported where the file was asked for: the #include line, or the file itself.
    const std::string where = fromFile.empty() ? file.string() : fromFile;
    std::error_code ec;
    if (fs::is_directory(file, ec)) throw IOError(where, fromLine, "", "'" + file.string() + "' is a directory, not a file");
    if (isGzipped(file)) return readGzippedText(file, where, fromLine);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IOError(where, fromLine, "", "cannot open file '" + file.string() + "' for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

fs::path plainOrGzipped(const fs::path& file)
{
    std::error_code ec;
    if (fs::exists(file, ec) || isGzipped(file)) return file;
    fs::path gzipped = file;
    gzipped += ".gz";
    return fs::is_regular_file(gzipped, ec) ? gzipped : file;
}

std::string readTextFile(const fs::path& file) { return readFileText(file, "", 0); }

namespace
{

// std::regex matches by recursion: about one level per character of the keyword, times more for each
// group and alternative of the pattern (measured with an 8 MB stack: "(a|b)*" overflows near 12000
// characters, a pattern of 126 nested groups near 256). A match is tried only while the keyword's
// length times (1 + the pattern's groups and alternatives) is within this budget, a few times below
// those overflows; real keywords and patterns use a small part of it.
constexpr std::size_t regexMatchBudget = 8192;

// A keyword or pattern cut for a message: a 20000-character keyword would bury the message.
std::string shortened(const std::string& text)
{
    constexpr std::size_t shown = 40;
    return text.size() <= shown ? text : text.substr(0, shown) + "... (" + std::to_string(text.size()) + " characters)";
}

// file and line: where an error is reported (the pattern, or the #remove that uses it).
bool matchesPattern(const std::string& patternKeyword, const std::string& key, const std::string& file, int line)
{
    const std::size_t branches = 1 + static_cast<std::size_t>(std::count(patternKeyword.begin(), patternKeyword.end(), '(') +
                                                              std::count(patternKeyword.begin(), patternKeyword.end(), '|'));
    if (key.size() > regexMatchBudget / branches)
    {
        throw IOError(file, line, shortened(key),
                      "the keyword '" + shortened(key) + "' is too long to match against the regular expression " +
                          shortened(patternKeyword) + " (std::regex recurses per character): expected the keyword's length (" +
                          std::to_string(key.size()) + ") times 1 + the pattern's groups and alternatives (" +
                          std::to_string(branches) + ") to be at most " + std::to_string(regexMatchBudget));
    }
    try
    {
        return std::regex_match(key, std::regex(patternKeyword.substr(1, patternKeyword.size() - 2)));
    }
    catch (const std::regex_error&)
    {
        return false;  // not a valid regular expression: only an exact match can find it
    }
}

} // namespace

// ------------------------------------------------------------------------------------- parser

// Sub-dictionaries, lists and #include files nested deeper than this are an error. The parser (and
// copying, writing, destroying a dictionary) recurses once per level, so a file nested some 7000 deep
// would overflow the stack; real cases nest a few levels.
constexpr int maxNestingDepth = 256;

class DictionaryParser
{
public:
    explicit DictionaryParser(std::vector<std::string> includeChain) : includeChain_(std::move(includeChain)) {}

    // Parses `text` into `dict`. ownText: `text` is the file being read, so byte spans are kept
    // (included files get none). dropHeader: an included file's FoamFile header is not an entry.
    void parseText(const std::string& text, const std::string& fileName, Dictionary& dict, bool ownText,
                   bool dropHeader)
    {
        const TokenList list = Tokenizer(text, fileName).run();
        Source src{list.tokens, 0, fileName, fs::path(fileName).parent_path(), ownText, dropHeader, &dict, list.lastLine};
        parseBody(src, dict, nullptr);
    }

    static void clearParents(Dictionary& dict)
    {
        dict.parent_ = nullptr;
        for (Entry& e : dict.entries_)
            if (e.isDict()) clearParents(*e.dict);
    }

    // Removes the byte spans of an entry and all inside it: its text is no longer the file's own.
    static void stripSpans(Entry& entry)
    {
        entry.entryBegin = entry.entryEnd = entry.valueBegin = entry.valueEnd = -1;
        for (Token& t : entry.value) t.begin = t.end = -1;
        if (entry.isDict()) stripSpans(*entry.dict);
    }

    static void stripSpans(Dictionary& dict)
    {
        for (Entry& e : dict.entries_) stripSpans(e);
    }

    static void setNames(Dictionary& dict, const std::string& name)
    {
        dict.name_ = name;
        for (Entry& e : dict.entries_)
            if (e.isDict()) setNames(*e.dict, childName(name, e.keyword));
    }

    // OpenFOAM's default merge: a later entry replaces an earlier one in place, and two
    // sub-dictionaries of the same name merge recursively.
    static void addEntry(Dictionary& dict, Entry entry)
    {
        if (entry.isDict()) entry.dict->parent_ = &dict;
        Entry* existing = nullptr;
        for (Entry& e : dict.entries_)
            if (e.keyword == entry.keyword) existing = &e;
        if (existing && existing->isDict() && entry.isDict())
        {
            Dictionary& into = *existing->dict;
            for (Entry& sub : entry.dict->entries_) addEntry(into, std::move(sub));
            existing->file = entry.file;
            existing->line = entry.line;
            existing->entryBegin = entry.entryBegin;
            existing->entryEnd = entry.entryEnd;
            existing->valueBegin = entry.valueBegin;
            existing->valueEnd = entry.valueEnd;
        }
        else if (existing)
        {
            *existing = std::move(entry);
        }
        else
        {
            dict.entries_.push_back(std::move(entry));
        }
    }

    // $a, $a/b, $../a, $/a: the first name is looked up in `scope`, then in its enclosing scopes.
    // Without a '/', a path with a '.' or a leading ':' is dot-scoped (OpenFOAM.com's syntax).
    static const Entry* lookupMacro(const Dictionary& scope, std::string path)
    {
        if (!path.empty() && path.find('/') == std::string::npos && (path[0] == ':' || path.find('.') != std::string::npos))
            return lookupDotScoped(scope, path);
        const Dictionary* dict = &scope;
        if (!path.empty() && path[0] == '/')
        {
            while (dict->parent_) dict = dict->parent_;
            path.erase(0, 1);
        }
        while (path.compare(0, 3, "../") == 0)
        {
            if (!dict->parent_) return nullptr;
            dict = dict->parent_;
            path.erase(0, 3);
        }
        std::vector<std::string> parts;
        std::stringstream in(path);
        for (std::string part; std::getline(in, part, '/');)
            if (!part.empty()) parts.push_back(part);
        if (parts.empty()) return nullptr;

        const Entry* found = nullptr;
        for (; dict; dict = dict->parent_)
        {
            found = dict->findEntry(parts[0]);
            if (found) break;
        }
        for (std::size_t i = 0; found; ++i)
        {
            dict->macroSources_.insert(found->keyword);
            if (i + 1 == parts.size()) return found;
            if (!found->isDict()) return nullptr;
            dict = found->dict.get();
            found = dict->findEntry(parts[i + 1]);
        }
        return nullptr;
    }

private:
    // `key` in `dict`, or in its enclosing scopes too when searchUp; `owner` is where it was found.
    static const Entry* findInScope(const Dictionary* dict, const std::string& key, bool searchUp, const Dictionary*& owner)
    {
        for (; dict; dict = searchUp ? dict->parent_ : nullptr)
        {
            if (const Entry* found = dict->findEntry(key))
            {
                owner = dict;
                return found;
            }
        }
        return nullptr;
    }

    // $:a.b from the top; $.x in this scope only, $..x in the parent (one level up per further '.');
    // $a.b: a as a plain macro, then b inside it. A keyword that itself holds dots (a.b) is found when
    // a alone is not, as OpenFOAM falls back to a.b, a.b.c, ...
    static const Entry* lookupDotScoped(const Dictionary& scope, std::string path)
    {
        const Dictionary* dict = &scope;
        bool searchUp = true;
        if (path[0] == ':')
        {
            while (dict->parent_) dict = dict->parent_;
            path.erase(0, 1);
            searchUp = false;
        }
        else if (path[0] == '.')
        {
            std::size_t dots = 0;
            while (dots < path.size() && path[dots] == '.') ++dots;
            for (std::size_t up = 1; up < dots; ++up)
            {
                if (!dict->parent_) return nullptr;
                dict = dict->parent_;
            }
            path.erase(0, dots);
            searchUp = false;
        }
        std::vector<std::string> parts;
        std::stringstream in(path);
        for (std::string part; std::getline(in, part, '.');)
            if (!part.empty()) parts.push_back(part);
        for (std::size_t i = 0; i < parts.size();)
        {
            std::string key = parts[i];
            const Dictionary* owner = nullptr;
            const Entry* found = findInScope(dict, key, searchUp, owner);
            while (!found && i + 1 < parts.size())
            {
                key += "." + parts[++i];
                found = findInScope(dict, key, searchUp, owner);
            }
            if (!found) return nullptr;
            owner->macroSources_.insert(found->keyword);
            if (++i == parts.size()) return found;
            if (!found->isDict()) return nullptr;
            dict = found->dict.get();
            searchUp = false;
        }
        return nullptr;
    }

    struct Source
    {
        const std::vector<Token>& tokens;
        std::size_t pos;
        std::string file;
        fs::path folder;
        bool ownText;
        bool dropHeader;
        const Dictionary* top;
        int lastLine;

        bool atEnd() const { return pos >= tokens.size(); }
        const Token& peek() const { return tokens[pos]; }
        const Token& take() { return tokens[pos++]; }
        long span(long offset) const { return ownText ? offset : -1; }
        Token stored(const Token& t) const
        {
            Token copy = t;
            if (!ownText) copy.begin = copy.end = -1;
            return copy;
        }
    };

    std::vector<std::string> includeChain_;  // canonical paths of the files being read, outermost first
    int depth_ = 0;  // sub-dictionaries and #include files open now, across included files

    // Counts a nesting level for the lifetime of a scope.
    class NestingLevel
    {
    public:
        NestingLevel(int& depth, const std::string& file, int line, const std::string& keyword, const std::string& what)
            : depth_(depth)
        {
            if (depth_ >= maxNestingDepth)
                throw IOError(file, line, keyword,
                              what + " nested deeper than " + std::to_string(maxNestingDepth) +
                                  " levels: expected at most " + std::to_string(maxNestingDepth) + " levels of nesting");
            ++depth_;
        }
        ~NestingLevel() { --depth_; }
        NestingLevel(const NestingLevel&) = delete;
        NestingLevel& operator=(const NestingLevel&) = delete;

    private:
        int& depth_;
    };

    // The levels of sub-dictionaries inside `dict` (0 when it has none).
    static int depthOf(const Dictionary& dict)
    {
        int depth = 0;
        for (const Entry& e : dict.entries_)
            if (e.isDict()) depth = std::max(depth, 1 + depthOf(*e.dict));
        return depth;
    }

    // A $macro copy of a dictionary nests it again: without this check, copies of copies would build
    // the deep nesting the limit forbids. `levels`: how deep the copy's contents would sit.
    static void checkCopiedDepth(int levels, const Source& src, const Token& t, const std::string& keyword)
    {
        if (levels > maxNestingDepth)
            throw IOError(src.file, t.line, keyword,
                          "the copy of '" + t.text + "' would nest sub-dictionaries " + std::to_string(levels) +
                              " levels deep: expected at most " + std::to_string(maxNestingDepth) + " levels of nesting");
    }

    static std::string macroPath(const std::string& word)
    {
        if (word.compare(0, 2, "${") == 0) return word.substr(2, word.size() - 3);
        return word.substr(1);
    }

    // The name a $macro token looks up, with the variables inside it expanded (${_${FOAM_EXECUTABLE}}:
    // "_" and the value of FOAM_EXECUTABLE), to nothing where undefined, as OpenFOAM expands them.
    std::string lookupPath(const Source& src, const Dictionary& scope, const Token& t) const
    {
        const std::string path = macroPath(t.text);
        return path.find('$') == std::string::npos ? path : expandVariables(src, scope, path, t, true, 0);
    }

    // $name and ${name} in `text` (a macro name, an #include file name): the value of an entry of one
    // token in `scope` or an enclosing one, else the environment variable, else for FOAM_CASE the case
    // directory (OpenFOAM's applications set it), else nothing when allowEmpty, else an error.
    std::string expandVariables(const Source& src, const Dictionary& scope, const std::string& text, const Token& t,
                                bool allowEmpty, int level) const
    {
        if (level >= maxNestingDepth)
            throw IOError(src.file, t.line, t.text,
                          "variables nested deeper than " + std::to_string(maxNestingDepth) + " levels in '" +
                              shortened(t.text) + "': expected at most " + std::to_string(maxNestingDepth) +
                              " levels of ${...}");
        std::string out;
        for (std::size_t i = 0; i < text.size();)
        {
            if (text[i] != '$')
            {
                out += text[i++];
                continue;
            }
            std::string name;
            if (i + 1 < text.size() && text[i + 1] == '{')
            {
                std::size_t j = i + 1;
                for (int open = 0; j < text.size(); ++j)
                {
                    if (text[j] == '{') ++open;
                    if (text[j] == '}' && --open == 0) break;
                }
                if (j >= text.size())
                    throw IOError(src.file, t.line, t.text, "unterminated '${' in '" + text + "': missing '}'");
                name = expandVariables(src, scope, text.substr(i + 2, j - i - 2), t, allowEmpty, level + 1);
                i = j + 1;
            }
            else
            {
                std::size_t j = i + 1;
                while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
                name = text.substr(i + 1, j - i - 1);
                i = j;
                if (name.empty())
                {
                    out += '$';  // a lone '$' is kept
                    continue;
                }
            }
            if (const Entry* e = lookupMacro(scope, name); e && !e->isDict() && e->value.size() == 1)
                out += e->value[0].text;
            else if (const std::optional<std::string> value = environmentValue(src, name))
                out += *value;
            else if (!allowEmpty)
                throw IOError(src.file, t.line, t.text,
                              "undefined variable '$" + name + "' in '" + text +
                                  "': expected an entry of one value or an environment variable of that name");
        }
        return out;
    }

    // The environment variable `name`; FOAM_CASE, which OpenFOAM's applications set, defaults to the
    // case directory of the file being read.
    std::optional<std::string> environmentValue(const Source& src, const std::string& name) const
    {
        if (const char* value = std::getenv(name.c_str())) return std::string(value);
        if (name == "FOAM_CASE")
            if (const fs::path caseDir = caseDirOf(src); !caseDir.empty()) return caseDir.string();
        return std::nullopt;
    }

    // A dictionary's entries as the tokens that would write them ("k v; d { ... }"), for a dictionary
    // macro used inside a list.
    static void appendEntryTokens(const Dictionary& dict, int line, std::vector<Token>& out)
    {
        for (const Entry& e : dict.entries_)
        {
            Token key;
            key.line = line;
            if (isPattern(e.keyword))
            {
                key.kind = Token::Kind::string;
                for (std::size_t i = 1; i + 1 < e.keyword.size(); ++i)
                    if (!(e.keyword[i] == '\\' && e.keyword[i + 1] == '"')) key.text += e.keyword[i];
            }
            else
            {
                key.text = e.keyword;
            }
            out.push_back(key);
            if (e.isDict())
            {
                out.push_back(punctuationToken('{'));
                out.back().line = line;
                appendEntryTokens(*e.dict, line, out);
                out.push_back(punctuationToken('}'));
            }
            else
            {
                for (Token copy : e.value)
                {
                    copy.begin = copy.end = -1;
                    copy.line = line;
                    out.push_back(std::move(copy));
                }
                out.push_back(punctuationToken(';'));
            }
            out.back().line = line;
        }
    }

    // Entries until the closing '}' (opener set) or the end of the text; returns the end of the '}'.
    long parseBody(Source& src, Dictionary& dict, const Token* opener)
    {
        while (true)
        {
            if (src.atEnd())
            {
                if (!opener) return -1;
                throw IOError(src.file, src.lastLine, dict.name_,
                              "unexpected end of file inside dictionary '" + dict.name_ + "' opened at line " +
                                  std::to_string(opener->line) + ": expected '}'");
            }
            const Token& t = src.take();
            if (t.kind == Token::Kind::punctuation)
            {
                if (t.text == "}")
                {
                    if (opener) return t.end;
                    throw IOError(src.file, t.line, "",
                                  "unexpected '}' at the top level: more '}' than '{' (unbalanced braces)");
                }
                if (t.text == ";") continue;  // an empty statement, e.g. the ';' of "$base;"
                throw IOError(src.file, t.line, dict.name_, "expected a keyword, found '" + t.text + "'");
            }
            if (t.kind == Token::Kind::number)
                throw IOError(src.file, t.line, dict.name_, "expected a keyword, found the number '" + t.text + "'");
            if (t.kind == Token::Kind::word && t.text.size() > 1 && t.text[0] == '#')
                directive(src, dict, t);
            else if (t.kind == Token::Kind::word && t.text.size() > 1 && t.text[0] == '$')
                mergeMacroDict(src, dict, t);
            else
                parseEntry(src, dict, t);
        }
    }

    void parseEntry(Source& src, Dictionary& dict, const Token& key)
    {
        Entry entry;
        entry.keyword = key.kind == Token::Kind::string ? quoted(key.text) : key.text;
        entry.file = src.file;
        entry.line = key.line;
        if (src.atEnd())
            throw IOError(src.file, src.lastLine, childName(dict.name_, entry.keyword),
                          "unexpected end of file after keyword '" + entry.keyword +
                              "': expected a value and ';', or a '{'");
        if (isPunct(src.peek(), '{'))
        {
            const Token& open = src.take();
            const NestingLevel level(depth_, src.file, open.line, childName(dict.name_, entry.keyword),
                                     "sub-dictionary '" + entry.keyword + "' opened at line " + std::to_string(open.line) +
                                         " is");
            auto sub = std::make_unique<Dictionary>(childName(dict.name_, entry.keyword), src.file, key.line);
            sub->parent_ = &dict;
            const long closeEnd = parseBody(src, *sub, &open);
            entry.dict = std::move(sub);
            entry.entryBegin = src.span(key.begin);
            entry.entryEnd = src.span(closeEnd);
            entry.valueBegin = src.span(open.begin);
            entry.valueEnd = src.span(closeEnd);
            if (src.dropHeader && &dict == src.top && entry.keyword == "FoamFile") return;
        }
        else
        {
            readValue(src, dict, entry, key);
        }
        addEntry(dict, std::move(entry));
    }

    // The tokens up to ';' with brackets balanced, $macros substituted.
    void readValue(Source& src, Dictionary& scope, Entry& entry, const Token& key)
    {
        const std::string keyword = childName(scope.name_, entry.keyword);
        std::vector<const Token*> open;  // brackets not yet closed
        const Token* firstWritten = nullptr;
        const Token* lastWritten = nullptr;
        bool endsAtBrace = false;  // a dictionary inside the value with no ';' after it ends the entry
        auto unclosed = [&]() {
            return "'" + open.back()->text + "' opened at line " + std::to_string(open.back()->line);
        };
        while (true)
        {
            if (src.atEnd())
            {
                if (!open.empty())
                    throw IOError(src.file, src.lastLine, keyword,
                                  "unexpected end of file inside the " + unclosed() + ": expected '" +
                                      std::string(1, closerOf(open.back()->text[0])) + "'");
                throw IOError(src.file, src.lastLine, keyword,
                              "unexpected end of file: expected ';' after the value of keyword '" + entry.keyword + "'");
            }
            const Token& t = src.take();
            if (t.kind == Token::Kind::punctuation)
            {
                const char c = t.text[0];
                if (c == ';' && open.empty())
                {
                    entry.entryBegin = src.span(key.begin);
                    entry.entryEnd = src.span(t.end);
                    entry.valueBegin = src.span(firstWritten ? firstWritten->begin : t.begin);
                    entry.valueEnd = src.span(lastWritten ? lastWritten->end : t.begin);
                    return;
                }
                if (c == ';' && open.back()->text[0] != '{')
                    throw IOError(src.file, t.line, keyword,
                                  "found ';' before the " + unclosed() + " was closed with '" +
                                      std::string(1, closerOf(open.back()->text[0])) + "'");
                // Outside brackets '{' is the "N{value}" of a uniform list, or a dictionary inside a value
                // when a ';' follows its '}' ("div(phi,Yi_h) Gauss multivariateSelection { ... };", as
                // OpenFOAM reads it); anything else means a ';' is missing before a sub-dictionary.
                const bool uniformList = lastWritten && lastWritten->kind == Token::Kind::number &&
                                         lastWritten->isInteger && lastWritten->end == t.begin;
                // OpenFOAM also ends such a value at the '}' (PDRsetFields' simplePipeCage): taken so
                // when the word before the '{' is on the keyword's line, not a line of its own.
                const bool dictInValue = c == '{' && open.empty() && !uniformList &&
                                         (bracesEndValue(src) || (lastWritten && lastWritten->line == key.line));
                if (dictInValue && !bracesEndValue(src)) endsAtBrace = true;
                if (c == '{' && open.empty() && !uniformList && !dictInValue)
                    throw IOError(src.file, t.line, keyword,
                                  "missing ';' after the value of keyword '" + entry.keyword + "' (found '{')");
                if (c == '(' || c == '[' || c == '{')
                {
                    // Values are read without recursion here; the same limit spares any reader that walks
                    // a list level by level.
                    if (open.size() >= static_cast<std::size_t>(maxNestingDepth))
                        throw IOError(src.file, t.line, keyword,
                                      "the '" + t.text + "' of line " + std::to_string(t.line) + " in the value of keyword '" +
                                          entry.keyword + "' is nested deeper than " + std::to_string(maxNestingDepth) +
                                          " levels: expected at most " + std::to_string(maxNestingDepth) +
                                          " levels of brackets");
                    open.push_back(&t);
                }
                else if (c == ')' || c == ']' || c == '}')
                {
                    if (open.empty() && c == '}')
                        throw IOError(src.file, t.line, keyword,
                                      "missing ';' after the value of keyword '" + entry.keyword + "' (found '}')");
                    if (open.empty())
                        throw IOError(src.file, t.line, keyword,
                                      "unbalanced '" + t.text + "' in the value of keyword '" + entry.keyword +
                                          "': no '" + std::string(1, openerOf(c)) + "' to close");
                    if (open.back()->text[0] != openerOf(c))
                        throw IOError(src.file, t.line, keyword,
                                      "found '" + t.text + "' where '" + std::string(1, closerOf(open.back()->text[0])) +
                                          "' was expected, to close the " + unclosed());
                    open.pop_back();
                    if (open.empty() && endsAtBrace && !(!src.atEnd() && isPunct(src.peek(), ';')))
                    {
                        entry.value.push_back(src.stored(t));
                        entry.entryBegin = src.span(key.begin);
                        entry.entryEnd = entry.valueEnd = src.span(t.end);
                        entry.valueBegin = src.span(firstWritten ? firstWritten->begin : t.begin);
                        return;
                    }
                }
                entry.value.push_back(src.stored(t));
            }
            else if (t.kind == Token::Kind::word && t.text.size() > 1 && t.text[0] == '$')
            {
                substituteMacro(src, scope, entry, t, open);
            }
            else
            {
                entry.value.push_back(src.stored(t));
            }
            if (!firstWritten) firstWritten = &t;
            lastWritten = &t;
        }
    }

    // True when the '{' just taken from `src` is closed by a '}' that a ';' follows.
    static bool bracesEndValue(const Source& src)
    {
        int open = 1;
        for (std::size_t k = src.pos; k < src.tokens.size(); ++k)
        {
            const Token& t = src.tokens[k];
            if (isPunct(t, '{')) ++open;
            if (isPunct(t, '}') && --open == 0) return k + 1 < src.tokens.size() && isPunct(src.tokens[k + 1], ';');
        }
        return false;
    }

    // `open`: the brackets of the value not yet closed.
    void substituteMacro(Source& src, const Dictionary& scope, Entry& entry, const Token& t,
                         const std::vector<const Token*>& open)
    {
        const std::string keyword = childName(scope.name_, entry.keyword);
        const std::string path = lookupPath(src, scope, t);
        // Where a keyword goes in a dictionary written inside a list: "( disk1 { ${_disk1} type x; } )".
        const bool atKeyword = !open.empty() && open.back()->text[0] == '{' && !entry.value.empty() &&
                               (isPunct(entry.value.back(), '{') || isPunct(entry.value.back(), ';') ||
                                isPunct(entry.value.back(), '}'));
        const Entry* source = lookupMacro(scope, path);
        // Where a keyword goes, "$macro;" leaves no ';' behind (an empty statement in a dictionary).
        auto skipSemicolon = [&] {
            if (atKeyword && !src.atEnd() && isPunct(src.peek(), ';')) src.take();
        };
        if (!source && atKeyword)
        {
            warnUndefinedAtKeyword(src, t, path);
            skipSemicolon();
            return;
        }
        if (!source)
        {
            // OpenFOAM falls back to the environment for a name no entry has ($FOAM_CASE).
            if (const std::optional<std::string> value = environmentValue(src, path))
            {
                const std::string from = "<environment variable " + path + ">";
                for (Token copy : Tokenizer(*value, from).run().tokens)
                {
                    copy.begin = copy.end = -1;
                    copy.line = t.line;
                    entry.value.push_back(std::move(copy));
                }
                return;
            }
            throw IOError(src.file, t.line, keyword,
                          "undefined macro '" + t.text + "': no earlier entry '" + path +
                              "' in this scope or an enclosing one, and no environment variable of that name");
        }
        if (source->isDict() && !open.empty())
        {
            // Inside a list, OpenFOAM writes the dictionary out: its entries where a keyword goes, else
            // the dictionary in braces, a list element.
            const int levels = static_cast<int>(open.size()) + (atKeyword ? 0 : 1) + depthOf(*source->dict);
            if (levels > maxNestingDepth)
                throw IOError(src.file, t.line, keyword,
                              "the copy of '" + t.text + "' would nest brackets " + std::to_string(levels) +
                                  " levels deep in the value of keyword '" + entry.keyword + "': expected at most " +
                                  std::to_string(maxNestingDepth) + " levels of brackets");
            if (!atKeyword) entry.value.push_back(punctuationToken('{'));
            appendEntryTokens(*source->dict, t.line, entry.value);
            if (!atKeyword) entry.value.push_back(punctuationToken('}'));
            for (std::size_t k = 0; k < entry.value.size(); ++k)
                if (entry.value[k].line == 0) entry.value[k].line = t.line;
            skipSemicolon();
            return;
        }
        if (source->isDict())
        {
            // "b $a;" copies dictionary a; outside brackets it can only be the whole value.
            if (!entry.value.empty() || entry.isDict() || src.atEnd() || !isPunct(src.peek(), ';'))
                throw IOError(src.file, t.line, keyword,
                              "macro '" + t.text + "' names a sub-dictionary: it can only be a whole value, as in '" +
                                  entry.keyword + " " + t.text + ";', or an element of a list");
            checkCopiedDepth(depth_ + 1 + depthOf(*source->dict), src, t, keyword);
            entry.dict = std::make_unique<Dictionary>(*source->dict);
            setNames(*entry.dict, keyword);
            stripSpans(*entry.dict);
            return;
        }
        for (Token copy : source->value)
        {
            copy.begin = copy.end = -1;
            copy.line = t.line;
            entry.value.push_back(std::move(copy));
        }
    }

    // OpenFOAM expands an undefined macro in place of a keyword to nothing (its tutorials leave such
    // lines for optional settings); a warning, so a misspelled macro does not pass unseen.
    static void warnUndefinedAtKeyword(const Source& src, const Token& t, const std::string& path)
    {
        std::cerr << "--> sloshSPH Warning: undefined macro '" << t.text
                  << "' in place of a keyword expands to nothing (no earlier entry '" << path
                  << "' in this scope or an enclosing one)\n    file: " << src.file << " at line " << t.line << ".\n";
    }

    // "$base;" inside a dictionary: merge base's entries here.
    void mergeMacroDict(Source& src, Dictionary& dict, const Token& t)
    {
        const std::string path = lookupPath(src, dict, t);
        const Entry* source = lookupMacro(dict, path);
        if (!source)
        {
            warnUndefinedAtKeyword(src, t, path);
            return;
        }
        if (!source->isDict())
            throw IOError(src.file, t.line, t.text,
                          "macro '" + t.text + "' in place of a keyword must name a sub-dictionary, but '" +
                              path + "' is a value; write 'keyword " + t.text + ";' to copy a value");
        checkCopiedDepth(depth_ + depthOf(*source->dict), src, t, t.text);
        Dictionary copy(*source->dict);  // a copy first: the source may be an entry of `dict` itself
        for (Entry& e : copy.entries_)
        {
            stripSpans(e);
            if (e.isDict()) setNames(*e.dict, childName(dict.name_, e.keyword));
            addEntry(dict, std::move(e));
        }
    }

    void directive(Source& src, Dictionary& dict, const Token& t)
    {
        // #sinclude: OpenFOAM.com's short name for #includeIfPresent.
        const bool ifPresent = t.text == "#includeIfPresent" || t.text == "#sinclude";
        if (t.text == "#include" || ifPresent || t.text == "#includeEtc")
        {
            if (src.atEnd() || !isWordOrString(src.peek()))
                throw IOError(src.file, t.line, t.text, "expected a file name after " + t.text);
            const Token& name = src.take();
            // "$FOAM_CASE/constant/x": OpenFOAM expands the variables of an include's file name.
            const std::string fileName =
                name.text.find('$') == std::string::npos ? name.text : expandVariables(src, dict, name.text, name, false, 0);
            fs::path path = fileName;
            if (t.text == "#includeEtc")
                path = Dictionary::etcDir() / path;
            else if (fileName.compare(0, 1, "<") == 0)
                path = expandCaseTag(src, t, name, fileName);
            else if (path.is_relative())
                path = src.folder / path;
            path = plainOrGzipped(path);
            std::error_code ec;
            if (!fs::is_regular_file(path, ec))
            {
                if (ifPresent) return;
                std::string message = "cannot open included file '" + name.text + "' (looked for " + path.string();
                if (t.text == "#includeEtc")
                    message += "): sloshSPH has its own etc/ folder (" + Dictionary::etcDir().string() +
                               ": $SLOSHSPH_ETC if set, else the installed or the source tree's etc/) and does not read OpenFOAM's etc/, by design: "
                               "copy what the case needs from OpenFOAM's etc/ into the case and #include it";
                else
                    message += " and " + path.string() + ".gz)";
                throw IOError(src.file, t.line, t.text, message);
            }
            includeFile(src, dict, t, path);
            return;
        }
        if (t.text == "#includeFunc")
        {
            includeFunction(src, dict, t);
            return;
        }
        if (t.text == "#remove")
        {
            if (src.atEnd())
                throw IOError(src.file, src.lastLine, t.text, "expected a keyword or a list (k1 k2) after #remove");
            const Token& what = src.take();
            if (isWordOrString(what))
            {
                removeKeyword(dict, what, src.file);
                return;
            }
            if (!isPunct(what, '('))
                throw IOError(src.file, what.line, t.text,
                              "expected a keyword or a list (k1 k2) after #remove, found '" + what.text + "'");
            while (true)
            {
                if (src.atEnd())
                    throw IOError(src.file, src.lastLine, t.text, "unexpected end of file in the #remove list: expected ')'");
                const Token& k = src.take();
                if (isPunct(k, ')')) return;
                if (!isWordOrString(k))
                    throw IOError(src.file, k.line, t.text, "expected a keyword in the #remove list, found '" + k.text + "'");
                removeKeyword(dict, k, src.file);
            }
        }
        throw IOError(src.file, t.line, t.text,
                      "unknown directive '" + t.text +
                          "'; supported are #include, #includeIfPresent (#sinclude), #includeEtc, #includeFunc and #remove");
    }

    // The case directory: the parent of the nearest system/ or constant/ folder above `folder`.
    static fs::path caseDirAbove(const fs::path& folder)
    {
        std::error_code ec;
        const fs::path absolute = fs::absolute(folder.empty() ? fs::path(".") : folder, ec).lexically_normal();
        for (fs::path p = absolute; !p.empty() && p.has_relative_path(); p = p.parent_path())
            if (p.filename() == "system" || p.filename() == "constant") return p.parent_path();
        return {};
    }

    // The case of the file being read, else of the file first read (an etc/ file's includer); empty
    // when neither is inside a system/ or constant/ folder.
    fs::path caseDirOf(const Source& src) const
    {
        fs::path caseDir = caseDirAbove(src.folder);
        // The chain's first entry is a canonical path only when a file was read (not parsed text).
        if (caseDir.empty() && !includeChain_.empty() && fs::path(includeChain_.front()).is_absolute())
            caseDir = caseDirAbove(fs::path(includeChain_.front()).parent_path());
        return caseDir;
    }

    // <case>/x, <system>/x, <constant>/x: OpenFOAM's tags for the case's folders.
    fs::path expandCaseTag(const Source& src, const Token& directive, const Token& name, const std::string& text) const
    {
        const std::size_t close = text.find('>');
        const std::string tag = close == std::string::npos ? text : text.substr(0, close + 1);
        if (tag != "<case>" && tag != "<system>" && tag != "<constant>")
            throw IOError(src.file, name.line, directive.text,
                          "unknown tag '" + tag + "' in the file name '" + text +
                              "': expected <case>, <system> or <constant>");
        const fs::path caseDir = caseDirOf(src);
        if (caseDir.empty())
            throw IOError(src.file, name.line, directive.text,
                          "cannot resolve '" + tag + "' in '" + text +
                              "': expected the file (or the file first read) to be inside a case's system/ or constant/ folder");
        std::string rest = text.substr(tag.size());
        while (!rest.empty() && rest[0] == '/') rest.erase(0, 1);
        const fs::path base = tag == "<case>" ? caseDir : caseDir / tag.substr(1, tag.size() - 2);
        return rest.empty() ? base : base / rest;
    }

    // A word removes that keyword; a quoted string is a regular expression over the keywords.
    static void removeKeyword(Dictionary& dict, const Token& k, const std::string& file)
    {
        auto& entries = dict.entries_;
        if (k.kind == Token::Kind::word)
        {
            entries.erase(std::remove_if(entries.begin(), entries.end(), [&](const Entry& e) { return e.keyword == k.text; }),
                          entries.end());
            return;
        }
        const std::string pattern = quoted(k.text);
        entries.erase(std::remove_if(entries.begin(), entries.end(),
                                     [&](const Entry& e) {
                                         return e.keyword == pattern || matchesPattern(pattern, e.keyword, file, k.line);
                                     }),
                      entries.end());
    }

    void includeFile(Source& src, Dictionary& dict, const Token& t, const fs::path& path)
    {
        const std::string id = fs::weakly_canonical(path).string();
        const auto loopStart = std::find(includeChain_.begin(), includeChain_.end(), id);
        if (loopStart != includeChain_.end())
        {
            std::string chain;
            for (auto it = loopStart; it != includeChain_.end(); ++it) chain += *it + " -> ";
            throw IOError(src.file, t.line, t.text, "#include loop: " + chain + id);
        }
        const std::string text = readFileText(path, src.file, t.line);
        const NestingLevel level(depth_, src.file, t.line, t.text, "#include of '" + path.string() + "' is");
        includeChain_.push_back(id);
        parseText(text, path.string(), dict, false, true);
        includeChain_.pop_back();
    }

    // #includeFunc name or name(a, b, key=value): OpenFOAM's function object files. The file `name` is
    // looked for in the case's system/, then under sloshSPH's etc/caseDicts/postProcessing (never
    // OpenFOAM's etc/); its entries become the sub-dictionary "name(...)" here, with positional
    // arguments as field/fields and key=value ones as entries, as OpenFOAM sets them.
    void includeFunction(Source& src, Dictionary& dict, const Token& t)
    {
        if (src.atEnd() || !isWordOrString(src.peek()))
            throw IOError(src.file, t.line, t.text, "expected a function name after #includeFunc, as in '#includeFunc probes'");
        const Token& call = src.take();
        // "probes(U, p)": the words up to the balancing ')' on the same line make one call.
        std::string text = call.text;
        const auto unbalanced = [&] { return std::count(text.begin(), text.end(), '(') > std::count(text.begin(), text.end(), ')'); };
        while (unbalanced() && !src.atEnd() && src.peek().line == call.line && src.peek().kind != Token::Kind::punctuation)
            text += " " + src.take().text;
        while (unbalanced() && !src.atEnd() && src.peek().line == call.line && isPunct(src.peek(), ')'))
            text += src.take().text;
        const std::size_t paren = text.find('(');
        const std::string name = text.substr(0, paren);
        std::vector<std::string> positional;
        std::vector<std::pair<std::string, std::string>> named;
        if (paren != std::string::npos)
        {
            if (text.back() != ')')
                throw IOError(src.file, call.line, t.text, "expected 'name(arguments)' after #includeFunc, found '" + text + "'");
            std::stringstream in(text.substr(paren + 1, text.size() - paren - 2));
            for (std::string argument; std::getline(in, argument, ',');)
            {
                const auto first = argument.find_first_not_of(" \t"), last = argument.find_last_not_of(" \t");
                if (first == std::string::npos) continue;
                argument = argument.substr(first, last - first + 1);
                const std::size_t equals = argument.find('=');
                if (equals == std::string::npos) positional.push_back(argument);
                else named.emplace_back(argument.substr(0, equals), argument.substr(equals + 1));
            }
        }
        const fs::path caseDir = caseDirOf(src);
        const fs::path inCase = caseDir.empty() ? fs::path() : plainOrGzipped(caseDir / "system" / name);
        const fs::path etcFunctions = Dictionary::etcDir() / "caseDicts" / "postProcessing";
        std::error_code ec;
        fs::path path;
        if (!inCase.empty() && fs::is_regular_file(inCase, ec))
            path = inCase;
        else if (fs::is_directory(etcFunctions, ec))
            for (const auto& e : fs::recursive_directory_iterator(etcFunctions, ec))
                if (e.is_regular_file() && e.path().filename() == name)
                {
                    path = e.path();
                    break;
                }
        if (path.empty())
            throw IOError(src.file, call.line, t.text,
                          "cannot find the function object file '" + name + "' of '#includeFunc " + text + "' (looked for " +
                              (inCase.empty() ? std::string("system/") + name + " of the case" : inCase.string()) + " and under " +
                              etcFunctions.string() + "): sloshSPH does not read OpenFOAM's etc/, where OpenFOAM keeps its "
                              "own function object files, by design; copy the file into the case's system/");
        Entry entry;
        entry.keyword = text;
        entry.file = src.file;
        entry.line = call.line;
        entry.dict = std::make_unique<Dictionary>(childName(dict.name_, text), path.string(), 1);
        entry.dict->parent_ = &dict;
        {
            const NestingLevel level(depth_, src.file, call.line, t.text, "the #includeFunc of '" + path.string() + "' is");
            includeFile(src, *entry.dict, t, path);
        }
        if (entry.dict->entries_.size() == 1 && entry.dict->entries_[0].keyword == name && entry.dict->entries_[0].isDict())
        {
            std::unique_ptr<Dictionary> inner = std::move(entry.dict->entries_[0].dict);
            entry.dict = std::move(inner);
        }
        Dictionary& function = *entry.dict;
        std::string fields;
        for (const std::string& f : positional) fields += (fields.empty() ? "" : " ") + f;
        if (positional.size() == 1) function.set("field", positional[0]);
        if (!positional.empty()) function.set("fields", "(" + fields + ")");
        for (const auto& [key, value] : named) function.set(key, value);
        setNames(function, childName(dict.name_, text));
        stripSpans(entry);
        addEntry(dict, std::move(entry));
    }
};

// --------------------------------------------------------------------------- copy and identity

Entry::Entry(const Entry& other)
    : keyword(other.keyword),
      value(other.value),
      dict(other.dict ? std::make_unique<Dictionary>(*other.dict) : nullptr),
      file(other.file),
      line(other.line),
      entryBegin(other.entryBegin),
      entryEnd(other.entryEnd),
      valueBegin(other.valueBegin),
      valueEnd(other.valueEnd)
{
}

Entry& Entry::operator=(const Entry& other)
{
    if (this != &other) *this = Entry(other);
    return *this;
}

Dictionary::Dictionary(std::string name, std::string file, int line)
    : name_(std::move(name)), file_(std::move(file)), line_(line)
{
}

// parent_ is not copied: the copy has no enclosing scope (parent_ only matters while parsing).
Dictionary::Dictionary(const Dictionary& other)
    : name_(other.name_),
      file_(other.file_),
      line_(other.line_),
      entries_(other.entries_),
      parent_(nullptr),
      known_(other.known_),
      macroSources_(other.macroSources_)
{
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other) *this = Dictionary(other);
    return *this;
}

// ---------------------------------------------------------------------------------- reading

Dictionary Dictionary::read(const fs::path& file)
{
    const fs::path actual = plainOrGzipped(file);
    return parse(readFileText(actual, "", 0), actual.string());
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    std::error_code ec;
    const std::string id = fs::is_regular_file(fileName, ec) ? fs::weakly_canonical(fileName).string() : fileName;
    DictionaryParser parser({id});
    Dictionary dict("", fileName, 1);
    parser.parseText(text, fileName, dict, true, false);
    DictionaryParser::clearParents(dict);
    return dict;
}

fs::path Dictionary::etcDir()
{
    const char* fromEnvironment = std::getenv("SLOSHSPH_ETC");
    if (fromEnvironment && *fromEnvironment) return fromEnvironment;
    // An installed application (cmake --install) has its etc/ beside its bin/; in the source tree
    // (platforms/bin) there is none there, and the source tree's is used.
    std::error_code ec;
    const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
    {
        const fs::path installed = executable.parent_path().parent_path() / "etc";
        if (fs::is_directory(installed / "caseDicts", ec)) return installed;
    }
    return SLOSHSPH_SOURCE_ETC;
}

// ---------------------------------------------------------------------------------- lookups

Entry* Dictionary::findEntry(const std::string& key)
{
    return const_cast<Entry*>(static_cast<const Dictionary&>(*this).findEntry(key));
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    for (const Entry& e : entries_)
        if (e.keyword == key) return &e;
    // Quoted keywords are regular expressions (OpenFOAM's ".*" in boundaryField); the last one wins.
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
        if (isPattern(it->keyword) && matchesPattern(it->keyword, key, it->file, it->line)) return &*it;
    return nullptr;
}

const Entry* Dictionary::markAndFind(const std::string& key) const
{
    known_.insert(key);
    const Entry* e = findEntry(key);
    if (e) known_.insert(e->keyword);  // a pattern that matched is in use too
    return e;
}

void Dictionary::markKnown(const std::string& key) const { known_.insert(key); }

bool Dictionary::found(const std::string& key) const { return markAndFind(key) != nullptr; }

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = markAndFind(key);
    return e && e->isDict();
}

const Entry& Dictionary::entry(const std::string& key) const
{
    if (const Entry* e = markAndFind(key)) return *e;
    std::string message = "keyword '" + key + "' is undefined in " +
                          (name_.empty() ? "the top level of " + file_ : "dictionary '" + name_ + "'");
    const std::string near = nearestWord(key, keys());
    if (near.empty()) throw IOError(file_, line_, childName(name_, key), message);
    // The misspelled entry is where the user has to look, not the dictionary's first line.
    const Entry* misspelled = findEntry(near);
    message += "; did you mean '" + near + "'?";
    throw IOError(misspelled->file, misspelled->line, childName(name_, key), message);
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = entry(key);
    if (!e.isDict())
        throw IOError(e.file, e.line, childName(name_, key),
                      "expected a sub-dictionary '" + key + " { ... }', found the value " + describeValue(e.value));
    return *e.dict;
}

Dictionary& Dictionary::subDict(const std::string& key)
{
    return const_cast<Dictionary&>(static_cast<const Dictionary&>(*this).subDict(key));
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        if (e.keyword != "FoamFile") out.push_back(e.keyword);
    return out;
}

const Entry* Dictionary::lookupScoped(const std::string& path) const
{
    const Dictionary* dict = this;
    const Entry* e = nullptr;
    std::stringstream in(path);
    for (std::string part; std::getline(in, part, '/');)
    {
        if (part.empty()) continue;
        if (e)
        {
            if (!e->isDict()) return nullptr;
            dict = e->dict.get();
        }
        e = dict->findEntry(part);
        if (!e) return nullptr;
    }
    return e;
}

// ----------------------------------------------------------------------------- typed lookups

namespace
{

[[noreturn]] void failEntry(const Dictionary& dict, const Entry& e, const std::string& message)
{
    throw IOError(e.file, e.line, childName(dict.name(), e.keyword), message);
}

const Entry& valueEntry(const Dictionary& dict, const std::string& key, const std::string& expected)
{
    const Entry& e = dict.entry(key);
    if (e.isDict()) failEntry(dict, e, "expected " + expected + ", found a sub-dictionary");
    return e;
}

// An optional unit in brackets at tokens[i], moving i past it; returns the factor to SI (1 if none).
double readUnit(const Dictionary& dict, const Entry& e, std::size_t& i)
{
    const std::vector<Token>& v = e.value;
    if (i >= v.size() || !isPunct(v[i], '[')) return 1;
    std::string unit;
    int parts = 0;
    bool allNumbers = true;
    std::size_t j = i + 1;
    for (; j < v.size() && !isPunct(v[j], ']'); ++j)
    {
        if (v[j].kind == Token::Kind::punctuation)
            failEntry(dict, e, "unexpected '" + v[j].text + "' inside the unit brackets of " + describeValue(v));
        allNumbers = allNumbers && v[j].kind == Token::Kind::number;
        unit += (parts++ ? "*" : "") + v[j].text;
    }
    if (j >= v.size()) failEntry(dict, e, "missing ']' after the unit in " + describeValue(v));
    i = j + 1;
    // OpenFOAM's dimension exponents "[0 1 -1 0 0 0 0]" say what the value is, not how to scale it.
    if (allNumbers && parts > 1) return 1;
    try
    {
        return unitFactor(unit);
    }
    catch (const std::invalid_argument& error)
    {
        failEntry(dict, e, error.what());
    }
}

double scalarValue(const Dictionary& dict, const Entry& e)
{
    const std::vector<Token>& v = e.value;
    std::size_t i = 0;
    const double leading = readUnit(dict, e, i);  // "[0 2 -1 0 0 0 0] 1e-06" as OpenFOAM writes it
    if (i >= v.size() || v[i].kind != Token::Kind::number)
        failEntry(dict, e, "expected a scalar, found " + describeValue(v));
    const double x = v[i++].number;
    const double trailing = readUnit(dict, e, i);
    if (i != v.size())
        failEntry(dict, e, "expected a single scalar (a unit may follow, as in 0.1 [mm]), found " + describeValue(v));
    return x * leading * trailing;
}

// "(a b c)", "N(a b c)" or "N{a}": the elements' tokens; the list's end is returned in `i`.
std::vector<Token> listElements(const Dictionary& dict, const Entry& e, std::size_t& i, const std::string& expected)
{
    const std::vector<Token>& v = e.value;
    long count = -1;
    if (i + 1 < v.size() && v[i].kind == Token::Kind::number && v[i].isInteger &&
        (isPunct(v[i + 1], '(') || isPunct(v[i + 1], '{')))
        count = std::strtol(v[i++].text.c_str(), nullptr, 10);
    std::vector<Token> elements;
    if (count >= 0 && isPunct(v[i], '{'))
    {
        if (i + 2 >= v.size() || isPunct(v[i + 1], '}') || !isPunct(v[i + 2], '}'))
            failEntry(dict, e, "expected " + expected + " as N{value}, found " + describeValue(v));
        elements.assign(static_cast<std::size_t>(count), v[i + 1]);
        i += 3;
        return elements;
    }
    if (i >= v.size() || !isPunct(v[i], '(')) failEntry(dict, e, "expected " + expected + ", found " + describeValue(v));
    for (++i; i < v.size() && !isPunct(v[i], ')'); ++i) elements.push_back(v[i]);
    if (i >= v.size()) failEntry(dict, e, "missing ')' in " + describeValue(v));
    ++i;
    if (count >= 0 && static_cast<long>(elements.size()) != count)
        failEntry(dict, e, "the list says it has " + std::to_string(count) + " elements but has " +
                               std::to_string(elements.size()) + ": " + describeValue(v));
    return elements;
}

std::vector<double> numbersOf(const Dictionary& dict, const Entry& e, const std::vector<Token>& elements,
                              const std::string& expected)
{
    std::vector<double> out;
    for (const Token& t : elements)
    {
        if (t.kind != Token::Kind::number)
            failEntry(dict, e, "expected " + expected + ", found '" + t.text + "' in " + describeValue(e.value));
        out.push_back(t.number);
    }
    return out;
}

std::string formatDouble(double value)
{
    if (!std::isfinite(value)) throw std::invalid_argument("cannot write the non-finite value " + std::to_string(value));
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);  // 17 significant digits: reads back bit for bit
    return text;
}

Token doubleToken(double value)
{
    const std::string text = formatDouble(value);
    const bool integer = text.find_first_of(".eEn") == std::string::npos;
    return numberToken(text, value, integer);
}

} // namespace

double Dictionary::getScalar(const std::string& key) const
{
    return scalarValue(*this, valueEntry(*this, key, "a scalar"));
}

double Dictionary::getScalarOr(const std::string& key, double fallback) const
{
    return found(key) ? getScalar(key) : fallback;
}

long Dictionary::getLabel(const std::string& key) const
{
    const Entry& e = valueEntry(*this, key, "a label (an integer)");
    const std::vector<Token>& v = e.value;
    if (v.size() != 1 || v[0].kind != Token::Kind::number || !v[0].isInteger)
        failEntry(*this, e, "expected a label (an integer), found " + describeValue(v));
    errno = 0;
    const long x = std::strtol(v[0].text.c_str(), nullptr, 10);
    if (errno == ERANGE) failEntry(*this, e, "the label " + v[0].text + " is out of range");
    return x;
}

long Dictionary::getLabelOr(const std::string& key, long fallback) const
{
    return found(key) ? getLabel(key) : fallback;
}

std::string Dictionary::getWord(const std::string& key) const
{
    const Entry& e = valueEntry(*this, key, "a word");
    if (e.value.size() != 1 || !isWordOrString(e.value[0]))
        failEntry(*this, e, "expected a word, found " + describeValue(e.value));
    return e.value[0].text;
}

std::string Dictionary::getWordOr(const std::string& key, const std::string& fallback) const
{
    return found(key) ? getWord(key) : fallback;
}

std::string Dictionary::getWordFrom(const std::string& key, const std::vector<std::string>& allowed) const
{
    const std::string word = getWord(key);
    if (std::find(allowed.begin(), allowed.end(), word) != allowed.end()) return word;
    std::string valid;
    for (const std::string& a : allowed) valid += (valid.empty() ? "" : " ") + a;
    std::string message = "unknown type '" + word + "' for keyword '" + key + "'. Valid types are: (" + valid + ")";
    const std::string near = nearestWord(word, allowed);
    if (!near.empty()) message += ". Did you mean '" + near + "'?";
    failEntry(*this, entry(key), message);
}

std::string Dictionary::getWordFromOr(const std::string& key, const std::vector<std::string>& allowed,
                                      const std::string& fallback) const
{
    return found(key) ? getWordFrom(key, allowed) : fallback;
}

bool Dictionary::getBool(const std::string& key) const
{
    const Entry& e = valueEntry(*this, key, "a switch");
    if (e.value.size() == 1 && e.value[0].kind != Token::Kind::punctuation)
    {
        const std::string& w = e.value[0].text;
        if (w == "yes" || w == "on" || w == "true" || w == "y" || w == "1") return true;
        if (w == "no" || w == "off" || w == "false" || w == "n" || w == "0") return false;
    }
    failEntry(*this, e, "expected a switch (yes/no, on/off, true/false, 1/0), found " + describeValue(e.value));
}

bool Dictionary::getBoolOr(const std::string& key, bool fallback) const
{
    return found(key) ? getBool(key) : fallback;
}

std::array<double, 3> Dictionary::getVector(const std::string& key) const
{
    const std::string expected = "a vector (x y z)";
    const Entry& e = valueEntry(*this, key, expected);
    std::size_t i = 0;
    if (e.value.empty() || !isPunct(e.value[0], '('))
        failEntry(*this, e, "expected " + expected + ", found " + describeValue(e.value));
    const std::vector<double> c = numbersOf(*this, e, listElements(*this, e, i, expected), expected);
    const double factor = readUnit(*this, e, i);
    if (i != e.value.size()) failEntry(*this, e, "expected " + expected + ", found " + describeValue(e.value));
    if (c.size() != 3 && c.size() != 2)
        failEntry(*this, e, "expected " + expected + " with 3 components (or 2, z = 0), found " +
                                std::to_string(c.size()) + " in " + describeValue(e.value));
    return {c[0] * factor, c[1] * factor, c.size() == 3 ? c[2] * factor : 0.0};
}

std::array<double, 3> Dictionary::getVectorOr(const std::string& key, const std::array<double, 3>& fallback) const
{
    return found(key) ? getVector(key) : fallback;
}

std::vector<double> Dictionary::getScalarList(const std::string& key) const
{
    const std::string expected = "a list of scalars (a b c)";
    const Entry& e = valueEntry(*this, key, expected);
    std::size_t i = 0;
    std::vector<double> values = numbersOf(*this, e, listElements(*this, e, i, expected), expected);
    const double factor = readUnit(*this, e, i);
    if (i != e.value.size()) failEntry(*this, e, "expected " + expected + ", found " + describeValue(e.value));
    for (double& x : values) x *= factor;
    return values;
}

std::vector<std::string> Dictionary::getWordList(const std::string& key) const
{
    const std::string expected = "a list of words (a b c)";
    const Entry& e = valueEntry(*this, key, expected);
    std::size_t i = 0;
    std::vector<std::string> words;
    for (const Token& t : listElements(*this, e, i, expected))
    {
        if (!isWordOrString(t))
            failEntry(*this, e, "expected " + expected + ", found '" + t.text + "' in " + describeValue(e.value));
        words.push_back(t.text);
    }
    if (i != e.value.size()) failEntry(*this, e, "expected " + expected + ", found " + describeValue(e.value));
    return words;
}

void Dictionary::checkUnknownKeywords() const
{
    const std::vector<std::string> knownWords(known_.begin(), known_.end());
    for (const Entry& e : entries_)
    {
        if (e.keyword == "FoamFile") continue;
        const bool read = known_.count(e.keyword) != 0;
        if (!read && macroSources_.count(e.keyword) == 0)
        {
            std::string message = "unknown keyword '" + e.keyword + "'";
            const std::string near = nearestWord(e.keyword, knownWords);
            if (!near.empty())
                message += "; did you mean '" + near + "'?";
            else if (!knownWords.empty())
            {
                std::string list;
                for (const std::string& k : knownWords) list += (list.empty() ? "" : " ") + k;
                message += "; the keywords read here are (" + list + ")";
            }
            throw IOError(e.file, e.line, childName(name_, e.keyword), message);
        }
        if (read && e.isDict()) e.dict->checkUnknownKeywords();
    }
}

// ----------------------------------------------------------------------------- modification

namespace
{

// Replaces the entry of the same keyword in place, or appends.
void putEntry(std::vector<Entry>& entries, Entry entry)
{
    for (Entry& e : entries)
    {
        if (e.keyword == entry.keyword)
        {
            e = std::move(entry);
            return;
        }
    }
    entries.push_back(std::move(entry));
}

} // namespace

void Dictionary::set(const std::string& key, const std::string& valueText)
{
    // The text goes through the parser, so it must be one well-formed value (or a { } block).
    const std::string source = "<value of '" + childName(name_, key) + "'>";
    Dictionary parsed = parse("value " + valueText + "\n;", source);
    if (parsed.entries_.size() != 1 || parsed.entries_[0].keyword != "value")
        throw IOError(source, 1, key, "'" + valueText + "' is not a single value");
    Entry e = std::move(parsed.entries_[0]);
    e.keyword = key;
    e.file = file_;
    e.line = 0;
    DictionaryParser::stripSpans(e);
    if (e.isDict()) DictionaryParser::setNames(*e.dict, childName(name_, key));
    putEntry(entries_, std::move(e));
}

void Dictionary::set(const std::string& key, double value)
{
    Entry e;
    e.keyword = key;
    e.file = file_;
    e.value.push_back(doubleToken(value));
    putEntry(entries_, std::move(e));
}

void Dictionary::set(const std::string& key, long value)
{
    Entry e;
    e.keyword = key;
    e.file = file_;
    e.value.push_back(numberToken(std::to_string(value), static_cast<double>(value), true));
    putEntry(entries_, std::move(e));
}

void Dictionary::set(const std::string& key, const std::array<double, 3>& value)
{
    Entry e;
    e.keyword = key;
    e.file = file_;
    e.value.push_back(punctuationToken('('));
    for (double x : value) e.value.push_back(doubleToken(x));
    e.value.push_back(punctuationToken(')'));
    putEntry(entries_, std::move(e));
}

Dictionary& Dictionary::setDict(const std::string& key)
{
    if (Entry* e = findEntry(key); e && e->keyword == key && e->isDict()) return *e->dict;
    setDict(key, Dictionary());
    return *findEntry(key)->dict;
}

void Dictionary::setDict(const std::string& key, const Dictionary& value)
{
    Entry e;
    e.keyword = key;
    e.file = file_;
    e.dict = std::make_unique<Dictionary>(value);
    if (e.dict->file_.empty()) e.dict->file_ = file_;
    DictionaryParser::setNames(*e.dict, childName(name_, key));
    putEntry(entries_, std::move(e));
}

bool Dictionary::remove(const std::string& key)
{
    const auto before = entries_.size();
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.keyword == key; }),
                   entries_.end());
    return entries_.size() != before;
}

// ---------------------------------------------------------------------------------- writing

namespace
{

void writeEntry(std::ostream& os, const Entry& e, int indentLevel)
{
    const std::string indent(static_cast<std::size_t>(4 * indentLevel), ' ');
    if (e.isDict())
    {
        os << indent << e.keyword << '\n' << indent << "{\n";
        e.dict->write(os, indentLevel + 1);
        os << indent << "}\n";
        return;
    }
    os << indent << e.keyword;
    if (!e.value.empty()) os << ' ' << tokensText(e.value);
    os << ";\n";
}

} // namespace

void Dictionary::write(std::ostream& os, int indentLevel) const
{
    for (const Entry& e : entries_) writeEntry(os, e, indentLevel);
}

std::string Dictionary::str() const
{
    std::ostringstream os;
    write(os);
    return os.str();
}

bool Dictionary::operator==(const Dictionary& other) const
{
    if (entries_.size() != other.entries_.size()) return false;
    for (std::size_t i = 0; i < entries_.size(); ++i)
    {
        const Entry& a = entries_[i];
        const Entry& b = other.entries_[i];
        if (a.keyword != b.keyword || a.isDict() != b.isDict()) return false;
        if (a.isDict())
        {
            if (*a.dict != *b.dict) return false;
            continue;
        }
        if (a.value.size() != b.value.size()) return false;
        for (std::size_t k = 0; k < a.value.size(); ++k)
            if (a.value[k].kind != b.value[k].kind || a.value[k].text != b.value[k].text) return false;
    }
    return true;
}

namespace
{

// A line of the banner box: "|" + text padded (or cut) to the box width + "|".
std::string bannerLine(const std::string& text)
{
    constexpr std::size_t width = 77;
    std::string inner = text.substr(0, width);
    inner.resize(width, ' ');
    return "|" + inner + "|\n";
}

} // namespace

void writeFoamFileHeader(std::ostream& os, const FoamFileHeader& header)
{
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
       << bannerLine("    __________")
       << bannerLine("   |    .~~~~.|    sloshSPH: SPH for violent sloshing")
       << bannerLine("   |~~~'  ~~  |    Version:  " + std::string(SLOSHSPH_BUILD))
       << bannerLine("   |__________|    Smoothed particle hydrodynamics in OpenFOAM's file format")
       << "\\*---------------------------------------------------------------------------*/\n"
       << "FoamFile\n{\n"
       << "    version     2.0;\n"
       << "    format      " << header.format << ";\n"
       << "    class       " << header.className << ";\n";
    if (!header.location.empty()) os << "    location    " << quoted(header.location) << ";\n";
    os << "    object      " << header.object << ";\n";
    if (!header.arch.empty()) os << "    arch        " << quoted(header.arch) << ";\n";
    os << "}\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

void writeFoamFileFooter(std::ostream& os)
{
    os << "// ************************************************************************* //\n";
}

void writeDictionaryFile(const fs::path& file, const Dictionary& dict, const FoamFileHeader& header)
{
    std::ostringstream text;
    writeFoamFileHeader(text, header);
    for (const Entry& e : dict.entries())
        if (e.keyword != "FoamFile") writeEntry(text, e, 0);  // the header above replaces it
    text << '\n';
    writeFoamFileFooter(text);

    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    const fs::path temporary = file.string() + ".tmp." + std::to_string(::getpid());
    try
    {
        writeFileDurably(temporary, text.str());  // on the disk before the rename publishes it
    }
    catch (const IOError&)
    {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw;
    }
    std::error_code ec;
    fs::rename(temporary, file, ec);
    if (ec)
    {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw IOError(file.string(), 0, "", "cannot rename " + temporary.string() + " into place: " + ec.message());
    }
}

// --------------------------------------------------------------------------- nearest keyword

namespace
{

std::size_t levenshtein(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

} // namespace

std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates)
{
    // A typo changes a few letters; beyond a third of the word it is a different word.
    const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
    std::string best;
    std::size_t bestDistance = limit + 1;
    for (const std::string& candidate : candidates)
    {
        const std::size_t d = levenshtein(word, candidate);
        if (d < bestDistance)
        {
            bestDistance = d;
            best = candidate;
        }
    }
    return best;
}

} // namespace sph
