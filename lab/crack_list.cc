#include "lab/crack_list.h"

#include <stdexcept>

#include "core/errors.h"

namespace granlab::lab {

std::vector<int> parse_crack_list(const std::string& option, const std::string& s, int max_n, std::size_t min_count) {
  std::vector<int> out;
  const std::string allowed = "': expected a comma list of N or A:B (integers, 1 <= A <= B <= " + std::to_string(max_n) + ")";
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = s.find(',', from);
    const std::string item = s.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const auto colon = item.find(':');
    int a = 0, b = 0;
    try {
      std::size_t used = 0, used2 = 0;
      if (colon == std::string::npos) {
        a = b = std::stoi(item, &used);
        if (used != item.size()) throw std::invalid_argument(item);
      } else {
        a = std::stoi(item.substr(0, colon), &used);
        b = std::stoi(item.substr(colon + 1), &used2);
        if (used != colon || used2 != item.size() - colon - 1) throw std::invalid_argument(item);
      }
    } catch (const std::exception&) {
      throw InputError(option + " '" + s + "': item '" + item + allowed);
    }
    if (a < 1 || b < a || b > max_n) throw InputError(option + " '" + s + "': item '" + item + allowed);
    for (int n = a; n <= b; ++n) out.push_back(n);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (out.size() < min_count)
    throw InputError(option + " '" + s + "': " + std::to_string(out.size()) + " crack length(s); at least " +
                     std::to_string(min_count) + " needed");
  return out;
}

}  // namespace granlab::lab
