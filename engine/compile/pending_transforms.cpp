#include "engine/compile/pending_transforms.hpp"

#include <cmath>
#include <map>

#include "engine/compile/exact_transform.hpp"

namespace csgeval::compile {

void PendingTransforms::apply(uint32_t first, uint32_t end, std::vector<TriangleMesh>& meshes) {
  // Leaves under the same chain of transforms share its product.
  std::map<std::vector<uint32_t>, ExactAffine> products;
  std::vector<uint32_t> chain;
  for (uint32_t l = first; l < end && l < meshes.size(); ++l) {
    chain.clear();
    for (uint32_t t = 0; t < pending_.size(); ++t)
      if (pending_[t].first <= l && l < pending_[t].end) chain.push_back(t);
    if (chain.empty()) continue;
    auto it = products.find(chain);
    if (it == products.end()) {
      ExactAffine product;
      for (uint32_t t : chain) product = product.then(ExactAffine(pending_[t].m));
      it = products.emplace(chain, std::move(product)).first;
    }
    compile::apply(it->second, meshes[l]);
  }
  std::erase_if(pending_, [&](const Pending& p) { return first <= p.first && p.end <= end; });
}

PendingTransforms PendingTransforms::take(uint32_t first, uint32_t end) {
  PendingTransforms out;
  for (const Pending& p : pending_)
    if (first <= p.first && p.end <= end) out.add(p.first - first, p.end - first, p.m);
  std::erase_if(pending_, [&](const Pending& p) { return first <= p.first && p.end <= end; });
  return out;
}

bool keeps_contacts(const geometry::Matrix4& m) {
  if (m[3][0] != 0 || m[3][1] != 0 || m[3][2] != 0 || m[3][3] != 1) return false;
  int column_used[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    int nonzero = 0;
    for (int j = 0; j < 3; ++j) {
      if (m[i][j] == 0) continue;
      int e;
      if (std::fabs(std::frexp(m[i][j], &e)) != 0.5) return false;  // not a power of two
      ++nonzero;
      ++column_used[j];
    }
    if (nonzero != 1) return false;
  }
  return column_used[0] == 1 && column_used[1] == 1 && column_used[2] == 1;
}

}  // namespace csgeval::compile
