// gl/debug.h — FFRASTER_GL_DEBUG's text of a GL call, as a program would have written it, the
// way KHR_debug messages show calls: `glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_RGB, 4660)`.
// In: the entry point's name and the arguments api.h enter() kept. Out: the text, each argument
// printed by its parameter's type in the entry point's prototype (gen_entry_points.py's kinds):
// a GLenum by name (enums.h token_name(), unknown values in hex), a GLboolean as GL_TRUE or
// GL_FALSE, a mask by its bits' names joined by |, integers in decimal, a float as %.9g and a
// double as %.17g (both read back as the same value), a pointer as %p or NULL.
#pragma once

#include <string>

#include "gl/context.h"

namespace ffr::gl {

std::string call_text(const char* entry, const CallArguments& args);

// The names of a mask's bits joined by | (kind 'C': glClear's buffer bits, 'A': glPushAttrib's,
// 'K': glPushClientAttrib's; other kinds, and bits without a name, in hex); "0" for none.
std::string mask_text(char kind, unsigned mask);

}  // namespace ffr::gl
