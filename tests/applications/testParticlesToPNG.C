// particlesToPNG, run as a program on a small case: the pictures of the default fields at the latest
// time, read back (the PNG's size from its header, its pixels decoded with zlib): not blank, coloured
// by the field along the palette, with a colour bar; -fields, -field all; a bad field name is an error
// naming the folder and the keyword before anything is drawn; -movie without ffmpeg says so.
#include "programRunner.H"
#include "dictionary.H"
#include "timeFolders.H"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const std::string bin = SLOSHSPH_BIN_DIR;

std::string header(const std::string& object)
{
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object " + object + ";\n}\n";
}

// An 8-bit RGB or RGBA PNG, decoded to RGB (what gnuplot's pngcairo terminal writes).
struct Image
{
    unsigned width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row by row
    const std::uint8_t* at(unsigned x, unsigned y) const { return &rgb[3 * (std::size_t(y) * width + x)]; }
};

unsigned bigEndian(const std::string& s, std::size_t at)
{
    return (unsigned(std::uint8_t(s[at])) << 24) | (unsigned(std::uint8_t(s[at + 1])) << 16) |
           (unsigned(std::uint8_t(s[at + 2])) << 8) | unsigned(std::uint8_t(s[at + 3]));
}

Image readPng(const fs::path& file)
{
    const std::string data = sph::testing::readFile(file);
    Image img;
    if (data.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw std::runtime_error(file.string() + ": not a PNG");
    std::string idat;
    int channels = 0;
    for (std::size_t at = 8; at + 8 <= data.size();)
    {
        const unsigned length = bigEndian(data, at);
        const std::string type = data.substr(at + 4, 4);
        if (type == "IHDR")
        {
            img.width = bigEndian(data, at + 8);
            img.height = bigEndian(data, at + 12);
            const int depth = std::uint8_t(data[at + 16]), colourType = std::uint8_t(data[at + 17]);
            if (depth != 8 || (colourType != 2 && colourType != 6))
                throw std::runtime_error("PNG of bit depth " + std::to_string(depth) + ", colour type " +
                                         std::to_string(colourType) + ": this reader takes 8-bit RGB(A) only");
            channels = colourType == 2 ? 3 : 4;
        }
        if (type == "IDAT") idat += data.substr(at + 8, length);
        at += 12 + length;
    }
    const std::size_t stride = std::size_t(img.width) * channels;
    std::vector<std::uint8_t> raw((stride + 1) * img.height);
    uLongf size = raw.size();
    if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK || size != raw.size())
        throw std::runtime_error(file.string() + ": the image data does not inflate to its size");
    // Undo the scanline filters (PNG spec 9.2): none, sub, up, average, Paeth.
    std::vector<std::uint8_t> px(stride * img.height), zero(stride, 0);
    for (unsigned y = 0; y < img.height; ++y)
    {
        const std::uint8_t filter = raw[y * (stride + 1)];
        const std::uint8_t* in = &raw[y * (stride + 1) + 1];
        std::uint8_t* out = &px[y * stride];
        const std::uint8_t* up = y > 0 ? &px[(y - 1) * stride] : zero.data();
        for (std::size_t i = 0; i < stride; ++i)
        {
            const int a = i >= std::size_t(channels) ? out[i - channels] : 0, b = up[i],
                      c = i >= std::size_t(channels) ? up[i - channels] : 0;
            int predictor = 0;
            if (filter == 1) predictor = a;
            else if (filter == 2) predictor = b;
            else if (filter == 3) predictor = (a + b) / 2;
            else if (filter == 4)
            {
                const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                predictor = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
            }
            out[i] = std::uint8_t(in[i] + predictor);
        }
    }
    img.rgb.reserve(std::size_t(3) * img.width * img.height);
    for (std::size_t i = 0; i < px.size(); i += channels) img.rgb.insert(img.rgb.end(), &px[i], &px[i] + 3);
    return img;
}

// A pixel of the palette, not of the white, black or grey of background, axes, text and outline.
bool coloured(const std::uint8_t* p)
{
    return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 40;
}

class ParticlesToPNG : public ::testing::Test
{
protected:
    fs::path case_;
    std::string output_;

    void SetUp() override
    {
        for (const char* app : {"blockParticles", "particlesToPNG"})
            ASSERT_TRUE(fs::exists(bin + "/" + app)) << bin << "/" << app << " is not built";
        std::string pattern = (fs::temp_directory_path() / "sloshSPH-particlesToPNG-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        case_ = pattern;
        // A 0.2 x 0.1 tank, water 0.08 deep at dx = 0.005: 40 x 16 particles.
        write("system/blockParticlesDict", header("blockParticlesDict") +
                                               "dimension 2;\ndx 0.005;\n"
                                               "tank { min (0 0 0); max (0.2 0.1 0); boundary { xMin wall; xMax wall; yMin wall; yMax wall; } }\n"
                                               "regions { water { type box; min (0 0 0); max (0.2 0.08 0); } }\n");
        write("constant/transportProperties", header("transportProperties") + "rho0 1000;\nnu 1e-6;\nc0 20;\n");
        write("constant/g", header("g") + "value (0 -9.81 0);\n");
        write("system/controlDict", header("controlDict") + "application sphFlow;\nendTime 0.1;\ndeltaT 1e-4;\n"
                                                            "writeControl runTime;\nwriteInterval 0.1;\n");
        ASSERT_EQ(run("blockParticles"), 0) << output_;
        // Time 0.1: the pressure rises from left to right, p = 1000 x / (0.2 m) Pa.
        std::vector<sph::ParticleSet> sets = sph::readTimeFolder(case_, "0");
        ASSERT_EQ(sets.size(), 1u);
        sph::ParticleSet& fluid = sets[0];
        for (std::size_t i = 0; i < fluid.size(); ++i) fluid.scalarField("p")[i] = 1000 * fluid.positions()[i][0] / 0.2;
        sph::Dictionary u;
        u.set("value", 0.1);
        sph::writeTimeFolder(case_, "0.1", {&fluid}, u, sph::FieldWriteOptions{});
    }
    void TearDown() override { fs::remove_all(case_); }

    void write(const std::string& relative, const std::string& text) const
    {
        fs::create_directories((case_ / relative).parent_path());
        std::ofstream(case_ / relative) << text;
    }
    int run(const std::string& app, const std::string& arguments = "")
    {
        const fs::path log = case_ / ("log." + app);
        const int status = sph::testing::runLogged(bin + "/" + app + " -case '" + case_.string() + "' " + arguments, log);
        output_ = sph::testing::readFile(log);
        return status;
    }
    fs::path image(const std::string& time, const std::string& field) const
    {
        return case_ / "postProcessing" / "images" / time / (field + ".png");
    }
};

} // namespace

TEST_F(ParticlesToPNG, DrawsTheDefaultFieldsColouredAlongThePalette)
{
    ASSERT_EQ(run("particlesToPNG", "-latestTime"), 0) << output_;
    for (const char* field : {"p", "U", "rho"}) EXPECT_TRUE(fs::exists(image("0.1", field))) << field << "\n" << output_;
    EXPECT_FALSE(fs::exists(image("0.1", "freeSurface")));  // not written by this case: not drawn
    EXPECT_FALSE(fs::exists(image("0", "p")));               // -latestTime only

    const Image img = readPng(image("0.1", "p"));
    // The documented canvas: the plot's longer side 640 pixels (here the tank's 0.2 m; its 0.1 m is
    // 320), plus 220 x 120 for the labels, the title and the colour bar.
    EXPECT_EQ(img.width, 860u);
    EXPECT_EQ(img.height, 440u);
    // Not blank: the water (0.2 x 0.08 of the 0.2 x 0.1 m plot, 640 x 256 pixels if the plot fills its
    // 640 x 320) is coloured; at least half that area, far more than the colour bar alone could be.
    std::size_t colouredPixels = 0, bestRow = 0, bestCount = 0;
    for (unsigned y = 0; y < img.height; ++y)
    {
        std::size_t n = 0;
        for (unsigned x = 0; x < img.width; ++x) n += coloured(img.at(x, y));
        colouredPixels += n;
        if (n > bestCount) { bestCount = n; bestRow = y; }
    }
    EXPECT_GT(colouredPixels, 0.5 * 640 * 256) << "a blank picture";
    // Along a row through the water: its first run of coloured pixels is the water, from the palette's
    // low end at the left wall (viridis #440154, green 1) to its high end at the right (#fde725, green
    // 231); viridis' green rises monotonically, so it stands for the value. A second run is the bar.
    std::vector<std::pair<unsigned, unsigned>> runs;  // [first, last] columns
    for (unsigned x = 0; x < img.width; ++x)
    {
        if (!coloured(img.at(x, bestRow))) continue;
        if (runs.empty() || x > runs.back().second + 10) runs.push_back({x, x});
        else runs.back().second = x;
    }
    ASSERT_GE(runs.size(), 2u) << "no water and colour bar on row " << bestRow;
    const auto [first, last] = runs.front();
    EXPECT_GT(last - first, 400u);
    auto meanGreen = [&](unsigned from, unsigned to) {
        double sum = 0;
        int n = 0;
        for (unsigned x = from; x <= to; ++x)
            if (coloured(img.at(x, bestRow))) { sum += img.at(x, bestRow)[1]; ++n; }
        return sum / std::max(n, 1);
    };
    // The first and last 16 pixels (one particle, 640 px / 40) are within one particle of the
    // range's ends: green within 1/40 of 230 (6) of the ends, doubled for antialiasing.
    EXPECT_LT(meanGreen(first, first + 15), 1 + 12.0);
    EXPECT_GT(meanGreen(last - 15, last), 231 - 12.0);
}

TEST_F(ParticlesToPNG, FieldsAndAll)
{
    ASSERT_EQ(run("particlesToPNG", "-time 0 -fields '(p id)'"), 0) << output_;
    EXPECT_TRUE(fs::exists(image("0", "p")));
    EXPECT_TRUE(fs::exists(image("0", "id")));
    EXPECT_FALSE(fs::exists(image("0", "U")));
    EXPECT_FALSE(fs::exists(image("0.1", "p")));
    ASSERT_EQ(run("particlesToPNG", "-latestTime -field all"), 0) << output_;
    for (const char* field : {"p", "U", "rho", "m", "id"}) EXPECT_TRUE(fs::exists(image("0.1", field))) << field;
    EXPECT_FALSE(fs::exists(image("0.1", "positions")));
}

TEST_F(ParticlesToPNG, ABadFieldNameIsAnErrorBeforeAnythingIsDrawn)
{
    EXPECT_NE(run("particlesToPNG", "-field p -field pp"), 0);
    EXPECT_NE(output_.find("no field 'pp' in particle set fluid: expected one of"), std::string::npos) << output_;
    EXPECT_NE(output_.find("file: " + (case_ / "0" / "fluid").string() + ", keyword '-field'"), std::string::npos) << output_;
    EXPECT_FALSE(fs::exists(case_ / "postProcessing" / "images")) << "drew before checking";
}

TEST_F(ParticlesToPNG, MovieNeedsFfmpeg)
{
    const bool ffmpeg = std::system("command -v ffmpeg > /dev/null 2>&1") == 0;
    const int status = run("particlesToPNG", "-field p -movie");
    if (ffmpeg)
    {
        EXPECT_EQ(status, 0) << output_;
        EXPECT_TRUE(fs::exists(case_ / "postProcessing" / "images" / "p.mp4"));
    }
    else
    {
        EXPECT_NE(status, 0);
        EXPECT_NE(output_.find("ffmpeg is not installed"), std::string::npos) << output_;
        EXPECT_FALSE(fs::exists(case_ / "postProcessing" / "images"));
    }
}
