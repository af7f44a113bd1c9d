#pragma once
// What the scenes around captured motions are built from (private to motion/): the body's
// capsules posed at every frame, rests of a hand or foot, clearances between rods (a capsule, a
// rung, a bar, a bag: a segment and a radius) and meshes of rods.
#include <pcl/ibs/motion/contact_scene.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

/** A segment with a radius, in the world (metres): a body capsule or a cylindrical part. */
using Rod = SceneRod;

/** Every capsule of the body at every frame. */
struct PosedBody {
  /** frames[f][c]: capsule c of BodyModel::capsules() at frame f. */
  std::vector<std::vector<Rod>> frames;
  /** Per capsule, its level-3 region ("left foot") and its joint. */
  std::vector<std::string> region;
  std::vector<int> joint;
  /** World rotation of each joint at each frame (for the palm's direction). */
  std::vector<std::vector<Eigen::Matrix3f>> rotations;
  double frame_time = 0.0;
};

PosedBody poseBody(const Motion& motion, const PoseParameters& pose, const BodyModel& body);

/** The capsules of a level-3 region. \throws std::runtime_error if it has none. */
std::vector<std::size_t> capsulesOf(const PosedBody& body, const std::string& region);

/** Least distance between the segments [p0, p1] and [q0, q1]. */
float segmentDistance(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                      const Eigen::Vector3f& q0, const Eigen::Vector3f& q1);
/** Distance between the rods' surfaces: negative when one is inside the other. */
float clearance(const Rod& r, const Rod& s);
/** The least clearance between capsules \a capsules at frame \a f and any of \a parts. */
float clearance(const PosedBody& body, std::size_t f, const std::vector<std::size_t>& capsules,
                const std::vector<Rod>& parts);

/** The lowest point of the capsules at frame f (the sole of a foot). */
Eigen::Vector3f lowestPoint(const PosedBody& body, std::size_t f,
                            const std::vector<std::size_t>& capsules);
/** The mean of the capsules' mid-points at frame f (where a hand holds). */
Eigen::Vector3f midPoint(const PosedBody& body, std::size_t f,
                         const std::vector<std::size_t>& capsules);

/** Stretches [first, last] of at least min_rest seconds in which \a track moves slower than
 * rest_speed (its speed over speed_span). */
struct Rest {
  std::size_t first = 0, last = 0;
};
std::vector<Rest> rests(const std::vector<Eigen::Vector3f>& track, double frame_time,
                        const ContactSceneParameters& params);

/** The floor's height: the 1st percentile over frames of the lowest point of both feet. */
float floorHeight(const PosedBody& body);

/** Per frame, how far an object's parts are moved (a tracked object: the bag); empty: fixed. */
using Offsets = std::vector<Eigen::Vector3f>;
/** The parts moved by \a offsets at frame f (unmoved if offsets is empty). */
std::vector<Rod> partsAt(const std::vector<Rod>& parts, const Offsets& offsets, std::size_t f);

/** Frames of [first, last] (all if last < first) at which a body capsule is deeper than \a depth
 * inside one of \a parts (moved by \a offsets). */
std::size_t penetratedFrames(const PosedBody& body, const std::vector<Rod>& parts, float depth,
                             const Offsets& offsets = {}, std::size_t first = 0,
                             std::size_t last = 0);

/** A hand or foot on a part during [first, last]. */
struct Touch {
  std::vector<std::size_t> capsules;
  std::size_t first = 0, last = 0;
};
/** \a rod moved by the offset a u + b v (a, b on a grid of ContactSceneParameters::shift_step
 * within +-shift_range) that scores best: the frames at which a touch's capsules are within
 * contact_tolerance of it, less penetration_weight times the frames at which a body capsule is
 * deeper than penetration inside it (every other frame counted). */
Rod placeRod(const PosedBody& body, const Rod& rod, const Eigen::Vector3f& u,
             const Eigen::Vector3f& v, const std::vector<Touch>& touches,
             const ContactSceneParameters& params);

/** Component-wise median of points. */
Eigen::Vector3f median(std::vector<Eigen::Vector3f> points);

/** One closed mesh of capped cylinders, one per rod. */
pcl::PolygonMesh rodsMesh(const std::vector<Rod>& rods);

/** Fills a scene's contacts' clearances and its penetrated frames from its objects' parts. */
void measureScene(const PosedBody& body, const std::vector<std::vector<Rod>>& parts,
                  const ContactSceneParameters& params, ContactScene& scene,
                  const std::vector<Offsets>& offsets = {});

} // namespace detail
} // namespace ibs
} // namespace pcl
