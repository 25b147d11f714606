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

// The most bytes of samples an image file of `file_bytes` can hold, at
// `bytes_a_byte` of samples for each byte of file. Deflate gives at most
// 1032 and TIFF's LZW about 1300, so 2048 serves every format but one: EXR's
// DWAA and DWAB, which packed flat 4096 x 4096 images at 3538-19124 bytes a
// byte (measured by a review), take 32768. A header claiming more is refused
// before anything is allocated for it (a 356-byte TIFF claimed 67108864 x 251
// samples, found by fuzz_tiff_tile). The 256 MB allowance keeps any small
// file's claim legal.
constexpr double kMostBytesAByte = 2048;
constexpr double kMostBytesAByteDwa = 32768;
inline double MostImageBytesAFileHolds(double file_bytes, double bytes_a_byte = kMostBytesAByte) {
  return 256.0 * (1 << 20) + bytes_a_byte * file_bytes;
}

}  // namespace terrain
