#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/analysis/relation_experiment.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

/** Dense group numbers, in order of first appearance. */
std::vector<int> groupNumbers(const LabelledDescriptors& data) {
  std::map<std::string, int> number;
  std::vector<int> out;
  for (const auto& g : data.groups)
    out.push_back(number.emplace(g, static_cast<int>(number.size())).first->second);
  return out;
}

std::vector<RelationDescriptor> descriptorsAt(const LabelledDescriptors& d,
                                              const std::vector<std::size_t>& at) {
  std::vector<RelationDescriptor> out;
  for (std::size_t i : at)
    out.push_back(d.descriptors[i]);
  return out;
}

std::vector<int> labelsAt(const LabelledDescriptors& d, const std::vector<std::size_t>& at) {
  std::vector<int> out;
  for (std::size_t i : at)
    out.push_back(d.labels[i]);
  return out;
}

float quantile(std::vector<float> v, double q) {
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[k];
}

/** Where a group goes: a side, left out because its mesh files are on both sides, or left out
 * for another reason (the OOD split's size band). */
constexpr int kTrainSide = 0, kTestSide = 1, kMixed = 2, kLeftOut = 3;

void sortPair(int side, std::size_t pair, BenchmarkSplit& s) {
  if (side == kTrainSide)
    s.train.push_back(pair);
  else if (side == kTestSide)
    s.test.push_back(pair);
  else if (side == kMixed)
    ++s.mixed_left_out;
}

/** "household" of "household/mug". */
std::string folderOf(const std::string& file) {
  return file.substr(0, file.find('/'));
}

/** The real mesh files of every group, and all of them (sorted, so a seed deals the same). */
struct GroupMeshes {
  std::vector<std::set<std::string>> of_group;
  std::vector<std::string> files;
};

GroupMeshes groupMeshes(const LabelledDescriptors& data, const std::vector<int>& groups,
                        int n_groups) {
  GroupMeshes out;
  out.of_group.resize(n_groups);
  std::set<std::string> all;
  for (std::size_t i = 0; i < groups.size(); ++i)
    for (const auto& f : pairMeshFiles(data, i)) {
      out.of_group[groups[i]].insert(f);
      all.insert(f);
    }
  out.files.assign(all.begin(), all.end());
  return out;
}

/** Mesh files dealt to the two sides. */
struct MeshSides {
  std::set<std::string> train, test;
  /** The side holding every file of `files`, or kMixed. */
  int sideOf(const std::set<std::string>& files) const {
    bool in_train = false, in_test = false;
    for (const auto& f : files)
      (train.count(f) ? in_train : in_test) = true;
    return in_train && in_test ? kMixed : in_train ? kTrainSide : kTestSide;
  }
};

/** train_fraction of each folder's files to training (stratified by folder, seeded). */
MeshSides dealMeshes(const std::vector<std::string>& files, double train_fraction, unsigned seed) {
  std::map<std::string, int> folder_number;
  std::vector<int> folder;
  for (const auto& f : files)
    folder.push_back(
        folder_number.emplace(folderOf(f), static_cast<int>(folder_number.size())).first->second);
  std::vector<std::size_t> train, test;
  stratifiedSplit(folder, train_fraction, seed, train, test);
  MeshSides sides;
  for (std::size_t k : train)
    sides.train.insert(files[k]);
  for (std::size_t k : test)
    sides.test.insert(files[k]);
  return sides;
}

/** A classifier of `set` trained on the pairs `train` with group-wise folds. */
RelationClassifier::Ptr trainOn(const LabelledDescriptors& data, const std::vector<int>& groups,
                                const std::vector<std::size_t>& train, FeatureSet set,
                                const BenchmarkParameters& params, const char* what,
                                const BenchmarkTrainer& trainer, GridSearchResult& search) {
  auto c = std::make_shared<RelationClassifier>();
  c->setFeatureSet(set);
  c->setGridSearchParameters(params.grid);
  c->setClassNames(data.class_names);
  std::vector<int> train_groups;
  for (std::size_t i : train)
    train_groups.push_back(groups[i]);
  c->setFoldGroups(train_groups);
  const auto x = descriptorsAt(data, train);
  const auto y = labelsAt(data, train);
  const bool ok = trainer ? trainer(what, *c, x, y, search) : c->train(x, y, &search);
  if (!ok)
    throw std::runtime_error(std::string("training ") + toString(set) + " on the " + what +
                             " failed: " + c->getLastError());
  return c;
}

int majorityClass(const LabelledDescriptors& data, const std::vector<std::size_t>& train) {
  std::map<int, std::size_t> count;
  for (std::size_t i : train)
    ++count[data.labels[i]];
  int best = 0;
  std::size_t most = 0;
  for (const auto& [c, n] : count)
    if (n > most) {
      best = c;
      most = n;
    }
  return best;
}

/** The matrix over every class of the data set and the prediction of each pair of `at`. */
ConfusionMatrix scoreOn(const LabelledDescriptors& data, const std::vector<std::size_t>& at,
                        const std::function<int(std::size_t)>& predict,
                        std::vector<int>& predicted) {
  const std::set<int> ids(data.labels.begin(), data.labels.end());
  ConfusionMatrix m(std::vector<int>(ids.begin(), ids.end()));
  predicted.clear();
  for (std::size_t i : at) {
    predicted.push_back(predict(i));
    m.add(data.labels[i], predicted.back());
  }
  return m;
}

/** A row's test figures from its two models' predictions (split: plain and hard pairs; OOD). */
void scoreCell(const LabelledDescriptors& data, const std::vector<int>& groups,
               const BenchmarkResult& result, const std::function<int(std::size_t)>& split,
               const std::function<int(std::size_t)>& ood, BenchmarkCell& cell) {
  cell.plain = scoreOn(data, result.plain, split, cell.plain_predicted);
  cell.hard = scoreOn(data, result.hard, split, cell.hard_predicted);
  cell.ood = scoreOn(data, result.ood.test, ood, cell.ood_predicted);
  std::map<int, bool> group_right;
  for (std::size_t k = 0; k < result.hard.size(); ++k) {
    const std::size_t i = result.hard[k];
    const bool right = cell.hard_predicted[k] == data.labels[i];
    auto& kind = cell.hard_by_kind[data.hard[i]];
    kind.first += right;
    ++kind.second;
    auto [it, fresh] = group_right.emplace(groups[i], right);
    if (!fresh)
      it->second = it->second && right;
  }
  cell.hard_groups = group_right.size();
  for (const auto& [g, right] : group_right)
    cell.hard_groups_right += right;
}

} // namespace

std::vector<std::string> pairMeshFiles(const LabelledDescriptors& data, std::size_t pair) {
  std::vector<std::string> out;
  for (const auto* sources : {&data.sources_a, &data.sources_b})
    if (pair < sources->size() && !(*sources)[pair].empty() && (*sources)[pair] != "primitive")
      out.push_back((*sources)[pair]);
  return out;
}

BenchmarkSplit groupSplit(const LabelledDescriptors& data, double train_fraction, unsigned seed) {
  const std::vector<int> groups = groupNumbers(data);
  const int n_groups = groups.empty() ? 0 : *std::max_element(groups.begin(), groups.end()) + 1;
  const GroupMeshes meshes = groupMeshes(data, groups, n_groups);
  const MeshSides sides = dealMeshes(meshes.files, train_fraction, seed);
  // A group's stratum: its first pair's class, or for a hard group its kind (so each kind is
  // split 70/30 too).
  std::vector<int> stratum(n_groups, -1);
  std::map<std::string, int> kinds;
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (stratum[groups[i]] < 0)
      stratum[groups[i]] =
          data.hard[i].empty()
              ? data.labels[i]
              : 1000 + kinds.emplace(data.hard[i], static_cast<int>(kinds.size())).first->second;
  // Only the groups of procedural objects are dealt; the others follow their mesh files.
  std::vector<int> procedural_stratum;
  std::vector<int> procedural_group;
  for (int g = 0; g < n_groups; ++g)
    if (meshes.of_group[g].empty()) {
      procedural_stratum.push_back(stratum[g]);
      procedural_group.push_back(g);
    }
  std::vector<std::size_t> train_at, test_at;
  stratifiedSplit(procedural_stratum, train_fraction, seed, train_at, test_at);
  std::vector<int> side(n_groups, kMixed);
  for (std::size_t k : train_at)
    side[procedural_group[k]] = kTrainSide;
  for (std::size_t k : test_at)
    side[procedural_group[k]] = kTestSide;
  for (int g = 0; g < n_groups; ++g)
    if (!meshes.of_group[g].empty())
      side[g] = sides.sideOf(meshes.of_group[g]);
  BenchmarkSplit s;
  for (std::size_t i = 0; i < groups.size(); ++i)
    sortPair(side[groups[i]], i, s);
  s.train_meshes = sides.train.size();
  s.test_meshes = sides.test.size();
  return s;
}

BenchmarkSplit oodSplit(const LabelledDescriptors& data, const BenchmarkParameters& params,
                        float* size_train_max, float* size_test_min) {
  const float lo = quantile(data.sizes, params.ood_train_quantile);
  const float hi = quantile(data.sizes, params.ood_test_quantile);
  const std::set<std::string> held_out(params.ood_families.begin(), params.ood_families.end());
  const std::vector<int> groups = groupNumbers(data);
  const int n_groups = groups.empty() ? 0 : *std::max_element(groups.begin(), groups.end()) + 1;
  const GroupMeshes meshes = groupMeshes(data, groups, n_groups);
  // Every mesh file of a held-out family is a test file; the others are dealt.
  std::vector<std::string> other_files;
  std::set<std::string> held_out_files;
  for (const auto& f : meshes.files) {
    if (held_out.count(folderOf(f)))
      held_out_files.insert(f);
    else
      other_files.push_back(f);
  }
  MeshSides sides = dealMeshes(other_files, params.train_fraction, params.grid.seed);
  sides.test.insert(held_out_files.begin(), held_out_files.end());
  // Per group: whether an object of any pair is of a held-out family, and its largest pair.
  std::vector<bool> family_out(n_groups, false);
  std::vector<float> size(n_groups, 0.f);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const int g = groups[i];
    size[g] = std::max(size[g], data.sizes[i]);
    bool out = held_out.count(data.families[i]) > 0;
    for (const auto& f : pairMeshFiles(data, i))
      out = out || held_out.count(folderOf(f)) > 0;
    family_out[g] = family_out[g] || out;
  }
  BenchmarkSplit s;
  std::vector<int> side(n_groups, kLeftOut);
  for (int g = 0; g < n_groups; ++g) {
    const int wanted = family_out[g] || size[g] > hi ? kTestSide
                       : size[g] <= lo               ? kTrainSide
                                                     : kLeftOut;
    const int mesh_side = meshes.of_group[g].empty() ? wanted : sides.sideOf(meshes.of_group[g]);
    side[g] = wanted == kLeftOut ? kLeftOut : mesh_side == wanted ? wanted : kMixed;
  }
  for (std::size_t i = 0; i < groups.size(); ++i)
    sortPair(side[groups[i]], i, s);
  s.train_meshes = sides.train.size();
  s.test_meshes = sides.test.size();
  if (size_train_max)
    *size_train_max = lo;
  if (size_test_min)
    *size_test_min = hi;
  return s;
}

BenchmarkResult runRelationBenchmark(const LabelledDescriptors& data,
                                     const BenchmarkParameters& params,
                                     const BenchmarkTrainer& trainer) {
  if (data.groups.size() != data.labels.size() ||
      std::all_of(data.sizes.begin(), data.sizes.end(), [](float s) { return s <= 0.f; }))
    throw std::runtime_error("the data set records no groups and sizes (generate it with "
                             "'pcl_ibs dataset pairs --generator honest')");
  const std::vector<int> groups = groupNumbers(data);
  BenchmarkResult result;
  result.split = groupSplit(data, params.train_fraction, params.grid.seed);
  result.ood = oodSplit(data, params, &result.ood_size_train_max, &result.ood_size_test_min);
  if (result.split.train.empty() || result.split.test.empty() || result.ood.train.empty() ||
      result.ood.test.empty())
    throw std::runtime_error("a side of the group split or the out-of-distribution split is "
                             "empty: the data set is too small");
  for (std::size_t i : result.split.test)
    (data.hard[i].empty() ? result.plain : result.hard).push_back(i);
  result.plain_test = result.plain.size();
  result.hard_test = result.hard.size();

  for (const FeatureSet set : params.sets) {
    BenchmarkCell cell;
    cell.set = set;
    const auto split_model =
        trainOn(data, groups, result.split.train, set, params, "group split", trainer, cell.search);
    const auto ood_model =
        trainOn(data, groups, result.ood.train, set, params, "OOD split", trainer, cell.ood_search);
    scoreCell(
        data, groups, result,
        [&](std::size_t i) { return split_model->predict(data.descriptors[i]).class_id; },
        [&](std::size_t i) { return ood_model->predict(data.descriptors[i]).class_id; }, cell);
    result.cells.push_back(std::move(cell));
  }
  // The floor every row must clear: each split's most frequent training class, always.
  const int split_majority = majorityClass(data, result.split.train);
  const int ood_majority = majorityClass(data, result.ood.train);
  scoreCell(
      data, groups, result, [&](std::size_t) { return split_majority; },
      [&](std::size_t) { return ood_majority; }, result.majority);
  return result;
}

} // namespace ibs
} // namespace pcl
