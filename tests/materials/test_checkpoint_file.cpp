// Checkpoint archive and file (shared_materials/checkpoint_*): values come back bit for bit,
// the file replaces its predecessor atomically and keeps it, and a checkpoint that does not
// belong to the run is refused with a message naming why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "run_support/checkpoint_archive.hpp"
#include "run_support/checkpoint_file.hpp"
#include "run_support/material_state_archive.hpp"
#include "test_support.hpp"

namespace ringfrag {
namespace {

namespace fs = std::filesystem;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CheckpointArchive, MaterialStateAndContainersComeBackBitForBit) {
  MaterialState s;
  s.deviatoric_stress << 1.0 / 3.0, 2e8, -0.0, 4, 5, 6, 7, 8, std::nextafter(1.0, 2.0);
  s.plastic_strain = 0.1 + 0.2;  // not representable exactly: the bits must survive
  s.damage = 0.7;
  s.damage_variables = {-1.0, 0.7 + 0.1};  // a damage model's own history (DRf: W_crit)
  s.lighting_time = -std::numeric_limits<double>::infinity();
  s.failed = true;
  std::vector<MaterialState> states(3, s);
  std::array<Tensor3, 2> stresses = {Tensor3::Identity() * M_PI, Tensor3::Constant(-1e-300)};
  std::map<std::string, std::string> entries = {{"steel/damage", "LEf"}, {"dx", "3e-3"}};
  std::vector<std::pair<double, std::string>> series = {{1e-6, "mesh_0001.pvtu"}};
  std::string text = "time_s,x\n0,1\n";

  Archive out = Archive::saving();
  out.io(states);
  out.io(stresses);
  out.io(entries);
  out.io(series);
  out.io(text);

  std::vector<MaterialState> states_in;
  std::array<Tensor3, 2> stresses_in;
  std::map<std::string, std::string> entries_in;
  std::vector<std::pair<double, std::string>> series_in;
  std::string text_in;
  Archive in = Archive::loading(out.bytes());
  in.io(states_in);
  in.io(stresses_in);
  in.io(entries_in);
  in.io(series_in);
  in.io(text_in);
  in.expect_end("test");

  ASSERT_EQ(states_in.size(), 3u);
  for (int k = 0; k < 9; ++k)
    EXPECT_TRUE(same_bits(states_in[2].deviatoric_stress(k), s.deviatoric_stress(k)));
  EXPECT_TRUE(std::signbit(states_in[0].deviatoric_stress(0, 2)));  // -0 stays -0
  EXPECT_TRUE(same_bits(states_in[1].plastic_strain, s.plastic_strain));
  EXPECT_EQ(states_in[1].lighting_time, s.lighting_time);
  for (std::size_t k = 0; k < kDamageVariableCount; ++k)
    EXPECT_TRUE(same_bits(states_in[2].damage_variables[k], s.damage_variables[k]));
  EXPECT_TRUE(states_in[0].failed);
  EXPECT_EQ(stresses_in[0], stresses[0]);
  EXPECT_EQ(stresses_in[1], stresses[1]);
  EXPECT_EQ(entries_in, entries);
  EXPECT_EQ(series_in, series);
  EXPECT_EQ(text_in, text);
}

TEST(CheckpointArchive, ReadingPastTheEndOrLeavingBytesIsAnError) {
  Archive out = Archive::saving();
  double x = 1;
  out.io(x);
  Archive short_read = Archive::loading(out.bytes());
  double y = 0;
  short_read.io(y);
  EXPECT_NE(test::error_message([&] { short_read.io(y); }).find("ends before"), std::string::npos);
  // 1.0's bits read as an element count: refused before allocating.
  Archive bad_count = Archive::loading(out.bytes());
  std::vector<double> v;
  EXPECT_NE(test::error_message([&] { bad_count.io(v); }).find("claims more elements"),
            std::string::npos);
  Archive left_over = Archive::loading(out.bytes() + "extra");
  left_over.io(x);
  EXPECT_NE(test::error_message([&] { left_over.expect_end("file"); }).find("left over"),
            std::string::npos);
}

class CheckpointFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("ringfrag_checkpoint_test_" +
           std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    path = dir / "checkpoint.bin";
    identity = checkpoint_identity("sph", {{"scene", "ring"}, {"steel/damage", "LEf"}}, 2);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir, path;
  CheckpointIdentity identity;
};

TEST_F(CheckpointFileTest, EachRankReadsItsSectionAndThePreviousFileIsKept) {
  write_checkpoint(path, identity, {"first rank 0", "first rank 1"});
  write_checkpoint(path, identity, {"second rank 0", "second rank 1!"});
  EXPECT_EQ(read_checkpoint(path, identity, 0), "second rank 0");
  EXPECT_EQ(read_checkpoint(path, identity, 1), "second rank 1!");
  EXPECT_EQ(read_checkpoint(previous_checkpoint(path), identity, 1), "first rank 1");
  EXPECT_EQ(previous_checkpoint(path).filename(), "checkpoint.previous.bin");
  // A write killed half-way leaves only a partial temporary file: the checkpoint is intact.
  std::ofstream(path.string() + ".tmp") << "RINGFRAGCK";
  EXPECT_EQ(read_checkpoint(path, identity, 0), "second rank 0");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp.tmp"));
}

TEST_F(CheckpointFileTest, ACheckpointOfAnotherRunIsRefusedNamingWhy) {
  write_checkpoint(path, identity, {"a", "b"});
  auto refusal = [&](const CheckpointIdentity& other) {
    return test::error_message([&] { read_checkpoint(path, other, 0); });
  };
  CheckpointIdentity other_case = identity;
  other_case.parameters["steel/damage"] = "none";
  EXPECT_NE(refusal(other_case).find("'steel/damage': 'LEf' in the checkpoint, 'none' here"),
            std::string::npos);
  CheckpointIdentity ranks = identity;
  ranks.ranks = 1;
  EXPECT_NE(refusal(ranks).find("written by 2 MPI rank(s); restart it on 2, not 1"),
            std::string::npos);
  CheckpointIdentity solver = identity;
  solver.solver = "fem";
  EXPECT_NE(refusal(solver).find("written by ringfrag-sph, not ringfrag-fem"), std::string::npos);
  // The checkpoint interval does not change the results: not part of the identity.
  const CheckpointIdentity interval = checkpoint_identity(
      "sph", {{"scene", "ring"}, {"steel/damage", "LEf"}, {"checkpoint interval", "1e-6"}}, 2);
  EXPECT_EQ(read_checkpoint(path, interval, 0), "a");

  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto write_bytes = [&](const std::string& b) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
  };
  std::string version = bytes;
  version[12] = static_cast<char>(kCheckpointFormat + 1);
  write_bytes(version);
  EXPECT_NE(refusal(identity).find("this build reads version"), std::string::npos);
  std::string damaged = bytes;
  damaged.back() ^= 0x01;
  write_bytes(damaged);
  EXPECT_EQ(read_checkpoint(path, identity, 0), "a");  // rank 0's section is intact
  EXPECT_NE(test::error_message([&] { read_checkpoint(path, identity, 1); }).find("is damaged"),
            std::string::npos);
  write_bytes(bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(test::error_message([&] { read_checkpoint(path, identity, 1); }).find("truncated"),
            std::string::npos);
  write_bytes("not a checkpoint at all");
  EXPECT_NE(refusal(identity).find("not a RingFrag checkpoint"), std::string::npos);
}

TEST_F(CheckpointFileTest, SectionsLongerThanTheFileAreRefusedBeforeReading) {
  // A header claiming sections of 2^60 bytes (and 2^64 - 1: the sum wraps around): refused as
  // truncated from the file's size, not read into (or allocated in) memory.
  for (std::uint64_t huge : {std::uint64_t(1) << 60, ~std::uint64_t(0)}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        << checkpoint_preamble(identity, {huge, 2}, {0, section_checksum("ab", 2)}) << "ab";
    for (unsigned rank : {0u, 1u}) {
      EXPECT_NE(test::error_message([&] {
                  read_checkpoint(path, identity, rank);
                }).find("is truncated (in the section of rank " + std::to_string(rank)),
                std::string::npos);
    }
  }
  // The preamble and the sections are the serial writer's file.
  write_checkpoint(path, identity, {"a", "bc"});
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, checkpoint_preamble(identity, {1, 2},
                                       {section_checksum("a", 1), section_checksum("bc", 2)}) +
                       "abc");
}

TEST(CheckpointSchedule, MultiplesOfTheIntervalAtTheStepsPastThem) {
  EXPECT_TRUE(std::isinf(next_checkpoint_time(0.0, 1.0)));
  EXPECT_DOUBLE_EQ(next_checkpoint_time(0.1, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(next_checkpoint_time(0.1, 0.1), 0.2);  // a checkpoint at 0.1: next at 0.2
  EXPECT_NEAR(next_checkpoint_time(0.1, 0.25), 0.3, 1e-15);
  // Stepping with dt = 0.03 and checkpointing whenever due, as the drivers do: one checkpoint
  // per multiple of 0.1, at the first step at or past it.
  double next = next_checkpoint_time(0.1, 0.0), t = 0;
  std::vector<double> written;
  for (int step = 1; step <= 34; ++step) {
    t = 0.03 * step;
    if (t >= next * (1 - 1e-12)) {
      written.push_back(t);
      next = next_checkpoint_time(0.1, t);
    }
  }
  ASSERT_EQ(written.size(), 10u);  // 0.1, 0.2, ..., 1.0 (t = 1.02 is step 34)
  for (std::size_t k = 0; k < written.size(); ++k) {
    EXPECT_GE(written[k], 0.1 * (k + 1) * (1 - 1e-12)) << k;
    EXPECT_LT(written[k], 0.1 * (k + 1) + 0.03) << k;
  }
}

}  // namespace
}  // namespace ringfrag
