// A checkpoint of a DEM run (`granlab run --checkpoint-every N`, `--resume F.h5`): everything
// the step loop needs to continue bit for bit, in one HDF5 file written to a temporary and
// renamed. The particles' and bonds' state (positions, velocities, spins, the forces of the
// last step, the bonds' current angle and direction, crack half-widths, stiffnesses and
// broken flags), the loop's energy terms and last damping and drive forces, the contact
// springs, the samples and the energy ledger so far, the breaks so far, the step and time,
// and the scene (its text, the overrides, the version that wrote it). The run's loop draws
// no random numbers, so there is no generator state to keep: the random initial velocities
// of a verification scene are drawn once when the world is built.
//
// A checkpoint resumes only the scene it came from, with the same version: the scene's
// identity is the SHA-256 of its text and its overrides other than the run length
// (time.steps, time.duration_s), so a run may be resumed for longer.
#pragma once
#include <string>

#include "dem/crack_growth.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/world.h"

namespace granlab::dem {

struct Checkpoint {
  std::string granlab_version, scene_identity, scene_text, overrides;
  std::size_t step = 0;
  double dt_s = 0;
  Particles p;  // the arrays dem/fields.h marks kRestart, the others empty
  Bonds bonds;  // i, j and the arrays marked kRestart
  LoopState loop;
  RunResult result;
  CrackLog breaks;
};

// The identity a checkpoint records and a resume must match.
std::string scene_identity(const Scene& scene);

void write_checkpoint(const std::string& path, const Scene& scene, const World& w, const LoopState& loop,
                      const RunResult& result, const CrackLog* breaks);

// Throws InputError naming the file when it is not a granlab checkpoint, is of another
// version, or (given a scene) of another scene.
Checkpoint read_checkpoint(const std::string& path);
void check_resumable(const Checkpoint& ck, const std::string& path, const Scene& scene);

// Puts the checkpoint's particle and bond state into a world built from the same scene.
void apply_checkpoint(const Checkpoint& ck, World& w, const std::string& path);

}  // namespace granlab::dem
