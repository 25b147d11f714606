// Checks of image headers before OpenImageIO's readers open them: some
// readers allocate what a header claims at open, before any check on the
// spec they return could run.
#pragma once

#include <string>

#include "core/status.h"

namespace terrain {

// OK when the header of the file at `path`, for OpenImageIO's reader
// `format`, claims nothing its file cannot hold; formats without a check
// here are OK.
//
// - "openexr": every attribute of every header, walked as OpenEXR's C++
//   library reads it, must fit the file and be the size its type is read
//   at; each data window must be non-empty, its offset table must fit the
//   file, and its samples must be within MostImageBytesAFileHolds. OpenEXR
//   allocates an attribute at its claimed size and a window's block buffer
//   and offset table at open: 250-800-byte files asked for 1.1-2.1 GB
//   (found by fuzz_exr_tile).
// - "bmp": the pixels a BITMAPINFOHEADER claims must be within
//   MostImageBytesAFileHolds. The RLE reader zero-filled 1.3 GB for a 55-byte
//   file at open (found by fuzz_other_image_tile).
Status CheckImageHeader(const std::string& path, const std::string& format);

}  // namespace terrain
