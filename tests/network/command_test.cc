// `granlab network` (docs/cli.md): one JSON object with --json, exit code 2 naming bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace {

struct Outcome {
  int status = -1;
  std::string out;
};

Outcome granlab(const std::string& args) {
  Outcome r;
  FILE* f = popen((std::string(GRANLAB_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  if (!f) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), f)) > 0) r.out.append(buf.data(), n);
  const int s = pclose(f);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

const std::string kLattice = std::string(GRANLAB_SCENE_DIR) + "/quick_lattice_wave.toml";

TEST(NetworkCommand, JsonIsOneObjectAndTheLatticeIsAffine) {
  const Outcome r = granlab("network " + kLattice + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_object());
  // On a regular lattice the affine field is in equilibrium: all three estimates are one.
  EXPECT_NEAR(j["affine"]["over_exact"]["C22"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["ritz"]["over_exact"]["C66"].get<double>(), 1.0, 1e-9);
  EXPECT_GT(j["exact"]["C22_Pa"].get<double>(), 0.0);
  EXPECT_GT(j["n_free"].get<int>(), 0);
}

TEST(NetworkCommand, BadInputExitsTwo) {
  EXPECT_EQ(granlab("network " + kLattice + " --window middle").status, 2);
  EXPECT_EQ(granlab("network " + kLattice + " --set bond.E_Pa=-1").status, 2);
  EXPECT_EQ(granlab("network /nonexistent/scene.toml").status, 2);
}

}  // namespace
