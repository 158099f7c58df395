// Kernel calls by kind while a mesher runs: what a triangle costs in
// geometry, for the report and `-vv`. The counter hands the mesher a copy of
// the kernel's table whose geometric slots count each call and forward it to
// the kernel's own; topology and info slots are the kernel's own, uncounted.
#pragma once

#include "capmesh/kernel.h"

#include <array>
#include <atomic>
#include <cstdint>

namespace capmesh::host {

struct KernelCallCounts {
    std::array<uint64_t, 3> eval_face{};  // by derivative order 0, 1, 2
    std::array<uint64_t, 3> eval_edge{};
    uint64_t eval_vertex = 0, eval_pcurve = 0, face_normal = 0;
    uint64_t project_face_seeded = 0, project_face_unseeded = 0, project_edge = 0;
    uint64_t face_curvature = 0, edge_curvature = 0;
    uint64_t total() const;
};

// One counter counts at a time in a process (its trampolines are plain C
// function pointers, with no user data); a second one made while the first
// lives hands out the kernel's own table and counts nothing (counting()).
// Any thread may call the counted table; counts() once the calls are over.
class KernelCallCounter {
public:
    explicit KernelCallCounter(const capmesh_kernel& kernel);
    ~KernelCallCounter();
    KernelCallCounter(const KernelCallCounter&) = delete;
    KernelCallCounter& operator=(const KernelCallCounter&) = delete;

    bool counting() const { return counting_; }
    // The table to hand the mesher: counted, or the kernel's own.
    const capmesh_kernel* table() const { return counting_ ? &counted_ : &kernel_; }
    KernelCallCounts counts() const;

    // For the trampolines.
    enum Slot : int {
        kEvalFace0, kEvalFace1, kEvalFace2, kEvalEdge0, kEvalEdge1, kEvalEdge2, kEvalVertex, kEvalPcurve, kFaceNormal,
        kProjectFaceSeeded, kProjectFaceUnseeded, kProjectEdge, kFaceCurvature, kEdgeCurvature, kSlots
    };
    void add(Slot s) { shard().n[static_cast<size_t>(s)].fetch_add(1, std::memory_order_relaxed); }
    const capmesh_kernel& kernel() const { return kernel_; }

private:
    // Threads count into different cache lines.
    struct alignas(64) Shard {
        std::array<std::atomic<uint64_t>, kSlots> n{};
    };
    static constexpr size_t kShards = 8;
    Shard& shard();

    const capmesh_kernel& kernel_;
    capmesh_kernel counted_{};
    bool counting_ = false;
    std::array<Shard, kShards> shards_{};
};

}  // namespace capmesh::host
