// The check every loader makes before it opens a file it was named.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include "core/status.h"

namespace terrain {

// OK when `path` is a regular file (after symlinks). Otherwise one message
// naming it: missing, a folder, or not a regular file at all. A FIFO, which
// every image library would wait on forever, is refused here; `what` says
// what the file should have been ("tile file", "manifest file", "GeoTIFF").
inline Status CheckRegularFile(const std::string& path, const char* what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) return InvalidArgument(path + ": " + ec.message());
  if (!fs::exists(st)) return NotFound(path + ": no such file");
  if (fs::is_directory(st)) return InvalidArgument(path + ": is a folder, not a " + what);
  if (!fs::is_regular_file(st)) {
    return InvalidArgument(path + ": is not a regular file (a FIFO, socket or device cannot be a " + what + ")");
  }
  return Status::Ok();
}

// The most bytes of samples an image file of `file_bytes` can hold. No codec
// an image file uses gives more than about 1300 bytes a byte (deflate 1032,
// TIFF's LZW about 1300), so a header claiming more is refused before
// anything is allocated for it (a 356-byte TIFF claimed 67108864 x 251
// samples, found by fuzz_tiff_tile). The 256 MB allowance keeps any small
// file's claim legal.
inline double MostImageBytesAFileHolds(double file_bytes) { return 256.0 * (1 << 20) + 2048 * file_bytes; }

}  // namespace terrain
