// Every command answers --help with its usage on stdout and exit code 0; a command line
// without a known command is bad input (exit code 2), as docs/cli.md says.
#include "tests/apps/command_test.h"

using granlab::cli_test::CommandTest;

namespace {

const std::vector<std::string> kCommands = {"run",     "wave",      "table1",  "griffith", "calibrate", "inverse",
                                            "sweep",   "continuum", "compare", "demo",     "bench",     "network"};

using Help = CommandTest;

}  // namespace

TEST_F(Help, EveryCommandPrintsItsUsageAndExits0) {
  for (const std::string& c : kCommands) {
    SCOPED_TRACE(c);
    const granlab::cli_test::Result r = granlab({c, "--help"}, 30);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" " + c), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << r.out;
  }
}

TEST_F(Help, TheProgramListsEveryCommand) {
  const granlab::cli_test::Result r = granlab({"--help"}, 30);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& c : kCommands) EXPECT_NE(r.out.find("  " + c + " "), std::string::npos) << c << "\n" << r.out;
}

TEST_F(Help, CalibrateFitsHaveTheirOwnHelp) {
  for (const char* fit : {"elastic", "lattice", "griffith", "merge"}) {
    SCOPED_TRACE(fit);
    const granlab::cli_test::Result r = granlab({"calibrate", fit, "--help"}, 30);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r.out;
  }
}

TEST_F(Help, VersionPrintsTheVersionAndExits0) {
  const granlab::cli_test::Result r = granlab({"--version"}, 30);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string(GRANLAB_VERSION) + "\n");
}

// An unknown word where a command belongs is named with the commands allowed there; no word at
// all is CLI11's "A subcommand is required". Exit code 2 either way.
TEST_F(Help, UnknownCommandIsNamedWithTheAllowedOnes) {
  EXPECT_TRUE(bad_input({"frobnicate"}, {"unknown command 'frobnicate'", "allowed: run, wave", "bench"}));
  EXPECT_TRUE(bad_input({}, {"A subcommand is required"}));
  EXPECT_TRUE(bad_input({"calibrate", "frobnicate"}, {"unknown command 'frobnicate'", "elastic, lattice, griffith, merge"}));
  EXPECT_TRUE(bad_input({"calibrate"}, {"A subcommand is required"}));
}

// Each command with its required arguments valid, so that the unknown option is what fails.
TEST_F(Help, UnknownOptionExits2NamingIt) {
  const std::string scene = data("scenes/lattice_ringing.toml");
  const std::vector<std::vector<std::string>> commands = {
      {"run", scene}, {"wave", scene}, {"table1"}, {"griffith"},
      {"calibrate", "elastic", data("calibrate/elastic_waves.csv")}, {"inverse", data("studies/paper_table1.toml")},
      {"continuum", data("continuum/example_law.json"), data("continuum/wave_p.toml")}, {"compare"}, {"demo"},
      {"bench"}, {"sweep", data("sweeps/paper_moduli.toml")}, {"network", scene}};
  for (std::vector<std::string> args : commands) {
    args.push_back("--frobnicate");
    EXPECT_TRUE(bad_input(args, {"The following argument was not expected: --frobnicate"}));
  }
}

TEST_F(Help, MissingArgumentExits2NamingIt) {
  EXPECT_TRUE(bad_input({"run"}, {"scene is required"}));
  EXPECT_TRUE(bad_input({"wave"}, {"scene is required"}));
  EXPECT_TRUE(bad_input({"inverse"}, {"STUDY is required"}));
  EXPECT_TRUE(bad_input({"continuum"}, {"LAW is required"}));
  EXPECT_TRUE(bad_input({"calibrate", "elastic"}, {"FILE is required"}));
}
