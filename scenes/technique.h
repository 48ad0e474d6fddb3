// scenes/technique.h — the techniques layer: an object (mesh, transform, textures, parameters)
// lit by the scene's light, expanded into passes of the low-level layer for one frame.
// In: a Scene, an Object, the framebuffer size and the animation time. Out: Passes whose
// DrawStates are exactly the GL state of each technique's passes (docs/gl-rules.md §8;
// docs/article.md §2, §4, §5). All per-vertex work (lighting, emboss shifts, tangent-space
// light vectors) happens here, in object space, as the article's CPU code does it.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace ffr {

// The light at animation time t (its orbit applied): world space.
Light light_at(const Scene& scene, double time);

// The object's model matrix at time t (its spin applied after its transform).
glm::mat4 model_at(const Object& object, double time);

// The camera's matrices for a viewport of the given size in pixels.
glm::mat4 view_matrix(const Camera& camera);
glm::mat4 projection_matrix(const Camera& camera, int viewport_width, int viewport_height);

// The object's region as a GL viewport (origin bottom left) of a width x height framebuffer.
Viewport region_viewport(const Object& object, int width, int height);

// The passes of one object for one frame, in drawing order.
std::vector<Pass> expand_object(const Scene& scene, const Object& object, int width, int height, double time);

}  // namespace ffr
