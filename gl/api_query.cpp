// gl/api_query.cpp — occlusion queries (GL 1.5 §4.1.6A, §6.1.12): query object names, glBeginQuery/
// glEndQuery around draws, and their results. raster counts the samples (Frame::draw's counter:
// fragments through the alpha, stencil and depth tests); a result is read after the draws it
// counts have executed, so it is always available when asked for.
// In: the query calls. Out: Context::queries, and the counter each draw made while one is active
// carries (Context::submit merges draws of one query only).
#include <limits>

#include "gl/api.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

// The object a result query names, or nullptr with GL_INVALID_OPERATION (§6.1.12: not a query
// object, or the active one).
QueryObject* result_object(Context* ctx, GLuint id) {
  auto it = ctx->queries.find(id);
  if (it == ctx->queries.end() || !it->second.used) {
    ctx->set_error(GL_INVALID_OPERATION, std::to_string(id) + " is not a query object");
    return nullptr;
  }
  if (id == ctx->active_query) {
    ctx->set_error(GL_INVALID_OPERATION, "query " + std::to_string(id) + " is active");
    return nullptr;
  }
  return &it->second;
}

// QUERY_RESULT or QUERY_RESULT_AVAILABLE of a query object, or nothing for another pname.
template <class T>
void query_object(Context* ctx, GLuint id, GLenum pname, T* params) {
  QueryObject* q = result_object(ctx, id);
  if (!q) return;
  if (pname != GL_QUERY_RESULT && pname != GL_QUERY_RESULT_AVAILABLE)
    return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not QUERY_RESULT or QUERY_RESULT_AVAILABLE");
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  ctx->flush_pending();  // the query's draws execute now: the result is there
  if (pname == GL_QUERY_RESULT_AVAILABLE) {
    *params = GL_TRUE;
    return;
  }
  const std::uint64_t n = q->samples ? q->samples->load() : 0;
  // A count beyond the type's range is undefined in GL; the largest value is returned.
  constexpr auto top = static_cast<std::uint64_t>(std::numeric_limits<T>::max());
  *params = static_cast<T>(n < top ? n : top);
}

}  // namespace

extern "C" {

void glGenQueries(GLsizei n, GLuint* ids) {
  FFR_ENTER_OUTSIDE(glGenQueries, n, ids);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  if (n > 0 && !ids) return ctx->set_error(GL_INVALID_VALUE, "ids is NULL");
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->next_query_name == 0 || ctx->queries.count(ctx->next_query_name)) ++ctx->next_query_name;
    ids[i] = ctx->next_query_name;
    ctx->queries[ids[i]];  // reserved at once
  }
}

void glDeleteQueries(GLsizei n, const GLuint* ids) {
  FFR_ENTER_OUTSIDE(glDeleteQueries, n, ids);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  if (n > 0 && !ids) return ctx->set_error(GL_INVALID_VALUE, "ids is NULL");
  for (GLsizei i = 0; i < n; ++i) {
    if (ids[i] == 0) continue;
    if (ids[i] == ctx->active_query) {
      // Its name becomes unused at once; the draws already made still count into its counter,
      // which nothing reads any more.
      ctx->active_query = 0;
      ctx->query_samples.reset();
    }
    ctx->queries.erase(ids[i]);
  }
}

GLboolean glIsQuery(GLuint id) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glIsQuery, id);
  auto it = ctx->queries.find(id);
  return it != ctx->queries.end() && it->second.used ? GL_TRUE : GL_FALSE;
}

void glBeginQuery(GLenum target, GLuint id) {
  FFR_ENTER_OUTSIDE(glBeginQuery, target, id);
  if (target != GL_SAMPLES_PASSED) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not SAMPLES_PASSED");
  if (ctx->active_query) return ctx->set_error(GL_INVALID_OPERATION, "query " + std::to_string(ctx->active_query) + " is active");
  if (id == 0) return ctx->set_error(GL_INVALID_OPERATION, "query name 0");
  std::shared_ptr<SampleCounter> counter;
  try {
    counter = std::make_shared<SampleCounter>(0);
    QueryObject& q = ctx->queries[id];  // an unused name becomes a query object (ARB_occlusion_query)
    q.used = true;
    q.samples = counter;  // a new count: draws of an earlier use still add to the old counter
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for a query object");
  }
  ctx->active_query = id;
  ctx->query_samples = std::move(counter);
}

void glEndQuery(GLenum target) {
  FFR_ENTER_OUTSIDE(glEndQuery, target);
  if (target != GL_SAMPLES_PASSED) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not SAMPLES_PASSED");
  if (!ctx->active_query) return ctx->set_error(GL_INVALID_OPERATION, "no query is active");
  ctx->active_query = 0;
  ctx->query_samples.reset();
}

void glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetQueryiv, target, pname, params);
  if (target != GL_SAMPLES_PASSED) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not SAMPLES_PASSED");
  if (pname != GL_CURRENT_QUERY && pname != GL_QUERY_COUNTER_BITS)
    return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not CURRENT_QUERY or QUERY_COUNTER_BITS");
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  // The counter is 64 bits (GL asks for at least enough for the framebuffer's pixels).
  *params = pname == GL_CURRENT_QUERY ? static_cast<GLint>(ctx->active_query) : 64;
}

void glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  FFR_ENTER_OUTSIDE(glGetQueryObjectiv, id, pname, params);
  query_object(ctx, id, pname, params);
}

void glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  FFR_ENTER_OUTSIDE(glGetQueryObjectuiv, id, pname, params);
  query_object(ctx, id, pname, params);
}

}  // extern "C"
