#pragma once
/**
 * \file canonical_path.h
 * One spelling per file: the records that name files (synthesis results, the oracle's
 * verdicts, the candidates' ids) compare and write paths in this form, so `a/../b.obj` and
 * `b.obj` are the same mesh.
 */
#include <string>

namespace pcl {
namespace ibs {

/** \brief A path made absolute and canonical where it exists (std::filesystem::
 * weakly_canonical: the part that does not exist is kept lexically).
 * \param[in] path any path
 * \return the canonical path, or `path` itself when the file system cannot resolve it */
std::string canonicalPath(const std::string& path);

} // namespace ibs
} // namespace pcl
