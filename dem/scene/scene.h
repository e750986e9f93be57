// The scene path in one header, for callers that take all of it: a scene file read and
// validated (dem/scene/scene_file.h), its sample (dem/scene/sample.h), its world (dem/scene/build_world.h),
// its probes (dem/probes.h) and a run prepared from it (dem/scene/run_options.h). Code inside
// dem/ includes the part it uses.
#pragma once
#include "dem/scene/build_world.h"
#include "dem/probes.h"
#include "dem/scene/run_options.h"
#include "dem/scene/sample.h"
#include "dem/scene/scene_file.h"
