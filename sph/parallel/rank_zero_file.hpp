// An output file written by rank 0 only (history.csv, fragments.csv, summary.json, ...): on the
// other ranks the stream discards what is written to it, so every rank runs the same driver code.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "run_support/atomic_file.hpp"
#include "run_support/checkpoint_archive.hpp"
#include "sph/parallel/ranks.hpp"

namespace ringfrag::sph {

class RankZeroFile {
 public:
  RankZeroFile(const Ranks& ranks, std::filesystem::path path) {
    if (ranks.root()) file_.emplace(std::move(path));
  }
  std::ostream& stream() { return file_ ? static_cast<std::ostream&>(file_->stream()) : discard_; }
  void commit() {
    if (file_) file_->commit();
  }
  /// What has been written so far (empty on the other ranks).
  std::string contents() { return file_ ? file_->contents() : std::string(); }
  /// Saves the text written so far into a checkpoint, or appends the saved text on loading.
  void transfer(Archive& a) {
    std::string text = contents();
    a.io(text);
    if (a.is_loading()) stream() << text;
  }

 private:
  std::optional<AtomicFile> file_;
  std::ostream discard_{nullptr};  ///< no buffer: writes set badbit and are dropped
};

}  // namespace ringfrag::sph
