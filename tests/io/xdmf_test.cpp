// states.xdmf references only datasets that exist, with the shapes and types it states, in the
// form ParaView 5.11 opens (../shared/reference/rendering-and-io-facts.md): a test parses it.
#include <catch2/catch.hpp>
#include <map>
#include <sstream>

#include "io/saved_state.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

/// Just enough XML for states.xdmf: elements, attributes, text; throws on malformed input.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<Element> children;

  [[nodiscard]] std::vector<const Element*> all(const std::string& child) const {
    std::vector<const Element*> out;
    for (const Element& c : children) {
      if (c.name == child) out.push_back(&c);
    }
    return out;
  }
  [[nodiscard]] const Element& one(const std::string& child) const {
    const auto found = all(child);
    if (found.size() != 1) {
      throw std::runtime_error("<" + name + "> has " + std::to_string(found.size()) + " <" + child +
                               ">");
    }
    return *found[0];
  }
  [[nodiscard]] std::string at(const std::string& key) const {
    const auto it = attributes.find(key);
    if (it == attributes.end()) throw std::runtime_error("<" + name + "> has no " + key);
    return it->second;
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  Element document() {
    skip_misc();
    Element root = element();
    skip_misc();
    if (i_ != s_.size()) throw std::runtime_error("text after the root element");
    return root;
  }

 private:
  static std::string unescape(const std::string& t) {
    std::string out;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] != '&') {
        out += t[k];
        continue;
      }
      const std::size_t end = t.find(';', k);
      const std::string entity = t.substr(k, end - k + 1);
      out += entity == "&amp;" ? "&" : entity == "&lt;" ? "<" : entity == "&gt;" ? ">" : "\"";
      k = end;
    }
    return out;
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_misc() {
    for (;;) {
      skip_space();
      if (s_.compare(i_, 4, "<!--") == 0) {
        i_ = s_.find("-->", i_) + 3;
      } else if (s_.compare(i_, 2, "<?") == 0 || s_.compare(i_, 2, "<!") == 0) {
        i_ = s_.find('>', i_) + 1;
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) {
      ++i_;
    }
    if (i_ == start) throw std::runtime_error("expected a name at " + std::to_string(i_));
    return s_.substr(start, i_ - start);
  }
  Element element() {
    if (s_[i_] != '<') throw std::runtime_error("expected '<' at " + std::to_string(i_));
    ++i_;
    Element e;
    e.name = name();
    for (;;) {
      skip_space();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      skip_space();
      if (s_[i_] != '=') throw std::runtime_error("expected '=' after " + key);
      ++i_;
      skip_space();
      const char quote = s_[i_++];
      const std::size_t end = s_.find(quote, i_);
      if (end == std::string::npos) throw std::runtime_error("unterminated attribute " + key);
      e.attributes[key] = unescape(s_.substr(i_, end - i_));
      i_ = end + 1;
    }
    for (;;) {
      const std::size_t start = i_;
      while (i_ < s_.size() && s_[i_] != '<') ++i_;
      e.text += unescape(s_.substr(start, i_ - start));
      if (i_ >= s_.size()) throw std::runtime_error("unclosed <" + e.name + ">");
      if (s_.compare(i_, 4, "<!--") == 0) {
        i_ = s_.find("-->", i_) + 3;
      } else if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != e.name) throw std::runtime_error("mismatched </...> for <" + e.name + ">");
        skip_space();
        if (s_[i_++] != '>') throw std::runtime_error("expected '>'");
        const auto first = e.text.find_first_not_of(" \n\t");
        e.text = first == std::string::npos
                     ? ""
                     : e.text.substr(first, e.text.find_last_not_of(" \n\t") - first + 1);
        return e;
      } else {
        e.children.push_back(element());
      }
    }
  }
  std::string s_;
  std::size_t i_ = 0;
};

std::vector<std::uint64_t> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::uint64_t> out;
  for (std::uint64_t n; in >> n;) out.push_back(n);
  return out;
}

std::vector<double> reals(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (double x; in >> x;) out.push_back(x);
  return out;
}

std::string number_type(DatasetInfo::Type type) {
  switch (type) {
    case DatasetInfo::Type::float64:
      return "Float 8";
    case DatasetInfo::Type::int64:
      return "Int 8";
    case DatasetInfo::Type::int32:
      return "Int 4";
    case DatasetInfo::Type::int8:
      return "Char 1";
    default:
      return "?";
  }
}

/// Checks one HDF DataItem against the file it names: the dataset exists, has the stated
/// number type and the stated dimensions (a leading 1 of a cell attribute aside). Returns it.
DatasetInfo check_hdf_item(const Element& item, const fs::path& dir) {
  REQUIRE(item.at("Format") == "HDF");
  const std::string& reference = item.text;
  INFO("DataItem " << reference);
  REQUIRE(reference.starts_with("./"));  // Xdmf3 mis-resolves bare relative names
  const std::size_t colon = reference.find(':');
  REQUIRE(colon != std::string::npos);
  const fs::path file = dir / reference.substr(2, colon - 2);
  REQUIRE(fs::exists(file));
  const StateHeader header = read_state_header(file);
  const std::string path = reference.substr(colon + 1);
  const DatasetInfo* found = nullptr;
  for (const DatasetInfo& d : header.datasets) {
    if (d.path == path) found = &d;
  }
  REQUIRE(found);
  CHECK(item.at("NumberType") + " " + item.at("Precision") == number_type(found->type));
  std::vector<std::uint64_t> dims = numbers(item.at("Dimensions"));
  if (dims.size() == found->shape.size() + 1 && dims[0] == 1) dims.erase(dims.begin());
  CHECK(dims == found->shape);
  return *found;
}

/// Checks all of states.xdmf in `dir` against the state files there; returns the states seen.
int check_xdmf(const fs::path& dir) {
  std::ifstream in(dir / "states.xdmf");
  REQUIRE(in);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const Element root = XmlParser(text).document();
  REQUIRE(root.name == "Xdmf");
  const Element& series = root.one("Domain").one("Grid");
  CHECK(series.at("GridType") == "Collection");
  CHECK(series.at("CollectionType") == "Temporal");
  const std::vector<StateFileEntry> files = list_state_files(dir);
  const auto states = series.all("Grid");
  REQUIRE(states.size() == files.size());
  double previous_time = -1.0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const Element& state = *states[k];
    const StateHeader header = read_state_header(files[k].path);
    INFO("state " << files[k].path);
    CHECK(state.at("CollectionType") == "Spatial");
    const double time = std::stod(state.one("Time").at("Value"));
    CHECK(time == header.time);  // %.17g: exact
    CHECK(time > previous_time);
    previous_time = time;
    for (const Element* grid : state.all("Grid")) {
      const Element& topology = grid->one("Topology");
      if (grid->at("Name") == "grid") {
        const auto& g = *header.grid;
        CHECK(topology.at("TopologyType") == "3DCoRectMesh");
        CHECK(numbers(topology.at("Dimensions")) ==
              std::vector<std::uint64_t>{2, std::uint64_t(g.ny) + 1, std::uint64_t(g.nx) + 1});
        const Element& geometry = grid->one("Geometry");
        CHECK(geometry.at("GeometryType") == "ORIGIN_DXDYDZ");
        const auto items = geometry.all("DataItem");
        REQUIRE(items.size() == 2);
        CHECK(reals(items[0]->text) == std::vector<double>{0.0, g.y_min, g.x_min});
        const std::vector<double> spacing = reals(items[1]->text);
        REQUIRE(spacing.size() == 3);
        CHECK(spacing[1] == g.dy);
        CHECK(spacing[2] == g.dx);
        int attributes = 0;
        for (const Element* attribute : grid->all("Attribute")) {
          CHECK(attribute->at("Center") == "Cell");
          const DatasetInfo d = check_hdf_item(attribute->one("DataItem"), dir);
          CHECK(numbers(attribute->one("DataItem").at("Dimensions")) ==
                std::vector<std::uint64_t>{1, std::uint64_t(g.ny), std::uint64_t(g.nx)});
          CHECK(d.path == "/grid/" + attribute->at("Name"));
          ++attributes;
        }
        CHECK(attributes >= 5);  // conserved variables and region
      } else {
        REQUIRE(grid->at("Name") == "particles");
        const std::uint64_t n = *header.particle_count;
        CHECK(topology.at("TopologyType") == "Polyvertex");
        CHECK(numbers(topology.at("NumberOfElements")) == std::vector<std::uint64_t>{n});
        CHECK(check_hdf_item(topology.one("DataItem"), dir).path == "/particles/vertex_index");
        const Element& geometry = grid->one("Geometry");
        CHECK(geometry.at("GeometryType") == "XY");
        CHECK(check_hdf_item(geometry.one("DataItem"), dir).shape ==
              std::vector<std::uint64_t>{n, 2});
        for (const Element* attribute : grid->all("Attribute")) {
          CHECK(attribute->at("Center") == "Node");
          const Element& item = attribute->one("DataItem");
          if (item.attributes.count("ItemType") && item.at("ItemType") == "HyperSlab") {
            CHECK(numbers(item.at("Dimensions")) == std::vector<std::uint64_t>{n, 1});
            const auto parts = item.all("DataItem");
            REQUIRE(parts.size() == 2);
            CHECK(numbers(parts[0]->text).size() == 6);
            CHECK(check_hdf_item(*parts[1], dir).shape == std::vector<std::uint64_t>{n, 2});
          } else {
            CHECK(check_hdf_item(item, dir).shape == std::vector<std::uint64_t>{n});
          }
        }
      }
    }
  }
  return static_cast<int>(states.size());
}

}  // namespace

TEST_CASE("states.xdmf of an FVM run references every state's datasets as they are", "[io]") {
  const fs::path dir = fresh_directory("xdmf-fvm");
  const Scene scene = blast_scene("primitives = true\n");
  FvmSimulation simulation(scene);
  const RunSummary summary = run_with_states(scene, simulation, dir);
  REQUIRE(summary.outcome.completed);
  // The initial state, four output times and the end.
  CHECK(check_xdmf(dir) == 6);
}

TEST_CASE("states.xdmf describes particles as Polyvertex with connectivity", "[io]") {
  const fs::path dir = fresh_directory("xdmf-particles");
  const Scene scene = blast_scene();
  const FvmSimulation fvm(scene);
  StateObserver observer(dir, scene);
  for (long step : {0, 4}) {
    // A grid with particles: the FVM grid plus a few particles, through SavedState.
    LoadedState state;
    state.metadata.method = "hybrid";
    state.snapshot.step = step;
    state.snapshot.time = 0.001 * step;
    StateSnapshot::Grid grid;
    grid.nx = grid.ny = 40;
    grid.dx = grid.dy = 0.025;
    grid.density.assign(1600, 1.0);
    grid.momentum_x.assign(1600, 0.0);
    grid.momentum_y.assign(1600, 0.0);
    grid.energy.assign(1600, 2.5);
    grid.region.assign(1600, 0);
    grid.region[41] = 2;
    state.snapshot.grid = grid;
    StateSnapshot::Particles p;
    const std::size_t n = 10 + step;
    for (std::size_t k = 0; k < n; ++k) {
      p.id.push_back(static_cast<std::int64_t>(100 + k));
      for (auto* v : {&p.position_x, &p.position_y, &p.velocity_x, &p.velocity_y, &p.density,
                      &p.pressure, &p.internal_energy, &p.mass, &p.smoothing_length}) {
        v->push_back(0.01 * static_cast<double>(k + 1));
      }
      p.region.push_back(2);
    }
    state.snapshot.particles = p;
    SavedState saved(std::move(state), scene.domain, 4);
    observer.on_output(view_of(scene, saved, saved.time(), saved.step()));
  }
  CHECK(check_xdmf(dir) == 2);
}
