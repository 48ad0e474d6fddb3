// scenes/image_io_internal.h — what the three parts of scenes/image_io.h share, private to
// them: the pre-decode guards (image_guards.cpp) that image_io.cpp's OIIO reading runs first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "scenes/image_io.h"

namespace ffr::image_detail {

// Reads exactly n bytes (fewer only at the end of the data); returns the count read.
using ReadFn = std::function<std::size_t(std::uint8_t*, std::size_t)>;

// The format-specific checks that must run before OIIO's reader opens the data: the PNG chunk
// layout, CRCs and (with zlib) the image data; the BMP header; the EXR header and offset
// tables. `ext` is the lower-case extension that chose the reader. Throws SceneError(name, ...).
void check_structure(const ReadFn& read, std::uint64_t total_bytes, const std::string& ext, const std::string& name,
                     const ImageLimits& limits);

}  // namespace ffr::image_detail
