// The XDMF 2 text that indexes granlab's frame files for ParaView (dem/scene/frames.cc,
// continuum/frames.cc): data items that point into an HDF5 file, and attributes.
#pragma once
#include <sstream>
#include <string>

namespace granlab::xdmf {

// A data item in HDF5 file `file` (a name beside the .xmf): `dims` like "N 3", `path` inside it.
inline std::string item(const std::string& file, const std::string& path, const std::string& dims,
                        bool integer = false) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\""
    << (integer ? 4 : 8) << "\" Format=\"HDF\">" << file << ":/" << path << "</DataItem>";
  return s.str();
}

// type: Scalar | Vector; centre: Node | Cell.
inline std::string attribute(const std::string& name, const char* type, const char* centre, const std::string& data) {
  return std::string("<Attribute Name=\"") + name + "\" AttributeType=\"" + type + "\" Center=\"" + centre + "\">" +
         data + "</Attribute>\n";
}

// F.frames.h5 and F.xmf for an output F.h5 or F.xmf (or F).
inline std::string stem(const std::string& out) {
  for (const char* ext : {".h5", ".xmf"}) {
    const std::string e = ext;
    if (out.size() > e.size() && out.compare(out.size() - e.size(), e.size(), e) == 0)
      return out.substr(0, out.size() - e.size());
  }
  return out;
}
inline std::string frames_path(const std::string& out) { return stem(out) + ".frames.h5"; }
inline std::string index_path(const std::string& out) { return stem(out) + ".xmf"; }

}  // namespace granlab::xdmf
