// scenes/image_io_internal.h — what the parts of scenes/image_io.h share, private to them: the
// pre-decode guards (image_guards.cpp) that every read runs first, and the libpng decoder
// (image_png.cpp) that image_io.cpp hands PNG data to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "scenes/image_io.h"

namespace ffr::image_detail {

// Reads exactly n bytes (fewer only at the end of the data); returns the count read. Must not
// throw: the PNG decoder calls it from inside libpng.
using ReadFn = std::function<std::size_t(std::uint8_t*, std::size_t)>;

// The format-specific checks that must run before a decoder opens the data: the PNG chunk
// layout, CRCs and (with zlib) the image data; the BMP header; the EXR header and offset
// tables. `ext` is the lower-case extension that chose the reader. Throws SceneError(name, ...).
void check_structure(const ReadFn& read, std::uint64_t total_bytes, const std::string& ext, const std::string& name,
                     const ImageLimits& limits);

// Decodes the PNG data `read` yields, from its first byte, as image_io.h's read_image describes.
// Throws SceneError(name, "", why) for data libpng refuses, and for a size over the limits.
Image decode_png(const ReadFn& read, const std::string& name, const ImageLimits& limits);

}  // namespace ffr::image_detail
