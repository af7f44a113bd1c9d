#pragma once
/**
 * \file clip_retrieval_pictures.h
 * The pictures of `pcl_ibs motion report` (motion/clip_retrieval_report.h): each measure's
 * similarity matrix (thesis fig. 5.14) and each class's precision-recall curves under every
 * measure (fig. 5.15).
 */
#include <pcl/ibs/motion/clip_retrieval_report.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Writes DIR/similarity_MEASURE.png per measure ('+' in its name made '_') and
 * DIR/pr_CLASS.png per class (MULTI dashed).
 * \param[in] measured evaluateClipMeasures's rows
 * \param[in] labels each clip's class, in database order
 * \param[in] dir an existing folder
 * \throws std::runtime_error (one line) when a PNG cannot be written */
void writeClipRetrievalPictures(const std::vector<MeasuredClipRetrieval>& measured,
                                const std::vector<std::string>& labels, const std::string& dir);

} // namespace ibs
} // namespace pcl
