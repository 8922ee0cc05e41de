#include "sph/parallel/rcb_partition.hpp"

#include <mpi.h>
#include <zoltan.h>

#include <stdexcept>
#include <string>

#include "run_support/checkpoint_archive.hpp"

namespace ringfrag::sph {
namespace {

/// What the Zoltan query callbacks read during one partition() call.
struct Points {
  int dim;
  const std::vector<double>* coordinates;
  const std::vector<std::uint64_t>* ids;
  const std::vector<double>* weights;
};

int count_points(void* data, int* error) {
  *error = ZOLTAN_OK;
  return static_cast<int>(static_cast<Points*>(data)->ids->size());
}

void list_points(void* data, int, int, ZOLTAN_ID_PTR global, ZOLTAN_ID_PTR local, int weight_dim,
                 float* weights, int* error) {
  const Points& p = *static_cast<Points*>(data);
  for (std::size_t i = 0; i < p.ids->size(); ++i) {
    global[i] = static_cast<ZOLTAN_ID_TYPE>((*p.ids)[i]);
    local[i] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (weight_dim > 0) weights[i] = static_cast<float>((*p.weights)[i]);
  }
  *error = ZOLTAN_OK;
}

int point_dimension(void* data, int* error) {
  *error = ZOLTAN_OK;
  return static_cast<Points*>(data)->dim;
}

void point_coordinates(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR local, int dim,
                       double* out, int* error) {
  const Points& p = *static_cast<Points*>(data);
  for (int i = 0; i < count; ++i) {
    for (int d = 0; d < dim; ++d) out[i * dim + d] = (*p.coordinates)[local[i] * dim + d];
  }
  *error = ZOLTAN_OK;
}

void check(int status, const char* what) {
  if (status != ZOLTAN_OK && status != ZOLTAN_WARN) {
    throw std::runtime_error(std::string("Zoltan: ") + what + " failed (status " +
                             std::to_string(status) + ")");
  }
}

}  // namespace

RcbPartition::RcbPartition(int dim) : dim_(dim) {
  if (dim < 1 || dim > 3) throw std::invalid_argument("RcbPartition: dimension must be 1, 2 or 3");
  static bool initialised = false;
  if (!initialised) {
    float version = 0;
    check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
    initialised = true;
  }
  zoltan_ = Zoltan_Create(MPI_COMM_WORLD);
  if (!zoltan_) throw std::runtime_error("Zoltan: Zoltan_Create failed");
  Zoltan_Set_Param(zoltan_, "DEBUG_LEVEL", "0");
  Zoltan_Set_Param(zoltan_, "LB_METHOD", "RCB");
  Zoltan_Set_Param(zoltan_, "NUM_GID_ENTRIES", "1");
  Zoltan_Set_Param(zoltan_, "NUM_LID_ENTRIES", "1");
  Zoltan_Set_Param(zoltan_, "OBJ_WEIGHT_DIM", "1");
  Zoltan_Set_Param(zoltan_, "RETURN_LISTS", "NONE");  // ownership comes from owner()
  Zoltan_Set_Param(zoltan_, "KEEP_CUTS", "1");        // for the point and box queries
  Zoltan_Set_Param(zoltan_, "RCB_REUSE", "1");        // the previous cuts seed a repartition
  Zoltan_Set_Param(zoltan_, "IMBALANCE_TOL", "1.02");
  for (int d = 0; d < 3; ++d) own_lower_[d] = own_upper_[d] = 0;
}

RcbPartition::~RcbPartition() { Zoltan_Destroy(&zoltan_); }

void RcbPartition::partition(const std::vector<double>& coordinates,
                             const std::vector<std::uint64_t>& ids,
                             const std::vector<double>& weights) {
  Points points{dim_, &coordinates, &ids, &weights};
  Zoltan_Set_Num_Obj_Fn(zoltan_, count_points, &points);
  Zoltan_Set_Obj_List_Fn(zoltan_, list_points, &points);
  Zoltan_Set_Num_Geom_Fn(zoltan_, point_dimension, &points);
  Zoltan_Set_Geom_Multi_Fn(zoltan_, point_coordinates, &points);
  int changes = 0, gid_entries = 0, lid_entries = 0, n_import = 0, n_export = 0;
  ZOLTAN_ID_PTR import_global = nullptr, import_local = nullptr, export_global = nullptr,
                export_local = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr,
      *export_parts = nullptr;
  check(Zoltan_LB_Partition(zoltan_, &changes, &gid_entries, &lid_entries, &n_import,
                            &import_global, &import_local, &import_procs, &import_parts, &n_export,
                            &export_global, &export_local, &export_procs, &export_parts),
        "Zoltan_LB_Partition (RCB)");
  Zoltan_LB_Free_Part(&import_global, &import_local, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_global, &export_local, &export_procs, &export_parts);
  int rank = 0, ndim = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  check(Zoltan_RCB_Box(zoltan_, rank, &ndim, &own_lower_[0], &own_lower_[1], &own_lower_[2],
                       &own_upper_[0], &own_upper_[1], &own_upper_[2]),
        "Zoltan_RCB_Box");
}

int RcbPartition::owner(const double* x) const {
  double point[3] = {0, 0, 0};
  for (int d = 0; d < dim_; ++d) point[d] = x[d];
  int rank = -1;
  check(Zoltan_LB_Point_Assign(zoltan_, point, &rank), "Zoltan_LB_Point_Assign");
  return rank;
}

void RcbPartition::ranks_overlapping(const double* lower, const double* upper,
                                     std::vector<int>& ranks) const {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int d = 0; d < dim_; ++d) {
    lo[d] = lower[d];
    hi[d] = upper[d];
  }
  int size = 1, count = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ranks.resize(static_cast<std::size_t>(size));
  check(
      Zoltan_LB_Box_Assign(zoltan_, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], ranks.data(), &count),
      "Zoltan_LB_Box_Assign");
  ranks.resize(static_cast<std::size_t>(count));
}

bool RcbPartition::inside_own_region(const double* lower, const double* upper) const {
  for (int d = 0; d < dim_; ++d) {
    if (!(lower[d] > own_lower_[d] && upper[d] < own_upper_[d])) return false;
  }
  return true;
}

void RcbPartition::transfer(Archive& a) {
  std::string state;
  if (!a.is_loading()) {
    state.resize(Zoltan_Serialize_Size(zoltan_));
    check(Zoltan_Serialize(zoltan_, state.size(), state.data()), "Zoltan_Serialize");
  }
  a.io(state);
  a.io(own_lower_);
  a.io(own_upper_);
  if (!a.is_loading()) return;
  // Into this structure: Zoltan_Deserialize first sets LB_METHOD, which frees the RCB state
  // there (the set-up's first partition). Not collective: a rank whose section fails to load
  // can still tell the others (sph/checkpoint.cpp).
  const int status = Zoltan_Deserialize(zoltan_, state.size(), state.data());
  if (status != ZOLTAN_OK && status != ZOLTAN_WARN) {
    throw InputError("checkpoint: Zoltan could not restore the RCB cuts (status " +
                     std::to_string(status) + ")");
  }
}

}  // namespace ringfrag::sph
