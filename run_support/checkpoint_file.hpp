// Checkpoint files of both solvers: a header saying what wrote the file, then one section per
// MPI rank (each an Archive's bytes, run_support/checkpoint_archive.hpp).
//
//   "RINGFRAGCKPT"         12 bytes, the file type
//   format version         uint32 (kCheckpointFormat); read before anything else
//   header length          uint64, then the header (an Archive): solver name, hash of the
//                          effective parameters, the parameters themselves, rank count, and
//                          each section's length and FNV-1a 64 checksum
//   sections               one per rank, in rank order
//
// A restart is refused (InputError, naming what differs) for another file type, format
// version, solver, case (effective parameters after --set and the command-line overrides) or
// rank count, and for a damaged file (checksum). docs/checkpoint.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "run_support/json_object.hpp"

namespace ringfrag {

class Parameters;

/// Raised with every change of what a checkpoint holds; older files are then refused.
/// 2: SPH profile with particle-steps; 3: the drivers store their outputs one by one;
/// 4: MaterialState holds the damage model's variables (damage_variables, two doubles) where it
/// held the DRf onset work (one double). 8: SPH particles carry the total-Lagrangian bond
/// fields (reference volume and h, bond reach, bonded flag, F, P K^-T). 9: MaterialState holds
/// the imperfection field's strength_factor. 10: SPH ghosts hold only the arrays a neighbour is
/// read for (the real particles' own arrays have n_real entries), and the neighbour candidate
/// lists are stored chunk by chunk. 11: with a material's viscosity reconstruction the ghosts
/// hold the velocity gradient too. 12: the FE tracers keep no point ids (their members come
/// from the reference configuration).
constexpr std::uint32_t kCheckpointFormat = 12;

/// What a checkpoint belongs to: a restart needs all of it to match.
struct CheckpointIdentity {
  std::string solver;                             ///< "sph" or "fem"
  std::map<std::string, std::string> parameters;  ///< effective case entries (see below)
  std::uint32_t ranks = 1;                        ///< MPI ranks, one section each
};

/// The identity of a run from its effective parameters (after --set and the command line's
/// overrides). Entries that cannot change the results are left out: `checkpoint interval`.
CheckpointIdentity checkpoint_identity(const std::string& solver,
                                       const std::map<std::string, std::string>& parameters,
                                       unsigned ranks);

/// `checkpoint interval` [s of simulated time] of the case file, shared by both solvers: a
/// checkpoint is written whenever the simulated time passes a multiple of it. Default 0: no
/// periodic checkpoints (a checkpoint of the 1:1 ring at the default resolution is tens of MB
/// and most runs take minutes; long runs set it, docs/checkpoint.md). SIGTERM / SIGINT write
/// one regardless (run_support/stop_signal.hpp).
double checkpoint_interval(const Parameters& parameters);

/// The time of the next periodic checkpoint after `time`: the first of interval, 2 interval, ...
/// (by repeated addition, so a restart schedules the same times) beyond it; infinite for
/// interval 0. A checkpoint is due at the first step boundary at or past it.
double next_checkpoint_time(double interval, double time);

/// Adds the summary.json entries of a run restarted from `restarted_from` ("restarted_from")
/// and of one stopped by a signal after writing `written` ("checkpoint"), each left out when
/// empty.
void add_checkpoint_entries(JsonObject& summary, const std::string& restarted_from,
                            const std::string& written);

/// FNV-1a 64 of "key=value\n" over the entries in order.
std::uint64_t parameter_hash(const std::map<std::string, std::string>& parameters);

/// Writes `sections` (one per rank) to `path` atomically: into temporary_checkpoint(path),
/// flushed to disk, then replace_checkpoint(path), so `path` is always a complete checkpoint.
/// The checkpoint it replaces is kept as previous_checkpoint(path). One process writes the
/// whole file (the FE model, and SPH on one rank); SPH on several ranks writes the same bytes
/// with every rank writing its own section (sph/parallel/checkpoint_io.hpp).
void write_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                      const std::vector<std::string>& sections);

/// The pieces of write_checkpoint for a writer that writes the sections itself.
/// FNV-1a 64 of a section: its checksum in the header.
std::uint64_t section_checksum(const char* data, std::size_t size);
/// Everything before the sections (file type, format version, header length, header) for
/// sections of these sizes and checksums, in rank order (one rank each).
std::string checkpoint_preamble(const CheckpointIdentity& identity,
                                const std::vector<std::uint64_t>& sizes,
                                const std::vector<std::uint64_t>& checksums);
/// PATH.tmp: where the checkpoint for `path` is written before it replaces `path`.
std::filesystem::path temporary_checkpoint(const std::filesystem::path& path);
/// Makes the complete temporary_checkpoint(path), already flushed to disk, the checkpoint at
/// `path` in one rename, after keeping the one it replaces as previous_checkpoint(path) (a
/// hard link, so `path` never goes missing). OutputError (the temporary removed, `path` and
/// the previous checkpoint as they were) if that fails.
void replace_checkpoint(const std::filesystem::path& path);

/// Section `rank` of the checkpoint at `path`, after checking it against `expected`.
std::string read_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& expected,
                            unsigned rank);

/// PATH_STEM.previous.EXT next to `path`.
std::filesystem::path previous_checkpoint(const std::filesystem::path& path);

}  // namespace ringfrag
