// Dictionary parser and writer: syntax, macros, includes, directives, merging, known-keyword checks,
// error messages (file, line, keyword, what was expected), byte spans and write/read round trips.
#include "dictionary.H"

#include <gtest/gtest.h>

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using sph::Dictionary;
using sph::IOError;
using sph::Token;

namespace
{

// A fresh folder per test under the system temporary directory, removed afterwards.
class DictionaryFiles : public ::testing::Test
{
protected:
    fs::path dir_;

    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("sloshSPH-testDictionary-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text) const
    {
        const fs::path file = dir_ / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }
};

// Runs `f`, which must throw an IOError, and returns that error.
template<class F>
IOError ioErrorOf(F&& f)
{
    try
    {
        f();
    }
    catch (const IOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "expected an IOError";
    return IOError("", 0, "", "");
}

IOError parseError(const std::string& text) { return ioErrorOf([&] { Dictionary::parse(text, "test.dict"); }); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const char* controlDictText = R"(/*--------------------------------*- C++ -*----------------------------------*\
|  some banner, with a } and a ; that must be ignored                          |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      controlDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

application     sphFoam;   // trailing comment
startTime       0;
endTime         2.5e-1;
deltaT          -1E-4;
writeInterval   100;
title           "tank \"A\" test";
gravity         (0 0 -9.81);
points          ((0 0 0) (1 1 1));
fields          ( rho  U p );

tank
{
    /* a block comment
       over two lines { ( ; */
    min (0 0 0);
    max (1 0.5 0.6);
    wall
    {
        type slip;
    }
}

// ************************************************************************* //
)";

} // namespace

// ------------------------------------------------------------------------------- good input

TEST(Dictionary, ReadsBannerHeaderEntriesAndNestedDictionaries)
{
    const Dictionary d = Dictionary::parse(controlDictText, "controlDict");
    ASSERT_TRUE(d.isDict("FoamFile"));
    const Dictionary& header = d.subDict("FoamFile");
    EXPECT_EQ(header.getScalar("version"), 2.0);
    EXPECT_EQ(header.getWord("format"), "ascii");
    EXPECT_EQ(header.getWord("class"), "dictionary");
    EXPECT_EQ(header.getWord("location"), "system");
    EXPECT_EQ(header.getWord("object"), "controlDict");

    const std::vector<std::string> expectedKeys{"application", "startTime", "endTime", "deltaT", "writeInterval",
                                                "title", "gravity", "points", "fields", "tank"};
    EXPECT_EQ(d.keys(), expectedKeys);  // file order, FoamFile excluded
    EXPECT_EQ(d.getWord("application"), "sphFoam");
    EXPECT_EQ(d.getLabel("startTime"), 0);
    EXPECT_EQ(d.getScalar("endTime"), 0.25);
    EXPECT_EQ(d.getScalar("deltaT"), -1e-4);
    EXPECT_EQ(d.getLabel("writeInterval"), 100);
    EXPECT_EQ(d.getWord("title"), "tank \"A\" test");
    EXPECT_EQ(d.getVector("gravity"), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(d.getWordList("fields"), (std::vector<std::string>{"rho", "U", "p"}));

    const auto& points = d.entry("points").value;
    std::string texts;
    for (const Token& t : points) texts += t.text + " ";
    EXPECT_EQ(texts, "( ( 0 0 0 ) ( 1 1 1 ) ) ");

    const Dictionary& tank = d.subDict("tank");
    EXPECT_EQ(tank.name(), "tank");
    EXPECT_EQ(tank.getVector("max"), (std::array<double, 3>{1, 0.5, 0.6}));
    EXPECT_EQ(tank.subDict("wall").name(), "tank/wall");
    EXPECT_EQ(tank.subDict("wall").getWord("type"), "slip");
    EXPECT_EQ(d.entry("tank").line, 24);
    EXPECT_EQ(tank.entry("max").line, 29);
}

TEST(Dictionary, ReadsNumbersOfEveryForm)
{
    const Dictionary d = Dictionary::parse("a 42; b -3.5; c 1e-5; d -2.5E+3; e .5; f +7; g -.25; h 007;");
    EXPECT_EQ(d.getLabel("a"), 42);
    EXPECT_EQ(d.getScalar("b"), -3.5);
    EXPECT_EQ(d.getScalar("c"), 1e-5);
    EXPECT_EQ(d.getScalar("d"), -2500);
    EXPECT_EQ(d.getScalar("e"), 0.5);
    EXPECT_EQ(d.getLabel("f"), 7);
    EXPECT_EQ(d.getScalar("g"), -0.25);
    EXPECT_EQ(d.getLabel("h"), 7);
    EXPECT_TRUE(d.entry("a").value[0].isInteger);
    EXPECT_FALSE(d.entry("c").value[0].isInteger);
    EXPECT_EQ(d.entry("c").value[0].kind, Token::Kind::number);
    EXPECT_EQ(d.getScalar("a"), 42.0);  // a label is also a scalar
}

TEST(Dictionary, TellsWordsFromNumbers)
{
    const Dictionary d = Dictionary::parse("a 2D; b 1-2; c -x; div(phi,U) Gauss linear; e 3(1 2 3);");
    EXPECT_EQ(d.entry("a").value[0].kind, Token::Kind::word);
    EXPECT_EQ(d.entry("b").value[0].kind, Token::Kind::word);
    EXPECT_EQ(d.entry("c").value[0].text, "-x");
    ASSERT_TRUE(d.found("div(phi,U)"));  // parentheses inside a word belong to it, as in OpenFOAM
    EXPECT_EQ(d.entry("div(phi,U)").value.size(), 2u);
    EXPECT_EQ(d.entry("e").value[0].kind, Token::Kind::number);  // "3(" is a count, then a list
    EXPECT_EQ(d.getScalarList("e"), (std::vector<double>{1, 2, 3}));
}

TEST(Dictionary, IgnoresCommentsEverywhere)
{
    const Dictionary d = Dictionary::parse(
        "a /* inline */ 1; // a comment with ; and }\n"
        "v (1 /* two\n */ 2 3);\n"
        "/* before a dict */ s { /**/ x 1; // }\n }\n"
        "url \"http://not/a/comment\";\n");
    EXPECT_EQ(d.getLabel("a"), 1);
    EXPECT_EQ(d.getVector("v"), (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(d.subDict("s").getLabel("x"), 1);
    EXPECT_EQ(d.getWord("url"), "http://not/a/comment");
    EXPECT_EQ(d.keys().size(), 4u);
}

TEST(Dictionary, ReadsListsInTheirOpenFOAMForms)
{
    const Dictionary d = Dictionary::parse(
        "a (1 2.5 -3); b 3(4 5 6); c 4{0.5}; d (); w (x \"y z\" w2); v2 (1 2); mixed (a (1 2) { type wall; });");
    EXPECT_EQ(d.getScalarList("a"), (std::vector<double>{1, 2.5, -3}));
    EXPECT_EQ(d.getScalarList("b"), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(d.getScalarList("c"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
    EXPECT_TRUE(d.getScalarList("d").empty());
    EXPECT_EQ(d.getWordList("w"), (std::vector<std::string>{"x", "y z", "w2"}));
    EXPECT_EQ(d.getVector("v2"), (std::array<double, 3>{1, 2, 0}));  // 2D vectors: z = 0
    EXPECT_EQ(d.entry("mixed").value.size(), 12u);  // lists may hold dictionaries (blockMesh style)
}

TEST(Dictionary, ReadsSwitches)
{
    const Dictionary d = Dictionary::parse("a yes; b off; c true; d 0; e on; f no; g 1; h false;");
    EXPECT_TRUE(d.getBool("a"));
    EXPECT_FALSE(d.getBool("b"));
    EXPECT_TRUE(d.getBool("c"));
    EXPECT_FALSE(d.getBool("d"));
    EXPECT_TRUE(d.getBool("e"));
    EXPECT_FALSE(d.getBool("f"));
    EXPECT_TRUE(d.getBool("g"));
    EXPECT_FALSE(d.getBool("h"));
    EXPECT_TRUE(d.getBoolOr("missing", true));
}

TEST(Dictionary, FallbacksApplyOnlyWhenAbsent)
{
    const Dictionary d = Dictionary::parse("a 1.5; w word; v (1 2 3); n 4;");
    EXPECT_EQ(d.getScalarOr("a", 7), 1.5);
    EXPECT_EQ(d.getScalarOr("b", 7), 7);
    EXPECT_EQ(d.getLabelOr("n", 9), 4);
    EXPECT_EQ(d.getLabelOr("m", 9), 9);
    EXPECT_EQ(d.getWordOr("w", "x"), "word");
    EXPECT_EQ(d.getWordOr("y", "x"), "x");
    EXPECT_EQ(d.getVectorOr("v", {0, 0, 0}), (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(d.getVectorOr("u", {7, 8, 9}), (std::array<double, 3>{7, 8, 9}));
    // A present but malformed value is an error, never silently replaced by the fallback.
    EXPECT_THROW(d.getScalarOr("w", 1), IOError);
}

TEST(Dictionary, QuotedKeywordsArePatterns)
{
    const Dictionary d = Dictionary::parse("boundaryField { \".*\" { type slip; } inlet { type fixed; } }");
    const Dictionary& b = d.subDict("boundaryField");
    EXPECT_EQ(b.subDict("inlet").getWord("type"), "fixed");  // an exact keyword wins over a pattern
    EXPECT_EQ(b.subDict("leftWall").getWord("type"), "slip");
    EXPECT_FALSE(d.found("leftWall"));
}

// ------------------------------------------------------------------------------------- macros

TEST(Dictionary, SubstitutesValueMacros)
{
    const Dictionary d = Dictionary::parse("a 1.5;\nx 2;\nb $a;\nv (1 $x 3);\nl ($x $x);\n");
    EXPECT_EQ(d.getScalar("b"), 1.5);
    EXPECT_EQ(d.getVector("v"), (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(d.getScalarList("l"), (std::vector<double>{2, 2}));
    const Token& substituted = d.entry("b").value.at(0);
    EXPECT_EQ(substituted.begin, -1);  // it came from elsewhere
    EXPECT_EQ(substituted.line, 3);    // reported where it was used
}

TEST(Dictionary, MacroCopiesAndMergesDictionaries)
{
    const Dictionary d = Dictionary::parse(
        "base { x 0; y 2; }\n"
        "copy $base;\n"
        "derived { $base; x 1; z 3; }\n");
    const Dictionary& copy = d.subDict("copy");
    EXPECT_EQ(copy.name(), "copy");
    EXPECT_EQ(copy.getLabel("x"), 0);
    EXPECT_EQ(copy, d.subDict("base"));
    const Dictionary& derived = d.subDict("derived");
    EXPECT_EQ(derived.keys(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(derived.getLabel("x"), 1);  // the later entry overrides the merged one
    EXPECT_EQ(derived.getLabel("y"), 2);
    EXPECT_EQ(derived.entry("y").entryBegin, -1);  // merged from the macro, not written here
}

TEST(Dictionary, ResolvesScopedMacros)
{
    const Dictionary d = Dictionary::parse(
        "x 1;\n"
        "y 7;\n"
        "a { b 2; c { d 3; } }\n"
        "outer\n"
        "{\n"
        "    x 10;\n"
        "    inner\n"
        "    {\n"
        "        x 100;\n"
        "        own $x;\n"          // this scope
        "        parent $../x;\n"    // enclosing scope
        "        grand $../../x;\n"  // two up
        "        top $/x;\n"         // top level
        "        sub $a/b;\n"        // sub-entry
        "        deep ${a/c/d};\n"   // braces form
        "        up $y;\n"           // not here: found in an enclosing scope
        "    }\n"
        "}\n");
    const Dictionary& inner = d.subDict("outer").subDict("inner");
    EXPECT_EQ(inner.getLabel("own"), 100);
    EXPECT_EQ(inner.getLabel("parent"), 10);
    EXPECT_EQ(inner.getLabel("grand"), 1);
    EXPECT_EQ(inner.getLabel("top"), 1);
    EXPECT_EQ(inner.getLabel("sub"), 2);
    EXPECT_EQ(inner.getLabel("deep"), 3);
    EXPECT_EQ(inner.getLabel("up"), 7);
}

TEST(Dictionary, MacrosSeeOnlyEarlierEntries)
{
    const IOError e = parseError("outer { inner { up $later; } }\nlater 5;\n");
    EXPECT_TRUE(contains(e.message(), "undefined macro '$later'")) << e.what();
    EXPECT_EQ(e.file(), "test.dict");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.keyword(), "outer/inner/up");
}

TEST(Dictionary, RejectsMisusedMacros)
{
    // A dictionary macro after a value outside brackets (inside a list it is an element: see
    // DictionaryMacroInsideAListElement).
    const IOError inList = parseError("a { x 1; }\nb 1 $a;\n");
    EXPECT_TRUE(contains(inList.message(), "names a sub-dictionary")) << inList.what();
    EXPECT_EQ(inList.line(), 2);
    const IOError valueAsKeyword = parseError("a 1;\nd { $a; }\n");
    EXPECT_TRUE(contains(valueAsKeyword.message(), "must name a sub-dictionary")) << valueAsKeyword.what();
    EXPECT_EQ(valueAsKeyword.line(), 2);
    const IOError noParent = parseError("a $../x;\n");
    EXPECT_TRUE(contains(noParent.message(), "undefined macro '$../x'")) << noParent.what();
}

// --------------------------------------------------------------------------------- includes

TEST_F(DictionaryFiles, IncludesRelativeToTheIncludingFile)
{
    write("sub/inner.dict", "c 3;\n#include \"deeper.dict\"\n");  // relative to sub/
    write("sub/deeper.dict", "FoamFile { object deeper; }\nd 4;\n");
    write("values.dict", "b 2;\n");
    const fs::path main = write("main.dict",
                                "a 1;\n"
                                "#include \"values.dict\"\n"
                                "tank\n{\n    #include \"sub/inner.dict\"\n}\n"
                                "e $b;\n");
    const Dictionary d = Dictionary::read(main);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "tank", "e"}));
    EXPECT_EQ(d.getLabel("b"), 2);
    EXPECT_EQ(d.getLabel("e"), 2);  // macros see included entries
    const Dictionary& tank = d.subDict("tank");
    EXPECT_EQ(tank.getLabel("c"), 3);
    EXPECT_EQ(tank.getLabel("d"), 4);
    EXPECT_FALSE(tank.found("FoamFile"));  // an included file's header is not an entry
    // Included entries remember their file but have no byte spans in main.dict.
    EXPECT_EQ(fs::path(d.entry("b").file).filename(), "values.dict");
    EXPECT_EQ(d.entry("b").line, 1);
    EXPECT_EQ(d.entry("b").entryBegin, -1);
    EXPECT_EQ(d.entry("b").value[0].begin, -1);
    EXPECT_NE(d.entry("a").entryBegin, -1);
}

TEST_F(DictionaryFiles, IncludeIfPresentSkipsMissingFiles)
{
    write("there.dict", "b 2;\n");
    const fs::path main = write("main.dict", "#includeIfPresent \"absent.dict\"\n#includeIfPresent \"there.dict\"\na 1;\n");
    const Dictionary d = Dictionary::read(main);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"b", "a"}));
}

TEST_F(DictionaryFiles, IncludeEtcReadsFromTheEtcFolder)
{
    const char* previous = std::getenv("SLOSHSPH_ETC");
    const std::string saved = previous ? previous : "";
    write("etc/caseDicts/setConstraintTypes", "wall { type slip; }\n");
    ASSERT_EQ(::setenv("SLOSHSPH_ETC", (dir_ / "etc").c_str(), 1), 0);
    EXPECT_EQ(Dictionary::etcDir(), dir_ / "etc");
    const fs::path main = write("main.dict", "patches\n{\n    #includeEtc \"caseDicts/setConstraintTypes\"\n}\n");
    const Dictionary d = Dictionary::read(main);
    EXPECT_EQ(d.subDict("patches").subDict("wall").getWord("type"), "slip");
    const IOError e = ioErrorOf([&] { Dictionary::parse("#includeEtc \"caseDicts/none\"\n", "main.dict"); });
    EXPECT_TRUE(contains(e.message(), "caseDicts/none")) << e.what();
    EXPECT_EQ(e.line(), 1);
    if (previous)
        ::setenv("SLOSHSPH_ETC", saved.c_str(), 1);
    else
        ::unsetenv("SLOSHSPH_ETC");
}

TEST_F(DictionaryFiles, MissingIncludeNamesTheLineOfTheInclude)
{
    const fs::path main = write("main.dict", "a 1;\n\n#include \"nowhere.dict\"\n");
    const IOError e = ioErrorOf([&] { Dictionary::read(main); });
    EXPECT_EQ(e.file(), main.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.keyword(), "#include");
    EXPECT_TRUE(contains(e.message(), "nowhere.dict")) << e.what();
}

TEST_F(DictionaryFiles, IncludeLoopIsAnErrorNamingTheChain)
{
    write("b.dict", "y 2;\n#include \"a.dict\"\n");
    const fs::path a = write("a.dict", "x 1;\n#include \"b.dict\"\n");
    const IOError e = ioErrorOf([&] { Dictionary::read(a); });
    EXPECT_TRUE(contains(e.message(), "#include loop")) << e.what();
    EXPECT_TRUE(contains(e.message(), "a.dict -> ")) << e.what();
    EXPECT_TRUE(contains(e.message(), "b.dict -> ")) << e.what();
    EXPECT_EQ(fs::path(e.file()).filename(), "b.dict");  // detected at b.dict's #include
    EXPECT_EQ(e.line(), 2);

    const fs::path self = write("self.dict", "#include \"self.dict\"\n");
    const IOError selfError = ioErrorOf([&] { Dictionary::read(self); });
    EXPECT_TRUE(contains(selfError.message(), "#include loop")) << selfError.what();
}

TEST_F(DictionaryFiles, SameFileTwiceIsNotALoop)
{
    write("v.dict", "x 1;\n");
    const fs::path main = write("main.dict", "a { #include \"v.dict\" }\nb { #include \"v.dict\" }\n");
    const Dictionary d = Dictionary::read(main);
    EXPECT_EQ(d.subDict("a").getLabel("x"), 1);
    EXPECT_EQ(d.subDict("b").getLabel("x"), 1);
}

TEST_F(DictionaryFiles, ReadNamesAMissingFile)
{
    const IOError e = ioErrorOf([&] { Dictionary::read(dir_ / "absent"); });
    EXPECT_TRUE(contains(e.file(), "absent")) << e.what();
}

// ------------------------------------------------------------------------ #remove and merging

TEST(Dictionary, RemoveDirectiveDeletesEarlierEntries)
{
    const Dictionary d = Dictionary::parse(
        "a 1; b 2; c 3; d 4;\n"
        "#remove b\n"
        "#remove (a c)\n"
        "#remove notThere\n"
        "s { x 1; y 2; #remove x }\n"
        "c 5;\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"d", "s", "c"}));
    EXPECT_EQ(d.getLabel("c"), 5);
    EXPECT_EQ(d.subDict("s").keys(), (std::vector<std::string>{"y"}));
}

TEST(Dictionary, LaterEntriesOverrideAndDictionariesMerge)
{
    const Dictionary d = Dictionary::parse(
        "a 1;\nb 2;\na 3;\n"
        "s { x 1; y 2; n { p 1; } }\n"
        "s { y 3; z 4; n { q 2; } }\n"
        "t { x 1; }\nt 5;\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "s", "t"}));  // overrides keep the position
    EXPECT_EQ(d.getLabel("a"), 3);
    EXPECT_EQ(d.entry("a").line, 3);
    const Dictionary& s = d.subDict("s");
    EXPECT_EQ(s.keys(), (std::vector<std::string>{"x", "y", "n", "z"}));
    EXPECT_EQ(s.getLabel("x"), 1);
    EXPECT_EQ(s.getLabel("y"), 3);
    EXPECT_EQ(s.getLabel("z"), 4);
    EXPECT_EQ(s.subDict("n").keys(), (std::vector<std::string>{"p", "q"}));
    EXPECT_FALSE(d.isDict("t"));
    EXPECT_EQ(d.getLabel("t"), 5);
}

// ---------------------------------------------------------------------------- known keywords

TEST(Dictionary, UnknownKeywordSuggestsTheNearestKnownOne)
{
    const Dictionary d = Dictionary::parse("FoamFile { version 2.0; }\nstartTime 0;\nendTimee 1;\n", "controlDict");
    EXPECT_EQ(d.getScalarOr("endTime", 10), 10);  // the misspelling hides it: falls back...
    d.getScalar("startTime");
    const IOError e = ioErrorOf([&] { d.checkUnknownKeywords(); });  // ...but is then reported
    EXPECT_EQ(e.message(), "unknown keyword 'endTimee'; did you mean 'endTime'?");
    EXPECT_EQ(e.file(), "controlDict");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.keyword(), "endTimee");
}

TEST(Dictionary, UnknownKeywordCheckRecursesIntoKnownDictionaries)
{
    const Dictionary d = Dictionary::parse("solver\n{\n    tolerance 1;\n    maxIterr 2;\n}\nhelper 3;\nuse $helper;\n");
    d.subDict("solver").getScalar("tolerance");
    d.subDict("solver").getLabelOr("maxIter", 100);
    d.getLabel("use");
    const IOError e = ioErrorOf([&] { d.checkUnknownKeywords(); });
    EXPECT_EQ(e.keyword(), "solver/maxIterr");
    EXPECT_EQ(e.line(), 4);
    EXPECT_TRUE(contains(e.message(), "did you mean 'maxIter'?")) << e.what();

    d.subDict("solver").markKnown("maxIterr");
    EXPECT_NO_THROW(d.checkUnknownKeywords());  // helper is used by a macro, so it is not unknown
}

TEST(Dictionary, SubDictionaryNeverLookedUpIsUnknown)
{
    const Dictionary d = Dictionary::parse("a 1;\nunusedBlock { x 1; }\n");
    d.getLabel("a");
    const IOError e = ioErrorOf([&] { d.checkUnknownKeywords(); });
    EXPECT_EQ(e.keyword(), "unusedBlock");
    EXPECT_TRUE(contains(e.message(), "unknown keyword 'unusedBlock'")) << e.what();
    EXPECT_FALSE(contains(e.message(), "did you mean")) << e.what();  // 'a' is not near
}

TEST(Dictionary, NearestWordUsesALengthDependentLimit)
{
    const std::vector<std::string> words{"writeInterval", "endTime", "deltaT"};
    EXPECT_EQ(sph::nearestWord("endTimee", words), "endTime");
    EXPECT_EQ(sph::nearestWord("delta", words), "deltaT");
    EXPECT_EQ(sph::nearestWord("xyz", words), "");
    EXPECT_EQ(sph::nearestWord("wrteIntervl", words), "writeInterval");  // 2 edits
    // 13 letters allow 13/3 = 4 edits: 4 is near, 5 is not.
    EXPECT_EQ(sph::nearestWord("wXXXXInterval", {"writeInterval"}), "writeInterval");
    EXPECT_EQ(sph::nearestWord("XXXXXInterval", {"writeInterval"}), "");
    EXPECT_EQ(sph::nearestWord("ab", {"cd"}), "cd");  // short words still allow 2 edits
}

TEST(Dictionary, InvalidTypeListsTheValidOnes)
{
    const Dictionary d = Dictionary::parse("\ntype foo;\nkernel wendlandC2;\n", "sphDict");
    const IOError e = ioErrorOf([&] { d.getWordFrom("type", {"a", "b", "c"}); });
    EXPECT_EQ(e.message(), "unknown type 'foo' for keyword 'type'. Valid types are: (a b c)");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), "sphDict");
    EXPECT_EQ(d.getWordFrom("kernel", {"cubicSpline", "wendlandC2"}), "wendlandC2");
    EXPECT_EQ(d.getWordFromOr("absent", {"x", "y"}, "y"), "y");
    EXPECT_THROW(d.getWordFromOr("type", {"x", "y"}, "y"), IOError);
    const IOError near = ioErrorOf([&] { d.getWordFrom("kernel", {"cubicSpline", "wendlandC4"}); });
    EXPECT_TRUE(contains(near.message(), "Did you mean 'wendlandC4'?")) << near.what();
}

// --------------------------------------------------------------------------- structural errors

TEST(Dictionary, TruncatedFilesAreErrorsAtTheLineOfTheEnd)
{
    const IOError insideDict = parseError("a 1;\ntank\n{\n    b 2;\n");
    EXPECT_TRUE(contains(insideDict.message(), "unexpected end of file inside dictionary 'tank' opened at line 3"))
        << insideDict.what();
    EXPECT_EQ(insideDict.line(), 4);
    EXPECT_EQ(insideDict.file(), "test.dict");

    const IOError beforeSemicolon = parseError("a 1;\nb 2\n");
    EXPECT_TRUE(contains(beforeSemicolon.message(), "expected ';' after the value of keyword 'b'")) << beforeSemicolon.what();
    EXPECT_EQ(beforeSemicolon.line(), 2);
    EXPECT_EQ(beforeSemicolon.keyword(), "b");

    const IOError insideList = parseError("a 1;\nv (1 2\n\n");
    EXPECT_TRUE(contains(insideList.message(), "'(' opened at line 2")) << insideList.what();
    EXPECT_EQ(insideList.line(), 3);

    const IOError afterKeyword = parseError("s { x 1; }\nlonely");
    EXPECT_TRUE(contains(afterKeyword.message(), "after keyword 'lonely'")) << afterKeyword.what();
    EXPECT_EQ(afterKeyword.line(), 2);

    const IOError string = parseError("a 1;\nb \"never closed;\n");
    EXPECT_TRUE(contains(string.message(), "unterminated string")) << string.what();
    EXPECT_EQ(string.line(), 2);

    const IOError comment = parseError("a 1;\n/* never closed\nb 2;\n");
    EXPECT_TRUE(contains(comment.message(), "unterminated /* comment")) << comment.what();
    EXPECT_EQ(comment.line(), 2);
}

TEST(Dictionary, UnbalancedBracketsAreErrors)
{
    const IOError extraBrace = parseError("a { b 1; }\n}\n");
    EXPECT_TRUE(contains(extraBrace.message(), "unexpected '}' at the top level")) << extraBrace.what();
    EXPECT_EQ(extraBrace.line(), 2);

    const IOError extraParen = parseError("a 1;\nv (1 2 3));\n");
    EXPECT_TRUE(contains(extraParen.message(), "unbalanced ')'")) << extraParen.what();
    EXPECT_EQ(extraParen.line(), 2);

    const IOError mismatch = parseError("v (1 2];\n");
    EXPECT_TRUE(contains(mismatch.message(), "found ']' where ')' was expected")) << mismatch.what();

    const IOError semicolonInList = parseError("v (1 2;\nw 3;\n");
    EXPECT_TRUE(contains(semicolonInList.message(), "before the '(' opened at line 1 was closed")) << semicolonInList.what();

    const IOError strayOpen = parseError("a 1;\n{ b 2; }\n");
    EXPECT_TRUE(contains(strayOpen.message(), "expected a keyword, found '{'")) << strayOpen.what();
    EXPECT_EQ(strayOpen.line(), 2);
}

TEST(Dictionary, MissingSemicolonIsAnError)
{
    const IOError beforeBrace = parseError("tank\n{\n    max (1 2 3)\n}\n");
    EXPECT_TRUE(contains(beforeBrace.message(), "missing ';' after the value of keyword 'max'")) << beforeBrace.what();
    EXPECT_EQ(beforeBrace.line(), 4);
    EXPECT_EQ(beforeBrace.keyword(), "tank/max");

    const IOError beforeDict = parseError("a 1\nb\n{\n}\n");
    EXPECT_TRUE(contains(beforeDict.message(), "missing ';' after the value of keyword 'a'")) << beforeDict.what();
    EXPECT_EQ(beforeDict.line(), 3);
}

TEST(Dictionary, UnknownDirectiveIsAnError)
{
    const IOError e = parseError("a 1;\n#calc \"1+1\"\n");
    EXPECT_EQ(e.keyword(), "#calc");
    EXPECT_EQ(e.line(), 2);
}

// --------------------------------------------------------------------------- wrong value types

TEST(Dictionary, WrongValueTypesNameTheExpectedForm)
{
    const Dictionary d = Dictionary::parse(
        "s abc;\ntwo 1 2;\nl 1.5;\nw 3;\nv4 (1 2 3 4);\nvw (1 a 3);\nb maybe;\nsub { x 1; }\nlist ((1 2));\n",
        "input.dict");
    const IOError scalar = ioErrorOf([&] { d.getScalar("s"); });
    EXPECT_EQ(scalar.message(), "expected a scalar, found 'abc'");
    EXPECT_EQ(scalar.file(), "input.dict");
    EXPECT_EQ(scalar.line(), 1);
    EXPECT_EQ(scalar.keyword(), "s");
    EXPECT_TRUE(contains(scalar.what(), "input.dict")) << scalar.what();
    EXPECT_TRUE(contains(scalar.what(), "line 1")) << scalar.what();

    EXPECT_TRUE(contains(ioErrorOf([&] { d.getScalar("two"); }).message(), "expected a single scalar"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getLabel("l"); }).message(), "expected a label (an integer), found '1.5'"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getWord("w"); }).message(), "expected a word, found '3'"));
    const IOError vector4 = ioErrorOf([&] { d.getVector("v4"); });
    EXPECT_TRUE(contains(vector4.message(), "with 3 components")) << vector4.what();
    EXPECT_TRUE(contains(vector4.message(), "found 4")) << vector4.what();
    EXPECT_EQ(vector4.line(), 5);
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getVector("vw"); }).message(), "found 'a'"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getVector("s"); }).message(), "expected a vector (x y z)"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getBool("b"); }).message(), "expected a switch"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getScalar("sub"); }).message(), "found a sub-dictionary"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.subDict("s"); }).message(), "expected a sub-dictionary"));
    EXPECT_TRUE(contains(ioErrorOf([&] { d.getScalarList("list"); }).message(), "found '('"));
}

TEST(Dictionary, MissingKeywordSuggestsAPresentOne)
{
    const Dictionary d = Dictionary::parse("tank { maxx (1 1 1); }\n", "geometry");
    const IOError e = ioErrorOf([&] { d.subDict("tank").getVector("max"); });
    EXPECT_TRUE(contains(e.message(), "keyword 'max' is undefined in dictionary 'tank'")) << e.what();
    EXPECT_TRUE(contains(e.message(), "did you mean 'maxx'?")) << e.what();
    EXPECT_EQ(e.keyword(), "tank/max");
    EXPECT_EQ(e.line(), 1);
    EXPECT_THROW(d.entry("absent"), IOError);
}

// ---------------------------------------------------------------------- writer and round trip

TEST(Dictionary, WritesOneEntryPerLineWithFourSpaceIndent)
{
    const Dictionary d = Dictionary::parse(
        "a   1.50 ;\nv ( 1  2 3 ) ;\ns \"hi \\\"there\\\"\";\nflag;\nu 0.1 [ mm ];\nn 3{0};\n"
        "d { x 1e-05; e {} inner { l ( (0 0) (1 1) ); } }\n");
    EXPECT_EQ(d.str(),
              "a 1.50;\n"  // numbers keep their text
              "v (1 2 3);\n"
              "s \"hi \\\"there\\\"\";\n"
              "flag;\n"
              "u 0.1 [mm];\n"
              "n 3{0};\n"
              "d\n{\n    x 1e-05;\n    e\n    {\n    }\n    inner\n    {\n        l ((0 0) (1 1));\n    }\n}\n");
}

TEST(Dictionary, WriteThenReadGivesAnEqualDictionary)
{
    const Dictionary original = Dictionary::parse(controlDictText, "controlDict");
    const Dictionary again = Dictionary::parse(original.str(), "again");
    EXPECT_EQ(again, original);
    EXPECT_EQ(again.str(), original.str());

    Dictionary changed = again;
    changed.subDict("tank").set("max", "(1 0.5 0.7)");
    EXPECT_NE(changed, original);  // equality does look at the values
}

TEST(Dictionary, SetDoubleRoundTripsExactly)
{
    Dictionary d;
    const std::vector<double> values{0.1, 1.0 / 3.0, 1e-300, -2.5e17, 6.02214076e23, 5e-324, 1.0};
    for (std::size_t i = 0; i < values.size(); ++i) d.set("x" + std::to_string(i), values[i]);
    d.set("n", 42L);
    d.set("g", std::array<double, 3>{0, 0, -9.81});
    const Dictionary back = Dictionary::parse(d.str());
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(back.getScalar("x" + std::to_string(i)), values[i]) << i;
    EXPECT_EQ(back.getLabel("n"), 42);
    EXPECT_EQ(back.getVector("g"), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(d.entry("x0").value[0].text, "0.10000000000000001");  // %.17g
    EXPECT_EQ(back, d);
    EXPECT_THROW(d.set("bad", std::nan("")), std::invalid_argument);
}

TEST_F(DictionaryFiles, WriteDictionaryFileWritesHeaderBodyAndFooter)
{
    Dictionary d = Dictionary::parse("FoamFile { object old; }\nvalue 0.25;\nname \"a b\";\ns { x 1; }\n");
    sph::FoamFileHeader header;
    header.object = "time";
    header.location = "0.1/uniform";
    const fs::path file = dir_ / "0.1" / "uniform" / "time";
    sph::writeDictionaryFile(file, d, header);

    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    EXPECT_EQ(s.rfind("/*--------------------------------*- C++ -*----------------------------------*\\\n", 0), 0u);
    EXPECT_TRUE(contains(s, "sloshSPH: SPH for violent sloshing"));
    EXPECT_TRUE(contains(s, "Version:"));
    EXPECT_FALSE(contains(s, "OpenFOAM:"));  // our own banner, not OpenFOAM's
    EXPECT_TRUE(contains(s, "    location    \"0.1/uniform\";\n"));
    EXPECT_FALSE(contains(s, "arch"));  // only for binary files
    EXPECT_TRUE(contains(s, "}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"));
    EXPECT_EQ(s.substr(s.size() - 80), "// ************************************************************************* //\n");
    EXPECT_FALSE(contains(s, "old"));  // the body's own FoamFile is replaced by the header

    const Dictionary back = Dictionary::read(file);
    EXPECT_EQ(back.subDict("FoamFile").getWord("object"), "time");
    EXPECT_EQ(back.subDict("FoamFile").getWord("format"), "ascii");
    EXPECT_EQ(back.subDict("FoamFile").getScalar("version"), 2.0);
    d.remove("FoamFile");
    Dictionary body = back;
    body.remove("FoamFile");
    EXPECT_EQ(body, d);
    for (const auto& e : fs::directory_iterator(file.parent_path()))
        EXPECT_EQ(e.path().filename(), "time") << "temporary file left behind";
}

TEST(Dictionary, HeaderWritesArchForBinaryFiles)
{
    sph::FoamFileHeader header;
    header.format = "binary";
    header.className = "vectorField";
    header.object = "U";
    header.arch = "LSB;label=64;scalar=64";
    std::ostringstream os;
    sph::writeFoamFileHeader(os, header);
    const Dictionary back = Dictionary::parse(os.str());
    const Dictionary& f = back.subDict("FoamFile");
    EXPECT_EQ(f.getWord("arch"), "LSB;label=64;scalar=64");
    EXPECT_EQ(f.getWord("class"), "vectorField");
    EXPECT_FALSE(f.found("location"));
    EXPECT_EQ(f.keys(), (std::vector<std::string>{"version", "format", "class", "object", "arch"}));
}

// ------------------------------------------------------------------------------- byte spans

TEST(Dictionary, ByteSpansLocateEntriesAndValues)
{
    const std::string text = "a 1;\ntank\n{\n    max   (1 2 3) ; // c\n    flag;\n}\nb $a;\n";
    const Dictionary d = Dictionary::parse(text);
    auto span = [&](long begin, long end) {
        return text.substr(static_cast<std::size_t>(begin), static_cast<std::size_t>(end - begin));
    };
    const auto& max = d.subDict("tank").entry("max");
    EXPECT_EQ(span(max.entryBegin, max.entryEnd), "max   (1 2 3) ;");
    EXPECT_EQ(span(max.valueBegin, max.valueEnd), "(1 2 3)");
    EXPECT_EQ(span(max.value[1].begin, max.value[1].end), "1");
    const auto& flag = d.subDict("tank").entry("flag");
    EXPECT_EQ(flag.valueBegin, flag.valueEnd);  // empty value: an empty span at the ';'
    EXPECT_EQ(text[static_cast<std::size_t>(flag.valueBegin)], ';');
    const auto& tank = d.entry("tank");
    EXPECT_EQ(span(tank.entryBegin, tank.entryEnd), "tank\n{\n    max   (1 2 3) ; // c\n    flag;\n}");
    EXPECT_EQ(text[static_cast<std::size_t>(tank.entryEnd - 1)], '}');
    const auto& b = d.entry("b");
    EXPECT_EQ(span(b.valueBegin, b.valueEnd), "$a");  // the written text, so an editor can replace it
    EXPECT_EQ(b.value[0].begin, -1);                  // but the token itself came from elsewhere

    const Dictionary quoted = Dictionary::parse("s \"x y\";");
    EXPECT_EQ(quoted.entry("s").value[0].begin, 2);
    EXPECT_EQ(quoted.entry("s").value[0].end, 7);  // the quotes are part of the token's text
}

// ------------------------------------------------------------------------ copies and editing

TEST(Dictionary, CopiesAreDeep)
{
    const Dictionary original = Dictionary::parse("s { x 1; t { y 2; } }\n");
    Dictionary copy = original;
    copy.subDict("s").subDict("t").set("y", 3L);
    EXPECT_EQ(original.subDict("s").subDict("t").getLabel("y"), 2);
    EXPECT_EQ(copy.subDict("s").subDict("t").getLabel("y"), 3);

    Dictionary::Entry entry = original.entry("s");
    entry.dict->set("x", 5L);
    EXPECT_EQ(original.subDict("s").getLabel("x"), 1);
    Dictionary assigned;
    assigned = original;
    EXPECT_EQ(assigned, original);
    Dictionary moved = std::move(copy);
    EXPECT_EQ(moved.subDict("s").subDict("t").getLabel("y"), 3);
}

TEST(Dictionary, SetAndRemoveEditEntries)
{
    Dictionary d = Dictionary::parse("a 1;\nb 2;\n", "edit.dict");
    d.set("a", "(1 2 3)");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b"}));  // replaced in place
    EXPECT_EQ(d.getVector("a"), (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(d.entry("a").entryBegin, -1);  // no longer the file's text
    d.set("c", "0.1 [mm]");
    EXPECT_DOUBLE_EQ(d.getScalar("c"), 1e-4);  // 0.1 * 1e-3 rounds: within a few ulp of 1e-4
    d.set("s", "{ x 1; }");
    EXPECT_EQ(d.subDict("s").getLabel("x"), 1);
    EXPECT_THROW(d.set("bad", "(1 2"), IOError);
    EXPECT_THROW(d.set("bad", "1; extra 2"), IOError);

    Dictionary& tank = d.setDict("tank");
    tank.set("max", std::array<double, 3>{1, 1, 1});
    EXPECT_EQ(&d.setDict("tank"), &d.subDict("tank"));  // an existing one is returned
    EXPECT_EQ(d.subDict("tank").name(), "tank");
    d.setDict("copy", d.subDict("tank"));
    EXPECT_EQ(d.subDict("copy").name(), "copy");
    EXPECT_EQ(d.lookupScoped("copy/max")->value.size(), 5u);
    EXPECT_EQ(d.lookupScoped("copy/none"), nullptr);
    EXPECT_EQ(d.lookupScoped("a/x"), nullptr);

    EXPECT_TRUE(d.remove("b"));
    EXPECT_FALSE(d.remove("b"));
    EXPECT_FALSE(d.found("b"));
}

// ------------------------------------------------------------------- pathological input (issue 10)

// Nesting some 7000 deep overflowed the stack of the recursive parser: now an error at the line of
// the first level too many.
TEST(Dictionary, DeepNestingIsAnErrorNotACrash)
{
    auto nestedDicts = [](int depth) {
        std::string text;
        for (int i = 0; i < depth; ++i) text += "a\n{\n";
        text += "x 1;\n";
        for (int i = 0; i < depth; ++i) text += "}\n";
        return text;
    };
    EXPECT_NO_THROW(Dictionary::parse(nestedDicts(256), "test.dict"));  // the limit itself reads
    for (int depth : {257, 7000})
    {
        const IOError e = parseError(nestedDicts(depth));
        EXPECT_EQ(e.file(), "test.dict");
        EXPECT_EQ(e.line(), 2 * 257);  // the '{' of level 257
        EXPECT_TRUE(contains(e.message(), "nested deeper than 256 levels")) << e.what();
        EXPECT_EQ(e.keyword().substr(0, 4), "a/a/");
    }

    // A $macro copy nests a dictionary again: copies must not build what the file could not write.
    auto wrap = [](int depth, const std::string& inner) {
        std::string text;
        for (int i = 0; i < depth; ++i) text += "x\n{\n";
        text += inner;
        for (int i = 0; i < depth; ++i) text += "}\n";
        return text;
    };
    const std::string deepA = "a\n{\n" + wrap(199, "y 1;\n") + "}\n";  // 200 levels
    EXPECT_NO_THROW(Dictionary::parse(deepA + "c $a;\n", "test.dict"));
    for (const char* use : {"k $/a;\n", "$/a;\n"})
    {
        const std::string text = deepA + "b\n{\n" + wrap(199, use) + "}\n";
        const IOError copy = parseError(text);
        EXPECT_EQ(copy.line(), static_cast<int>(1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("$/a")), '\n')));
        EXPECT_TRUE(contains(copy.message(), "expected at most 256 levels")) << copy.what();
    }

    auto nestedList = [](int depth) { return "v\n" + std::string(depth, '(') + "1" + std::string(depth, ')') + ";\n"; };
    EXPECT_NO_THROW(Dictionary::parse(nestedList(256), "test.dict"));
    const IOError e = parseError(nestedList(7000));
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "v");
    EXPECT_TRUE(contains(e.message(), "nested deeper than 256 levels")) << e.what();
}

TEST_F(DictionaryFiles, DeepIncludeChainIsAnError)
{
    // include0 includes include1, ... : 300 distinct files, no loop, but deeper than the limit.
    for (int i = 0; i < 300; ++i)
        write("include" + std::to_string(i), i + 1 < 300 ? "#include \"include" + std::to_string(i + 1) + "\"\n" : "x 1;\n");
    const IOError e = ioErrorOf([&] { Dictionary::read(dir_ / "include0"); });
    EXPECT_TRUE(contains(e.message(), "nested deeper than 256 levels")) << e.what();
    EXPECT_TRUE(contains(e.file(), "include256")) << e.what();
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.keyword(), "#include");
}

// std::regex recurses once per character (more with groups): a 20000-character keyword matched by a
// #remove pattern overflowed the stack.
TEST(Dictionary, RegexAgainstAHugeKeywordIsAnErrorNotACrash)
{
    const std::string huge(20000, 'a');
    const IOError e = parseError("short 1;\n" + huge + " 1;\n#remove \"a.*\"\n");
    EXPECT_EQ(e.file(), "test.dict");
    EXPECT_EQ(e.line(), 3);  // the #remove
    EXPECT_TRUE(contains(e.message(), "too long to match against the regular expression")) << e.what();
    EXPECT_TRUE(contains(e.message(), "(20000) times 1 + the pattern's groups and alternatives (1) to be at most 8192"))
        << e.what();
    EXPECT_TRUE(contains(e.message(), "20000 characters")) << e.what();
    EXPECT_LT(e.message().size(), 400u) << "the keyword is shortened in the message";

    // A pattern entry looked up with a huge keyword (from a $macro) fails the same way, at the pattern.
    const IOError lookup = parseError("\"b.*\" 1;\nc $" + std::string(20000, 'b') + ";\n");
    EXPECT_EQ(lookup.line(), 1);
    EXPECT_TRUE(contains(lookup.message(), "too long to match")) << lookup.what();

    // Nested groups cost more per character: 126 of them overflowed the stack on a 256-character keyword.
    const std::string nested = std::string(126, '(') + "a|b" + std::string(126, ')') + "*";
    const IOError deep = parseError(std::string(256, 'a') + " 1;\n#remove \"" + nested + "\"\n");
    EXPECT_EQ(deep.line(), 2);
    EXPECT_TRUE(contains(deep.message(), "(128) to be at most 8192")) << deep.what();

    // Keywords within the budget still match.
    const Dictionary d = Dictionary::parse(std::string(8192, 'a') + " 1;\ncb 2;\nb 3;\n#remove \"a.*\"\n#remove \"(a|c)b\"\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"b"}));
}

// A required keyword misspelled in the file was reported at the dictionary's first line.
TEST_F(DictionaryFiles, MissingKeywordIsReportedAtTheMisspelledEntry)
{
    const Dictionary d = Dictionary::parse("a 1;\nb 2;\n\nhydrostatc no;\ntank\n{\n    min (0 0 0);\n    maxx (1 1 1);\n}\n",
                                           "blockParticlesDict");
    IOError e = ioErrorOf([&] { d.getBool("hydrostatic"); });
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.file(), "blockParticlesDict");
    EXPECT_EQ(e.keyword(), "hydrostatic");
    EXPECT_TRUE(contains(e.message(), "did you mean 'hydrostatc'?")) << e.what();
    e = ioErrorOf([&] { d.subDict("tank").getVector("max"); });
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.keyword(), "tank/max");
    // Written in an included file: that file and its line.
    write("common", "\n\nendTme 1;\n");
    const fs::path file = write("controlDict", "#include \"common\"\ndeltaT 1;\n");
    const Dictionary c = Dictionary::read(file);
    e = ioErrorOf([&] { c.getScalar("endTime"); });
    EXPECT_EQ(e.file(), (dir_ / "common").string());
    EXPECT_EQ(e.line(), 3);
    // With nothing near, the dictionary's own line as before.
    e = ioErrorOf([&] { d.getScalar("somethingElse"); });
    EXPECT_EQ(e.line(), 1);
}

// ------------------------------------------------------------ OpenFOAM constructs from issue 13

namespace
{

void writeGzipped(const fs::path& file, const std::string& text)
{
    gzFile out = gzopen(file.c_str(), "wb");
    ASSERT_NE(out, nullptr);
    ASSERT_EQ(gzwrite(out, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    ASSERT_EQ(gzclose(out), Z_OK);
}

} // namespace

TEST_F(DictionaryFiles, SincludeIsIncludeIfPresent)
{
    write("there.dict", "b 2;\n");
    const fs::path main = write("main.dict", "#sinclude \"absent.dict\"\n#sinclude \"there.dict\"\na 1;\n");
    const Dictionary d = Dictionary::read(main);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"b", "a"}));
}

TEST_F(DictionaryFiles, CaseTagsInIncludePathsNameTheCaseFolders)
{
    write("tank/system/sampling", "samples 3;\n");
    write("tank/constant/g", "g (0 -9.81 0);\n");
    write("tank/caseSettings", "owner me;\n");
    // An include outside any case (an etc/ file) resolves the tags against the file first read.
    write("etc/functions", "#include \"<system>/sampling\"\n");
    const fs::path controlDict =
        write("tank/system/controlDict",
              "#include \"<constant>/g\"\n#include \"<case>/caseSettings\"\n#include \"" + (dir_ / "etc/functions").string() + "\"\n");
    const Dictionary d = Dictionary::read(controlDict);
    EXPECT_EQ(d.getVector("g")[1], -9.81);
    EXPECT_EQ(d.getWord("owner"), "me");
    EXPECT_EQ(d.getLabel("samples"), 3);
    // From a sub-folder of constant/ as well: the nearest system/ or constant/ above.
    const fs::path deep = write("tank/constant/motion/table", "#include \"<system>/sampling\"\n");
    EXPECT_EQ(Dictionary::read(deep).getLabel("samples"), 3);

    // Outside any case: an error naming the file, the line and what was expected.
    const fs::path loose = write("loose/controlDict", "a 1;\n#include \"<system>/sampling\"\n");
    IOError e = ioErrorOf([&] { Dictionary::read(loose); });
    EXPECT_EQ(e.file(), loose.string());
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "#include");
    EXPECT_TRUE(contains(e.message(), "system/ or constant/")) << e.what();
    const fs::path unknownTag = write("tank/system/other", "#include \"<home>/x\"\n");
    e = ioErrorOf([&] { Dictionary::read(unknownTag); });
    EXPECT_TRUE(contains(e.message(), "<case>, <system> or <constant>")) << e.what();
}

TEST_F(DictionaryFiles, VerbatimBlocksAreOpaqueStrings)
{
    const std::string text = "fo\n{\n    codeWrite\n    #{\n        Info<< \"a; } { // not a comment\";\n    #};\n"
                             "    condition #{ x > 1 #};\n}\nafter 1;\n";
    const Dictionary d = Dictionary::parse(text, "controlDict");
    const Dictionary& fo = d.subDict("fo");
    const auto& code = fo.entry("codeWrite").value;
    ASSERT_EQ(code.size(), 1u);
    EXPECT_TRUE(code[0].verbatim);
    EXPECT_EQ(code[0].text, "\n        Info<< \"a; } { // not a comment\";\n    ");
    EXPECT_EQ(fo.getWord("condition"), " x > 1 ");
    EXPECT_EQ(d.getLabel("after"), 1);
    EXPECT_EQ(d.entry("after").line, 9);  // lines inside the block are counted
    // Written back as a verbatim block.
    EXPECT_TRUE(contains(d.str(), "#{ x > 1 #}")) << d.str();
    EXPECT_EQ(Dictionary::parse(d.str()), d);

    const IOError e = parseError("a 1;\ncode #{\n  int x;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.message(), "'#}'")) << e.what();
}

TEST_F(DictionaryFiles, UndefinedMacroAtKeywordPositionExpandsToNothingWithAWarning)
{
    const fs::path file = write("controlDict", "functions\n{\n    $p;\n    ${_visualization};\n    a 1;\n}\n");
    ::testing::internal::CaptureStderr();
    const Dictionary d = Dictionary::read(file);
    const std::string warnings = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(d.subDict("functions").keys(), (std::vector<std::string>{"a"}));
    EXPECT_TRUE(contains(warnings, "'$p'")) << warnings;
    EXPECT_TRUE(contains(warnings, file.string() + " at line 3")) << warnings;
    EXPECT_TRUE(contains(warnings, "'${_visualization}'")) << warnings;
    EXPECT_TRUE(contains(warnings, file.string() + " at line 4")) << warnings;
    // Inside a value it stays an error.
    const IOError e = parseError("a $p;\n");
    EXPECT_TRUE(contains(e.message(), "undefined macro '$p'")) << e.what();
}

TEST_F(DictionaryFiles, GzippedFilesAreReadTransparently)
{
    writeGzipped(dir_ / "sampling.gz", "sets { probe 1; }\n");
    const fs::path main = write("controlDict", "a 1;\n#include \"sampling\"\n");
    const Dictionary d = Dictionary::read(main);
    EXPECT_EQ(d.subDict("sets").getLabel("probe"), 1);
    // The file itself may be the gzipped one: read("x") finds x.gz, as OpenFOAM does.
    writeGzipped(dir_ / "fvSchemes.gz", "b 2;\n");
    const Dictionary s = Dictionary::read(dir_ / "fvSchemes");
    EXPECT_EQ(s.getLabel("b"), 2);
    EXPECT_EQ(s.file(), (dir_ / "fvSchemes.gz").string());

    // A torn gzip file is an error naming it and the #include line.
    std::string bytes;
    {
        writeGzipped(dir_ / "whole.gz", std::string(10000, 'x') + " 1;\n");
        std::ifstream in(dir_ / "whole.gz", std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    write("torn.gz", bytes.substr(0, bytes.size() / 2));
    const fs::path withTorn = write("withTorn", "\n#include \"torn\"\n");
    const IOError e = ioErrorOf([&] { Dictionary::read(withTorn); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.message(), "torn.gz")) << e.what();
    // Neither: both names in the message.
    const IOError missing = parseError("#include \"nowhere\"\n");
    EXPECT_TRUE(contains(missing.message(), "nowhere.gz")) << missing.what();
}

TEST_F(DictionaryFiles, DotScopedMacrosAsOpenFoamCom)
{
    const Dictionary d = Dictionary::parse("top 3;\n"
                                           "root { path \"/data\"; sub { x 1; } }\n"
                                           "dotted.key 7;\n"
                                           "a\n{\n    b 2;\n    c { d 4; }\n"
                                           "    inner\n    {\n        local 5;\n"
                                           "        y $..b;\n        z ${..c.d};\n        w $...top;\n"
                                           "        v $:root.path;\n        u $root.sub.x;\n        t $.local;\n"
                                           "        k $dotted.key;\n        s $/top;\n    }\n}\n");
    const Dictionary& inner = d.subDict("a").subDict("inner");
    EXPECT_EQ(inner.getLabel("y"), 2);
    EXPECT_EQ(inner.getLabel("z"), 4);
    EXPECT_EQ(inner.getLabel("w"), 3);
    EXPECT_EQ(inner.getWord("v"), "/data");
    EXPECT_EQ(inner.getLabel("u"), 1);
    EXPECT_EQ(inner.getLabel("t"), 5);
    EXPECT_EQ(inner.getLabel("k"), 7);
    EXPECT_EQ(inner.getLabel("s"), 3);  // the '/' scoping alongside

    // $.x looks in this scope only; above the top there is nothing.
    IOError e = parseError("x 1;\na { y $.x; }\n");
    EXPECT_TRUE(contains(e.message(), "undefined macro '$.x'")) << e.what();
    EXPECT_EQ(e.line(), 2);
    e = parseError("a { y $....x; }\n");
    EXPECT_TRUE(contains(e.message(), "undefined macro")) << e.what();
    // A dictionary merged at keyword position with a dot path.
    const Dictionary m = Dictionary::parse("base { p 1; }\ncopy { q 2; $..base; }\n");
    EXPECT_EQ(m.subDict("copy").getLabel("p"), 1);
}

TEST_F(DictionaryFiles, IncludeEtcOfAnOpenFoamFileSaysSloshSphHasItsOwnEtc)
{
    const IOError e = ioErrorOf([&] { Dictionary::parse("\n#includeEtc \"caseDicts/postProcessing/visualization/streamlines.cfg\"\n", "controlDict"); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "#includeEtc");
    EXPECT_TRUE(contains(e.message(), "streamlines.cfg")) << e.what();
    EXPECT_TRUE(contains(e.message(), "sloshSPH has its own etc/")) << e.what();
    EXPECT_TRUE(contains(e.message(), "does not read OpenFOAM's")) << e.what();
}

// OpenFOAM's samplingDebug (squareBend): a dictionary macro where a keyword goes in a dictionary that is
// a list element, without ';', and a dictionary macro as a list element of its own.
TEST_F(DictionaryFiles, DictionaryMacroInsideAListElement)
{
    const Dictionary d = Dictionary::parse("_disk1\n{\n    surfaceType disk;\n    origin (-0.1 -0.05 0);\n"
                                           "    \"(a|b)\" 1;\n    inner { r 2; }\n}\n"
                                           "surfaces\n(\n    disk1\n    {\n        ${_disk1}\n        type distanceSurface;\n    }\n"
                                           "    plain\n    {\n        $_disk1;\n    }\n    $_disk1\n);\n",
                                           "samplingDebug");
    const std::string expected = "(disk1 {surfaceType disk; origin (-0.1 -0.05 0); \"(a|b)\" 1; inner {r 2;} type distanceSurface;} "
                                 "plain {surfaceType disk; origin (-0.1 -0.05 0); \"(a|b)\" 1; inner {r 2;}} "
                                 "{surfaceType disk; origin (-0.1 -0.05 0); \"(a|b)\" 1; inner {r 2;}})";
    // Compared through the writer (its spacing rules are tested elsewhere).
    EXPECT_TRUE(contains(d.str(), "surfaces " + expected + ";")) << d.str();
    // Outside a list a dictionary macro is still only a whole value.
    const IOError e = parseError("a { x 1; }\nb 1 $a;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.message(), "names a sub-dictionary")) << e.what();
    // An undefined macro where a keyword goes in a listed dictionary expands to nothing, as at the top.
    ::testing::internal::CaptureStderr();
    const Dictionary u = Dictionary::parse("l ( x { $nothing; y 1; } );\n");
    const std::string warnings = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(contains(u.str(), "l (x {y 1;});")) << u.str();
    EXPECT_TRUE(contains(warnings, "'$nothing'")) << warnings;
    // The copy counts against the bracket limit (256): d holds 254 levels, copied two brackets deep.
    std::string deep = "d ";
    for (int i = 0; i < 255; ++i) deep += "{ k ";
    deep += "1;";
    for (int i = 0; i < 255; ++i) deep += " }";
    const IOError tooDeep = parseError(deep + "\nl ( ( $d ) );\n");
    EXPECT_TRUE(contains(tooDeep.message(), "levels deep")) << tooDeep.what();
}

// OpenFOAM's ${_disk1} written at keyword position without ';' in a dictionary (not a list).
TEST_F(DictionaryFiles, DictionaryMacroAtKeywordPositionWithoutSemicolon)
{
    const Dictionary d = Dictionary::parse("_plane { type plane; }\nplane1\n{\n    ${_plane}\n    bounds (0 1);\n}\n");
    EXPECT_EQ(d.subDict("plane1").getWord("type"), "plane");
    EXPECT_EQ(d.subDict("plane1").getScalarList("bounds"), (std::vector<double>{0, 1}));
}

// OpenFOAM's lumpedPointMotion/building/steady: ${_${FOAM_EXECUTABLE}} picks the settings of the
// application running; the inner name is an entry, else an environment variable, else nothing.
TEST_F(DictionaryFiles, EnvironmentVariableInsideAMacroName)
{
    const std::string text = "_simpleFoam\n{\n    endTime 500;\n}\n_pimpleFoam\n{\n    endTime 2;\n}\n"
                             "endTime 1;\n${_${FOAM_EXECUTABLE}};\n#remove (_simpleFoam _pimpleFoam)\n";
    ::setenv("FOAM_EXECUTABLE", "simpleFoam", 1);
    EXPECT_EQ(Dictionary::parse(text).getLabel("endTime"), 500);
    ::setenv("FOAM_EXECUTABLE", "pimpleFoam", 1);
    EXPECT_EQ(Dictionary::parse(text).getLabel("endTime"), 2);
    // An entry of the same name comes before the environment.
    EXPECT_EQ(Dictionary::parse("FOAM_EXECUTABLE simpleFoam;\n" + text).getLabel("endTime"), 500);
    ::unsetenv("FOAM_EXECUTABLE");
    // Unset: ${_} is an undefined macro at keyword position, so nothing (with a warning).
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(Dictionary::parse(text).getLabel("endTime"), 1);
    EXPECT_TRUE(contains(::testing::internal::GetCapturedStderr(), "${_${FOAM_EXECUTABLE}}"));
    // Inside a value: $name not in the dictionary is the environment variable, as in OpenFOAM.
    ::setenv("SLOSHSPH_TEST_VALUE", "(1 2)", 1);
    EXPECT_EQ(Dictionary::parse("a $SLOSHSPH_TEST_VALUE;\nb ${SLOSHSPH_TEST_VALUE};\n").getScalarList("b"),
              (std::vector<double>{1, 2}));
    ::unsetenv("SLOSHSPH_TEST_VALUE");
    const IOError e = parseError("\na $SLOSHSPH_TEST_VALUE;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.message(), "no environment variable")) << e.what();
    // The nesting limit holds for variables inside names too.
    std::string nested = "x";
    for (int i = 0; i < 300; ++i) nested = "${" + nested + "}";
    const IOError deep = parseError("a 1;\n" + nested + ";\n");
    EXPECT_TRUE(contains(deep.message(), "nested deeper than 256")) << deep.what();
}

// $FOAM_CASE in an #include file name: the environment variable, else the case directory, which
// OpenFOAM's applications set it to.
TEST_F(DictionaryFiles, FoamCaseInAnIncludeFileName)
{
    write("case/constant/extra", "fromConstant 3;\n");
    const fs::path file = write("case/system/controlDict", "#include \"$FOAM_CASE/constant/extra\"\n"
                                                           "#include \"${FOAM_CASE}/constant/extra\"\n"
                                                           "where $FOAM_CASE;\n");
    ::unsetenv("FOAM_CASE");
    const Dictionary d = Dictionary::read(file);
    EXPECT_EQ(d.getLabel("fromConstant"), 3);
    EXPECT_EQ(fs::path(d.getWord("where")), fs::absolute(dir_ / "case").lexically_normal());
    ::setenv("FOAM_CASE", (dir_ / "elsewhere").c_str(), 1);
    write("elsewhere/constant/extra", "fromConstant 4;\n");
    EXPECT_EQ(Dictionary::read(file).getLabel("fromConstant"), 4);
    ::unsetenv("FOAM_CASE");
    const IOError e = parseError("#include \"$NOT_SET_ANYWHERE/x\"\n");
    EXPECT_TRUE(contains(e.message(), "undefined variable '$NOT_SET_ANYWHERE'")) << e.what();
}

// OpenFOAM's multivariateSelection (fireFoam fvSchemes): a dictionary inside a value, closed by ';'.
TEST_F(DictionaryFiles, DictionaryInsideAValue)
{
    const Dictionary d = Dictionary::parse("divSchemes\n{\n    div(phi,Yi_h) Gauss multivariateSelection\n    {\n"
                                           "        Yi limitedLinear01 1;\n        h limitedLinear 1;\n    };\n    b 1;\n}\n");
    EXPECT_EQ(d.subDict("divSchemes").entry("div(phi,Yi_h)").value.size(), 12u);  // Gauss m... { 4 + 4 tokens }
    EXPECT_EQ(d.subDict("divSchemes").getLabel("b"), 1);
    // Without the ';' the entry ends at the '}', as OpenFOAM reads PDRsetFields' simplePipeCage.
    const Dictionary noSemicolon = Dictionary::parse("div(phi,h) Gauss multivariateSelection\n{\n    h linear;\n}\nb 2;\n");
    EXPECT_EQ(noSemicolon.entry("div(phi,h)").value.size(), 7u);
    EXPECT_EQ(noSemicolon.getLabel("b"), 2);
    // A word on a line of its own before '{' is still a missing ';' before a sub-dictionary.
    const IOError e = parseError("a 1\nb { c 2; }\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.message(), "missing ';' after the value of keyword 'a'")) << e.what();
}

// #includeFunc: the function object file from the case's system/ (OpenFOAM's BenardCells), with
// positional and named arguments; one that only OpenFOAM's etc/ has is refused, saying so.
TEST_F(DictionaryFiles, IncludeFuncReadsTheCasesFunctionFile)
{
    write("case/system/probes", "type probes;\nprobeLocations ((0 0 0));\n");
    write("case/system/streamlines", "streamlines\n{\n    type streamLine;\n}\n");
    const fs::path file = write("case/system/controlDict", "functions\n{\n    #includeFunc probes\n"
                                                           "    #includeFunc probes(U, p, name=pr)\n"
                                                           "    #includeFunc \"streamlines\"\n}\n");
    const Dictionary d = Dictionary::read(file);
    const Dictionary& f = d.subDict("functions");
    EXPECT_EQ(f.subDict("probes").getWord("type"), "probes");
    EXPECT_FALSE(f.subDict("probes").found("fields"));
    const Dictionary& withArguments = f.subDict("probes(U, p, name=pr)");
    EXPECT_EQ(withArguments.getWordList("fields"), (std::vector<std::string>{"U", "p"}));
    EXPECT_EQ(withArguments.getWord("name"), "pr");
    EXPECT_EQ(f.subDict("streamlines").getWord("type"), "streamLine");  // the file's own sub-dictionary
    const fs::path missing = write("case/system/other", "\n#includeFunc MachNo\n");
    const IOError e = ioErrorOf([&] { Dictionary::read(missing); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.message(), "'MachNo'")) << e.what();
    EXPECT_TRUE(contains(e.message(), "does not read OpenFOAM's etc/")) << e.what();
}
