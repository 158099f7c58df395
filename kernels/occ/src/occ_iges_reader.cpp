// The IGES reader library (see occ_exchange.h).
#include "occ_exchange.h"

#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Standard_Failure.hxx>

#include <string>

extern "C" __attribute__((visibility("default"))) void capmesh_occ_read_iges(const char* path,
                                                                             capmesh::occ::ExchangeResult* out) {
    try {
        IGESControl_Reader reader;
        if (reader.ReadFile(path) != IFSelect_RetDone) {
            out->error = "the IGES file could not be parsed (truncated or corrupt)";
            return;
        }
        reader.TransferRoots();
        out->shape = reader.OneShape();
        const Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(reader.Model());
        if (!model.IsNull() && model->GlobalSection().UnitName())
            out->file_unit = model->GlobalSection().UnitName()->ToCString();
    } catch (const Standard_Failure& e) {
        out->error = std::string("OpenCASCADE failed to read it: ") + e.GetMessageString();
    } catch (const std::exception& e) {
        out->error = std::string("reading failed: ") + e.what();
    }
}
