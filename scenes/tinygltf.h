// scenes/tinygltf.h — tinygltf (Debian's libtinygltf-dev header, compiled into ffraster by
// scenes/tinygltf_impl.cpp rather than linked as libtinygltf.so, so that the sanitizers and the
// fuzzers' coverage reach its parser) with ffraster's configuration: no stb_image (images are
// decoded by scenes/image_io.h's guarded reader, through tinygltf's image-loader hook), no
// external images (read by ffraster, size-checked from their headers), no default filesystem
// (files are read through scenes/input_file.h's bounded reader), nlohmann-json for JSON.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>
