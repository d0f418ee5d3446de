#pragma once
// The farthest point of a set in a given direction, found with a bounding-box tree so that the
// convexity check (every vertex behind every face plane) stays fast on large meshes: for a convex
// object each query visits only the few boxes that reach the face's plane.
#include <vector>

#include <glm/vec3.hpp>

namespace surfsup {

class SupportTree {
 public:
  explicit SupportTree(const std::vector<glm::dvec3>& points, std::vector<int> indices);

  // The index (into the original points) of a point p with dot(n, p) > threshold that is
  // farthest along n (the smallest index among equally far ones, so the answer does not depend
  // on how the standard library's nth_element orders equal keys), or -1 when every point has
  // dot(n, p) <= threshold.
  int farthestAbove(const glm::dvec3& n, double threshold) const;

 private:
  struct Node {
    glm::dvec3 lo{0.0};
    glm::dvec3 hi{0.0};
    int begin = 0;  // range in m_order
    int end = 0;
    int left = -1;  // children, or -1 for a leaf
    int right = -1;
  };
  int build(int begin, int end);
  void search(int node, const glm::dvec3& n, double& best, int& bestIndex) const;

  const std::vector<glm::dvec3>& m_points;
  std::vector<int> m_order;
  std::vector<Node> m_nodes;
};

}  // namespace surfsup
