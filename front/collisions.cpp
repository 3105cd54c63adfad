// Element collisions with CGAL AABB trees over hex boxes, one per batch (see collisions.h).
#include "front/collisions.h"

#include "mesher/core/hex_element.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

namespace plaster::front {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
// The broad phase's boxes in a plain double kernel: comparing doubles is exact anyway, and the
// filtered kernel's predicates at the tree's leaves (interval arithmetic first) took the
// flange's layer stage 0.1 s more (0.90 against 0.80 s, the same pairs).
using BoxKernel = CGAL::Simple_cartesian<double>;
using Box = BoxKernel::Iso_cuboid_3;

struct ElementBox {
  int hex;
  Box box;
};

// An AABB-tree primitive: one hex, its bounding box as the datum.
struct ElementBoxPrimitive {
  using Id = int;
  using Datum = Box;
  using Point = BoxKernel::Point_3;
  ElementBoxPrimitive() = default;
  explicit ElementBoxPrimitive(std::vector<ElementBox>::const_iterator it) : hex(it->hex), box(it->box) {}
  Id id() const { return hex; }
  const Datum& datum() const { return box; }
  Point reference_point() const { return box.min(); }
  int hex = -1;
  Box box;
};
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<BoxKernel, ElementBoxPrimitive>>;

Kernel::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

Box bounding_box(const HexPoints& x) {
  const Vec3 lo = x.rowwise().minCoeff(), hi = x.rowwise().maxCoeff();
  return {BoxKernel::Point_3(lo.x(), lo.y(), lo.z()), BoxKernel::Point_3(hi.x(), hi.y(), hi.z())};
}

// The 12 triangles of a hex's faces (kHexFaces, each quad split along its 0–2 diagonal).
std::array<Triangle, 12> face_triangles(const HexPoints& x) {
  std::array<Triangle, 12> t;
  for (int f = 0; f < 6; ++f) {
    const auto& q = kHexFaces[f];
    t[2 * f] = {point(x.col(q[0])), point(x.col(q[1])), point(x.col(q[2]))};
    t[2 * f + 1] = {point(x.col(q[0])), point(x.col(q[2])), point(x.col(q[3]))};
  }
  return t;
}

// p inside the hex x (a box test first: the inverse map is a Newton solve).
bool contains(const HexPoints& x, const Vec3& p) {
  if ((p.array() < x.rowwise().minCoeff().array()).any() || (p.array() > x.rowwise().maxCoeff().array()).any())
    return false;
  const auto xi = map_to_local(x, p);
  return xi && (xi->array().abs() <= 1.0).all();
}

// A face normal of either hex along which the two vertex sets' projections are apart. Their convex
// hulls hold the trilinear hexes, the face triangles and every point the tests below look at, so
// the pair cannot overlap: a separating-axis test that settles most neighbouring pairs the boxes
// let through before their 144 triangle pairs (layers spent more time here than in smoothing).
// Apart means by more than the rounding of the projections.
bool separated_by_a_face_normal(const HexPoints& a, const HexPoints& b) {
  const double reach = a.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff();
  for (const HexPoints* x : {&a, &b})
    for (const auto& f : kHexFaces) {
      const Vec3 n = (x->col(f[2]) - x->col(f[0])).cross(x->col(f[3]) - x->col(f[1]));
      const Eigen::Matrix<double, 1, 8> pa = n.transpose() * a, pb = n.transpose() * b;
      const double gap = std::max(pb.minCoeff() - pa.maxCoeff(), pa.minCoeff() - pb.maxCoeff());
      if (gap > 1e-9 * n.norm() * reach) return true;
    }
  return false;
}

bool overlap(const HexPoints& a, const HexPoints& b) {
  if (separated_by_a_face_normal(a, b)) return false;
  const auto ta = face_triangles(a), tb = face_triangles(b);
  for (const Triangle& s : ta)
    for (const Triangle& t : tb)
      if (CGAL::do_overlap(s.bbox(), t.bbox()) && CGAL::do_intersect(s, t)) return true;
  // A hex swallowed whole, or a corner poking through a warped face between its two triangles.
  if (contains(b, hex_centre(a)) || contains(a, hex_centre(b))) return true;
  for (int i = 0; i < 8; ++i)
    if (contains(b, a.col(i)) || contains(a, b.col(i))) return true;
  return false;
}

bool share_a_node(const Hex& a, const Hex& b) {
  for (int u : a)
    if (std::find(b.begin(), b.end(), u) != b.end()) return true;
  return false;
}
}  // namespace

struct CollisionTrees::Batch {
  std::size_t end = 0;  // one past its last hex (it starts where the batch before it ends)
  Tree tree;
};

CollisionTrees::CollisionTrees() = default;
CollisionTrees::~CollisionTrees() = default;

std::size_t CollisionTrees::hexes() const { return batches_.empty() ? 0 : batches_.back()->end; }

std::vector<HexCollision> CollisionTrees::add_batch(const HexMesh& mesh) {
  const std::size_t first = hexes(), count = mesh.hexes.size();
  std::vector<ElementBox> boxes;
  boxes.reserve(count - first);
  for (std::size_t c = first; c < count; ++c)
    boxes.push_back({static_cast<int>(c), bounding_box(hex_points(mesh, c))});
  auto batch = std::make_unique<Batch>();
  batch->end = count;
  batch->tree.insert(boxes.cbegin(), boxes.cend());
  batch->tree.build();
  batches_.push_back(std::move(batch));

  // The new hexes in parallel (the trees only read), each thread's pairs appended at the end and
  // sorted: the same list whatever the thread count.
  std::vector<HexCollision> found;
#pragma omp parallel if (count >= first + 1024)
  {
    std::vector<HexCollision> mine;
    std::vector<int> candidates;
#pragma omp for schedule(dynamic, 256) nowait
    for (std::size_t n = first; n < count; ++n) {
      candidates.clear();
      // A Bbox_3 query: the type of the trees' own node boxes, compared with them directly.
      const CGAL::Bbox_3 box = boxes[n - first].box.bbox();
      for (const auto& b : batches_) b->tree.all_intersected_primitives(box, std::back_inserter(candidates));
      const HexPoints x = hex_points(mesh, n);
      for (int m : candidates) {
        // Each pair once: a new hex is paired with a later new one or any older one.
        const auto u = static_cast<std::size_t>(m);
        if (u >= first && u <= n) continue;
        if (share_a_node(mesh.hexes[n], mesh.hexes[u])) continue;
        if (overlap(x, hex_points(mesh, u))) mine.push_back({static_cast<int>(n), m});
      }
    }
#pragma omp critical
    found.insert(found.end(), mine.begin(), mine.end());
  }
  std::sort(found.begin(), found.end(), [](const HexCollision& p, const HexCollision& q) {
    return std::pair(p.a, p.b) < std::pair(q.a, q.b);
  });
  return found;
}

}  // namespace plaster::front
