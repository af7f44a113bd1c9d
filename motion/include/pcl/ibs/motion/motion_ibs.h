#pragma once
/**
 * \file motion_ibs.h
 * The IBS of one frame of a clip between the body and the objects, and the correspondence
 * vectors of thesis 5.3.2 read off it.
 *
 * Each IBS polygon between the body and an object is the Voronoi ridge of a body sample s^c and
 * an object sample s^o; the polygon takes s^c's region at every level. V^r(i) (eq. 5.1) is the
 * sum of the eq. 3.1 weights of the polygons of body region i at level r: area x (1 - d/D)^20 x
 * the angle term, D half the diagonal of the frame's samples, with the weights normalised over
 * every body-object polygon as eq. 3.1 normalises them (IBSImportanceSampling::weigh, reference
 * object the body). So each V^r sums to 1, and V^r(i) is the share of the interaction that
 * region i makes; a region that generates no IBS has 0.
 *
 * d_multi (eq. 5.2) = sum_r w_r / n_r |V^r - V'^r| (Euclidean norm), w_r = 0.5^r.
 *
 * The PFH term of eq. 5.3 is the IBS shape descriptor of thesis 3.4.3 (IBSShapeEstimation) on
 * importance samples of the body's IBS, normals toward the body; d_PFH is half the L1 distance
 * of its mean histograms (in [0, 1]), as the project's relation retrieval compares them.
 * d_relation = w1 d_multi + w2 d_PFH (eq. 5.3). POS+OBJ, the thesis's baseline (5.5.2), is the
 * joint positions and the centre of the object interacted with (the clip's first) in the root
 * joint's frame, compared by L1.
 */
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/clip.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

struct MotionIBSParameters {
  /** Samples per object, placed once in the object's frame (the 1,000-sample object). */
  std::size_t object_samples = 1000;
  /** The body's reference surface for the IBS's surface test and refinement: a denser capsule
   * sampling, this many times the body's samples (its points carry regions too, so a sample
   * refinement adds on the body gets the region of the reference point it is). 0: none. */
  float body_reference_oversampling = 4.f;
  /** The IBS itself (bounding sphere, refinement; max_refinement_rounds = 0: no refinement and no
   * surfaces, the plain Voronoi IBS of the samples). */
  IBSParameters ibs;
  /** Exponent n of the distance falloff, eq. 3.3 (thesis: 20). */
  float exponent = 20.f;
  /** Angle (degrees) where the angle term of eq. 3.2 reaches 0 (thesis: 45). */
  float max_angle = 45.f;
  /** Importance samples on the body's IBS for its shape descriptor (the PFH of eq. 5.3; 200 as
   * the thesis samples an IBS in 6.3); 0: no descriptor (FrameIBS::shape empty). */
  std::size_t shape_samples = 200;
  /** Seed of the objects' mesh sampling and of the IBS's importance sampling. */
  unsigned seed = 1;
};

/** V^1 .. V^5 (index r - 1), each of BodyModel::regionCount(level) entries. */
struct CorrespondenceVectors {
  std::array<Eigen::VectorXd, kBodyLevels> level;
};

struct FrameIBS {
  std::size_t frame = 0;
  /** The IBS of body (label MotionIBS::kBodyLabel) and objects (labels 2, 3, ... in clip order). */
  std::shared_ptr<const IBSMesh> ibs;
  /** The samples it was computed from (refinement's additions included). */
  pcl::PointCloud<pcl::PointXYZL>::ConstPtr samples;
  /** Per IBS polygon: the regions of its body sample at each level, or -1 for polygons that do
   * not touch the body (object-object ridges). */
  std::vector<std::array<int, kBodyLevels>> polygon_regions;
  CorrespondenceVectors V;
  /** Sum of the raw eq. 3.1 weights before normalisation (0: nothing of the body faces an
   * object within D, and V is all zero). */
  double raw_weight = 0.0;
  /** The body IBS's shape descriptor (IBSShapeSignature250: 125 means, 125 stds); empty if
   * shape_samples is 0, NaN if the IBS could not be described. */
  Eigen::VectorXf shape;
  /** The body samples (BodyModel::samples() indices) whose Voronoi cells generate the body's IBS
   * polygons, ascending: what the next frame of a stream starts its diagram from. */
  std::vector<std::uint32_t> body_sources;
  /** Body samples in the Voronoi diagram the IBS came from (all of them unless a guess was
   * given), and the diagrams made (more than 1: the guess missed some, see compute). */
  std::size_t body_sites = 0;
  unsigned diagrams = 1;
};

/** Computes FrameIBS for frames of one clip; the body and object samples are placed once. */
class MotionIBS {
public:
  using Ptr = std::shared_ptr<MotionIBS>;
  using ConstPtr = std::shared_ptr<const MotionIBS>;
  static constexpr std::uint32_t kBodyLabel = 1;

  /** \throws std::invalid_argument (one line) for a clip without objects, an object that gives
   * no sample, or parameters out of range. */
  MotionIBS(std::shared_ptr<const Clip> clip, BodyModel::ConstPtr body,
            const MotionIBSParameters& params = {});

  /** The frame's IBS and V. Thread-safe (frames may be computed in parallel).
   * \throws std::runtime_error (one line) if the IBS cannot be computed. */
  FrameIBS compute(std::size_t frame) const;
  /** The same for joint frames not in the clip (a pose of one's own); \a object_frame places
   * tracked objects. */
  FrameIBS compute(const JointFrames& frames, std::size_t object_frame) const;
  /** The same, unrefined, from the Voronoi diagram of the objects' samples and only the body
   * samples that can generate the body-object IBS, starting from \a guess (another frame's
   * body_sources, with their neighbours on the bone) and adding left-out samples until none of
   * them is nearer than the sites to an IBS vertex or inside an object's cell: the same IBS
   * polygons, in the whole cloud's numbering (motion/src/culled_ibs.h says what is and is not
   * checked). With refinement, or an empty guess, it is compute(frames, object_frame). */
  FrameIBS compute(const JointFrames& frames, std::size_t object_frame,
                   const std::vector<std::uint32_t>& guess) const;

  /** POS+OBJ (thesis 5.5.2): every joint's position, then the centre (the centroid of its
   * samples) of the clip's first object, the one the interaction is with (further objects are
   * scene: the table a box is taken from), in the root joint's frame: 3 (joints + 1) numbers. */
  Eigen::VectorXf posObj(const JointFrames& frames, std::size_t object_frame) const;
  /** POS+OBJ of a frame of the clip. */
  Eigen::VectorXf posObj(std::size_t frame) const;

  const BodyModel& body() const { return *body_; }
  const Clip& clip() const { return *clip_; }
  /** Object i's samples in its own frame. */
  const pcl::PointCloud<pcl::PointXYZ>& objectSamples(std::size_t i) const {
    return *object_samples_.at(i);
  }

private:
  std::shared_ptr<const Clip> clip_;
  BodyModel::ConstPtr body_;
  std::unique_ptr<BodyModel> reference_;
  MotionIBSParameters params_;
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> object_samples_;
  /** Per body sample, the nearest samples on its bone (what a culled diagram adds with it). */
  std::vector<std::vector<std::uint32_t>> body_neighbours_;
};

struct MultiDistanceParameters {
  /** w_r of eq. 5.2 (thesis: 0.5^r). */
  std::array<double, kBodyLevels> weights{{0.5, 0.25, 0.125, 0.0625, 0.03125}};
};

/** d_multi of eq. 5.2. \throws std::invalid_argument if the vectors' sizes differ. */
double multiresolutionDistance(const CorrespondenceVectors& a, const CorrespondenceVectors& b,
                               const MultiDistanceParameters& params = {});

/** d_PFH: half the L1 distance of the mean histograms (the first 125 values) of two shape
 * descriptors, in [0, 1]. \throws std::invalid_argument unless both have 250 values. NaN if
 * either is NaN. */
double shapeDistance(const Eigen::VectorXf& a, const Eigen::VectorXf& b);

struct RelationDistanceParameters {
  MultiDistanceParameters multi;
  /** w1, w2 of eq. 5.3. The thesis gives no values; equal weights are the neutral choice until
   * retrieval is evaluated (d_multi is at most about 0.43 with the default w_r, d_PFH at most 1).
   */
  double w_multi = 1.0;
  double w_shape = 1.0;
};

/** d_relation of eq. 5.3 between two frames (their V and shape). */
double relationDistance(const FrameIBS& a, const FrameIBS& b,
                        const RelationDistanceParameters& params = {});
/** The same from the vectors and shape descriptors themselves (a FrameDescription's, say). */
double relationDistance(const CorrespondenceVectors& va, const Eigen::VectorXf& shape_a,
                        const CorrespondenceVectors& vb, const Eigen::VectorXf& shape_b,
                        const RelationDistanceParameters& params = {});

/** L1 distance of two POS+OBJ vectors. \throws std::invalid_argument if their sizes differ. */
double posObjDistance(const Eigen::VectorXf& a, const Eigen::VectorXf& b);

} // namespace ibs
} // namespace pcl
