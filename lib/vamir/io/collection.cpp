#include "vamir/io/collection.h"

#include <filesystem>
#include <set>

#include "vamir/error.h"
#include "vamir/io/detail/vtk_dataset.h"
#include "vamir/io/detail/xml.h"
#include "vamir/regular_file.h"

namespace vamir::inline io {

std::vector<CollectionStep> read_collection(const std::string& path) {
  using namespace detail;
  const std::string bytes = read_regular_file(path);
  const XmlElement root = parse_xml(bytes, path);
  const auto fail = [&](const std::string& what) {
    throw InputError(path + ": " + what + " (ParaView collection, .pvd)");
  };
  const std::string* type = root.attribute("type");
  if (root.name != "VTKFile" || !type || *type != "Collection")
    fail("not a <VTKFile type=\"Collection\">");
  const auto collections = root.children_named("Collection");
  if (collections.size() != 1) fail("expected one <Collection> element");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<CollectionStep> steps;
  std::set<std::string> times;
  for (const XmlElement* dataset : collections[0]->children_named("DataSet")) {
    const std::string* file = dataset->attribute("file");
    if (!file || file->empty()) fail("DataSet " + std::to_string(steps.size()) + " has no file");
    const std::string* timestep = dataset->attribute("timestep");
    CollectionStep step{timestep ? *timestep : "0", (folder / *file).lexically_normal().string()};
    if (!times.insert(step.time).second)
      fail("two DataSets have timestep " + step.time +
           "; vamir reads one file per time (no parts)");
    steps.push_back(std::move(step));
  }
  if (steps.empty()) fail("the collection lists no DataSet");
  return steps;
}

}  // namespace vamir::inline io
