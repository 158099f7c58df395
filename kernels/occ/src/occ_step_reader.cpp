// The STEP reader library (see occ_exchange.h).
#include "occ_exchange.h"

#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>

#include <string>

extern "C" __attribute__((visibility("default"))) void capmesh_occ_read_step(const char* path,
                                                                             const std::vector<int>* roots,
                                                                             capmesh::occ::ExchangeResult* out) {
    try {
        STEPControl_Reader reader;
        if (reader.ReadFile(path) != IFSelect_RetDone) {
            out->error = "the STEP file could not be parsed (truncated or corrupt)";
            return;
        }
        const int count = reader.NbRootsForTransfer();
        if (count <= 0) {
            out->error = "the STEP file has no shape to transfer";
            return;
        }
        if (!roots || roots->empty()) {
            reader.TransferRoots();
        } else {
            for (int r : *roots) {
                if (r < 1 || r > count) {
                    out->error = "option step_roots: root " + std::to_string(r) + " does not exist (the file has " +
                                 std::to_string(count) + ")";
                    return;
                }
                reader.TransferRoot(r);
            }
        }
        out->shape = reader.OneShape();
        TColStd_SequenceOfAsciiString length, angle, solid;
        reader.FileUnits(length, angle, solid);
        if (length.Length() > 0) out->file_unit = length.First().ToCString();
    } catch (const Standard_Failure& e) {
        out->error = std::string("OpenCASCADE failed to read it: ") + e.GetMessageString();
    } catch (const std::exception& e) {
        out->error = std::string("reading failed: ") + e.what();
    }
}
