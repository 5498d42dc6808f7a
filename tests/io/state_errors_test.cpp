// Files that are not complete states of a known format get a clear error that names the file and
// the problem, never a crash: missing, empty, not HDF5, truncated, HDF5 of another program,
// a newer format_version, corrupted data and metadata, wrong shapes. A restart skips such a
// newest file and takes the previous state.
#include <catch2/catch.hpp>
#include <fstream>

#include "io/hdf5_handles.hpp"
#include "io/hdf5_io.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io/state_writer.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

/// A valid state of the blast scene at step `step`.
fs::path write_valid_state(const fs::path& dir, long step = 0) {
  static const Scene scene = blast_scene();
  static const FvmSimulation simulation(scene);
  const fs::path path = dir / state_file_name(step);
  write_state_file(path, state_record(view_of(scene, simulation, 0.001 * step, step)));
  return path;
}

/// The StateFileError message of reading `path`; fails the test if it reads.
std::string read_error(const fs::path& path) {
  try {
    (void)read_state_file(path);
  } catch (const StateFileError& e) {
    return e.what();
  }
  FAIL("read without error: " << path);
  return {};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The file offset of the first chunk of a dataset.
haddr_t first_chunk_address(const fs::path& path, const char* dataset_path) {
  hdf5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  hdf5::Dataset dataset(H5Dopen2(file.get(), dataset_path, H5P_DEFAULT));
  hdf5::Dataspace space(H5Dget_space(dataset.get()));
  hsize_t offset[2];
  unsigned mask = 0;
  haddr_t address = HADDR_UNDEF;
  hsize_t size = 0;
  REQUIRE(H5Dget_chunk_info(dataset.get(), space.get(), 0, offset, &mask, &address, &size) >= 0);
  return address;
}

}  // namespace

TEST_CASE("a missing, empty or non-HDF5 file is named with what it is", "[io]") {
  const fs::path dir = fresh_directory("bad-files");
  CHECK(read_error(dir / "nothing.h5") == (dir / "nothing.h5").string() + ": no such file");
  CHECK(read_error(dir) == dir.string() + ": not a regular file");
  write_bytes(dir / "empty.h5", "");
  CHECK_THAT(read_error(dir / "empty.h5"), Catch::StartsWith((dir / "empty.h5").string() + ": ") &&
                                               Catch::Contains("not an HDF5 file"));
  write_bytes(dir / "text.h5", "[scene]\nname = \"not a state\"\n");
  CHECK(read_error(dir / "text.h5") ==
        (dir / "text.h5").string() + ": not an HDF5 file (no HDF5 signature)");
}

TEST_CASE("a truncated state is an error, at any length", "[io]") {
  const fs::path dir = fresh_directory("truncated");
  const std::string bytes = read_bytes(write_valid_state(dir));
  for (double fraction : {0.01, 0.1, 0.5, 0.9, 0.999}) {
    const fs::path path = dir / ("cut_" + std::to_string(fraction) + ".h5");
    write_bytes(path, bytes.substr(0, static_cast<std::size_t>(fraction * bytes.size())));
    const std::string message = read_error(path);
    INFO(message);
    CHECK_THAT(message, Catch::StartsWith(path.string() + ": "));
    CHECK((message.find("truncated") != std::string::npos ||
           message.find("not an HDF5 file") != std::string::npos));
  }
}

TEST_CASE("HDF5 written by another program is not taken for a state", "[io]") {
  const fs::path dir = fresh_directory("foreign");
  const fs::path path = dir / "foreign.h5";
  {
    hdf5::File file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    const double data[4] = {1, 2, 3, 4};
    hdf5::write_dataset(file.get(), "temperature", {2, 2}, data, {});
  }
  CHECK(read_error(path) == path.string() +
                                ": not a blast state file: no format_version attribute at / "
                                "(HDF5 written by another program?)");
}

TEST_CASE("a newer format_version is refused with both versions named", "[io]") {
  const fs::path dir = fresh_directory("newer");
  const fs::path path = write_valid_state(dir);
  {
    hdf5::File file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    REQUIRE(H5Adelete(file.get(), "format_version") >= 0);
    hdf5::write_attribute(file.get(), "format_version", std::int64_t{2});
  }
  CHECK(read_error(path) == path.string() +
                                ": format_version 2 is newer than this blast reads (1); use a "
                                "newer blast");
  CHECK_THROWS_AS(read_state_header(path), StateFileError);
}

TEST_CASE("corrupted data fails its checksum, corrupted metadata fails to open", "[io]") {
  const fs::path dir = fresh_directory("corrupted");
  const fs::path path = write_valid_state(dir);
  std::string bytes = read_bytes(path);
  const haddr_t data = first_chunk_address(path, "/grid/energy");
  REQUIRE(data + 100 < bytes.size());
  std::string flipped = bytes;
  flipped[data + 100] ^= 0x10;
  write_bytes(dir / "data.h5", flipped);
  CHECK_THAT(read_error(dir / "data.h5"),
             Catch::StartsWith((dir / "data.h5").string() + ": cannot read dataset /grid/energy"));
  // The superblock (with its checksum) is at the start of the file.
  flipped = bytes;
  flipped[20] ^= 0x01;
  write_bytes(dir / "superblock.h5", flipped);
  CHECK_THAT(read_error(dir / "superblock.h5"),
             Catch::StartsWith((dir / "superblock.h5").string() + ": cannot open the file"));
  // Flip bytes of the metadata one at a time: always an error or a clean read, never a crash
  // (the header is small: the first KiB). Object headers carry checksums, so most flips are
  // caught as such.
  int checksum_errors = 0;
  for (std::size_t at = 0; at < std::min<std::size_t>(1024, bytes.size()); at += 7) {
    flipped = bytes;
    flipped[at] = static_cast<char>(~flipped[at]);
    write_bytes(dir / "flip.h5", flipped);
    try {
      (void)read_state_file(dir / "flip.h5");
    } catch (const StateFileError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith((dir / "flip.h5").string() + ": "));
      CHECK_THAT(e.what(), !Catch::Contains("no format_version"));  // not taken for foreign
      if (std::string(e.what()).find("checksum") != std::string::npos) ++checksum_errors;
    }
  }
  CHECK(checksum_errors > 10);
}

TEST_CASE("a dataset of the wrong shape or type is named", "[io]") {
  const fs::path dir = fresh_directory("shapes");
  const fs::path path = write_valid_state(dir);
  // Replaces /grid/<name> (or only deletes it, without data).
  auto replace = [&](const char* name, const hdf5::Shape& shape, const auto* data) {
    hdf5::File file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    REQUIRE(H5Ldelete(file.get(), (std::string("/grid/") + name).c_str(), H5P_DEFAULT) >= 0);
    hdf5::Group grid(H5Gopen2(file.get(), "/grid", H5P_DEFAULT));
    if (data) hdf5::write_dataset(grid.get(), name, shape, data, {});
  };
  const double small[6] = {};
  const std::vector<double> cells(1600, 1.0);
  const std::vector<std::int64_t> integers(1600, 1);
  replace("momentum_y", {2, 3}, small);
  CHECK(read_error(path) ==
        path.string() + ": dataset /grid/momentum_y has shape [2][3], expected [40][40]");
  replace("momentum_y", {40, 40}, cells.data());
  replace("energy", {}, static_cast<const double*>(nullptr));
  CHECK(read_error(path) == path.string() + ": missing dataset /grid/energy");
  {
    hdf5::File file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    hdf5::Group grid(H5Gopen2(file.get(), "/grid", H5P_DEFAULT));
    hdf5::write_dataset(grid.get(), "energy", {40, 40}, integers.data(), {});
  }
  CHECK(read_error(path) == path.string() + ": dataset /grid/energy is not float64");
  replace("energy", {40, 40}, cells.data());
  CHECK_NOTHROW(read_state_file(path));
}

TEST_CASE("a restart takes the newest state that reads back, and says what it skipped", "[io]") {
  const fs::path dir = fresh_directory("newest");
  write_valid_state(dir, 10);
  write_valid_state(dir, 20);
  const std::string bytes = read_bytes(write_valid_state(dir, 30));
  write_bytes(dir / state_file_name(30), bytes.substr(0, bytes.size() / 2));
  write_bytes(dir / "state_000040.h5.tmp.123", bytes);  // an unfinished write: not a state
  const NewestState newest = find_newest_state(dir);
  CHECK(newest.path == dir / state_file_name(20));
  CHECK(newest.state.snapshot.step == 20);
  REQUIRE(newest.skipped.size() == 1);
  CHECK_THAT(newest.skipped[0], Catch::StartsWith((dir / state_file_name(30)).string() + ": "));

  const fs::path empty = fresh_directory("newest-empty");
  CHECK_THROWS_WITH(find_newest_state(empty), Catch::StartsWith("no complete state in"));
}
