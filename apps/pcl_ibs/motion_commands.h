#pragma once
// The `pcl_ibs motion` subcommands beside describe (motion.cpp dispatches): each parses its
// options into the motion library's parameter structs, calls the library, writes outputs.
#include "options.h"

#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <string>

namespace pcl_ibs_cli {

/** --body-samples, --object-samples and --refinement-rounds over the values `body` and `ibs`
 * hold (the library's defaults, or a subcommand's own); UsageError on bad values. */
void applyMotionIBSOptions(const Options& opt, pcl::ibs::BodyModelParameters& body,
                           pcl::ibs::MotionIBSParameters& ibs);

/** pcl_ibs motion generate --output DIR [--count N] [--seed S] ... */
int motionGenerate(const Options& opt);
extern const char* kMotionGenerateUsage;

/** pcl_ibs motion scene BVH --kind climb-hang|punch --unit U --output CLIP.json ... */
int motionScene(const Options& opt);
extern const char* kMotionSceneUsage;

/** pcl_ibs motion render CLIP.json --frame F --output F.png ... */
int motionRender(const Options& opt);
extern const char* kMotionRenderUsage;

/** pcl_ibs motion retrieve | report (sub), argv[0] being the subcommand. */
int runMotionRetrieval(const std::string& sub, int argc, char** argv);

} // namespace pcl_ibs_cli
