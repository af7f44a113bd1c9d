// The byte encoding of SceneContexts and PreparedScene (MPI messages), and the scene content
// hash.
#include "scene_index_bytes.h"

#include <pcl/ibs/analysis/scene_index.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pcl {
namespace ibs {

using index_bytes::Reader;
using index_bytes::Writer;

namespace {

const char kContextsMagic[] = "PIBSCTX";
const char kPreparedMagic[] = "PIBSPRP";
constexpr std::uint32_t kEncodingVersion = 1;

void putMagic(Writer& w, const char* magic) {
  w.putString(magic);
  w.put<std::uint32_t>(kEncodingVersion);
}

void getMagic(Reader& r, const char* magic, const char* what) {
  if (r.getString() != magic || r.get<std::uint32_t>() != kEncodingVersion)
    throw IndexError(std::string(what) + " is not of encoding version " +
                     std::to_string(kEncodingVersion));
}

void putContexts(Writer& w, const SceneContexts& c) {
  putMagic(w, kContextsMagic);
  w.putString(c.name);
  w.put<std::uint64_t>(c.undescribed);
  w.put<std::uint64_t>(c.hierarchy.levels.size());
  for (const auto& level : c.hierarchy.levels) {
    w.put<std::uint64_t>(level.size());
    for (const auto& node : level) {
      w.putVector<std::uint32_t>(node.members);
      w.putVector<std::uint64_t>(node.children);
      w.put<double>(node.closeness);
      w.put<std::uint8_t>(node.forced ? 1 : 0);
    }
  }
  w.put<std::uint64_t>(c.relations.size());
  for (const auto& r : c.relations) {
    w.putVector<std::uint32_t>(r.from);
    w.putVector<std::uint32_t>(r.to);
    w.put<std::uint32_t>(r.descriptor.reference);
    w.put<std::uint32_t>(r.descriptor.other);
    for (const auto& part : index_bytes::descriptorParts())
      w.putVector<float>(r.descriptor.*part.member);
  }
  w.put<std::uint64_t>(c.objects.size());
  for (const auto& o : c.objects) {
    w.put<std::uint32_t>(o.label);
    w.putString(o.name);
    w.put<std::uint64_t>(o.profile.size());
    for (const auto& depth : o.profile)
      w.putVector<std::uint64_t>(depth);
  }
}

SceneContexts getContexts(Reader& r) {
  const char* what = "encoded scene contexts";
  getMagic(r, kContextsMagic, what);
  SceneContexts c;
  c.name = r.getString();
  c.undescribed = r.get<std::uint64_t>();
  // Counts are bounded by the bytes left (each item takes at least one byte), so a corrupt
  // count fails in the reader instead of allocating without bound.
  auto count = [&r]() {
    const std::uint64_t n = r.get<std::uint64_t>();
    if (n > (std::uint64_t(1) << 32))
      r.fail();
    return static_cast<std::size_t>(n);
  };
  c.hierarchy.levels.resize(count());
  for (auto& level : c.hierarchy.levels) {
    const std::size_t nodes = count();
    for (std::size_t k = 0; k < nodes; ++k) {
      HierarchyNode node;
      node.members = r.getVector<std::uint32_t, std::uint32_t>();
      node.children = r.getVector<std::uint64_t, std::size_t>();
      node.closeness = r.get<double>();
      node.forced = r.get<std::uint8_t>() != 0;
      level.push_back(std::move(node));
    }
  }
  const std::size_t relations = count();
  for (std::size_t k = 0; k < relations; ++k) {
    CommunityRelation rel;
    rel.from = r.getVector<std::uint32_t, std::uint32_t>();
    rel.to = r.getVector<std::uint32_t, std::uint32_t>();
    rel.descriptor.reference = r.get<std::uint32_t>();
    rel.descriptor.other = r.get<std::uint32_t>();
    for (const auto& part : index_bytes::descriptorParts())
      rel.descriptor.*part.member = r.getVector<float, float>();
    c.relations.push_back(std::move(rel));
  }
  const std::size_t objects = count();
  for (std::size_t k = 0; k < objects; ++k) {
    ObjectContext o;
    o.label = r.get<std::uint32_t>();
    o.name = r.getString();
    o.profile.resize(count());
    for (auto& depth : o.profile)
      depth = r.getVector<std::uint64_t, std::size_t>();
    c.objects.push_back(std::move(o));
  }
  return c;
}

void hashBytes(std::uint64_t& h, const char* data, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ULL; // FNV-1a 64 prime
  }
}

/** Hashes the file's bytes; false if it cannot be read. */
bool hashFile(std::uint64_t& h, const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    hashBytes(h, buffer, static_cast<std::size_t>(in.gcount()));
  return !in.bad();
}

} // namespace

std::string encodeContexts(const SceneContexts& contexts) {
  Writer w;
  putContexts(w, contexts);
  return std::move(w.bytes());
}

SceneContexts decodeContexts(const std::string& bytes) {
  Reader r(bytes.data(), bytes.size(), "encoded scene contexts");
  SceneContexts c = getContexts(r);
  if (!r.atEnd())
    r.fail();
  return c;
}

std::string encodePrepared(const PreparedScene& p) {
  Writer w;
  putMagic(w, kPreparedMagic);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(p.status));
  w.putString(p.path);
  w.putString(p.name);
  w.put<std::uint64_t>(p.hash);
  w.putString(p.error);
  w.put<double>(p.compute_ms);
  if (p.status == PreparedScene::Status::Computed) {
    putContexts(w, p.contexts);
    const HierarchyStability& s = p.stability;
    w.putVector<double>(s.taus);
    w.putVector<double>(s.gammas);
    w.put<double>(s.mean);
    w.put<double>(s.minimum);
    w.put<std::uint64_t>(s.undefined);
  }
  return std::move(w.bytes());
}

PreparedScene decodePrepared(const std::string& bytes) {
  const char* what = "encoded prepared scene";
  Reader r(bytes.data(), bytes.size(), what);
  getMagic(r, kPreparedMagic, what);
  PreparedScene p;
  const auto status = r.get<std::uint8_t>();
  if (status > static_cast<std::uint8_t>(PreparedScene::Status::Failed))
    r.fail();
  p.status = static_cast<PreparedScene::Status>(status);
  p.path = r.getString();
  p.name = r.getString();
  p.hash = r.get<std::uint64_t>();
  p.error = r.getString();
  p.compute_ms = r.get<double>();
  if (p.status == PreparedScene::Status::Computed) {
    p.contexts = getContexts(r);
    HierarchyStability& s = p.stability;
    s.taus = r.getVector<double, double>();
    s.gammas = r.getVector<double, double>();
    s.mean = r.get<double>();
    s.minimum = r.get<double>();
    s.undefined = static_cast<std::size_t>(r.get<std::uint64_t>());
  }
  if (!r.atEnd())
    r.fail();
  return p;
}

std::uint64_t sceneContentHash(const std::string& scene_path) {
  std::uint64_t h = 14695981039346656037ULL; // FNV-1a 64 offset basis
  if (!hashFile(h, scene_path))
    throw IndexError("cannot read scene '" + scene_path + "'");
  if (std::filesystem::path(scene_path).extension() != ".json")
    return h;
  std::ifstream in(scene_path);
  const nlohmann::json scene = nlohmann::json::parse(in, nullptr, false);
  if (scene.is_discarded() || !scene.is_object() || !scene.contains("objects") ||
      !scene["objects"].is_array())
    return h; // loading the scene will say what is wrong
  const std::filesystem::path dir = std::filesystem::path(scene_path).parent_path();
  for (const auto& object : scene["objects"]) {
    if (!object.is_object())
      continue;
    for (const char* key : {"mesh", "cloud"}) {
      const auto it = object.find(key);
      if (it == object.end() || !it->is_string())
        continue;
      const std::string name = it->get<std::string>();
      hashBytes(h, name.data(), name.size() + 1); // with the terminator, as a separator
      hashFile(h, dir / name);
    }
  }
  return h;
}

std::string hashToHex(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

} // namespace ibs
} // namespace pcl
