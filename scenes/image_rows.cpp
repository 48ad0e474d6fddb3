// scenes/image_rows.cpp — the conversions between file order and GL order of
// scenes/image_io.h: an Image's row 0 is the file's TOP row; GL 1.5 §3.8.1 makes an uploaded
// image's first row t = 0, so a file's top row is the LAST row of the TexImage (the texture
// file's top row is the top of the texture, t = 1), and a Framebuffer's row 0 is the bottom.
// Also which file channels feed a base format. In: Framebuffer, TexImage, Image. Out: the other.
#include <stdexcept>
#include <string>

#include "scenes/image_io.h"

namespace ffr {

Image image_from_framebuffer(const Framebuffer& fb) {
  Image img;
  img.width = fb.width();
  img.height = fb.height();
  img.channels = 4;
  img.data.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  for (int y = 0; y < img.height; ++y) {
    const int fb_y = img.height - 1 - y;
    for (int x = 0; x < img.width; ++x) {
      const Rgba8 p = fb.pixel(x, fb_y);
      std::uint8_t* d = &img.at(x, y, 0);
      d[0] = p.r, d[1] = p.g, d[2] = p.b, d[3] = p.a;
    }
  }
  return img;
}

Image image_from_teximage(const TexImage& tex) {
  Image img;
  img.width = tex.width;
  img.height = tex.height;
  img.channels = 4;
  img.data.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  for (int y = 0; y < img.height; ++y) {
    const int t_row = img.height - 1 - y;
    for (int x = 0; x < img.width; ++x) {
      const Rgba8 p = tex.at(x, t_row);
      std::uint8_t* d = &img.at(x, y, 0);
      d[0] = p.r, d[1] = p.g, d[2] = p.b, d[3] = p.a;
    }
  }
  return img;
}

std::string channel_fit_error(int channels, BaseFormat format) {
  const std::string have = "; the image has " + std::to_string(channels) + " channel" + (channels == 1 ? "" : "s");
  if (channels < 1 || channels > 4) return "an image needs 1 to 4 channels" + have;
  switch (format) {
    case BaseFormat::Rgba:
      if (channels < 3) return "format rgba needs 3 or 4 channels (RGB or RGBA)" + have;
      return {};
    case BaseFormat::Rgb:
      if (channels < 3) return "format rgb needs 3 or 4 channels (RGB or RGBA)" + have;
      return {};
    case BaseFormat::Luminance:
    case BaseFormat::Intensity:
      return {};
    case BaseFormat::LuminanceAlpha:
      if (channels != 2 && channels != 4) return "format luminance_alpha needs an alpha channel (2 or 4 channels)" + have;
      return {};
    case BaseFormat::Alpha:
      if (channels == 3) return "format alpha needs an alpha channel or a single channel (1, 2 or 4 channels)" + have;
      return {};
  }
  return "unknown base format";
}

TexImage to_teximage(const Image& img, BaseFormat format) {
  if (std::string err = channel_fit_error(img.channels, format); !err.empty()) throw std::invalid_argument(err);
  if (img.width < 1 || img.height < 1 ||
      img.data.size() != static_cast<std::size_t>(img.width) * img.height * img.channels)
    throw std::invalid_argument("to_teximage: empty or inconsistent image");
  const int c = img.channels;
  const int alpha = c - 1;  // the alpha channel when there is one (2 or 4 channels), or the only one
  TexImage tex;
  tex.width = img.width;
  tex.height = img.height;
  tex.texels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const int t_row = img.height - 1 - y;
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* s = img.data.data() + (static_cast<std::size_t>(y) * img.width + x) * c;
      Rgba8& d = tex.texels[static_cast<std::size_t>(t_row) * img.width + x];
      switch (format) {
        case BaseFormat::Rgba: d = {s[0], s[1], s[2], c == 4 ? s[3] : std::uint8_t{255}}; break;
        case BaseFormat::Rgb: d = {s[0], s[1], s[2], 255}; break;
        case BaseFormat::Luminance: d = {s[0], s[0], s[0], 255}; break;
        case BaseFormat::Intensity: d = {s[0], s[0], s[0], s[0]}; break;
        case BaseFormat::LuminanceAlpha: d = {s[0], s[0], s[0], s[alpha]}; break;
        case BaseFormat::Alpha: d = {0, 0, 0, s[alpha]}; break;
      }
    }
  }
  return tex;
}

}  // namespace ffr
