#include "run_support/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "run_support/checkpoint_archive.hpp"
#include "shared_materials/parameters.hpp"

namespace ringfrag {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "RINGFRAGCKPT";
constexpr std::size_t kMagicLength = sizeof(kMagic) - 1;

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

/// The header after the format version; the same function writes and reads it.
struct Header {
  std::string solver;
  std::uint64_t hash = 0;
  std::map<std::string, std::string> parameters;
  std::uint32_t ranks = 0;
  std::vector<std::uint64_t> sizes, checksums;
};

void transfer(Archive& a, Header& h) {
  a.io(h.solver);
  a.io(h.hash);
  a.io(h.parameters);
  a.io(h.ranks);
  a.io(h.sizes);
  a.io(h.checksums);
}

void write_all(int fd, const char* data, std::size_t n, const fs::path& path) {
  while (n > 0) {
    const ssize_t written = ::write(fd, data, n);
    if (written < 0) {
      if (errno == EINTR) continue;  // a signal (the stop request) arrived meanwhile
      throw OutputError("checkpoint: cannot write '" + path.string() +
                        "': " + std::strerror(errno));
    }
    data += written;
    n -= static_cast<std::size_t>(written);
  }
}

/// Up to five differing entries, "'name': 'a' in the checkpoint, 'b' here".
std::string differences(const std::map<std::string, std::string>& saved,
                        const std::map<std::string, std::string>& here) {
  std::ostringstream out;
  int shown = 0;
  auto note = [&](const std::string& name, const std::string& a, const std::string& b) {
    if (shown++ < 5) out << (shown > 1 ? "; " : "") << "'" << name << "': " << a << ", " << b;
  };
  for (const auto& [name, value] : saved) {
    const auto it = here.find(name);
    if (it == here.end())
      note(name, "'" + value + "' in the checkpoint", "not set here");
    else if (it->second != value)
      note(name, "'" + value + "' in the checkpoint", "'" + it->second + "' here");
  }
  for (const auto& [name, value] : here) {
    if (!saved.count(name)) note(name, "not set in the checkpoint", "'" + value + "' here");
  }
  if (shown > 5) out << "; and " << shown - 5 << " more";
  return out.str();
}

/// What to do about a damaged checkpoint: the one before it if it exists, else start again.
std::string earlier_checkpoint_advice(const fs::path& path) {
  const fs::path previous = previous_checkpoint(path);
  if (fs::exists(previous)) return "use " + previous.string();
  return "there is no earlier checkpoint (" + previous.string() +
         " does not exist): rerun the case from the start";
}

/// Section `rank` from `in`, positioned after the header; checked against its checksum.
std::string read_section(std::ifstream& in, const fs::path& path, const Header& h, unsigned rank,
                         const std::string& name) {
  // Only this rank's section is read: a seek past the ones before it (64-bit offsets), and its
  // extent checked against the file first, so a truncated file is not read into memory.
  std::error_code unknown;
  const std::uint64_t file_size = fs::file_size(path, unknown);
  std::uint64_t offset = static_cast<std::uint64_t>(in.tellg());
  for (unsigned r = 0; r <= rank && !unknown; ++r) {  // no sum that could wrap around
    if (offset > file_size || h.sizes[r] > file_size - offset) {
      throw InputError(name + " is truncated (in the section of rank " + std::to_string(rank) +
                       " or before it)");
    }
    if (r < rank) offset += h.sizes[r];
  }
  in.seekg(static_cast<std::streamoff>(offset));
  std::string section(h.sizes[rank], '\0');
  in.read(section.data(), static_cast<std::streamsize>(section.size()));
  if (!in)
    throw InputError(name + " is truncated (in the section of rank " + std::to_string(rank) + ")");
  if (fnv1a(section.data(), section.size()) != h.checksums[rank]) {
    throw InputError(name + " is damaged: the checksum of rank " + std::to_string(rank) +
                     "'s section does not match; " + earlier_checkpoint_advice(path));
  }
  return section;
}

}  // namespace

CheckpointIdentity checkpoint_identity(const std::string& solver,
                                       const std::map<std::string, std::string>& parameters,
                                       unsigned ranks) {
  CheckpointIdentity id;
  id.solver = solver;
  id.parameters = parameters;
  id.parameters.erase("checkpoint interval");
  id.parameters.erase("memory limit");  // where the run is, not what it computes
  id.ranks = ranks;
  return id;
}

double checkpoint_interval(const Parameters& parameters) {
  return parameters.get_double_in("checkpoint interval", 0.0, 0.0, 1e3);
}

double next_checkpoint_time(double interval, double time) {
  if (!(interval > 0)) return std::numeric_limits<double>::infinity();
  double next = interval;
  while (next <= time * (1 + 1e-12)) next += interval;
  return next;
}

void add_checkpoint_entries(JsonObject& summary, const std::string& restarted_from,
                            const std::string& written) {
  if (!restarted_from.empty()) summary.text("restarted_from", restarted_from);
  if (!written.empty()) summary.text("checkpoint", written);
}

std::uint64_t parameter_hash(const std::map<std::string, std::string>& parameters) {
  std::uint64_t h = fnv1a("", 0);
  for (const auto& [name, value] : parameters) {
    const std::string line = name + "=" + value + "\n";
    h = fnv1a(line.data(), line.size(), h);
  }
  return h;
}

fs::path previous_checkpoint(const fs::path& path) {
  return path.parent_path() / (path.stem().string() + ".previous" + path.extension().string());
}

std::uint64_t section_checksum(const char* data, std::size_t size) { return fnv1a(data, size); }

std::string checkpoint_preamble(const CheckpointIdentity& identity,
                                const std::vector<std::uint64_t>& sizes,
                                const std::vector<std::uint64_t>& checksums) {
  Header h;
  h.solver = identity.solver;
  h.hash = parameter_hash(identity.parameters);
  h.parameters = identity.parameters;
  h.ranks = static_cast<std::uint32_t>(sizes.size());
  h.sizes = sizes;
  h.checksums = checksums;
  Archive header = Archive::saving();
  transfer(header, h);
  const std::uint64_t header_length = header.bytes().size();
  const std::uint32_t format = kCheckpointFormat;
  std::string preamble(kMagic, kMagicLength);
  preamble.append(reinterpret_cast<const char*>(&format), sizeof format);
  preamble.append(reinterpret_cast<const char*>(&header_length), sizeof header_length);
  return preamble + header.bytes();
}

fs::path temporary_checkpoint(const fs::path& path) { return path.string() + ".tmp"; }

void write_checkpoint(const fs::path& path, const CheckpointIdentity& identity,
                      const std::vector<std::string>& sections) {
  std::vector<std::uint64_t> sizes, checksums;
  for (const std::string& s : sections) {
    sizes.push_back(s.size());
    checksums.push_back(section_checksum(s.data(), s.size()));
  }
  const std::string preamble = checkpoint_preamble(identity, sizes, checksums);
  const fs::path temporary = temporary_checkpoint(path);
  int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    throw OutputError("checkpoint: cannot create '" + temporary.string() +
                      "': " + std::strerror(errno));
  }
  try {
    write_all(fd, preamble.data(), preamble.size(), temporary);
    for (const std::string& s : sections) write_all(fd, s.data(), s.size(), temporary);
    if (::fsync(fd) != 0) {
      throw OutputError("checkpoint: cannot flush '" + temporary.string() +
                        "': " + std::strerror(errno));
    }
    if (::close(fd) != 0) {
      fd = -1;
      throw OutputError("checkpoint: cannot close '" + temporary.string() +
                        "': " + std::strerror(errno));
    }
  } catch (...) {  // the last complete checkpoint stays; the partial one goes
    if (fd >= 0) ::close(fd);
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  replace_checkpoint(path);
}

void replace_checkpoint(const fs::path& path) {
  const fs::path temporary = temporary_checkpoint(path);
  // Keep the checkpoint being replaced (a hard link: `path` itself never goes missing), then
  // replace it in one rename.
  if (fs::exists(path)) {
    const fs::path previous = previous_checkpoint(path);
    std::error_code error;
    fs::remove(previous, error);
    fs::create_hard_link(path, previous, error);
    if (error) fs::copy_file(path, previous, error);
    if (error) {
      fs::remove(previous, error);
      fs::remove(temporary, error);
      throw OutputError("checkpoint: cannot keep '" + path.string() + "' as '" + previous.string() +
                        "': " + error.message());
    }
  }
  std::error_code renamed;
  fs::rename(temporary, path, renamed);
  if (renamed) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw OutputError("checkpoint: cannot rename '" + temporary.string() + "' to '" +
                      path.string() + "': " + renamed.message());
  }
  const int dir = ::open(path.parent_path().empty() ? "." : path.parent_path().c_str(), O_RDONLY);
  if (dir >= 0) {
    ::fsync(dir);  // the rename itself on disk
    ::close(dir);
  }
}

std::string read_checkpoint(const fs::path& path, const CheckpointIdentity& expected,
                            unsigned rank) {
  const std::string name = "checkpoint '" + path.string() + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + name);
  char magic[kMagicLength];
  std::uint32_t format = 0;
  std::uint64_t header_length = 0;
  in.read(magic, kMagicLength);
  if (!in || std::memcmp(magic, kMagic, kMagicLength) != 0)
    throw InputError(name + " is not a RingFrag checkpoint");
  in.read(reinterpret_cast<char*>(&format), sizeof format);
  if (!in || format != kCheckpointFormat) {
    throw InputError(name + " has checkpoint format version " + std::to_string(format) +
                     "; this build reads version " + std::to_string(kCheckpointFormat) +
                     " only: rerun the case from the start");
  }
  in.read(reinterpret_cast<char*>(&header_length), sizeof header_length);
  std::string header_bytes(in ? header_length : 0, '\0');
  in.read(header_bytes.data(), static_cast<std::streamsize>(header_bytes.size()));
  if (!in) throw InputError(name + " is truncated (in its header)");
  Header h;
  Archive header = Archive::loading(std::move(header_bytes));
  transfer(header, h);
  header.expect_end(name);
  if (h.solver != expected.solver) {
    throw InputError(name + " was written by ringfrag-" + h.solver + ", not ringfrag-" +
                     expected.solver);
  }
  if (h.parameters == expected.parameters && h.hash != parameter_hash(h.parameters)) {
    throw InputError(name + " is damaged: its header's parameter hash does not match the " +
                     "parameters it lists; " + earlier_checkpoint_advice(path));
  }
  if (h.hash != parameter_hash(expected.parameters) || h.parameters != expected.parameters) {
    throw InputError(name + " is of another case (its effective parameters differ: " +
                     differences(h.parameters, expected.parameters) +
                     "); restart with the case file and --set options of the run that wrote it");
  }
  if (h.ranks != expected.ranks || h.sizes.size() != h.ranks || h.checksums.size() != h.ranks) {
    throw InputError(name + " was written by " + std::to_string(h.ranks) +
                     " MPI rank(s); restart it on " + std::to_string(h.ranks) + ", not " +
                     std::to_string(expected.ranks));
  }
  return read_section(in, path, h, rank, name);
}

}  // namespace ringfrag
