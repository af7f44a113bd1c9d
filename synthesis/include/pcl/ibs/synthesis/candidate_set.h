#pragma once
/**
 * \file candidate_set.h
 * The new objects a synthesis run offers (thesis 6.4), read from what a user names: a mesh file
 * (its up axis and unit given per file, else the example's up) or an object of a labelled scan,
 * "SCAN.pcd:LABEL" (its completed surface, up its support's normal, open space only where that
 * scan saw free space: scan_example.h). Each file is read once however many example objects it
 * is offered for; and the files of an earlier run that a new run replaces.
 *
 *   pcl::ibs::CandidateSetParameters params;
 *   params.default_up = example.up;
 *   params.output_dir = "out";
 *   const pcl::ibs::CandidateSet set = pcl::ibs::loadCandidates({"chair.obj", "scan.pcd:3"},
 * params); synthesis.addCandidate("chair", set.at("chair.obj"));
 */
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/scan_example.h>

#include <pcl/PolygonMesh.h>

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief How the new objects of a synthesis run are read. */
struct CandidateSetParameters {
  /** A mesh's up axis in its own frame when mesh_up has none for it: the example's up. */
  Eigen::Vector3f default_up = Eigen::Vector3f::UnitZ();
  /** A mesh's up axis in its own frame, by its canonical path (canonicalPath). */
  std::map<std::string, Eigen::Vector3f> mesh_up;
  /** A mesh's unit in metres (CandidateObject::setMetresPerUnit), by its canonical path. */
  std::map<std::string, float> mesh_unit;
  /** How a scan's object is read: label scheme, support, completion, free-space tolerance
   * (its objects list is not used). */
  ScanExampleParameters scan;
  /** The folder a scan object's completed surface is written to, as new_<scan stem>_<label>.ply
   * (its candidate's id: a synthesized scene names it). */
  std::string output_dir = ".";
};

/** \brief The candidates of a run, one per file or scan object. */
struct CandidateSet {
  /** Each candidate by candidateItemKey of the item it was read from. */
  std::map<std::string, CandidateObject::Ptr> candidates;
  /** The completed surface of each scan object, by the file it is to be written to (its
   * candidate's id): writeScanMeshes writes them. */
  std::map<std::string, pcl::PolygonMesh::Ptr> scan_meshes;

  /** \brief The candidate read from an item.
   * \param[in] item a mesh path or SCAN:LABEL, as given to loadCandidates
   * \return the candidate \throws std::out_of_range if the item was not loaded */
  const CandidateObject::Ptr& at(const std::string& item) const;
  /** \brief The candidates that are objects of scans, by their item's key ("scan PATH:LABEL"),
   * as scanCandidatesJson (synthesis_json.h) takes them.
   * \return the scan candidates */
  std::map<std::string, CandidateObject::Ptr> fromScans() const;
  /** \brief Writes every scan object's completed surface (writeSynthesisMesh) to its file.
   * \throws std::runtime_error naming a file that cannot be written */
  void writeScanMeshes() const;
};

/** \brief Whether an item names an object of a labelled scan: SCAN.pcd:LABEL or SCAN.ply:LABEL,
 * the label a whole number of at most nine digits.
 * \param[in] item what the user named
 * \return true for a scan object */
bool isScanItem(const std::string& item);

/** \brief The key an item is read once by: a mesh by its canonical path, a scan's object by
 * "scan " + its scan's canonical path + ":" + its label.
 * \param[in] item a mesh path or SCAN:LABEL
 * \return the key */
std::string candidateItemKey(const std::string& item);

/** \brief Reads every item once (items naming the same file or scan object share a candidate).
 * \param[in] items mesh paths (.obj, .ply, .stl) and SCAN:LABEL items
 * \param[in] params up axes, units, how scans are read, where scan surfaces go
 * \return the candidates; scan surfaces are not written (CandidateSet::writeScanMeshes)
 * \throws SceneError (one line) for a file or scan object that cannot be read;
 * std::runtime_error for a mesh without usable triangles */
CandidateSet loadCandidates(const std::vector<std::string>& items,
                            const CandidateSetParameters& params);

/** \brief Removes the files of an earlier synthesis run in `dir` that a new run writes again:
 * result_NN.json, result_NN.png and overview.png (nothing else), so a folder never mixes two
 * runs' results.
 * \param[in] dir the run's output folder (it must exist)
 * \return how many files were removed */
std::size_t removeSynthesisResults(const std::string& dir);

} // namespace ibs
} // namespace pcl
