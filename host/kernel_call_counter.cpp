#include "kernel_call_counter.h"

#include <algorithm>
#include <cstring>

namespace capmesh::host {

namespace {

std::atomic<KernelCallCounter*> g_active{nullptr};

// Each trampoline loads it once, to count and to forward.
KernelCallCounter& active() { return *g_active.load(std::memory_order_acquire); }

int32_t clamp_order(int32_t order) { return std::clamp<int32_t>(order, 0, 2); }

capmesh_status eval_vertex(const capmesh_model* m, int32_t v, double p[3]) {
    KernelCallCounter& counter = active();
    counter.add(KernelCallCounter::kEvalVertex);
    return counter.kernel().eval_vertex(m, v, p);
}
capmesh_status eval_edge(const capmesh_model* m, int32_t e, double t, int32_t order, capmesh_curve_eval* out) {
    KernelCallCounter& counter = active();
    counter.add(static_cast<KernelCallCounter::Slot>(KernelCallCounter::kEvalEdge0 + clamp_order(order)));
    return counter.kernel().eval_edge(m, e, t, order, out);
}
capmesh_status eval_face(const capmesh_model* m, int32_t f, const double uv[2], int32_t order, capmesh_surface_eval* out) {
    KernelCallCounter& counter = active();
    counter.add(static_cast<KernelCallCounter::Slot>(KernelCallCounter::kEvalFace0 + clamp_order(order)));
    return counter.kernel().eval_face(m, f, uv, order, out);
}
capmesh_status eval_pcurve(const capmesh_model* m, int32_t c, double t, int32_t order, capmesh_pcurve_eval* out) {
    KernelCallCounter& counter = active();
    counter.add(KernelCallCounter::kEvalPcurve);
    return counter.kernel().eval_pcurve(m, c, t, order, out);
}
capmesh_status face_normal(const capmesh_model* m, int32_t f, const double uv[2], double n[3]) {
    KernelCallCounter& counter = active();
    counter.add(KernelCallCounter::kFaceNormal);
    return counter.kernel().face_normal(m, f, uv, n);
}
capmesh_status project_face(const capmesh_model* m, int32_t f, const double p[3], const double* seed, capmesh_face_projection* out) {
    KernelCallCounter& counter = active();
    counter.add(seed ? KernelCallCounter::kProjectFaceSeeded : KernelCallCounter::kProjectFaceUnseeded);
    return counter.kernel().project_face(m, f, p, seed, out);
}
capmesh_status project_edge(const capmesh_model* m, int32_t e, const double p[3], const double* seed, double* t, double closest[3],
                            double* distance) {
    KernelCallCounter& counter = active();
    counter.add(KernelCallCounter::kProjectEdge);
    return counter.kernel().project_edge(m, e, p, seed, t, closest, distance);
}
capmesh_status face_curvature(const capmesh_model* m, int32_t f, const double uv[2], capmesh_curvature* out) {
    KernelCallCounter& counter = active();
    counter.add(KernelCallCounter::kFaceCurvature);
    return counter.kernel().face_curvature(m, f, uv, out);
}
capmesh_status edge_curvature(const capmesh_model* m, int32_t e, double t, double* curvature) {
    KernelCallCounter& counter = active();
    counter.add(KernelCallCounter::kEdgeCurvature);
    return counter.kernel().edge_curvature(m, e, t, curvature);
}

}  // namespace

uint64_t KernelCallCounts::total() const {
    uint64_t n = eval_vertex + eval_pcurve + face_normal + project_face_seeded + project_face_unseeded + project_edge +
                 face_curvature + edge_curvature;
    for (size_t i = 0; i < 3; ++i) n += eval_face[i] + eval_edge[i];
    return n;
}

KernelCallCounter::KernelCallCounter(const capmesh_kernel& kernel) : kernel_(kernel) {
    KernelCallCounter* none = nullptr;
    counting_ = g_active.compare_exchange_strong(none, this, std::memory_order_acq_rel);
    if (!counting_) return;
    // The plugin's table as it wrote it (a 1.0 plugin's is shorter), with
    // the counted slots replaced; optional slots it left NULL stay NULL.
    std::memcpy(&counted_, &kernel, std::min<size_t>(kernel.struct_size, sizeof counted_));
    counted_.eval_vertex = eval_vertex;
    counted_.eval_edge = eval_edge;
    counted_.eval_face = eval_face;
    counted_.eval_pcurve = eval_pcurve;
    counted_.face_normal = face_normal;
    counted_.project_face = project_face;
    counted_.project_edge = project_edge;
    if (kernel.face_curvature) counted_.face_curvature = face_curvature;
    if (kernel.edge_curvature) counted_.edge_curvature = edge_curvature;
}

KernelCallCounter::~KernelCallCounter() {
    if (counting_) g_active.store(nullptr, std::memory_order_release);
}

KernelCallCounter::Shard& KernelCallCounter::shard() {
    static std::atomic<size_t> next{0};
    thread_local const size_t mine = next.fetch_add(1, std::memory_order_relaxed) % kShards;
    return shards_[mine];
}

KernelCallCounts KernelCallCounter::counts() const {
    std::array<uint64_t, kSlots> n{};
    for (const Shard& s : shards_)
        for (size_t i = 0; i < n.size(); ++i) n[i] += s.n[i].load(std::memory_order_relaxed);
    KernelCallCounts c;
    c.eval_face = {n[kEvalFace0], n[kEvalFace1], n[kEvalFace2]};
    c.eval_edge = {n[kEvalEdge0], n[kEvalEdge1], n[kEvalEdge2]};
    c.eval_vertex = n[kEvalVertex];
    c.eval_pcurve = n[kEvalPcurve];
    c.face_normal = n[kFaceNormal];
    c.project_face_seeded = n[kProjectFaceSeeded];
    c.project_face_unseeded = n[kProjectFaceUnseeded];
    c.project_edge = n[kProjectEdge];
    c.face_curvature = n[kFaceCurvature];
    c.edge_curvature = n[kEdgeCurvature];
    return c;
}

}  // namespace capmesh::host
