// `capmesh inspect --json` against counts computed here, independently, with
// OpenCASCADE's own readers and TopExp, on every file of the shared corpus.
#include "shared_corpus.h"
#include <catch2/catch.hpp>

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeFix_Shape.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path corpus() { return capmesh::test::shared_geometry(); }

TopoDS_Shape reference_read(const fs::path& file) {
    const std::string ext = file.extension().string();
    TopoDS_Shape shape;
    if (ext == ".brep") {
        BRep_Builder b;
        BRepTools::Read(shape, file.c_str(), b);
    } else if (ext == ".igs" || ext == ".iges") {
        IGESControl_Reader r;
        r.ReadFile(file.c_str());
        r.TransferRoots();
        shape = r.OneShape();
    } else {
        STEPControl_Reader r;
        r.ReadFile(file.c_str());
        r.TransferRoots();
        shape = r.OneShape();
    }
    return shape;
}

struct Counts {
    int faces = 0, edges = 0, degenerate = 0;
};

Counts reference_counts(const TopoDS_Shape& shape) {
    TopTools_IndexedMapOfShape faces, edges;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    TopExp::MapShapes(shape, TopAbs_EDGE, edges);
    Counts c{faces.Extent(), edges.Extent(), 0};
    for (int i = 1; i <= edges.Extent(); ++i) c.degenerate += BRep_Tool::Degenerated(TopoDS::Edge(edges(i)));
    return c;
}

nlohmann::json inspect(const fs::path& file, const std::string& options) {
    const std::string cmd = std::string("'") + CAPMESH_EXE + "' inspect --json '" + file.string() +
                            "' --kernel-options '" + options + "' 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    REQUIRE(pipe);
    std::string out;
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
    INFO(out);
    return nlohmann::json::parse(out);
}

}  // namespace

TEST_CASE("inspect counts agree with OpenCASCADE's TopExp on every corpus file", "[occ][corpus]") {
    CAPMESH_SKIP_WITHOUT_CORPUS();
    const fs::path dir = corpus();
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".brep" && ext != ".stp" && ext != ".step" && ext != ".igs" && ext != ".iges") continue;
        INFO(entry.path().filename().string());
        const TopoDS_Shape raw = reference_read(entry.path());
        REQUIRE_FALSE(raw.IsNull());
        // Without healing the kernel must see exactly what the file holds...
        const Counts want = reference_counts(raw);
        const auto got = inspect(entry.path(), "{\"heal\": false, \"sew\": false}")["counts"];
        CHECK(got["faces"] == want.faces);
        CHECK(got["edges"] == want.edges);
        CHECK(got["degenerate_edges"] == want.degenerate);
        // ...and with healing, what ShapeFix makes of it.
        ShapeFix_Shape fix(raw);
        fix.Perform();
        const Counts healed = reference_counts(fix.Shape());
        const auto got_healed = inspect(entry.path(), "{\"heal\": true, \"sew\": false}")["counts"];
        CHECK(got_healed["faces"] == healed.faces);
        CHECK(got_healed["edges"] == healed.edges);
        CHECK(got_healed["degenerate_edges"] == healed.degenerate);
        // By default only a BREP file is healed: the STEP and IGES
        // translators have run ShapeFix already, and a second pass changes
        // nothing.
        const auto by_default = inspect(entry.path(), "{\"sew\": false}")["counts"];
        const Counts& expected = ext == ".brep" ? healed : want;
        CHECK(by_default["faces"] == expected.faces);
        CHECK(by_default["edges"] == expected.edges);
        if (ext != ".brep") CHECK(healed.edges == want.edges);
        // By default, faces stored apart are sewn: sewing never adds free
        // edges, and never loses a face.
        const auto sewn = inspect(entry.path(), "{}");
        CHECK(sewn["counts"]["faces"] == healed.faces);
        CHECK(sewn["counts"]["free_edges"].get<int>() <= inspect(entry.path(), "{\"sew\": false}")["counts"]["free_edges"].get<int>());
        ++files;
    }
    CHECK(files >= 16);
}
