// gl/api_select.cpp — selection and feedback (GL 1.5 §5.2, §5.3): glRenderMode, glSelectBuffer,
// the name stack, glFeedbackBuffer, glPassThrough.
// In GL_SELECT mode a draw rasterizes nothing: Context::submit asks raster which of its primitives
// survive clipping and culling (raster/select.h) and records a hit with their window depths; a
// valid raster position is a hit too. A hit record is written when the name stack changes or the
// mode is left. In GL_FEEDBACK mode Context::submit writes raster's records of the draw
// (raster/feedback.h); glBitmap, glDrawPixels and glCopyPixels write their token and the raster
// position; glPassThrough its token and value.
// In: the calls. Out: the application's selection or feedback buffer, the hit or value count.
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
  if (mode == GL_FEEDBACK && !ctx->feedback_given) {
    ctx->set_error(GL_INVALID_OPERATION, "glRenderMode(GL_FEEDBACK) before glFeedbackBuffer");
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
  } else if (ctx->render_mode == GL_FEEDBACK) {
    result = ctx->feedback_overflow ? -1 : ctx->feedback_used;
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
  ctx->feedback_used = 0;
  ctx->feedback_overflow = false;
  return result;
}

void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  FFR_ENTER_OUTSIDE(glFeedbackBuffer, size, type, buffer);
  if (ctx->render_mode == GL_FEEDBACK) return ctx->set_error(GL_INVALID_OPERATION, "glFeedbackBuffer in feedback mode");
  if (size < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  if (!buffer && size > 0) return ctx->set_error(GL_INVALID_VALUE, "buffer is NULL");
  if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE && type != GL_4D_COLOR_TEXTURE)
    return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a feedback type");
  ctx->feedback_buffer = buffer;
  ctx->feedback_size = size;
  ctx->feedback_type = type;
  ctx->feedback_given = true;
}

void glPassThrough(GLfloat token) {
  FFR_ENTER_OUTSIDE(glPassThrough, token);
  if (ctx->render_mode != GL_FEEDBACK) return;
  ctx->feedback_value(static_cast<GLfloat>(GL_PASS_THROUGH_TOKEN));
  ctx->feedback_value(token);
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
