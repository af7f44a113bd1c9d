#include <pcl/ibs/motion/body_regions.h>
#include <pcl/ibs/motion/clip_file_description.h>

namespace pcl {
namespace ibs {

ClipFileDescription
describeClipFile(const std::string& path, BodyModelParameters body, const MotionIBSParameters& ibs,
                 const ClipDescriptionParameters& range, const KeyframeParameters& keys,
                 const std::function<void(std::size_t, std::size_t)>& progress) {
  ClipFileDescription out;
  out.clip = std::make_shared<const Clip>(loadClip(path));
  // The skeleton's own regions: a clip need not be on the CMU skeleton.
  body.regions = boneRegionsFor(out.clip->motion.skeleton);
  out.body = std::make_shared<const BodyModel>(out.clip->motion.skeleton, out.clip->pose, body);
  out.ibs = std::make_shared<const MotionIBS>(out.clip, out.body, ibs);
  out.frames = describeClip(*out.ibs, out.clip->motion.frameCount(), range, progress);
  for (const auto& f : out.frames)
    out.frames_ms += f.milliseconds;
  out.keyframes = selectKeyframes(out.frames, keys);
  return out;
}

} // namespace ibs
} // namespace pcl
