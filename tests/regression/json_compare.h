// Comparing a command's JSON output with its stored reference (tests/README.md): numbers
// within a relative tolerance, everything else (strings, booleans, keys, array lengths)
// exactly, keys that name a wall time skipped on both sides.
#pragma once
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::regression {

using Json = nlohmann::ordered_json;

struct CompareOptions {
  double relative = 0;  // |now - reference| <= relative * |reference|
  std::regex skip;      // object keys left out of the comparison (wall times)
};

// One difference, as the JSON pointer where it is and what differs there.
struct Difference {
  std::string where, what;
};

// The output as stored and compared: every occurrence of each `from` in a string replaced by
// its `to` (machine paths by placeholders such as <data>), keys matching `skip` removed.
Json normalise(const Json& output, const std::vector<std::pair<std::string, std::string>>& paths,
               const std::regex& skip);

// The differences between a normalised output and the reference below the JSON pointer
// `where` ("" for the whole document).
std::vector<Difference> compare(const Json& reference, const Json& now, const std::string& where,
                                const CompareOptions& o);

}  // namespace granlab::regression
