// Tile readers on files the tests write themselves: orientation, RAW sizing,
// channel selection and every broken-input message.
#include <gtest/gtest.h>

#include "unit/temp_dir.h"

#include <OpenImageIO/imageio.h>
#include <tiffio.h>
#include <zlib.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/text.h"
#include "io/tile_reader.h"

namespace terrain {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system temp dir, removed with everything in it.

// Each test's files live in a fresh temp folder.
struct TempDir : testing::TempDir {
  TempDir() : testing::TempDir("terrain_io_reader") {}
};

// Writes width x height x channels samples of `type` with OpenImageIO.
template <typename T>
void WriteImage(const std::string& path, int width, int height, int channels, OIIO::TypeDesc type,
                const std::vector<T>& data) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // write the samples as given, no un-premultiply
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc(OIIO::BaseTypeFromC<T>::value), data.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// `bytes` with the first attribute named `name` (of its own type) renamed.
std::string Renamed(std::string bytes, const std::string& name, const std::string& to) {
  const size_t at = bytes.find(name + '\0' + name + '\0');
  if (at != std::string::npos && to.size() == name.size()) bytes.replace(at, name.size(), to);
  return bytes;
}


TEST(ImageTileTest, ReadsRowMajorNorthFirstAndFlips) {
  TempDir dir;
  const std::string path = dir.File("a.png");
  const std::vector<uint8_t> px = {1, 2, 3, 4, 5, 6};  // 3 wide, 2 high
  WriteImage(path, 3, 2, 1, OIIO::TypeDesc::UINT8, px);
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->type(), SampleType::kU8);
  EXPECT_EQ(t->width(), 3);
  EXPECT_EQ(t->height(), 2);
  EXPECT_EQ(t->label(), path);
  EXPECT_EQ(t->RawAt(0, 0), 1);
  EXPECT_EQ(t->RawAt(0, 2), 3);
  EXPECT_EQ(t->RawAt(1, 0), 4);
  Result<Tile> f = ReadImageTile(path, true);
  ASSERT_TRUE(f.ok()) << f.status().message();
  EXPECT_EQ(f->RawAt(0, 0), 4);
  EXPECT_EQ(f->RawAt(1, 2), 3);
}

TEST(ImageTileTest, MultiChannelImageUsesTheFirstChannelUnpremultiplied) {
  TempDir dir;
  const std::string path = dir.File("rgba.png");
  // R = height; G, B noise; alpha 0 on one pixel (OIIO would premultiply it away by default).
  const std::vector<uint16_t> px = {1000, 7, 8, 65535, 2000, 9, 9, 0, 3000, 1, 1, 32768, 4000, 5, 5, 65535};
  WriteImage(path, 2, 2, 4, OIIO::TypeDesc::UINT16, px);
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->type(), SampleType::kU16);
  EXPECT_EQ(t->RawAt(0, 0), 1000);
  EXPECT_EQ(t->RawAt(0, 1), 2000);
  EXPECT_EQ(t->RawAt(1, 0), 3000);
  EXPECT_EQ(t->RawAt(1, 1), 4000);
}

TEST(ImageTileTest, SignedSixteenBitTiffStaysSigned) {
  TempDir dir;
  const std::string path = dir.File("dem.tif");
  WriteImage(path, 2, 2, 1, OIIO::TypeDesc::INT16, std::vector<int16_t>{-32768, -1, 0, 32767});
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->type(), SampleType::kI16);
  EXPECT_EQ(t->RawAt(0, 0), -32768);
  EXPECT_EQ(t->RawAt(0, 1), -1);
  EXPECT_EQ(t->RawAt(1, 1), 32767);
}

TEST(ImageTileTest, MissingFile) {
  TempDir dir;
  Result<Tile> t = ReadImageTile(dir.File("nope.png"), false);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(t.status().message(), dir.File("nope.png") + ": no such file");
}

TEST(ImageTileTest, TruncatedPngIsAnErrorNotZeros) {
  TempDir dir;
  const std::string path = dir.File("cut.png");
  std::vector<uint16_t> px(64 * 64);
  std::mt19937 rng(7);
  for (auto& p : px) p = uint16_t(rng());  // noise: keeps the compressed data large
  WriteImage(path, 64, 64, 1, OIIO::TypeDesc::UINT16, px);
  fs::resize_file(path, fs::file_size(path) / 2);
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(Contains(t.status().message(), path + ": cannot read image: ")) << t.status().message();
  EXPECT_EQ(t.status().message().find('\n'), std::string::npos);
}

// A 64 x 64 deflate TIFF, written by OpenImageIO in strips of 8 rows or in
// 16 x 16 tiles: noise (which deflate stores as it is, so only zlib's
// checksum finds damage) or a smooth ramp (Huffman-coded, whose codes break).
template <typename T>
std::vector<T> WriteDeflateTiff(const std::string& path, OIIO::TypeDesc type, bool noise, bool tiled) {
  std::vector<T> px(64 * 64);
  std::mt19937 rng(11);
  for (size_t i = 0; i < px.size(); ++i) px[i] = noise ? T(rng()) : T(i / 64 + i % 64);
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(64, 64, 1, type);
  spec.attribute("compression", "zip");
  if (tiled) {
    spec.tile_width = spec.tile_height = 16;
  } else {
    spec.attribute("tiff:RowsPerStrip", 8);
  }
  EXPECT_TRUE(out->open(path, spec)) << out->geterror();
  EXPECT_TRUE(out->write_image(type, px.data())) << out->geterror();
  EXPECT_TRUE(out->close());
  return px;
}

// Flips bits in the middle of the file: inside some strip's deflate stream,
// whose check then fails (the directory sits at the front, after the header).
void DamageTheMiddle(const std::string& path) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  const auto size = std::streamoff(fs::file_size(path));
  for (std::streamoff at = size / 2; at < size / 2 + 16; ++at) {
    f.seekg(at);
    const int c = f.get();
    f.seekp(at);
    f.put(char(c ^ 0x5A));
  }
}

// OpenImageIO 2.4 decompresses 8- and 16-bit deflate strips itself and drops
// zlib's error, and libtiff stops before a stream's checksum, so this damage
// loaded as samples (docs/reliability.md). Every sample type, in strips and
// in tiles, must refuse it in one line naming the file (and the block, or the
// row where the decoder stopped), and must load the undamaged file exactly.
TEST(ImageTileTest, DamagedDeflateTiffIsAnErrorForEverySampleType) {
  TempDir dir;
  auto check = [&]<typename T>(const char* name, OIIO::TypeDesc type) {
    for (const bool tiled : {false, true}) {
      for (const bool noise : {true, false}) {
        const std::string path = dir.File(std::string(tiled ? "tiled-" : "") + (noise ? "noise-" : "ramp-") + name);
        const std::vector<T> px = WriteDeflateTiff<T>(path, type, noise, tiled);
        Result<Tile> good = ReadImageTile(path, false);
        ASSERT_TRUE(good.ok()) << good.status().message();
        for (int i : {0, 1000, 64 * 64 - 1}) EXPECT_EQ(good->RawAt(i / 64, i % 64), double(px[size_t(i)])) << path;
        DamageTheMiddle(path);
        Result<Tile> t = ReadImageTile(path, false);
        ASSERT_FALSE(t.ok()) << path << ": damaged deflate data loaded";
        EXPECT_EQ(t.status().code(), StatusCode::kDataLoss) << path;
        const std::string& msg = t.status().message();
        EXPECT_TRUE(Contains(msg, path + ": ")) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      }
    }
  };
  check.operator()<uint8_t>("u8.tif", OIIO::TypeDesc::UINT8);
  check.operator()<uint16_t>("u16.tif", OIIO::TypeDesc::UINT16);
  check.operator()<int16_t>("i16.tif", OIIO::TypeDesc::INT16);
  check.operator()<float>("f32.tif", OIIO::TypeDesc::FLOAT);
}

// A strip may be written whole although the image ends inside it (RowsPerStrip
// 16 over 9 rows, 16 rows deflated): libtiff and GDAL read it, and so must we.
TEST(ImageTileTest, DeflateStripWrittenPastTheImagesLastRowLoads) {
  TempDir dir;
  const std::string path = dir.File("padded.tif");
  TIFF* tif = TIFFOpen(path.c_str(), "w");
  ASSERT_TRUE(tif);
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, 10u);
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, 9u);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 16);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, 16u);
  std::vector<uint16_t> rows(16 * 10);
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = uint16_t(1000 + i);
  // libtiff would trim the strip to the image's 9 rows; the raw write keeps all 16.
  std::vector<unsigned char> packed(compressBound(uLong(rows.size() * 2)));
  uLongf packed_size = uLongf(packed.size());
  ASSERT_EQ(compress(packed.data(), &packed_size, reinterpret_cast<const Bytef*>(rows.data()), uLong(rows.size() * 2)),
            Z_OK);
  ASSERT_EQ(TIFFWriteRawStrip(tif, 0, packed.data(), tmsize_t(packed_size)), tmsize_t(packed_size));
  TIFFClose(tif);
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->RawAt(8, 9), 1089);
}

// The check's own message, for the damage only it finds: the block, and zlib's word.
TEST(ImageTileTest, DamagedDeflateStripIsNamedWithZlibsMessage) {
  TempDir dir;
  const std::string path = dir.File("noise.tif");
  WriteDeflateTiff<uint16_t>(path, OIIO::TypeDesc::UINT16, /*noise=*/true, /*tiled=*/false);
  DamageTheMiddle(path);
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_FALSE(t.ok());
  const std::string& msg = t.status().message();
  EXPECT_TRUE(Contains(msg, path + ": strip ")) << msg;
  EXPECT_TRUE(Contains(msg, " of 8 is damaged (zlib: incorrect data check)")) << msg;
}

// More rows a strip than the image has is legal and loads; a claim that
// would make OpenImageIO allocate gigabytes for a 4 x 3 image is refused.
TEST(ImageTileTest, RowsPerStripPastTheImageLoadsUnlessItWouldCostGigabytes) {
  TempDir dir;
  const std::string path = dir.File("rows.tif");
  WriteImage(path, 4, 3, 1, OIIO::TypeDesc::UINT16, std::vector<uint16_t>(12, 500));
  // The tag's value, a LONG in the file's first directory, rewritten in place.
  auto set_rows_per_strip = [&](uint32_t rows) {
    TIFF* tif = TIFFOpen(path.c_str(), "r+");
    ASSERT_TRUE(tif);
    ASSERT_TRUE(TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, rows));
    ASSERT_TRUE(TIFFRewriteDirectory(tif));
    TIFFClose(tif);
  };
  for (uint32_t rows : {3u, 1000000u, 4294967295u}) {  // 2^32 - 1: the TIFF default, "a single strip"
    set_rows_per_strip(rows);
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_TRUE(t.ok()) << rows << ": " << t.status().message();
    EXPECT_EQ(t->RawAt(2, 3), 500) << rows;
  }
  set_rows_per_strip(1951596546u);
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kDataLoss);
  // 1951596546 rows of 8 bytes: 15 612 772 368 bytes, what OpenImageIO asks for.
  EXPECT_EQ(t.status().message(), path + ": a 4 x 3 image that the image reader would read in a chunk of "
                                        "14889 MB (1951596546 rows, for strips of 1951596546)");
}

// Images are read in bands (strips: 65536 rows; tiles: 1024 rows, 256 tiles
// across): every sample of images of several bands each way, in strips and in
// tiles, with a data window that does not start at (0, 0), must land where it
// belongs.
TEST(ImageTileTest, ImagesOfManyBandsLoadSampleForSample) {
  TempDir dir;
  struct Case {
    const char* name;
    int width, height, tile_width, tile_height;  // 0: strips
    int x, y;                 // the data window's origin
  };
  for (const Case& c : {Case{"tall.tif", 8, 140000, 0, 0, 0, 0}, Case{"tall-offset.tif", 8, 70000, 0, 0, 5, -7},
                        Case{"wide-tiles.tif", 16 * 300, 40, 16, 16, 0, 0},
                        Case{"tiles-offset.exr", 4 * 257 + 3, 1030, 4, 64, -3, 11}}) {
    const std::string path = dir.File(c.name);
    std::vector<float> px(size_t(c.width) * size_t(c.height));
    for (size_t i = 0; i < px.size(); ++i) px[i] = float(i % 65521);  // distinct within any band
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(c.width, c.height, 1, OIIO::TypeDesc::FLOAT);
    spec.x = c.x;
    spec.y = c.y;
    spec.tile_width = c.tile_width;
    spec.tile_height = c.tile_height;
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data())) << out->geterror();
    ASSERT_TRUE(out->close());
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_TRUE(t.ok()) << t.status().message();
    ASSERT_EQ(t->width(), c.width);
    ASSERT_EQ(t->height(), c.height);
    size_t wrong = 0;
    for (int r = 0; r < c.height; ++r) {
      for (int col = 0; col < c.width; ++col) wrong += t->RawAt(r, col) != px[size_t(r) * size_t(c.width) + size_t(col)];
    }
    EXPECT_EQ(wrong, 0u) << c.name;
  }
}

// An EXR with attributes of many types, in the compressions that keep every
// bit, scanlines and tiles, one part and two: the header check must walk each
// attribute as OpenEXR reads it and refuse none of them.
std::string WriteExrWithAttributes(const std::string& path, const char* compression, int tile, int parts,
                                   const std::vector<float>& px, int width, int height) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return OIIO::geterror();
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
  spec.tile_width = spec.tile_height = tile;
  spec.attribute("compression", compression);
  spec.attribute("Software", "terrain test");
  spec.attribute("test:int", 42);
  spec.attribute("test:float", 1.5f);
  const double precise = 0.1;
  spec.attribute("test:double", OIIO::TypeDesc::DOUBLE, &precise);
  const float matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1};
  spec.attribute("worldToCamera", OIIO::TypeMatrix44, matrix);
  const char* names[3] = {"north", "south", "a longer third string"};
  spec.attribute("test:strings", OIIO::TypeDesc(OIIO::TypeDesc::STRING, 3), names);
  const float weights[5] = {1, 2, 3, 4, 5};
  spec.attribute("test:floats", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 5), weights);
  const float where[3] = {1, 2, 3};
  spec.attribute("test:v3f", OIIO::TypeVector, where);
  const int grid[2] = {7, 9};
  spec.attribute("test:v2i", OIIO::TypeDesc(OIIO::TypeDesc::INT, OIIO::TypeDesc::VEC2), grid);
  const int fps[2] = {30000, 1001};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
  const unsigned timecode[2] = {0x01020304, 0};
  spec.attribute("smpte:TimeCode", OIIO::TypeTimeCode, timecode);
  const int keycode[7] = {1, 2, 3, 4, 5, 4, 64};  // perfs a frame 1-15, a count 20-120
  spec.attribute("smpte:KeyCode", OIIO::TypeKeyCode, keycode);
  std::vector<OIIO::ImageSpec> specs(size_t(parts), spec);
  for (int part = 0; part < parts; ++part) specs[size_t(part)].attribute("name", "part" + std::to_string(part));
  if (!out->open(path, parts, specs.data())) return out->geterror();
  for (int part = 0; part < parts; ++part) {
    if (part > 0 && !out->open(path, specs[size_t(part)], OIIO::ImageOutput::AppendSubimage)) return out->geterror();
    if (!out->write_image(OIIO::TypeDesc::FLOAT, px.data())) return out->geterror();
  }
  return out->close() ? "" : out->geterror();
}

TEST(ImageTileTest, ExrFilesWithAttributesOfManyTypesLoad) {
  TempDir dir;
  const int width = 37, height = 23;
  std::vector<float> px(size_t(width) * height);
  for (size_t i = 0; i < px.size(); ++i) px[i] = float(i) * 0.75f - 100;
  int files = 0;
  for (const char* compression : {"none", "rle", "zips", "zip", "piz"}) {
    for (int tile : {0, 16}) {
      for (int parts : {1, 2}) {
        const std::string path = dir.File(std::string(compression) + "-" + std::to_string(tile) + "-" +
                                          std::to_string(parts) + ".exr");
        ASSERT_EQ(WriteExrWithAttributes(path, compression, tile, parts, px, width, height), "") << path;
        const std::string bytes = FileBytes(path);
        // The types the check reads by their own rules, not by the size alone.
        for (const char* type : {"chlist", "box2i", "m44f", "stringvector", "floatvector", "v3f", "v2i",
                                 "rational", "timecode", "keycode", "double", "string"}) {
          EXPECT_TRUE(Contains(bytes, std::string(type) + '\0')) << path << " has no " << type << " attribute";
        }
        Result<Tile> t = ReadImageTile(path, false);
        ASSERT_TRUE(t.ok()) << t.status().message();
        ASSERT_EQ(t->width(), width);
        ASSERT_EQ(t->height(), height);
        size_t wrong = 0;
        for (int r = 0; r < height; ++r) {
          for (int c = 0; c < width; ++c) wrong += t->RawAt(r, c) != px[size_t(r) * width + size_t(c)];
        }
        EXPECT_EQ(wrong, 0u) << path;
        ++files;
      }
    }
  }
  EXPECT_EQ(files, 20);
}

// A header's sizes are checked before OpenEXR allocates by them (its readers
// trust them: fuzz_exr_tile's inputs asked for 1.1-1.9 GB), and each refusal
// names the attribute.
TEST(ImageTileTest, DamagedExrHeadersAreRefusedNamingTheAttribute) {
  TempDir dir;
  const int width = 5, height = 4;
  std::vector<float> px(size_t(width) * height, 7.5f);
  const std::string good = dir.File("good.exr");
  ASSERT_EQ(WriteExrWithAttributes(good, "zip", 0, 1, px, width, height), "");
  const std::string bytes = FileBytes(good);
  ASSERT_TRUE(ReadImageTile(good, false).ok());
  // The size field of attribute `name` of `type`, set to `size`.
  const auto with_size = [&](const std::string& name, const std::string& type, uint32_t size) {
    std::string damaged = bytes;
    const size_t at = damaged.find(name + '\0' + type + '\0');
    EXPECT_NE(at, std::string::npos) << name;
    for (int i = 0; i < 4; ++i) damaged[at + name.size() + type.size() + 2 + size_t(i)] = char(size >> (8 * i));
    return damaged;
  };
  const auto size_of = [&](const std::string& name, const std::string& type) {
    const size_t at = bytes.find(name + '\0' + type + '\0') + name.size() + type.size() + 2;
    return uint32_t(uint8_t(bytes[at])) | uint32_t(uint8_t(bytes[at + 1])) << 8 |
           uint32_t(uint8_t(bytes[at + 2])) << 16 | uint32_t(uint8_t(bytes[at + 3])) << 24;
  };
  // The data window's four corners (x min, y min, x max, y max) set.
  const auto with_window = [&](const std::string& from, int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    std::string damaged = from;
    const size_t at = damaged.rfind(std::string("dataWindow") + '\0' + "box2i" + '\0') + 11 + 6 + 4;  // the last part's
    const int32_t corners[4] = {x0, y0, x1, y1};
    for (int i = 0; i < 16; ++i) damaged[at + size_t(i)] = char(uint32_t(corners[i / 4]) >> (8 * (i % 4)));
    return damaged;
  };
  // Two parts: the second's window set wide still loads the first (only the
  // first is read), but its offset table must be in the file.
  const std::string two_parts_path = dir.File("two-parts.exr");
  ASSERT_EQ(WriteExrWithAttributes(two_parts_path, "zip", 0, 2, px, width, height), "");
  const std::string two_parts = FileBytes(two_parts_path);
  Result<Tile> first_part = ReadImageTile(dir.Write("wide-second-part.exr",
                                                    with_window(two_parts, 0, 0, (1 << 25) - 1025, 3)), false);
  ASSERT_TRUE(first_part.ok()) << first_part.status().message();
  EXPECT_EQ(first_part->RawAt(3, 4), 7.5);
  const std::string tiled_path = dir.File("tiled.exr");
  ASSERT_EQ(WriteExrWithAttributes(tiled_path, "zip", 16, 1, px, width, height), "");
  std::string tiled = FileBytes(tiled_path);
  ASSERT_TRUE(ReadImageTile(tiled_path, false).ok());
  const size_t tiles_at = tiled.find(std::string("tiles") + '\0' + "tiledesc" + '\0') + 6 + 9 + 4;
  for (size_t i = 0; i < 8; ++i) tiled[tiles_at + i] = '\0';  // 0 x 0 tiles
  struct Case {
    std::string name, bytes, why;
  };
  const uint32_t chlist = size_of("channels", "chlist");
  const Case cases[] = {
      {"huge.exr", with_size("Software", "string", 0x70000000u), "OpenEXR attribute 'Software' (string) claims "
                                                                 "1879048192 bytes; the file has "},
      {"negative.exr", with_size("Software", "string", 0xFFFFFFF0u), "'Software' (string) claims -16 bytes"},
      {"box.exr", with_size("dataWindow", "box2i", 20), "OpenEXR attribute 'dataWindow' is not a well-formed box2i "
                                                        "of 20 bytes"},
      {"channels.exr", with_size("channels", "chlist", chlist - 1),
       "OpenEXR attribute 'channels' is not a well-formed chlist of " + std::to_string(chlist - 1) + " bytes"},
      {"strings.exr", with_size("test:strings", "stringvector", size_of("test:strings", "stringvector") + 2),
       "'test:strings' is not a well-formed stringvector"},
      {"cut.exr", bytes.substr(0, bytes.find("dataWindow") + 4), "is cut short by the file's end"},
      {"long.exr", bytes.substr(0, 8) + std::string(300, 'n') + '\0' + bytes.substr(8),
       "OpenEXR header 0: the name of attribute 1 is over 255 bytes"},
      // At open, OpenEXR reads the offset table and allocates a block's buffer by the data window.
      {"inverted.exr", with_window(bytes, 4, 0, 3, 3), "OpenEXR data window (4, 0) - (3, 3) is empty"},
      // 16 rows (zip's block) of just under 128 MB: OpenEXR's own limit, 2 GB a block, lets it allocate them.
      {"wide.exr", with_window(bytes, 0, 0, (1 << 25) - 1025, 3), "OpenEXR data window of 33553408 x 4 samples "
                                                                  "is read in blocks of 2047 MB, more than its "},
      // A header naming no compression is ZIP to OpenEXR (the fuzzer's file renamed its attribute).
      {"unnamed.exr", Renamed(with_window(bytes, 0, 0, (1 << 25) - 1025, 3), "compression", "cxmpression"),
       "OpenEXR data window of 33553408 x 4 samples is read in blocks of 2047 MB"},
      {"tall.exr", with_window(bytes, 0, -(1 << 30), 4, 1 << 30), "OpenEXR data window of 5 x 2147483649 samples "
                                                                  "needs 1024 MB of offset tables, more than its "},
      {"parts.exr", with_window(two_parts, 0, -(1 << 30), 4, 1 << 30), "OpenEXR part 1's data window of 5 x "
                                                                       "2147483649 samples needs 1024 MB"},
      {"tiles.exr", tiled, "OpenEXR tiles of 0 x 0 samples are out of range"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.Write(c.name, c.bytes);
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_FALSE(t.ok()) << c.name;
    EXPECT_EQ(t.status().code(), StatusCode::kDataLoss) << c.name;
    EXPECT_TRUE(Contains(t.status().message(), path + ": " ) && Contains(t.status().message(), c.why))
        << c.name << ": " << t.status().message();
  }
}

TEST(ImageTileTest, GarbageIsNotAnImage) {
  TempDir dir;
  const std::string path = dir.Write("junk.png", {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'});
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kDataLoss);
  EXPECT_TRUE(Contains(t.status().message(), path + ": cannot read image as png: ")) << t.status().message();
}

TEST(ImageTileTest, ExtensionsChooseTheReaderInAnyCase) {
  TempDir dir;
  for (const char* name : {"upper.PNG", "mixed.Png"}) {
    const std::string path = dir.File(name);
    WriteImage(dir.File("lower.png"), 2, 1, 1, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{7, 9});
    fs::rename(dir.File("lower.png"), path);
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_TRUE(t.ok()) << t.status().message();
    EXPECT_EQ(t->RawAt(0, 1), 9);
  }
}

TEST(ImageTileTest, TiffNamedPngIsAnErrorThatNamesTheDecoder) {
  TempDir dir;
  const std::string tif = dir.File("real.tif");
  WriteImage(tif, 2, 2, 1, OIIO::TypeDesc::UINT16, std::vector<uint16_t>{1, 2, 3, 4});
  ASSERT_TRUE(ReadImageTile(tif, false).ok());
  const std::string png = dir.File("misnamed.png");
  fs::copy_file(tif, png);
  Result<Tile> t = ReadImageTile(png, false);
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(Contains(t.status().message(), png + ": cannot read image as png: ")) << t.status().message();
}

TEST(ImageTileTest, ExtensionWithoutAReaderIsRefusedBeforeReading) {
  TempDir dir;
  const std::string tif = dir.File("real.tif");
  WriteImage(tif, 2, 2, 1, OIIO::TypeDesc::UINT16, std::vector<uint16_t>{1, 2, 3, 4});
  // Readers that do not read heightmaps are not chosen either: camera
  // photographs (LibRaw) and OIIO's "null" reader, which opens anything.
  for (const char* name : {"heights.xyz", "heights", "heights.dng", "heights.CR2", "heights.null"}) {
    const std::string path = dir.File(name);
    fs::copy_file(tif, path);
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_FALSE(t.ok()) << name;
    EXPECT_EQ(t.status().code(), StatusCode::kInvalidArgument);
    const std::string& msg = t.status().message();
    EXPECT_TRUE(Contains(msg, path + ": no image reader for ")) << msg;
    EXPECT_TRUE(Contains(msg, "images are chosen by extension")) << msg;
  }
  Result<Tile> t = ReadImageTile(dir.File("heights.xyz"), false);
  EXPECT_TRUE(Contains(t.status().message(), "'.xyz' files")) << t.status().message();
  t = ReadImageTile(dir.File("heights"), false);
  EXPECT_TRUE(Contains(t.status().message(), "a file without an extension")) << t.status().message();
}

// "And what else it reads" (the spec): formats besides PNG, TIFF and EXR
// load sample for sample, each at its own depth.
TEST(ImageTileTest, OtherFormatsLoadSampleForSample) {
  TempDir dir;
  const int width = 7, height = 5;
  std::vector<uint16_t> ramp(size_t(width) * height);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = uint16_t(i * 1811 % 65536);
  struct Case {
    const char* name;
    OIIO::TypeDesc type;
    SampleType loaded;
    double scale;  // a written 16-bit sample's value as loaded
  };
  for (const Case& c : {Case{"h.bmp", OIIO::TypeDesc::UINT8, SampleType::kU8, 1.0 / 257},
                        Case{"h.tga", OIIO::TypeDesc::UINT8, SampleType::kU8, 1.0 / 257},
                        Case{"h.fits", OIIO::TypeDesc::FLOAT, SampleType::kF32, 1.0 / 65535},
                        Case{"h.zfile", OIIO::TypeDesc::FLOAT, SampleType::kF32, 1.0 / 65535}}) {
    const std::string path = dir.File(c.name);
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(width, height, 1, c.type))) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, ramp.data())) << out->geterror();
    ASSERT_TRUE(out->close());
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_TRUE(t.ok()) << t.status().message();
    EXPECT_EQ(t->type(), c.loaded) << c.name;
    ASSERT_EQ(t->width(), width);
    ASSERT_EQ(t->height(), height);
    size_t wrong = 0;
    for (int r = 0; r < height; ++r) {
      for (int col = 0; col < width; ++col) {
        const double expected = ramp[size_t(r) * width + size_t(col)] * c.scale;
        const double tolerance = c.loaded == SampleType::kF32 ? 1e-6 : 0.5;  // 8 bits: rounded
        wrong += std::abs(t->RawAt(r, col) - expected) > tolerance;
      }
    }
    EXPECT_EQ(wrong, 0u) << c.name;
  }
  // A 16-bit PGM written by hand (OpenImageIO 2.4's PNM writer scrambles 16-bit samples): big-endian.
  // Its reader rescales through float and truncates, so 61574 comes back as 61573: within one unit,
  // as README.md says.
  std::string pgm = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n65535\n";
  for (uint16_t v : ramp) pgm += {char(v >> 8), char(v & 0xFF)};
  Result<Tile> t = ReadImageTile(dir.Write("h.pgm", pgm), false);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->type(), SampleType::kU16);
  size_t wrong = 0;
  for (int r = 0; r < height; ++r) {
    for (int col = 0; col < width; ++col) {
      const double expected = ramp[size_t(r) * width + size_t(col)];
      wrong += t->RawAt(r, col) > expected || t->RawAt(r, col) < expected - 1;
    }
  }
  EXPECT_EQ(wrong, 0u) << "h.pgm";
  EXPECT_EQ(t->RawAt(height - 1, width - 1), 61573);  // 61574 written: when OpenImageIO fixes this, say so
}

// OpenImageIO's BMP reader zero-fills an RLE image's claimed pixels at open:
// 1.3 GB for a 55-byte file (found by fuzz_other_image_tile). A header
// claiming more than its file can hold is refused before that; legal BMPs,
// top-down ones included, load.
TEST(ImageTileTest, BmpClaimingMoreThanItsFileHoldsIsRefusedAtOpen) {
  TempDir dir;
  const std::string good = dir.File("good.bmp");
  WriteImage(good, 5, 4, 1, OIIO::TypeDesc::UINT8, std::vector<uint8_t>(20, 9));
  ASSERT_TRUE(ReadImageTile(good, false).ok());
  const std::string bytes = FileBytes(good);
  const auto with_size = [&](int32_t width, int32_t height) {
    std::string b = bytes;
    for (int i = 0; i < 4; ++i) {
      b[18 + size_t(i)] = char(uint32_t(width) >> (8 * i));
      b[22 + size_t(i)] = char(uint32_t(height) >> (8 * i));
    }
    return b;
  };
  Result<Tile> top_down = ReadImageTile(dir.Write("top-down.bmp", with_size(5, -4)), false);
  EXPECT_TRUE(top_down.ok()) << top_down.status().message();
  // The fuzzer's input, less its selector byte: 1 x 1275068416 pixels, RLE.
  const std::string found_hex =
      "424d76000000000000003600000028000000010000000000004c010018000200000036000000280000000500000004002f"
      "2b263c373300";
  std::string found;
  for (size_t i = 0; i + 1 < found_hex.size(); i += 2) found += char(std::stoi(found_hex.substr(i, 2), nullptr, 16));
  struct Case {
    std::string name, bytes, why;
  };
  for (const Case& c : {Case{"found.bmp", found, "BMP header claims 1 x 1275068416 pixels (4864 MB), more than its "
                                                 "55 bytes can hold"},
                        Case{"wide.bmp", with_size(100000, -100000), "BMP header claims 100000 x 100000 pixels "}}) {
    const std::string path = dir.Write(c.name, c.bytes);
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_FALSE(t.ok()) << c.name;
    EXPECT_EQ(t.status().code(), StatusCode::kDataLoss) << c.name;
    EXPECT_TRUE(Contains(t.status().message(), path + ": " + c.why)) << t.status().message();
    EXPECT_FALSE(ProbeTile(path, std::nullopt).ok()) << c.name;
  }
}

// The readers that crashed the release server are refused by name, before
// they read a byte, even for valid files; the message says why and what to do.
TEST(ImageTileTest, ReadersThatCrashedAreRefusedByName) {
  TempDir dir;
  // A 3 x 2 grey ramp as RGB, written by OpenImageIO (under a lower-case
  // name, as its writers go by the extension too); "" or its error.
  const auto write_ramp = [&](const std::string& name, const std::string& path) -> std::string {
    const std::string written = dir.File("written-" + LowerAscii(name));
    auto out = OIIO::ImageOutput::create(written);
    if (!out) return OIIO::geterror();
    const uint8_t ramp[6] = {0, 40, 80, 120, 160, 200};
    uint8_t rgb[18];
    for (size_t k = 0; k < 18; ++k) rgb[k] = ramp[k / 3];
    if (!out->open(written, OIIO::ImageSpec(3, 2, 3, OIIO::TypeDesc::UINT8)) ||
        !out->write_image(OIIO::TypeDesc::UINT8, rgb) || !out->close()) {
      return out->geterror();
    }
    fs::rename(written, path);
    return "";
  };
  for (const char* name : {"h.ico", "h.gif", "h.iff", "h.sgi", "h.rla", "h.heic", "H.GIF", "h.dds"}) {
    const std::string path = dir.File(name);
    if (std::string(name) == "h.dds") {  // no DDS writer: the header of a 1 x 1 image
      std::string dds = "DDS " + std::string(124, '\0');
      dds[4] = 124, dds[12] = 1, dds[16] = 1;
      dir.Write(name, dds);
    } else if (std::string(name) == "h.heic") {
      // Only the file type box: OpenImageIO 2.4's HEIF writer reads past the
      // pixels it is given (AddressSanitizer: stack-buffer-overflow).
      dir.Write(name, std::string("\0\0\0\x18" "ftypheic\0\0\0\0" "mif1heic", 24));
    } else {
      ASSERT_EQ(write_ramp(name, path), "") << name;
    }
    Result<Tile> t = ReadImageTile(path, false);
    ASSERT_FALSE(t.ok()) << name;
    EXPECT_EQ(t.status().code(), StatusCode::kInvalidArgument) << name;
    const std::string& msg = t.status().message();
    EXPECT_TRUE(Contains(msg, path + ": '" + LowerAscii(fs::path(name).extension().string()) +
                                  "' files are not read as heightmaps: OpenImageIO 2.4's "))
        << msg;
    EXPECT_TRUE(Contains(msg, "; convert it to PNG, TIFF or EXR")) << msg;
    EXPECT_FALSE(ProbeTile(path, std::nullopt).ok()) << name;  // a lazy terrain's header read too
  }
}

// OIIO's create() takes a name it does not know as a file name and tries
// every reader on a file of that name in the working directory: an unknown
// extension must never reach it.
TEST(ImageTileTest, UnknownExtensionDoesNotDependOnTheWorkingDirectory) {
  TempDir dir;
  WriteImage(dir.File("real.tif"), 2, 2, 1, OIIO::TypeDesc::UINT16, std::vector<uint16_t>{1, 2, 3, 4});
  fs::copy_file(dir.File("real.tif"), dir.File("xyz"));  // what create("xyz") would find and open
  fs::copy_file(dir.File("real.tif"), dir.File("heights.xyz"));
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  Result<Tile> t = ReadImageTile(dir.File("heights.xyz"), false);
  fs::current_path(before);
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(Contains(t.status().message(), "no image reader for '.xyz' files")) << t.status().message();
}

TEST(ImageTileTest, ThirtyTwoBitIntegerTiffIsUnsupported) {
  TempDir dir;
  const std::string path = dir.File("int32.tif");
  WriteImage(path, 2, 2, 1, OIIO::TypeDesc::INT32, std::vector<int32_t>{1, 2, 3, 4});
  Result<Tile> t = ReadImageTile(path, false);
  ASSERT_FALSE(t.ok());
  const std::string& msg = t.status().message();
  EXPECT_TRUE(Contains(msg, path + ": int samples are not supported")) << msg;
  EXPECT_TRUE(Contains(msg, "8- or 16-bit unsigned, 16-bit signed, half or float")) << msg;
}

// RAW files: the bytes of a 3-wide, 2-high grid in each layout.
struct RawCase {
  const char* label;
  RawFormat::Type type;
  std::vector<uint8_t> bytes;
  SampleType sample_type;
  std::vector<double> values;  // row-major, north row first
};

class RawTileTest : public ::testing::TestWithParam<RawCase> {};

TEST_P(RawTileTest, DecodesEveryLayout) {
  const RawCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.Write("grid.raw", c.bytes);
  RawFormat format;
  format.type = c.type;
  format.width = 3;
  Result<Tile> t = ReadRawTile(path, format, false);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->type(), c.sample_type);
  ASSERT_EQ(t->width(), 3);
  ASSERT_EQ(t->height(), 2);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(t->RawAt(i / 3, i % 3), c.values[i]) << i;
}

std::vector<uint8_t> F32Bytes(std::initializer_list<float> v) {
  std::vector<uint8_t> out;
  for (float f : v) {
    const uint32_t u = std::bit_cast<uint32_t>(f);
    for (int b = 0; b < 4; ++b) out.push_back(uint8_t(u >> (8 * b)));
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(
    All, RawTileTest,
    ::testing::Values(
        RawCase{"u8", RawFormat::Type::kU8, {0, 1, 2, 253, 254, 255}, SampleType::kU8, {0, 1, 2, 253, 254, 255}},
        RawCase{"u16le", RawFormat::Type::kU16LE, {0x01, 0x00, 0x00, 0x01, 0xff, 0xff, 0x34, 0x12, 0, 0, 2, 0},
                SampleType::kU16, {1, 256, 65535, 0x1234, 0, 2}},
        RawCase{"u16be", RawFormat::Type::kU16BE, {0x00, 0x01, 0x01, 0x00, 0xff, 0xff, 0x12, 0x34, 0, 0, 0, 2},
                SampleType::kU16, {1, 256, 65535, 0x1234, 0, 2}},
        RawCase{"i16le", RawFormat::Type::kI16LE, {0x00, 0x80, 0xff, 0xff, 0x00, 0x00, 0xff, 0x7f, 0x2c, 0x01, 0xd4, 0xfe},
                SampleType::kI16, {-32768, -1, 0, 32767, 300, -300}},
        RawCase{"i16be", RawFormat::Type::kI16BE, {0x80, 0x00, 0xff, 0xff, 0x00, 0x00, 0x7f, 0xff, 0x01, 0x2c, 0xfe, 0xd4},
                SampleType::kI16, {-32768, -1, 0, 32767, 300, -300}},
        RawCase{"f32le", RawFormat::Type::kF32LE, F32Bytes({-1.5f, 0.0f, 1234.25f, 8848.86f, -430.5f, 1e-3f}),
                SampleType::kF32, {-1.5, 0.0, 1234.25, double(8848.86f), -430.5, double(1e-3f)}}),
    [](const ::testing::TestParamInfo<RawCase>& info) { return std::string(info.param.label); });

TEST(RawTileTest, SquareFromTheFileSizeAndFlipped) {
  TempDir dir;
  const std::string path = dir.Write("sq.r16", {1, 0, 2, 0, 3, 0, 4, 0});  // 2 x 2 u16le
  RawFormat format;
  format.type = RawFormat::Type::kU16LE;
  Result<Tile> t = ReadRawTile(path, format, true);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->width(), 2);
  EXPECT_EQ(t->height(), 2);
  EXPECT_EQ(t->RawAt(0, 0), 3);  // the file's last row is now north
  EXPECT_EQ(t->RawAt(1, 1), 2);
}

struct RawErrorCase {
  const char* label;
  size_t bytes;
  RawFormat::Type type;
  std::optional<int> width, height;
  std::string expected;  // after "<path>: "
};

class RawErrorTest : public ::testing::TestWithParam<RawErrorCase> {};

TEST_P(RawErrorTest, NamesTheFileAndTheSizes) {
  const RawErrorCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.Write("bad.raw", std::vector<uint8_t>(c.bytes, 7));
  RawFormat format;
  format.type = c.type;
  format.width = c.width;
  format.height = c.height;
  Result<Tile> t = ReadRawTile(path, format, false);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(t.status().message(), path + ": " + c.expected);
}

INSTANTIATE_TEST_SUITE_P(
    All, RawErrorTest,
    ::testing::Values(
        RawErrorCase{"odd_bytes", 9, RawFormat::Type::kU16LE, {}, {},
                     "9 bytes is not a whole number of u16le samples (2 bytes each)"},
        RawErrorCase{"not_square", 6, RawFormat::Type::kU8, {}, {},
                     "6 u8 samples (6 bytes) is not a square grid; give raw.width and raw.height"},
        RawErrorCase{"wrong_size", 10, RawFormat::Type::kU16BE, 2, 3, "expected 2 x 3 u16be = 12 bytes, file has 10"},
        RawErrorCase{"width_does_not_divide", 28, RawFormat::Type::kF32LE, 3, {},
                     "7 f32le samples do not divide into rows of raw.width = 3"},
        RawErrorCase{"empty", 0, RawFormat::Type::kU8, {}, {}, "file is empty"}),
    [](const ::testing::TestParamInfo<RawErrorCase>& info) { return std::string(info.param.label); });

TEST(RawTileTest, MissingFile) {
  TempDir dir;
  Result<Tile> t = ReadRawTile(dir.File("nope.raw"), RawFormat{}, false);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message(), dir.File("nope.raw") + ": no such file");
}

TEST(ReadTileTest, RawExtensionNeedsARawFormat) {
  TempDir dir;
  const std::string path = dir.Write("a.R16", {0, 0, 0, 0, 0, 0, 0, 0});
  Result<Tile> t = ReadTile(path, std::nullopt, false);
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(Contains(t.status().message(), path + ": RAW file needs a \"raw\" section")) << t.status().message();
  RawFormat format;
  format.type = RawFormat::Type::kU16BE;
  EXPECT_TRUE(ReadTile(path, format, false).ok());
}

}  // namespace
}  // namespace terrain
