#pragma once
// The `pcl_ibs motion` subcommands beside describe (motion.cpp dispatches): each parses its
// options into the motion library's parameter structs, calls the library, writes outputs.
#include "options.h"

#include <string>

namespace pcl_ibs_cli {

/** pcl_ibs motion generate --output DIR [--count N] [--seed S] ... */
int motionGenerate(const Options& opt);
extern const char* kMotionGenerateUsage;

/** pcl_ibs motion render CLIP.json --frame F --output F.png ... */
int motionRender(const Options& opt);
extern const char* kMotionRenderUsage;

/** pcl_ibs motion retrieve | report (sub), argv[0] being the subcommand. */
int runMotionRetrieval(const std::string& sub, int argc, char** argv);

} // namespace pcl_ibs_cli
