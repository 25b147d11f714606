// The image-tile fuzz targets' one step: the input as a file of the target's
// extension, read by ReadImageTile; an error must say something and a tile
// must have samples. (Only the io targets include it: fuzz_util.h's service
// pieces stay out of them.)
#pragma once

#include <cstdint>
#include <optional>

#include "io/tile_reader.h"
#include "fuzz_util.h"

namespace terrain::fuzz {

inline int ReadImageTileOf(const TempFile& file, const uint8_t* data, size_t size) {
  file.Write(data, size);
  // Past 4 M samples the header alone: under ASan each band's read poisons a
  // chunk of 64 MB or more that OpenImageIO allocates and frees, so a narrow
  // image of 3.6 M rows took 4 s and its mutations passed the 10 s timeout
  // (the release build reads it at once). tests/unit holds the larger claims.
  if (auto header = ProbeTile(file.path(), std::nullopt); header.ok()) {
    if (int64_t(header->width) * header->height > (int64_t(1) << 22)) return 0;
  }
  const bool flip = size > 0 && (data[size - 1] & 1);
  auto tile = ReadImageTile(file.path(), flip);
  if (!tile.ok()) {
    FUZZ_CHECK(!tile.status().message().empty(), "an error without a message");
    return 0;
  }
  const Tile& t = tile.value();
  FUZZ_CHECK(t.width() >= 1 && t.height() >= 1, "%d x %d tile", t.width(), t.height());
  return 0;
}

}  // namespace terrain::fuzz
