// mesh_one MODEL OUT: load, mesh and write through libcapmesh; prints the
// triangle count, or the error's message and exits with its code.
#include <capmesh/host.hpp>

#include <iostream>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: mesh_one MODEL OUT\n";
        return 2;
    }
    try {
        capmesh::Session session;
        const capmesh::Mesh mesh = session.mesh(session.load(argv[1]));
        mesh.write(argv[2]);
        std::cout << mesh.triangle_count() << " triangles\n";
        return mesh.degraded() ? 1 : 0;
    } catch (const capmesh::Error& e) {
        std::cerr << e.what() << "\n";
        return e.exit_code();
    }
}
