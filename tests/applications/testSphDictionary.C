// sphDictionary, run as a program: printing with includes and macros expanded, -entry/-value,
// -keywords, in-place -set and -remove that keep the rest of the file byte for byte, and errors.
#include "programRunner.H"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

const std::string program = std::string(SLOSHSPH_BIN_DIR) + "/sphDictionary";

const std::string controlDict = R"(/*--------------------------------*- C++ -*----------------------------------*\
|  a banner                                                                   |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

endTime         1;      // seconds
deltaT          1e-4;   /* keep this comment */
numberOfSubdomains 4;

tank
{
    min     (0 0 0);    // lower corner
    max     (1 0.5 0.6);
}

// ************************************************************************* //
)";

using Result = sph::testing::ProgramOutput;

class SphDictionary : public ::testing::Test
{
protected:
    fs::path dir_;

    void SetUp() override
    {
        ASSERT_TRUE(fs::exists(program)) << program << " is not built (cmake --build ... --target sphDictionary)";
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("sloshSPH-testSphDictionary-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text) const
    {
        const fs::path file = dir_ / name;
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

    static std::string read(const fs::path& file) { return sph::testing::readFile(file); }

    // Runs sphDictionary with `arguments` (already quoted for the shell).
    Result run(const std::string& arguments) const
    {
        return sph::testing::runCaptured(program + " " + arguments, dir_);
    }
};

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

} // namespace

TEST_F(SphDictionary, PrintsTheDictionaryWithIncludesAndMacrosExpanded)
{
    write("common", "rho 1000;\n");
    const fs::path file = write("dict", "#include \"common\"\nwater { density $rho; } // gone\n");
    const Result r = run(file.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "rho 1000;\nwater\n{\n    density 1000;\n}\n");
}

TEST_F(SphDictionary, EntryPrintsOneEntryOrItsValue)
{
    const fs::path file = write("controlDict", controlDict);
    Result r = run(file.string() + " -entry tank/max");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "max (1 0.5 0.6);\n");
    r = run(file.string() + " -entry tank/max -value");
    EXPECT_EQ(r.out, "(1 0.5 0.6)\n");
    r = run(file.string() + " -entry numberOfSubdomains -value");  // as RunFunctions' runParallel reads it
    EXPECT_EQ(r.out, "4\n");
    r = run(file.string() + " -entry tank");
    EXPECT_EQ(r.out, "tank\n{\n    min (0 0 0);\n    max (1 0.5 0.6);\n}\n");
    r = run(file.string() + " -entry tank/none");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("tank/none"), std::string::npos) << r.err;
}

TEST_F(SphDictionary, KeywordsListsTopLevelOrSubDictionary)
{
    const fs::path file = write("controlDict", controlDict);
    Result r = run(file.string() + " -keywords");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "endTime\ndeltaT\nnumberOfSubdomains\ntank\n");
    r = run(file.string() + " -entry tank -keywords");
    EXPECT_EQ(r.out, "min\nmax\n");
    r = run(file.string() + " -entry endTime -keywords");
    EXPECT_NE(r.status, 0);
}

TEST_F(SphDictionary, SetChangesOnlyTheValue)
{
    const fs::path file = write("controlDict", controlDict);
    Result r = run(file.string() + " -entry tank/max -set '(2 1 0.8)'");
    EXPECT_EQ(r.status, 0) << r.err;
    std::string expected = replaced(controlDict, "max     (1 0.5 0.6);", "max     (2 1 0.8);");
    EXPECT_EQ(read(file), expected);  // comments, banner, spacing: all as they were

    r = run(file.string() + " -set 'endTime=2.5'");  // the one-argument form
    EXPECT_EQ(r.status, 0) << r.err;
    expected = replaced(expected, "endTime         1;", "endTime         2.5;");
    EXPECT_EQ(read(file), expected);

    r = run(file.string() + " -entry deltaT -set -1e-5");  // a value that starts with '-'
    EXPECT_EQ(r.status, 0) << r.err;
    expected = replaced(expected, "1e-4;", "-1e-5;");
    EXPECT_EQ(read(file), expected);
}

TEST_F(SphDictionary, SetAcceptsAMacroTheFileDefines)
{
    const fs::path file = write("dict", "rho 1000;\nwater { density 998; }\n");
    const Result r = run(file.string() + " -entry water/density -set '$../rho'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read(file), "rho 1000;\nwater { density $../rho; }\n");
    EXPECT_EQ(run(file.string() + " -entry water/density -value").out, "1000\n");
}

TEST_F(SphDictionary, SetAddsAnAbsentKeyword)
{
    const fs::path file = write("controlDict", controlDict);
    Result r = run(file.string() + " -entry tank/height -set 0.3");
    EXPECT_EQ(r.status, 0) << r.err;
    std::string expected = replaced(controlDict, "    max     (1 0.5 0.6);\n}", "    max     (1 0.5 0.6);\n    height 0.3;\n}");
    EXPECT_EQ(read(file), expected);

    r = run(file.string() + " -entry writeInterval -set 100");
    EXPECT_EQ(r.status, 0) << r.err;
    expected = replaced(expected, "}\n\n// *****", "}\n\nwriteInterval 100;\n\n// *****");  // before the footer
    EXPECT_EQ(read(file), expected);

    const fs::path bare = write("bare", "a 1;");
    r = run(bare.string() + " -entry b -set 2");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read(bare), "a 1;\nb 2;\n");
}

TEST_F(SphDictionary, RemoveDeletesTheEntryLine)
{
    const fs::path file = write("controlDict", controlDict);
    Result r = run(file.string() + " -entry tank/min -remove");
    EXPECT_EQ(r.status, 0) << r.err;
    std::string expected = replaced(controlDict, "    min     (0 0 0);    // lower corner\n", "");
    EXPECT_EQ(read(file), expected);  // the line goes, with the comment that describes the entry

    const fs::path shared = write("shared", "a 1; b 2; /* c */ c 3;\n");
    r = run(shared.string() + " -entry b -remove");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read(shared), "a 1; /* c */ c 3;\n");  // other entries on the line stay

    r = run(file.string() + " -entry numberOfSubdomains -remove");
    EXPECT_EQ(r.status, 0) << r.err;
    expected = replaced(expected, "numberOfSubdomains 4;\n", "");
    EXPECT_EQ(read(file), expected);

    const fs::path twice = write("twice", "a 1;\nb 2;\na 3;\n");
    r = run(twice.string() + " -entry a -remove");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read(twice), "b 2;\n");  // both, or the first would come back

    r = run(file.string() + " -entry absent -remove");
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(read(file), expected);
}

TEST_F(SphDictionary, RefusesEditsThatWouldBreakTheFile)
{
    write("common", "rho 1000;\n");
    const std::string text = "#include \"common\"\na 1; // keep\n";
    const fs::path file = write("dict", text);
    Result r = run(file.string() + " -entry a -set '(1 2'");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("FATAL IO ERROR"), std::string::npos) << r.err;
    r = run(file.string() + " -entry rho -set 2");  // written in the included file, not here
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("common"), std::string::npos) << r.err;
    EXPECT_EQ(read(file), text);
    EXPECT_EQ(read(dir_ / "common"), "rho 1000;\n");
}

TEST_F(SphDictionary, BadFileIsAFatalErrorNamingTheFile)
{
    const fs::path file = write("broken", "a 1;\ntank\n{\n    max (1 2 3)\n}\n");
    Result r = run(file.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("\n--> sloshSPH FATAL IO ERROR:\n", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("line 5"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());

    r = run((dir_ / "missing").string());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find((dir_ / "missing").string()), std::string::npos) << r.err;

    r = run(file.string() + " -nonsense");
    EXPECT_NE(r.status, 0);
}

// "-set '1; stopAt nextWrite'" exited 0 and wrote a second stopAt entry into the file.
TEST_F(SphDictionary, SetRefusesAValueThatIsNotOneEntryValue)
{
    const std::string text = "endTime 1;\nstopAt endTime;\nlabel \"x\";\nsub { a 1; }\n";
    const fs::path file = write("controlDict", text);
    const char* bad[] = {"'1; stopAt nextWrite'", "'1;'", "'(1 2'", "'(1 2))'", "'(1 2]'", "'1 2)'", "'\"open'",
                         "'1 // comment'", "'{ a 1; '"};
    for (const char* value : bad)
    {
        const Result r = run(file.string() + " -entry endTime -set " + value);
        EXPECT_NE(r.status, 0) << value;
        EXPECT_NE(r.err.find("FATAL IO ERROR"), std::string::npos) << value << ": " << r.err;
        EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("line 1"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("keyword 'endTime'"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("expected one entry value"), std::string::npos) << r.err;
        EXPECT_EQ(read(file), text) << value;
    }
    Result r = run(file.string() + " -set 'endTime=2; stopAt nextWrite'");  // the one-argument form too
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("holds a ';' outside a quoted string"), std::string::npos) << r.err;
    r = run(file.string() + " -entry writeInterval -set '5; stopAt nextWrite'");  // an entry not yet there
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(read(file), text);

    // A ';' in a quoted string or ending an entry of a sub-dictionary value is part of one value.
    r = run(file.string() + " -entry label -set '\"a; b\"'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(run(file.string() + " -entry label -value").out, "\"a; b\"\n");
    r = run(file.string() + " -entry sub -set '{ a 2; b (1 2); }'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(run(file.string() + " -entry sub/b -value").out, "(1 2)\n");
}
