// gl/capture.h — FFRASTER_CAPTURE=DIR: every frame a GL program draws, written as a scene file
// of the passes layer (scenes/README.md) with its textures as PNG, which `ffraster render`
// replays to the same bytes.
// In: the clears and draws a context executes, in order. Out: DIR/frame_NNNN.json and
// DIR/frame_NNNN_texK[_faceF]_levelL.png when a frame ends (glFinish, glReadPixels,
// OSMesaGetColorBuffer, context destruction). Numbers are written so that they read back as the
// same floats; state the scene format cannot hold is named in one line (on stderr and in the
// file's "description"), never dropped silently.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"

namespace ffr::gl {

class Capture {
 public:
  explicit Capture(std::string dir) : dir_(std::move(dir)) {}
  void clear(const ClearOp& op) { ops_.push_back({op, nullptr}); }
  void draw(std::shared_ptr<const PendingDraw> d) { ops_.push_back({{}, std::move(d)}); }
  // Something the frame did that its scene file cannot hold (written in the frame's notes).
  void note(std::string what) {
    if (std::find(notes_.begin(), notes_.end(), what) == notes_.end()) notes_.push_back(std::move(what));
  }
  // Writes the frame recorded since the last one (if anything was drawn or cleared) for a
  // framebuffer of width × height with `depth` telling whether there is a depth buffer.
  void end_frame(int width, int height, bool depth);

 private:
  struct Op {
    ClearOp clear;
    std::shared_ptr<const PendingDraw> draw;  // null: a clear
  };
  std::string dir_;
  std::vector<Op> ops_;
  std::vector<std::string> notes_;
};

}  // namespace ffr::gl
