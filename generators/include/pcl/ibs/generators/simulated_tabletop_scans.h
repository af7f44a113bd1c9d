#pragma once
/**
 * \file simulated_tabletop_scans.h
 * Seeded Kinect-style organized scans of tabletop scenes whose support relations are known by
 * construction (issue 23: precision and recall on scans no rule was tuned on). A table (a box
 * top on four legs) stands on a floor; 2-8 objects, real meshes of the shared folder scaled to
 * tabletop sizes or boxes, are placed as groups: one on the table, a stack (a box on a box, an
 * object on a box, sometimes three high), two side by side touching, two near but not touching
 * (a gap of 1-3 cm). A pinhole camera (640 x 480, fx = fy = 525) 0.8-1.5 m from the objects looks
 * down at 30-60 degrees with a roll; every pixel's ray is cast (Embree, ray_caster.h) and given
 * Kinect's noise: depth sigma 1.5 mm x z^2, depth quantised in disparity (a step of 2.85e-3 x
 * z^2), no depth where the IR projector (7.5 cm beside the camera) does not light the point,
 * at grazing angles and, at random, at depth edges.
 *
 *   pcl::ibs::SimulatedTabletopScans gen;
 *   pcl::ibs::SimulatedScanParameters params;
 *   params.mesh_dir = "../shared/data/meshes";
 *   params.seed = 7;
 *   gen.setParameters(params);
 *   pcl::ibs::SimulatedScan scan = gen.generate(0); // scan i of the seed, alone
 *   pcl::ibs::writeSimulatedScans(gen, 60, "out/sim", false); // scans 0..59
 *
 * Labels follow the mOSD scans (../shared/data/scans/mOSD-README.md): 0 for no depth and the
 * floor (mOSD crops the floor), the table's parts 1 (top) and 2-5 (legs), the k-th object 20 +
 * 10 k; `--label-scheme mosd` reads the table as 1 and the k-th object as k + 2, the labels the
 * truth names.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What generates the scans; every length in metres, every angle in degrees. */
struct SimulatedScanParameters {
  unsigned seed = 1;           ///< scan i of a seed is the same whatever the count
  std::string mesh_dir;        ///< the shared mesh folder (classic/, furniture/, household/)
  std::size_t min_objects = 2; ///< objects per scan at least
  std::size_t max_objects = 8; ///< and at most (at most 8: mOSD's labels 20..99)
  float min_size = 0.05f;      ///< an object's largest extent at least (5 cm)
  float max_size = 0.30f;      ///< and at most (30 cm; at least 0.12: a stack's base box)
  float box_share = 0.5f;      ///< chance a free-standing object is a box, not a mesh
  float min_gap = 0.01f;       ///< a near pair's gap between their bounds at least
  float max_gap = 0.03f;       ///< and at most
  /** Groups that are no construction stand this far apart at least (bounds to bounds), so
   * only a near pair is near. */
  float group_clearance = 0.05f;
  int width = 640;             ///< image columns
  int height = 480;            ///< image rows
  float focal = 525.f;         ///< fx = fy, pixels; the principal point is the image centre
  float min_range = 0.8f;      ///< the camera's distance to the objects' centre at least
  float max_range = 1.5f;      ///< and at most
  float min_pitch = 30.f;      ///< the optical axis below the horizontal at least
  float max_pitch = 60.f;      ///< and at most
  float max_roll = 15.f;       ///< roll about the optical axis within +-
  float depth_sigma = 1.5e-3f; ///< depth noise sigma per z^2 (1.5 mm at 1 m)
  float depth_step = 2.85e-3f; ///< the quantisation step per z^2 (1/z quantised by this)
  float baseline = 0.075f;     ///< the IR projector's offset along the image's x
  float grazing_start = 70.f;  ///< dropout begins at this angle of ray and surface normal
  float grazing_full = 85.f;   ///< and is certain beyond this one
  /** A pixel beside a depth jump of more than edge_jump x z^2 is dropped with this chance
   * (Kinect's mixed pixels at object borders). */
  float edge_dropout = 0.5f;
  float edge_jump = 0.02f; ///< the depth jump of an edge per z^2
  /** Every object must show this many valid pixels (as a labeller would mark it); a camera
   * that hides one is drawn again, 30 times, then the scene. */
  std::size_t min_object_pixels = 150;
};

/** \brief How an object was placed: what the truth is made from. */
enum class Placement {
  OnTable,        ///< alone on the table
  Stacked,        ///< on the object `support` (a box)
  BesideTouching, ///< on the table, its bounds touching `neighbour`'s
  BesideNear      ///< on the table, `gap` from `neighbour`'s bounds
};

/** \brief One object of a scan, in the world frame (z up, the floor at z = 0). */
struct SimulatedObject {
  std::string source;                       ///< "box" or the mesh file, "classic/teapot"
  std::uint32_t label = 0;                  ///< its label in the scan (20 + 10 k)
  pcl::PolygonMesh mesh;                    ///< placed
  Eigen::AlignedBox3f bounds;               ///< the placed mesh's bounds
  Placement placement = Placement::OnTable; ///< how it was placed
  int support = -1;                         ///< the object it rests on (an index), -1: the table
  int neighbour = -1;     ///< BesideTouching / BesideNear: the other object of the pair
  float gap = 0.f;        ///< BesideNear: the gap between the pair's bounds
  std::size_t pixels = 0; ///< valid pixels of it in the scan
};

/** \brief A scan and its truth. */
struct SimulatedScan {
  std::string id;        ///< "scan_0007"
  unsigned seed = 0;     ///< the generator's seed
  std::size_t index = 0; ///< its index in the seed
  /** 640 x 480, in the camera's optical frame (x right, y down, z forward; the sensor at the
   * origin, as a Kinect writes it), NaN where no depth; labels as the file header says. */
  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  /** The world from the optical frame (the camera's pose). */
  Eigen::Affine3f world_from_camera = Eigen::Affine3f::Identity();
  float range = 0.f; ///< the camera's distance to the objects' centre, as drawn (metres)
  float pitch = 0.f; ///< its look below the horizontal (degrees)
  float roll = 0.f;  ///< its roll (degrees)
  Eigen::AlignedBox3f table_top;             ///< the table's top (a box), world frame
  std::vector<pcl::PolygonMesh> table_parts; ///< top, then the legs (labels 1, 2..5)
  std::vector<SimulatedObject> objects;      ///< the objects, labels 20 + 10 k in order
  std::size_t camera_draws = 0;              ///< cameras drawn before every object was seen
  /** [X, Y]: X rests on Y, in the labels `--label-scheme mosd` gives (table 1, object k k + 2). */
  std::vector<std::array<std::uint32_t, 2>> rests_on() const;
};

/** \brief The generator. */
class SimulatedTabletopScans {
public:
  /** A real mesh as drawn from: z up, base centred at the origin, largest extent 1. */
  struct UnitMesh {
    std::string source;    ///< "classic/teapot"
    pcl::PolygonMesh mesh; ///< z up, base centred at the origin, largest extent 1
  };
  SimulatedTabletopScans() = default;
  /** \throws std::invalid_argument (one line) on a range that is empty or out of bounds
   * (objects 1..8, sizes > 0, pitch in (0, 90), ...); std::runtime_error when the mesh folder
   * lacks one of the meshes. */
  void setParameters(const SimulatedScanParameters& params);
  /** The parameters setParameters took. */
  const SimulatedScanParameters& getParameters() const { return params_; }
  /** Scan i of the seed: its own random stream, so the same whatever else is generated.
   * \throws std::runtime_error if setParameters was not called. */
  SimulatedScan generate(std::size_t index) const;

private:
  SimulatedScanParameters params_;
  std::vector<UnitMesh> meshes_;
};

/** The mesh files the generator draws from (relative to the mesh folder). */
const std::vector<std::string>& simulatedScanMeshFiles();

/** Called after each scan is written: the scan, how many are done, of how many. */
using SimulatedScanProgress = std::function<void(const SimulatedScan&, std::size_t, std::size_t)>;

/**
 * Generates scans 0 .. count-1 one at a time and writes DIR/labelled/ID.pcd (fields x y z rgb
 * label, binary_compressed), DIR/unlabelled/ID.pcd (x y z rgb: the label dropped), DIR/truth.json
 * ({"scans": {ID: {"rests_on": [[X, Y], ...]}}}, the form `classify scans --labels` reads) and
 * DIR/manifest.json (per scan: camera, objects, their sources, placements and pixels). \throws
 * std::runtime_error (one line) if DIR is not empty and overwrite is false, or a file cannot be
 * written.
 */
void writeSimulatedScans(const SimulatedTabletopScans& generator, std::size_t count,
                         const std::string& dir, bool overwrite,
                         const SimulatedScanProgress& progress = {});

} // namespace ibs
} // namespace pcl
