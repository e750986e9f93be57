// The command line of this process, as typed, for the provenance of outputs (an HDF5 file
// records how it was made). Set once by main.
#pragma once
#include <string>

namespace granlab {

void set_command_line(int argc, char** argv);
// The arguments joined by spaces, those holding a space or a quote in single quotes; empty
// when main did not set it (a library caller, a test).
const std::string& command_line();

}  // namespace granlab
