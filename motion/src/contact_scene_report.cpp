#include <pcl/ibs/motion/contact_scene_report.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace pcl {
namespace ibs {

namespace {
/** printf onto the end of `out`. */
void append(std::string& out, const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out += line;
}
} // namespace

std::string contactSceneReport(const ContactScene& scene, std::size_t frames, float penetration) {
  std::string out;
  append(out, "%zu frames; contacts (object, body region, frames, least clearance in m):\n",
         frames);
  for (const auto& c : scene.contacts)
    append(out, "  %-7s %-11s %5zu-%-5zu %+.3f\n", scene.objects[c.object].name.c_str(),
           c.effector.c_str(), c.first, c.last, c.clearance);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    append(out,
           "%s: cylinders (radius, ends' heights in m, world z):", scene.objects[i].name.c_str());
    for (const auto& r : scene.parts[i])
      append(out, " (%.3f, %.2f-%.2f)", r.radius, r.a.z(), r.b.z());
    out += "\n";
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    append(out, "%s: %zu contacts, the body deeper than %.0f cm inside it at %zu of %zu frames\n",
           scene.objects[i].name.c_str(),
           static_cast<std::size_t>(
               std::count_if(scene.contacts.begin(), scene.contacts.end(),
                             [&](const SceneContact& c) { return c.object == i; })),
           100.0 * penetration, scene.penetrated_frames[i], frames);
  return out;
}

} // namespace ibs
} // namespace pcl
