// nurbs-to-step MODEL.json OUT.step: writes a NURBS kernel model as STEP
// through OpenCASCADE, B-rep for B-rep (the same surfaces, edge curves,
// pcurves, vertices and face senses), so that Gmsh and capmesh mesh exactly
// the same geometry in the benchmark. Exit 0, or 2 with one line on stderr.
#include "model_io.h"
#include "occ_nurbs.h"

#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

using namespace capmesh::nurbs;
using namespace capmesh::bench;

namespace {

TopoDS_Shape to_occ(const Model& m) {
    BRep_Builder b;
    const double tol = std::max(m.tolerance, 1e-7);
    std::vector<TopoDS_Vertex> vertices(m.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const auto& p = m.vertices[i].p;
        b.MakeVertex(vertices[i], gp_Pnt(p[0], p[1], p[2]), tol);
    }
    std::vector<TopoDS_Edge> edges(m.edges.size());
    for (size_t i = 0; i < m.edges.size(); ++i) {
        const Edge& e = m.edges[i];
        if (e.curve && !e.degenerate) {
            b.MakeEdge(edges[i], to_occ_curve<3, Geom_BSplineCurve, gp_Pnt, TColgp_Array1OfPnt>(*e.curve), tol);
        } else {
            b.MakeEdge(edges[i]);
            b.Degenerated(edges[i], true);
        }
        b.Add(edges[i], vertices[static_cast<size_t>(e.v0)].Oriented(TopAbs_FORWARD));
        b.Add(edges[i], vertices[static_cast<size_t>(e.v1)].Oriented(TopAbs_REVERSED));
        b.Range(edges[i], e.t0, e.t1);
    }
    std::vector<TopoDS_Face> faces(m.faces.size());
    for (size_t f = 0; f < m.faces.size(); ++f) {
        const Face& face = m.faces[f];
        b.MakeFace(faces[f], to_occ_surface(face.surface), tol);
        // A seam edge is used twice on its face: OCC takes both pcurves at
        // once, the first for the edge's forward use.
        std::map<int, std::vector<int>> uses;
        for (int l : face.loops)
            for (int c : m.loops[static_cast<size_t>(l)].coedges) uses[m.coedges[static_cast<size_t>(c)].edge].push_back(c);
        for (const auto& [edge, list] : uses) {
            auto pc = [&](int c) {
                return to_occ_curve<2, Geom2d_BSplineCurve, gp_Pnt2d, TColgp_Array1OfPnt2d>(m.coedges[static_cast<size_t>(c)].pcurve);
            };
            TopoDS_Edge& e = edges[static_cast<size_t>(edge)];
            if (list.size() == 2) {
                const bool first_forward = m.coedges[static_cast<size_t>(list[0])].sense > 0;
                b.UpdateEdge(e, pc(first_forward ? list[0] : list[1]), pc(first_forward ? list[1] : list[0]), faces[f], tol);
            } else {
                b.UpdateEdge(e, pc(list[0]), faces[f], tol);
            }
            b.Range(e, faces[f], m.edges[static_cast<size_t>(edge)].t0, m.edges[static_cast<size_t>(edge)].t1);
        }
        for (int l : face.loops) {
            TopoDS_Wire w;
            b.MakeWire(w);
            for (int c : m.loops[static_cast<size_t>(l)].coedges) {
                const Coedge& ce = m.coedges[static_cast<size_t>(c)];
                b.Add(w, edges[static_cast<size_t>(ce.edge)].Oriented(ce.sense > 0 ? TopAbs_FORWARD : TopAbs_REVERSED));
            }
            w.Closed(true);
            b.Add(faces[f], w);
        }
        if (face.sense < 0) faces[f].Reverse();
    }
    TopoDS_Compound all;
    b.MakeCompound(all);
    for (const Shell& s : m.shells) {
        TopoDS_Shell shell;
        b.MakeShell(shell);
        for (int f : s.faces) b.Add(shell, faces[static_cast<size_t>(f)]);
        if (s.region >= 0) {
            shell.Closed(true);
            TopoDS_Solid solid;
            b.MakeSolid(solid);
            b.Add(solid, shell);
            b.Add(all, solid);
        } else {
            b.Add(all, shell);
        }
    }
    BRepLib::BuildCurves3d(all);  // degenerate and pcurve-only edges get their 3D curves
    return all;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: nurbs-to-step MODEL.json OUT.step\n";
        return 2;
    }
    try {
        const Model m = read_model_file(argv[1]);
        const TopoDS_Shape shape = to_occ(m);
        Message::DefaultMessenger()->ChangePrinters().Clear();  // no transfer statistics on stdout
        STEPControl_Writer writer;
        Interface_Static::SetCVal("write.step.schema", "AP214IS");
        if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) {
            std::cerr << "nurbs-to-step: " << argv[1] << ": OpenCASCADE could not translate the model to STEP\n";
            return 2;
        }
        const std::string tmp = std::string(argv[2]) + ".part";
        if (writer.Write(tmp.c_str()) != IFSelect_RetDone) {
            std::cerr << "nurbs-to-step: " << argv[2] << ": cannot write the file\n";
            std::filesystem::remove(tmp);
            return 2;
        }
        std::filesystem::rename(tmp, argv[2]);
    } catch (const ModelError& e) {
        std::cerr << "nurbs-to-step: " << e.what() << "\n";
        return 2;
    } catch (const Standard_Failure& e) {
        std::cerr << "nurbs-to-step: " << argv[1] << ": OpenCASCADE failed: " << e.GetMessageString() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "nurbs-to-step: " << argv[1] << ": " << e.what() << "\n";
        return 2;
    }
    return 0;
}
