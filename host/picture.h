// Pictures of a mesh without an X server: an orthographic view chosen to
// show the model (looking along its thinnest direction, tilted so depth
// reads), triangles coloured by quality (gamma: red 0, yellow 0.5, green 1)
// and shaded by how they face the viewer, edges drawn. SVG (painter's
// order) or PNG (z-buffer, compressed with zlib). And the
// parametric-plane view of one face, where singularities are understood.
#pragma once

#include "mesh_data.h"

#include <array>
#include <string>
#include <vector>

namespace capmesh::host {

struct Picture {
    int width = 1000, height = 800;
};

// A close-up: only the triangles with a node within `radius` of `centre`,
// viewed as if they were the whole mesh (a singular point's neighbourhood).
struct Focus {
    std::array<double, 3> centre{};
    double radius = 0;
};

// A window of the parametric plane: u0, u1, v0, v1.
using UvWindow = std::array<double, 4>;

// The part of `mesh` a focus shows, its nodes renumbered. Empty when no
// triangle is near enough.
MeshData focused(const MeshData& mesh, const Focus& focus);

std::string render_svg(const MeshData& mesh, const Picture& picture = {});
std::string render_png(const MeshData& mesh, const Picture& picture = {});

// One face's mesh in (u, v): `uv` holds three parameter pairs per triangle.
// With a window, only the triangles with a vertex inside it, the window
// filling the picture.
std::string render_uv_svg(const std::vector<std::array<double, 6>>& uv_triangles, const std::vector<double>& gamma,
                          const std::string& title, const Picture& picture = {}, const UvWindow* window = nullptr);

// Renders by the path's extension (.svg or .png); throws std::invalid_argument
// otherwise, and when a focus shows no triangle.
std::string render_picture(const MeshData& mesh, const std::string& path, const Focus* focus = nullptr);

}  // namespace capmesh::host
