// ReadImageTile on a .tif file holding the input: OpenImageIO and libtiff
// (not instrumented) decode it, then our CheckDeflateStreams reads the strip
// and tile sizes of a deflate TIFF from its directory and inflates each one
// (instrumented: a size taken from the file is never trusted).
#include <cstdint>

#include "fuzz_image_tile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const terrain::fuzz::TempFile file(".tif");
  return terrain::fuzz::ReadImageTileOf(file, data, size);
}
