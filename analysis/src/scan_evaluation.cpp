#include <pcl/ibs/analysis/scan_evaluation.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

const char* const kModel = "model";
const char* const kModelGateOnly = "model, contact gate only";
const char* const kModelUnchained = "model, unchained gate";
const char* const kModelHidden = "model, hidden contact";
const char* const kModelAlone = "model, pairs alone";
const char* const kHeight = "height rule";
const char* const kTable = "all on the table";

MetricSummary summarize(const std::vector<RelationCounts>& units,
                        const ScanEvaluationParameters& params) {
  MetricSummary s;
  for (const RelationCounts& u : units)
    s.counts += u;
  const RelationMetric metrics[] = {RelationMetric::Precision, RelationMetric::Recall,
                                    RelationMetric::F1};
  for (std::size_t m = 0; m < 3; ++m)
    s.intervals[m] =
        bootstrapInterval(units, metrics[m], params.bootstrap_resamples, params.bootstrap_seed);
  return s;
}

PairLabels withoutPairs(PairLabels labels, const std::set<DirectedPair>& pairs) {
  for (const DirectedPair& p : pairs)
    labels.erase(p);
  return labels;
}

/** [X, Y] of a labels file: two different unsigned labels. */
DirectedPair labelPair(const nlohmann::json& pair, const std::string& scan,
                       const std::string& list) {
  if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_unsigned() ||
      !pair[1].is_number_unsigned() || pair[0] == pair[1])
    throw std::runtime_error("support labels: scan '" + scan + "': each \"" + list +
                             "\" entry must be two different labels");
  return {pair[0].get<std::uint32_t>(), pair[1].get<std::uint32_t>()};
}

} // namespace

const std::vector<std::string>& scanMethods() {
  static const std::vector<std::string> methods = {
      kModel, kModelGateOnly, kModelUnchained, kModelHidden, kModelAlone, kHeight, kTable};
  return methods;
}

ScanEvaluation evaluateScan(const std::string& scan, const SceneRelations& relations,
                            const RelationClassifier& model, const SupportLabels& truth,
                            const ScanEvaluationParameters& params, const ScanView* view) {
  if (!relations.ibs.surface)
    throw std::runtime_error("scan evaluation: the relations of '" + scan + "' hold no IBS");
  const SupportClassNames& names = params.names;
  ScanEvaluation e;
  e.scan = scan;
  e.objects = relations.scene.objects.size();
  e.truth = truth;
  PairLabels alone;
  for (const SceneRelation& r : relations.relations) {
    e.candidates.push_back({r.reference, r.other});
    if (!r.described() || r.prediction.class_id == 0)
      continue;
    const std::string name = model.className(r.prediction.class_id);
    alone[{r.reference, r.other}] = name;
    if (name == params.names.interlocked &&
        (r.reference == params.table || r.other == params.table))
      ++e.table_interlocked;
  }
  const auto samples = relations.ibs.surface->getSamples();
  SceneInteractions contacts = measureInteractions(
      std::make_shared<const IBSMesh>(relations.ibs.surface->getIBS()), samples, params.contact);
  if (params.table_plane_contact)
    e.plane_contacts =
        addPlaneContacts(contacts, *samples, params.table, relations.scene.up, params.contact);
  // The hidden contact's row reads the same claims with the hidden contacts added; when
  // hidden_table_contact is set, every model row does.
  SceneInteractions with_hidden = contacts;
  std::size_t hidden = 0;
  if (view && view->seen)
    hidden =
        addHiddenPlaneContacts(with_hidden, *samples, *view->seen, params.table, relations.scene.up,
                               view->camera, params.contact, params.hidden);
  e.hidden_contacts = hidden;
  if (params.hidden_table_contact)
    contacts = with_hidden;
  PairLabels claimed = alone;
  if (params.table_rest_claims)
    e.table_rests = claimPlaneRests(claimed, *samples, contacts, params.table, relations.scene.up,
                                    params.contact, names);
  PairLabels gated = claimed, unchained = claimed, hidden_row = claimed;
  e.gated = gateSupportByContact(gated, contacts, names, params.gate);
  gateSupportByContact(unchained, contacts, names, SupportGate::TouchingOrUnchained);
  gateSupportByContact(hidden_row, with_hidden, names, params.gate);
  e.claims[kModelGateOnly] = gated;
  // After the gate, so a pair that does not touch keeps the gate's loosely_above: only touching
  // claims are left for the level rule to read as side by side.
  if (params.level_rule) {
    e.levelled = gateSupportByLevel(gated, *samples, contacts, params.table, relations.scene.up,
                                    params.contact, names);
    gateSupportByLevel(unchained, *samples, contacts, params.table, relations.scene.up,
                       params.contact, names);
    gateSupportByLevel(hidden_row, *samples, with_hidden, params.table, relations.scene.up,
                       params.contact, names);
  }
  e.claims[kModel] = gated;
  e.claims[kModelUnchained] = unchained;
  e.claims[kModelHidden] = hidden_row;
  for (const auto& [pair, name] : hidden_row) {
    const auto shipped = gated.find(pair);
    if (shipped == gated.end() || shipped->second != name)
      e.hidden_changes.push_back({pair, shipped == gated.end() ? "" : shipped->second, name});
  }
  e.claims[kModelAlone] = alone;
  e.claims[kHeight] = heightRuleClaims(relations.scene, relations.scene.up, e.candidates, names);
  e.claims[kTable] = everythingOnTableClaims(params.table, e.candidates, names);
  const std::vector<std::string> classes = {names.on_top_of, names.supports};
  for (const auto& [method, claims] : e.claims)
    e.scores[method] = scoreRelations(withoutPairs(truth.relations, truth.uncertain),
                                      withoutPairs(claims, truth.uncertain), classes);
  return e;
}

std::vector<MethodSummary> summarizeScans(const std::vector<ScanEvaluation>& scans,
                                          const ScanEvaluationParameters& params) {
  if (scans.empty())
    throw std::runtime_error("scan evaluation: no scan to summarise");
  std::vector<MethodSummary> out;
  for (const std::string& method : scanMethods()) {
    MethodSummary m;
    m.method = method;
    std::map<std::string, std::vector<RelationCounts>> per_class;
    std::vector<RelationCounts> overall;
    for (const ScanEvaluation& e : scans) {
      const RelationScore& score = e.scores.at(method);
      for (const auto& [name, counts] : score.per_class)
        per_class[name].push_back(counts);
      overall.push_back(score.overall);
    }
    for (const auto& [name, units] : per_class)
      m.per_class[name] = summarize(units, params);
    m.overall = summarize(overall, params);
    out.push_back(m);
  }
  return out;
}

std::map<std::string, SupportLabels> readSupportLabels(const std::string& path,
                                                       const SupportClassNames& names) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("support labels: cannot read '" + path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("support labels: '" + path + "' is not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("scans") || !j["scans"].is_object())
    throw std::runtime_error("support labels: '" + path + "' has no object \"scans\"");
  std::map<std::string, SupportLabels> out;
  for (const auto& [scan, entry] : j["scans"].items()) {
    if (!entry.is_object() || !entry.contains("rests_on") || !entry["rests_on"].is_array())
      throw std::runtime_error("support labels: scan '" + scan + "' has no array \"rests_on\"");
    if (entry.contains("uncertain") && !entry["uncertain"].is_array())
      throw std::runtime_error("support labels: scan '" + scan +
                               "': \"uncertain\" must be an array");
    SupportLabels& labels = out[scan];
    for (const auto& pair : entry["rests_on"]) {
      const auto [x, y] = labelPair(pair, scan, "rests_on");
      labels.relations[{x, y}] = names.on_top_of;
      labels.relations[{y, x}] = names.supports;
    }
    for (const auto& pair : entry.value("uncertain", nlohmann::json::array())) {
      const auto [x, y] = labelPair(pair, scan, "uncertain");
      labels.uncertain.insert({x, y});
      labels.uncertain.insert({y, x});
    }
  }
  return out;
}

} // namespace ibs
} // namespace pcl
