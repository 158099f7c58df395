#include "kernel_call_counter.h"

#include "static_nurbs.h"

#include <catch2/catch.hpp>

#include <thread>
#include <vector>

using namespace capmesh;
using capmesh::host::KernelCallCounter;

TEST_CASE("the kernel call counter counts each geometric call by kind and forwards it", "[smoke][host]") {
    auto model = test::load_example("sphere");
    const capmesh_kernel& kernel = model->k();
    KernelCallCounter counter(kernel);
    REQUIRE(counter.counting());
    const capmesh_kernel* k = counter.table();
    REQUIRE(k != &kernel);
    const double uv[2] = {0.3, 0.4};
    capmesh_surface_eval counted{}, direct{};
    REQUIRE(CAPMESH_SUCCEEDED(k->eval_face(model->model(), 0, uv, 1, &counted)));
    REQUIRE(CAPMESH_SUCCEEDED(kernel.eval_face(model->model(), 0, uv, 1, &direct)));
    CHECK(counted.p[0] == direct.p[0]);
    CHECK(counted.du[1] == direct.du[1]);
    REQUIRE(CAPMESH_SUCCEEDED(k->eval_face(model->model(), 0, uv, 2, &counted)));
    double n[3];
    for (int i = 0; i < 3; ++i) REQUIRE(CAPMESH_SUCCEEDED(k->face_normal(model->model(), 0, uv, n)));
    capmesh_face_projection pr{};
    REQUIRE(CAPMESH_SUCCEEDED(k->project_face(model->model(), 0, counted.p, uv, &pr)));
    REQUIRE(CAPMESH_SUCCEEDED(k->project_face(model->model(), 0, counted.p, nullptr, &pr)));
    // Topology is the kernel's own slot, not counted.
    CHECK(k->count == kernel.count);

    // Two threads at once: every call counted.
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t)
        threads.emplace_back([&] {
            capmesh_surface_eval e{};
            for (int i = 0; i < 5000; ++i) (void)k->eval_face(model->model(), 0, uv, 0, &e);
        });
    for (auto& t : threads) t.join();

    const host::KernelCallCounts c = counter.counts();
    CHECK(c.eval_face[0] == 10000);
    CHECK(c.eval_face[1] == 1);
    CHECK(c.eval_face[2] == 1);
    CHECK(c.face_normal == 3);
    CHECK(c.project_face_seeded == 1);
    CHECK(c.project_face_unseeded == 1);
    CHECK(c.total() == 10007);

    // One counter at a time: a second one hands out the kernel's own table.
    {
        KernelCallCounter second(kernel);
        CHECK_FALSE(second.counting());
        CHECK(second.table() == &kernel);
    }
    CHECK(counter.counting());
}

TEST_CASE("once a counter is gone, the next one counts from zero", "[smoke][host]") {
    auto model = test::load_example("sphere");
    { KernelCallCounter first(model->k()); }
    KernelCallCounter next(model->k());
    REQUIRE(next.counting());
    CHECK(next.counts().total() == 0);
}
