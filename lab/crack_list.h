// The crack lengths an option names (griffith --cracks, compare --large-cracks): a comma list
// of items, each N or A:B (inclusive), e.g. "1:25,50,100"; the lengths in the order given.
#pragma once
#include <string>
#include <vector>

namespace granlab::lab {

// Every length within 1..max_n and at least min_count of them; otherwise InputError (exit 2)
// naming the option, the list, the item and what is allowed.
std::vector<int> parse_crack_list(const std::string& option, const std::string& s, int max_n, std::size_t min_count = 1);

}  // namespace granlab::lab
