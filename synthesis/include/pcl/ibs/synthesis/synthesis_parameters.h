#pragma once
/**
 * \file synthesis_parameters.h
 * Every setting of scene synthesis (thesis 6.4-6.5) in one place. Where the thesis fixes a
 * constant it is the default; the others say why they are what they are.
 */
#include <pcl/ibs/features/shape_coverage.h>

#include <algorithm>
#include <cstddef>

namespace pcl {
namespace ibs {

/** \brief Every parameter of scene synthesis (thesis 6.4-6.5), with the thesis's values as
 * defaults where it gives them. */
struct SynthesisParameters {
  /** Importance samples drawn on each side of each IBS of the example (thesis 6.4.1: 200). */
  std::size_t feature_points = 200;
  /** Candidate points per feature point: its nearest open-space points in SCF space. The
   * thesis takes n = 10; here 3. With 10 the candidates are about 5 x the feature points,
   * spread over every place of similar SCF, and the hashing bases (a point and two of its
   * nearest neighbours) no longer have the same size on both sides: on the chair-under-desk
   * example the example's own chair, offered back, found no match (n = 3: found, 3 % error). */
  std::size_t candidates_per_point = 3;
  /** Open-space samples around each new object (thesis table 6.1: 4,200-21,000 per object; the
   * candidates only need the region the IBS occupies to be covered). */
  std::size_t open_space_samples = 4000;
  /** Closest open-space sample to a surface, as a fraction of the object's diagonal. Smaller
   * than OpenSpaceSampling's 2 % default: importance sampling favours the IBS near the object,
   * so feature points lie close to it and their candidates must too. */
  float open_space_clearance = 0.005f;
  /** A new mesh that is not closed has its open-space samples kept out of the inside its
   * generalized winding number bounds (OpenSpaceSampling::setOpenMeshesByWindingNumber, the
   * inside the penetration check gives it: penetrate_open_meshes); off, only the clearance
   * keeps them off it (before). The household desk (panels, its drawer fronts separate open
   * boxes) is hollow to the clearance alone: half its bounding box was open space, where the
   * SCF sees walls on every side as under a desk's top, and every fit put the pedestal where
   * the example's knee space was (chair under household desks: 0 results, each chair 15-19 cm
   * into the pedestal; docs/synthesis.md). */
  bool open_space_outside_open_meshes = true;
  /** Samples of each object's surface for the IBS of the example (per object). */
  std::size_t ibs_samples_per_object = 2000;
  /** The example IBS's contact distance as a fraction of its diagonal (the scene-diagonal rule,
   * IBSParameters::contact_distance), the rule the synthesis was tuned with. At 2,000 samples
   * an object, the core's spacing rule (half the finer sample spacing) is several centimetres
   * on furniture: the chair's samples under a desk's top count as contact, and the example's
   * own desk offered back moved and scaled fits at 0.44 of its scale (test_scene_synthesis).
   * For a mesh example only: a scanned example's samples are its points, millimetres apart,
   * where the spacing rule is the finer one (test_scan_synthesis's boxes of other scans fit
   * with it, not with this). 0: the core's spacing rule for meshes too. */
  float example_contact_fraction = 2e-3f;
  /** Two example objects constrain each other when they are closer than this fraction of the
   * example's diagonal (always for two objects; a chair far from a lamp on the desk does not). */
  float interaction_gap = 0.1f;
  /** Largest tilt of a new object's up axis from the scene's (thesis 6.5: 20 degrees). */
  float upright_degrees = 20.f;
  /** A combination is rejected when a surface sample of one object lies deeper than this inside
   * another (fraction of the example's diagonal): contact and the fit's own error are allowed. */
  float penetration_tolerance = 0.01f;
  /** ... and never deeper than this, in scene units (metres after loadScene): 1 % of a room's
   * diagonal is 2 cm, and a new chair run 1-2 cm into a new desk's apron passed it (chair under
   * generated desks seeds 3-4, desk, chair and lamp seed 2, --size real: there the oracle's
   * 5 mm rejected them). 5 mm: contact and millimetres of fit (placement_oracle.h's figure, set
   * there on the shipped examples before any result was judged). 0 or less: no cap (the fraction
   * alone). */
  float max_penetration_depth = 0.005f;
  /** \brief The depth a combination may penetrate for an example of this diagonal.
   * \param example_diagonal the example's diagonal (scene units)
   * \return penetration_tolerance x example_diagonal, capped at max_penetration_depth */
  float penetrationToleranceFor(float example_diagonal) const {
    const float relative = penetration_tolerance * example_diagonal;
    return max_penetration_depth > 0.f && max_penetration_depth < relative ? max_penetration_depth
                                                                           : relative;
  }
  /** ... or when more than this share of one's surface samples lie inside the other deeper
   * than the contact band (thin parts crossing: a stool's seat through a desk's top, a coffee
   * table's top through a chair's back). Set on seeds 1-5 of scripts/synthesis.sh: the results
   * the classifier calls interlocked or partially inside had 0.27-0.33 %, all but one valid
   * result 0-0.13 % (0.5 % let the coffee table through the chair); seeds 6-10 are held out. */
  float penetration_fraction = 0.002f;
  /** Contact band: a sample inside the other object by less than this fraction of the
   * example's diagonal touches it (contactBandFor: never deeper than the tolerance). */
  float contact_band = 0.0025f;
  /** \brief How deep a sample of one object may lie inside another and only touch it, for an
   * example of this diagonal.
   * \param example_diagonal the example's diagonal (scene units)
   * \return contact_band x example_diagonal, at most penetrationToleranceFor(example_diagonal):
   * an overlap deeper than the tolerance but within a wider band would be neither slid clear
   * (only what is deeper than the band is) nor allowed (the desk, chair and lamp example:
   * diagonal 2.14 m, band 5.3 mm, tolerance 5 mm; generated seed 17 lost every result so). */
  float contactBandFor(float example_diagonal) const {
    return std::min(contact_band * example_diagonal, penetrationToleranceFor(example_diagonal));
  }
  /** A hashed pose tilted beyond upright_degrees, while no upright fit is found, is also
   * refined stood upright (turned about the feature points' centre so the candidate's up is the
   * scene's), by DF-ICP turning about the candidate's up only
   * (DistanceFieldICP::setRotationAxis). */
  bool straighten_tilted_matches = true;
  /** ... but an upright fit is rejected when its eq. 6.2 error exceeds the best fit's at any
   * tilt by more than this fraction of the summed d_original: it was forced upright (a chair
   * declared upside down fits exactly tilted by 180 degrees, and 0.34 worse upright; tables in
   * a desk's place fit 0.10-0.13 worse upright than tilted; set on seeds 1-5 of
   * scripts/synthesis.sh, between the two). */
  float upright_error_margin = 0.2f;
  /** ... but not asked of an object that rests on another in the example (ExampleObject::
   * rests_on, with rest_on_support): its best stood-upright fit (upright on the plane of the
   * example support's top, refined turning about its up, sliding across that plane and sizing
   * about it) is accepted even when a tilted one keeps the example's distances better by more
   * than the margin, scored by its own eq. 6.2 error. An object on top of a support stands on
   * it, upright, at its own size; whether it belongs there is decided by the same geometric
   * checks as every combination's (resting stably on the new support's top, restOnSupport;
   * penetration; the final dense check). The generated lamps at their real size fit the
   * example lamp's side of its IBS only tilted or blown up (desk, chair and lamp, dev seeds 85
   * and 86: 5 of 6 lamps refused, 0.23-0.59 of d_original better tilted 43-156 degrees, and no
   * result). false: judged as every other object's (before; docs/synthesis.md, tenth pass). */
  bool resting_stands_upright = true;
  /** An example object whose lowest point is level with the example's lowest (within
   * floor_tolerance) stands on the floor; its replacement is stood upright on that floor (its
   * lowest point at the floor's height) and refined turning about its up and sliding across it
   * only (DistanceFieldICP::setKeepHeight). The thesis fits every object freely, which leaves a
   * new chair 2-18 cm above or below its desk's floor: the IBS fixes the chair's height
   * relative to the desk only as well as the distance error can tell it, and that error barely
   * changes when the whole chair moves a few centimetres up. */
  bool stand_on_floor = true;
  /** Two lowest points are level within this (scene units: metres after loadScene; the
   * oracle's one-floor tolerance, placement_oracle.h). */
  float floor_tolerance = 0.01f;
  /** An example object that rests on another (its lowest point within rest_tolerance of the
   * other's surface under it, support_contact.h) has its replacement, in every combination,
   * moved along the up axis until its lowest point is on the replaced support's surface under
   * it (the floor's counterpart for objects on objects: a new top box otherwise keeps the
   * example's contact height and sinks into a taller new bottom box or floats over a flatter
   * one); a combination with nothing of the support under it is rejected. */
  bool rest_on_support = true;
  /** ... and where its fit put it, it must rest stably (support_contact.h restsStably: its
   * bottom over the support's level layer at its height, its centre of mass over that layer's
   * convex hull); if it does not, it is slid across up by the shortest tried shift (16
   * directions, in steps of 1/32 of this) of at most this fraction of its support's diagonal
   * after which it does, the one keeping the example's distances best of that length; none:
   * the combination is rejected. The lamp is fitted to its own side of its IBS with the desk,
   * where the example's desk had its top, and the new desk, placed by the chair, has its top
   * elsewhere: generated desks, chairs and lamps, seed 16, 4 of 4 lamps beside the desk's top
   * (nothing of it under them) and the others at its height beside it (docs/synthesis.md). 0:
   * rested where the fit put it whether stable or not (before). */
  float max_support_slide = 0.5f;
  /** What "rests stably" (max_support_slide) measures on: the support's dense samples on faces
   * within acos(this) of level (0.9: 26 degrees) and within stability_band of the object's
   * lowest point, their plan-view convex hull holding its centre of mass. The same rule as the
   * oracle's on-top-of (placement_oracle.h: upward-facing samples within its 1 cm contact band),
   * measured by the synthesis's own samples: before, every sample within rest_tolerance counted,
   * and 4 of 22 lamps on generated desks (seeds 31-35) rested stably by the synthesis and not
   * by the oracle. 0: every sample, whatever it faces (before). */
  float level_facing_cos = 0.9f;
  float stability_band = 0.01f; ///< see level_facing_cos (metres; 0: rest_tolerance, before)
  /** An object slid clear of an overlap (clear_penetrations) that rests on a support
   * (rest_on_support) must still rest stably there after the slide (the same test); off, the
   * slide may carry it past the support's edge (before). */
  bool slide_keeps_resting = true;
  /** A support's side of its IBS with an object resting on it (the desk's under the lamp) is
   * left out of the support's fit when the support shares another IBS (the desk's with the
   * chair): the resting object's replacement is put on the support's (rest_on_support)
   * wherever the support lands, while those feature points pull the support toward where the
   * example's lamp stood, off the pose its other partner needs. (Generated desks, chairs and
   * lamps, seed 1, --size real: the same desks fit 0.18-0.50 of d_original off to the chair's
   * side alone, 0.24-0.70 with the lamp's, and the chair then stood beside the desk's top.)
   * Off: every side, as the thesis fits. The resting object still fits its own side. */
  bool support_ignores_resting = true;
  /** An example object that hangs on another (ExampleObject::hangs_on: a bag on a rack's peg)
   * follows its holder's replacement. The holder is fitted freely to its IBS, then stood on
   * the floor (or its support) carrying that IBS with it, so it is ranked by its free fit's
   * error and the hung object's fit moves with it (ObjectFit::carry); then the hung object is
   * moved along up to the nearest height within hang_search of its height where the holder
   * holds it (free of it, touching it from below: combination_adjustment.h); a combination
   * where nothing of the holder holds it is rejected. Off: both fitted to the example's IBS
   * where it is and the holder refined stood on the floor (before; generated racks, seed 1:
   * their pegs at other heights than the example's, a stood rack's post ended where the
   * example's peg was, through the bag's body, and no combination was free of penetration).
   * Off by default: not yet better (generated racks and bags, seed 1: 1 result, not valid;
   * seed 2: none; the holder's free fit still puts most new racks' posts where the example's
   * peg was, see holder_starts; docs/synthesis.md). */
  bool carry_hung_objects = false;
  float hang_search =
      0.3f; ///< carry_hung_objects: of the hung object's height; hang_starts: of the holder's
  /** A hung object (ExampleObject::hangs_on, without carry_hung_objects) is hung by where its
   * holder held it: the example holder's surface samples within hang_peg_reach (a fraction of
   * the example's diagonal) of the hung object's (the peg in the bag's handle, its contact
   * region) are carried with the hung object's fit, and the hung object moved, turning about up
   * and sliding in any direction, so that those points lie on the new holder's surface
   * (DF-ICP, every original distance 0, from hang_starts azimuths about the holder's vertical
   * centre line at 5 heights within hang_search of the holder's height either way) and it is free
   * of the holder: of those, the best fit (combination_adjustment.h hangOnHeldRegion). The
   * holder's own fit to the IBS about the example's peg puts a new rack's post where the peg was,
   * through the bag (generated racks, seeds 16-17: every combination 1.8-3.5 cm deep); the peg the
   * bag's handle needs is elsewhere on it. 0 (the default): the hung object stays where its fit
   * put it (as before). Off by default: not yet better (generated racks and bags, seed 16: 10
   * results where there were none, none valid by the oracle: the handle is not round the peg
   * as it sees it; docs/synthesis.md). Acts only with hang_through_held_part off (that
   * path comes first): `pcl_ibs synthesize --hang-held-region` sets 12 and turns it off. */
  int hang_starts = 0;
  float hang_peg_reach = 0.03f; ///< see hang_starts
  /** A hung object (ExampleObject::hangs_on, without carry_hung_objects) is hung through the
   * part of its holder that held it in the example (held_part_hanging.h): the held region
   * (within hang_peg_reach, a peg's segment) fitted onto the new holder alone, rotation free,
   * from hang_part_starts azimuths at 5 heights (findHolderParts), and the hung object, upright,
   * turned and moved so the held part runs through it where it ran through the example's, then
   * let down onto it until it rests free of it (hangThroughHeldPart). Takes the place of
   * hang_starts' fit when on. On by default since issue 22's sixth pass: on every dev seed of the
   * generated racks (61-65, 71, 72) and the shipped bag on rack it gives more valid results by
   * the oracle than without it, which gives none on those seeds (docs/synthesis.md). */
  bool hang_through_held_part = true;
  int hang_part_starts = 12; ///< see hang_through_held_part
  /** ... keeping parts of the new holder whose axis's angle to the horizontal is within this of
   * the held part's (degrees): the hung object stays upright, so the part must pass through it
   * about as steeply as in the example. The example's peg rises 50 degrees, a rack's post 90;
   * 30, fixed before any run (the generated pegs rise 30-60 degrees). */
  float hang_axis_degrees = 30.f;
  /** ... and parts about which a ring (HeldPart::free_share, holder_part_room.h) is free of the
   * new holder for at least the share it was free about the example's held part less this: a
   * loop must have room to go round the part. A peg offers it all round, a post's side about
   * half (dev seeds 41-45: parts found on posts, bags stood beside them). */
  float hang_room_slack = 0.1f;
  /** ... and the hung object, let down onto the part, must lie over it where it goes round it:
   * some of its samples in the upright plane across the part straight above the part (within
   * the part's thickness and a loop's of the vertical through its centre), as a handle's top
   * rests on a peg. Without it a bag whose two handles stand either side of a peg running
   * between them, parallel to them, passes (the handles above on both sides and the body below
   * leave a gap under 180 degrees, straight up), and it stands on the rack's base instead
   * (the shipped backpack, issue 22's eighth pass). false: `--hang-not-over`. */
  bool hang_over_part = true;
  /** ... and the hung object's own fit to the IBS only gives its scale (hangThroughHeldPart
   * stands it upright and places it by the part): its best upright fit is accepted even when a
   * tilted one fits better by more than upright_error_margin, and when hashing finds no match it
   * is started upright at its nominal scale where the example's object was (its box's centre,
   * refinement_turns turns about up, DF-ICP turning about its up only). Whether it belongs in the
   * role is decided by the hanging (a loop round the part, free of the holder). Generated bags,
   * dev seed 55: 4 of 5 refused by their fits (2 "tilted" upside down, 0.48-0.52 of d_original
   * worse upright; 2 with 12-14 hashing inliers of 17-18 needed). Only with
   * hang_through_held_part; false: fits judged as every other object's. */
  bool hang_fit_scale_only = true;
  /** ... and the slope a new holder's part must have (hang_axis_degrees) is measured along the
   * held part's own direction, read off the example holder's normals there (the direction they
   * are all across, a peg's axis: HeldPart::run), not along the held region's principal axis.
   * The region is the peg's top under the handle and lopsided: on the shipped example its
   * principal axis rises 62-69 degrees by seed where the peg rises 50 (the run: 50.0 on every
   * seed). Off by default: on the shipped bag on rack (issue 22's ninth pass) it lets the coat
   * rack's hooks in and its thin pole out, but no bag then hangs on a hook (seeds 9, 10), and on
   * dev seed 2 it lost the three bags on the coat rack the drop test keeps (the oracle refuses
   * them); with the principal axis as before they stay. `--hang-slope-from-normals`. */
  bool hang_slope_from_normals = false;
  /** ... and the hung object, once hung, is lifted along up until the holder's and its own dense
   * samples (final_penetration_samples) find it clear of the contact band, by at most the found
   * part's radius, and kept lifted only if it still goes round the part. Let down with
   * penetration_samples, a bag's thin handle settled 5-6 mm into the shipped rack's peg between
   * samples (the final check refused seeds 9 and 10's only results; the oracle three more on
   * seeds 5, 6, 8). false: as let down (before), `--hang-let-down`. */
  bool hang_settle_dense = true;
  /** A holder (carry_hung_objects) is also started stood where the example's object stood (its
   * bounding box's centre over the example object's), at this many turns about up, refined
   * freely, then stood carrying its IBS (0: hashed starts only). The feature points about the
   * example's peg fit any cylinder of a new rack: hashed starts put the posts of 14 of 15
   * generated racks (seeds 1-3) where the example's peg was, through the bag. 8: a peg at any
   * azimuth within 22.5 degrees of a start. */
  int holder_starts = 8;
  /** Lowest point and support surface this close rest on each other (scene units: metres;
   * findSupportRelations' 1.5 cm, which a scan's noise and hidden contact need). */
  float rest_tolerance = 0.015f;
  /** Plan-view cells of an object's footprint (metres; findSupportRelations' 1 cm). */
  float footprint_cell = 0.01f;
  /** A standing object (on the floor, or resting on another: rest_on_support) whose hashing
   * gave no upright fit, or only one that would be rejected as forced (upright_error_margin),
   * is also started stood on its plane under its feature points' centre, at refinement_turns
   * turns, and refined as standing objects are: a support's feature points often lie over one
   * flat face (a box's top under a smaller box), whose open space looks the same everywhere, so
   * hashing finds no basis pair (mOSD test16's bottom box: none for any of 4 new boxes); the
   * plane already fixes its height and tilt, and the feature points its place. A hashed upright
   * pose can end in a wrong minimum (learn17's bottom box on test16, seed 1 on CGAL: 3.05 of
   * d_original worse than a 73-degree tilt; from the plane's starts 0.08 better than it). */
  bool floor_starts = true;
  /** A standing object (on the floor, or resting on another) is also started upright at its
   * nominal scale with its bounding box's centre over the example object's, at
   * refinement_turns turns about up, refined turning about its up only (scale and place free),
   * then stood as the hashed fits are; the best upright fit of all its starts is kept. The
   * hashed starts alone fitted the household desk at 0.44-0.49 of its size on 4 of 5 dev seeds
   * (0.62-0.69 of its prior; stood, the keep-height refinement cannot change the scale), a desk
   * every chair then ran into. Off by default (the code before; docs/synthesis.md for what it
   * measures). `pcl_ibs synthesize --prior-starts`. */
  bool prior_starts = false;
  /** A stood object's refinement (on the floor, or resting on another) also changes its size
   * about its plane (DistanceFieldICP::setScaleAboutPlane; within refine_scale's 0.8-1.25 of
   * the stood pose's), heights over the plane with it. Without it the stood refinement keeps
   * the scale the free fit had, and the free fit fixes a wrong height by moving the object up
   * or down, not by its size: standing drops it back, its height still wrong. */
  bool scale_on_floor = true;
  /** A standing object is also started stood on its plane at its nominal scale with its
   * bounding box's centre over the example object's, at refinement_turns turns, and refined as
   * stood objects are (with scale_on_floor, its size about the plane): on the 4 of 10 dev seeds
   * without a result the hashed fits left the household desk at 0.44-0.64 (its nominal 0.71;
   * relative error 0.19-0.38), a desk every chair ran into; from these starts it ends at
   * 0.82-0.86 (error 0.11-0.14), beyond what a refinement of the hashed fits reaches
   * (docs/synthesis.md, seventh pass). */
  bool nominal_stood_starts = true;
  /** ... and, with the diagonal's scale prior (ScalePrior::Diagonal), also at the nominal
   * scale divided and multiplied by this (at most max_scale_change), so that between them the
   * refinements reach 0.64-1.56 of the nominal scale (1.25: DistanceFieldICP's reach from a
   * start, 0.8-1.25): that nominal scale is the diagonal's guess, and a standing object's fit
   * depends on its height. Chair under household desks, dev seed 13: every start at the
   * nominal 0.71 ended at 0.71-0.73 (relative error 0.41-0.52) and the hashed fits at 0.62
   * (0.36), where the desk fits at 0.86 (0.13), which the starts at 0.89 reach. Not with
   * ScalePrior::RealSize, whose nominal scale is the object's own size: there the extra
   * starts moved desks' scales by up to 28 % to smaller errors under which the chairs no
   * longer fitted (generated desks, chairs and lamps, dev seeds 18-20: 6 results, 2 valid,
   * where there were 21 of 21; docs/synthesis.md, eighth pass). 1: the nominal scale only (before).
   */
  float nominal_stood_scale_factor = 1.25f;
  /** A combination whose objects overlap deeper than the contact band has the smaller of the
   * deepest pair (not a support) slid clear across up, by at most max_clearing_shift of its
   * diagonal (combination_adjustment.h); off, it is judged as the fits left it (the thesis). */
  bool clear_penetrations = true;
  float max_clearing_shift = 0.05f; ///< see clear_penetrations
  /** Surface samples per object for the penetration check. */
  std::size_t penetration_samples = 3000;
  /** ... and for a final check of the ranked results, best first, until top_k pass (0: none).
   * 3,000 samples are about 5 mm apart on a desk: a chair's leg 5.2 mm into a generated desk's
   * panel was seen 4.x mm deep and kept under the 5 mm cap (chair under generated desks, seed
   * 1). 20,000: the spacing of the oracle's samples (placement_oracle.h), a fifth of a
   * millimetre's error at the cap. */
  std::size_t final_penetration_samples = 20000;
  /** Meshes that are not watertight (the desk, the lamp, the laptop, the plant, the bags) get
   * the inside their generalized winding number bounds (MeshInsideTest::
   * setOpenMeshesByWindingNumber); off, only watertight meshes can be penetrated and a pair of
   * two open meshes is never checked. */
  bool penetrate_open_meshes = true;
  /** Early rejection (6.4.1): a new object whose open space has no SCF like the feature
   * points' — the mean SCF distance from a feature point to its nearest candidate, relative to
   * the feature points' mean SCF norm, above this — is not matched. */
  float max_scf_mismatch = 0.3f;
  /** A candidate and a feature point vote together when their SCF distance is under this times
   * the median distance from a feature point to its n-th candidate. */
  float feature_slack = 1.5f;
  /** Largest difference of side ratios between corresponding hashing bases. Twice the hashing's
   * default: candidates sit on an open-space lattice, not where the feature points are, so
   * corresponding triangles are only roughly alike. (On chair-under-desk, 1.5 and 0.1 fitted
   * four of four chairs; 1 and 0.05 only the example's own.) */
  float basis_shape_tolerance = 0.1f;
  /** Best-voted basis pairs the hashing verifies (its default is 8). The candidates are
   * denser than the feature points, so the right pair gets few votes and is often not among
   * the first 8 (bench_registration: a 10 x denser source matched 5 of 10 problems with 8,
   * 9 of 10 with 32). */
  std::size_t verified_basis_pairs = 32;
  /** Geometric hashing attempts per object (different seeds), each refined by DF-ICP; the
   * upright one with the smallest eq. 6.2 error is kept. The thesis keeps its single best match,
   * which for symmetric handles is often tilted, and one start can end in a wrong local minimum
   * of the distance error. */
  int match_attempts = 3;
  /** ... but no more once an upright fit's eq. 6.2 error is under this fraction of the summed
   * d_original (the example's own object found again is at 0.000-0.008). Over seeds 1-3 of
   * scripts/synthesis.sh, 2 attempts missed the example's own chair or desk in 2 of 12 fits. */
  float good_fit_error = 0.02f;
  /** Each hashed pose is refined from this many turns about the up axis (a
   * quarter turn apart by default). */
  int refinement_turns = 4;
  /** DF-ICP fits a similarity (scale within 0.8-1.25 of the hashed one), not the thesis's rigid
   * motion: hashing's scale is only as good as the candidates' lattice. */
  bool refine_scale = true;
  /** A new object is scaled into the scene by s0 x f, s0 = example object's diagonal / its own
   * (which also absorbs file units: cm, m, Minetest nodes), f within [1 / this, this] for
   * hashing; with ScalePrior::Diagonal each DF-ICP refinement may move it by a further 0.8-1.25
   * (kept so: the shipped experiments were measured with it). */
  float max_scale_change = 2.f;
  /** How a new object's size in the scene is set before the fit (s0 above).
   * - Diagonal: s0 = the example object's diagonal / the new one's (the default, the thesis's
   *   reading: every new object is the example object's size, within max_scale_change). A
   *   stool offered for a chair is scaled by its diagonal to the chair's, up to twice its
   *   height.
   * - RealSize: a new object keeps its real size within max_real_size_change: s0 = its metres
   *   per unit when known (CandidateObject::setMetresPerUnit), else the ratio of the example
   *   object's height to its own (along each one's up) snapped to the nearest of mm, cm and m
   *   (in log scale; 10 x apart, so an object within 3.16 x the example's height is read in
   *   its unit), so a chair in millimetres is read in millimetres and a stool stays
   *   stool-sized. Inches, decimetres and feet are not guessed: a stool in centimetres (0.54 of
   *   a chair's height) is nearer to a tall chair in inches than to itself. */
  enum class ScalePrior {
    Diagonal, ///< the example object's diagonal
    RealSize  ///< the object's own size
  };
  ScalePrior scale_prior = ScalePrior::Diagonal; ///< see ScalePrior
  /** RealSize: the fitted scale stays within [s0 / this, s0 x this]: hashing's range, and every
   * DF-ICP refinement after it (free, stood about the floor) scales its start only as far as
   * the window is left (object_fitting.cpp; before, the refinements compounded: 2.5 x). */
  float max_real_size_change = 1.25f;
  /** Results kept, best first (all valid combinations are ranked; the rest are counted). */
  std::size_t top_k = 10;
  /** The SCF of feature points and open space (thesis: B = 10, |a_lm| for l < 4 about the pole;
   * the pole is set per object to its up axis). */
  SCFParameters scf;
  /** Seed of every random choice (importance samples, open space, hashing). */
  unsigned seed = 1;
  /** 0: all cores. */
  unsigned threads = 0;
};

} // namespace ibs
} // namespace pcl
