// Surface::Create's validation: every bad spec or tile set is refused with
// kInvalidArgument and a message that says what is wrong; good ones build.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/surface.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// A valid 2x2 world of 3x3 u16 tiles; each case breaks one thing.
struct Input {
  SurfaceSpec spec;
  std::vector<std::optional<Tile>> tiles;
};

Input Valid() {
  Input in;
  in.spec.layout = Layout(2, 2, 3, 3);
  RawGrid grid{5, 5, std::vector<double>(25, 100.0)};
  in.tiles = CutIntoTiles(grid, SampleType::kU16, in.spec.layout);
  return in;
}

struct CreateCase {
  const char* what;
  std::function<void(Input&)> breaks;
  const char* message_part;  // must appear in the error message
};

const CreateCase kBad[] = {
    {"spacing_x 0", [](Input& in) { in.spec.frame.spacing_x = 0; }, "spacing"},
    {"spacing_x negative", [](Input& in) { in.spec.frame.spacing_x = -1; }, "spacing"},
    {"spacing_x NaN", [](Input& in) { in.spec.frame.spacing_x = std::nan(""); }, "spacing"},
    {"spacing_x inf", [](Input& in) { in.spec.frame.spacing_x = kInf; }, "spacing"},
    {"spacing_z 0", [](Input& in) { in.spec.frame.spacing_z = 0; }, "spacing"},
    {"spacing_z negative", [](Input& in) { in.spec.frame.spacing_z = -2.5; }, "spacing"},
    {"spacing_z NaN", [](Input& in) { in.spec.frame.spacing_z = std::nan(""); }, "spacing"},
    {"origin NaN", [](Input& in) { in.spec.frame.origin_x = std::nan(""); }, "origin"},
    {"origin inf", [](Input& in) { in.spec.frame.origin_z = -kInf; }, "origin"},
    {"scale NaN", [](Input& in) { in.spec.encoding.scale = std::nan(""); }, "scale"},
    {"offset inf", [](Input& in) { in.spec.encoding.offset = kInf; }, "offset"},
    // Finite scale, heights past doubles: 100 * 1e308 (a manifest's height.scale).
    {"scale past doubles",
     [](Input& in) {
       in.spec.encoding.scale = 1e308;
       in.spec.encoding.normalize = false;
     },
     "height.scale"},
    {"zero tile rows", [](Input& in) { in.spec.layout.tile_rows = 0; }, "1 x 1 tiles"},
    {"negative tile cols", [](Input& in) { in.spec.layout.tile_cols = -1; }, "1 x 1 tiles"},
    {"tile_width 1", [](Input& in) { in.spec.layout.tile_width = 1; }, "at least 2 x 2"},
    {"tile_height 1", [](Input& in) { in.spec.layout.tile_height = 1; }, "at least 2 x 2"},
    {"tile_width 0", [](Input& in) { in.spec.layout.tile_width = 0; }, "at least 2 x 2"},
    {"too few tiles", [](Input& in) { in.tiles.pop_back(); }, "expected 4 tile slots, got 3"},
    {"too many tiles", [](Input& in) { in.tiles.push_back(std::nullopt); }, "expected 4 tile slots, got 5"},
    {"no tiles", [](Input& in) { in.tiles.clear(); }, "expected 4 tile slots, got 0"},
    {"tile too narrow",
     [](Input& in) { in.tiles[1] = MakeTile(SampleType::kU16, 2, 3, std::vector<double>(6, 100.0), "narrow.png"); },
     "narrow.png: tile is 2 x 3 samples, expected 3 x 3"},
    {"tile too tall",
     [](Input& in) { in.tiles[3] = MakeTile(SampleType::kU16, 3, 4, std::vector<double>(12, 100.0), "tall.png"); },
     "tall.png: tile is 3 x 4 samples"},
    {"mixed sample types",
     [](Input& in) { in.tiles[2] = MakeTile(SampleType::kF32, 3, 3, std::vector<double>(9, 100.0), "float.exr"); },
     "float.exr: tile holds f32 samples but tiles/r0_c0.png holds u16"},
    {"world wider than 2^31 samples",
     [](Input& in) {
       in.spec.layout = Layout(1, 1 << 20, 1 << 12, 2);
       in.tiles.clear();
     },
     "too large"},
};

TEST(SurfaceCreate, RefusesBadInputWithAMessageThatSaysWhy) {
  for (const CreateCase& c : kBad) {
    SCOPED_TRACE(c.what);
    Input in = Valid();
    c.breaks(in);
    Result<Surface> s = Surface::Create(in.spec, std::move(in.tiles));
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.status().code(), StatusCode::kInvalidArgument);
    EXPECT_TRUE(Contains(s.status().message(), c.message_part)) << s.status().message();
  }
}

TEST(SurfaceCreate, AcceptsTheValidBaseAndReportsItsShape) {
  Input in = Valid();
  Result<Surface> s = Surface::Create(in.spec, std::move(in.tiles));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->rows(), 5);
  EXPECT_EQ(s->cols(), 5);
  EXPECT_EQ(s->sample_type(), SampleType::kU16);
  EXPECT_EQ(s->sample_bytes(), 4u * 9u * 2u);
  EXPECT_NEAR(s->min_height(), 100.0 / 65535.0, 1e-15);
}

TEST(SurfaceCreate, HolesDoNotCountAsWrongSizeOrType) {
  Input in = Valid();
  in.tiles[0] = std::nullopt;
  in.tiles[3] = std::nullopt;
  Result<Surface> s = Surface::Create(in.spec, std::move(in.tiles));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->sample_bytes(), 2u * 9u * 2u);
}

// The tile-count message multiplied tile_rows * tile_cols in int: 50000 x
// 50000 layouts overflowed it before 8bc2b31 (undefined behaviour; the message
// said "expected -1794967296 tile slots"). Regression test.
TEST(SurfaceCreate, TileCountMessageDoesNotOverflowForHugeLayouts) {
  SurfaceSpec spec;
  spec.layout = Layout(50000, 50000, 2, 2);  // 50001 x 50001 samples: within the size limit
  Result<Surface> s = Surface::Create(spec, {});
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.status().message(), "expected 2500000000 tile slots")) << s.status().message();
}

}  // namespace
}  // namespace terrain::testing
