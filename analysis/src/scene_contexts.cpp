#include <pcl/ibs/analysis/community_relations.h>
#include <pcl/ibs/analysis/scene_contexts.h>
#include <pcl/ibs/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace pcl {
namespace ibs {

CommunityChain communityChain(const Hierarchy& h, std::uint32_t label) {
  CommunityChain chain;
  chain.communities.push_back({label});
  for (std::size_t level = 1; level < h.levels.size(); ++level) {
    const std::size_t x = h.nodeOf(level, label);
    if (x >= h.levels[level].size())
      throw std::runtime_error("hierarchy has no object " + std::to_string(label));
    const HierarchyNode& node = h.levels[level][x];
    if (node.members.size() <= chain.communities.back().size())
      continue; // carried up unchanged
    std::vector<std::vector<std::uint32_t>> siblings;
    for (const auto c : node.children) {
      const auto& child = h.levels[level - 1][c].members;
      if (!std::binary_search(child.begin(), child.end(), label))
        siblings.push_back(child);
    }
    chain.siblings.push_back(std::move(siblings));
    chain.communities.push_back(node.members);
  }
  return chain;
}

namespace {

/** W(IBS(from, to)) / W(IBS(from, everything else)); 0 when `from` carries no weight. */
double relationShare(const SceneInteractions& in, const std::vector<std::uint32_t>& from,
                     const std::vector<std::uint32_t>& to) {
  double between = 0.0, outside = 0.0;
  for (const auto a : from) {
    const std::size_t i = in.indexOf(a);
    if (i == in.size())
      continue;
    for (std::size_t j = 0; j < in.size(); ++j) {
      const std::uint32_t b = in.labels[j];
      if (std::find(from.begin(), from.end(), b) != from.end())
        continue;
      outside += in.weight(i, j);
      if (std::find(to.begin(), to.end(), b) != to.end())
        between += in.weight(i, j);
    }
  }
  return outside > 0.0 ? between / outside : 0.0;
}

/** Every other object of the scene as a one-object community, in scene order: the candidates
 * of LocalProfile::Neighbours (the sliver test and shared IBS then pick the neighbours). */
std::vector<std::vector<std::uint32_t>> neighboursOf(const Scene& scene, std::uint32_t label) {
  std::vector<std::vector<std::uint32_t>> out;
  for (const auto& other : scene.objects)
    if (other.label != label)
      out.push_back({other.label});
  return out;
}

} // namespace

const char* toString(LocalProfile profile) {
  return profile == LocalProfile::Siblings ? "siblings" : "neighbours";
}

bool parseLocalProfile(const std::string& text, LocalProfile& profile) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto p : {LocalProfile::Siblings, LocalProfile::Neighbours})
    if (lower == toString(p)) {
      profile = p;
      return true;
    }
  return false;
}

SceneContexts describeContexts(const Scene& scene, const SceneHierarchyResult& result,
                               const std::string& name, const SceneContextParameters& params,
                               const ProgressCallback& progress) {
  if (!result.ibs.surface)
    throw std::runtime_error("scene contexts: the hierarchy carries no IBS");
  return describeContexts(scene, result.ibs.surface->getIBS(), *result.ibs.surface->getSamples(),
                          result.interactions, result.hierarchy, name, params, progress);
}

SceneContexts describeContexts(const Scene& scene, const IBSMesh& ibs,
                               const pcl::PointCloud<pcl::PointXYZL>& samples,
                               const SceneInteractions& interactions, const Hierarchy& hierarchy,
                               const std::string& name, const SceneContextParameters& params,
                               const ProgressCallback& progress) {
  SceneContexts out;
  out.name = name;
  out.hierarchy = hierarchy;

  // The relations every profile needs, each once.
  using Key = std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>>;
  std::map<Key, std::size_t> index;
  std::vector<Key> wanted;
  std::vector<std::vector<std::vector<std::size_t>>> profiles; // per object: per depth: wanted
  for (const auto& object : scene.objects) {
    CommunityChain chain = communityChain(hierarchy, object.label);
    if (params.local_profile == LocalProfile::Neighbours && !chain.siblings.empty())
      chain.siblings.front() = neighboursOf(scene, object.label);
    const std::size_t depths = std::min(params.max_depth, chain.siblings.size());
    profiles.emplace_back(depths);
    for (std::size_t k = 0; k < depths; ++k)
      for (const auto& sibling : chain.siblings[k]) {
        Key key{chain.communities[k], sibling};
        auto it = index.find(key);
        if (it == index.end()) {
          const double share = std::max(
              relationShare(interactions, key.first, key.second),
              params.share_either_side ? relationShare(interactions, key.second, key.first) : 0.0);
          if (share < params.min_relation_share || !shareIBS(ibs, key.first, key.second))
            continue;
          it = index.emplace(key, wanted.size()).first;
          wanted.push_back(key);
        }
        profiles.back()[k].push_back(it->second);
      }
  }

  RelationParameters relation = params.hierarchy.description.relation;
  relation.shape_threads = 1; // the relations themselves run in parallel
  std::vector<RelationDescriptor> described(wanted.size());
  std::vector<char> ok(wanted.size(), 0);
  std::mutex progress_mutex;
  std::size_t done = 0;
  const Eigen::Vector3f up = scene.up.normalized();
  parallelFor(wanted.size(), params.threads, [&](std::size_t r) {
    try {
      described[r] =
          describeCommunities(ibs, samples, wanted[r].first, wanted[r].second, up, relation);
      ok[r] = 1;
    } catch (const std::runtime_error&) {
      ok[r] = 0; // too little importance on this IBS subset: left out, counted
    }
    std::lock_guard<std::mutex> lock(progress_mutex);
    if (progress)
      progress(++done, wanted.size());
  });

  std::vector<std::size_t> kept(wanted.size(), 0);
  for (std::size_t r = 0; r < wanted.size(); ++r) {
    if (!ok[r]) {
      ++out.undescribed;
      continue;
    }
    kept[r] = out.relations.size();
    out.relations.push_back({wanted[r].first, wanted[r].second, std::move(described[r])});
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    ObjectContext context;
    context.label = scene.objects[i].label;
    context.name = scene.objects[i].name;
    for (const auto& depth : profiles[i]) {
      context.profile.emplace_back();
      for (const auto r : depth)
        if (ok[r])
          context.profile.back().push_back(kept[r]);
    }
    out.objects.push_back(std::move(context));
  }
  return out;
}

SceneContexts describeContexts(const Scene& scene, const SceneContextParameters& params,
                               const ProgressCallback& progress) {
  SceneHierarchy builder;
  builder.setParameters(params.hierarchy);
  const SceneHierarchyResult result = builder.compute(scene);
  return describeContexts(scene, result, std::filesystem::path(scene.source).stem().string(),
                          params, progress);
}

} // namespace ibs
} // namespace pcl
