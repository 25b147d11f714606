// Tile: one rectangular block of heightmap samples, stored contiguously at the
// precision of its source (a 16-bit tile costs 2 bytes a sample).
//
// Frame: row-major, row 0 is the north edge, column 0 the west edge, so sample
// (row, col) is at data[row * width + col]. (Loaders flip grids whose rows run
// north before they build a Tile, so the core sees one orientation only.)
//
// The sample memory is owned through a shared_ptr, so a Tile can wrap a vector,
// a memory-mapped file or a decoder's buffer without a copy; copying a Tile
// copies the handle, not the samples. Immutable after construction; safe to
// read from any number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace terrain {

// How a stored sample is encoded. Integer types can be normalized to [0, 1].
enum class SampleType : uint8_t { kU8, kU16, kI16, kF32 };

const char* SampleTypeName(SampleType type);  // "u8", "u16", "i16", "f32"
size_t SampleSize(SampleType type);            // bytes per sample

class Tile {
 public:
  Tile() = default;

  // Wraps `data`, which must hold width * height samples of `type` and stay
  // alive as long as `owner` does. `label` names the source (a file path) in
  // error messages.
  Tile(SampleType type, int width, int height, std::shared_ptr<const void> owner,
       const void* data, std::string label);

  // Takes ownership of a vector of samples (width * height of them).
  // A vector with fewer than width * height samples yields a 0 x 0 tile,
  // which Surface::Create rejects with a size message, never a read past
  // the vector's end.
  template <typename Sample>
  static Tile FromVector(SampleType type, int width, int height, std::vector<Sample> samples,
                         std::string label) {
    if (width < 0 || height < 0 || samples.size() < size_t(width) * size_t(height) ||
        sizeof(Sample) != SampleSize(type)) {
      width = height = 0;
    }
    auto owned = std::make_shared<std::vector<Sample>>(std::move(samples));
    const void* data = owned->data();
    return Tile(type, width, height, std::move(owned), data, std::move(label));
  }

  SampleType type() const { return type_; }
  int width() const { return width_; }    // samples west to east
  int height() const { return height_; }  // samples north to south
  const std::string& label() const { return label_; }
  const void* data() const { return data_; }
  size_t byte_size() const { return size_t(width_) * size_t(height_) * SampleSize(type_); }

  template <typename Sample>
  const Sample* samples() const { return static_cast<const Sample*>(data_); }

  // The raw stored value at (row, col) as a double (no scaling). Bounds are
  // the caller's to check; this is for loaders, tests and seam checks, not
  // the query kernel.
  double RawAt(int row, int col) const;

 private:
  SampleType type_ = SampleType::kU8;
  int width_ = 0;
  int height_ = 0;
  std::shared_ptr<const void> owner_;
  const void* data_ = nullptr;
  std::string label_;
};

}  // namespace terrain
