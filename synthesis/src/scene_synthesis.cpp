#include <pcl/ibs/scene_io.h>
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
  for (std::size_t i = 0; i < example_.objects.size(); ++i)
    for (const auto& candidate : candidates_[i]) {
      result.fits.push_back(fit(example_.objects[i].name, *candidate));
      const ObjectFit& f = result.fits.back();
      if (f.accepted) {
        accepted[i].push_back(result.fits.size() - 1);
        accepted_candidate[i].push_back(candidate.get());
      } else {
        result.rejected.push_back({{describe(f)}, f.reason});
      }
      advance();
    }

  // Combinations: one accepted fit per object, every pair checked for penetration (each pair of
  // fits once, however many combinations share it).
  const float tolerance = params_.penetration_tolerance * example_.diagonal;
  const float contact = params_.contact_band * example_.diagonal;
  std::map<std::pair<std::size_t, std::size_t>, Penetration> pair_penetration;
  const std::size_t k = example_.objects.size();
  std::vector<std::size_t> choice(k, 0);
  // Placements of the current combination (moved onto their supports), and which moved.
  std::vector<Eigen::Matrix4f> placed(k);
  std::vector<char> moved(k, 0);
  auto solidOf = [&](std::size_t i) -> const CandidateSolid& {
    return accepted_candidate[i][choice[i]]->solid(params_);
  };
  auto penetrationOfPair = [&](std::size_t oi, std::size_t oj) {
    if (moved[oi] || moved[oj]) // this combination's own placements: not shared
      return mutualPenetration(solidOf(oi), placed[oi], solidOf(oj), placed[oj], contact,
                               params_.threads);
    const std::size_t fa = accepted[oi][choice[oi]], fb = accepted[oj][choice[oj]];
    const auto key = std::make_pair(fa, fb);
    auto it = pair_penetration.find(key);
    if (it == pair_penetration.end())
      it = pair_penetration
               .emplace(key, mutualPenetration(solidOf(oi), placed[oi], solidOf(oj), placed[oj],
                                               contact, params_.threads))
               .first;
    return it->second;
  };
  // Supports before what rests on them: the example's objects from the lowest up.
  const Eigen::Vector3f up = example_.scene.up.normalized();
  std::vector<std::size_t> bottom_up(k);
  for (std::size_t i = 0; i < k; ++i)
    bottom_up[i] = i;
  std::stable_sort(bottom_up.begin(), bottom_up.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    return lowestSample(example_.objects[a].samples, identity, up) <
           lowestSample(example_.objects[b].samples, identity, up);
  });
  // Each object that rests on another in the example put on its support's replacement; the
  // reason when there is nothing of the support under it.
  auto restOnSupports = [&]() -> std::string {
    for (const std::size_t i : bottom_up) {
      const int j = example_.objects[i].rests_on;
      if (!params_.rest_on_support || j < 0)
        continue;
      const auto& object = solidOf(i).samples;
      const float under = supportHeightUnder(object, placed[i], solidOf(j).samples, placed[j], up,
                                             params_.footprint_cell);
      if (!std::isfinite(under))
        return "'" + example_.objects[i].name + "' rests on '" + example_.objects[j].name +
               "' in the example, but nothing of it is under it";
      const float shift = under - lowestSample(object, placed[i], up);
      placed[i].topRightCorner<3, 1>() += shift * up;
      moved[i] = shift != 0.f;
    }
    return "";
  };
  std::size_t accepted_combinations = 1;
  for (const auto& a : accepted)
    accepted_combinations *= a.size();
  work += accepted_combinations;
  if (accepted_combinations > 0) {
    for (bool more = true; more;) {
      SynthesizedScene scene;
      double error = 0.0, original = 0.0;
      for (std::size_t i = 0; i < k; ++i) {
        placed[i] = result.fits[accepted[i][choice[i]]].placement;
        moved[i] = 0;
      }
      std::string penetrating = restOnSupports();
      for (std::size_t i = 0; i < k; ++i) {
        const ObjectFit& f = result.fits[accepted[i][choice[i]]];
        scene.fits.push_back(accepted[i][choice[i]]);
        scene.tilt_degrees = std::max(scene.tilt_degrees, f.tilt_degrees);
        error += f.distance_error;
        original += f.original_distance;
        for (std::size_t j = 0; j < i && penetrating.empty(); ++j) {
          const Penetration p = penetrationOfPair(j, i);
          scene.penetration_depth = std::max(scene.penetration_depth, p.depth);
          scene.penetration_fraction = std::max(scene.penetration_fraction, p.fraction);
          if ((p.depth > tolerance || p.fraction > params_.penetration_fraction) &&
              penetrating.empty()) {
            char text[240];
            std::snprintf(text, sizeof text,
                          "'%s' and '%s' penetrate: %.4g deep (tolerance %.4g), %.2f %% of the "
                          "samples of one inside the other (tolerance %.2f %%)",
                          result.fits[accepted[j][choice[j]]].object.c_str(), f.object.c_str(),
                          p.depth, tolerance, 100.f * p.fraction,
                          100.f * params_.penetration_fraction);
            penetrating = text;
          }
        }
      }
      scene.placements = placed;
      scene.score = original > 0.0 ? error / original : 0.0;
      if (penetrating.empty()) {
        result.scenes.push_back(scene);
      } else {
        SynthesisRejection rejection;
        for (const std::size_t f : scene.fits)
          rejection.objects.push_back(describe(result.fits[f]));
        rejection.reason = penetrating;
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
  if (result.scenes.size() > params_.top_k)
    result.scenes.resize(params_.top_k);
  for (std::size_t r = 0; r < result.scenes.size(); ++r)
    result.scenes[r].rank = r + 1;
  result.total_ms = millisecondsSince(start);
  return result;
}

} // namespace ibs
} // namespace pcl
