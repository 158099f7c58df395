// The STEP and IGES readers, each in a library of its own (occ-readers/ next
// to occ.so), opened the first time a file of that format is read: loading
// OCCT's data-exchange toolkits costs more than a small BREP job's meshing,
// and a BREP file needs neither.
//
// Between occ.so and these libraries only, never a plugin ABI: both sides are
// built together against the same OCCT and C++ runtime.
#pragma once

#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

namespace capmesh::occ {

struct ExchangeResult {
    TopoDS_Shape shape;
    std::string file_unit;  // as the file states it, "" if it says nothing
    std::string error;      // non-empty: what is wrong with the file (no path)
};

// Reads a STEP file, transferring the 1-based `roots` (all when empty).
// Never throws: OCCT failures become `error`.
using ReadStepFunction = void (*)(const char* path, const std::vector<int>* roots, ExchangeResult* out);
// Reads an IGES file. Never throws.
using ReadIgesFunction = void (*)(const char* path, ExchangeResult* out);

constexpr const char* kReadStepSymbol = "capmesh_occ_read_step";
constexpr const char* kReadIgesSymbol = "capmesh_occ_read_iges";
constexpr const char* kExchangeDirectory = "occ-readers";

}  // namespace capmesh::occ
