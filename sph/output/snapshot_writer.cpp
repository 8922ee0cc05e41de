#include "sph/output/snapshot_writer.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "shared_materials/parameters.hpp"

namespace ringfrag::sph {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& message) {
  throw std::runtime_error("SnapshotWriter: " + message);
}

/// A file that could not be written, flushed, closed or renamed (not a wrong call).
[[noreturn]] void fail_output(const std::string& message) {
  throw OutputError("snapshot: " + message);
}

// ---------------------------------------------------------------------------------------------
// Files: temporary name, then rename, so readers (and a killed run) never see half a file.

std::string join(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

void make_directory(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) fail_output("cannot create output directory '" + dir + "': " + error.message());
}

// fsync before rename: without it a power loss after the rename can leave the new name pointing
// at an empty file on ext4/xfs (the data is not yet on disk while the rename already is).
void flush_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail_output("cannot reopen '" + path + "' to flush it: " + std::strerror(errno));
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0) fail_output("cannot flush '" + path + "' to disk: " + std::strerror(errno));
}

// rename() within one directory is atomic on POSIX: the old file or the new one, nothing between.
void move_into_place(const std::string& temporary, const std::string& final_path) {
  flush_to_disk(temporary);
  if (std::rename(temporary.c_str(), final_path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    fail_output("cannot rename '" + temporary + "' to '" + final_path + "': " + reason);
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      fail_output("cannot write '" + temporary + "': " + std::strerror(errno));
    }
  }
  move_into_place(temporary, path);
}

// Names end up as HDF5 paths and inside XML: keep them to characters that need no escaping in
// either (a '/' would silently create a group, a '<' would break the XDMF).
void check_name(const std::string& name, const std::string& what) {
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  };
  if (name.empty()) fail(what + " is empty; give it a name");
  for (char c : name) {
    if (!allowed(c)) {
      fail(what + " '" + name + "' contains '" + std::string(1, c) +
           "'; allowed: letters, digits, '_', '-', '.'");
    }
  }
}

// Round-trip precision, so the XDMF times equal the HDF5 attributes exactly.
std::string format_double(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// ---------------------------------------------------------------------------------------------
// HDF5 (C API): handles closed by RAII so an exception in the middle leaks nothing.

class H5Handle {
 public:
  H5Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

  /// Closes now and reports failure (H5Fclose is where the data reaches the file).
  bool close() {
    const herr_t status = close_(id_);
    id_ = -1;
    return status >= 0;
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// Which rows of the file this process writes: [first, first + rows) of total (serial: all).
struct RowBlock {
  std::size_t first = 0, rows = 0, total = 0;
  hid_t transfer = H5P_DEFAULT;  ///< collective MPI-IO transfer list in distributed runs
};

/// One dataset of `total` values (cols == 1) or `total` x `cols` values; this process writes
/// its block of rows.
void write_dataset(hid_t file, const std::string& file_name, const std::string& name,
                   hid_t memory_type, hid_t file_type, const void* data, const RowBlock& block,
                   std::size_t cols) {
  const hsize_t dims[2] = {block.total, cols};
  const int rank = cols == 1 ? 1 : 2;
  H5Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  H5Handle set(space.valid() ? H5Dcreate2(file, ("/" + name).c_str(), file_type, space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)
                             : -1,
               H5Dclose);
  if (!set.valid())
    fail_output("cannot create dataset '/" + name + "' in '" + file_name +
                "': " + std::strerror(errno));
  // A zero-size dataset has nothing to write (and HDF5 rejects a null buffer).
  if (block.total * cols == 0) return;
  const hsize_t start[2] = {block.first, 0}, count[2] = {block.rows, cols};
  H5Handle memory(H5Screate_simple(rank, count, nullptr), H5Sclose);
  herr_t selected = 0;
  if (block.rows == 0) {  // a rank without particles still joins the collective write
    selected = std::min(H5Sselect_none(space.get()), H5Sselect_none(memory.get()));
  } else {
    selected = H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  }
  static const double no_data = 0;  // HDF5 rejects a null buffer even for an empty selection
  if (selected < 0 || H5Dwrite(set.get(), memory_type, memory.get(), space.get(), block.transfer,
                               block.rows == 0 ? &no_data : data) < 0) {
    fail_output("cannot write dataset '/" + name + "' to '" + file_name +
                "': " + std::strerror(errno));
  }
}

void write_root_attribute(hid_t file, const std::string& file_name, const std::string& name,
                          hid_t memory_type, hid_t file_type, const void* value) {
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle attribute(space.valid() ? H5Acreate2(file, name.c_str(), file_type, space.get(),
                                                H5P_DEFAULT, H5P_DEFAULT)
                                   : -1,
                     H5Aclose);
  if (!attribute.valid() || H5Awrite(attribute.get(), memory_type, value) < 0) {
    fail_output("cannot write attribute '" + name + "' to '" + file_name +
                "': " + std::strerror(errno));
  }
}

void validate(std::size_t n, const double* position, const std::vector<SnapshotField>& fields,
              const std::vector<SnapshotIntField>& int_fields) {
  if (n > 0 && position == nullptr)
    fail("position is null for " + std::to_string(n) + " particles");
  std::set<std::string> names = {"position", "connectivity"};  // reserved: written by the writer
  const auto claim = [&](const std::string& name, bool has_data) {
    check_name(name, "field name");
    if (!names.insert(name).second) {
      fail("field name '" + name + "' is used twice or is reserved ('position', 'connectivity')");
    }
    if (n > 0 && !has_data) fail("field '" + name + "' has no data (null pointer)");
  };
  for (const SnapshotField& field : fields) {
    claim(field.name, field.data != nullptr);
    if (field.components != 1 && field.components != 3 && field.components != 9) {
      fail("field '" + field.name + "' has " + std::to_string(field.components) +
           " components; allowed: 1 (scalar), 3 (vector), 9 (3x3 tensor)");
    }
  }
  for (const SnapshotIntField& field : int_fields) claim(field.name, field.data != nullptr);
}

void write_snapshot_file(const std::string& path, double time, long step, const RowBlock& block,
                         const double* position, const std::vector<SnapshotField>& fields,
                         const std::vector<SnapshotIntField>& int_fields, bool collective) {
  // A failed write is reported once, by the OutputError below, not by HDF5's error stack.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (collective) {
    // MPI-IO's collective buffer: 4 MiB instead of OpenMPI's 2 x 16 MiB on each aggregating rank,
    // at the top of a rank's memory at a snapshot (issue 18); a snapshot is a few MB per rank.
    MPI_Info info;
    MPI_Info_create(&info);
    MPI_Info_set(info, "cb_buffer_size", "4194304");
    H5Pset_fapl_mpio(access.get(), MPI_COMM_WORLD, info);
    MPI_Info_free(&info);
  }
  H5Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose);
  if (!file.valid()) fail_output("cannot create HDF5 file '" + path + "': " + std::strerror(errno));

  const hid_t f = file.get();
  write_dataset(f, path, "position", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, position, block, 3);
  std::vector<std::int64_t> connectivity(block.rows);
  std::iota(connectivity.begin(), connectivity.end(), static_cast<std::int64_t>(block.first));
  write_dataset(f, path, "connectivity", H5T_NATIVE_INT64, H5T_STD_I64LE, connectivity.data(),
                block, 1);
  for (const SnapshotField& field : fields) {
    write_dataset(f, path, field.name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, field.data, block,
                  static_cast<std::size_t>(field.components));
  }
  for (const SnapshotIntField& field : int_fields) {
    write_dataset(f, path, field.name, H5T_NATIVE_INT, H5T_STD_I32LE, field.data, block, 1);
  }
  const std::int64_t step64 = step;
  write_root_attribute(f, path, "time", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &time);
  write_root_attribute(f, path, "step", H5T_NATIVE_INT64, H5T_STD_I64LE, &step64);
  if (!file.close()) fail_output("cannot close HDF5 file '" + path + "': " + std::strerror(errno));
}

// ---------------------------------------------------------------------------------------------
// XDMF 3 text.

const char* attribute_type(int components) {
  switch (components) {
    case 1:
      return "Scalar";
    case 3:
      return "Vector";
    default:
      return "Tensor";
  }
}

std::string dimensions(std::size_t n, int components) {
  return components == 1 ? std::to_string(n) : std::to_string(n) + " " + std::to_string(components);
}

std::string data_item(const std::string& dims, const char* number_type, int precision,
                      const std::string& file, const std::string& dataset) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + file + ":/" + dataset + "</DataItem>";
}

std::string xdmf_attribute(const std::string& name, const char* type, const std::string& item) {
  return "        <Attribute Name=\"" + name + "\" AttributeType=\"" + type +
         "\" Center=\"Node\">\n          " + item + "\n        </Attribute>\n";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

SnapshotWriter::SnapshotWriter(std::string directory, std::string basename, bool collective)
    : directory_(std::move(directory)), basename_(std::move(basename)), collective_(collective) {
  check_name(basename_, "snapshot basename");
  if (collective_) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    root_ = rank == 0;
  }
  if (root_) make_directory(directory_);
  if (collective_) MPI_Barrier(MPI_COMM_WORLD);  // the directory exists for every rank
}

std::string SnapshotWriter::snapshot_file_name(std::size_t index) const {
  char number[32];
  std::snprintf(number, sizeof number, "%05zu", index);
  return basename_ + "_" + number + ".h5";
}

std::string SnapshotWriter::snapshot_path(std::size_t index) const {
  return join(directory_, snapshot_file_name(index));
}

std::string SnapshotWriter::xdmf_path() const { return join(directory_, basename_ + ".xdmf"); }

void SnapshotWriter::write(double time, long step, std::size_t n, const double* position,
                           const std::vector<SnapshotField>& fields,
                           const std::vector<SnapshotIntField>& int_fields) {
  validate(n, position, fields, int_fields);
  const std::size_t index = entries_.size();
  const std::string final_path = snapshot_path(index);
  const std::string temporary = final_path + ".tmp";
  RowBlock block{0, n, n, H5P_DEFAULT};
  H5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  if (collective_) {
    unsigned long long rows = n, first = 0, total = 0;
    MPI_Exscan(&rows, &first, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(&rows, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    block.first = root_ ? 0 : first;  // MPI_Exscan leaves rank 0's result undefined
    block.total = total;
    H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE);
    block.transfer = transfer.get();
  }
  // A failure on one rank of a collective write is a failure of the run (ringfrag-sph aborts).
  try {
    write_snapshot_file(temporary, time, step, block, position, fields, int_fields, collective_);
  } catch (...) {
    if (root_) std::remove(temporary.c_str());
    throw;
  }
  if (root_) move_into_place(temporary, final_path);

  Entry entry{snapshot_file_name(index), time, block.total, {}, {}};
  for (const SnapshotField& field : fields) entry.fields.emplace_back(field.name, field.components);
  for (const SnapshotIntField& field : int_fields) entry.int_fields.push_back(field.name);
  entries_.push_back(std::move(entry));
  if (root_) write_text_atomically(xdmf_path(), xdmf_text());
}

// One Uniform grid per snapshot inside a Temporal collection: ParaView shows it as one dataset
// with a time slider.
std::string SnapshotWriter::xdmf_text() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"" << basename_
      << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : entries_) {
    const std::string n = std::to_string(e.n);
    const std::string grid_name = fs::path(e.file).stem().string();
    out << "      <Grid Name=\"" << grid_name << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << format_double(e.time) << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\">\n"
        << "          " << data_item(n, "Int", 8, e.file, "connectivity") << "\n"
        << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n"
        << "          " << data_item(dimensions(e.n, 3), "Float", 8, e.file, "position") << "\n"
        << "        </Geometry>\n";
    for (const auto& [name, components] : e.fields) {
      out << xdmf_attribute(name, attribute_type(components),
                            data_item(dimensions(e.n, components), "Float", 8, e.file, name));
    }
    for (const std::string& name : e.int_fields) {
      out << xdmf_attribute(name, "Scalar", data_item(n, "Int", 4, e.file, name));
    }
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return out.str();
}

// ---------------------------------------------------------------------------------------------
// run_info.json

namespace {

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

void write_run_info(const std::string& dir, const std::string& case_name,
                    const std::map<std::string, std::string>& parameters,
                    const std::string& version) {
  make_directory(dir);
  std::ostringstream out;
  out << "{\n  \"case_file\": " << json_string(case_name) << ",\n"
      << "  \"code_version\": " << json_string(version) << ",\n"
      << "  \"parameters\": {";
  const char* separator = "\n";
  for (const auto& [key, value] : parameters) {
    out << separator << "    " << json_string(key) << ": " << json_string(value);
    separator = ",\n";
  }
  out << (parameters.empty() ? "}\n" : "\n  }\n") << "}\n";
  write_text_atomically(join(dir, "run_info.json"), out.str());
}

}  // namespace ringfrag::sph
