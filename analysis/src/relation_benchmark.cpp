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

} // namespace

BenchmarkSplit groupSplit(const LabelledDescriptors& data, double train_fraction, unsigned seed) {
  const std::vector<int> groups = groupNumbers(data);
  const int n_groups = groups.empty() ? 0 : *std::max_element(groups.begin(), groups.end()) + 1;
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
  std::vector<std::size_t> train_groups, test_groups;
  stratifiedSplit(stratum, train_fraction, seed, train_groups, test_groups);
  std::vector<bool> in_train(n_groups, false);
  for (std::size_t g : train_groups)
    in_train[g] = true;
  BenchmarkSplit s;
  for (std::size_t i = 0; i < groups.size(); ++i)
    (in_train[groups[i]] ? s.train : s.test).push_back(i);
  return s;
}

BenchmarkSplit oodSplit(const LabelledDescriptors& data, const BenchmarkParameters& params,
                        float* size_train_max, float* size_test_min) {
  const float lo = quantile(data.sizes, params.ood_train_quantile);
  const float hi = quantile(data.sizes, params.ood_test_quantile);
  const std::set<std::string> test_families(params.ood_families.begin(), params.ood_families.end());
  // Decided per group (its first pair), so a group is never split.
  const std::vector<int> groups = groupNumbers(data);
  std::map<int, int> side; // 0 train, 1 test, 2 left out
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (!side.count(groups[i])) {
      const bool other_family = test_families.count(data.families[i]) > 0;
      side[groups[i]] = other_family || data.sizes[i] > hi ? 1 : data.sizes[i] <= lo ? 0 : 2;
    }
  BenchmarkSplit s;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const int where = side[groups[i]];
    if (where == 0)
      s.train.push_back(i);
    else if (where == 1)
      s.test.push_back(i);
  }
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
  std::vector<std::size_t> plain, hard;
  for (std::size_t i : result.split.test)
    (data.hard[i].empty() ? plain : hard).push_back(i);
  result.plain_test = plain.size();
  result.hard_test = hard.size();

  for (const FeatureSet set : params.sets) {
    BenchmarkCell cell;
    cell.set = set;
    const auto split_model =
        trainOn(data, groups, result.split.train, set, params, "group split", trainer, cell.search);
    cell.plain =
        evaluateClassifier(*split_model, descriptorsAt(data, plain), labelsAt(data, plain));
    cell.hard = evaluateClassifier(*split_model, descriptorsAt(data, hard), labelsAt(data, hard));
    std::map<int, bool> group_right;
    for (std::size_t i : hard) {
      const bool right = split_model->predict(data.descriptors[i]).class_id == data.labels[i];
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
    const auto ood_model =
        trainOn(data, groups, result.ood.train, set, params, "OOD split", trainer, cell.ood_search);
    cell.ood = evaluateClassifier(*ood_model, descriptorsAt(data, result.ood.test),
                                  labelsAt(data, result.ood.test));
    result.cells.push_back(std::move(cell));
  }
  return result;
}

} // namespace ibs
} // namespace pcl
