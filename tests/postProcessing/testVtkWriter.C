// Tests of the VTK output: .vtp files written by writeParticleVtp are read back with VTK's own
// reader and compared value by value; .pvd collections are parsed with VTK's XML parser; and the
// particlesToVTK application is run on small cases.

#include "programRunner.H"
#include "dictionary.H"
#include "timeFolders.H"
#include "vtkParticleWriter.H"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkVariant.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace
{

// A fresh folder per test, removed afterwards.
class TemporaryDirectory
{
public:
    TemporaryDirectory()
    {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path()
              / ("sloshSPH-" + std::string(test->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TemporaryDirectory() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

// Random values (not round numbers) so that an exact comparison proves a bit-exact round trip.
sph::ParticleSet makeParticleSet(const std::string& name, std::size_t count, unsigned seed)
{
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    sph::ParticleSet set(name);
    auto& positions = set.positions();
    auto& velocity = set.vectorField("U");
    auto& density = set.scalarField("rho");
    auto& pressure = set.scalarField("p");
    auto& mass = set.scalarField("m");
    auto& id = set.labelField("id");
    for (std::size_t i = 0; i < count; ++i)
    {
        positions.emplace_back(uniform(random), uniform(random), 1e-3 * uniform(random));
        velocity.emplace_back(uniform(random), uniform(random), uniform(random));
        density.push_back(1000.0 + uniform(random));
        pressure.push_back(1e5 * uniform(random));
        mass.push_back(1e-4 * (1.5 + uniform(random)));
        id.push_back(static_cast<sph::label>(i));
    }
    // Beyond 2^53: lost if labels were ever stored or compared as doubles.
    if (count > 0) id.back() = (sph::label(1) << 53) + 1;
    return set;
}

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& file)
{
    vtkSmartPointer<vtkXMLPolyDataReader> reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0) << file;
    vtkSmartPointer<vtkPolyData> polyData = reader->GetOutput();
    return polyData;
}

// Everything the writer promises, checked against `expected` exactly.
void expectVtpMatches(const fs::path& file, const sph::ParticleSet& expected, double time)
{
    SCOPED_TRACE(file.string());
    ASSERT_TRUE(fs::is_regular_file(file));
    vtkSmartPointer<vtkPolyData> polyData = readVtp(file);
    ASSERT_NE(polyData, nullptr);
    const vtkIdType count = static_cast<vtkIdType>(expected.size());

    ASSERT_EQ(polyData->GetNumberOfPoints(), count);
    vtkDataArray* points = polyData->GetPoints()->GetData();
    EXPECT_EQ(points->GetDataType(), VTK_DOUBLE);
    const auto& positions = expected.positions();
    for (vtkIdType i = 0; i < count; ++i)
    {
        for (int c = 0; c < 3; ++c) ASSERT_EQ(points->GetComponent(i, c), positions[i][c]) << "point " << i;
    }

    EXPECT_EQ(polyData->GetNumberOfVerts(), count);
    EXPECT_EQ(polyData->GetVerts()->GetNumberOfConnectivityIds(), count);
    EXPECT_EQ(polyData->GetNumberOfCells(), count);

    vtkPointData* pointData = polyData->GetPointData();
    const std::size_t expectedArrays =
        expected.scalarFields().size() + expected.vectorFields().size() - 1 + expected.labelFields().size();
    EXPECT_EQ(static_cast<std::size_t>(pointData->GetNumberOfArrays()), expectedArrays);
    EXPECT_EQ(pointData->GetArray("positions"), nullptr) << "positions are the points, not point data";

    for (const auto& [name, values] : expected.scalarFields())
    {
        vtkDataArray* array = pointData->GetArray(name.c_str());
        ASSERT_NE(array, nullptr) << name;
        EXPECT_EQ(array->GetDataType(), VTK_DOUBLE) << name;
        ASSERT_EQ(array->GetNumberOfComponents(), 1) << name;
        ASSERT_EQ(array->GetNumberOfTuples(), count) << name;
        for (vtkIdType i = 0; i < count; ++i) ASSERT_EQ(array->GetComponent(i, 0), values[i]) << name << " " << i;
    }
    for (const auto& [name, values] : expected.vectorFields())
    {
        if (name == "positions") continue;
        vtkDataArray* array = pointData->GetArray(name.c_str());
        ASSERT_NE(array, nullptr) << name;
        EXPECT_EQ(array->GetDataType(), VTK_DOUBLE) << name;
        ASSERT_EQ(array->GetNumberOfComponents(), 3) << name;
        ASSERT_EQ(array->GetNumberOfTuples(), count) << name;
        for (vtkIdType i = 0; i < count; ++i)
        {
            for (int c = 0; c < 3; ++c) ASSERT_EQ(array->GetComponent(i, c), values[i][c]) << name << " " << i;
        }
    }
    for (const auto& [name, values] : expected.labelFields())
    {
        vtkDataArray* array = pointData->GetArray(name.c_str());
        ASSERT_NE(array, nullptr) << name;
        const int type = array->GetDataType();
        EXPECT_TRUE(type == VTK_TYPE_INT64 || type == VTK_ID_TYPE || type == VTK_LONG) << name << ": " << type;
        EXPECT_EQ(array->GetDataTypeSize(), 8) << name << " must be a 64-bit integer array";
        ASSERT_EQ(array->GetNumberOfComponents(), 1) << name;
        ASSERT_EQ(array->GetNumberOfTuples(), count) << name;
        for (vtkIdType i = 0; i < count; ++i)
        {
            // Through vtkVariant, not GetComponent(), which would go through a double.
            ASSERT_EQ(array->GetVariantValue(i).ToLongLong(), static_cast<long long>(values[i])) << name << " " << i;
        }
    }

    vtkDataArray* timeValue = polyData->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(timeValue, nullptr);
    ASSERT_EQ(timeValue->GetNumberOfTuples(), 1);
    EXPECT_EQ(timeValue->GetComponent(0, 0), time);
}

std::string readText(const fs::path& file)
{
    std::ifstream is(file, std::ios::binary);
    std::ostringstream os;
    os << is.rdbuf();
    return os.str();
}

// The XML part of a .vtp: everything before the raw appended block.
std::string xmlHeader(const fs::path& file)
{
    const std::string text = readText(file);
    return text.substr(0, text.find("<AppendedData"));
}

struct CollectionRow
{
    std::string timestep, part, file;
};

// The <DataSet> rows of a .pvd, read with VTK's XML parser (so a malformed file fails here).
std::vector<CollectionRow> readCollection(const fs::path& file)
{
    std::vector<CollectionRow> rows;
    vtkSmartPointer<vtkXMLDataElement> root =
        vtkSmartPointer<vtkXMLDataElement>::Take(vtkXMLUtilities::ReadElementFromFile(file.c_str()));
    EXPECT_NE(root, nullptr) << file << " does not parse";
    if (!root) return rows;
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    EXPECT_NE(collection, nullptr);
    if (!collection) return rows;
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
    {
        vtkXMLDataElement* row = collection->GetNestedElement(i);
        EXPECT_STREQ(row->GetName(), "DataSet");
        auto attribute = [row](const char* name) {
            const char* value = row->GetAttribute(name);
            return value ? std::string(value) : std::string("<missing>");
        };
        rows.push_back({attribute("timestep"), attribute("part"), attribute("file")});
    }
    return rows;
}

// Runs particlesToVTK with `arguments`; returns its exit status and leaves stdout+stderr in `log`.
int runParticlesToVTK(const std::string& arguments, const fs::path& log)
{
    const fs::path binary = fs::path(SLOSHSPH_BIN_DIR) / "particlesToVTK";
    EXPECT_TRUE(fs::is_regular_file(binary)) << binary << " is missing: build the particlesToVTK target first";
    return sph::testing::runLogged("\"" + binary.string() + "\" " + arguments, log);
}

sph::Dictionary uniformTime(double value, long index)
{
    sph::Dictionary dict;
    dict.set("value", value);
    dict.set("index", index);
    return dict;
}

// 0/fluid in ascii; 0.5/fluid and 0.5/wall in binary.
void writeTestCase(const fs::path& caseDir, const sph::ParticleSet& fluid0, const sph::ParticleSet& fluid1,
                   const sph::ParticleSet& wall1)
{
    sph::FieldWriteOptions ascii;
    ascii.format = sph::WriteFormat::ascii;
    ascii.precision = 8;
    sph::writeTimeFolder(caseDir, "0", {&fluid0}, uniformTime(0.0, 0), ascii);
    sph::FieldWriteOptions binary;
    binary.format = sph::WriteFormat::binary;
    sph::writeTimeFolder(caseDir, "0.5", {&fluid1, &wall1}, uniformTime(0.5, 10), binary);
}

} // namespace

TEST(VtkParticleWriter, RoundTripsEveryFieldExactly)
{
    TemporaryDirectory dir;
    const sph::ParticleSet set = makeParticleSet("fluid", 357, 1);
    const fs::path file = dir.path() / "fluid.vtp";
    sph::writeParticleVtp(file, set, 0.125);
    expectVtpMatches(file, set, 0.125);

    // No temporary file is left beside the result.
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir.path())) names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"fluid.vtp"});
}

TEST(VtkParticleWriter, WritesRawAppendedUInt64LittleEndianUncompressed)
{
    TemporaryDirectory dir;
    const fs::path file = dir.path() / "fluid.vtp";
    sph::writeParticleVtp(file, makeParticleSet("fluid", 50, 2), 1.0);
    const std::string header = xmlHeader(file);
    EXPECT_NE(header.find("type=\"PolyData\""), std::string::npos) << header;
    EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos) << header;
    EXPECT_NE(header.find("byte_order=\"LittleEndian\""), std::string::npos) << header;
    EXPECT_NE(header.find("format=\"appended\""), std::string::npos) << header;
    EXPECT_EQ(header.find("format=\"binary\""), std::string::npos) << header;
    EXPECT_EQ(header.find("format=\"ascii\""), std::string::npos) << header;
    EXPECT_EQ(header.find("compressor="), std::string::npos) << header;
    EXPECT_NE(header.find("Name=\"id\" format=\"appended\""), std::string::npos) << header;
    EXPECT_NE(readText(file).find("<AppendedData encoding=\"raw\">"), std::string::npos);
}

TEST(VtkParticleWriter, WritesAnEmptySet)
{
    TemporaryDirectory dir;
    const sph::ParticleSet set = makeParticleSet("fluid", 0, 3);
    const fs::path file = dir.path() / "empty.vtp";
    sph::writeParticleVtp(file, set, 2.0);
    vtkSmartPointer<vtkPolyData> polyData = readVtp(file);
    ASSERT_NE(polyData, nullptr);
    EXPECT_EQ(polyData->GetNumberOfPoints(), 0);
    EXPECT_EQ(polyData->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), 2.0);
}

TEST(VtkParticleWriter, RejectsSetsItCannotWrite)
{
    TemporaryDirectory dir;
    sph::ParticleSet noPositions("fluid");
    noPositions.scalarField("rho") = {1000.0, 1000.0};
    EXPECT_THROW(sph::writeParticleVtp(dir.path() / "a.vtp", noPositions, 0.0), std::runtime_error);

    sph::ParticleSet ragged = makeParticleSet("fluid", 10, 4);
    ragged.scalarField("p").pop_back();
    EXPECT_THROW(sph::writeParticleVtp(dir.path() / "b.vtp", ragged, 0.0), std::runtime_error);

    vtkObject::GlobalWarningDisplayOff();  // the VTK error message this provokes is expected
    EXPECT_THROW(sph::writeParticleVtp(dir.path() / "missingFolder" / "c.vtp", makeParticleSet("fluid", 10, 5), 0.0),
                 std::runtime_error);
    vtkObject::GlobalWarningDisplayOn();
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(VtkParticleWriter, CollectionParsesAndListsTheFiles)
{
    TemporaryDirectory dir;
    fs::create_directories(dir.path() / "fluid");
    const std::vector<double> times = {0.0, 0.1, 0.25, 1e-7};
    std::vector<sph::VtkCollectionEntry> entries;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        const std::string relative = "fluid/fluid_" + std::to_string(i) + ".vtp";
        sph::writeParticleVtp(dir.path() / relative, makeParticleSet("fluid", 20, 10 + i), times[i]);
        entries.push_back({times[i], relative});
    }
    entries.push_back({2.0, "odd & \"quoted\" <name>.vtp"});  // must be escaped to parse
    const fs::path pvd = dir.path() / "fluid.pvd";
    sph::writeVtkCollection(pvd, entries);
    EXPECT_FALSE(fs::exists(dir.path() / ".fluid.pvd.tmp"));

    const std::vector<CollectionRow> rows = readCollection(pvd);
    ASSERT_EQ(rows.size(), entries.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        EXPECT_EQ(std::stod(rows[i].timestep), entries[i].time) << rows[i].timestep;
        EXPECT_EQ(rows[i].part, "0");
        EXPECT_EQ(rows[i].file, entries[i].file);
        if (i < times.size())
        {
            vtkSmartPointer<vtkPolyData> polyData = readVtp(dir.path() / rows[i].file);
            ASSERT_NE(polyData, nullptr);
            EXPECT_EQ(polyData->GetNumberOfPoints(), 20);
        }
    }
    EXPECT_EQ(rows[1].timestep, "0.1") << "times are written as the shortest exact text";
    // vtkXMLDataElement drops empty attributes, so group="" is checked in the text itself.
    const std::string text = readText(pvd);
    std::size_t emptyGroups = 0;
    for (auto at = text.find("group=\"\""); at != std::string::npos; at = text.find("group=\"\"", at + 1)) ++emptyGroups;
    EXPECT_EQ(emptyGroups, entries.size()) << text;

    // Rewriting replaces the old list.
    sph::writeVtkCollection(pvd, {entries[0]});
    EXPECT_EQ(readCollection(pvd).size(), 1u);
}

TEST(ParticlesToVTK, ConvertsEveryTimeAndSet)
{
    TemporaryDirectory dir;
    const fs::path caseDir = dir.path() / "case";
    fs::create_directories(caseDir);
    const sph::ParticleSet fluid0 = makeParticleSet("fluid", 300, 20);
    const sph::ParticleSet fluid1 = makeParticleSet("fluid", 300, 21);
    const sph::ParticleSet wall1 = makeParticleSet("wall", 40, 22);
    writeTestCase(caseDir, fluid0, fluid1, wall1);

    const fs::path log = dir.path() / "log";
    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\"", log), 0) << readText(log);
    const std::string output = readText(log);
    EXPECT_NE(output.find("fluid: 300 particles"), std::string::npos) << output;
    EXPECT_NE(output.find("wall: 40 particles"), std::string::npos) << output;
    EXPECT_NE(output.find("\nEnd\n"), std::string::npos) << output;

    // The ascii folder is compared with what it reads back as (ascii rounds to writePrecision);
    // the binary one with the original, bit for bit.
    const std::vector<sph::ParticleSet> read0 = sph::readTimeFolder(caseDir, "0");
    ASSERT_EQ(read0.size(), 1u);
    expectVtpMatches(caseDir / "VTK/fluid/fluid_0000.vtp", read0[0], 0.0);
    expectVtpMatches(caseDir / "VTK/fluid/fluid_0001.vtp", fluid1, 0.5);
    expectVtpMatches(caseDir / "VTK/wall/wall_0001.vtp", wall1, 0.5);
    EXPECT_FALSE(fs::exists(caseDir / "VTK/wall/wall_0000.vtp"));

    const std::vector<CollectionRow> fluidRows = readCollection(caseDir / "VTK/fluid.pvd");
    ASSERT_EQ(fluidRows.size(), 2u);
    EXPECT_EQ(std::stod(fluidRows[0].timestep), 0.0);
    EXPECT_EQ(fluidRows[0].file, "fluid/fluid_0000.vtp");
    EXPECT_EQ(std::stod(fluidRows[1].timestep), 0.5);
    EXPECT_EQ(fluidRows[1].file, "fluid/fluid_0001.vtp");
    const std::vector<CollectionRow> wallRows = readCollection(caseDir / "VTK/wall.pvd");
    ASSERT_EQ(wallRows.size(), 1u);
    EXPECT_EQ(std::stod(wallRows[0].timestep), 0.5);
    EXPECT_EQ(wallRows[0].file, "wall/wall_0001.vtp");
}

TEST(ParticlesToVTK, LatestTimeKeepsTheIndexAmongAllTimes)
{
    TemporaryDirectory dir;
    const fs::path caseDir = dir.path() / "case";
    fs::create_directories(caseDir);
    const sph::ParticleSet fluid1 = makeParticleSet("fluid", 120, 31);
    writeTestCase(caseDir, makeParticleSet("fluid", 120, 30), fluid1, makeParticleSet("wall", 12, 32));

    const fs::path log = dir.path() / "log";
    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\" -latestTime", log), 0) << readText(log);
    EXPECT_FALSE(fs::exists(caseDir / "VTK/fluid/fluid_0000.vtp"));
    expectVtpMatches(caseDir / "VTK/fluid/fluid_0001.vtp", fluid1, 0.5);
    const std::vector<CollectionRow> rows = readCollection(caseDir / "VTK/fluid.pvd");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].file, "fluid/fluid_0001.vtp");

    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\" -time 0", log), 0) << readText(log);
    EXPECT_TRUE(fs::exists(caseDir / "VTK/fluid/fluid_0000.vtp"));
}

// A later run adds its times to the collection of earlier runs (merged by time) instead of replacing it.
TEST(ParticlesToVTK, LatestTimeAddsToTheCollection)
{
    TemporaryDirectory dir;
    const fs::path caseDir = dir.path() / "case";
    fs::create_directories(caseDir);
    writeTestCase(caseDir, makeParticleSet("fluid", 120, 40), makeParticleSet("fluid", 120, 41),
                  makeParticleSet("wall", 12, 42));
    const fs::path log = dir.path() / "log";
    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\" -time 0", log), 0) << readText(log);
    ASSERT_EQ(readCollection(caseDir / "VTK/fluid.pvd").size(), 1u);

    // A new time written by the solver, then -latestTime: the collection has both.
    sph::FieldWriteOptions binary;
    binary.format = sph::WriteFormat::binary;
    const sph::ParticleSet fluid1 = makeParticleSet("fluid", 120, 43);
    sph::writeTimeFolder(caseDir, "0.5", {&fluid1}, uniformTime(0.5, 10), binary);
    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\" -latestTime", log), 0) << readText(log);
    std::vector<CollectionRow> rows = readCollection(caseDir / "VTK/fluid.pvd");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].file, "fluid/fluid_0000.vtp");
    EXPECT_EQ(rows[1].file, "fluid/fluid_0001.vtp");
    EXPECT_EQ(std::stod(rows[1].timestep), 0.5);
    expectVtpMatches(caseDir / "VTK/fluid/fluid_0001.vtp", fluid1, 0.5);

    // The same time again replaces its entry (no duplicate); an entry whose file is gone is dropped.
    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\" -latestTime", log), 0) << readText(log);
    EXPECT_EQ(readCollection(caseDir / "VTK/fluid.pvd").size(), 2u);
    fs::remove(caseDir / "VTK/fluid/fluid_0000.vtp");
    ASSERT_EQ(runParticlesToVTK("-case \"" + caseDir.string() + "\" -latestTime", log), 0) << readText(log);
    rows = readCollection(caseDir / "VTK/fluid.pvd");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].file, "fluid/fluid_0001.vtp");
}

TEST(VtkParticleWriter, CollectionsReadBackAndMergeByTime)
{
    TemporaryDirectory dir;
    const fs::path pvd = dir.path() / "fluid.pvd";
    EXPECT_TRUE(sph::readVtkCollection(pvd).empty());  // none yet
    const std::vector<sph::VtkCollectionEntry> written = {{0.0, "a.vtp"}, {0.1, "odd & \"quoted\" <b>.vtp"}, {1e-7, "c.vtp"}};
    sph::writeVtkCollection(pvd, written);
    const std::vector<sph::VtkCollectionEntry> read = sph::readVtkCollection(pvd);
    ASSERT_EQ(read.size(), written.size());
    for (std::size_t i = 0; i < read.size(); ++i)
    {
        EXPECT_EQ(read[i].time, written[i].time);  // exact: written as the shortest exact text
        EXPECT_EQ(read[i].file, written[i].file);
    }

    const auto merged = sph::mergeVtkCollections(read, {{0.1, "new.vtp"}, {0.05, "d.vtp"}});
    ASSERT_EQ(merged.size(), 4u);
    EXPECT_EQ(merged[0].file, "a.vtp");
    EXPECT_EQ(merged[1].file, "c.vtp");
    EXPECT_EQ(merged[2].file, "d.vtp");
    EXPECT_EQ(merged[3].file, "new.vtp");

    // A malformed collection names the file, the line and the attribute.
    std::ofstream(pvd) << "<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"x1\" file=\"a.vtp\"/>\n";
    try
    {
        sph::readVtkCollection(pvd);
        ADD_FAILURE() << "expected an error";
    }
    catch (const std::runtime_error& e)
    {
        const std::string message = e.what();
        EXPECT_NE(message.find(pvd.string() + " at line 3, attribute 'timestep'"), std::string::npos) << message;
        EXPECT_NE(message.find("expected a finite number"), std::string::npos) << message;
    }
    std::ofstream(pvd) << "<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"1\"/>\n";
    EXPECT_THROW(sph::readVtkCollection(pvd), std::runtime_error);
    std::ofstream(pvd) << "not xml\n";
    EXPECT_THROW(sph::readVtkCollection(pvd), std::runtime_error);
}

TEST(ParticlesToVTK, FailsOnACaseWithoutTimes)
{
    TemporaryDirectory dir;
    const fs::path caseDir = dir.path() / "empty";
    fs::create_directories(caseDir / "system");
    const fs::path log = dir.path() / "log";
    EXPECT_NE(runParticlesToVTK("-case \"" + caseDir.string() + "\"", log), 0);
    const std::string output = readText(log);
    EXPECT_NE(output.find("FATAL"), std::string::npos) << output;
    EXPECT_NE(output.find("no time folders"), std::string::npos) << output;
    EXPECT_FALSE(fs::exists(caseDir / "VTK"));

    EXPECT_NE(runParticlesToVTK("-case \"" + (dir.path() / "doesNotExist").string() + "\"", log), 0);
}

TEST(ParticlesToVTK, FailsWhenTheSelectionMatchesNoTime)
{
    TemporaryDirectory dir;
    const fs::path caseDir = dir.path() / "case";
    fs::create_directories(caseDir);
    writeTestCase(caseDir, makeParticleSet("fluid", 5, 40), makeParticleSet("fluid", 5, 41),
                  makeParticleSet("wall", 5, 42));
    const fs::path log = dir.path() / "log";
    EXPECT_NE(runParticlesToVTK("-case \"" + caseDir.string() + "\" -time 7", log), 0);
    EXPECT_NE(readText(log).find("matches the time selection"), std::string::npos) << readText(log);
}
