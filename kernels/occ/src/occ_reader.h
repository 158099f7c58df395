// Reading STEP, IGES and BREP files into one healed OpenCASCADE shape.
#pragma once

#include <TopoDS_Shape.hxx>

#include <stdexcept>
#include <string>
#include <vector>

namespace capmesh::occ {

struct ReadOptions {
    // ShapeFix_Shape after reading. OpenCASCADE's STEP and IGES translators
    // run it themselves (FixShape in XSTEPResource/STEP and IGES), so
    // automatic heals only what they did not: a BREP file, or a shape sewn
    // after translation. A second pass changed no corpus mesh and took a
    // quarter of loading Kurbelwelle or t20_data (STEP, not sewn).
    enum class Heal { automatic, always, never } heal = Heal::automatic;
    // Sewing with BRepBuilderAPI_Sewing joins faces that a file stores apart
    // (IGES always, STEP often), so that a closed model meshes watertight.
    enum class Sew { automatic, always, never } sew = Sew::automatic;  // automatic: when the shape has free edges
    double sewing_tolerance = 0;      // 0: 1e-5 of the bounding-box diagonal
    std::vector<int> step_roots;      // 1-based STEP roots to transfer; empty: all
    // B-spline faces evaluated by capmesh's NURBS code ("native") or by
    // OpenCASCADE's ("occt"), for comparison (occ_surface.h).
    bool native_bsplines = true;
};

// Parses the kernel options JSON ({"heal": true|false|"auto", "sew": true|false|"auto",
// "sewing_tolerance": number, "step_roots": [int...], "bspline_evaluation":
// "native"|"occt"}). Throws ReadError
// naming the option.
ReadOptions parse_options(const std::string& path, const char* options_json);

struct ReadResult {
    TopoDS_Shape shape;
    std::string format;     // "step", "iges" or "brep"
    std::string file_unit;  // as the file states it, "" if it says nothing
    double length_unit_m;   // metres per model unit after reading (OCC works in mm)
};

// A one-line problem with the input: "<path>: <what>".
class ReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The installation lacks the STEP or IGES reader library (occ_exchange.h):
// "<path>: <which reader and why>". Not the file's fault: a plugin error.
class ReaderMissing : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Recognises the format by content first, by extension second. Throws
// ReadError for anything that is not a readable model with at least one face.
ReadResult read_shape(const std::string& path, const ReadOptions& options);

}  // namespace capmesh::occ
