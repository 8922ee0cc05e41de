// Union-find over the face neighbours of intact elements.
#include "fem/fragments.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace ringfrag::fem {
namespace {

std::size_t root_of(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];  // path halving
  return i;
}

}  // namespace

ElementFragmentList find_element_fragments(std::vector<ElementPiece> pieces,
                                           std::size_t min_elements) {
  std::sort(pieces.begin(), pieces.end(),
            [](const ElementPiece& a, const ElementPiece& b) { return a.cell < b.cell; });
  std::unordered_map<std::int64_t, std::size_t> index_of;
  for (std::size_t i = 0; i < pieces.size(); ++i) index_of[pieces[i].cell] = i;
  std::vector<std::size_t> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].eroded) continue;
    for (const std::int64_t n : pieces[i].neighbours) {
      const auto it = n < 0 ? index_of.end() : index_of.find(n);
      if (it == index_of.end() || pieces[it->second].eroded) continue;
      const std::size_t a = root_of(parent, i), b = root_of(parent, it->second);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the smallest cell
    }
  }
  ElementFragmentList out;
  std::unordered_map<std::size_t, ElementFragment> by_root;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const ElementPiece& p = pieces[i];
    out.ring_mass += p.mass;
    if (p.eroded) {
      out.dust_mass += p.mass;
      continue;
    }
    const std::size_t r = root_of(parent, i);
    ElementFragment& f = by_root[r];
    if (f.elements == 0) f.smallest_cell = pieces[r].cell;
    f.mass += p.mass;
    f.elements += 1;
    f.centre += p.mass * p.centre;
    f.velocity += p.mass * p.velocity;
  }
  for (auto& [root, f] : by_root) {
    if (f.elements < min_elements) {
      out.dust_mass += f.mass;
      continue;
    }
    f.centre /= f.mass;
    f.velocity /= f.mass;
    out.fragments.push_back(f);
  }
  std::sort(out.fragments.begin(), out.fragments.end(),
            [](const ElementFragment& a, const ElementFragment& b) {
              return a.mass != b.mass ? a.mass > b.mass : a.smallest_cell < b.smallest_cell;
            });
  return out;
}

}  // namespace ringfrag::fem
