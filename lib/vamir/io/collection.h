#pragma once
// ParaView's collection files (.pvd: <VTKFile type="Collection">, one <DataSet timestep= file=>
// per step), the form time series of VTK files take (VTK File Formats; ParaView's PVD reader).
#include <string>
#include <vector>

namespace vamir::inline io {

struct CollectionStep {
  std::string time;  ///< the DataSet's timestep attribute as written ("0" when it has none)
  std::string file;  ///< its file, joined to the collection's folder when relative
};

/// The DataSets of the collection at `path`, in the file's order (part attributes are read past:
/// a step with several parts is refused).
/// \throw InputError, one line naming `path`, when it cannot be read, is not a collection, has no
/// DataSet, a DataSet without file, or two DataSets for one timestep.
std::vector<CollectionStep> read_collection(const std::string& path);

}  // namespace vamir::inline io
