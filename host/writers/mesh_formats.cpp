#include "mesh_formats.h"

#include "msh22_writer.h"
#include "msh41_writer.h"
#include "stl_obj_writers.h"
#include "vtu_writer.h"

#include <filesystem>

namespace capmesh::host {

namespace {

struct Entry {
    MeshFormat format;
    const char* name;
};
constexpr Entry kFormats[] = {{MeshFormat::msh41, "msh41"}, {MeshFormat::msh41_binary, "msh41-binary"},
                              {MeshFormat::msh22, "msh22"}, {MeshFormat::vtu, "vtu"},
                              {MeshFormat::stl, "stl"},     {MeshFormat::stl_ascii, "stl-ascii"},
                              {MeshFormat::obj, "obj"}};

}  // namespace

std::optional<MeshFormat> format_from_name(std::string_view name) {
    for (const auto& e : kFormats)
        if (name == e.name) return e.format;
    return std::nullopt;
}

std::optional<MeshFormat> format_from_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".msh") return MeshFormat::msh41;
    if (ext == ".vtu") return MeshFormat::vtu;
    if (ext == ".stl") return MeshFormat::stl;
    if (ext == ".obj") return MeshFormat::obj;
    return std::nullopt;
}

const char* format_name(MeshFormat format) {
    for (const auto& e : kFormats)
        if (e.format == format) return e.name;
    return "?";
}

std::string format_names() {
    std::string s;
    for (const auto& e : kFormats) s += (s.empty() ? "" : ", ") + std::string(e.name);
    return s;
}

std::string render_mesh(const MeshOutput& o, MeshFormat format) {
    switch (format) {
        case MeshFormat::msh41: return write_msh41(o, false);
        case MeshFormat::msh41_binary: return write_msh41(o, true);
        case MeshFormat::msh22: return write_msh22(o);
        case MeshFormat::vtu: return write_vtu(o);
        case MeshFormat::stl: return write_stl(o, true);
        case MeshFormat::stl_ascii: return write_stl(o, false);
        case MeshFormat::obj: return write_obj(o);
    }
    return {};
}

void stream_mesh(const MeshOutput& o, MeshFormat format, const std::function<void(std::string_view)>& write) {
    if (format == MeshFormat::msh41 || format == MeshFormat::msh41_binary) {
        stream_msh41(o, format == MeshFormat::msh41_binary, write);
        return;
    }
    write(render_mesh(o, format));
}

}  // namespace capmesh::host
