#include "io/image_headers.h"

#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>

#include "io/file_check.h"

namespace terrain {

namespace {

constexpr char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr uint32_t kSingleTiled = 0x200;
constexpr uint32_t kMultipart = 0x1000;
// OpenEXR 3.1 reads names of up to 255 bytes whether or not the file sets its
// long-names flag (0x400), which only its writers heed.
constexpr size_t kNameLimit = 255;

// A NUL-terminated string of at most `limit` bytes at the stream's position
// into `out`; otherwise why not, for a message ("the file ends in it", ...).
const char* ReadName(std::ifstream& in, size_t limit, std::string* out) {
  out->clear();
  for (char c; in.get(c);) {
    if (c == '\0') return nullptr;
    if (out->size() == limit) return "is over 255 bytes";
    out->push_back(c);
  }
  return "is cut short by the file's end";
}

// A name from the file as it can stand in a message: bytes outside printable
// ASCII become '?'.
std::string Printable(std::string s) {
  for (char& c : s) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return s;
}

// The little-endian 32-bit field at `at` of `bytes`.
uint32_t Little32(const std::string& bytes, size_t at) {
  return uint32_t(uint8_t(bytes[at])) | uint32_t(uint8_t(bytes[at + 1])) << 8 | uint32_t(uint8_t(bytes[at + 2])) << 16 |
         uint32_t(uint8_t(bytes[at + 3])) << 24;
}

// The little-endian 32-bit field at the stream's position (OpenEXR's byte
// order on every machine).
bool ReadLittle32(std::ifstream& in, uint32_t* out) {
  std::string field(4, '\0');
  if (!in.read(field.data(), 4)) return false;
  *out = Little32(field, 0);
  return true;
}

// The bytes OpenEXR's C++ library reads for a value of `type`, given the
// value's bytes, when that does not depend on `size` alone: it reads fixed
// sizes and channel lists (to their empty name) whatever the size field says,
// and continues after what it read. -1 when the value is malformed.
int64_t ValueBytesRead(const std::string& type, const std::string& value) {
  static const std::map<std::string, int64_t, std::less<>> kFixed = {
      {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1}, {"deepImageState", 1},
      {"double", 8}, {"envmap", 1}, {"float", 4}, {"int", 4}, {"keycode", 28}, {"lineOrder", 1},
      {"m33f", 36}, {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"rational", 8}, {"tiledesc", 9},
      {"timecode", 8}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}};
  if (auto fixed = kFixed.find(type); fixed != kFixed.end()) return fixed->second;
  const int64_t size = int64_t(value.size());
  if (type == "chlist") {  // entries of a name, its NUL and 16 bytes, up to an empty name
    for (int64_t at = 0; at < size;) {
      const size_t end = value.find('\0', size_t(at));
      if (end == std::string::npos) return -1;
      if (int64_t(end) == at) return at + 1;
      at = int64_t(end) + 1 + 16;
    }
    return -1;
  }
  if (type == "preview") {  // width and height, then 4 bytes a pixel
    if (size < 8) return -1;
    const uint64_t pixels = uint64_t(Little32(value, 0)) * Little32(value, 4);  // < 2^64
    return pixels > uint64_t(size) ? -1 : int64_t(8 + 4 * pixels);
  }
  if (type == "stringvector") {  // strings, each after its 32-bit length, up to the size
    int64_t at = 0;
    while (at < size) {
      if (size - at < 4) return -1;
      const int32_t length = int32_t(Little32(value, size_t(at)));
      if (length < 0 || length > size - at - 4) return -1;
      at += 4 + length;
    }
    return at;
  }
  if (type == "floatvector") return size % 4 == 0 ? size : -1;
  return size;  // strings, and types it keeps as opaque bytes
}

// What one header claims, from the attributes OpenEXR sizes its buffers and
// offset table by.
struct PartClaim {
  bool has_window = false;
  int64_t x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double pixel_bytes = 0;      // the channels' bytes a pixel, sampling counted
  int compression = 3;         // ZIP, what OpenEXR takes when a header names none
  bool tiled = false;          // a single-part file's flag, or a part's type
  int64_t tile_width = 0, tile_height = 0;

  void Note(const std::string& name, const std::string& type, const std::string& value) {
    if (name == "dataWindow" && type == "box2i") {
      has_window = true;
      x_min = int32_t(Little32(value, 0)), y_min = int32_t(Little32(value, 4));
      x_max = int32_t(Little32(value, 8)), y_max = int32_t(Little32(value, 12));
    } else if (name == "channels" && type == "chlist") {
      for (size_t at = 0; at < value.size() && value[at] != '\0';) {
        at = value.find('\0', at) + 1;  // ValueBytesRead checked the layout
        const uint32_t kind = Little32(value, at), x_sampling = Little32(value, at + 8),
                       y_sampling = Little32(value, at + 12);
        const double samples = 1.0 / std::max(1.0, double(int32_t(x_sampling))) /
                               std::max(1.0, double(int32_t(y_sampling)));
        pixel_bytes += (kind == 1 ? 2 : 4) * samples;  // half, else uint or float
        at += 16;
      }
    } else if (name == "compression" && type == "compression") {
      compression = uint8_t(value[0]);
    } else if (name == "tiles" && type == "tiledesc") {
      tile_width = Little32(value, 0), tile_height = Little32(value, 4);
    } else if (name == "type" && type == "string") {
      tiled = value.find("tile") != std::string::npos;  // "tiledimage", "deeptile"
    }
  }
};

// Scanlines a block of each compression (NONE, RLE, ZIPS, ZIP, PIZ, PXR24,
// B44, B44A, DWAA, DWAB); OpenEXR refuses any other.
int LinesPerBlock(int compression) {
  constexpr int kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return compression >= 0 && compression < 10 ? kLines[compression] : 256;
}

Status CheckExrHeaders(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound(path + ": cannot open");
  in.seekg(0, std::ios::end);
  const int64_t file_bytes = int64_t(in.tellg());
  in.seekg(0);
  char magic[4];
  uint32_t version = 0;
  if (!in.read(magic, 4) || std::memcmp(magic, kMagic, 4) != 0) {
    return DataLoss(path + ": not an OpenEXR file (no magic number)");
  }
  if (!ReadLittle32(in, &version)) return DataLoss(path + ": OpenEXR file ends in its version");
  const bool multipart = version & kMultipart;
  // A header is attributes up to an empty name; a multi-part file's headers
  // follow each other up to an empty header.
  std::string name, type, value;
  double blocks = 0;  // of every part: each needs 8 bytes of offset table
  for (int header = 0;; ++header) {
    int attributes = 0;
    PartClaim claim;
    claim.tiled = !multipart && (version & kSingleTiled);
    for (;; ++attributes) {
      if (const char* why = ReadName(in, kNameLimit, &name)) {
        return DataLoss(path + ": OpenEXR header " + std::to_string(header) + ": the name of attribute " +
                        std::to_string(attributes + 1) + " " + why);
      }
      if (name.empty()) break;
      if (const char* why = ReadName(in, kNameLimit, &type)) {
        return DataLoss(path + ": OpenEXR attribute '" + Printable(name) + "': its type name " + why);
      }
      uint32_t field = 0;
      if (!ReadLittle32(in, &field)) {
        return DataLoss(path + ": OpenEXR attribute '" + Printable(name) + "' ends in its size");
      }
      const int64_t size = int32_t(field), left = file_bytes - int64_t(in.tellg());
      if (size < 0 || size > left) {
        return DataLoss(path + ": OpenEXR attribute '" + Printable(name) + "' (" + Printable(type) + ") claims " +
                        std::to_string(size) +
                        " bytes; the file has " + std::to_string(left) + " left");
      }
      value.resize(size_t(size));
      in.read(value.data(), size);
      if (ValueBytesRead(type, value) != size) {
        return DataLoss(path + ": OpenEXR attribute '" + Printable(name) + "' is not a well-formed " + Printable(type) +
                        " of " +
                        std::to_string(size) + " bytes");
      }
      claim.Note(name, type, value);
    }
    if (attributes == 0) return Status::Ok();  // the end of a multi-part file's headers
    if (claim.has_window) {
      // At open, OpenEXR reads every part's offset table, one 8-byte offset
      // a block, and allocates a block's buffer for the part OpenImageIO
      // opens, the first: a 257-byte file's window asked for 2 GB. The
      // tables are in the file; the block must be within what it can hold.
      // (The whole image is checked once it is open: CheckReadBuffers.)
      const std::string part = multipart ? "part " + std::to_string(header) + "'s " : "";
      if (claim.x_min > claim.x_max || claim.y_min > claim.y_max) {
        return DataLoss(path + ": OpenEXR " + part + "data window (" + std::to_string(claim.x_min) + ", " +
                        std::to_string(claim.y_min) + ") - (" + std::to_string(claim.x_max) + ", " +
                        std::to_string(claim.y_max) + ") is empty");
      }
      const int64_t width = claim.x_max - claim.x_min + 1, height = claim.y_max - claim.y_min + 1;
      const int64_t block_width = claim.tiled ? claim.tile_width : width;
      const int64_t block_height = claim.tiled ? claim.tile_height : LinesPerBlock(claim.compression);
      if (block_width < 1 || block_height < 1) {
        return DataLoss(path + ": OpenEXR " + part + "tiles of " + std::to_string(block_width) + " x " +
                        std::to_string(block_height) + " samples are out of range");
      }
      const int64_t across = (width + block_width - 1) / block_width, down = (height + block_height - 1) / block_height;
      const std::string window = path + ": OpenEXR " + part + "data window of " + std::to_string(width) + " x " +
                                 std::to_string(height) + " samples ";
      blocks += double(across) * double(down);  // each < 2^32 + 1
      if (blocks * 8 > double(file_bytes)) {
        return DataLoss(window + "needs " + std::to_string(int64_t(blocks * 8 / (1 << 20))) +
                        " MB of offset tables, more than its " + std::to_string(file_bytes) + " bytes hold");
      }
      const bool dwa = claim.compression == 8 || claim.compression == 9;
      const double block_bytes = claim.pixel_bytes * double(block_width) * double(block_height);
      if (header == 0 &&
          block_bytes > MostImageBytesAFileHolds(double(file_bytes), dwa ? kMostBytesAByteDwa : kMostBytesAByte)) {
        return DataLoss(window + "is read in blocks of " + std::to_string(int64_t(block_bytes / (1 << 20))) +
                        " MB, more than its " + std::to_string(file_bytes) + " bytes can hold");
      }
    }
    if (!multipart) return Status::Ok();
  }
}

// A BMP's claimed pixels, at four bytes each (its reader widens palettes to
// RGB and keeps alpha), against what its file can hold.
Status CheckBmpHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound(path + ": cannot open");
  std::string header(26, '\0');
  if (!in.read(header.data(), 26)) return Status::Ok();  // too short for a size: the reader says what is wrong
  in.seekg(0, std::ios::end);
  const int64_t file_bytes = int64_t(in.tellg());
  const uint32_t info_size = Little32(header, 14);
  int64_t width = 0, height = 0;
  if (info_size == 12) {  // BITMAPCOREHEADER: 16-bit sizes
    width = uint16_t(uint8_t(header[18]) | uint8_t(header[19]) << 8);
    height = uint16_t(uint8_t(header[20]) | uint8_t(header[21]) << 8);
  } else {  // BITMAPINFOHEADER and its successors; a height below zero is top-down
    width = int32_t(Little32(header, 18));
    height = int32_t(Little32(header, 22));
  }
  const double claimed = 4.0 * double(std::abs(width)) * double(std::abs(height));
  if (claimed > MostImageBytesAFileHolds(double(file_bytes))) {
    return DataLoss(path + ": BMP header claims " + std::to_string(std::abs(width)) + " x " +
                    std::to_string(std::abs(height)) + " pixels (" + std::to_string(int64_t(claimed / (1 << 20))) +
                    " MB), more than its " + std::to_string(file_bytes) + " bytes can hold");
  }
  return Status::Ok();
}

}  // namespace

Status CheckImageHeader(const std::string& path, const std::string& format) {
  if (format == "openexr") return CheckExrHeaders(path);
  if (format == "bmp") return CheckBmpHeader(path);
  return Status::Ok();
}

}  // namespace terrain
