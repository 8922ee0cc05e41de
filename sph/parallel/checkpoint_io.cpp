#include "sph/parallel/checkpoint_io.hpp"

#include <mpi.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <limits>

#include "shared_materials/parameters.hpp"

namespace ringfrag::sph {
namespace {

namespace fs = std::filesystem;

std::string mpi_error(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, static_cast<std::size_t>(length));
}

/// `pieces` cut into the calls that write them, each of at most `chunk_bytes`, in order.
std::vector<FilePiece> calls_of(const std::vector<FilePiece>& pieces, std::uint64_t chunk_bytes,
                                const fs::path& path) {
  const std::uint64_t largest_offset = std::numeric_limits<MPI_Offset>::max();
  std::vector<FilePiece> calls;
  for (const FilePiece& p : pieces) {
    if (p.offset > largest_offset || p.size > largest_offset - p.offset)
      throw OutputError("checkpoint: '" + path.string() + "' would exceed MPI's largest offset");
    for (std::uint64_t done = 0; done < p.size; done += chunk_bytes)
      calls.push_back({p.offset + done, p.data + done, std::min(chunk_bytes, p.size - done)});
  }
  return calls;
}

/// The file, opened by every rank; OutputError on every rank if any cannot open it. A rank
/// that did open it while another could not leaves its handle open: closing is collective
/// (it would wait for the rank without one), and the OutputError ends the run.
MPI_File open_on_every_rank(const fs::path& path, const Ranks& ranks) {
  MPI_File file = MPI_FILE_NULL;
  on_every_rank(ranks, [&]() {
    const int code = MPI_File_open(MPI_COMM_WORLD, path.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY,
                                   MPI_INFO_NULL, &file);
    if (code != MPI_SUCCESS) {
      throw OutputError("checkpoint: cannot create '" + path.string() + "': " + mpi_error(code));
    }
  });
  // Errors come back as codes (MPI's default for files, made sure of here): each is turned
  // into an OutputError, raised after the collective calls every rank makes.
  MPI_File_set_errhandler(file, MPI_ERRORS_RETURN);
  return file;
}

}  // namespace

std::uint64_t checkpoint_chunk_bytes() {
  const char* text = std::getenv("RINGFRAG_CHECKPOINT_CHUNK_BYTES");
  if (text == nullptr || *text == '\0') return kDefaultChunkBytes;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text, &end, 10);
  const std::uint64_t largest = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  if (*end != '\0' || errno != 0 || *text == '-' || value < 1 || value > largest) {
    throw InputError("RINGFRAG_CHECKPOINT_CHUNK_BYTES = '" + std::string(text) +
                     "' is not a whole number of bytes in [1, " + std::to_string(largest) + "]");
  }
  return value;
}

void write_pieces(const fs::path& path, std::uint64_t size, const std::vector<FilePiece>& pieces,
                  std::uint64_t chunk_bytes, const Ranks& ranks) {
  std::vector<FilePiece> calls;
  on_every_rank(ranks, [&]() { calls = calls_of(pieces, chunk_bytes, path); });
  MPI_File file = open_on_every_rank(path, ranks);
  // This rank's first failure. After one, the rank writes nothing more but still makes every
  // collective call the others make, so that none of them waits for it.
  std::string error;
  auto check = [&](int code, const std::string& action) {
    if (code != MPI_SUCCESS && error.empty()) {
      error = "checkpoint: cannot " + action + " '" + path.string() + "': " + mpi_error(code);
    }
  };
  check(MPI_File_set_size(file, 0), "truncate");  // then the holes are zeros
  check(MPI_File_set_size(file, static_cast<MPI_Offset>(size)), "extend");
  const std::uint64_t n_calls = ranks.max(static_cast<std::uint64_t>(calls.size()));
  for (std::uint64_t k = 0; k < n_calls; ++k) {
    const FilePiece call = k < calls.size() && error.empty() ? calls[k] : FilePiece{};
    const int count = static_cast<int>(call.size);  // at most chunk_bytes <= INT_MAX
    MPI_Status status;
    check(MPI_File_write_at_all(file, static_cast<MPI_Offset>(call.offset), call.data, count,
                                MPI_BYTE, &status),
          "write");
    int written = count;
    MPI_Get_count(&status, MPI_BYTE, &written);
    if (error.empty() && written != count) {
      error = "checkpoint: cannot write '" + path.string() + "': " + std::to_string(written) +
              " of " + std::to_string(count) + " bytes written";
    }
  }
  check(MPI_File_sync(file), "flush");
  check(MPI_File_close(&file), "close");
  on_every_rank(ranks, [&]() {
    if (!error.empty()) throw OutputError(error);
  });
}

std::vector<std::uint64_t> write_checkpoint_in_parallel(const fs::path& path,
                                                        const CheckpointIdentity& identity,
                                                        const std::string& section,
                                                        const Ranks& ranks) {
  const std::vector<std::uint64_t> entries =
      ranks.all_gather({section.size(), section_checksum(section.data(), section.size())});
  std::vector<std::uint64_t> sizes, checksums;
  for (std::size_t k = 0; k + 1 < entries.size(); k += 2) {
    sizes.push_back(entries[k]);
    checksums.push_back(entries[k + 1]);
  }
  // Every rank builds the same header (its length places the sections); rank 0 writes it.
  const std::string preamble = checkpoint_preamble(identity, sizes, checksums);
  std::uint64_t offset = preamble.size(), total = preamble.size();
  for (int r = 0; r < ranks.size(); ++r) {
    if (r < ranks.rank()) offset += sizes[r];
    total += sizes[r];
  }
  std::vector<FilePiece> pieces;
  if (ranks.root()) pieces.push_back({0, preamble.data(), preamble.size()});
  pieces.push_back({offset, section.data(), section.size()});
  std::uint64_t chunk_bytes = 0;
  on_every_rank(ranks, [&]() { chunk_bytes = checkpoint_chunk_bytes(); });
  const fs::path temporary = temporary_checkpoint(path);
  try {
    write_pieces(temporary, total, pieces, chunk_bytes, ranks);
  } catch (const OutputError&) {  // raised on every rank: the partial file goes
    std::error_code ignored;
    if (ranks.root()) fs::remove(temporary, ignored);
    throw;
  }
  // As the serial writer: the previous checkpoint kept, then one rename (checkpoint_file.cpp).
  on_every_rank(ranks, [&]() {
    if (ranks.root()) replace_checkpoint(path);
  });
  return sizes;
}

}  // namespace ringfrag::sph
