// An enumeration's words in input files and outputs, declared once beside it as an array in
// the enum's order: the reader turns a word into the enum (TableReader::choice_of), outputs
// turn it back (name_of); the code compares enums, never strings.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace granlab {

template <class E, std::size_t N>
const char* name_of(E e, const char* const (&names)[N]) {
  return names[static_cast<std::size_t>(e)];
}

template <std::size_t N>
std::vector<std::string> words_of(const char* const (&names)[N]) {
  return std::vector<std::string>(names, names + N);
}

// The enum of a word of `names`; the caller has checked that it is one (choice does).
template <class E, std::size_t N>
E enum_of(const std::string& word, const char* const (&names)[N]) {
  for (std::size_t k = 0; k < N; ++k)
    if (word == names[k]) return static_cast<E>(k);
  return static_cast<E>(0);
}

}  // namespace granlab
