// gl/api_select.cpp — selection (GL 1.5 §5.2): glRenderMode, glSelectBuffer and the name stack.
// In GL_SELECT mode a draw rasterizes nothing: Context::submit asks raster which of its primitives
// survive clipping and culling (raster/select.h) and records a hit with their window depths; a
// valid raster position is a hit too. A hit record is written when the name stack changes or the
// mode is left. GL_FEEDBACK is not implemented yet.
// In: the calls. Out: the application's selection buffer, the hit count.
#include "gl/api.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

constexpr std::size_t kMaxNameStackDepth = 64;  // GL_MAX_NAME_STACK_DEPTH (GL: at least 64)

}  // namespace

extern "C" {

void glSelectBuffer(GLsizei size, GLuint* buffer) {
  FFR_ENTER_OUTSIDE(glSelectBuffer, size, buffer);
  if (size < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  if (ctx->render_mode == GL_SELECT) return ctx->set_error(GL_INVALID_OPERATION, "glSelectBuffer in selection mode");
  ctx->select_buffer = buffer;
  ctx->select_size = buffer ? size : 0;
}

GLint glRenderMode(GLenum mode) {
  FFR_ENTER_OUTSIDE_R(0, glRenderMode, mode);
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not RENDER, SELECT or FEEDBACK");
    return 0;
  }
  if (mode == GL_FEEDBACK) {
    ctx->set_error(GL_INVALID_OPERATION, "feedback mode is not implemented by ffraster yet");
    return 0;
  }
  if (mode == GL_SELECT && !ctx->select_buffer) {
    ctx->set_error(GL_INVALID_OPERATION, "glRenderMode(GL_SELECT) before glSelectBuffer");
    return 0;
  }
  GLint result = 0;
  if (ctx->render_mode == GL_SELECT) {
    ctx->write_hit_record();
    result = ctx->select_overflow ? -1 : ctx->hit_records;
  } else {
    ctx->record_pending();  // what was drawn in render mode stays drawn
  }
  ctx->render_mode = mode;
  ctx->select_used = 0;
  ctx->hit_records = 0;
  ctx->select_overflow = false;
  ctx->hit = false;
  ctx->hit_min = 1.0, ctx->hit_max = 0.0;
  ctx->name_stack.clear();
  return result;
}

// The name stack is only read in selection mode; there each change writes the pending hit first.
void glInitNames() {
  FFR_ENTER_OUTSIDE(glInitNames);
  if (ctx->render_mode != GL_SELECT) return;
  ctx->write_hit_record();
  ctx->name_stack.clear();
}

void glLoadName(GLuint name) {
  FFR_ENTER_OUTSIDE(glLoadName, name);
  if (ctx->render_mode != GL_SELECT) return;
  if (ctx->name_stack.empty()) return ctx->set_error(GL_INVALID_OPERATION, "glLoadName with an empty name stack");
  ctx->write_hit_record();
  ctx->name_stack.back() = name;
}

void glPushName(GLuint name) {
  FFR_ENTER_OUTSIDE(glPushName, name);
  if (ctx->render_mode != GL_SELECT) return;
  if (ctx->name_stack.size() >= kMaxNameStackDepth) return ctx->set_error(GL_STACK_OVERFLOW, "the name stack is full");
  ctx->write_hit_record();
  ctx->name_stack.push_back(name);
}

void glPopName() {
  FFR_ENTER_OUTSIDE(glPopName);
  if (ctx->render_mode != GL_SELECT) return;
  if (ctx->name_stack.empty()) return ctx->set_error(GL_STACK_UNDERFLOW, "the name stack is empty");
  ctx->write_hit_record();
  ctx->name_stack.pop_back();
}

}  // extern "C"
