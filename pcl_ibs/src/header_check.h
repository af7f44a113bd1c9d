#pragma once
// Plausibility of a file's header against the file's size, before any reader allocates what the
// header claims: a 300-byte PLY whose header promises 10^11 vertices must be refused at once,
// not after PCL or VTK tried to reserve memory for them. Private to the core library.
#include <string>

namespace pcl {
namespace ibs {
namespace detail {

/** Empty if the PLY header's element counts fit in the file; else a one-line reason. */
std::string plyHeaderProblem(const std::string& path);
/** The same for a PCD header (POINTS x point size against the data that follows). */
std::string pcdHeaderProblem(const std::string& path);
/** The same for a binary STL (80-byte header, triangle count, 50 bytes a triangle). */
std::string stlHeaderProblem(const std::string& path);

} // namespace detail
} // namespace ibs
} // namespace pcl
