// See xdmf_writer.hpp.
#include "io/xdmf_writer.hpp"

#include <cstdio>
#include <sstream>

#include "io/run_directory.hpp"

namespace blast {
namespace {

std::string real_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// NumberType and Precision of a dataset type; false for types XDMF cannot describe.
bool number_type(DatasetInfo::Type type, std::string& out) {
  switch (type) {
    case DatasetInfo::Type::float64:
      out = R"(NumberType="Float" Precision="8")";
      return true;
    case DatasetInfo::Type::int64:
      out = R"(NumberType="Int" Precision="8")";
      return true;
    case DatasetInfo::Type::int32:
      out = R"(NumberType="Int" Precision="4")";
      return true;
    case DatasetInfo::Type::int8:
      out = R"(NumberType="Char" Precision="1")";
      return true;
    case DatasetInfo::Type::other:
      return false;
  }
  return false;
}

std::string hdf_item(const std::string& file, const DatasetInfo& d, const std::string& dims,
                     const std::string& type) {
  return "<DataItem Format=\"HDF\" " + type + " Dimensions=\"" + dims + "\">./" + escaped(file) +
         ":" + escaped(d.path) + "</DataItem>";
}

std::string leaf_name(const std::string& path) {
  return path.substr(path.rfind('/') + 1);
}

void write_grid(std::ostringstream& out, const XdmfState& s, const std::string& indent) {
  const StateSnapshot::Grid& g = *s.header.grid;
  const std::string nx = std::to_string(g.nx), ny = std::to_string(g.ny);
  out << indent << "<Grid Name=\"grid\" GridType=\"Uniform\">\n"
      << indent << "  <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 " << g.ny + 1 << ' '
      << g.nx + 1 << "\"/>\n"
      << indent << "  <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << indent << "    <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" "
      << "Dimensions=\"3\">0 " << real_text(g.y_min) << ' ' << real_text(g.x_min) << "</DataItem>\n"
      << indent << "    <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" "
      << "Dimensions=\"3\">" << real_text(g.dx) << ' ' << real_text(g.dy) << ' ' << real_text(g.dx)
      << "</DataItem>\n"
      << indent << "  </Geometry>\n";
  const std::vector<std::uint64_t> cells{static_cast<std::uint64_t>(g.ny),
                                         static_cast<std::uint64_t>(g.nx)};
  for (const DatasetInfo& d : s.header.datasets) {
    std::string type;
    if (!d.path.starts_with("/grid/") || d.shape != cells || !number_type(d.type, type)) continue;
    out << indent << "  <Attribute Name=\"" << escaped(leaf_name(d.path))
        << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
        << indent << "    " << hdf_item(s.file_name, d, "1 " + ny + " " + nx, type) << "\n"
        << indent << "  </Attribute>\n";
  }
  out << indent << "</Grid>\n";
}

/// One column of an [N][2] dataset as a scalar attribute (velocity_x from velocity).
void write_column(std::ostringstream& out, const XdmfState& s, const DatasetInfo& d, int column,
                  const std::string& name, const std::string& indent) {
  const std::string n = std::to_string(d.shape[0]);
  std::string type;
  number_type(d.type, type);
  out << indent << "<Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << indent << "  <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n
      << " 1\" Type=\"HyperSlab\">\n"
      << indent << "    <DataItem Format=\"XML\" NumberType=\"Int\" Dimensions=\"3 2\">0 " << column
      << " 1 1 " << n << " 1</DataItem>\n"
      << indent << "    " << hdf_item(s.file_name, d, n + " 2", type) << "\n"
      << indent << "  </DataItem>\n"
      << indent << "</Attribute>\n";
}

void write_particles(std::ostringstream& out, const XdmfState& s, const std::string& indent) {
  const std::uint64_t count = *s.header.particle_count;
  const std::string n = std::to_string(count);
  const DatasetInfo* position = nullptr;
  const DatasetInfo* vertex_index = nullptr;
  for (const DatasetInfo& d : s.header.datasets) {
    if (d.path == "/particles/position") position = &d;
    if (d.path == "/particles/vertex_index") vertex_index = &d;
  }
  if (!position || !vertex_index || vertex_index->shape != std::vector<std::uint64_t>{count}) {
    return;
  }
  std::string index_type;
  if (!number_type(vertex_index->type, index_type)) return;
  out << indent << "<Grid Name=\"particles\" GridType=\"Uniform\">\n"
      << indent << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\">\n"
      << indent << "    " << hdf_item(s.file_name, *vertex_index, n, index_type) << "\n"
      << indent << "  </Topology>\n"
      << indent << "  <Geometry GeometryType=\"XY\">\n"
      << indent << "    "
      << hdf_item(s.file_name, *position, n + " 2", R"(NumberType="Float" Precision="8")") << "\n"
      << indent << "  </Geometry>\n";
  for (const DatasetInfo& d : s.header.datasets) {
    std::string type;
    if (!d.path.starts_with("/particles/") || d.path == position->path ||
        d.path == vertex_index->path || !number_type(d.type, type)) {
      continue;
    }
    const std::string name = leaf_name(d.path);
    if (d.shape == std::vector<std::uint64_t>{count}) {
      out << indent << "  <Attribute Name=\"" << escaped(name)
          << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << indent << "    " << hdf_item(s.file_name, d, n, type) << "\n"
          << indent << "  </Attribute>\n";
    } else if (d.shape == std::vector<std::uint64_t>{count, 2}) {
      write_column(out, s, d, 0, escaped(name) + "_x", indent + "  ");
      write_column(out, s, d, 1, escaped(name) + "_y", indent + "  ");
    }
  }
  out << indent << "</Grid>\n";
}

}  // namespace

std::string xdmf_text(const std::vector<XdmfState>& states) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<!-- The run's states as a time series of grid + particles, for ParaView / VisIt:"
      << " open this file with the XDMF reader. Written by blast; rewritten after each"
      << " state. -->\n"
      << "<Xdmf Version=\"2.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"states\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfState& s : states) {
    out << "      <Grid Name=\"step_" << s.header.step
        << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "        <Time Value=\"" << real_text(s.header.time) << "\"/>\n";
    if (s.header.grid) write_grid(out, s, "        ");
    if (s.header.particle_count && *s.header.particle_count > 0) {
      write_particles(out, s, "        ");
    }
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
  return out.str();
}

void write_xdmf(const std::filesystem::path& path, const std::vector<XdmfState>& states) {
  write_file_atomically(path, xdmf_text(states));
}

}  // namespace blast
