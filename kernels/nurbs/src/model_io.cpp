#include "model_io.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace capmesh::nurbs {

using nlohmann::json;

namespace {

// A cursor into the document that knows its JSON pointer, so that every
// complaint names its place.
struct Node {
    const json& j;
    std::string at;
    const std::string& source;

    [[noreturn]] void fail(const std::string& what) const { throw ModelError(source, at.empty() ? "/" : at, what); }

    Node operator[](const char* key) const {
        if (!j.is_object()) fail("expected an object");
        auto it = j.find(key);
        if (it == j.end()) fail(std::string("missing required member '") + key + "'");
        return {*it, at + "/" + key, source};
    }
    Node operator[](size_t i) const { return {j[i], at + "/" + std::to_string(i), source}; }
    Node operator[](int i) const { return (*this)[static_cast<size_t>(i)]; }
    bool has(const char* key) const { return j.is_object() && j.contains(key); }

    double number() const {
        if (!j.is_number()) {
            // NaN and Inf are not JSON; files spell them as strings at best.
            if (j.is_string()) fail("expected a finite number, got the string \"" + j.get<std::string>() + "\"");
            fail("expected a number");
        }
        const double x = j.get<double>();
        if (!std::isfinite(x)) fail("expected a finite number");
        return x;
    }
    int integer() const {
        if (!j.is_number_integer()) fail("expected an integer");
        return j.get<int>();
    }
    bool boolean() const {
        if (!j.is_boolean()) fail("expected true or false");
        return j.get<bool>();
    }
    std::string string() const {
        if (!j.is_string()) fail("expected a string");
        return j.get<std::string>();
    }
    size_t array(size_t min_size = 0) const {
        if (!j.is_array()) fail("expected an array");
        if (j.size() < min_size) fail("expected at least " + std::to_string(min_size) + " entries");
        return j.size();
    }
    template <size_t N>
    Vec<N> vec() const {
        if (array() != N) fail("expected " + std::to_string(N) + " coordinates");
        Vec<N> v;
        for (size_t i = 0; i < N; ++i) v[i] = (*this)[i].number();
        return v;
    }
    std::vector<double> numbers() const {
        std::vector<double> xs(array());
        for (size_t i = 0; i < xs.size(); ++i) xs[i] = (*this)[i].number();
        return xs;
    }
};

template <size_t D>
NurbsCurve<D> read_curve(const Node& n) {
    const int degree = n["degree"].integer();
    std::vector<Vec<D>> poles(n["poles"].array());
    for (size_t i = 0; i < poles.size(); ++i) poles[i] = n["poles"][i].template vec<D>();
    std::vector<double> knots = n["knots"].numbers();
    std::vector<double> weights = n.has("weights") ? n["weights"].numbers() : std::vector<double>{};
    const bool periodic = n.has("periodic") && n["periodic"].boolean();
    const int count = static_cast<int>(poles.size());
    return NurbsCurve<D>(KnotVector(degree, std::move(knots), count, periodic),
                         std::move(poles), std::move(weights));
}

NurbsSurface read_surface(const Node& n) {
    const Node deg = n["degree"];
    if (deg.array() != 2) deg.fail("expected [degree in u, degree in v]");
    const Node kn = n["knots"];
    if (kn.array() != 2) kn.fail("expected [knots in u, knots in v]");
    const Node rows = n["poles"];
    const size_t nu = rows.array(1);
    const size_t nv = rows[0].array(1);
    std::vector<Vec3> poles;
    poles.reserve(nu * nv);
    for (size_t i = 0; i < nu; ++i) {
        const Node row = rows[i];
        if (row.array() != nv) row.fail("every row of poles needs " + std::to_string(nv) + " poles, like row 0");
        for (size_t j = 0; j < nv; ++j) poles.push_back(row[j].vec<3>());
    }
    std::vector<double> weights;
    if (n.has("weights")) {
        const Node w = n["weights"];
        if (w.array() != nu) w.fail("expected " + std::to_string(nu) + " rows of weights, one per row of poles");
        for (size_t i = 0; i < nu; ++i) {
            const Node row = w[i];
            if (row.array() != nv) row.fail("expected " + std::to_string(nv) + " weights in this row");
            for (size_t j = 0; j < nv; ++j) {
                // Checked here so the pointer names the weight itself.
                const double x = row[j].number();
                if (!(x > 0)) {
                    std::ostringstream what;
                    what << "weight " << x << " is not positive";
                    row[j].fail(what.str());
                }
                weights.push_back(x);
            }
        }
    }
    bool periodic[2] = {false, false};
    if (n.has("periodic")) {
        const Node p = n["periodic"];
        if (p.array() != 2) p.fail("expected [periodic in u, periodic in v]");
        periodic[0] = p[0].boolean();
        periodic[1] = p[1].boolean();
    }
    return NurbsSurface(KnotVector(deg[0].integer(), kn[0].numbers(), static_cast<int>(nu), periodic[0]),
                        KnotVector(deg[1].integer(), kn[1].numbers(), static_cast<int>(nv), periodic[1]),
                        std::move(poles), std::move(weights));
}

Model read_document(const json& doc, const std::string& source) {
    const Node root{doc, "", source};
    if (!doc.is_object()) root.fail("a model is a JSON object");
    if (root["format"].string() != "capmesh-nurbs") root["format"].fail("expected \"capmesh-nurbs\"");
    if (root["version"].integer() != 1) root["version"].fail("only version 1 is supported");
    Model m;
    m.source = source;
    if (root.has("tolerance")) {
        m.tolerance = root["tolerance"].number();
        if (!(m.tolerance > 0)) root["tolerance"].fail("the tolerance must be positive");
    }
    if (root.has("length_unit_m")) {
        m.length_unit_m = root["length_unit_m"].number();
        if (!(m.length_unit_m > 0)) root["length_unit_m"].fail("the length unit must be positive");
    }

    const Node verts = root["vertices"];
    m.vertices.resize(verts.array());
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        m.vertices[i].p = verts[i]["point"].vec<3>();
        if (verts[i].has("name")) m.vertices[i].name = verts[i]["name"].string();
    }

    const Node edges = root["edges"];
    m.edges.resize(edges.array());
    for (size_t i = 0; i < m.edges.size(); ++i) {
        const Node e = edges[i];
        Edge& edge = m.edges[i];
        const Node vs = e["vertices"];
        const size_t nv = vs.array(1);
        if (nv > 2) vs.fail("an edge has one vertex (closed or degenerate) or two");
        edge.v0 = vs[0].integer();
        edge.v1 = nv == 2 ? vs[1].integer() : edge.v0;
        const Node range = e["range"];
        if (range.array() != 2) range.fail("expected [t0, t1]");
        edge.t0 = range[0].number();
        edge.t1 = range[1].number();
        edge.degenerate = e.has("degenerate") && e["degenerate"].boolean();
        if (e.has("curve")) {
            if (edge.degenerate) e["curve"].fail("a degenerate edge has no 3D curve");
            edge.curve = read_curve<3>(e["curve"]);
        }
        if (e.has("name")) edge.name = e["name"].string();
    }

    const Node faces = root["faces"];
    m.faces.resize(faces.array());
    for (size_t f = 0; f < m.faces.size(); ++f) {
        const Node fn = faces[f];
        Face& face = m.faces[f];
        face.surface = read_surface(fn["surface"]);
        face.sense = fn.has("sense") ? fn["sense"].integer() : 1;
        if (face.sense != 1 && face.sense != -1) fn["sense"].fail("the sense must be 1 or -1");
        if (fn.has("name")) face.name = fn["name"].string();
        const Node loops = fn["loops"];
        for (size_t l = 0; l < loops.array(1); ++l) {
            const Node ln = loops[l];
            Loop loop;
            loop.face = static_cast<int>(f);
            const int loop_index = static_cast<int>(m.loops.size());
            for (size_t k = 0; k < ln.array(1); ++k) {
                const Node cn = ln[k];
                Coedge co;
                co.edge = cn["edge"].integer();
                co.sense = cn.has("sense") ? cn["sense"].integer() : 1;
                co.pcurve = read_curve<2>(cn["pcurve"]);
                co.loop = loop_index;
                co.face = static_cast<int>(f);
                loop.coedges.push_back(static_cast<int>(m.coedges.size()));
                m.coedges.push_back(std::move(co));
            }
            face.loops.push_back(loop_index);
            m.loops.push_back(std::move(loop));
        }
    }

    if (root.has("shells")) {
        const Node shells = root["shells"];
        m.shells.resize(shells.array());
        for (size_t s = 0; s < m.shells.size(); ++s) {
            const Node fs = shells[s]["faces"];
            for (size_t k = 0; k < fs.array(1); ++k) m.shells[s].faces.push_back(fs[k].integer());
        }
    }
    if (root.has("regions")) {
        const Node regions = root["regions"];
        m.regions.resize(regions.array());
        for (size_t r = 0; r < m.regions.size(); ++r) {
            const Node ss = regions[r]["shells"];
            for (size_t k = 0; k < ss.array(1); ++k) m.regions[r].shells.push_back(ss[k].integer());
        }
    }
    if (auto p = finalize_model(m)) throw ModelError(source, p->where, p->what);
    return m;
}

// Line and column (1-based) of a byte offset, for JSON syntax errors.
std::string line_column(const std::string& text, size_t offset) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

template <size_t D>
json curve_json(const NurbsCurve<D>& c) {
    json poles = json::array();
    for (const auto& p : c.poles()) poles.push_back(p.v);
    json j = {{"degree", c.knots().degree()}, {"knots", c.knots().knots()}, {"poles", poles}};
    if (c.rational()) j["weights"] = c.weights();
    if (c.knots().periodic()) j["periodic"] = true;
    return j;
}

json surface_json(const NurbsSurface& s) {
    json poles = json::array(), weights = json::array();
    for (int i = 0; i < s.nu(); ++i) {
        json row = json::array(), wrow = json::array();
        for (int j = 0; j < s.nv(); ++j) {
            row.push_back(s.pole(i, j).v);
            wrow.push_back(s.weight(i, j));
        }
        poles.push_back(row);
        weights.push_back(wrow);
    }
    json j = {{"degree", {s.u_knots().degree(), s.v_knots().degree()}},
              {"knots", {s.u_knots().knots(), s.v_knots().knots()}},
              {"poles", poles}};
    if (!s.weights().empty()) j["weights"] = weights;
    if (s.u_knots().periodic() || s.v_knots().periodic())
        j["periodic"] = {s.u_knots().periodic(), s.v_knots().periodic()};
    return j;
}

}  // namespace

Model read_model(const std::string& text, const std::string& source) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        // nlohmann's text starts with "[json.exception.parse_error.101] parse error at line 1, column 2: ".
        if (auto pos = what.find(": "); pos != std::string::npos) what = what.substr(pos + 2);
        if (auto pos = what.find("syntax error while parsing value - "); pos != std::string::npos)
            what = what.substr(pos + 35);
        throw ModelError(source, line_column(text, e.byte == 0 ? 0 : e.byte - 1), "not valid JSON: " + what);
    } catch (const json::out_of_range& e) {
        // A number too large for a double, e.g. 1e999: find it to say where.
        std::string what = e.what();
        std::string where = "/";
        if (auto a = what.find('\''), b = what.rfind('\''); a != std::string::npos && b > a) {
            const std::string token = what.substr(a + 1, b - a - 1);
            if (auto pos = text.find(token); pos != std::string::npos) where = line_column(text, pos);
            what = "the number " + token + " is too large (infinite coordinates are not allowed)";
        }
        throw ModelError(source, where, what);
    }
    return read_document(doc, source);
}

Model read_model_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ModelError(path, "/", "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().empty()) throw ModelError(path, "/", "the file is empty");
    return read_model(text.str(), path);
}

json write_model(const Model& m) {
    json doc = {{"format", "capmesh-nurbs"}, {"version", 1}, {"tolerance", m.tolerance}};
    if (m.length_unit_m > 0) doc["length_unit_m"] = m.length_unit_m;
    json verts = json::array();
    for (const auto& v : m.vertices) {
        json j = {{"point", v.p.v}};
        if (!v.name.empty()) j["name"] = v.name;
        verts.push_back(j);
    }
    json edges = json::array();
    for (const auto& e : m.edges) {
        json j = {{"vertices", e.v0 == e.v1 ? json{e.v0} : json{e.v0, e.v1}}, {"range", {e.t0, e.t1}}};
        if (e.curve) j["curve"] = curve_json(*e.curve);
        else j["degenerate"] = true;
        if (!e.name.empty()) j["name"] = e.name;
        edges.push_back(j);
    }
    json faces = json::array();
    for (const auto& f : m.faces) {
        json loops = json::array();
        for (int l : f.loops) {
            json loop = json::array();
            for (int c : m.loops[static_cast<size_t>(l)].coedges) {
                const Coedge& co = m.coedges[static_cast<size_t>(c)];
                loop.push_back({{"edge", co.edge}, {"sense", co.sense}, {"pcurve", curve_json(co.pcurve)}});
            }
            loops.push_back(loop);
        }
        json j = {{"surface", surface_json(f.surface)}, {"sense", f.sense}, {"loops", loops}};
        if (!f.name.empty()) j["name"] = f.name;
        faces.push_back(j);
    }
    doc["vertices"] = verts;
    doc["edges"] = edges;
    doc["faces"] = faces;
    if (!m.shells.empty()) {
        json shells = json::array();
        for (const auto& s : m.shells) shells.push_back({{"faces", s.faces}});
        doc["shells"] = shells;
    }
    if (!m.regions.empty()) {
        json regions = json::array();
        for (const auto& r : m.regions) regions.push_back({{"shells", r.shells}});
        doc["regions"] = regions;
    }
    return doc;
}

}  // namespace capmesh::nurbs
