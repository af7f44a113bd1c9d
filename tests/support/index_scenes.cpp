#include "index_scenes.h"

#include <cstring>
#include <fstream>
#include <sstream>

namespace pcl_ibs_test {

namespace {

struct Box {
  const char* name;
  float lo[3], hi[3];
};

/** An axis-aligned box as OBJ text: 8 vertices, 6 outward quads. */
std::string boxObj(const Box& b) {
  std::ostringstream out;
  for (int k = 0; k < 8; ++k)
    out << "v " << (k & 1 ? b.hi[0] : b.lo[0]) << " " << (k & 2 ? b.hi[1] : b.lo[1]) << " "
        << (k & 4 ? b.hi[2] : b.lo[2]) << "\n";
  out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return out.str();
}

} // namespace

std::string writeBoxScene(const std::filesystem::path& dir, const std::string& name, int variant) {
  const float s = 1.f + 0.1f * static_cast<float>(variant % 5); // box sizes vary
  const float h = 0.75f;                                        // table top
  std::vector<Box> boxes = {
      {"table", {0.f, 0.f, 0.70f}, {1.2f, 0.8f, h}},
      {"box_a", {0.3f, 0.3f, h + 0.001f}, {0.3f + 0.25f * s, 0.55f, h + 0.001f + 0.15f * s}},
      {"box_b",
       {0.32f, 0.32f, h + 0.002f + 0.15f * s},
       {0.30f + 0.2f * s, 0.5f, h + 0.002f + 0.25f * s}}};
  if (variant % 2 == 1)
    boxes.push_back({"box_c", {0.9f, 0.2f, h + 0.001f}, {1.1f, 0.4f, h + 0.001f + 0.1f * s}});
  std::ostringstream json;
  json << "{\"up\": [0, 0, 1], \"objects\": [";
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const std::string mesh = name + "_" + boxes[k].name + ".obj";
    std::ofstream(dir / mesh) << boxObj(boxes[k]);
    json << (k ? ", " : "") << "{\"name\": \"" << boxes[k].name << "\", \"mesh\": \"" << mesh
         << "\"}";
  }
  json << "]}\n";
  const std::filesystem::path path = dir / (name + ".json");
  std::ofstream(path) << json.str();
  return path.string();
}

pcl::ibs::SceneContextParameters quickContextParameters(std::size_t samples) {
  pcl::ibs::SceneContextParameters p;
  p.hierarchy.description.sampling.samples_per_object = samples;
  p.hierarchy.description.ibs.max_refinement_rounds = 1;
  p.threads = 1;
  return p;
}

namespace {

bool sameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

} // namespace

::testing::AssertionResult sameContexts(const pcl::ibs::SceneContexts& a,
                                        const pcl::ibs::SceneContexts& b) {
  auto differ = [&](const std::string& what) {
    return ::testing::AssertionFailure() << "scene '" << a.name << "': " << what << " differs";
  };
  if (a.name != b.name)
    return differ("name ('" + b.name + "')");
  if (a.undescribed != b.undescribed)
    return differ("undescribed");
  if (a.hierarchy.levels.size() != b.hierarchy.levels.size())
    return differ("number of levels");
  for (std::size_t l = 0; l < a.hierarchy.levels.size(); ++l) {
    const auto &la = a.hierarchy.levels[l], &lb = b.hierarchy.levels[l];
    if (la.size() != lb.size())
      return differ("level " + std::to_string(l) + " size");
    for (std::size_t n = 0; n < la.size(); ++n) {
      const std::string where = "level " + std::to_string(l) + " node " + std::to_string(n);
      if (la[n].members != lb[n].members)
        return differ(where + " members");
      if (la[n].children != lb[n].children)
        return differ(where + " children");
      if (std::memcmp(&la[n].closeness, &lb[n].closeness, sizeof(double)) != 0)
        return differ(where + " closeness");
      if (la[n].forced != lb[n].forced)
        return differ(where + " forced");
    }
  }
  if (a.relations.size() != b.relations.size())
    return differ("number of relations");
  for (std::size_t r = 0; r < a.relations.size(); ++r) {
    const auto &ra = a.relations[r], &rb = b.relations[r];
    const std::string where = "relation " + std::to_string(r);
    if (ra.from != rb.from || ra.to != rb.to)
      return differ(where + " communities");
    const auto &da = ra.descriptor, &db = rb.descriptor;
    if (da.reference != db.reference || da.other != db.other)
      return differ(where + " labels");
    if (!sameFloats(da.shape, db.shape) || !sameFloats(da.direction, db.direction) ||
        !sameFloats(da.distance, db.distance) || !sameFloats(da.betti, db.betti) ||
        !sameFloats(da.dis, db.dis) || !sameFloats(da.box, db.box) ||
        !sameFloats(da.dis_signed, db.dis_signed))
      return differ(where + " descriptor");
  }
  if (a.objects.size() != b.objects.size())
    return differ("number of objects");
  for (std::size_t o = 0; o < a.objects.size(); ++o) {
    const auto &oa = a.objects[o], &ob = b.objects[o];
    const std::string where = "object " + std::to_string(o);
    if (oa.label != ob.label || oa.name != ob.name)
      return differ(where + " label or name");
    if (oa.profile != ob.profile)
      return differ(where + " profile");
  }
  return ::testing::AssertionSuccess();
}

} // namespace pcl_ibs_test
