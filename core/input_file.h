// Opening an input file: one check and one message for every reader (scenes, studies, CSVs,
// laws). A directory opens as a stream on Linux and reads as an empty file, so it is named as
// a directory before the stream is opened.
#pragma once
#include <fstream>
#include <string>

namespace granlab::input {

// The file at `path`, open for reading. `what` names the kind in messages ("scene",
// "calibration CSV"). Throws InputError: "PATH: is a directory; a WHAT file is needed" or
// "PATH: cannot open the WHAT file (missing or unreadable)".
std::ifstream open_input(const std::string& path, const std::string& what,
                         std::ios::openmode mode = std::ios::in);

}  // namespace granlab::input
