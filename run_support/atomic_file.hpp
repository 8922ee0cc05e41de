// Output files that are complete or absent: written under a temporary name and renamed when
// complete. Shared by both solvers' drivers (sph/run.cpp, fem/run.cpp).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "shared_materials/parameters.hpp"

namespace ringfrag {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path)
      : path_(std::move(path)), temporary_(path_.string() + ".tmp") {
    out_.open(temporary_);
    if (!out_) throw InputError("cannot write '" + path_.string() + "'");
    out_.precision(10);
  }
  std::ofstream& stream() { return out_; }
  /// Everything written so far (a checkpoint stores it, run_support/checkpoint_file.hpp).
  std::string contents() {
    out_.flush();
    std::ifstream in(temporary_, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void commit() {
    out_.close();
    std::filesystem::rename(temporary_, path_);
  }

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream out_;
};

}  // namespace ringfrag
