// Streamed mesh writing: the pieces handed to the file are at most about a
// megabyte each and add up to exactly the bytes the whole-string writer makes.
#include "atomic_file.h"
#include "writers/mesh_formats.h"
#include "writers/msh41_writer.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace capmesh::host;

namespace {

// A flat grid of n x n quads split in two, on face 0; big enough for
// several megabytes of ASCII MSH.
MeshData grid(int n) {
    MeshData m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            capmesh_node node{};
            node.id = static_cast<int64_t>(m.nodes.size());
            node.p[0] = i * 0.1;
            node.p[1] = j * 0.1;
            node.dim = CAPMESH_FACE;
            node.entity = 0;
            node.param[0] = i;
            node.param[1] = j;
            m.nodes.push_back(node);
        }
    auto id = [&](int i, int j) { return static_cast<int64_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            m.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, 0});
            m.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}, 0});
        }
    return m;
}

}  // namespace

TEST_CASE("streamed MSH 4.1 is the whole-string MSH 4.1, in pieces of about 1 MB", "[smoke][writers]") {
    const MeshData m = grid(300);  // 180 000 triangles
    const MeshOutput out{m, {0, 0, 1}, {"plate"}};
    for (bool binary : {false, true}) {
        const std::string whole = write_msh41(out, binary);
        std::string joined;
        size_t pieces = 0, largest = 0;
        stream_msh41(out, binary, [&](std::string_view piece) {
            joined += piece;
            ++pieces;
            largest = std::max(largest, piece.size());
        });
        INFO((binary ? "binary" : "ascii") << ": " << whole.size() << " bytes in " << pieces << " pieces");
        CHECK(joined == whole);
        CHECK(pieces >= whole.size() / (1u << 20));
        CHECK(pieces > 2);
        CHECK(largest < (1u << 20) + 4096);
    }
}

TEST_CASE("a streamed write that fails half-way leaves no file", "[smoke][writers]") {
    const auto dir = std::filesystem::temp_directory_path() / "capmesh_streamed_write";
    std::filesystem::create_directories(dir);
    const auto path = dir / "mesh.msh";
    std::filesystem::remove(path);
    CHECK_THROWS(write_file_atomically(path, [](const std::function<void(std::string_view)>& write) {
        write("$MeshFormat\n");
        throw std::runtime_error("the writer gave up");
    }));
    CHECK(!std::filesystem::exists(path));
    size_t left = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) left += e.path().filename() != "mesh.msh";
    CHECK(left == 0);  // no temporary left behind either
    write_file_atomically(path, [](const std::function<void(std::string_view)>& write) {
        write("a");
        write("b");
    });
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    CHECK(s.str() == "ab");
    std::filesystem::remove_all(dir);
}
