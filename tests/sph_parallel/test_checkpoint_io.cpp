// The parallel checkpoint writer (sph/parallel/checkpoint_io.hpp) on 2 MPI ranks:
//
//   mpirun -np 2 ringfrag-checkpoint-io-tests WORK_DIR
//
// Every test runs on both ranks (the writer is collective). Independent values: the bytes
// each rank gave the writer (regenerated from a seed, so rank 0 can check rank 1's too) and the
// serial writer's file (write_checkpoint, the format's reference writer on one process).
// - the file is byte for byte the serial writer's for the same sections, written in calls of
//   4,096 bytes (the chunk limit's test hook), over a stale longer temporary file; each rank
//   reads its section back; the previous checkpoint is kept;
// - 64-bit offsets: pieces at 3 GiB and past 4 GiB (2^32) of a sparse file (the holes take no
//   disk, the test no memory), in calls of 4,096 bytes, read back byte for byte and by
//   checksum; a checkpoint whose rank 0 section is 5 GiB (a hole) gives rank 1 its section,
//   read after a seek past 2^32;
// - a failure on one rank only (its chunk limit unreadable) or on all (a missing directory)
//   is raised on both, the checkpoint left as it was.
#include <gtest/gtest.h>
#include <mpi.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_support/checkpoint_file.hpp"
#include "shared_materials/parameters.hpp"
#include "sph/parallel/checkpoint_io.hpp"
#include "sph/parallel/ranks.hpp"

namespace ringfrag::sph {
namespace {

namespace fs = std::filesystem;

fs::path work_dir;  // the command line's, shared by the ranks

const Ranks& ranks() { return Ranks::world(); }

/// `n` pseudo-random bytes from `seed` (splitmix64): the same on every rank.
std::string bytes(std::uint64_t seed, std::size_t n) {
  std::string out(n, '\0');
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    out[i] = static_cast<char>(z ^ (z >> 31));
  }
  return out;
}

/// Rank r's section of checkpoint `generation`: sizes that are no multiple of the chunk limit
/// and differ between the ranks (so the ranks make different numbers of calls).
std::string section(int generation, int rank) {
  return bytes(1000 * generation + rank, 100003 + 77777 * rank + 10 * generation);
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string read_at(const fs::path& path, std::uint64_t offset, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  std::string out(n, '\0');
  in.read(out.data(), static_cast<std::streamsize>(n));
  return in ? out : std::string("<short read>");
}

class CheckpointIo : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(ranks().size(), 2) << "run under mpirun -np 2";
    dir = work_dir / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    if (ranks().root()) {
      fs::remove_all(dir);
      fs::create_directories(dir);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    identity = checkpoint_identity("sph", {{"scene", "ring"}, {"dx", "3e-3"}}, 2);
    setenv("RINGFRAG_CHECKPOINT_CHUNK_BYTES", "4096", 1);
  }
  void TearDown() override {
    unsetenv("RINGFRAG_CHECKPOINT_CHUNK_BYTES");
    MPI_Barrier(MPI_COMM_WORLD);
    if (ranks().root()) fs::remove_all(dir);
  }
  fs::path dir;
  CheckpointIdentity identity;
};

TEST_F(CheckpointIo, TheSerialWritersBytesInChunksAndThePreviousCheckpointKept) {
  const fs::path parallel = dir / "checkpoint.bin", serial = dir / "serial.bin";
  if (ranks().root()) std::ofstream(temporary_checkpoint(parallel)) << std::string(1 << 20, 'x');
  MPI_Barrier(MPI_COMM_WORLD);
  for (int generation = 1; generation <= 2; ++generation) {
    const std::vector<std::uint64_t> sizes = write_checkpoint_in_parallel(
        parallel, identity, section(generation, ranks().rank()), ranks());
    EXPECT_EQ(sizes, (std::vector<std::uint64_t>{section(generation, 0).size(),
                                                 section(generation, 1).size()}));
  }
  if (ranks().root()) write_checkpoint(serial, identity, {section(2, 0), section(2, 1)});
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string expected = file_bytes(serial);
  EXPECT_GT(expected.size(), 2 * 100000u);
  EXPECT_TRUE(file_bytes(parallel) == expected) << "not the serial writer's bytes";
  EXPECT_FALSE(fs::exists(temporary_checkpoint(parallel)));
  const unsigned rank = static_cast<unsigned>(ranks().rank());
  EXPECT_TRUE(read_checkpoint(parallel, identity, rank) == section(2, ranks().rank()));
  EXPECT_TRUE(read_checkpoint(previous_checkpoint(parallel), identity, rank) ==
              section(1, ranks().rank()));
  // The serial writer's file read by every rank: files written either way restart either way.
  EXPECT_TRUE(read_checkpoint(serial, identity, rank) == section(2, ranks().rank()));
}

TEST_F(CheckpointIo, PiecesPastFourGiBInASparseFileComeBack) {
  const fs::path path = dir / "sparse.bin";
  constexpr std::uint64_t GiB = std::uint64_t(1) << 30;
  // Rank 0: a piece near the start and one past 2^31 (3 GiB); rank 1: one past 2^32.
  const std::vector<std::uint64_t> offsets[2] = {{1000, 3 * GiB + 12345}, {5 * GiB + 7}};
  const std::vector<std::size_t> lengths[2] = {{5000, 10001}, {30001}};
  const std::uint64_t size = 5 * GiB + 7 + 30001 + 100;
  std::vector<std::string> data[2];
  for (int r = 0; r < 2; ++r) {
    for (std::size_t k = 0; k < offsets[r].size(); ++k)
      data[r].push_back(bytes(10 * r + k, lengths[r][k]));
  }
  const int me = ranks().rank();
  std::vector<FilePiece> pieces;
  for (std::size_t k = 0; k < offsets[me].size(); ++k)
    pieces.push_back({offsets[me][k], data[me][k].data(), data[me][k].size()});
  write_pieces(path, size, pieces, 4096, ranks());
  EXPECT_EQ(fs::file_size(path), size);
  struct stat s {};
  ASSERT_EQ(::stat(path.c_str(), &s), 0);
  EXPECT_LT(static_cast<std::uint64_t>(s.st_blocks) * 512, 16u << 20) << "not sparse";
  for (int r = 0; r < 2; ++r) {  // both ranks check both ranks' pieces
    for (std::size_t k = 0; k < offsets[r].size(); ++k) {
      const std::string back = read_at(path, offsets[r][k], data[r][k].size());
      EXPECT_EQ(section_checksum(back.data(), back.size()),
                section_checksum(data[r][k].data(), data[r][k].size()))
          << "rank " << r << " piece " << k << " at " << offsets[r][k];
      EXPECT_TRUE(back == data[r][k]);
    }
  }
  EXPECT_EQ(read_at(path, 4 * GiB, 64), std::string(64, '\0'));  // a hole
  EXPECT_EQ(read_at(path, size - 100, 100), std::string(100, '\0'));
}

TEST_F(CheckpointIo, ASectionPastFourGiBIsReadBack) {
  // The layout write_checkpoint_in_parallel makes, with rank 0's section a 5 GiB hole (not
  // read back: that would take 5 GiB of memory): rank 1 reads its own after a seek past 2^32.
  const fs::path path = dir / "checkpoint.bin";
  const std::uint64_t big = std::uint64_t(5) << 30;
  const std::string mine = bytes(7, 20011);
  const std::string preamble = checkpoint_preamble(identity, {big, mine.size()},
                                                   {0, section_checksum(mine.data(), mine.size())});
  std::vector<FilePiece> pieces;
  if (ranks().root()) pieces.push_back({0, preamble.data(), preamble.size()});
  if (!ranks().root()) pieces.push_back({preamble.size() + big, mine.data(), mine.size()});
  write_pieces(path, preamble.size() + big + mine.size(), pieces, 4096, ranks());
  EXPECT_TRUE(read_checkpoint(path, identity, 1) == mine);
}

TEST_F(CheckpointIo, AFailureOnOneRankOrAllIsRaisedOnAll) {
  const fs::path path = dir / "checkpoint.bin";
  const int me = ranks().rank();
  write_checkpoint_in_parallel(path, identity, section(1, me), ranks());
  const std::string before = file_bytes(path);
  if (me == 1) setenv("RINGFRAG_CHECKPOINT_CHUNK_BYTES", "0", 1);  // rank 1 only
  std::string message;
  try {
    write_checkpoint_in_parallel(path, identity, section(2, me), ranks());
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("RINGFRAG_CHECKPOINT_CHUNK_BYTES = '0'"), std::string::npos) << message;
  setenv("RINGFRAG_CHECKPOINT_CHUNK_BYTES", "4096", 1);
  message.clear();
  try {
    write_checkpoint_in_parallel(dir / "missing" / "checkpoint.bin", identity, section(2, me),
                                 ranks());
  } catch (const OutputError& e) {  // an OutputError on every rank: exit status 4
    message = e.what();
  }
  EXPECT_NE(message.find("cannot create '" + (dir / "missing").string()), std::string::npos)
      << message;
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_TRUE(file_bytes(path) == before);
  EXPECT_FALSE(fs::exists(previous_checkpoint(path)));
}

}  // namespace
}  // namespace ringfrag::sph

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: mpirun -np 2 %s WORK_DIR\n", argv[0]);
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  ringfrag::sph::work_dir = argv[1];
  const int failed = RUN_ALL_TESTS();
  int any = 0;  // a failure on either rank fails the program on both
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
