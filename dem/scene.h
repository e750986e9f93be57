// The scene path in one header, for callers that take all of it: a scene file read and
// validated (dem/scene_file.h), its sample (dem/sample.h), its world (dem/build_world.h),
// its probes (dem/probes.h) and a run prepared from it (dem/run_options.h). Code inside
// dem/ includes the part it uses.
#pragma once
#include "dem/build_world.h"
#include "dem/probes.h"
#include "dem/run_options.h"
#include "dem/sample.h"
#include "dem/scene_file.h"
