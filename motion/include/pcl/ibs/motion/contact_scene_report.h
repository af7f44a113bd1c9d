#pragma once
/**
 * \file contact_scene_report.h
 * What a scene placed around a captured motion (contact_scene.h) measures, as `pcl_ibs motion
 * scene` prints it: each contact's least clearance, each prop's cylinders, and per prop its
 * contacts and the frames at which the body is inside it.
 */
#include <pcl/ibs/motion/contact_scene.h>

#include <cstddef>
#include <string>

namespace pcl {
namespace ibs {

/** \brief The report of a contact scene, one line a contact, a line of cylinders a prop and a
 * line of counts a prop.
 * \param[in] scene what ladderAndBarScene or punchingBagScene placed
 * \param[in] frames the motion's frame count
 * \param[in] penetration the depth (m) scene.penetrated_frames counted frames by (the
 * scenes' ContactSceneParameters::penetration), as the report states it
 * \return the lines, each ended by a newline. */
std::string contactSceneReport(const ContactScene& scene, std::size_t frames,
                               float penetration = ContactSceneParameters().penetration);

} // namespace ibs
} // namespace pcl
