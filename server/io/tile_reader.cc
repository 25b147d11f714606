#include "io/tile_reader.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string_view>
#include <new>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "core/text.h"
#include "io/file_check.h"
#include "io/geotiff.h"
#include "io/image_headers.h"

namespace terrain {
namespace {

namespace fs = std::filesystem;

// Reverses the row order in place: a grid whose row 0 is south becomes the
// core's north-first grid.
template <typename Sample>
void FlipRows(Sample* samples, int width, int height) {
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(samples + ptrdiff_t(top) * width, samples + ptrdiff_t(top + 1) * width,
                     samples + ptrdiff_t(bottom) * width);
  }
}

// A decoded tile's samples, in pages of their own (an anonymous mapping)
// that go back to the system when the tile is freed. Through malloc, a lazy
// cache churning tiles under concurrent requests kept 40-80 MiB of freed
// tiles in glibc's per-thread arenas (tests/http/test_cache.py).
template <typename Sample>
class TileBuffer {
 public:
  static Result<TileBuffer> Make(size_t count, const std::string& path) {
    const size_t bytes = std::max<size_t>(count * sizeof(Sample), 1);
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return Unavailable(path + ": no memory for the tile: " + std::strerror(errno));
    TileBuffer b;
    b.count_ = count;
    b.owner_ = std::shared_ptr<void>(p, [bytes](void* q) { ::munmap(q, bytes); });
    return b;
  }
  Sample* data() const { return static_cast<Sample*>(owner_.get()); }
  size_t size() const { return count_; }
  Tile Into(SampleType type, int width, int height, const std::string& label) && {
    const void* d = owner_.get();
    return Tile(type, width, height, std::move(owner_), d, label);
  }

 private:
  size_t count_ = 0;
  std::shared_ptr<void> owner_;
};

// OIIO messages can span lines, and repeat one a scanline (a short TIFF
// strip gave megabytes); ours are one line of a readable length.
std::string OneLine(const std::string& s) {
  constexpr size_t kMost = 400;
  std::string out;
  for (char ch : s) {
    if (out.size() >= kMost) {
      out += " ...";
      break;
    }
    if (ch != '\n') out += ch;
    else if (!out.empty() && out.back() != ' ') out += "; ";
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out.empty() ? "unknown error" : out;
}

Status CheckExists(const std::string& path) { return CheckRegularFile(path, "tile file"); }

template <typename Sample>
Result<Tile> ReadImageAs(OIIO::ImageInput& in, const std::string& path, SampleType type, OIIO::TypeDesc as,
                         int width, int height, bool flip_rows) {
  Result<TileBuffer<Sample>> buffer = TileBuffer<Sample>::Make(size_t(width) * size_t(height), path);
  if (!buffer.ok()) return buffer.status();
  TileBuffer<Sample> samples = std::move(buffer).value();
  // Channel range [0, 1): OIIO writes only the height channel, straight into
  // the tile's own buffer. In bands, each checked before the next: OIIO keeps
  // one message (under 100 bytes) for every row or tile that fails and aborts
  // the process once they pass 16 MB (a 266-byte TIFF claiming 4 million rows
  // in one strip did, found by fuzz_tiff_tile). A band of strips is 65536 rows
  // or 64 MB of every channel, whichever is less: each call also allocates a
  // chunk of 64 MB or more, so narrow images want few, tall bands (3.6 million
  // rows of 10 samples in 1024-row bands timed out under ASan). A band of tiles
  // is 1024 rows or one row of tiles, and 256 tiles across.
  const OIIO::ImageSpec& spec = in.spec();
  const bool tiled = spec.tile_width > 0;
  // (Tile-aligned, or the image's edge: the sizes come from the header.)
  const int64_t tile_rows = std::max(spec.tile_height, 1);
  const int64_t all_channels_row = std::max<int64_t>(int64_t(spec.scanline_bytes(true)), 1);
  const int64_t strip_rows = std::clamp<int64_t>((int64_t(64) << 20) / all_channels_row, 1, 65536);
  const int band_rows =
      int(std::min<int64_t>(height, tiled ? std::max<int64_t>(1, 1024 / tile_rows) * tile_rows : strip_rows));
  const int band_cols = int(std::min<int64_t>(width, tiled ? 256 * int64_t(spec.tile_width) : width));
  constexpr int64_t kMaxInt = std::numeric_limits<int>::max();
  if (int64_t(spec.x) + width > kMaxInt || int64_t(spec.y) + height > kMaxInt || int64_t(spec.z) + 1 > kMaxInt) {
    return DataLoss(path + ": the image's origin (" + std::to_string(spec.x) + ", " + std::to_string(spec.y) +
                    ") puts its pixels out of range");
  }
  const OIIO::stride_t xstride = sizeof(Sample), ystride = OIIO::stride_t(sizeof(Sample)) * width;
  for (int64_t y = 0; y < height; y += band_rows) {
    const int y_end = int(std::min<int64_t>(height, y + band_rows));
    for (int64_t x = 0; x < width; x += band_cols) {
      const int x_end = int(std::min<int64_t>(width, x + band_cols));
      Sample* at = samples.data() + size_t(y) * size_t(width) + size_t(x);
      const int x0 = int(spec.x + x), x1 = spec.x + x_end, y0 = int(spec.y + y), y1 = spec.y + y_end;  // checked above
      const bool ok = tiled ? in.read_tiles(0, 0, x0, x1, y0, y1, spec.z, spec.z + 1, 0, 1, as, at, xstride, ystride)
                            : in.read_scanlines(0, 0, y0, y1, spec.z, 0, 1, as, at, xstride, ystride);
      // A decoder can return true yet have logged an error (e.g. a truncated
      // PNG); either way the tile is unusable, not silently zero-filled.
      if (!ok || in.has_error()) {
        return DataLoss(path + ": cannot read image: " + OneLine(in.geterror()));
      }
    }
  }
  // The TIFF decoders pass damaged deflate data as samples (CheckDeflateStreams).
  if (std::string_view(in.format_name()) == "tiff") TERRAIN_RETURN_IF_ERROR(CheckDeflateStreams(path));
  if (flip_rows) FlipRows(samples.data(), width, height);
  return std::move(samples).Into(type, width, height, path);
}

template <typename Sample>
Result<Tile> ReadRawAs(const std::string& path, std::ifstream& in, SampleType type, bool swap_bytes, int width,
                       int height, bool flip_rows) {
  Result<TileBuffer<Sample>> buffer = TileBuffer<Sample>::Make(size_t(width) * size_t(height), path);
  if (!buffer.ok()) return buffer.status();
  TileBuffer<Sample> samples = std::move(buffer).value();
  const std::streamsize bytes = std::streamsize(samples.size() * sizeof(Sample));
  in.read(reinterpret_cast<char*>(samples.data()), bytes);
  if (in.gcount() != bytes) {
    return DataLoss(path + ": read " + std::to_string(in.gcount()) + " of " + std::to_string(bytes) + " bytes");
  }
  if constexpr (sizeof(Sample) == 2) {
    if (swap_bytes) {
      Sample* p = samples.data();
      for (size_t k = 0; k < samples.size(); ++k) {
        const uint16_t u = std::bit_cast<uint16_t>(p[k]);
        p[k] = std::bit_cast<Sample>(uint16_t((u >> 8) | (u << 8)));
      }
    }
  }
  if (flip_rows) FlipRows(samples.data(), width, height);
  return std::move(samples).Into(type, width, height, path);
}

const char* RawTypeName(RawFormat::Type t) {
  switch (t) {
    case RawFormat::Type::kU8: return "u8";
    case RawFormat::Type::kU16LE: return "u16le";
    case RawFormat::Type::kU16BE: return "u16be";
    case RawFormat::Type::kI16LE: return "i16le";
    case RawFormat::Type::kI16BE: return "i16be";
    case RawFormat::Type::kF32LE: return "f32le";
  }
  return "?";
}

// The file's dimensions from `format` and its size, or why they do not fit.
Status RawDimensions(const std::string& path, const RawFormat& format, std::uintmax_t file_bytes,
                     size_t sample_bytes, int* width, int* height) {
  const std::string type = RawTypeName(format.type);
  if (file_bytes == 0) return DataLoss(path + ": file is empty");
  if (file_bytes % sample_bytes != 0) {
    return DataLoss(path + ": " + std::to_string(file_bytes) + " bytes is not a whole number of " + type +
                    " samples (" + std::to_string(sample_bytes) + " bytes each)");
  }
  const std::uintmax_t n = file_bytes / sample_bytes;
  constexpr std::uintmax_t kMaxSide = std::numeric_limits<int>::max();
  std::uintmax_t w = 0, h = 0;
  if (format.width && format.height) {
    w = std::uintmax_t(*format.width);
    h = std::uintmax_t(*format.height);
    if (w * h != n) {
      return DataLoss(path + ": expected " + std::to_string(w) + " x " + std::to_string(h) + " " + type + " = " +
                      std::to_string(w * h * sample_bytes) + " bytes, file has " + std::to_string(file_bytes));
    }
  } else if (format.width || format.height) {
    const std::uintmax_t given = std::uintmax_t(format.width ? *format.width : *format.height);
    if (n % given != 0) {
      return DataLoss(path + ": " + std::to_string(n) + " " + type + " samples do not divide into " +
                      (format.width ? "rows of raw.width = " : "raw.height = ") + std::to_string(given) +
                      (format.width ? "" : " rows"));
    }
    (format.width ? w : h) = given;
    (format.width ? h : w) = n / given;
  } else {
    w = h = std::uintmax_t(std::llround(std::sqrt(double(n))));
    while (w * w > n) --w, --h;
    while ((w + 1) * (w + 1) <= n) ++w, ++h;
    if (w * h != n) {
      return DataLoss(path + ": " + std::to_string(n) + " " + type + " samples (" + std::to_string(file_bytes) +
                      " bytes) is not a square grid; give raw.width and raw.height");
    }
  }
  if (w > kMaxSide || h > kMaxSide) return DataLoss(path + ": grid is too large");
  *width = int(w);
  *height = int(h);
  return Status::Ok();
}

// Readers of OpenImageIO 2.4 that crashed the release server (found by
// fuzz_other_image_tile), and how, for the message that refuses their files.
struct RefusedReader {
  const char* format;
  const char* why;
};
constexpr RefusedReader kRefusedReaders[] = {
    {"ico", "OpenImageIO 2.4's icon reader writes past its buffer, even on valid files"},
    {"gif", "OpenImageIO 2.4's GIF reader zero-fills what a header claims before it reads: 1.1 GB for a "
            "461-byte file"},
    {"iff", "OpenImageIO 2.4's IFF reader crashed on a 105-byte damaged file"},
    {"sgi", "OpenImageIO 2.4's SGI reader crashed on a 108-byte damaged file"},
    {"rla", "OpenImageIO 2.4's RLA reader aborted the process on a 928-byte damaged file"},
    {"heif", "OpenImageIO 2.4's HEIF reader (libheif) took 1.1 GB and 5.6 s on a 606-byte damaged file"},
    {"dds", "OpenImageIO 2.4's DDS reader died of SIGFPE on a 266-byte damaged file"},
};

struct ImageReader {
  std::string format;             // OpenImageIO's name for it
  const char* refused = nullptr;  // why it never reads a tile, if it does not
};

// OIIO's image readers by file extension ("tif" -> "tiff"), from its
// extension_list attribute ("tiff:tif,tiff,...;png:png;..."). Left out: the
// camera-photograph reader (LibRaw demosaics sensor data and, given a damaged
// file, allocated gigabytes), the video reader and OIIO's test reader
// ("null" opens anything as zeros); none of them reads a heightmap. The
// refused readers are kept, to name the reason.
const std::map<std::string, ImageReader>& ImageReadersByExtension() {
  static const std::map<std::string, ImageReader> readers = [] {
    std::map<std::string, ImageReader> by_extension;
    std::string list;
    OIIO::getattribute("extension_list", list);
    size_t begin = 0;
    while (begin < list.size()) {
      size_t end = list.find(';', begin);
      if (end == std::string::npos) end = list.size();
      const std::string entry = list.substr(begin, end - begin);
      begin = end + 1;
      const size_t colon = entry.find(':');
      if (colon == std::string::npos) continue;
      ImageReader reader{entry.substr(0, colon)};
      if (reader.format == "raw" || reader.format == "ffmpeg" || reader.format == "null" || reader.format == "term") {
        continue;
      }
      for (const RefusedReader& refused : kRefusedReaders) {
        if (reader.format == refused.format) reader.refused = refused.why;
      }
      size_t e = colon + 1;
      while (e < entry.size()) {
        size_t comma = entry.find(',', e);
        if (comma == std::string::npos) comma = entry.size();
        if (comma > e) by_extension.emplace(entry.substr(e, comma - e), reader);
        e = comma + 1;
      }
    }
    return by_extension;
  }();
  return readers;
}

// Opens an image for its heights and checks it has pixels to read.
//
// The reader is the one the extension names, with no fallback: given a file
// its own reader refuses, OIIO's open() tries every other format, and a
// damaged .png then decoded as a 17480 x 18701 camera RAW that asked LibRaw
// for 2.6 GB (found by fuzz_png_tile). A misnamed file is an error to fix,
// not a guess. The reader is created by its format name: given anything
// else, create() takes it for a file name and tries every format on it.
//
// Keeps RGBA values as stored: by default OIIO premultiplies colour by alpha,
// which would change the height channel of an image with alpha.
Status OpenHeightImage(const std::string& path, std::unique_ptr<OIIO::ImageInput>* out) {
  const std::string ext = LowerAscii(fs::path(path).extension().string());
  const auto& readers = ImageReadersByExtension();
  const auto reader = ext.size() > 1 ? readers.find(ext.substr(1)) : readers.end();
  if (reader != readers.end() && reader->second.refused) {
    return InvalidArgument(path + ": '" + ext + "' files are not read as heightmaps: " + reader->second.refused +
                           "; convert it to PNG, TIFF or EXR");
  }
  auto in = reader != readers.end() ? OIIO::ImageInput::create(reader->second.format) : nullptr;
  if (!in) {
    OIIO::geterror();  // clear create()'s message, if any; ours names the file
    return InvalidArgument(path + ": no image reader for " +
                           (ext.size() > 1 ? "'" + ext + "' files" : "a file without an extension") +
                           "; images are chosen by extension (.png, .tif, .exr, ...), RAW files are "
                           ".raw, .r16, .r32, .bin or .hgt");
  }
  TERRAIN_RETURN_IF_ERROR(CheckImageHeader(path, reader->second.format));
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageSpec opened;
  if (!in->open(path, opened, config)) {
    return DataLoss(path + ": cannot read image as " + in->format_name() + ": " + OneLine(in->geterror()));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 1 || spec.width < 1 || spec.height < 1) {
    return DataLoss(path + ": image has no pixels or no channels");
  }
  if (spec.depth > 1) return InvalidArgument(path + ": volume images (depth > 1) are not heightmaps");
  // OpenImageIO keeps a TIFF's 32-bit tile size in an int: TileWidth
  // 4294377488 became -589808 and its reader then divided by zero (SIGFPE,
  // found by fuzz_tiff_tile). A tile needs a positive width and height.
  if (spec.tile_width < 0 || spec.tile_height < 0 || spec.tile_depth < 0 ||
      (spec.tile_width > 0) != (spec.tile_height > 0)) {
    return DataLoss(path + ": tiles of " + std::to_string(uint32_t(spec.tile_width)) + " x " +
                    std::to_string(uint32_t(spec.tile_height)) + " samples are out of range");
  }
  *out = std::move(in);
  return Status::Ok();
}

// What OpenImageIO will allocate to read `spec`'s pixels, checked before it
// does (ReadImageTile; a header read alone allocates nothing).
Status CheckReadBuffers(const std::string& path, const OIIO::ImageSpec& spec) {
  // OpenImageIO 2.4 allocates what a header claims before it reads, rows or
  // tiles the image does not have included (found by fuzz_tiff_tile, on TIFFs
  // of 10 x 9 samples): a tile twice over, zero-filled (tiles 620 million
  // samples wide: 39 GB); and for strips a chunk of the height channel of 64 MB
  // or 256 rows, whichever is more, rounded up to a whole number of strips (64
  // rows if it names none): 39 GB for RowsPerStrip 1951596546, 8 GB for 9 rows
  // of 16 million samples. Refused: a tile over 64 MB and over four times the
  // whole image, or a chunk more than 256 MB past the image's rows. More rows a
  // strip than the image has is legal, and a large image in one strip loads.
  const double image_bytes = double(spec.image_bytes(true));
  const double channel_row_bytes = double(spec.width) * double(spec.channelformat(0).size());
  constexpr double kMiB = 1 << 20;
  std::error_code size_error;
  const double file_bytes = double(fs::file_size(path, size_error));
  const bool dwa = std::string(spec.get_string_attribute("compression")).starts_with("dwa");  // EXR's DWAA, DWAB
  if (!size_error && image_bytes > MostImageBytesAFileHolds(file_bytes, dwa ? kMostBytesAByteDwa : kMostBytesAByte)) {
    return DataLoss(path + ": claims " + std::to_string(spec.width) + " x " + std::to_string(spec.height) + " x " +
                    std::to_string(spec.nchannels) + " samples (" + std::to_string(int64_t(image_bytes / kMiB)) +
                    " MB), more than its " + std::to_string(int64_t(file_bytes)) + " bytes can hold");
  }
  if (spec.tile_width > 0) {
    const double tile_bytes = double(spec.tile_width) * double(std::max(spec.tile_height, 1)) *
                              double(std::max(spec.tile_depth, 1)) * double(spec.pixel_bytes(true));
    if (tile_bytes > 64 * kMiB && tile_bytes > 4 * image_bytes) {
      return DataLoss(path + ": a " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                      " image in tiles of " + std::to_string(spec.tile_width) + " x " +
                      std::to_string(spec.tile_height) + " samples of " + std::to_string(spec.nchannels) +
                      " channels, " + std::to_string(int64_t(tile_bytes / kMiB)) + " MB a tile");
    }
  } else {
    const int64_t named_rows = spec.get_int_attribute("tiff:RowsPerStrip", 0);
    const double rows_per_strip = double(named_rows > 0 ? named_rows : 64);
    const double chunk_rows =
        std::ceil(std::max(std::max(1.0, std::floor(64 * kMiB / std::max(channel_row_bytes, 1.0))), 256.0) /
                  rows_per_strip) * rows_per_strip;
    const double past_the_image = (chunk_rows - double(spec.height)) * channel_row_bytes;
    if (past_the_image > 256 * kMiB) {
      return DataLoss(path + ": a " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                      " image that the image reader would read in a chunk of " +
                      std::to_string(int64_t(chunk_rows * channel_row_bytes / kMiB)) + " MB (" +
                      std::to_string(int64_t(chunk_rows)) + " rows, for strips of " +
                      std::to_string(int64_t(rows_per_strip)) + ")");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<Tile> ReadImageTile(const std::string& path, bool flip_rows) {
  TERRAIN_RETURN_IF_ERROR(CheckExists(path));
  try {
    std::unique_ptr<OIIO::ImageInput> in;
    TERRAIN_RETURN_IF_ERROR(OpenHeightImage(path, &in));
    const OIIO::ImageSpec& spec = in->spec();
    TERRAIN_RETURN_IF_ERROR(CheckReadBuffers(path, spec));
    const int w = spec.width, h = spec.height;
    switch (OIIO::TypeDesc::BASETYPE(spec.channelformat(0).basetype)) {
      case OIIO::TypeDesc::UINT8:
        return ReadImageAs<uint8_t>(*in, path, SampleType::kU8, OIIO::TypeDesc::UINT8, w, h, flip_rows);
      case OIIO::TypeDesc::UINT16:
        return ReadImageAs<uint16_t>(*in, path, SampleType::kU16, OIIO::TypeDesc::UINT16, w, h, flip_rows);
      case OIIO::TypeDesc::INT16:
        return ReadImageAs<int16_t>(*in, path, SampleType::kI16, OIIO::TypeDesc::INT16, w, h, flip_rows);
      case OIIO::TypeDesc::HALF:  // Widened to float by OIIO; every half is exact in a float.
      case OIIO::TypeDesc::FLOAT:
        return ReadImageAs<float>(*in, path, SampleType::kF32, OIIO::TypeDesc::FLOAT, w, h, flip_rows);
      default:
        return InvalidArgument(path + ": " + spec.channelformat(0).c_str() +
                               " samples are not supported; heightmaps must be 8- or 16-bit unsigned, "
                               "16-bit signed, half or float");
    }
  } catch (const std::bad_alloc&) {
    return DataLoss(path + ": image is too large to load");
  } catch (const std::exception& e) {
    return DataLoss(path + ": cannot read image: " + OneLine(e.what()));
  }
}

Result<Tile> ReadRawTile(const std::string& path, const RawFormat& format, bool flip_rows) {
  TERRAIN_RETURN_IF_ERROR(CheckExists(path));
  std::error_code ec;
  const std::uintmax_t file_bytes = fs::file_size(path, ec);
  if (ec) return Unavailable(path + ": cannot read: " + ec.message());

  using T = RawFormat::Type;
  const size_t sample_bytes = format.type == T::kU8 ? 1 : format.type == T::kF32LE ? 4 : 2;
  int w = 0, h = 0;
  TERRAIN_RETURN_IF_ERROR(RawDimensions(path, format, file_bytes, sample_bytes, &w, &h));

  std::ifstream in(path, std::ios::binary);
  if (!in) return Unavailable(path + ": cannot open for reading");
  constexpr bool kLittle = std::endian::native == std::endian::little;
  try {
    switch (format.type) {
      case T::kU8: return ReadRawAs<uint8_t>(path, in, SampleType::kU8, false, w, h, flip_rows);
      case T::kU16LE: return ReadRawAs<uint16_t>(path, in, SampleType::kU16, !kLittle, w, h, flip_rows);
      case T::kU16BE: return ReadRawAs<uint16_t>(path, in, SampleType::kU16, kLittle, w, h, flip_rows);
      case T::kI16LE: return ReadRawAs<int16_t>(path, in, SampleType::kI16, !kLittle, w, h, flip_rows);
      case T::kI16BE: return ReadRawAs<int16_t>(path, in, SampleType::kI16, kLittle, w, h, flip_rows);
      case T::kF32LE: {
        static_assert(kLittle, "f32le RAW needs a byte swap on big-endian hosts");
        return ReadRawAs<float>(path, in, SampleType::kF32, false, w, h, flip_rows);
      }
    }
  } catch (const std::bad_alloc&) {
    return DataLoss(path + ": file is too large to load");
  }
  return InvalidArgument(path + ": unknown raw type");
}

namespace {
size_t RawSampleBytes(RawFormat::Type t) {
  using T = RawFormat::Type;
  return t == T::kU8 ? 1 : t == T::kF32LE ? 4 : 2;
}

SampleType RawSampleType(RawFormat::Type t) {
  using T = RawFormat::Type;
  switch (t) {
    case T::kU8: return SampleType::kU8;
    case T::kU16LE:
    case T::kU16BE: return SampleType::kU16;
    case T::kI16LE:
    case T::kI16BE: return SampleType::kI16;
    case T::kF32LE: return SampleType::kF32;
  }
  return SampleType::kU8;
}

struct Mapping {
  void* addr = nullptr;
  size_t bytes = 0;
  ~Mapping() {
    if (addr != nullptr) munmap(addr, bytes);
  }
};
}  // namespace

Result<TileHeader> ProbeTile(const std::string& path, const std::optional<RawFormat>& raw) {
  TERRAIN_RETURN_IF_ERROR(CheckExists(path));
  if (IsRawPath(path)) {
    if (!raw) return InvalidArgument(path + ": RAW file needs a \"raw\" section in the manifest");
    std::error_code ec;
    const std::uintmax_t file_bytes = fs::file_size(path, ec);
    if (ec) return Unavailable(path + ": cannot read: " + ec.message());
    TileHeader h;
    TERRAIN_RETURN_IF_ERROR(RawDimensions(path, *raw, file_bytes, RawSampleBytes(raw->type), &h.width, &h.height));
    h.type = RawSampleType(raw->type);
    return h;
  }
  try {
    std::unique_ptr<OIIO::ImageInput> in;
    TERRAIN_RETURN_IF_ERROR(OpenHeightImage(path, &in));
    const OIIO::ImageSpec& spec = in->spec();
    TileHeader h;
    h.width = spec.width;
    h.height = spec.height;
    switch (OIIO::TypeDesc::BASETYPE(spec.channelformat(0).basetype)) {
      case OIIO::TypeDesc::UINT8: h.type = SampleType::kU8; break;
      case OIIO::TypeDesc::UINT16: h.type = SampleType::kU16; break;
      case OIIO::TypeDesc::INT16: h.type = SampleType::kI16; break;
      case OIIO::TypeDesc::HALF:
      case OIIO::TypeDesc::FLOAT: h.type = SampleType::kF32; break;
      default:
        return InvalidArgument(path + ": " + spec.channelformat(0).c_str() +
                               " samples are not supported; heightmaps must be 8- or 16-bit unsigned, "
                               "16-bit signed, half or float");
    }
    return h;
  } catch (const std::exception& e) {
    return DataLoss(path + ": cannot read image: " + OneLine(e.what()));
  }
}

bool RawIsMappable(const RawFormat& format, bool flip_rows) {
  using T = RawFormat::Type;
  if (flip_rows || std::endian::native != std::endian::little) return false;
  return format.type == T::kU8 || format.type == T::kU16LE || format.type == T::kI16LE || format.type == T::kF32LE;
}

Result<Tile> MapRawTile(const std::string& path, const RawFormat& format) {
  if (!RawIsMappable(format, false)) return InvalidArgument(path + ": this raw type cannot be memory-mapped");
  TERRAIN_RETURN_IF_ERROR(CheckExists(path));
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Unavailable(path + ": cannot open for reading: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return Unavailable(path + ": cannot read: " + std::strerror(err));
  }
  int w = 0, h = 0;
  if (Status s = RawDimensions(path, format, std::uintmax_t(st.st_size), RawSampleBytes(format.type), &w, &h);
      !s.ok()) {
    ::close(fd);
    return s;
  }
  auto mapping = std::make_shared<Mapping>();
  mapping->bytes = size_t(st.st_size);
  void* addr = ::mmap(nullptr, mapping->bytes, PROT_READ, MAP_PRIVATE, fd, 0);
  const int err = errno;
  ::close(fd);  // the mapping keeps the file
  if (addr == MAP_FAILED) return Unavailable(path + ": cannot map: " + std::strerror(err));
  mapping->addr = addr;
  const void* data = addr;
  return Tile(RawSampleType(format.type), w, h, std::shared_ptr<const void>(mapping, mapping.get()), data, path);
}

Result<Tile> ReadTile(const std::string& path, const std::optional<RawFormat>& raw, bool flip_rows) {
  if (IsRawPath(path)) {
    if (!raw) return InvalidArgument(path + ": RAW file needs a \"raw\" section in the manifest");
    return ReadRawTile(path, *raw, flip_rows);
  }
  return ReadImageTile(path, flip_rows);
}

}  // namespace terrain
