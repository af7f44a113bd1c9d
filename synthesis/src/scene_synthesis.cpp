#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/combination_adjustment.h>
#include <pcl/ibs/synthesis/held_part_hanging.h>
#include <pcl/ibs/synthesis/placement_penetration.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>
#include <pcl/ibs/synthesis/support_contact.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

/** More combinations than this is refused: the product of candidate counts is a typo then. */
constexpr std::size_t kMaxCombinations = 100000;

std::string describe(const ObjectFit& fit) {
  return fit.object + "=" + fit.candidate;
}

} // namespace

void SceneSynthesis::setExample(const Scene& scene) {
  prepared(prepareSynthesisExample(scene, params_));
}

void SceneSynthesis::setExample(const ScanExample& scan) {
  prepared(prepareSynthesisExample(scan, params_));
}

void SceneSynthesis::prepared(SynthesisExample example) {
  example_ = std::move(example);
  hashing_.clear();
  for (const auto& o : example_.objects)
    hashing_.push_back(hashFeaturePoints(o, params_));
  candidates_.assign(example_.objects.size(), {});
  margin_factor_ = openSpaceMarginFor(example_);
}

std::size_t SceneSynthesis::indexOf(const std::string& name) const {
  const int i = example_.find(name);
  if (i < 0) {
    std::string names;
    for (const auto& o : example_.objects)
      names += (names.empty() ? "" : ", ") + o.name;
    throw SceneError("the example has no object '" + name + "' (it has: " + names + ")");
  }
  return static_cast<std::size_t>(i);
}

void SceneSynthesis::addCandidate(const std::string& name, const CandidateObject::Ptr& candidate) {
  candidates_[indexOf(name)].push_back(candidate);
}

ObjectFit SceneSynthesis::fit(const std::string& name, CandidateObject& candidate) {
  const std::size_t i = indexOf(name);
  return fitObject(example_.objects[i], *hashing_[i], candidate, example_.scene.up, margin_factor_,
                   params_);
}

SynthesisResult SceneSynthesis::compute() {
  const auto start = std::chrono::steady_clock::now();
  if (example_.objects.empty())
    throw std::runtime_error("no example scene (setExample)");
  std::size_t fits_total = 0, combinations = 1;
  for (std::size_t i = 0; i < example_.objects.size(); ++i) {
    if (candidates_[i].empty())
      throw std::runtime_error("no new object offered for '" + example_.objects[i].name + "'");
    fits_total += candidates_[i].size();
    combinations *= candidates_[i].size();
    if (combinations > kMaxCombinations)
      throw std::runtime_error("more than " + std::to_string(kMaxCombinations) +
                               " combinations of new objects");
  }
  // Progress: the fits, then the combinations of accepted fits (known once the fits are done).
  std::size_t done = 0, work = fits_total;
  auto advance = [&] {
    if (progress_)
      progress_(++done, work);
  };

  SynthesisResult result;
  // Fits: per example object, the accepted ones (indices into result.fits).
  std::vector<std::vector<std::size_t>> accepted(example_.objects.size());
  std::vector<std::vector<CandidateObject*>> accepted_candidate(example_.objects.size());
  std::vector<CandidateObject*> fit_candidate; // per result.fits
  for (std::size_t i = 0; i < example_.objects.size(); ++i)
    for (const auto& candidate : candidates_[i]) {
      result.fits.push_back(fit(example_.objects[i].name, *candidate));
      fit_candidate.push_back(candidate.get());
      const ObjectFit& f = result.fits.back();
      if (f.accepted) {
        accepted[i].push_back(result.fits.size() - 1);
        accepted_candidate[i].push_back(candidate.get());
      } else {
        result.rejected.push_back({{describe(f)}, f.reason});
      }
      advance();
    }

  // Combinations: one accepted fit per object, adjusted to each other (combination_adjustment.h),
  // every pair checked for penetration. A pair of fits left where their fits put them is checked
  // once, however many combinations share it.
  const float tolerance = params_.penetrationToleranceFor(example_.diagonal);
  const float contact = params_.contactBandFor(example_.diagonal);
  const Eigen::Vector3f up = example_.scene.up.normalized();
  std::map<std::pair<std::size_t, std::size_t>, Penetration> pair_penetration;
  const std::size_t k = example_.objects.size();
  // Supports before what rests on them (a cup on a plate on a table): by lowest point.
  std::vector<std::size_t> rest_order(k);
  for (std::size_t i = 0; i < k; ++i)
    rest_order[i] = i;
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  std::stable_sort(rest_order.begin(), rest_order.end(), [&](std::size_t a, std::size_t b) {
    return lowestSample(example_.objects[a].samples, identity, up) <
           lowestSample(example_.objects[b].samples, identity, up);
  });
  std::vector<char> supports(k, 0);
  for (const auto& o : example_.objects) {
    if (o.rests_on >= 0)
      supports[o.rests_on] = 1;
    if (o.hangs_on >= 0 && params_.carry_hung_objects)
      supports[o.hangs_on] = 1; // what hangs on it would be left in the air
  }
  // Where each hung object's holder held it in the example (SynthesisParameters::hang_starts).
  std::vector<pcl::PointCloud<pcl::PointXYZ>::ConstPtr> held(k);
  for (std::size_t i = 0; i < k; ++i) {
    const int j = example_.objects[i].hangs_on;
    if (j >= 0 && !params_.carry_hung_objects &&
        (params_.hang_starts > 0 || params_.hang_through_held_part))
      held[i] = heldRegion(example_.objects[i].samples, example_.objects[j].samples,
                           params_.hang_peg_reach * example_.diagonal);
  }
  // ... as a part to find on each new holder (held_part_hanging.h), found once per (hung object,
  // holder fit) while the holder stays where its fit put it.
  std::vector<HeldPart> held_parts(k);
  for (std::size_t i = 0; i < k && params_.hang_through_held_part; ++i)
    if (held[i]) {
      const ExampleObject& holder = example_.objects[example_.objects[i].hangs_on];
      held_parts[i] = describeHeldPart(*held[i], holder.surface.get());
      if (holder.surface)
        measureHeldPartRoom(held_parts[i], *holder.surface, params_.contact_band * holder.diagonal);
    }
  std::map<std::pair<std::size_t, std::size_t>, std::vector<HolderPart>> holder_parts;
  std::vector<std::size_t> choice(k, 0);
  std::size_t accepted_combinations = 1;
  for (const auto& a : accepted)
    accepted_combinations *= a.size();
  work += accepted_combinations;
  auto name = [&](std::size_t i) { return example_.objects[i].name; };
  if (accepted_combinations > 0) {
    for (bool more = true; more;) {
      SynthesizedScene scene;
      std::vector<PlacedCandidate> placed(k);
      std::vector<char> moved(k, 0);
      for (std::size_t i = 0; i < k; ++i) {
        const ObjectFit& f = result.fits[accepted[i][choice[i]]];
        scene.fits.push_back(accepted[i][choice[i]]);
        scene.tilt_degrees = std::max(scene.tilt_degrees, f.tilt_degrees);
        placed[i] = {&example_.objects[i], accepted_candidate[i][choice[i]], f.placement, f.carry};
      }
      // Each object that rests on another in the example put on its support's replacement,
      // slid onto it when it does not rest stably where it was fitted (restOnSupport); nothing
      // of the support holding it rejects the combination.
      std::string unsupported;
      for (const std::size_t i : rest_order) {
        const int j = example_.objects[i].rests_on;
        if (!params_.rest_on_support || j < 0 || !unsupported.empty())
          continue;
        float lift = 0.f, slide = 0.f;
        if (!restOnSupport(placed, i, static_cast<std::size_t>(j), up, params_, lift, slide)) {
          unsupported = "'" + name(i) + "' rests on '" + name(j) +
                        "' in the example, but nothing of it holds it stably near where it was "
                        "fitted";
          continue;
        }
        if (lift != 0.f || slide != 0.f) {
          moved[i] = 1;
          char text[200];
          std::snprintf(text, sizeof text, "%s rested on %s: moved %.4g along up, %.4g across it",
                        name(i).c_str(), name(j).c_str(), lift, slide);
          scene.adjustments.push_back(text);
        }
      }
      // Each object that hangs on another in the example carried with its holder's IBS and
      // hung on it (SynthesisParameters::carry_hung_objects, hangOnHolder).
      for (std::size_t i = 0; i < k && params_.carry_hung_objects && unsupported.empty(); ++i) {
        const int j = example_.objects[i].hangs_on;
        if (j < 0)
          continue;
        placed[i].ibs_motion = placed[j].ibs_motion;
        placed[i].placement = placed[j].ibs_motion * placed[i].placement;
        moved[i] = !placed[j].ibs_motion.isIdentity();
        const float tilt = tiltDegrees(placed[i].placement, placed[i].candidate->up(), up);
        float shift = 0.f;
        if (tilt > params_.upright_degrees) {
          char text[160];
          std::snprintf(text, sizeof text, "'%s' carried with '%s' tilts %.1f degrees (limit %.0f)",
                        name(i).c_str(), name(j).c_str(), tilt, params_.upright_degrees);
          unsupported = text;
        } else if (!hangOnHolder(placed, i, j, up, contact, params_, shift)) {
          unsupported = "'" + name(i) + "' hangs on '" + name(j) +
                        "' in the example, but nothing of it holds it near where it was fitted";
        } else if (shift != 0.f) {
          moved[i] = 1;
          char text[160];
          std::snprintf(text, sizeof text, "%s hung on %s: moved %.4g along up", name(i).c_str(),
                        name(j).c_str(), shift);
          scene.adjustments.push_back(text);
        }
      }
      // A hung object moved onto its holder, in the adjustments: how far from its fit, and how
      // far what held it in the example lies from the new holder.
      const auto noteHung = [&](std::size_t i, int j, const char* how, const char* what,
                                float gap) {
        moved[i] = 1;
        char text[240];
        std::snprintf(text, sizeof text, "%s hung on %s %s: moved %.4g (%s %.3g from it)",
                      name(i).c_str(), name(j).c_str(), how,
                      (placed[i].placement.topRightCorner<3, 1>() -
                       result.fits[scene.fits[i]].placement.topRightCorner<3, 1>())
                          .norm(),
                      what, gap);
        scene.adjustments.push_back(text);
      };
      // Each hung object hung through the part of its holder that held it (held_part_hanging.h).
      for (std::size_t i = 0; i < k && unsupported.empty(); ++i) {
        const int j = example_.objects[i].hangs_on;
        if (!held_parts[i].points)
          continue;
        // The parts are found on the holder as its fit placed it; a holder moved since (rested
        // on its own support) is searched again, and its parts are not kept.
        const auto key = std::make_pair(i, scene.fits[j]);
        const bool where_fitted = placed[j].placement == result.fits[scene.fits[j]].placement;
        auto parts = holder_parts.find(key);
        std::vector<HolderPart> moved_parts;
        if (!where_fitted)
          moved_parts =
              findHolderParts(held_parts[i], example_.objects[j].samples, placed[j], up, params_);
        else if (parts == holder_parts.end())
          parts = holder_parts
                      .emplace(key, findHolderParts(held_parts[i], example_.objects[j].samples,
                                                    placed[j], up, params_))
                      .first;
        const std::vector<HolderPart>& found = where_fitted ? parts->second : moved_parts;
        float gap = 0.f;
        if (!hangThroughHeldPart(placed, i, static_cast<std::size_t>(j), held_parts[i], found, up,
                                 contact, tolerance, params_, gap)) {
          unsupported = "'" + name(i) + "' hangs on '" + name(j) +
                        "' in the example, but it rests free on none of the " +
                        std::to_string(found.size()) +
                        " parts of the new one like the one that held it";
          continue;
        }
        noteHung(i, j, "through the part that held it", "held part", gap);
      }
      // Each hung object hung by where the example's holder held it (hangOnHeldRegion).
      for (std::size_t i = 0; i < k && unsupported.empty() && params_.hang_starts > 0 &&
                              !params_.hang_through_held_part;
           ++i) {
        const int j = example_.objects[i].hangs_on;
        if (!held[i])
          continue;
        float gap = 0.f;
        if (!hangOnHeldRegion(placed, i, static_cast<std::size_t>(j), held[i], up, contact,
                              tolerance, params_, gap)) {
          unsupported = "'" + name(i) + "' hangs on '" + name(j) +
                        "' in the example, but nothing of the new one holds it there free of it";
          continue;
        }
        noteHung(i, j, "by where it was held", "held region", gap);
      }
      // The worst pair: its depth and share, and which pair.
      struct Worst {
        Penetration p; ///< of the worst pair
        std::size_t i = 0, j = 0;
        bool bad = false;
        Penetration largest; ///< the largest depth and share over all pairs
      };
      auto check = [&] {
        Worst worst;
        for (std::size_t i = 0; i < k; ++i)
          for (std::size_t j = 0; j < i; ++j) {
            Penetration p;
            const auto key = std::make_pair(scene.fits[j], scene.fits[i]);
            const auto cached = pair_penetration.find(key);
            if (!moved[i] && !moved[j] && cached != pair_penetration.end()) {
              p = cached->second;
            } else {
              p = mutualPenetration(placed[j].candidate->solid(params_), placed[j].placement,
                                    placed[i].candidate->solid(params_), placed[i].placement,
                                    contact, params_.threads);
              if (!moved[i] && !moved[j])
                pair_penetration.emplace(key, p);
            }
            const bool bad = p.depth > tolerance || p.fraction > params_.penetration_fraction;
            if ((bad && !worst.bad) || (bad == worst.bad && p.depth > worst.p.depth)) {
              worst.p = p;
              worst.i = j;
              worst.j = i;
              worst.bad = bad;
            }
            worst.largest.depth = std::max(worst.largest.depth, p.depth);
            worst.largest.fraction = std::max(worst.largest.fraction, p.fraction);
          }
        return worst;
      };
      Worst worst = check();
      // Slide the smaller of the deepest pair clear (not a support: what rests on it would
      // float): out of the contact band if a tried shift gets it there, else within the
      // tolerance when it is beyond it. An overlap the tolerance allows is still removed when a
      // shift can: the tolerance is for the fits' error, not a licence to overlap.
      for (int round = 0; params_.clear_penetrations && worst.p.depth > contact && round < 2;
           ++round) {
        const auto diagonal = [&](std::size_t i) {
          return placed[i].candidate->diagonal() * similarityScale(placed[i].placement);
        };
        std::size_t mover = diagonal(worst.i) <= diagonal(worst.j) ? worst.i : worst.j;
        const std::size_t other = mover == worst.i ? worst.j : worst.i;
        if (supports[mover])
          mover = other;
        if (supports[mover])
          break;
        const Eigen::Matrix4f before = placed[mover].placement;
        const float depth = worst.p.depth;
        if (!clearPenetration(placed, mover, depth, up, contact, contact, params_) &&
            !(worst.bad && clearPenetration(placed, mover, depth, up, contact, tolerance, params_)))
          break;
        moved[mover] = 1;
        char text[160];
        std::snprintf(
            text, sizeof text, "%s slid clear of %s: moved %.4g across up", name(mover).c_str(),
            name(mover == worst.i ? worst.j : worst.i).c_str(),
            (placed[mover].placement.topRightCorner<3, 1>() - before.topRightCorner<3, 1>())
                .norm());
        scene.adjustments.push_back(text);
        worst = check();
      }
      double error = 0.0, original = 0.0;
      for (std::size_t i = 0; i < k; ++i) {
        const ObjectFit& f = result.fits[scene.fits[i]];
        error += moved[i] ? distanceErrorAt(placed[i], params_) : f.distance_error;
        original += f.original_distance;
        scene.placements.push_back(placed[i].placement);
      }
      scene.score = original > 0.0 ? error / original : 0.0;
      scene.penetration_depth = worst.largest.depth;
      scene.penetration_fraction = worst.largest.fraction;
      if (!unsupported.empty()) {
        SynthesisRejection rejection;
        for (const std::size_t f : scene.fits)
          rejection.objects.push_back(describe(result.fits[f]));
        rejection.reason = unsupported;
        result.rejected.push_back(rejection);
      } else if (!worst.bad) {
        result.scenes.push_back(scene);
      } else {
        char text[240];
        std::snprintf(text, sizeof text,
                      "'%s' and '%s' penetrate: %.4g deep (tolerance %.4g), %.2f %% of the "
                      "samples of one inside the other (tolerance %.2f %%)",
                      name(worst.i).c_str(), name(worst.j).c_str(), worst.p.depth, tolerance,
                      100.f * worst.p.fraction, 100.f * params_.penetration_fraction);
        SynthesisRejection rejection;
        for (const std::size_t f : scene.fits)
          rejection.objects.push_back(describe(result.fits[f]));
        rejection.reason = text;
        result.rejected.push_back(rejection);
      }
      advance();
      // Next combination (odometer over the accepted fits).
      more = false;
      for (std::size_t i = 0; i < k && !more; ++i) {
        if (++choice[i] < accepted[i].size())
          more = true;
        else
          choice[i] = 0;
      }
    }
  }
  std::stable_sort(
      result.scenes.begin(), result.scenes.end(),
      [](const SynthesizedScene& a, const SynthesizedScene& b) { return a.score < b.score; });
  result.valid_combinations = result.scenes.size();
  // The final check (SynthesisParameters::final_penetration_samples): best first, every pair
  // again with denser samples, until top_k pass; those past them are not re-checked.
  if (params_.final_penetration_samples > 0) {
    std::vector<SynthesizedScene> kept;
    for (const SynthesizedScene& scene : result.scenes) {
      if (kept.size() >= params_.top_k)
        break;
      std::string failed;
      for (std::size_t i = 0; i < k && failed.empty(); ++i)
        for (std::size_t j = 0; j < i && failed.empty(); ++j) {
          const Penetration p = mutualPenetration(fit_candidate[scene.fits[j]]->denseSolid(params_),
                                                  scene.placements[j],
                                                  fit_candidate[scene.fits[i]]->denseSolid(params_),
                                                  scene.placements[i], contact, params_.threads);
          if (p.depth <= tolerance && p.fraction <= params_.penetration_fraction)
            continue;
          char text[240];
          std::snprintf(text, sizeof text,
                        "'%s' and '%s' penetrate at the final check (%zu samples an object): "
                        "%.4g deep (tolerance %.4g), %.2f %% inside (tolerance %.2f %%)",
                        name(j).c_str(), name(i).c_str(), params_.final_penetration_samples,
                        p.depth, tolerance, 100.f * p.fraction,
                        100.f * params_.penetration_fraction);
          failed = text;
        }
      if (failed.empty()) {
        kept.push_back(scene);
        continue;
      }
      SynthesisRejection rejection;
      for (const std::size_t f : scene.fits)
        rejection.objects.push_back(describe(result.fits[f]));
      rejection.reason = failed;
      result.rejected.push_back(rejection);
      --result.valid_combinations;
    }
    result.scenes = std::move(kept);
  }
  if (result.scenes.size() > params_.top_k)
    result.scenes.resize(params_.top_k);
  for (std::size_t r = 0; r < result.scenes.size(); ++r)
    result.scenes[r].rank = r + 1;
  result.total_ms = millisecondsSince(start);
  return result;
}

} // namespace ibs
} // namespace pcl
