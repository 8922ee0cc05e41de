// Cell-linked-list neighbour search, O(N), with a Verlet skin.
//
// Particles are binned in a dense grid of cubic cells of edge = half the largest kernel support
// plus the skin over the bounding box of the active particles; the candidates of a particle are
// then in the 5^dim cells around its own. The cells are those of a lattice anchored at the
// origin (cell k along an axis holds floor(x / edge) = k), so a particle falls in the same cell
// whatever the bounding box. A candidate pair has |x_a - x_b| < h_a + h_b + skin.
// The candidate lists are kept while no particle has moved (plus grown its h) by more than half
// the skin since they were built (needs_rebuild); every step `select` keeps from them the pairs
// with |x_a - x_b| < 2 h_ab, h_ab = (h_a + h_b) / 2, at the current positions: the same set a
// fresh build would give (see needs_rebuild for why none is missed), only in the build's order.
// The result is a compressed list: the neighbours of real particle a are entries
// [begin(a), end(a)), in a canonical order: cells of the lattice in lexicographic order (z, y,
// x), within a cell by global particle id, images of one particle (wall mirrors, periodic
// images: same id) by position. With the same cell edge (the largest h over all ranks, passed by
// the caller) the order depends only on which particles are candidates: sums over the lists do
// not depend on the thread count, on the particles' storage order (cell sorting), or on how the
// particles are split between MPI ranks (docs/sph.md, "Distributed runs").
// "h" in the cutoffs above is the particle's search radius, Particles::search_radius: its
// smoothing length h, or more for a particle with stretched total-Lagrangian bonds (they must
// stay neighbours, sph/total_lagrangian.hpp). h_ab written for the kernel is from h itself; a
// pair beyond 2 h_ab has a zero kernel gradient.
#pragma once

#include <algorithm>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sph/array_growth.hpp"
#include "sph/particles.hpp"

namespace ringfrag {
class Archive;
}

namespace ringfrag::sph {

/// sum + x^2, fused where the target has FMA instructions. Without them (a build with
/// RINGFRAG_NATIVE=OFF) std::fma is a library call, which made the pair loops several times
/// longer under callgrind: there it is a plain multiply-add, in every place alike.
inline double add_square(double x, double sum) {
#if defined(__FMA__)
  return std::fma(x, x, sum);
#else
  return sum + x * x;
#endif
}

/// |x_ab|^2, summed in coordinate order with add_square: the sum the neighbour selection takes
/// of x_ab = x_a - x_b (both its paths) and the candidate scan's scalar path, so a pair loop
/// that recomputes it from the positions gets its bits.
template <int dim>
inline double squared_norm(const double* x_ab) {
  double r2 = 0;
  for (int d = 0; d < dim; ++d) r2 = add_square(x_ab[d], r2);
  return r2;
}

/// |x_a - x_b|^2 as squared_norm sums it.
template <int dim>
inline double squared_distance(const double* x_a, const double* x_b) {
  double x_ab[dim];
  for (int d = 0; d < dim; ++d) x_ab[d] = x_a[d] - x_b[d];
  return squared_norm<dim>(x_ab);
}

template <int dim>
class NeighbourSearch {
 public:
  /// Rebuilds the candidate lists with a skin [m] and selects the neighbours from them.
  void build(const Particles<dim>& p, double skin = 0) {
    build_candidates(p, skin);
    select(p);
  }

  /// Rebuilds the candidate lists of the real particles of `p` (ghosts are candidates too).
  /// The particles are cut into fixed chunks, each scanned into its own array by whichever
  /// thread is free (a busy core does not hold up the other); the lists stay in those arrays,
  /// in chunk order, so they are the same for any thread count. The cells are sized for the
  /// largest h of `p`, or for `h_max` if larger (a distributed run passes the global one).
  void build_candidates(const Particles<dim>& p, double skin, double h_max = 0) {
    skin_ = skin;
    bin(p, h_max);
    const std::size_t n = p.n_real;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    offset_.assign(n + 1, 0);
    chunk_candidates_.resize(chunks);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
      std::vector<std::uint32_t>& out = chunk_candidates_[chunk];
      std::size_t used = 0;
      for (std::size_t a = chunk * kChunk; a < std::min(n, (chunk + 1) * kChunk); ++a) {
        const std::size_t before = used;
        if (p.active[a]) used = append_candidates(p, a, out, used);
        offset_[a + 1] = used - before;
      }
      out.resize(used);
    }
    for (std::size_t a = 0; a < n; ++a) offset_[a + 1] += offset_[a];
    resize_discarding(neighbours_, offset_[n]);
    end_.assign(offset_.begin(), offset_.end() - 1);
    built_position_.assign(p.position.begin(), p.position.begin() + n);
    resize_discarding(built_smoothing_, n);
    for (std::size_t a = 0; a < n; ++a) built_smoothing_[a] = p.search_radius(a);
  }

  /// Whether the candidates may miss a neighbour. A pair that is not a candidate was at least
  /// h_a + h_b + skin apart at the build; it can come within h_a + h_b only if the two
  /// displacements plus the two growths of h since then exceed the skin, so only if one particle
  /// has moved plus grown its h by more than skin / 2. Fast products and slow steel alike: the
  /// largest displacement of any particle decides. Ghosts move with their real particle.
  bool needs_rebuild(const Particles<dim>& p) const {
    const std::size_t n = p.n_real;
    if (!(skin_ > 0) || built_position_.size() != n) return true;
    double worst = 0;
#pragma omp parallel for reduction(max : worst)
    for (std::size_t a = 0; a < n; ++a) {
      if (!p.active[a]) continue;
      const double growth = std::max(0.0, p.search_radius(a) - built_smoothing_[a]);
      worst = std::max(worst, (p.position[a] - built_position_[a]).norm() + growth);
    }
    return worst > 0.5 * skin_;
  }

  /// Selects the neighbours from the candidates: active b with |x_a - x_b| < h_a + h_b at the
  /// current positions, in the candidates' order. Every candidate is written and kept only if
  /// it is a neighbour: no unpredictable branch.
  void select(const Particles<dim>& p) {
    select<false>(p, [](std::size_t, std::size_t, const double*, const double*) {});
  }

  /// As select(p), and calls done(begin(a), end(a), r2, h_ab) for each particle a right after
  /// its selection, while its entries are still in cache: r2[i] is squared_distance of entry
  /// begin(a) + i and h_ab[i] its (h_a + h_b) / 2 (nullptr without `with_smoothing`), both in a
  /// buffer of the thread's. Neither is kept: the pair loops take the distances from the
  /// positions they read anyway, and the caller keeps what it derives (the kernel gradients).
  /// `stored_smoothing`: with the smoothing lengths of the last selection, not p's (a restart
  /// repeats the selection of the step before its checkpoint, whose material update has since
  /// changed h).
  template <bool with_smoothing = true, class Done>
  void select(const Particles<dim>& p, Done&& done, bool stored_smoothing = false) {
    const std::size_t n = p.n_real;
    // h of the active particles, -inf for removed ones: then 2 h_ab = h_a + h_b is -inf and the
    // pair fails the test support > 0, so the loop reads one array instead of two.
    if (!stored_smoothing) {
      resize_discarding(selection_smoothing_, p.size());
      resize_discarding(kernel_smoothing_, p.size());
#pragma omp parallel for
      for (std::size_t i = 0; i < p.size(); ++i) {
        selection_smoothing_[i] = p.active[i] ? p.search_radius(i) : -INFINITY;
        kernel_smoothing_[i] = p.smoothing_length[i];
      }
    }
    const double* x = p.position.data()->data();
#pragma omp parallel
    {
      std::vector<double> r2, h_ab;  // one particle's pairs, this thread's
#pragma omp for schedule(dynamic, 256)
      for (std::size_t a = 0; a < n; ++a) {
        if (!p.active[a]) {
          end_[a] = offset_[a];
          continue;
        }
        if (r2.size() < offset_[a + 1] - offset_[a]) {
          r2.resize(offset_[a + 1] - offset_[a]);
          if constexpr (with_smoothing) h_ab.resize(r2.size());
        }
        end_[a] = select_of<with_smoothing>(a, x, r2.data(), h_ab.data());
        done(offset_[a], end_[a], r2.data(), with_smoothing ? h_ab.data() : nullptr);
      }
    }
  }

  std::size_t begin(std::size_t a) const { return offset_[a]; }
  /// The candidates of real particle a: candidate_count(a) entries from candidates_of(a) on.
  const std::uint32_t* candidates_of(std::size_t a) const {
    const std::size_t chunk = a / kChunk;
    return chunk_candidates_[chunk].data() + (offset_[a] - offset_[chunk * kChunk]);
  }
  std::size_t candidate_count(std::size_t a) const { return offset_[a + 1] - offset_[a]; }
  std::size_t end(std::size_t a) const { return end_[a]; }
  std::uint32_t operator[](std::size_t k) const { return neighbours_[k]; }
  const std::uint32_t* neighbour_data() const { return neighbours_.data(); }
  /// Entries of the list, selected or not (the size of per-pair arrays indexed like it).
  std::size_t slot_count() const { return neighbours_.size(); }
  /// The smoothing lengths h of the last selection, per particle (ghosts included) [m].
  const std::vector<double>& selection_kernel_smoothing() const { return kernel_smoothing_; }
  double skin() const { return skin_; }
  /// Wall time spent ordering the particles within their cells by id, over all builds [s].
  double sort_seconds() const { return sort_seconds_; }
  /// Real-particle order that sorts them by cell (for memory locality), from the last build.
  std::vector<std::size_t> cell_order(std::size_t n_real) const {
    std::vector<std::size_t> order;
    std::vector<char> placed(n_real, 0);
    order.reserve(n_real);
    for (std::uint32_t i : sorted_) {
      if (i < n_real) {
        order.push_back(i);
        placed[i] = 1;
      }
    }
    for (std::size_t i = 0; i < n_real; ++i)  // removed particles go last
      if (!placed[i]) order.push_back(i);
    return order;
  }
  /// Saves or restores the candidate lists (sph/checkpoint.cpp).
  void transfer(Archive& archive);

 private:
  /// The neighbours of particle a among its candidates, written from offset_[a] on, in the
  /// candidates' order, their squared distances to r2 from r2[0] on; returns the end. r^2 is
  /// summed as squared_distance sums it on both paths, so the vector and the scalar path give
  /// the same bits. With AVX-512, 8 candidates at a time: gathers, one compare, compressed
  /// stores of the kept ones. With_smoothing: h_ab of the kept ones to pair_smoothing too (from
  /// pair_smoothing[0] on).
  template <bool with_smoothing>
  std::size_t select_of(std::size_t a, const double* x, double* r2_out, double* pair_smoothing) {
    const double* h = selection_smoothing_.data();  // the search radii: the cutoff
    const double* kh = kernel_smoothing_.data();    // the kernels' h: h_ab
    double xa[dim];
    for (int d = 0; d < dim; ++d) xa[d] = x[dim * a + d];
    const double ha = h[a], ka = kh[a];
    const std::uint32_t* candidate = candidates_of(a);
    std::size_t c = 0, k = offset_[a];
    const std::size_t end = candidate_count(a);
#if defined(__AVX512F__) && defined(__AVX512VL__)
    for (; c + 8 <= end; c += 8) {
      const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&candidate[c]));
      const __m256i row = _mm256_mullo_epi32(b, _mm256_set1_epi32(dim));
      const __m512d zero = _mm512_setzero_pd();  // (the unmasked gather warns in GCC 12)
      __m512d r2 = zero;
      for (int d = 0; d < dim; ++d) {
        const __m512d xb =
            _mm512_mask_i32gather_pd(zero, 0xFF, _mm256_add_epi32(row, _mm256_set1_epi32(d)), x, 8);
        const __m512d diff = _mm512_sub_pd(_mm512_set1_pd(xa[d]), xb);
        r2 = _mm512_fmadd_pd(diff, diff, r2);
      }
      const __m512d support =
          _mm512_add_pd(_mm512_set1_pd(ha), _mm512_mask_i32gather_pd(zero, 0xFF, b, h, 8));
      const __mmask8 keep = _mm512_cmp_pd_mask(r2, _mm512_mul_pd(support, support), _CMP_LT_OQ) &
                            _mm512_cmp_pd_mask(support, _mm512_setzero_pd(), _CMP_GT_OQ);
      _mm256_mask_compressstoreu_epi32(&neighbours_[k], keep, b);
      _mm512_mask_compressstoreu_pd(&r2_out[k - offset_[a]], keep, r2);
      if constexpr (with_smoothing) {
        const __m512d kernel_h =
            _mm512_add_pd(_mm512_set1_pd(ka), _mm512_mask_i32gather_pd(zero, 0xFF, b, kh, 8));
        _mm512_mask_compressstoreu_pd(&pair_smoothing[k - offset_[a]], keep,
                                      _mm512_mul_pd(_mm512_set1_pd(0.5), kernel_h));
      }
      k += static_cast<std::size_t>(__builtin_popcount(keep));
    }
#endif
    for (; c < end; ++c) {
      const std::uint32_t b = candidate[c];
      const double r2 = squared_distance<dim>(xa, &x[dim * b]);
      const double support = ha + h[b];  // 2 h_ab
      neighbours_[k] = b;
      r2_out[k - offset_[a]] = r2;
      if constexpr (with_smoothing) pair_smoothing[k - offset_[a]] = 0.5 * (ka + kh[b]);
      k += (r2 < support * support) & (support > 0);
    }
    return k;
  }

  void bin(const Particles<dim>& p, double h_max) {
    Vec<dim> lower = Vec<dim>::Constant(INFINITY), upper = Vec<dim>::Constant(-INFINITY);
    bool any = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.active[i]) continue;
      any = true;
      h_max = std::max(h_max, p.search_radius(i));
      lower = lower.cwiseMin(p.position[i]);
      upper = upper.cwiseMax(p.position[i]);
    }
    cell_size_ = (2.0 * h_max + skin_) / kCellsPerSupport;
    if (!(cell_size_ > 0)) throw std::runtime_error("neighbour search: no active particles");
    if (!any) lower = upper = Vec<dim>::Zero();  // a rank whose particles all left: one cell
    std::size_t cells = 1;
    for (int d = 0; d < dim; ++d) {
      if ((upper[d] - lower[d]) / cell_size_ > 4e6) {
        throw std::runtime_error("neighbour search: domain too large for cells");
      }
      origin_[d] = lattice_index(lower[d]);
      count_[d] = lattice_index(upper[d]) - origin_[d] + 1;
      cells *= static_cast<std::size_t>(count_[d]);
    }
    if (cells > 400'000'000) throw std::runtime_error("neighbour search: too many cells");
    // Counting sort of the particles by cell.
    cell_start_.assign(cells + 1, 0);
    resize_discarding(cell_of_, p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      cell_of_[i] = p.active[i] ? cell_index(p.position[i]) : UINT32_MAX;
      if (p.active[i]) ++cell_start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
    resize_discarding(sorted_, cell_start_[cells]);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.active[i]) sorted_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
    order_cells_by_id(p, cells);
    for (auto& coordinate : sorted_coordinate_) resize_discarding(coordinate, sorted_.size());
    resize_discarding(sorted_smoothing_, sorted_.size());
    for (std::size_t s = 0; s < sorted_.size(); ++s) {
      for (int d = 0; d < dim; ++d) sorted_coordinate_[d][s] = p.position[sorted_[s]][d];
      sorted_smoothing_[s] = p.search_radius(sorted_[s]);
    }
  }

  /// Sorts the particles of each cell by (global id, position): with the lattice cells, what
  /// makes the candidates' order canonical (a cell holds a few particles: cheap).
  void order_cells_by_id(const Particles<dim>& p, std::size_t cells) {
    const auto start = std::chrono::steady_clock::now();
    const auto before = [&p](std::uint32_t i, std::uint32_t j) {
      if (p.id[i] != p.id[j]) return p.id[i] < p.id[j];
      const Vec<dim>& xi = p.position[i];
      const Vec<dim>& xj = p.position[j];
      return std::lexicographical_compare(xi.data(), xi.data() + dim, xj.data(), xj.data() + dim);
    };
#pragma omp parallel for schedule(dynamic, 4096)
    for (std::size_t c = 0; c < cells; ++c) {
      if (cell_start_[c + 1] - cell_start_[c] > 1) {
        std::sort(sorted_.begin() + cell_start_[c], sorted_.begin() + cell_start_[c + 1], before);
      }
    }
    sort_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// Index of the lattice cell holding coordinate x along an axis.
  std::int64_t lattice_index(double x) const {
    return static_cast<std::int64_t>(std::floor(x / cell_size_));
  }

  std::array<std::int64_t, 3> cell_coords(const Vec<dim>& x) const {
    std::array<std::int64_t, 3> c = {0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      c[d] = std::clamp<std::int64_t>(lattice_index(x[d]) - origin_[d], 0, count_[d] - 1);
    }
    return c;
  }

  std::uint32_t cell_index(const Vec<dim>& x) const {
    const auto c = cell_coords(x);
    std::int64_t index = 0;
    for (int d = dim - 1; d >= 0; --d) index = index * count_[d] + c[d];
    return static_cast<std::uint32_t>(index);
  }

  /// Writes the candidates of a into `out` from entry `used` on and returns the new end. Rows
  /// of adjacent cells are contiguous in the sorted arrays, so each row is one range of sorted
  /// coordinates; every entry of a range is written and kept only if it is a candidate
  /// (no branch in the distance loop, which is most of the build's time). Scanning only the
  /// cells that meet the sphere of candidates around x_a was tried and was slower: the rows'
  /// bounds cost more than the entries they save (docs/benchmarks.md).
  std::size_t append_candidates(const Particles<dim>& p, std::size_t a,
                                std::vector<std::uint32_t>& out, std::size_t used) const {
    const auto c = cell_coords(p.position[a]);
    const double reach = p.search_radius(a) + skin_;
    const Vec<dim> xa = p.position[a];
    std::array<std::int64_t, 3> lo = {0, 0, 0}, hi = {0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      lo[d] = std::max<std::int64_t>(0, c[d] - kCellsPerSupport);
      hi[d] = std::min<std::int64_t>(count_[d] - 1, c[d] + kCellsPerSupport);
    }
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
        std::int64_t row = 0;
        if (dim > 1) row += count_[0] * j;
        if (dim > 2) row += count_[0] * count_[1] * k;
        const std::uint32_t begin = cell_start_[row + lo[0]], end = cell_start_[row + hi[0] + 1];
        if (out.size() < used + (end - begin)) out.resize(used + used / 16 + (end - begin) + 1024);
        used =
            append_in_range(xa, reach, static_cast<std::uint32_t>(a), begin, end, out.data(), used);
      }
    return used;
  }

  /// Appends to `slot` from entry `used` on the particles of sorted entries [begin, end) within
  /// reach + h_b of x (other than a itself); returns the new end. Each entry is written and
  /// kept only if it qualifies: no branch. r^2 is summed in coordinate order with add_square's
  /// fused multiply-adds on both paths, so the vector (AVX-512: 8 at a time, compressed stores)
  /// and the scalar path give the same lists.
  std::size_t append_in_range(const Vec<dim>& x, double reach, std::uint32_t a, std::uint32_t begin,
                              std::uint32_t end, std::uint32_t* slot, std::size_t used) const {
    std::uint32_t s = begin;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    for (; s + 8 <= end; s += 8) {
      __m512d r2 = _mm512_setzero_pd();
      for (int d = 0; d < dim; ++d) {
        const __m512d diff =
            _mm512_sub_pd(_mm512_set1_pd(x[d]), _mm512_loadu_pd(&sorted_coordinate_[d][s]));
        r2 = _mm512_fmadd_pd(diff, diff, r2);
      }
      const __m512d support =
          _mm512_add_pd(_mm512_set1_pd(reach), _mm512_loadu_pd(&sorted_smoothing_[s]));
      const __m256i id = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&sorted_[s]));
      const __mmask8 keep = _mm512_cmp_pd_mask(r2, _mm512_mul_pd(support, support), _CMP_LT_OQ) &
                            _mm256_cmpneq_epu32_mask(id, _mm256_set1_epi32(static_cast<int>(a)));
      _mm256_mask_compressstoreu_epi32(&slot[used], keep, id);
      used += static_cast<std::size_t>(__builtin_popcount(keep));
    }
#endif
    for (; s < end; ++s) {
      double r2 = 0;
      for (int d = 0; d < dim; ++d) {
        const double diff = x[d] - sorted_coordinate_[d][s];
        r2 = add_square(diff, r2);
      }
      const double support = reach + sorted_smoothing_[s];  // 2 h_ab + skin
      slot[used] = sorted_[s];
      used += (r2 < support * support) & (sorted_[s] != a);
    }
    return used;
  }

  /// Cells per kernel support: 2 scans (2*2+1)^dim cells of half the support, 125 in 3D, whose
  /// volume is 58 % of the 27 support-sized cells' (fewer distance checks per neighbour found).
  static constexpr int kCellsPerSupport = 2;
  static constexpr std::size_t kChunk = 512;  ///< particles per build chunk
  double cell_size_ = 0, skin_ = 0, sort_seconds_ = 0;
  std::array<std::int64_t, 3> origin_ = {0, 0, 0};  ///< lattice index of the grid's first cell
  std::array<std::int64_t, 3> count_ = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_, cell_of_, sorted_;
  std::array<std::vector<double>, dim> sorted_coordinate_;  ///< per axis, in cell order
  std::vector<double> sorted_smoothing_;                    ///< search radius in cell order
  std::vector<std::size_t> offset_;        ///< candidates of a: [offset_[a], offset_[a+1])
  std::vector<std::size_t> end_;           ///< neighbours of a: [offset_[a], end_[a])
  std::vector<std::uint32_t> neighbours_;  ///< selected: [offset_[a], end_[a]) of a
  /// The search radius (Particles::search_radius), or -inf for removed particles (select)
  std::vector<double> selection_smoothing_;
  std::vector<double> kernel_smoothing_;  ///< h (select: h_ab of the kept pairs)
  std::vector<Vec<dim>> built_position_;  ///< real particles at the last build
  std::vector<double> built_smoothing_;
  /// The candidate lists, per chunk of kChunk real particles: those of a are
  /// [offset_[a], offset_[a+1]) less the chunk's first offset. Each array keeps its capacity
  /// between builds, so a build writes into memory already resident: until 2026-12-24 the
  /// chunks' arrays were copied into one list and freed, a second copy of every list at each
  /// build (the peak of a run's memory), and malloc gave them back to the system or not by the
  /// layout of the heap (at worst a page fault per 4 kB written at every build: 11 % of a 1:1
  /// ring run).
  std::vector<std::vector<std::uint32_t>> chunk_candidates_;
};

}  // namespace ringfrag::sph
