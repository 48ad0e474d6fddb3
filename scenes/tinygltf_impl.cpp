// scenes/tinygltf_impl.cpp — the one translation unit that holds tinygltf's implementation
// (configured in scenes/tinygltf.h). Compiled without ffraster's warning flags: it is not ours.
#include <fstream>  // tinygltf's writers use it even without its filesystem callbacks
#define TINYGLTF_IMPLEMENTATION
#include "scenes/tinygltf.h"
