#pragma once
// Counting a colour in a rendered picture, shaded or not (OpenCV; tests that read PNGs link it).
#include <opencv2/core.hpp>

namespace pcl_ibs_test {

/** Pixels outside \a skip that are \a colour_rgb scaled by a shade in (0.3, 1.05) (lit or in
 * shadow), within 10 of that line in RGB. */
inline int shadedPixels(const cv::Mat& image, const cv::Vec3d& colour_rgb, const cv::Rect& skip) {
  int count = 0;
  const double norm2 = colour_rgb.dot(colour_rgb);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      if (skip.contains({x, y}))
        continue;
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      const cv::Vec3d p(bgr[2], bgr[1], bgr[0]);
      const double s = p.dot(colour_rgb) / norm2;
      count += s > 0.3 && s < 1.05 && cv::norm(p - s * colour_rgb) < 10.0;
    }
  return count;
}

} // namespace pcl_ibs_test
