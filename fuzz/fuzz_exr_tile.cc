// ReadImageTile on a .exr file holding the input: OpenImageIO and OpenEXR
// (not instrumented) decode it, in scanlines or tiles, with a data window
// that may start anywhere; our side reads the first channel out of the
// decoded bands.
#include <cstdint>

#include "fuzz_image_tile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const terrain::fuzz::TempFile file(".exr");
  return terrain::fuzz::ReadImageTileOf(file, data, size);
}
