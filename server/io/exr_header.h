// A check of an OpenEXR file's headers before OpenEXR reads them.
#pragma once

#include <string>

#include "core/status.h"

namespace terrain {

// OK when every attribute of every header in the OpenEXR file at `path`
// holds no more bytes than the file has left after it. Both of OpenEXR's
// libraries allocate an attribute at the size the file claims before they
// read it: 800-byte files asked for 1.8-1.9 GB (found by fuzz_exr_tile). A
// header cut short, or a name past OpenEXR's limit, is refused here too.
Status CheckExrHeaders(const std::string& path);

}  // namespace terrain
