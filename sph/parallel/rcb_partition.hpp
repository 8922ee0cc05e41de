// Recursive coordinate bisection of the particles over the MPI ranks: Zoltan's RCB (Trilinos,
// Debian's libtrilinos-zoltan-dev), one part per rank.
//
// partition() computes the cuts from every rank's points and weights (the previous cuts seed
// the new ones: RCB_REUSE); the cuts are kept (KEEP_CUTS), so owner() (Zoltan_LB_Point_Assign)
// and ranks_overlapping() (Zoltan_LB_Box_Assign) answer for any point or box afterwards. Which
// rank owns a particle is decided by owner() alone (migration), and the box query finds the
// ranks that need it as a ghost.
#pragma once

#include <cstdint>
#include <vector>

struct Zoltan_Struct;

namespace ringfrag {
class Archive;
}

namespace ringfrag::sph {

class RcbPartition {
 public:
  /// `dim` coordinates per point (1, 2 or 3). Needs MPI initialised.
  explicit RcbPartition(int dim);
  ~RcbPartition();
  RcbPartition(const RcbPartition&) = delete;
  RcbPartition& operator=(const RcbPartition&) = delete;

  /// New cuts from this rank's points: coordinates[i * dim + d], a global id and a weight
  /// (cost) per point. Collective.
  void partition(const std::vector<double>& coordinates, const std::vector<std::uint64_t>& ids,
                 const std::vector<double>& weights);
  /// Rank whose region holds x (dim coordinates).
  int owner(const double* x) const;
  /// Ranks whose regions intersect the box [lower, upper] (dim coordinates each), into `ranks`.
  void ranks_overlapping(const double* lower, const double* upper, std::vector<int>& ranks) const;
  /// Whether the box [lower, upper] lies inside this rank's own region (no other rank's region
  /// can then intersect it; saves the box query for the particles far from a cut).
  bool inside_own_region(const double* lower, const double* upper) const;

  /// Saves or restores the cuts (a checkpoint, sph/checkpoint.cpp): Zoltan's own serialisation
  /// of its RCB state (Zoltan_Serialize: the cut tree, this rank's box, the coordinate
  /// transformation, the part-to-rank remap and the parameters), which is all a later
  /// owner(), ranks_overlapping() and partition() read of the earlier partitions (RCB_REUSE
  /// starts from the stored tree), and this rank's region. Not collective.
  void transfer(Archive& archive);

 private:
  int dim_;
  Zoltan_Struct* zoltan_ = nullptr;
  double own_lower_[3], own_upper_[3];  ///< this rank's region after the last partition
};

}  // namespace ringfrag::sph
