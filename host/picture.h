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

std::string render_svg(const MeshData& mesh, const Picture& picture = {});
std::string render_png(const MeshData& mesh, const Picture& picture = {});

// One face's mesh in (u, v): `uv` holds three parameter pairs per triangle.
std::string render_uv_svg(const std::vector<std::array<double, 6>>& uv_triangles, const std::vector<double>& gamma,
                          const std::string& title, const Picture& picture = {});

// Renders by the path's extension (.svg or .png); throws std::invalid_argument otherwise.
std::string render_picture(const MeshData& mesh, const std::string& path);

}  // namespace capmesh::host
