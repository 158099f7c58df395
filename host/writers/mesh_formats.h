// The output formats, by name and by file extension, and one entry point
// that renders a mesh in any of them.
#pragma once

#include "mesh_output.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace capmesh::host {

enum class MeshFormat { msh41, msh41_binary, msh22, vtu, stl, stl_ascii, obj };

// "msh41", "msh41-binary", "msh22", "vtu", "stl", "stl-ascii", "obj".
std::optional<MeshFormat> format_from_name(std::string_view name);
// .msh -> msh41, .vtu -> vtu, .stl -> stl (binary), .obj -> obj.
std::optional<MeshFormat> format_from_extension(const std::string& path);
const char* format_name(MeshFormat format);
// The names, for messages: "msh41, msh41-binary, ...".
std::string format_names();

std::string render_mesh(const MeshOutput& output, MeshFormat format);
// The same, in pieces of about 1 MB where the writer can (MSH 4.1), else whole.
void stream_mesh(const MeshOutput& output, MeshFormat format, const std::function<void(std::string_view)>& write);

}  // namespace capmesh::host
