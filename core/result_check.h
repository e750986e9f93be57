// Results are checked before they are reported (docs/cli.md, "Exit codes"): a number that is
// not finite or not physical is an error of the run (ResultError, exit 1), never an output.
// Where a quantity is legitimately not determined the commands write JSON null on purpose; a
// NaN or an infinity that reaches a JSON document by accident is what check_finite catches.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace granlab::result {

// Throws ResultError naming `what` and the JSON pointer of the first number in `j` that is
// not finite (nlohmann keeps NaN as a number and would print it as null).
void check_finite(const nlohmann::json& j, const std::string& what);

// Throws ResultError unless v is finite and > 0: "WHAT is V UNIT; it must be finite and > 0".
void check_positive(double v, const std::string& what, const std::string& unit);

}  // namespace granlab::result
