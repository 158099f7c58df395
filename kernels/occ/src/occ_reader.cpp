#include "occ_reader.h"

#include "occ_exchange.h"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <ShapeFix_Shape.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <dlfcn.h>
#include <map>
#include <mutex>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace capmesh::occ {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw ReadError(path + ": " + what); }

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

// What the first bytes say the file is: "step", "iges", "brep", or "".
std::string sniff(const std::string& head) {
    size_t i = 0;
    while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    const std::string rest = head.substr(i);
    if (rest.rfind("ISO-10303-21", 0) == 0) return "step";
    if (rest.rfind("DBRep_DrawableShape", 0) == 0 || rest.rfind("CASCADE Topology", 0) == 0) return "brep";
    // IGES: fixed 80-column records; column 73 of the first is the section letter 'S'.
    const auto eol = head.find_first_of("\r\n");
    if (eol != std::string::npos && eol >= 73 && head[72] == 'S') return "iges";
    return "";
}

std::string format_from_extension(const std::string& path) {
    const std::string ext = lower(fs::path(path).extension().string());
    if (ext == ".step" || ext == ".stp") return "step";
    if (ext == ".iges" || ext == ".igs") return "iges";
    if (ext == ".brep" || ext == ".brp") return "brep";
    return "";
}

size_t face_count(const TopoDS_Shape& shape) {
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    return static_cast<size_t>(faces.Extent());
}

// The directory occ.so itself was loaded from.
fs::path own_directory() {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<void*>(&own_directory), &info) || !info.dli_fname) return {};
    return fs::path(info.dli_fname).parent_path();
}

// `symbol` of occ-readers/`library` next to occ.so, opened on first use and
// kept for the life of the process. A missing or broken reader is the
// installation's fault, not the file's: ReaderMissing.
void* exchange_symbol(const std::string& path, const char* library, const char* symbol) {
    static std::mutex mutex;
    static std::map<std::string, void*> opened;
    std::lock_guard<std::mutex> lock(mutex);
    auto it = opened.find(library);
    if (it == opened.end()) {
        const fs::path file = own_directory() / kExchangeDirectory / library;
        dlerror();
        void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* error = dlerror();
            std::string why = error ? error : "unknown dlopen error";
            // dlerror() starts with the library's path; keep what follows it.
            if (auto pos = why.rfind(": "); pos != std::string::npos) why = why.substr(pos + 2);
            throw ReaderMissing(path + ": the occ kernel's reader " + file.string() + " cannot be loaded (" + why +
                                "): reinstall capmesh");
        }
        it = opened.emplace(library, handle).first;
    }
    void* fn = dlsym(it->second, symbol);
    if (!fn)
        throw ReaderMissing(path + ": the occ kernel's reader " + library + " has no " + symbol + ": reinstall capmesh");
    return fn;
}

ReadResult read_step(const std::string& path, const ReadOptions& o) {
    const auto read = reinterpret_cast<ReadStepFunction>(exchange_symbol(path, "occ_step.so", kReadStepSymbol));
    ExchangeResult r;
    read(path.c_str(), &o.step_roots, &r);
    if (!r.error.empty()) fail(path, r.error);
    ReadResult result;
    result.shape = r.shape;
    result.format = "step";
    result.file_unit = r.file_unit;
    return result;
}

ReadResult read_iges(const std::string& path) {
    const auto read = reinterpret_cast<ReadIgesFunction>(exchange_symbol(path, "occ_iges.so", kReadIgesSymbol));
    ExchangeResult r;
    read(path.c_str(), &r);
    if (!r.error.empty()) fail(path, r.error);
    ReadResult result;
    result.shape = r.shape;
    result.format = "iges";
    result.file_unit = r.file_unit;
    return result;
}

// Edges used by one face only (degenerate edges aside).
int free_edge_count(const TopoDS_Shape& shape) {
    TopTools_IndexedDataMapOfShapeListOfShape faces_of;
    TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of);
    int count = 0;
    for (int i = 1; i <= faces_of.Extent(); ++i)
        if (faces_of(i).Extent() == 1 && !BRep_Tool::Degenerated(TopoDS::Edge(faces_of.FindKey(i)))) ++count;
    return count;
}

double diagonal(const TopoDS_Shape& shape) {
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    if (box.IsVoid()) return 1;
    return std::sqrt(box.SquareExtent());
}

ReadResult read_brep(const std::string& path) {
    ReadResult result;
    BRep_Builder builder;
    if (!BRepTools::Read(result.shape, path.c_str(), builder) || result.shape.IsNull())
        fail(path, "the BREP file could not be read (truncated or corrupt)");
    result.format = "brep";
    return result;
}

}  // namespace

ReadOptions parse_options(const std::string& path, const char* options_json) {
    ReadOptions o;
    if (!options_json || !*options_json) return o;
    const auto j = nlohmann::json::parse(options_json, nullptr, false);
    if (j.is_discarded() || !j.is_object()) fail(path, "kernel options are not a JSON object");
    for (const auto& [key, value] : j.items()) {
        if (key == "heal") {
            if (value.is_boolean()) o.heal = value.get<bool>() ? ReadOptions::Heal::always : ReadOptions::Heal::never;
            else if (value == "auto") o.heal = ReadOptions::Heal::automatic;
            else fail(path, "option heal must be true, false or \"auto\"");
        } else if (key == "sew") {
            if (value.is_boolean()) o.sew = value.get<bool>() ? ReadOptions::Sew::always : ReadOptions::Sew::never;
            else if (value == "auto") o.sew = ReadOptions::Sew::automatic;
            else fail(path, "option sew must be true, false or \"auto\"");
        } else if (key == "sewing_tolerance") {
            if (!value.is_number() || !(value.get<double>() >= 0))
                fail(path, "option sewing_tolerance must be a number >= 0");
            o.sewing_tolerance = value.get<double>();
        } else if (key == "step_roots") {
            if (!value.is_array()) fail(path, "option step_roots must be an array of root numbers");
            for (const auto& r : value) {
                if (!r.is_number_integer()) fail(path, "option step_roots must be an array of root numbers");
                o.step_roots.push_back(r.get<int>());
            }
        } else if (key == "bspline_evaluation") {
            if (value == "native") o.native_bsplines = true;
            else if (value == "occt") o.native_bsplines = false;
            else fail(path, "option bspline_evaluation must be \"native\" or \"occt\"");
        } else {
            fail(path, "the occ kernel has no option '" + key +
                           "' (it has: heal, sew, sewing_tolerance, step_roots, bspline_evaluation)");
        }
    }
    return o;
}

// `shape` with each closed shell that encloses a negative volume turned over,
// so that it faces outwards; the rest as it is.
TopoDS_Shape closed_shells_outwards(const TopoDS_Shape& shape) {
    std::vector<TopoDS_Shape> parts;
    bool changed = false;
    for (TopExp_Explorer x(shape, TopAbs_SHELL); x.More(); x.Next()) {
        TopoDS_Shape shell = x.Current();
        if (BRep_Tool::IsClosed(shell)) {
            GProp_GProps volume;
            BRepGProp::VolumeProperties(shell, volume);
            if (volume.Mass() < 0) {
                shell.Reverse();
                changed = true;
            }
        }
        parts.push_back(shell);
    }
    if (!changed) return shape;
    for (TopExp_Explorer x(shape, TopAbs_FACE, TopAbs_SHELL); x.More(); x.Next()) parts.push_back(x.Current());
    BRep_Builder builder;
    TopoDS_Compound compound;
    builder.MakeCompound(compound);
    for (const auto& p : parts) builder.Add(compound, p);
    return compound;
}

ReadResult read_shape(const std::string& path, const ReadOptions& options) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "no such file");
    if (fs::is_directory(path, ec)) fail(path, "is a directory, not a model file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open the file (permission denied?)");
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    if (head.empty()) fail(path, "the file is empty");

    const std::string by_content = sniff(head), by_extension = format_from_extension(path);
    if (by_content.empty()) {
        if (by_extension == "step") fail(path, "not a STEP file: it does not start with ISO-10303-21");
        if (by_extension == "iges") fail(path, "not an IGES file: its first record is not an 80-column start record");
        if (by_extension == "brep") fail(path, "not a BREP file: it does not start with 'DBRep_DrawableShape'");
        fail(path, "not a STEP, IGES or BREP file");
    }
    ReadResult result;
    try {
        if (by_content == "step") result = read_step(path, options);
        else if (by_content == "iges") result = read_iges(path);
        else result = read_brep(path);
    } catch (const Standard_Failure& e) {
        fail(path, std::string("OpenCASCADE failed to read it: ") + e.GetMessageString());
    }
    if (result.shape.IsNull() || face_count(result.shape) == 0) fail(path, "the model has no faces");
    // OCC converts STEP and IGES lengths to millimetres; BREP has no unit.
    result.length_unit_m = result.format == "brep" ? 0 : 1e-3;

    const bool sew = options.sew == ReadOptions::Sew::always ||
                     (options.sew == ReadOptions::Sew::automatic && free_edge_count(result.shape) > 0);
    if (sew) {
        const bool had_solids = TopExp_Explorer(result.shape, TopAbs_SOLID).More();
        BRepBuilderAPI_Sewing sewing(options.sewing_tolerance > 0 ? options.sewing_tolerance
                                                                  : 1e-5 * diagonal(result.shape));
        sewing.Add(result.shape);
        sewing.Perform();
        if (!sewing.SewedShape().IsNull()) result.shape = sewing.SewedShape();
        // Faces the file held apart (a set of bare surfaces) that sew into a
        // closed shell had no say on which way it faces: outwards. A file
        // that had solids keeps its orientations (a void's shell rightly
        // faces inwards).
        if (!had_solids) result.shape = closed_shells_outwards(result.shape);
    }
    const bool healed_by_translator = result.format != "brep" && !sew;
    if (options.heal == ReadOptions::Heal::always ||
        (options.heal == ReadOptions::Heal::automatic && !healed_by_translator)) {
        ShapeFix_Shape fix(result.shape);
        fix.Perform();
        if (!fix.Shape().IsNull() && face_count(fix.Shape()) > 0) result.shape = fix.Shape();
    }
    return result;
}

}  // namespace capmesh::occ
