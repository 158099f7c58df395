#include "vtu_writer.h"

#include "binary_text.h"
#include "geom/quality.h"

namespace capmesh::host {

std::string write_vtu(const MeshOutput& o) {
    const MeshData& m = o.mesh;
    std::string text;
    RecordWriter w(text, false);
    w.line("<?xml version=\"1.0\"?>");
    w.line("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">");
    w.line("<UnstructuredGrid>");
    w.line("<Piece NumberOfPoints=\"" + std::to_string(m.nodes.size()) + "\" NumberOfCells=\"" +
           std::to_string(m.triangles.size()) + "\">");
    w.line("<Points>");
    w.line("<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">");
    for (const auto& n : m.nodes) w.f64(n.p[0]).f64(n.p[1]).f64(n.p[2]).end();
    w.line("</DataArray>");
    w.line("</Points>");
    w.line("<Cells>");
    w.line("<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">");
    for (const auto& t : m.triangles) w.size(static_cast<std::uint64_t>(t.nodes[0])).size(static_cast<std::uint64_t>(t.nodes[1])).size(static_cast<std::uint64_t>(t.nodes[2])).end();
    w.line("</DataArray>");
    w.line("<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">");
    for (size_t i = 0; i < m.triangles.size(); ++i) w.size(3 * (i + 1)).end();
    w.line("</DataArray>");
    w.line("<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">");
    for (size_t i = 0; i < m.triangles.size(); ++i) w.i32(5).end();  // VTK_TRIANGLE
    w.line("</DataArray>");
    w.line("</Cells>");
    w.line("<CellData Scalars=\"quality\">");
    w.line("<DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">");
    for (const auto& t : m.triangles) {
        geom::P3 p[3];
        for (int c = 0; c < 3; ++c) {
            const auto& n = m.nodes[static_cast<size_t>(t.nodes[c])].p;
            p[c] = {n[0], n[1], n[2]};
        }
        w.f64(geom::gamma_quality(p[0], p[1], p[2])).end();
    }
    w.line("</DataArray>");
    w.line("<DataArray type=\"Int32\" Name=\"face\" format=\"ascii\">");
    for (const auto& t : m.triangles) w.i32(t.face).end();
    w.line("</DataArray>");
    w.line("</CellData>");
    w.line("</Piece>");
    w.line("</UnstructuredGrid>");
    w.line("</VTKFile>");
    return text;
}

}  // namespace capmesh::host
