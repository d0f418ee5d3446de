#include "support_tree.h"

#include <algorithm>
#include <cstddef>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace surfsup {

namespace {
constexpr int LEAF_SIZE = 8;

// The largest value of dot(n, x) over the box [lo, hi].
double boxSupport(const glm::dvec3& n, const glm::dvec3& lo, const glm::dvec3& hi) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) s += std::max(n[i] * lo[i], n[i] * hi[i]);
  return s;
}
}  // namespace

SupportTree::SupportTree(const std::vector<glm::dvec3>& points, std::vector<int> indices)
    : m_points(points), m_order(std::move(indices)) {
  if (!m_order.empty()) {
    m_nodes.reserve(2 * m_order.size() / LEAF_SIZE + 2);
    build(0, int(m_order.size()));
  }
}

int SupportTree::build(int begin, int end) {
  const int id = int(m_nodes.size());
  m_nodes.push_back({});
  glm::dvec3 lo = m_points[m_order[begin]];
  glm::dvec3 hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo = glm::min(lo, m_points[m_order[i]]);
    hi = glm::max(hi, m_points[m_order[i]]);
  }
  m_nodes[id].lo = lo;
  m_nodes[id].hi = hi;
  m_nodes[id].begin = begin;
  m_nodes[id].end = end;
  if (end - begin > LEAF_SIZE) {
    // Split at the median of the box's longest axis.
    const glm::dvec3 size = hi - lo;
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end,
                     [&](int a, int b) { return m_points[a][axis] < m_points[b][axis]; });
    const int left = build(begin, mid);
    const int right = build(mid, end);
    m_nodes[id].left = left;
    m_nodes[id].right = right;
  }
  return id;
}

void SupportTree::search(int node, const glm::dvec3& n, double& best, int& bestIndex) const {
  const Node& nd = m_nodes[std::size_t(node)];
  if (nd.left < 0) {
    for (int i = nd.begin; i < nd.end; ++i) {
      const int index = m_order[std::size_t(i)];
      const double d = glm::dot(n, m_points[std::size_t(index)]);
      if (d > best || (d == best && bestIndex >= 0 && index < bestIndex)) {
        best = d;
        bestIndex = index;
      }
    }
    return;
  }
  // Visit the more promising child first so the bound tightens sooner; skip a child whose box
  // cannot hold a point beyond the best found.
  const Node& l = m_nodes[std::size_t(nd.left)];
  const Node& r = m_nodes[std::size_t(nd.right)];
  const double sl = boxSupport(n, l.lo, l.hi);
  const double sr = boxSupport(n, r.lo, r.hi);
  const int first = sl >= sr ? nd.left : nd.right;
  const int second = sl >= sr ? nd.right : nd.left;
  // A box whose bound equals the best may hold a tie with a smaller index.
  const auto worth = [&](double bound) {
    return bound > best || (bound == best && bestIndex >= 0);
  };
  if (worth(std::max(sl, sr))) search(first, n, best, bestIndex);
  if (worth(std::min(sl, sr))) search(second, n, best, bestIndex);
}

int SupportTree::farthestAbove(const glm::dvec3& n, double threshold) const {
  if (m_nodes.empty()) return -1;
  double best = threshold;
  int bestIndex = -1;
  if (boxSupport(n, m_nodes[0].lo, m_nodes[0].hi) > best) search(0, n, best, bestIndex);
  return bestIndex;
}

}  // namespace surfsup
