// The checkpoint of a distributed SPH run, written in parallel (docs/checkpoint.md, "Write
// path"): every rank writes its own section into the one file with MPI-IO, at its offset in the
// format of run_support/checkpoint_file.hpp, and rank 0 writes the header. The file has the same
// bytes as write_checkpoint given all the sections (so either reads the other's files), but no
// rank holds another rank's section and no count is capped at MPI's int: the sections' total
// is unlimited (64-bit offsets, calls of at most a chunk limit of bytes each).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "run_support/checkpoint_file.hpp"
#include "sph/parallel/ranks.hpp"

namespace ringfrag::sph {

/// Bytes to write at an offset of a file.
struct FilePiece {
  std::uint64_t offset = 0;
  const char* data = nullptr;
  std::uint64_t size = 0;
};

/// The most bytes one MPI-IO call of the checkpoint writer writes by default: 1 GiB, half of
/// MPI's int count limit (2^31 - 1), a round size well past where larger calls stop being faster.
constexpr std::uint64_t kDefaultChunkBytes = std::uint64_t(1) << 30;

/// The chunk limit of the checkpoint writer: kDefaultChunkBytes, unless the environment
/// variable RINGFRAG_CHECKPOINT_CHUNK_BYTES sets it. That is a test hook: a small limit writes
/// every section in many calls at many offsets, the path a section over 1 GiB takes
/// (sph_parallel.checkpoint_chunked_restart). InputError unless it is a whole number of bytes
/// in [1, 2^31 - 1].
std::uint64_t checkpoint_chunk_bytes();

/// Writes every rank's `pieces` into the file at `path`, created if missing and made exactly
/// `size` bytes long (zeros, holes in the file, where no piece lies; nothing of an earlier file
/// remains). MPI-IO on MPI_COMM_WORLD: MPI_File_open, MPI_File_set_size,
/// MPI_File_write_at_all at 64-bit offsets (MPI_Offset) in calls of at most `chunk_bytes`
/// bytes (every rank makes as many calls as the rank with the most, the extra ones empty,
/// because each call is collective), MPI_File_sync (the bytes are on disk) and MPI_File_close.
/// Collective, on several ranks only (it needs MPI initialised); OutputError on every rank,
/// with the message of the lowest failing rank, if it fails on any.
void write_pieces(const std::filesystem::path& path, std::uint64_t size,
                  const std::vector<FilePiece>& pieces, std::uint64_t chunk_bytes,
                  const Ranks& ranks);

/// write_checkpoint of a distributed run, this rank giving its own `section`: the sections'
/// lengths and checksums are exchanged (16 bytes per rank), every rank writes its section at its
/// offset (after the header and the sections of the ranks below it) and rank 0 the header,
/// into temporary_checkpoint(path) by write_pieces; then rank 0 replaces the checkpoint by it
/// (replace_checkpoint: the previous one kept). Collective; OutputError on every rank if a step
/// fails on any (the temporary removed, the checkpoint and the previous one as they were).
/// Returns the sections' sizes in rank order [bytes].
std::vector<std::uint64_t> write_checkpoint_in_parallel(const std::filesystem::path& path,
                                                        const CheckpointIdentity& identity,
                                                        const std::string& section,
                                                        const Ranks& ranks);

}  // namespace ringfrag::sph
