#include <pcl/ibs/analysis/distributed_index.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pcl {
namespace ibs {
namespace {

/** (name, hash) lines of the scenes indexed with these parameters, as rank 0 tells the others
 * (a scene indexed with other parameters is recomputed, as SceneIndex::contains says). */
std::string indexedText(const SceneIndex& index, const std::string& parameters) {
  std::string text;
  for (const auto& s : index.list())
    if (s.parameters == parameters)
      text += s.name + '\n' + hashToHex(s.hash) + '\n';
  return text;
}

std::set<std::pair<std::string, std::uint64_t>> parseIndexed(const std::string& text) {
  std::set<std::pair<std::string, std::uint64_t>> out;
  std::istringstream in(text);
  for (std::string name, hex; std::getline(in, name) && std::getline(in, hex);)
    out.insert({name, std::strtoull(hex.c_str(), nullptr, 16)});
  return out;
}

} // namespace

IndexRun indexScenesDistributed(const IndexMessaging& world, const std::string& db,
                                const std::vector<std::string>& paths,
                                const IndexParameters& params,
                                const RankedOutcomeCallback& on_scene) {
  const std::string parameters = parametersJson(params);
  std::unique_ptr<SceneIndex> index;
  std::string opening; // rank 0 -> all: "1" + indexed scenes, or "0" + why DB cannot be used
  if (world.rank() == 0) {
    try {
      index = std::make_unique<SceneIndex>(db, SceneIndex::Mode::Create);
      opening = "1" + indexedText(*index, parameters);
    } catch (const std::exception& e) {
      opening = std::string("0") + e.what();
    }
  }
  world.broadcast(opening);
  if (opening[0] != '1')
    throw std::runtime_error(opening.substr(1));
  const auto indexed_set = parseIndexed(opening.substr(1));
  const IndexedPredicate indexed = [&indexed_set](const std::string& name, std::uint64_t hash) {
    return indexed_set.count({name, hash}) > 0;
  };
  const std::vector<std::string> duplicates = duplicateNames(paths);
  auto prepare = [&](std::size_t i) {
    return duplicates[i].empty() ? prepareScene(paths[i], params, indexed)
                                 : rejectedScene(paths[i], duplicates[i]);
  };
  const auto size = static_cast<std::size_t>(world.size());
  const auto rank = static_cast<std::size_t>(world.rank());
  if (rank != 0) {
    for (std::size_t i = rank; i < paths.size(); i += size)
      world.send(0, std::to_string(i) + '\n' + encodePrepared(prepare(i)));
    return {};
  }

  std::vector<IndexOutcome> outcomes(paths.size());
  std::size_t expected = 0;
  for (std::size_t i = 0; i < paths.size(); ++i)
    expected += i % size != 0;
  auto commit = [&](const PreparedScene& p, std::size_t i, int by) {
    outcomes[i] = commitPrepared(*index, p, parameters);
    if (on_scene)
      on_scene(outcomes[i], by);
  };
  auto receive = [&](bool wait) {
    std::string bytes;
    int from = 0;
    if (!world.receive(bytes, from, wait))
      return false;
    const std::size_t newline = bytes.find('\n'); // "<scene position>\n<prepared scene>"
    const std::size_t i = std::strtoull(bytes.c_str(), nullptr, 10);
    if (newline == std::string::npos || i >= paths.size() || i % size != std::size_t(from))
      throw std::runtime_error("rank " + std::to_string(from) + " sent a malformed message");
    commit(decodePrepared(bytes.substr(newline + 1)), i, from);
    --expected;
    return true;
  };
  for (std::size_t i = 0; i < paths.size(); i += size) {
    commit(prepare(i), i, 0);
    while (expected > 0 && receive(false)) {
    }
  }
  while (expected > 0)
    receive(true);
  IndexRun run;
  for (auto& o : outcomes)
    record(run, std::move(o));
  return run;
}

} // namespace ibs
} // namespace pcl
