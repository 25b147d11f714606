// ReadImageTile (OpenImageIO) on a .png file holding the input. OpenImageIO
// itself is not instrumented, so coverage guides only our side of it; ASan
// still sees every allocation and our reads of the decoded samples.
#include <cstdint>

#include "fuzz_image_tile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const terrain::fuzz::TempFile file(".png");
  return terrain::fuzz::ReadImageTileOf(file, data, size);
}
