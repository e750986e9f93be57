// Restart (docs/cli.md, "granlab run"): a run of 2N steps in one go, and N steps then a resume
// for N more, end in the same state bit for bit (every dataset of /final, /energy, /probes and
// /breaks equal as doubles), with crack growth and drives, with contacts, gravity and damping,
// and with 1 or 2 threads. A checkpoint of another scene, or a file that is not one, is
// refused; SIGINT writes a checkpoint before it stops.
#include <signal.h>
#include <stdlib.h>

#include <hdf5.h>

#include "dem/scene/hdf5_io.h"
#include "tests/apps/command_test.h"

using granlab::cli_test::CommandTest;

namespace {

using Restart = CommandTest;

// Bonds cannot form (bonding gap below the lattice gap): the disks fall under gravity onto a
// fixed bottom row and into each other, so the contact springs, their friction and the local
// damping all carry state across the checkpoint.
const char* kContactScene = R"(title = "falling disks on a fixed row"
[sample]
source = "lattice"
[sample.lattice]
kind = "hexagonal"
rows = 6
columns = 8
gap_m = 2e-4
[bond]
E_Pa = 2e10
bonding_gap_m = 1e-5
[time]
dt_fraction = 0.5
steps = 4000
sample_every = 100
[gravity]
g_m_s2 = [0.0, -9.81e4]
[damping]
local = 0.1
[contacts]
kn_N_m = 1e8
kt_N_m = 5e7
friction = 0.4
damping_ratio = 0.2
[[group]]
name = "floor"
select = "bottom_row"
[[drive]]
group = "floor"
velocity_m_s = [0.0, 0.0]
[initial]
random_velocity_m_s = 0.05
seed = 3
)";

// Every dataset under the groups that hold the run's state and history, equal bit for bit.
::testing::AssertionResult same_state(const std::string& a, const std::string& b) {
  std::size_t compared = 0;
  for (const std::string& d : granlab::dem::h5_dataset_paths(a)) {
    if (d.rfind("initial/", 0) == 0) continue;
    const auto x = granlab::dem::read_h5_vector(a, d), y = granlab::dem::read_h5_vector(b, d);
    if (x.size() != y.size()) return ::testing::AssertionFailure() << d << ": " << x.size() << " vs " << y.size() << " values";
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k] != y[k]) return ::testing::AssertionFailure() << d << "[" << k << "]: " << x[k] << " vs " << y[k];
    compared += x.size();
  }
  if (compared == 0) return ::testing::AssertionFailure() << "nothing compared";
  return ::testing::AssertionSuccess() << compared << " values";
}

}  // namespace

TEST_F(Restart, CrackGrowthAndDrivesResumeBitForBitOnOneAndTwoThreads) {
  const std::string scene = data("scenes/lattice_tension.toml");  // 24000 steps, bonds break
  for (const char* threads : {"1", "2"}) {
    setenv("OMP_NUM_THREADS", threads, 1);
    ASSERT_EQ(granlab({"run", scene, "--out", tmp("full.h5")}).exit_code, 0);
    ASSERT_EQ(granlab({"run", scene, "--set", "time.steps=3000", "--checkpoint-every", "1500", "--checkpoint",
                       tmp("ck.h5")}).exit_code, 0);
    const auto r = granlab({"run", scene, "--resume", tmp("ck.h5"), "--out", tmp("resumed.h5")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("at step 3000"), std::string::npos) << r.err;
    EXPECT_FALSE(granlab::dem::read_h5_vector(tmp("full.h5"), "breaks/time_s").empty());  // growth really ran
    EXPECT_TRUE(same_state(tmp("full.h5"), tmp("resumed.h5"))) << threads << " thread(s)";
  }
  unsetenv("OMP_NUM_THREADS");
}

TEST_F(Restart, ContactsGravityAndDampingResumeBitForBit) {
  const std::string scene = write("fall.toml", kContactScene);
  ASSERT_EQ(granlab({"run", scene, "--out", tmp("full.h5")}).exit_code, 0);
  ASSERT_EQ(granlab({"run", scene, "--set", "time.steps=2100", "--checkpoint-every", "2100"}).exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(tmp("fall.checkpoint.h5")));  // the default name, in the working folder
  const auto r = granlab({"run", scene, "--resume", "fall.checkpoint.h5", "--out", tmp("resumed.h5"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["contact_builds"].get<int>(), 1);
  EXPECT_TRUE(same_state(tmp("full.h5"), tmp("resumed.h5")));
}

TEST_F(Restart, CheckpointOfAnotherSceneOrNoneIsRefused) {
  const std::string scene = data("scenes/lattice_tension.toml");
  ASSERT_EQ(granlab({"run", scene, "--set", "time.steps=100", "--checkpoint-every", "100", "--checkpoint",
                     tmp("ck.h5"), "--out", tmp("out.h5")}).exit_code, 0);
  EXPECT_TRUE(bad_input({"run", scene, "--set", "bond.E_Pa=3e10", "--resume", tmp("ck.h5")},
                        {"ck.h5", "another scene", "time.steps"}));
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--resume", tmp("ck.h5")}, {"another scene"}));
  EXPECT_TRUE(bad_input({"run", scene, "--resume", tmp("out.h5")}, {"out.h5", "not a granlab checkpoint"}));
  EXPECT_TRUE(bad_input({"run", scene, "--set", "time.steps=100", "--resume", tmp("ck.h5")},
                        {"at step 100", "runs 100 steps", "more steps"}));
  EXPECT_TRUE(bad_input({"run", scene, "--resume", tmp("ck.h5"), "--out", tmp("ck.h5")}, {"--out", "input"}));
}

TEST_F(Restart, AnInterruptedRunWritesItsCheckpointFirst) {
  const std::string scene = data("scenes/lattice_ringing.toml");
  // 1e8 steps: minutes; the only checkpoint is the one the signal asks for.
  EXPECT_EQ(granlab::cli_test::interrupted_run(GRANLAB_BINARY,
                                               {"run", scene, "--set", "time.steps=100000000", "--checkpoint-every",
                                                "1000000000", "--checkpoint", tmp("ck.h5"), "--out", tmp("run.h5")},
                                               SIGINT, 1.0),
            130);
  ASSERT_TRUE(std::filesystem::exists(tmp("ck.h5")));
  EXPECT_FALSE(std::filesystem::exists(tmp("run.h5")));
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // It resumes (planned here: the run it stopped is minutes long).
  const auto r = granlab({"run", scene, "--set", "time.steps=100000000", "--resume", tmp("ck.h5"), "--plan"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming"), std::string::npos) << r.err;
}

// The version that wrote a checkpoint is the only one that resumes it.
TEST_F(Restart, CheckpointOfAnotherVersionIsRefused) {
  const std::string scene = data("scenes/lattice_tension.toml");
  ASSERT_EQ(granlab({"run", scene, "--set", "time.steps=100", "--checkpoint-every", "100", "--checkpoint",
                     tmp("ck.h5")}).exit_code, 0);
  {
    const hid_t f = H5Fopen(tmp("ck.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Adelete(f, "granlab_version");
    const std::string old = "0.0.1";
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, old.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "granlab_version", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, old.c_str());
    H5Aclose(a), H5Sclose(space), H5Tclose(type), H5Fclose(f);
  }
  EXPECT_TRUE(bad_input({"run", scene, "--resume", tmp("ck.h5")}, {"ck.h5", "granlab 0.0.1", "the version that wrote it"}));
}
