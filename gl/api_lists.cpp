// gl/api_lists.cpp — display lists (GL 1.5 §5.4): names, glNewList/glEndList, execution.
// How each command is compiled is gl/lists.h's; FFR_ENTER applies it.
// In: the list calls. Out: Context::lists, and the commands of a list executed in order.
#include <array>
#include <cstring>

#include "gl/api.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

void call_list(Context* ctx, GLuint name) {
  if (ctx->list_depth >= kMaxListNesting) return;  // §5.4: deeper calls are ignored
  auto it = ctx->lists.find(name);
  if (it == ctx->lists.end()) return;
  const std::shared_ptr<const DisplayList> list = it->second;  // lives through glDeleteLists of itself
  ++ctx->list_depth;
  for (const ListCommand& cmd : list->commands) cmd();
  --ctx->list_depth;
}

// The bytes of one name of glCallLists' type (table 5.4), 0 for a type that is not one.
std::size_t name_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
  }
}

// Name k of glCallLists' array, before the list base is added.
GLuint name_at(const std::uint8_t* p, GLenum type, GLsizei k) {
  const std::uint8_t* q = p + static_cast<std::size_t>(k) * name_size(type);
  switch (type) {
    case GL_BYTE: return static_cast<GLuint>(static_cast<GLint>(static_cast<GLbyte>(*q)));
    case GL_UNSIGNED_BYTE: return *q;
    case GL_SHORT: { GLshort v; std::memcpy(&v, q, 2); return static_cast<GLuint>(static_cast<GLint>(v)); }
    case GL_UNSIGNED_SHORT: { GLushort v; std::memcpy(&v, q, 2); return v; }
    case GL_INT: { GLint v; std::memcpy(&v, q, 4); return static_cast<GLuint>(v); }
    case GL_UNSIGNED_INT: { GLuint v; std::memcpy(&v, q, 4); return v; }
    case GL_FLOAT: {
      GLfloat v;
      std::memcpy(&v, q, 4);
      // A float name is converted to an integer; values that are not one (NaN, out of range) name 0.
      return v >= -2147483648.0f && v < 4294967296.0f ? (v < 0 ? static_cast<GLuint>(static_cast<GLint>(v)) : static_cast<GLuint>(v)) : 0u;
    }
    // The n-byte types are big-endian unsigned numbers (table 5.4).
    case GL_2_BYTES: return static_cast<GLuint>(q[0]) << 8 | q[1];
    case GL_3_BYTES: return static_cast<GLuint>(q[0]) << 16 | static_cast<GLuint>(q[1]) << 8 | q[2];
    case GL_4_BYTES: return static_cast<GLuint>(q[0]) << 24 | static_cast<GLuint>(q[1]) << 16 | static_cast<GLuint>(q[2]) << 8 | q[3];
    default: return 0;
  }
}

}  // namespace

std::optional<ListCommand> ffr::gl::record_call_lists(Context*, GLsizei n, GLenum type, const void* lists) {
  const std::size_t size = name_size(type);
  std::vector<std::uint8_t> names;
  if (n > 0 && size && lists) {
    const auto* p = static_cast<const std::uint8_t*>(lists);
    names.assign(p, p + static_cast<std::size_t>(n) * size);
  }
  const bool null = lists == nullptr;
  return [n, type, null, names = std::move(names)]() { glCallLists(n, type, null ? nullptr : names.data()); };
}

extern "C" {

GLuint glGenLists(GLsizei range) {
  FFR_ENTER_OUTSIDE_R(0, glGenLists, range);
  if (range < 0) {
    ctx->set_error(GL_INVALID_VALUE, "negative range");
    return 0;
  }
  if (range == 0) return 0;
  // The first run of `range` unused names from 1: past every list and reserved run it meets.
  const std::uint64_t n = static_cast<std::uint64_t>(range);
  std::uint64_t first = 1;
  for (;;) {
    const std::uint64_t end = first + n;
    if (end > (std::uint64_t{1} << 32)) {
      ctx->set_error(GL_OUT_OF_MEMORY, "no run of that many unused list names");
      return 0;
    }
    auto r = ctx->reserved_lists.upper_bound(first);
    if (r != ctx->reserved_lists.begin() && std::prev(r)->second > first) {
      first = std::prev(r)->second;
      continue;
    }
    if (r != ctx->reserved_lists.end() && r->first < end) {
      first = r->second;
      continue;
    }
    auto l = ctx->lists.lower_bound(static_cast<GLuint>(first));
    if (l != ctx->lists.end() && l->first < end) {
      first = std::uint64_t{l->first} + 1;
      continue;
    }
    break;
  }
  try {
    ctx->reserved_lists[first] = first + n;
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory reserving list names");
    return 0;
  }
  return static_cast<GLuint>(first);
}

GLboolean glIsList(GLuint list) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glIsList, list);
  if (ctx->lists.count(list)) return GL_TRUE;
  auto r = ctx->reserved_lists.upper_bound(list);
  return r != ctx->reserved_lists.begin() && std::prev(r)->second > list ? GL_TRUE : GL_FALSE;
}

void glDeleteLists(GLuint list, GLsizei range) {
  FFR_ENTER_OUTSIDE(glDeleteLists, list, range);
  if (range < 0) return ctx->set_error(GL_INVALID_VALUE, "negative range");
  if (range == 0) return;
  const std::uint64_t lo = list, hi = lo + static_cast<std::uint64_t>(range);  // [lo, hi)
  auto it = ctx->lists.lower_bound(list);
  while (it != ctx->lists.end() && it->first < hi) it = ctx->lists.erase(it);
  // The reserved runs lose [lo, hi): a run across an end keeps its part outside (the at most two
  // such parts, kept in place, so nothing here allocates).
  std::array<std::pair<std::uint64_t, std::uint64_t>, 2> keep{};
  int kept = 0;
  auto r = ctx->reserved_lists.upper_bound(lo);
  if (r != ctx->reserved_lists.begin()) --r;
  while (r != ctx->reserved_lists.end() && r->first < hi) {
    if (r->second <= lo) {
      ++r;
      continue;
    }
    if (r->first < lo) {
      if (r->second > hi) keep[static_cast<std::size_t>(kept++)] = {hi, r->second};  // a run across both ends
      r->second = lo;  // the part below stays, in its node
      ++r;
      continue;
    }
    if (r->second > hi) keep[static_cast<std::size_t>(kept++)] = {hi, r->second};
    r = ctx->reserved_lists.erase(r);
  }
  // The part above a run that began inside the range: one new node, which may fail.
  try {
    for (int i = 0; i < kept; ++i) ctx->reserved_lists[keep[static_cast<std::size_t>(i)].first] = keep[static_cast<std::size_t>(i)].second;
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory keeping the reserved list names");
  }
}

void glNewList(GLuint list, GLenum mode) {
  FFR_ENTER_OUTSIDE(glNewList, list, mode);
  if (list == 0) return ctx->set_error(GL_INVALID_VALUE, "list 0 is not a list name");
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE)
    return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not COMPILE or COMPILE_AND_EXECUTE");
  if (ctx->list_new) return ctx->set_error(GL_INVALID_OPERATION, "glNewList while list " + std::to_string(ctx->list_index) + " is being compiled");
  try {
    ctx->list_new = std::make_shared<DisplayList>();
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for a display list");
  }
  ctx->list_index = list;
  ctx->list_mode = mode;
  ctx->recording = true;
}

void glEndList() {
  FFR_ENTER_OUTSIDE(glEndList);
  if (!ctx->list_new) return ctx->set_error(GL_INVALID_OPERATION, "glEndList without glNewList");
  // The list replaces the name's old one only now (§5.4): until here glCallList ran the old one.
  try {
    ctx->lists[ctx->list_index] = std::move(ctx->list_new);
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory storing the display list");
  }
  ctx->list_new.reset();
  ctx->list_index = 0;
  ctx->list_mode = 0;
  ctx->recording = false;
}

void glCallList(GLuint list) {
  FFR_ENTER(glCallList, list);
  call_list(ctx, list);
}

void glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  FFR_ENTER(glCallLists, n, type, lists);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  if (!name_size(type)) return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a list name type");
  if (n > 0 && !lists) return ctx->set_error(GL_INVALID_VALUE, "lists is NULL");
  const auto* p = static_cast<const std::uint8_t*>(lists);
  const GLuint base = ctx->s.list_base;  // as at the call, as Mesa reads it, should a called list change it
  for (GLsizei k = 0; k < n; ++k) call_list(ctx, base + name_at(p, type, k));
}

void glListBase(GLuint base) {
  FFR_ENTER_OUTSIDE(glListBase, base);
  ctx->s.list_base = base;
}

}  // extern "C"
