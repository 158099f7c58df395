// Gmsh MSH 4.1, ASCII or binary: physical names (one physical group per
// face), entities (points, curves, surfaces with their physical tag), nodes
// grouped by the entity they are classified on (with parametric coordinates
// when MeshOutput::parametric),
// segments on curves and triangles on surfaces. Tags are 1-based (entity
// index + 1).
#pragma once

#include "binary_text.h"
#include "mesh_output.h"

#include <string>

namespace capmesh::host {

std::string write_msh41(const MeshOutput& output, bool binary);
// The same, handed to `sink` in chunks of about 1 MB.
void stream_msh41(const MeshOutput& output, bool binary, const RecordWriter::Sink& sink);

}  // namespace capmesh::host
