// raster/pixels.h — the pixel path's client memory layouts (GL 1.5 §3.6: unpacking for texture
// images; §4.3.2: packing for glReadPixels and glGetTexImage).
// In: a format, a type, a size, the pixel-store modes and client memory. Out: RGBA8 pixels
// (components at their RGBA places, missing ones 0 and alpha 255 — the 8-bit image of GL's
// (0, 0, 0, 1) fill), or client memory from RGBA8, depth or stencil values. Every component
// conversion is one of raster/convert.h; the addressing is GL's, alignment and skips included
// (for 3D images, §3.8.1, also IMAGE_HEIGHT and SKIP_IMAGES).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "combiners/unorm8.h"

namespace ffr::pixels {

// Abgr is EXT_abgr's ABGR_EXT: A, B, G, R in memory order.
enum class Format : std::uint8_t { Red, Green, Blue, Alpha, Rgb, Rgba, Bgr, Bgra, Luminance, LuminanceAlpha, Depth, Stencil, Abgr };
enum class Type : std::uint8_t {
  UnsignedByte, Byte, UnsignedShort, Short, UnsignedInt, Int, Float,
  // packed (GL 1.5 table 3.8)
  UnsignedByte332, UnsignedByte233Rev, UnsignedShort565, UnsignedShort565Rev, UnsignedShort4444, UnsignedShort4444Rev,
  UnsignedShort5551, UnsignedShort1555Rev, UnsignedInt8888, UnsignedInt8888Rev, UnsignedInt1010102, UnsignedInt2101010Rev,
};

struct Store {
  bool swap_bytes = false;
  int row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4;
  int image_height = 0, skip_images = 0;  // read by the 3D functions alone (2D images ignore them)
};

int components(Format f);
bool is_packed(Type t);
// Whether a packed type may be used with a format (GL 1.5 §3.6.4: 3_3_2 and 5_6_5 with RGB only,
// the four-component types with RGBA or BGRA); unpacked types go with every format.
bool compatible(Format f, Type t);

// The bytes from the start of client memory to the end of the last pixel of a w × h image, or
// nullopt when it overflows size_t. Requires compatible(f, t).
std::optional<std::size_t> extent(Format f, Type t, int w, int h, const Store& s);

// 3D images (GL 1.5 §3.8.1, glTexImage3D; §6.1.4, glGetTexImage): d images of w × h, image k
// starting (skip_images + k)·stride bytes into client memory, stride = the 2D layout's row
// stride times (image_height > 0 ? image_height : h); within an image the 2D rules (skip_rows,
// skip_pixels, alignment). image_stride() is that stride and extent_3d() the bytes up to the end
// of the last pixel of the last image, nullopt when either overflows size_t.
std::optional<std::size_t> image_stride(Format f, Type t, int w, int h, const Store& s);
std::optional<std::size_t> extent_3d(Format f, Type t, int w, int h, int d, const Store& s);

// Unpacks w × h pixels (rows bottom first) into out (w·h entries). Colour formats only.
void unpack(Format f, Type t, int w, int h, const void* data, const Store& s, Rgba8* out);
// Packs w × h RGBA8 pixels; LUMINANCE is min(255, R + G + B) (GL 1.5 §4.3.2: L = R + G + B,
// clamped), LUMINANCE_ALPHA the same with A.
void pack(Format f, Type t, int w, int h, const Rgba8* in, const Store& s, void* data);
// Unpacks DEPTH_COMPONENT of an unpacked type into 32-bit depth units (convert.h
// depth_from_unsigned(), signed and float values clamped to [0, 1]).
void unpack_depth(Type t, int w, int h, const void* data, const Store& s, std::uint32_t* out);
// Unpacks STENCIL_INDEX of an unpacked type: the integer's low 8 bits (a float rounded to the
// nearest integer first, ties away from zero; NaN is 0).
void unpack_stencil(Type t, int w, int h, const void* data, const Store& s, std::uint8_t* out);
// Packs depth values (32-bit units k / (2^32 − 1)) as DEPTH_COMPONENT of an unpacked type.
void pack_depth(Type t, int w, int h, const std::uint32_t* in, const Store& s, void* data);
// Packs stencil indices as STENCIL_INDEX of an unpacked type (integers, not normalised).
void pack_stencil(Type t, int w, int h, const std::uint8_t* in, const Store& s, void* data);

// Bitmaps (GL 1.5 §3.6.4, type BITMAP): w × h bits, rows bottom first, row k at
// (skip_rows + k)·stride bytes, stride = ⌈(row_length or w) / 8⌉ rounded up to the alignment,
// pixel j at bit skip_pixels + j of its row, from the byte's most significant bit (least with
// lsb_first). unpack_bitmap() reads them (out: w·h values 0 or 1), pack_bitmap() writes them
// (the other bits of each byte it touches are left as they were).
struct BitmapStore {
  bool lsb_first = false;
  int row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4;
};
std::size_t bitmap_extent(int w, int h, const BitmapStore& s);
// The bytes from one row of a bitmap to the next.
std::size_t bitmap_stride(int w, const BitmapStore& s);
void unpack_bitmap(int w, int h, const void* data, const BitmapStore& s, std::uint8_t* out);
void pack_bitmap(int w, int h, const std::uint8_t* in, const BitmapStore& s, void* data);

// Pixel transfer (GL 1.5 §3.6.5, glPixelTransfer and glPixelMap) on 8-bit colours, 32-bit
// depths and stencil and colour indices. The declared arithmetic: a colour component k (the
// image's, unpacked to 8 bits first) becomes c = (k/255)·scale + bias in float, clamped to
// [0, 1]; with map_color, map[round(c·(size − 1))] (ties to even, size the map's), clamped; then
// 8 bits as a state colour (round(255·c), ties to even). A depth d (of 2^32 − 1) becomes
// clamp(d·scale + bias) in double, back to 32 bits. An index is shifted (left for a positive
// shift, arithmetic right for a negative one) and offset; a colour index becomes RGBA through
// the I_TO_R/G/B/A maps, a stencil index with map_stencil goes through S_TO_S, each at
// index & (size − 1) (the index maps' sizes are powers of two).
inline constexpr int kMaxPixelMapTable = 256;  // GL_MAX_PIXEL_MAP_TABLE (GL: at least 32)

struct PixelTransfer {
  std::array<float, 4> scale{1, 1, 1, 1}, bias{0, 0, 0, 0};
  float depth_scale = 1, depth_bias = 0;
  int index_shift = 0, index_offset = 0;
  bool map_color = false, map_stencil = false;
  // R_TO_R, G_TO_G, B_TO_B, A_TO_A; I_TO_R, I_TO_G, I_TO_B, I_TO_A; S_TO_S (each at least one).
  std::array<std::vector<float>, 4> rgba_maps{std::vector<float>{0}, std::vector<float>{0}, std::vector<float>{0}, std::vector<float>{0}};
  std::array<std::vector<float>, 4> index_maps{std::vector<float>{0}, std::vector<float>{0}, std::vector<float>{0}, std::vector<float>{0}};
  std::vector<float> stencil_map{0};
  // No colour operation: scale 1, bias 0, no maps.
  bool color_identity() const;
};
// The colour transfer of every pixel (a table per component of the 256 inputs).
void transfer_colors(const PixelTransfer& t, std::span<Rgba8> pixels);
// One pixel from the formulas, for the tests.
Rgba8 transfer_color_reference(const PixelTransfer& t, Rgba8 p);
void transfer_depths(const PixelTransfer& t, std::span<std::uint32_t> depths);
// Shift and offset of an index (a colour or stencil index as an integer).
long long shifted_index(const PixelTransfer& t, long long index);
// Stencil indices: shifted, offset, with map_stencil mapped; the low 8 bits.
void transfer_stencil(const PixelTransfer& t, std::span<const long long> indices, std::uint8_t* out);
// Colour indices to RGBA (8 bits): shifted, offset, through the I_TO_* maps.
void indices_to_colors(const PixelTransfer& t, std::span<const long long> indices, Rgba8* out);
// COLOR_INDEX or STENCIL_INDEX images unpacked as integers (unsigned and signed types as their
// values, floats rounded to the nearest integer; GL_BITMAP through unpack_bitmap()).
void unpack_indices(Type t, int w, int h, const void* data, const Store& s, long long* out);

}  // namespace ffr::pixels
