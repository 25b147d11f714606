// ReadImageTile on the image formats OpenImageIO reads besides PNG, TIFF and
// EXR (which have targets of their own): the input's first byte picks the
// extension, the rest is the file. OpenImageIO's readers are not
// instrumented; ASan still sees our reads of what they decode, and their
// crashes. Not in CI's list (docs/reliability.md): what it finds is in those
// readers, and each find is a decision about the format.
#include <cstdint>
#include <memory>

#include "fuzz_image_tile.h"

namespace {

constexpr const char* kExtensions[] = {".bmp", ".tga", ".pgm", ".hdr", ".dds",  ".psd", ".sgi",  ".jpg",
                                       ".gif", ".webp", ".ico", ".fits", ".iff", ".rla", ".pic",  ".dpx",
                                       ".cin", ".zfile", ".jp2", ".heic", ".pfm", ".ptex", ".vdb", ".dcm"};
constexpr size_t kFormats = sizeof(kExtensions) / sizeof(kExtensions[0]);

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static std::unique_ptr<terrain::fuzz::TempFile> files[kFormats];
  if (size < 1) return 0;
  const size_t format = data[0] % kFormats;
  if (!files[format]) files[format] = std::make_unique<terrain::fuzz::TempFile>(kExtensions[format]);
  return terrain::fuzz::ReadImageTileOf(*files[format], data + 1, size - 1);
}
