#include "msh_reader.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace capmesh::bench {
namespace {

// A whitespace tokenizer over the whole file that knows its line number, so
// every error can say where it happened.
class Tokens {
public:
    Tokens(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

    bool next(std::string& out) {
        skip_space();
        if (pos_ >= text_.size()) return false;
        const size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
        out.assign(text_, start, pos_ - start);
        return true;
    }
    std::string word(const char* what) {
        std::string w;
        if (!next(w)) fail(std::string("the file ends where ") + what + " was expected");
        return w;
    }
    int64_t integer(const char* what) {
        const std::string w = word(what);
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(w.c_str(), &end, 10);
        if (*end != '\0' || errno != 0) fail(std::string(what) + " is not an integer: '" + w + "'");
        return v;
    }
    double real(const char* what) {
        const std::string w = word(what);
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (*end != '\0') fail(std::string(what) + " is not a number: '" + w + "'");
        return v;
    }
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw MshError(path_ + ":" + std::to_string(line()) + ": " + what);
    }
    size_t line() const {
        size_t n = 1;
        for (size_t i = 0; i < pos_ && i < text_.size(); ++i) n += text_[i] == '\n';
        return n;
    }

private:
    void skip_space() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    std::string path_, text_;
    size_t pos_ = 0;
};

struct Reader {
    Tokens& t;
    SurfaceMesh mesh;
    std::unordered_map<int64_t, uint32_t> index_of;  // node tag -> index
    std::vector<std::pair<std::array<int64_t, 3>, int>> pending;  // triangles by node tag

    void add_node(int64_t tag, const std::array<double, 3>& p) {
        if (!index_of.emplace(tag, static_cast<uint32_t>(mesh.nodes.size())).second)
            t.fail("node " + std::to_string(tag) + " is defined twice");
        mesh.nodes.push_back(p);
    }

    void nodes41() {
        const int64_t blocks = t.integer("the number of node blocks");
        t.integer("the number of nodes");
        t.integer("the smallest node tag");
        t.integer("the largest node tag");
        for (int64_t b = 0; b < blocks; ++b) {
            t.integer("an entity dimension");
            t.integer("an entity tag");
            const bool parametric = t.integer("the parametric flag") != 0;
            const int64_t n = t.integer("a block's node count");
            if (n < 0) t.fail("a negative node count");
            std::vector<int64_t> tags(static_cast<size_t>(n));
            for (auto& g : tags) g = t.integer("a node tag");
            for (int64_t i = 0; i < n; ++i) {
                std::array<double, 3> p{t.real("x"), t.real("y"), t.real("z")};
                if (parametric) t.skip_line();  // u (v): not needed
                add_node(tags[static_cast<size_t>(i)], p);
            }
        }
    }

    void elements41() {
        const int64_t blocks = t.integer("the number of element blocks");
        t.integer("the number of elements");
        t.integer("the smallest element tag");
        t.integer("the largest element tag");
        for (int64_t b = 0; b < blocks; ++b) {
            t.integer("an entity dimension");
            const int entity = static_cast<int>(t.integer("an entity tag"));
            const int64_t type = t.integer("an element type");
            const int64_t n = t.integer("a block's element count");
            const int per = nodes_of(type);
            for (int64_t i = 0; i < n; ++i) {
                t.integer("an element tag");
                std::array<int64_t, 3> v{};
                for (int k = 0; k < per; ++k) {
                    const int64_t g = t.integer("an element's node tag");
                    if (type == 2) v[static_cast<size_t>(k)] = g;
                }
                if (type == 2) pending.push_back({v, entity});
            }
        }
    }

    void elements22() {
        const int64_t n = t.integer("the number of elements");
        for (int64_t i = 0; i < n; ++i) {
            t.integer("an element tag");
            const int64_t type = t.integer("an element type");
            const int64_t ntags = t.integer("the number of tags");
            int entity = 0;
            for (int64_t k = 0; k < ntags; ++k) {
                const int64_t g = t.integer("an element tag value");
                if (k == 1) entity = static_cast<int>(g);  // the elementary entity
            }
            const int per = nodes_of(type);
            std::array<int64_t, 3> v{};
            for (int k = 0; k < per; ++k) {
                const int64_t g = t.integer("an element's node tag");
                if (type == 2) v[static_cast<size_t>(k)] = g;
            }
            if (type == 2) pending.push_back({v, entity});
        }
    }

    void nodes22() {
        const int64_t n = t.integer("the number of nodes");
        for (int64_t i = 0; i < n; ++i) {
            const int64_t tag = t.integer("a node tag");
            add_node(tag, {t.real("x"), t.real("y"), t.real("z")});
        }
    }

    int nodes_of(int64_t type) const {
        switch (type) {
            case 15: return 1;  // point
            case 1: return 2;   // line
            case 2: return 3;   // triangle
            case 3: return 4;   // quadrangle
            case 4: return 4;   // tetrahedron
            case 8: return 3;   // second-order line
            case 9: return 6;   // second-order triangle
            default: t.fail("element type " + std::to_string(type) + " is not supported (first-order meshes only)");
        }
    }

    void resolve() {
        mesh.triangles.reserve(pending.size());
        mesh.surface.reserve(pending.size());
        for (const auto& [v, entity] : pending) {
            std::array<uint32_t, 3> tri{};
            for (size_t k = 0; k < 3; ++k) {
                const auto it = index_of.find(v[k]);
                if (it == index_of.end()) t.fail("a triangle uses node " + std::to_string(v[k]) + ", which is not defined");
                tri[k] = it->second;
            }
            mesh.triangles.push_back(tri);
            mesh.surface.push_back(entity);
        }
    }
};

}  // namespace

SurfaceMesh read_msh(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MshError(path + ": cannot open the file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    Tokens t(path, buffer.str());
    Reader r{t, {}, {}, {}};
    std::string w, version;
    bool seen_format = false, seen_elements = false;
    while (t.next(w)) {
        if (w == "$MeshFormat") {
            version = t.word("the format version");
            const int64_t binary = t.integer("the file type");
            t.integer("the data size");
            if (binary != 0) t.fail("binary MSH is not read here; write ASCII MSH");
            if (version != "4.1" && version.rfind("2.", 0) != 0)
                t.fail("MSH version " + version + " is not supported (4.1 or 2.x)");
            seen_format = true;
        } else if (w == "$Nodes") {
            if (!seen_format) t.fail("$Nodes before $MeshFormat");
            version == "4.1" ? r.nodes41() : r.nodes22();
        } else if (w == "$Elements") {
            if (!seen_format) t.fail("$Elements before $MeshFormat");
            version == "4.1" ? r.elements41() : r.elements22();
            seen_elements = true;
        } else if (w.size() > 1 && w[0] == '$' && w.rfind("$End", 0) != 0) {
            // Another section: skip to its end marker.
            const std::string end = "$End" + w.substr(1);
            std::string x;
            while (t.next(x) && x != end) {}
        }
    }
    if (!seen_format) throw MshError(path + ": not an MSH file (no $MeshFormat)");
    if (!seen_elements) throw MshError(path + ": the file has no $Elements section");
    r.resolve();
    return std::move(r.mesh);
}

}  // namespace capmesh::bench
