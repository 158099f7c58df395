#include "run_outcome.h"

#include <cstring>
#include <type_traits>

namespace capmesh::host {
namespace {

constexpr char kMagic[8] = {'c', 'm', 'o', 'u', 't', 'c', '0', '2'};

struct Writer {
    std::string bytes;
    template <class T>
    void pod(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    template <class T>
    void array(const std::vector<T>& v) {
        pod(static_cast<uint64_t>(v.size()));
        if (!v.empty()) bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void text(const std::string& s) {
        pod(static_cast<uint64_t>(s.size()));
        bytes.append(s);
    }
};

struct Reader {
    const std::string& bytes;
    size_t at = 0;
    bool ok = true;
    bool take(void* out, size_t n) {
        if (!ok || n > bytes.size() - at) return ok = false;
        if (n) std::memcpy(out, bytes.data() + at, n);
        at += n;
        return true;
    }
    template <class T>
    bool pod(T& v) {
        return take(&v, sizeof v);
    }
    template <class T>
    bool array(std::vector<T>& v) {
        uint64_t n = 0;
        if (!pod(n) || n > (bytes.size() - at) / sizeof(T)) return ok = false;
        v.resize(n);
        return take(v.data(), n * sizeof(T));
    }
    bool text(std::string& s) {
        uint64_t n = 0;
        if (!pod(n) || n > bytes.size() - at) return ok = false;
        s.assign(bytes, at, n);
        at += n;
        return true;
    }
};

}  // namespace

std::string encode_outcome(const RunOutcome& o) {
    Writer w;
    w.bytes.append(kMagic, sizeof kMagic);
    w.pod(static_cast<int32_t>(o.exit_code));
    w.array(o.mesh.nodes);
    w.array(o.mesh.triangles);
    w.array(o.mesh.segments);
    w.array(o.mesh.node_size);
    w.array(o.mesh.faces);
    w.array(o.mesh.layers);
    w.pod(o.counts);
    w.pod(static_cast<uint64_t>(o.face_names.size()));
    for (const auto& name : o.face_names) w.text(name);
    w.text(o.report_text);
    w.text(o.stdout_text);
    w.text(o.stderr_text);
    w.bytes.append(kMagic, sizeof kMagic);  // a complete image ends as it starts
    return std::move(w.bytes);
}

std::optional<RunOutcome> decode_outcome(const std::string& bytes) {
    Reader r{bytes};
    RunOutcome o;
    char magic[sizeof kMagic];
    if (!r.take(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) return std::nullopt;
    int32_t code = 0;
    uint64_t names = 0;
    r.pod(code);
    r.array(o.mesh.nodes);
    r.array(o.mesh.triangles);
    r.array(o.mesh.segments);
    r.array(o.mesh.node_size);
    r.array(o.mesh.faces);
    r.array(o.mesh.layers);
    r.pod(o.counts);
    r.pod(names);
    for (uint64_t i = 0; r.ok && i < names; ++i) r.text(o.face_names.emplace_back());
    r.text(o.report_text);
    r.text(o.stdout_text);
    r.text(o.stderr_text);
    if (!r.take(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0 || r.at != bytes.size())
        return std::nullopt;
    o.exit_code = code;
    return o;
}

}  // namespace capmesh::host
