#include "vtkParticleWriter.H"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace sph
{

namespace fs = std::filesystem;

namespace
{

// Fields are handed to VTK without a copy (a large set would otherwise be held twice while
// writing); that relies on a vector being exactly three contiguous doubles.
static_assert(sizeof(vector) == 3 * sizeof(double), "sph::vector must be three packed doubles");

// A read-only view of `values` as a VTK array of `components` doubles per tuple. The writer only
// reads, so casting away const is safe; save = 1 keeps VTK from freeing memory it does not own.
vtkNew<vtkDoubleArray> viewAsDoubleArray(const std::string& name, const double* values, std::size_t tuples,
                                         int components)
{
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(components);
    array->SetArray(const_cast<double*>(values), static_cast<vtkIdType>(tuples * components), 1);
    return array;
}

// Labels are copied: sph::label (long) and vtkTypeInt64 (long long) are distinct types even when
// both are 64 bits, and reading one through the other would break aliasing rules.
vtkNew<vtkTypeInt64Array> copyAsInt64Array(const std::string& name, const std::vector<label>& values)
{
    vtkNew<vtkTypeInt64Array> array;
    array->SetName(name.c_str());
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        array->SetValue(static_cast<vtkIdType>(i), static_cast<vtkTypeInt64>(values[i]));
    }
    return array;
}

// One vertex cell per particle, so that every ParaView representation (not only "Points") shows them.
vtkNew<vtkCellArray> vertexCells(std::size_t count)
{
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(static_cast<vtkIdType>(count + 1));
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(count));
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(count); ++i)
    {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(static_cast<vtkIdType>(count), static_cast<vtkIdType>(count));
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    return cells;
}

// The shortest text that reads back as the same double (0.1 stays "0.1", not 0.10000000000000001).
std::string exactNumber(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string xmlAttribute(const std::string& text)
{
    std::string escaped;
    for (char c : text)
    {
        switch (c)
        {
            case '&': escaped += "&amp;"; break;
            case '<': escaped += "&lt;"; break;
            case '>': escaped += "&gt;"; break;
            case '"': escaped += "&quot;"; break;
            default: escaped += c;
        }
    }
    return escaped;
}

// A hidden name beside `file`, so the final rename stays within one folder (and is atomic).
fs::path temporaryName(const fs::path& file)
{
    return file.parent_path() / ("." + file.filename().string() + ".tmp");
}

void renameIntoPlace(const fs::path& temporary, const fs::path& file)
{
    std::error_code error;
    fs::rename(temporary, file, error);
    if (error)
    {
        fs::remove(temporary, error);
        throw std::runtime_error("cannot rename " + temporary.string() + " to " + file.string());
    }
}

} // namespace

void writeParticleVtp(const fs::path& file, const ParticleSet& set, double time)
{
    if (!set.hasVector("positions"))
    {
        throw std::runtime_error("particle set '" + set.name() + "' has no positions: cannot write " + file.string());
    }
    set.checkSizes();
    const std::vector<vector>& positions = set.positions();
    const std::size_t count = positions.size();

    vtkNew<vtkPoints> points;
    points->SetData(viewAsDoubleArray("Points", positions.empty() ? nullptr : positions[0].data(), count, 3));

    vtkNew<vtkPolyData> polyData;
    polyData->SetPoints(points);
    polyData->SetVerts(vertexCells(count));

    vtkPointData* pointData = polyData->GetPointData();
    for (const auto& [name, values] : set.scalarFields())
    {
        pointData->AddArray(viewAsDoubleArray(name, values.data(), values.size(), 1));
    }
    for (const auto& [name, values] : set.vectorFields())
    {
        if (name == "positions") continue;  // already the points
        pointData->AddArray(viewAsDoubleArray(name, values.empty() ? nullptr : values[0].data(), values.size(), 3));
    }
    for (const auto& [name, values] : set.labelFields())
    {
        pointData->AddArray(copyAsInt64Array(name, values));
    }

    // ParaView and VTK >= 8.2 readers take the time of a dataset from this field-data array.
    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfValues(1);
    timeValue->SetValue(0, time);
    polyData->GetFieldData()->AddArray(timeValue);

    const fs::path temporary = temporaryName(file);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(polyData);
    writer->SetFileName(temporary.c_str());
    writer->SetDataModeToAppended();
    writer->SetEncodeAppendedData(false);  // raw bytes: a third smaller and faster than base64
    writer->SetHeaderTypeToUInt64();       // no 4 GB limit on an array's size
    writer->SetCompressorTypeToNone();
    writer->SetByteOrderToLittleEndian();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw std::runtime_error("VTK could not write " + file.string());
    }
    renameIntoPlace(temporary, file);
}

void writeVtkCollection(const fs::path& file, const std::vector<VtkCollectionEntry>& entries)
{
    const fs::path temporary = temporaryName(file);
    {
        std::ofstream os(temporary);
        if (!os) throw std::runtime_error("cannot open " + temporary.string() + " for writing");
        os << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
           << "  <Collection>\n";
        for (const auto& entry : entries)
        {
            os << "    <DataSet timestep=\"" << exactNumber(entry.time) << "\" group=\"\" part=\"0\" file=\""
               << xmlAttribute(entry.file) << "\"/>\n";
        }
        os << "  </Collection>\n"
           << "</VTKFile>\n";
        os.close();
        if (!os)
        {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw std::runtime_error("cannot write " + temporary.string());
        }
    }
    renameIntoPlace(temporary, file);
}

namespace
{

std::string xmlUnescaped(const std::string& text)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        if (text[i] == '&')
        {
            const std::size_t semicolon = text.find(';', i);
            const std::string entity = semicolon == std::string::npos ? "" : text.substr(i, semicolon - i + 1);
            const char* replacement = entity == "&amp;" ? "&" : entity == "&lt;" ? "<" : entity == "&gt;" ? ">"
                                    : entity == "&quot;" ? "\"" : entity == "&apos;" ? "'" : nullptr;
            if (replacement)
            {
                out += replacement;
                i = semicolon;
                continue;
            }
        }
        out += text[i];
    }
    return out;
}

[[noreturn]] void collectionError(const fs::path& file, int line, const std::string& attribute, const std::string& what)
{
    std::string where = file.string() + " at line " + std::to_string(line);
    if (!attribute.empty()) where += ", attribute '" + attribute + "'";
    throw std::runtime_error(what + "\n\nfile: " + where + ".");
}

} // namespace

std::vector<VtkCollectionEntry> readVtkCollection(const fs::path& file)
{
    std::vector<VtkCollectionEntry> entries;
    std::error_code ec;
    if (!fs::exists(file, ec)) return entries;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + file.string() + " for reading");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    auto lineAt = [&](std::size_t offset) {
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
    };
    if (text.find("<Collection") == std::string::npos)
        collectionError(file, 1, "", "not a VTK collection: expected <VTKFile type=\"Collection\"> with a <Collection> element");

    for (std::size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1))
    {
        const int line = lineAt(at);
        const std::size_t close = text.find('>', at);
        if (close == std::string::npos) collectionError(file, line, "", "unterminated <DataSet element: expected '/>'");
        const std::string element = text.substr(at, close - at);
        auto attribute = [&](const std::string& name) {
            const std::string key = " " + name + "=\"";
            const std::size_t begin = element.find(key);
            if (begin == std::string::npos)
                collectionError(file, line, name, "<DataSet> without " + name + "=\"...\": expected both timestep and file");
            const std::size_t valueBegin = begin + key.size();
            const std::size_t valueEnd = element.find('"', valueBegin);
            if (valueEnd == std::string::npos) collectionError(file, line, name, "unterminated attribute value: expected '\"'");
            return xmlUnescaped(element.substr(valueBegin, valueEnd - valueBegin));
        };
        VtkCollectionEntry entry;
        const std::string timestep = attribute("timestep");
        const auto parsed = std::from_chars(timestep.data(), timestep.data() + timestep.size(), entry.time);
        if (parsed.ec != std::errc() || parsed.ptr != timestep.data() + timestep.size() || !std::isfinite(entry.time))
            collectionError(file, line, "timestep", "'" + timestep + "' is not a time: expected a finite number");
        entry.file = attribute("file");
        entries.push_back(std::move(entry));
    }
    return entries;
}

std::vector<VtkCollectionEntry> mergeVtkCollections(std::vector<VtkCollectionEntry> existing,
                                                    const std::vector<VtkCollectionEntry>& added)
{
    auto sameTime = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
    for (const VtkCollectionEntry& entry : added)
    {
        existing.erase(std::remove_if(existing.begin(), existing.end(),
                                      [&](const VtkCollectionEntry& old) { return sameTime(old.time, entry.time); }),
                       existing.end());
        existing.push_back(entry);
    }
    std::stable_sort(existing.begin(), existing.end(),
                     [](const VtkCollectionEntry& a, const VtkCollectionEntry& b) { return a.time < b.time; });
    return existing;
}

} // namespace sph
