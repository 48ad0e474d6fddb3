// scenes/oiio/parts.h — the functions of libffraster-oiio.so that module.cpp puts into its
// Module table (scenes/oiio_module.h says what each does): reading in read.cpp, drawing in
// draw.cpp. Every one is noexcept and reports failure as a message.
#pragma once

#include "scenes/oiio_module.h"

namespace ffr::oiio {

Reader* open_reader(const std::string& name, const std::string& ext, bool from_memory, std::span<const std::uint8_t> bytes,
                    ImageHeader& header, std::string& error) noexcept;
bool read_pixels(Reader& reader, std::uint8_t* pixels, std::string& error) noexcept;
void close_reader(Reader* reader) noexcept;

bool central_tile_u8(const Image& image, int tile, FloatImage& out, std::string& error) noexcept;
bool central_tile_float(const FloatImage& image, int tile, FloatImage& out, std::string& error) noexcept;
bool draw(const Drawing& drawing, Image& out, std::string& error) noexcept;

}  // namespace ffr::oiio
