// The mesher plugin org.capmesh.afront: a thin C-ABI wrapper over the
// mesher library. Parses and checks its parameters, meshes through the
// kernel it is handed, and emits the result into the host's sink.
#include "afront/afront.h"

#include <capmesh/capmesh.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using capmesh::KernelView;
using namespace capmesh::mesher;

const char* const kSchema = R"json({
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "title": "afront mesher parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "optimize_passes": {"type": "integer", "minimum": 0, "maximum": 50, "default": 4, "description": "swap and smoothing passes per face, each stopping early once nothing changes; a face still holding a triangle under 10 degrees gets two more; 0 turns the optimization off"},
    "slide_edge_nodes": {"type": "boolean", "default": true, "description": "once every face is meshed, slide the nodes inside model edges along them where that raises the gamma of the triangles on both sides, and smooth the face nodes beside them again"},
    "ridges": {"type": "boolean", "default": true, "description": "keep mesh edges along ridges inside a face: lines where the surface turns by 30 degrees or more within a quarter of the size (a C0 crease, a leading edge far sharper than the size), found from the surface normals; false leaves them to the front"},
    "front_order": {"enum": ["layers", "shortest"], "default": "layers", "description": "layers from the boundary (paper section 3.2), or the shortest 3D front edge first"},
    "algorithm": {"enum": ["front", "refined-delaunay"], "default": "front", "description": "the advancing front (a face whose front mesh folds against the surface is built again from the refined initial mesh, and the report says so), or the refined initial mesh alone"},
    "singularities": {
      "type": "object",
      "additionalProperties": false,
      "description": "the job's singularities block: semi-structured layers at collapsed sides and points (paper section 4.2)",
      "properties": {
        "layers": {"type": "boolean", "default": true, "description": "build the layers before the front; false leaves the front alone up to the singular points"},
        "max_layers": {"type": "integer", "minimum": 1, "maximum": 200, "default": 20, "description": "at most this many layers at each collapsed side"}
      }
    }
  }
})json";

const char* parameter_schema() { return kSchema; }

void say(char* message, size_t capacity, const std::string& text) {
    if (message && capacity) std::snprintf(message, capacity, "%s", text.c_str());
}

// The keys of the request's sizes block (capmesh/mesher.h) this mesher honours.
const char* sizes_honoured() {
    return R"(["global", "min", "max", "gradation", "faces", "edges", "curvature", "boxes"])";
}

// Reads the request's sizes block into the size options; throws
// std::invalid_argument naming the bad entry (the host checks the block
// against its job schema; a host of another make may not).
void read_sizes(const char* text, SizeOptions& sizes) {
    if (!text || !*text) return;
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("the sizes block is not a JSON object");
    auto positive = [](const nlohmann::json& v, const std::string& what) {
        if (!v.is_number() || !(v.get<double>() > 0)) throw std::invalid_argument("sizes." + what + " must be a positive number");
        return v.get<double>();
    };
    for (const auto& [key, value] : j.items()) {
        if (key == "global") sizes.h = positive(value, key);
        else if (key == "min") sizes.h_min = positive(value, key);
        else if (key == "max") sizes.h_max = positive(value, key);
        else if (key == "gradation") {
            if (!value.is_number() || !(value.get<double>() >= 1)) throw std::invalid_argument("sizes.gradation must be a number >= 1");
            sizes.gradation = value.get<double>();
        } else if (key == "faces" || key == "edges") {
            if (!value.is_object()) throw std::invalid_argument("sizes." + key + " must map indices to sizes");
            for (const auto& [id, h] : value.items())
                (key == "faces" ? sizes.face_h : sizes.edge_h)[std::stoi(id)] = positive(h, key + "/" + id);
        } else if (key == "curvature") {
            if (!value.is_object()) throw std::invalid_argument("sizes.curvature must be an object");
            for (const auto& [c, v] : value.items()) {
                if (!v.is_number() || !(v.get<double>() >= 0)) throw std::invalid_argument("sizes.curvature." + c + " must be a number >= 0");
                if (c == "chordal_tolerance") sizes.chordal_tolerance = v.get<double>();
                else if (c == "max_angle_deg") sizes.max_angle_deg = v.get<double>();
                else throw std::invalid_argument("unknown sizes.curvature." + c);
            }
        } else if (key == "boxes") {
            if (!value.is_array()) throw std::invalid_argument("sizes.boxes must be an array of boxes");
            for (const auto& b : value) {
                MetricBox box{};
                for (int c = 0; c < 3; ++c) {
                    box.lo[c] = b.at("min").at(static_cast<size_t>(c)).get<double>();
                    box.hi[c] = b.at("max").at(static_cast<size_t>(c)).get<double>();
                }
                box.metric = isotropic(positive(b.at("size"), "boxes/size"));
                sizes.boxes.push_back(box);
            }
        } else {
            throw std::invalid_argument("unknown sizes." + key);
        }
    }
}

// Reads the parameters; throws std::invalid_argument naming the bad one.
MeshOptions parse(const char* text) {
    MeshOptions o;
    if (!text || !*text) return o;
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("the mesher parameters are not a JSON object");
    for (const auto& [key, value] : j.items()) {
        if (key == "optimize_passes") o.optimize_passes = value.get<int>();
        else if (key == "slide_edge_nodes") {
            if (!value.is_boolean()) throw std::invalid_argument("parameter 'slide_edge_nodes' must be true or false");
            o.slide_edge_nodes = value.get<bool>();
        }
        else if (key == "ridges") {
            if (!value.is_boolean()) throw std::invalid_argument("parameter 'ridges' must be true or false");
            o.ridges = value.get<bool>();
        }
        else if (key == "singularities") {
            if (!value.is_object()) throw std::invalid_argument("parameter 'singularities' must be an object");
            for (const auto& [k, v] : value.items()) {
                if (k == "layers") {
                    if (!v.is_boolean()) throw std::invalid_argument("parameter 'singularities.layers' must be true or false");
                    o.layers.enabled = v.get<bool>();
                } else if (k == "max_layers") {
                    if (!v.is_number_integer() || v.get<int>() < 1)
                        throw std::invalid_argument("parameter 'singularities.max_layers' must be a positive integer");
                    o.layers.max_layers = v.get<int>();
                } else {
                    throw std::invalid_argument("unknown parameter 'singularities." + k + "'");
                }
            }
        }
        else if (key == "front_order" || key == "algorithm") {
            const std::string v = value.is_string() ? value.get<std::string>() : "";
            if (key == "front_order" && (v == "layers" || v == "shortest"))
                o.front_order = v == "layers" ? FrontOrder::layers : FrontOrder::shortest;
            else if (key == "algorithm" && (v == "front" || v == "refined-delaunay"))
                o.advancing_front = v == "front";
            else
                throw std::invalid_argument("parameter '" + key + "' must be " +
                                            (key == "front_order" ? "\"layers\" or \"shortest\"" : "\"front\" or \"refined-delaunay\""));
        } else {
            throw std::invalid_argument("unknown parameter '" + key + "'");
        }
    }
    return o;
}

capmesh_status mesh(const capmesh_mesh_request* request, const capmesh_mesh_sink* sink, char* message, size_t capacity) {
    try {
        if (!request || !sink || !request->kernel || !request->model) {
            say(message, capacity, "the mesh request is incomplete");
            return CAPMESH_BAD_INPUT;
        }
        MeshOptions o = parse(request->parameters_json);
        if (CAPMESH_HAS_SLOT(request, capmesh_mesh_request, sizes_json)) read_sizes(request->sizes_json, o.sizes);
        o.threads = std::max(1, request->threads);
        if (request->faces)
            o.faces.assign(request->faces, request->faces + request->face_count);
        const KernelView k(*request->kernel, request->model);
        const capmesh_host* host = request->host;
        MeshCallbacks cb;
        if (host && host->is_cancelled) cb.cancelled = [host] { return host->is_cancelled(host) != 0; };
        if (host && host->progress) cb.progress = [host](double f, const char* stage) { host->progress(host, f, stage); };
        SurfaceMesh m = mesh_surface(k, o, cb);
        if (cb.cancelled && cb.cancelled()) {
            say(message, capacity, "cancelled");
            return CAPMESH_CANCELLED;
        }
        // Emit: nodes first, then triangles and segments (ids are 0-based
        // node indices), in pieces, and free each array once sent: a whole
        // copy in the ABI's records (56 bytes a node, 32 a triangle) beside
        // the mesh and the host's copy was the run's peak memory.
        constexpr size_t kPiece = size_t{1} << 16;
        const size_t triangle_count = m.triangles.size();
        capmesh_status s = CAPMESH_OK;
        // Each kind is announced when it comes, after the arrays before it
        // are freed: the host's copy and ours overlap as little as they can.
        const bool can_reserve = CAPMESH_HAS_SLOT(sink, capmesh_mesh_sink, reserve) && sink->reserve;
        if (can_reserve && (s = sink->reserve(sink->sink_data, m.nodes.p.size(), 0, 0)) != CAPMESH_OK) return s;
        std::vector<capmesh_node> nodes;
        for (size_t begin = 0; begin < m.nodes.p.size() && s == CAPMESH_OK; begin += kPiece) {
            const size_t end = std::min(m.nodes.p.size(), begin + kPiece);
            nodes.resize(end - begin);
            for (size_t i = begin; i < end; ++i) {
                capmesh_node& n = nodes[i - begin];
                n.id = static_cast<int64_t>(i);
                std::copy(m.nodes.p[i].begin(), m.nodes.p[i].end(), n.p);
                n.dim = m.nodes.dim[i];
                n.entity = m.nodes.entity[i];
                n.param[0] = m.node_uv[2 * i];
                n.param[1] = m.node_uv[2 * i + 1];
            }
            s = sink->add_nodes(sink->sink_data, nodes.data(), nodes.size());
        }
        if (s != CAPMESH_OK) return s;
        if (CAPMESH_HAS_SLOT(sink, capmesh_mesh_sink, add_node_sizes) && sink->add_node_sizes) {
            std::vector<int64_t> ids;
            for (size_t begin = 0; begin < m.node_size.size() && s == CAPMESH_OK; begin += kPiece) {
                const size_t end = std::min(m.node_size.size(), begin + kPiece);
                ids.resize(end - begin);
                for (size_t i = begin; i < end; ++i) ids[i - begin] = static_cast<int64_t>(i);
                s = sink->add_node_sizes(sink->sink_data, ids.data(), m.node_size.data() + begin, ids.size());
            }
            if (s != CAPMESH_OK) return s;
        }
        std::vector<std::array<double, 3>>().swap(m.nodes.p);
        std::vector<capmesh_kind>().swap(m.nodes.dim);
        std::vector<int>().swap(m.nodes.entity);
        std::vector<double>().swap(m.nodes.param);
        std::vector<double>().swap(m.node_uv);
        std::vector<double>().swap(m.node_size);
        if (can_reserve && (s = sink->reserve(sink->sink_data, 0, m.triangles.size(), m.segments.size())) != CAPMESH_OK)
            return s;
        std::vector<capmesh_triangle> tris;
        for (size_t begin = 0; begin < m.triangles.size() && s == CAPMESH_OK; begin += kPiece) {
            const size_t end = std::min(m.triangles.size(), begin + kPiece);
            tris.resize(end - begin);
            for (size_t i = begin; i < end; ++i) {
                for (int c = 0; c < 3; ++c) tris[i - begin].nodes[c] = m.triangles[i][static_cast<size_t>(c)];
                tris[i - begin].face = m.triangle_face[i];
            }
            s = sink->add_triangles(sink->sink_data, tris.data(), tris.size());
        }
        if (s != CAPMESH_OK) return s;
        std::vector<std::array<int, 3>>().swap(m.triangles);
        std::vector<int>().swap(m.triangle_face);
        std::vector<capmesh_segment> segs(m.segments.size());
        for (size_t i = 0; i < segs.size(); ++i) {
            segs[i].nodes[0] = m.segments[i][0];
            segs[i].nodes[1] = m.segments[i][1];
            segs[i].edge = m.segment_edge[i];
        }
        if ((s = sink->add_segments(sink->sink_data, segs.data(), segs.size())) != CAPMESH_OK) return s;
        if (CAPMESH_HAS_SLOT(sink, capmesh_mesh_sink, add_face_results) && sink->add_face_results) {
            std::vector<capmesh_face_result> results(m.faces.size());
            for (size_t i = 0; i < results.size(); ++i) {
                const auto& f = m.faces[i];
                results[i].face = f.face;
                results[i].status = f.ok ? CAPMESH_OK : CAPMESH_FAILURE;
                results[i].triangles = f.triangles;
                results[i].seconds = f.seconds;
                // The host counts the notes that start with "rebuilt: ".
                std::string note = f.ok ? (f.rebuilt.empty() ? "" : "rebuilt: " + f.rebuilt) : f.error;
                if (f.ok && f.ridge_edges > 0)
                    note += (note.empty() ? "" : "; ") + std::to_string(f.ridge_edges) + " mesh edges kept along ridges inside the face";
                if (f.ok && f.chord_splits > 0)
                    note += (note.empty() ? "" : "; ") + std::to_string(f.chord_splits) +
                            (f.chord_splits == 1 ? " interior edge" : " interior edges") + " shared with another face split";
                std::snprintf(results[i].message, sizeof results[i].message, "%s", note.c_str());
            }
            if ((s = sink->add_face_results(sink->sink_data, results.data(), results.size())) != CAPMESH_OK) return s;
        }
        if (CAPMESH_HAS_SLOT(sink, capmesh_mesh_sink, add_layer_results) && sink->add_layer_results) {
            std::vector<capmesh_layer_result> layers;
            for (const auto& f : m.faces)
                for (const auto& l : f.singular) {
                    capmesh_layer_result r{};
                    r.face = f.face;
                    r.uv[0] = l.uv[0];
                    r.uv[1] = l.uv[1];
                    std::copy(l.apex.begin(), l.apex.end(), r.p);
                    r.layers = l.layers;
                    layers.push_back(r);
                }
            if ((s = sink->add_layer_results(sink->sink_data, layers.data(), layers.size())) != CAPMESH_OK) return s;
        }
        int failed = 0;
        std::string first_failure;
        for (const auto& f : m.faces)
            if (!f.ok) {
                if (failed++ == 0) first_failure = "face " + std::to_string(f.face) + ": " + f.error;
            }
        if (failed) {
            say(message, capacity, std::to_string(failed) + " of " + std::to_string(m.faces.size()) +
                                       " faces failed; first: " + first_failure);
            return failed == static_cast<int>(m.faces.size()) ? CAPMESH_FAILURE : CAPMESH_DEGRADED;
        }
        say(message, capacity, std::to_string(triangle_count) + " triangles on " + std::to_string(m.faces.size()) + " faces");
        return CAPMESH_OK;
    } catch (const std::invalid_argument& e) {
        say(message, capacity, e.what());
        return CAPMESH_BAD_INPUT;
    } catch (const std::exception& e) {
        say(message, capacity, std::string("internal error: ") + e.what());
        return CAPMESH_FAILURE;
    } catch (...) {
        say(message, capacity, "internal error: unknown exception");
        return CAPMESH_FAILURE;
    }
}

const void* no_extension(const char*) { return nullptr; }

const capmesh_mesher k_mesher = {sizeof(capmesh_mesher), parameter_schema, mesh, no_extension, sizes_honoured};

capmesh_status init(const capmesh_host*, char*, size_t) { return CAPMESH_OK; }
void deinit() {}
const void* get_interface(const char* id) {
    return id && std::strcmp(id, CAPMESH_MESHER_INTERFACE) == 0 ? &k_mesher : nullptr;
}

const capmesh_plugin_descriptor k_descriptor = {
    sizeof(capmesh_plugin_descriptor),
    "org.capmesh.afront",
    "afront",
    "0.1.0",
    "Parametric advancing-front surface mesher with 3D sizes and singular layers",
    CAPMESH_PLUGIN_MESHER,
    CAPMESH_CAP_MESHER_SURFACE | CAPMESH_CAP_MESHER_PARALLEL,
};

const capmesh_plugin k_plugin = {sizeof(capmesh_plugin), {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR}, &k_descriptor, init, deinit,
                                 get_interface};

}  // namespace

extern "C" CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    return host_abi && host_abi->major == CAPMESH_ABI_MAJOR ? &k_plugin : nullptr;
}
