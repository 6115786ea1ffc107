#pragma once
#include <glm/vec4.hpp>
#include <vector>

#include "vol/scene/camera.h"

namespace vol {

/// Draws the grid, axes and labels (scene/overlay.h) into a premultiplied RGBA float image.
void drawGridAndAxes(std::vector<glm::vec4>& pixels, int width, int height, const Camera& camera);

}  // namespace vol
