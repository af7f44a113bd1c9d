#pragma once
// Writing a generated mesh as a Wavefront OBJ file, shared by the data set writers.
#include <pcl/PolygonMesh.h>

#include <string>

namespace pcl {
namespace ibs {

/** Throws std::runtime_error "[caller] what": the data set writers' one-line errors. */
[[noreturn]] void throwWriterError(const std::string& caller, const std::string& what);

/** Writes the mesh's vertices (%.9g: a float round-trips) and faces, after a "# comment" line.
 * \throws std::runtime_error "[caller] cannot write 'path'". */
void writeObjFile(const pcl::PolygonMesh& mesh, const std::string& path, const std::string& comment,
                  const std::string& caller);

} // namespace ibs
} // namespace pcl
