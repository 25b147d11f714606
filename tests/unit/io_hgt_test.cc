// SRTM .hgt folders (API.md section 2): tiles written here as big-endian int16
// grids with a pattern defined on the global 3 arc-second (or 1 arc-second)
// lattice, so that neighbouring tiles agree on their shared edges, then read
// back through LoadTerrains at known latitudes and longitudes (x = lon,
// z = lat).
#include <gtest/gtest.h>

#include "unit/temp_dir.h"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "io/hgt_folder.h"
#include "io/terrain_loader.h"

namespace terrain {
namespace {

namespace fs = std::filesystem;


// Each test's files live in a fresh temp folder.
struct TempDir : testing::TempDir {
  TempDir() : testing::TempDir("terrain_io_hgt") {}
};

// Height of the global lattice point (lat_index, lon_index), where
// lat = lat_index / per_degree and lon = lon_index / per_degree. Never the void.
int16_t Pattern(int64_t lat_index, int64_t lon_index) {
  const int64_t v = (lat_index * 7 + lon_index * 13) % 9000;
  return int16_t(v < 0 ? v + 9000 - 4000 : v - 4000);  // -4000..4999
}

// Writes the SRTM tile whose south-west corner is (lat, lon), `size` samples a
// side, row 0 north, big-endian. `value` gets the global lattice indices.
void WriteHgt(const std::string& path, int lat, int lon, int size,
              const std::function<int16_t(int64_t, int64_t)>& value = Pattern) {
  const int64_t per = size - 1;
  std::string bytes;
  bytes.reserve(size_t(size) * size * 2);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      const uint16_t u = uint16_t(value((lat + 1) * per - r, lon * per + c));
      bytes.push_back(char(u >> 8));
      bytes.push_back(char(u & 0xFF));
    }
  }
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string In(const std::string& folder, const std::string& file) { return (fs::path(folder) / file).string(); }

Result<std::shared_ptr<const Terrain>> LoadOne(const std::string& path) {
  auto all = LoadTerrains(path);
  if (!all.ok()) return all.status();
  if (all->size() != 1) return InvalidArgument("expected one terrain, got " + std::to_string(all->size()));
  return (*all)[0];
}

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The height at a lat/lon through the terrain's own geo frame.
HeightQuery AtLatLon(const Terrain& t, double lat, double lon) {
  double x = 0, z = 0;
  EXPECT_TRUE(t.frame->ToLocal(lat, lon, &x, &z));
  return t.surface.Height(x, z);
}

constexpr int k3 = 1201;  // 3 arc-second tile side
constexpr int k1 = 3601;  // 1 arc-second tile side

TEST(HgtFolderTest, TwoAdjacentTilesAreOneGeographicWorld) {
  TempDir tmp;
  const std::string dir = tmp.Folder("srtm");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  WriteHgt(In(dir, "N36W084.hgt"), 36, -84, k3);
  std::ofstream(In(dir, "README.txt")) << "not a tile";  // other files are ignored

  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  const Terrain& terrain = **t;
  const Surface& s = terrain.surface;
  EXPECT_EQ(terrain.name, "srtm");
  ASSERT_TRUE(terrain.geo.has_value());
  EXPECT_EQ(terrain.geo->type, GeoSpec::Type::kGeographic);
  ASSERT_TRUE(terrain.frame);
  EXPECT_EQ(s.sample_type(), SampleType::kI16);
  EXPECT_EQ(s.rows(), 1201);
  EXPECT_EQ(s.cols(), 2401);  // the shared column counted once
  EXPECT_DOUBLE_EQ(s.spec().frame.spacing_x, 1.0 / 1200);
  EXPECT_DOUBLE_EQ(s.spec().frame.spacing_z, 1.0 / 1200);
  const Bounds b = s.bounds();
  EXPECT_NEAR(b.min_x, -85, 1e-12);
  EXPECT_NEAR(b.max_x, -83, 1e-9);
  EXPECT_NEAR(b.min_z, 36, 1e-9);
  EXPECT_NEAR(b.max_z, 37, 1e-12);

  // Samples at known lat/lon: the tile corners (whole degrees, pixel-is-point),
  // the shared seam at lon -84, and points inside each tile.
  struct Probe { int64_t lat_i, lon_i; };  // 1/1200 degree units
  const std::vector<Probe> probes = {
      {36 * 1200, -85 * 1200}, {37 * 1200, -85 * 1200}, {36 * 1200, -83 * 1200}, {37 * 1200, -83 * 1200},
      {36 * 1200 + 600, -84 * 1200}, {37 * 1200, -84 * 1200}, {36 * 1200, -84 * 1200},
      {36 * 1200 + 1, -85 * 1200 + 1}, {36 * 1200 + 777, -84 * 1200 - 1}, {36 * 1200 + 1199, -84 * 1200 + 1},
      {36 * 1200 + 123, -83 * 1200 - 456}};
  for (const Probe& p : probes) {
    const double lat = double(p.lat_i) / 1200, lon = double(p.lon_i) / 1200;
    const HeightQuery q = s.Height(lon, lat);
    ASSERT_EQ(q.status, QueryStatus::kOk) << lat << "," << lon;
    EXPECT_NEAR(q.height, Pattern(p.lat_i, p.lon_i), 1e-6) << lat << "," << lon;
    const HeightQuery g = AtLatLon(terrain, lat, lon);
    ASSERT_EQ(g.status, QueryStatus::kOk);
    EXPECT_NEAR(g.height, Pattern(p.lat_i, p.lon_i), 1e-6);
  }
  // Inside a cell on its B-C diagonal (the cell centre): the mean of B and C.
  const int64_t li = 36 * 1200 + 500, lj = -84 * 1200 + 300;  // A = north-west corner
  const double b_h = Pattern(li, lj + 1), c_h = Pattern(li - 1, lj);
  const HeightQuery mid = s.Height((double(lj) + 0.5) / 1200, (double(li) - 0.5) / 1200);
  ASSERT_EQ(mid.status, QueryStatus::kOk);
  EXPECT_NEAR(mid.height, 0.5 * (b_h + c_h), 1e-6);

  EXPECT_EQ(s.Height(-85.01, 36.5).status, QueryStatus::kOutOfBounds);
  EXPECT_EQ(s.Height(-84.5, 37.01).status, QueryStatus::kOutOfBounds);
}

TEST(HgtFolderTest, NorthSouthNeighboursAndOtherHemispheres) {
  TempDir tmp;
  const std::string dir = tmp.Folder("south");
  WriteHgt(In(dir, "S01E010.hgt"), -1, 10, k3);
  WriteHgt(In(dir, "n00e010.HGT"), 0, 10, k3);  // letters and extension in either case
  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  const Surface& s = (*t)->surface;
  EXPECT_EQ(s.rows(), 2401);
  EXPECT_EQ(s.cols(), 1201);
  EXPECT_NEAR(s.bounds().max_z, 1, 1e-12);
  EXPECT_NEAR(s.bounds().min_z, -1, 1e-9);
  EXPECT_NEAR(s.bounds().min_x, 10, 1e-12);
  for (auto [lat_i, lon_i] : std::vector<std::pair<int64_t, int64_t>>{
           {0, 10 * 1200}, {0, 10 * 1200 + 555}, {-1200, 11 * 1200}, {1200, 10 * 1200}, {-7, 10 * 1200 + 3}, {9, 11 * 1200 - 2}}) {
    const HeightQuery q = AtLatLon(**t, double(lat_i) / 1200, double(lon_i) / 1200);
    ASSERT_EQ(q.status, QueryStatus::kOk) << lat_i << "," << lon_i;
    EXPECT_NEAR(q.height, Pattern(lat_i, lon_i), 1e-6);
  }
}

TEST(HgtFolderTest, VoidsAreNoData) {
  TempDir tmp;
  const std::string dir = tmp.Folder("voids");
  const int64_t void_lat = 36 * 1200 + 600, void_lon = -85 * 1200 + 600;
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3, [&](int64_t li, int64_t lj) {
    return li == void_lat && lj == void_lon ? int16_t(-32768) : Pattern(li, lj);
  });
  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  const Surface& s = (*t)->surface;
  const double lat = double(void_lat) / 1200, lon = double(void_lon) / 1200;
  EXPECT_EQ(s.Height(lon, lat).status, QueryStatus::kNoData);
  // Every triangle touching the void has no height; one cell further it has.
  EXPECT_EQ(s.Height(lon + 0.3 / 1200, lat + 0.3 / 1200).status, QueryStatus::kNoData);
  const HeightQuery near = s.Height(lon + 2.0 / 1200, lat);
  ASSERT_EQ(near.status, QueryStatus::kOk);
  EXPECT_NEAR(near.height, Pattern(void_lat, void_lon + 2), 1e-6);
  EXPECT_FALSE(std::isnan(s.min_height()));
  EXPECT_GE(s.min_height(), -4000);  // the void is not a height
}

TEST(HgtFolderTest, MissingTilesAreHoles) {
  TempDir tmp;
  const std::string dir = tmp.Folder("gap");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);  // south-west
  WriteHgt(In(dir, "N37W084.hgt"), 37, -84, k3);  // north-east
  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  const Surface& s = (*t)->surface;
  EXPECT_EQ(s.rows(), 2401);
  EXPECT_EQ(s.cols(), 2401);
  EXPECT_EQ(s.Height(-83.5, 36.5).status, QueryStatus::kNoData);  // N36W084 absent
  EXPECT_EQ(s.Height(-84.5, 37.5).status, QueryStatus::kNoData);  // N37W085 absent
  const HeightQuery sw = s.Height(-84.5, 36.5);
  ASSERT_EQ(sw.status, QueryStatus::kOk);
  EXPECT_NEAR(sw.height, Pattern(36 * 1200 + 600, -84 * 1200 - 600), 1e-6);
  const HeightQuery ne = s.Height(-83.25, 37.75);
  ASSERT_EQ(ne.status, QueryStatus::kOk);
  EXPECT_NEAR(ne.height, Pattern(37 * 1200 + 900, -83 * 1200 - 300), 1e-6);
}

TEST(HgtFolderTest, OneArcSecondTile) {
  TempDir tmp;
  const std::string dir = tmp.Folder("one");
  WriteHgt(In(dir, "N46E007.hgt"), 46, 7, k1);
  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  const Surface& s = (*t)->surface;
  EXPECT_EQ(s.rows(), 3601);
  EXPECT_EQ(s.cols(), 3601);
  EXPECT_DOUBLE_EQ(s.spec().frame.spacing_x, 1.0 / 3600);
  for (auto [lat_i, lon_i] : std::vector<std::pair<int64_t, int64_t>>{
           {46 * 3600, 7 * 3600}, {47 * 3600, 8 * 3600}, {46 * 3600 + 1801, 7 * 3600 + 17}}) {
    const HeightQuery q = AtLatLon(**t, double(lat_i) / 3600, double(lon_i) / 3600);
    ASSERT_EQ(q.status, QueryStatus::kOk);
    EXPECT_NEAR(q.height, Pattern(lat_i, lon_i), 1e-6);
  }
}

TEST(HgtFolderTest, NamedAfterTheFolder) {
  EXPECT_EQ(TerrainNameFrom("My DEM_2"), "my-dem_2");  // '_' and '-' are name characters
  EXPECT_EQ(TerrainNameFrom("a-b_c"), "a-b_c");
  EXPECT_EQ(TerrainNameFrom("SRTM3.v2"), "srtm3-v2");
  EXPECT_EQ(TerrainNameFrom("H\xC3\xB6he"), "h-he");  // one '-' per UTF-8 character
  EXPECT_EQ(TerrainNameFrom(std::string(100, 'a')).size(), 64u);

  TempDir tmp;
  const std::string dir = tmp.Folder("My DEM_2");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  auto t = LoadOne(dir + "/");  // a trailing separator too
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ((*t)->name, "my-dem_2");
}

TEST(HgtFolderTest, AManifestInTheFolderWins) {
  TempDir tmp;
  const std::string dir = tmp.Folder("manifest");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  std::ofstream(In(dir, "terrain.json"))
      << R"({"name": "by-hand", "cell_spacing": 1, "file": "N36W085.hgt", "raw": {"type": "i16be"}})";
  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ((*t)->name, "by-hand");
  EXPECT_FALSE((*t)->geo.has_value());
}

TEST(HgtFolderTest, SuffixAfterTheTileNameIsAllowed) {
  TempDir tmp;
  const std::string dir = tmp.Folder("nasa");
  WriteHgt(In(dir, "N36W085.SRTMGL3.hgt"), 36, -85, k3);
  auto t = LoadOne(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_NEAR((*t)->surface.bounds().min_x, -85, 1e-12);
}

// Every error: one line, naming the offending file.
void ExpectOneLineError(const std::string& dir, const std::string& file, const std::string& part) {
  auto t = LoadTerrains(dir);
  ASSERT_FALSE(t.ok());
  const std::string& m = t.status().message();
  EXPECT_TRUE(Contains(m, In(dir, file))) << m;
  EXPECT_TRUE(Contains(m, part)) << m;
  EXPECT_FALSE(Contains(m, "\n")) << m;
}

TEST(HgtFolderTest, MixedResolutionsAreAnError) {
  TempDir tmp;
  const std::string dir = tmp.Folder("mixed");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  WriteHgt(In(dir, "N36W084.hgt"), 36, -84, k1);
  ExpectOneLineError(dir, "N36W084.hgt", "1 arc-second");
}

// A tile name that is not a readable file is an error naming it, not a
// silent hole (a dangling link, a FIFO, which would also block a read).
TEST(HgtFolderTest, AnEntryNamedLikeATileThatIsNotAFileIsAnError) {
  TempDir tmp;
  const std::string dangling = tmp.Folder("dangling");
  WriteHgt(In(dangling, "N36W085.hgt"), 36, -85, k3);
  std::filesystem::create_symlink(In(dangling, "gone.bin"), In(dangling, "N36W084.hgt"));
  ExpectOneLineError(dangling, "N36W084.hgt", "no such file");
  const std::string fifo = tmp.Folder("fifo");
  WriteHgt(In(fifo, "N36W085.hgt"), 36, -85, k3);
  ASSERT_EQ(mkfifo(In(fifo, "N36W084.hgt").c_str(), 0600), 0);
  ExpectOneLineError(fifo, "N36W084.hgt", "not a regular file");
}

TEST(HgtFolderTest, BadFileNameIsAnError) {
  TempDir tmp;
  const std::string dir = tmp.Folder("badname");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  WriteHgt(In(dir, "X36W085.hgt"), 36, -85, k3);
  ExpectOneLineError(dir, "X36W085.hgt", "not an SRTM tile name");
}

TEST(HgtFolderTest, OutOfRangeNamesAreAnError) {
  for (const char* name : {"N90E000.hgt", "S91E000.hgt", "N00E180.hgt", "N00W181.hgt", "N3W085.hgt", "N36W0855.hgt"}) {
    TempDir tmp;
    const std::string dir = tmp.Folder("range");
    WriteHgt(In(dir, name), 0, 0, k3);
    ExpectOneLineError(dir, name, "SRTM");
  }
}

TEST(HgtFolderTest, WrongSizeIsAnError) {
  TempDir tmp;
  const std::string dir = tmp.Folder("size");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  std::ofstream(In(dir, "N36W084.hgt"), std::ios::binary) << std::string(2 * 1200 * 1200, '\0');
  ExpectOneLineError(dir, "N36W084.hgt", "2880000 bytes is not an SRTM tile");
}

TEST(HgtFolderTest, SameTileTwiceIsAnError) {
  TempDir tmp;
  const std::string dir = tmp.Folder("twice");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  WriteHgt(In(dir, "n36w085.hgt"), 36, -85, k3);
  ExpectOneLineError(dir, "n36w085.hgt", "the same SRTM tile as");
}

TEST(HgtFolderTest, DisagreeingSeamNamesBothFiles) {
  TempDir tmp;
  const std::string dir = tmp.Folder("seam");
  WriteHgt(In(dir, "N36W085.hgt"), 36, -85, k3);
  WriteHgt(In(dir, "N36W084.hgt"), 36, -84, k3, [](int64_t li, int64_t lj) {
    return li == 36 * 1200 + 100 && lj == -84 * 1200 ? int16_t(1234) : Pattern(li, lj);
  });
  auto t = LoadTerrains(dir);
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(Contains(t.status().message(), "N36W085.hgt")) << t.status().message();
  EXPECT_TRUE(Contains(t.status().message(), "N36W084.hgt")) << t.status().message();
}

TEST(HgtFolderTest, ManifestOfAFolder) {
  TempDir tmp;
  const std::string dir = tmp.Folder("m");
  WriteHgt(In(dir, "N10E020.hgt"), 10, 20, k3);
  WriteHgt(In(dir, "N12E019.hgt"), 12, 19, k3);
  auto m = HgtFolderManifest(dir);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->tile_rows, 3);
  EXPECT_EQ(m->tile_cols, 2);
  EXPECT_EQ(m->tile_size, 1201);
  EXPECT_EQ(*m->origin_x, 19);
  EXPECT_EQ(*m->origin_z, 13);
  EXPECT_FALSE(m->rows_run_north);
  EXPECT_FALSE(m->encoding.normalize);
  EXPECT_EQ(*m->encoding.nodata, -32768);
  ASSERT_EQ(m->tiles.size(), 2u);
  EXPECT_EQ(m->tiles[0].row, 2);  // N10E020: southern row, eastern column
  EXPECT_EQ(m->tiles[0].col, 1);
  EXPECT_EQ(m->tiles[1].row, 0);  // N12E019: northern row, western column
  EXPECT_EQ(m->tiles[1].col, 0);
}

}  // namespace
}  // namespace terrain
