// The checks of MeshValidation.h, in the order that lets each one trust the previous:
// indices, coordinates, degenerate and duplicate triangles (repairs renumber triangles), then the
// edge topology (boundary, non-manifold edges, orientation by flood fill), vertices and size.
// Triangles are named by their index in the file, also after repairs removed some.
#include "geometry/MeshValidation.h"

#include "geometry/MeshTopology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>

namespace kneesim::geometry {

namespace {

// Collects messages of one kind, keeping at most `max` and summarising the rest.
class Lister {
 public:
  Lister(std::vector<std::string>& out, std::size_t max) : out_(out), max_(max) {}
  void add(const std::string& message) {
    if (count_++ < max_) out_.push_back(message);
  }
  // Appends "<file>: ... and N more <what>" if messages were left out.
  void finish(const std::string& file, const std::string& what) {
    if (count_ > max_) {
      std::ostringstream os;
      os << file << ": ... and " << (count_ - max_) << " more " << what;
      out_.push_back(os.str());
    }
  }

 private:
  std::vector<std::string>& out_;
  std::size_t max_;
  std::size_t count_ = 0;
};

std::string num(double x) {
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

std::string triText(const Tri& t) {
  std::ostringstream os;
  os << "(vertices " << t[0] << ", " << t[1] << ", " << t[2] << ")";
  return os.str();
}

// Keeps triangles with keep[t] != 0, carrying their file indices along.
void compact(TriangleMesh& mesh, std::vector<std::int32_t>& fileIndex, const std::vector<char>& keep) {
  std::size_t j = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!keep[t]) continue;
    mesh.triangles[j] = mesh.triangles[t];
    fileIndex[j] = fileIndex[t];
    ++j;
  }
  mesh.triangles.resize(j);
  fileIndex.resize(j);
}

// Union-find over vertices, for boundary loops.
struct DisjointSets {
  std::vector<std::int32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int32_t find(std::int32_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  bool unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[static_cast<std::size_t>(b)] = a;
    return true;
  }
};

struct Adjacent {
  std::int32_t triangle;
  bool consistent;  // the pair traverses the shared edge in opposite directions
};
// Per triangle t, its edge neighbours adjacent[start[t] .. start[t + 1]).
struct TriangleAdjacency {
  std::vector<std::int32_t> start;
  std::vector<Adjacent> adjacent;
};

// One repairMesh() call: the mesh and what the stages carry from one to the next; one member function per stage
// (defined below in the order they run).
struct RepairPass {
  RepairPass(TriangleMesh& m, const MeshValidationOptions& o, MeshReport& report)
      : mesh(m), opts(o), r(report), f(report.file), nv(m.vertices_B.size()),
        maxListed(std::max<std::size_t>(o.maxListed, 1)), fileIndex(m.triangles.size()) {
    std::iota(fileIndex.begin(), fileIndex.end(), 0);
  }
  bool finiteTri(const Tri& t) const {
    return mesh.vertices_B[static_cast<std::size_t>(t[0])].allFinite() &&
           mesh.vertices_B[static_cast<std::size_t>(t[1])].allFinite() &&
           mesh.vertices_B[static_cast<std::size_t>(t[2])].allFinite();
  }
  TriangleMesh& mesh;
  const MeshValidationOptions& opts;
  MeshReport& r;
  const std::string& f;                 // the file name every message starts with
  const std::size_t nv;                 // vertices
  const std::size_t maxListed;          // messages of one kind listed at most (>= 1)
  std::vector<std::int32_t> fileIndex;  // triangle -> its index in the file (repairs remove triangles)
  std::vector<char> used;               // vertex -> used by a triangle (after checkIndices)
  std::vector<char> active;             // triangle -> in the topology checks (not a kept duplicate)
  bool trianglesChanged = false;

  bool checkIndices();
  void checkCoordinates();
  void checkDegenerate();
  void checkDuplicates();
  void checkEdges(const EdgeTopology& topo);
  TriangleAdjacency adjacencyOf(const EdgeTopology& topo);
  void checkOrientation(const TriangleAdjacency& A);
  void checkVertices();
  void checkSize();
  void reportFacts();
  // The end of a stage that found triangles to remove (keep[t] == 0): with its repair on (option `repair`), they
  // are removed with one warning "<file>: <verb> <count> <what> (<repair>), e.g. <example>"; with it off, the listed
  // messages get their summary line.
  void finishRemoval(bool repairOn, const char* repair, const char* verb, std::size_t count, const char* what,
                     const std::vector<char>& keep, const std::string& example, Lister& listed) {
    if (!repairOn) return listed.finish(f, what);
    if (count == 0) return;
    r.warnings.push_back(f + ": " + verb + " " + std::to_string(count) + " " + what + " (" + repair + "), e.g. " +
                         example);
    compact(mesh, fileIndex, keep);
    trianglesChanged = true;
  }
};

// 1. Something to check, with valid indices. False: the later stages cannot run.
bool RepairPass::checkIndices() {
  if (mesh.triangles.empty()) {
    r.errors.push_back(f + ": the mesh has no triangles; fix: check that the file holds a surface (not only points "
                           "or lines)");
    return false;
  }
  Lister bad(r.errors, maxListed);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int32_t v = mesh.triangles[t][k];
      if (v < 0 || static_cast<std::size_t>(v) >= nv) {
        std::ostringstream os;
        os << f << ": triangle " << t << " uses vertex " << v << ", but there are " << nv
           << " vertices; fix: repair or re-export the mesh";
        bad.add(os.str());
      }
    }
  }
  bad.finish(f, "bad vertex indices");
  return r.errors.empty();
}

// 2. Finite coordinates of the used vertices.
void RepairPass::checkCoordinates() {
  Lister nonFinite(r.errors, maxListed);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!used[v] || mesh.vertices_B[v].allFinite()) continue;
    ++r.nonFiniteVertices;
    const Vec3& p = mesh.vertices_B[v];
    std::ostringstream os;
    os << f << ": vertex " << v << " has a non-finite coordinate (" << p.x() << ", " << p.y() << ", " << p.z()
       << "); fix: re-export the mesh from its source (NaN/inf comes from a broken export or a failed smoothing step)";
    nonFinite.add(os.str());
  }
  nonFinite.finish(f, "non-finite vertices");
}

// 3. Degenerate triangles: a repeated vertex, or an area tiny against the median (dropped if dropDegenerate).
void RepairPass::checkDegenerate() {
  const std::size_t nt = mesh.triangles.size();
  std::vector<double> area(nt, 0.0);
  std::vector<double> sample;
  sample.reserve(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Tri& tri = mesh.triangles[t];
    if (!finiteTri(tri)) continue;
    const Vec3& p0 = mesh.vertices_B[static_cast<std::size_t>(tri[0])];
    area[t] = 0.5 * (mesh.vertices_B[static_cast<std::size_t>(tri[1])] - p0)
                        .cross(mesh.vertices_B[static_cast<std::size_t>(tri[2])] - p0)
                        .norm();
    sample.push_back(area[t]);
  }
  double median = 0.0;
  if (!sample.empty()) {
    std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2), sample.end());
    median = sample[sample.size() / 2];
  }
  const double threshold = opts.degenerateAreaRatio * median;
  std::vector<char> keep(nt, 1);
  Lister degenerate(opts.dropDegenerate ? r.info : r.errors, opts.dropDegenerate ? 0 : maxListed);
  std::string example;
  for (std::size_t t = 0; t < nt; ++t) {
    const Tri& tri = mesh.triangles[t];
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    if (!repeated && (!finiteTri(tri) || area[t] > threshold)) continue;
    ++r.degenerateTriangles;
    keep[t] = 0;
    std::ostringstream os;
    os << "triangle " << fileIndex[t] << " " << triText(tri);
    if (example.empty()) example = os.str();
    os << " is degenerate: " << (repeated ? "it repeats a vertex" : "area " + num(area[t]) + " against a median of " +
                                                                        num(median) + " (units^2)");
    degenerate.add(f + ": " + os.str() + "; fix: remove it in a mesh editor (e.g. MeshLab 'Remove Zero Area "
                                         "Faces'), or set dropDegenerate");
  }
  finishRemoval(opts.dropDegenerate, "dropDegenerate", "dropped", r.degenerateTriangles, "degenerate triangles", keep,
                example, degenerate);
}

// 4. Duplicate triangles (same vertex set; removed if removeDuplicates): kept out of the topology checks below.
void RepairPass::checkDuplicates() {
  const std::size_t nt = mesh.triangles.size();
  std::vector<std::array<std::int32_t, 4>> keys(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    std::array<std::int32_t, 3> s{mesh.triangles[t][0], mesh.triangles[t][1], mesh.triangles[t][2]};
    std::sort(s.begin(), s.end());
    keys[t] = {s[0], s[1], s[2], static_cast<std::int32_t>(t)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> keep(nt, 1);
  Lister dup(r.warnings, opts.removeDuplicates ? 0 : maxListed);
  std::string example;
  for (std::size_t i = 1; i < nt; ++i) {
    if (keys[i][0] != keys[i - 1][0] || keys[i][1] != keys[i - 1][1] || keys[i][2] != keys[i - 1][2]) continue;
    std::size_t first = i - 1;
    while (first > 0 && keys[first - 1][0] == keys[i][0] && keys[first - 1][1] == keys[i][1] &&
           keys[first - 1][2] == keys[i][2]) {
      --first;
    }
    const auto t = static_cast<std::size_t>(keys[i][3]);
    const auto original = static_cast<std::size_t>(keys[first][3]);
    ++r.duplicateTriangles;
    keep[t] = 0;
    std::ostringstream os;
    os << "triangle " << fileIndex[t] << " " << triText(mesh.triangles[t]) << " duplicates triangle "
       << fileIndex[original];
    if (example.empty()) example = os.str();
    dup.add(f + ": " + os.str() + ": its contact force would count twice; fix: set removeDuplicates or delete "
                                  "it in a mesh editor (MeshLab 'Remove Duplicate Faces')");
  }
  finishRemoval(opts.removeDuplicates, "removeDuplicates", "removed", r.duplicateTriangles, "duplicate triangles", keep,
                example, dup);
  // Kept duplicates stay out of the topology checks; removed ones are gone.
  if (opts.removeDuplicates) active.assign(mesh.triangles.size(), 1);
  else active = keep;
}

// 5a. Edges: boundary edges and their loops, non-manifold edges.
void RepairPass::checkEdges(const EdgeTopology& topo) {
  DisjointSets loops(nv);
  Lister nonManifold(r.errors, maxListed);
  for (const MeshEdge& e : topo.edges) {
    if (e.useCount == 1) {
      ++r.boundaryEdges;
      loops.unite(e.v0, e.v1);
    } else if (e.useCount != 2) {
      ++r.nonManifoldEdges;
      std::ostringstream os;
      os << f << ": edge (vertex " << e.v0 << ", vertex " << e.v1 << ") is shared by " << e.useCount
         << " triangles (";
      for (std::int32_t k = 0; k < e.useCount; ++k) {
        os << (k ? ", " : "") << fileIndex[static_cast<std::size_t>(topo.uses[static_cast<std::size_t>(e.firstUse + k)].triangle)];
      }
      os << "): non-manifold, but a contact surface must be a sheet with at most two triangles per edge; fix: "
            "delete the extra triangles or split the surface (MeshLab 'Select Non Manifold Edges')";
      nonManifold.add(os.str());
    }
  }
  nonManifold.finish(f, "non-manifold edges");
  if (r.boundaryEdges > 0) {
    std::vector<char> seen(nv, 0);
    for (const MeshEdge& e : topo.edges) {
      if (e.useCount != 1) continue;
      const std::int32_t root = loops.find(e.v0);
      if (!seen[static_cast<std::size_t>(root)]) {
        seen[static_cast<std::size_t>(root)] = 1;
        ++r.boundaryLoops;
      }
    }
  }
}

// 5b. Triangle adjacency across manifold edges, with whether each pair agrees in orientation (inconsistent pairs
// listed).
TriangleAdjacency RepairPass::adjacencyOf(const EdgeTopology& topo) {
  const std::size_t nt = mesh.triangles.size();
  TriangleAdjacency A;
  std::vector<std::int32_t>& adjacencyStart = A.start;
  std::vector<Adjacent>& adjacent = A.adjacent;
  adjacencyStart.assign(nt + 1, 0);
  for (const MeshEdge& e : topo.edges) {
    if (e.useCount != 2) continue;
    ++adjacencyStart[static_cast<std::size_t>(topo.uses[static_cast<std::size_t>(e.firstUse)].triangle) + 1];
    ++adjacencyStart[static_cast<std::size_t>(topo.uses[static_cast<std::size_t>(e.firstUse) + 1].triangle) + 1];
  }
  for (std::size_t t = 0; t < nt; ++t) adjacencyStart[t + 1] += adjacencyStart[t];
  adjacent.resize(static_cast<std::size_t>(adjacencyStart[nt]));
  std::vector<std::int32_t> fill(adjacencyStart.begin(), adjacencyStart.end() - 1);
  Lister inconsistent(opts.fixOrientation ? r.info : r.errors, opts.fixOrientation ? 0 : maxListed);
  for (const MeshEdge& e : topo.edges) {
    if (e.useCount != 2) continue;
    const EdgeUse& a = topo.uses[static_cast<std::size_t>(e.firstUse)];
    const EdgeUse& b = topo.uses[static_cast<std::size_t>(e.firstUse) + 1];
    const bool consistent = a.forward != b.forward;
    adjacent[static_cast<std::size_t>(fill[static_cast<std::size_t>(a.triangle)]++)] = {b.triangle, consistent};
    adjacent[static_cast<std::size_t>(fill[static_cast<std::size_t>(b.triangle)]++)] = {a.triangle, consistent};
    if (consistent) continue;
    ++r.inconsistentEdges;
    std::ostringstream os;
    os << f << ": triangles " << fileIndex[static_cast<std::size_t>(a.triangle)] << " and "
       << fileIndex[static_cast<std::size_t>(b.triangle)] << " both traverse their shared edge (vertex "
       << (a.forward ? e.v0 : e.v1) << " -> vertex " << (a.forward ? e.v1 : e.v0)
       << ") the same way: inconsistent orientation (their normals point to opposite sides); fix: reorient the "
          "faces coherently (MeshLab 'Re-Orient all faces coherently') or set fixOrientation";
    inconsistent.add(os.str());
  }
  inconsistent.finish(f, "inconsistently oriented triangle pairs");
  return A;
}

// 5c. Orientation: flood fill each edge-connected part; flip[t] says whether t must be flipped to agree with the
// part's seed, and the side holding the majority of the part is kept (the others flipped if fixOrientation).
void RepairPass::checkOrientation(const TriangleAdjacency& A) {
  const std::size_t nt = mesh.triangles.size();
  const std::vector<std::int32_t>& adjacencyStart = A.start;
  const std::vector<Adjacent>& adjacent = A.adjacent;
  std::vector<std::int8_t> flip(nt, -1);
  std::vector<std::int32_t> queue, part;
  std::vector<std::int32_t> flipped;
  Lister nonOrientable(r.errors, maxListed);
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (!active[seed] || flip[seed] >= 0) continue;
    ++r.parts;
    bool orientable = true;
    queue.assign(1, static_cast<std::int32_t>(seed));
    part.clear();
    flip[seed] = 0;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const auto t = static_cast<std::size_t>(queue[qi]);
      part.push_back(queue[qi]);
      for (std::int32_t k = adjacencyStart[t]; k < adjacencyStart[t + 1]; ++k) {
        const Adjacent& adj = adjacent[static_cast<std::size_t>(k)];
        const auto u = static_cast<std::size_t>(adj.triangle);
        const std::int8_t want = static_cast<std::int8_t>(flip[t] ^ (adj.consistent ? 0 : 1));
        if (flip[u] < 0) {
          flip[u] = want;
          queue.push_back(adj.triangle);
        } else if (flip[u] != want) {
          orientable = false;
        }
      }
    }
    if (!orientable) {
      std::ostringstream os;
      os << f << ": the part containing triangle " << fileIndex[seed] << " (" << part.size()
         << " triangles) is not orientable (like a Moebius strip): no choice of normals is consistent; fix: "
            "cut the surface or rebuild it";
      nonOrientable.add(os.str());
      continue;
    }
    std::size_t ones = 0;
    for (std::int32_t t : part) ones += static_cast<std::size_t>(flip[static_cast<std::size_t>(t)]);
    const bool invert = 2 * ones > part.size();
    for (std::int32_t t : part) {
      if ((flip[static_cast<std::size_t>(t)] != 0) != invert) flipped.push_back(t);
    }
  }
  nonOrientable.finish(f, "non-orientable parts");
  std::sort(flipped.begin(), flipped.end());
  r.flippedTriangles = flipped.size();
  if (!flipped.empty()) {
    std::ostringstream list;
    for (std::size_t i = 0; i < std::min(flipped.size(), maxListed); ++i) {
      list << (i ? ", " : "") << fileIndex[static_cast<std::size_t>(flipped[i])];
    }
    if (flipped.size() > maxListed) list << ", ...";
    std::ostringstream os;
    if (opts.fixOrientation) {
      for (std::int32_t t : flipped) std::swap(mesh.triangles[static_cast<std::size_t>(t)][1], mesh.triangles[static_cast<std::size_t>(t)][2]);
      trianglesChanged = true;
      os << f << ": reoriented " << flipped.size() << " triangles to agree with the majority of their part "
         << "(fixOrientation): " << list.str();
      r.warnings.push_back(os.str());
    } else {
      os << f << ": " << flipped.size() << (flipped.size() == 1 ? " triangle is" : " triangles are")
         << " flipped against the majority of their part: " << list.str()
         << "; fix: reorient them or set fixOrientation";
      r.errors.push_back(os.str());
    }
  }
}

// 6. Vertices: coincident and unused.
void RepairPass::checkVertices() {
  std::vector<std::int32_t> order;
  order.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    if (used[v] && mesh.vertices_B[v].allFinite()) order.push_back(static_cast<std::int32_t>(v));
    if (!used[v]) ++r.unusedVertices;
  }
  auto pos = [&](std::int32_t v) -> const Vec3& { return mesh.vertices_B[static_cast<std::size_t>(v)]; };
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    const Vec3 &p = pos(a), &q = pos(b);
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  std::string example;
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (pos(order[i]) != pos(order[i - 1])) continue;
    ++r.coincidentVertices;
    if (example.empty()) {
      std::size_t first = i - 1;
      while (first > 0 && pos(order[first - 1]) == pos(order[i])) --first;
      example = "vertex " + std::to_string(order[i]) + " = vertex " + std::to_string(order[first]);
    }
  }
  if (r.coincidentVertices > 0) {
    std::ostringstream os;
    os << f << ": " << r.coincidentVertices << " vertices lie exactly on another vertex (e.g. " << example
       << "): the surface is cut there, so those edges count as boundary and neighbour lists stop; fix: set "
          "MeshReadOptions::weldVertices, or merge close vertices in a mesh editor";
    r.warnings.push_back(os.str());
  }
  if (r.unusedVertices > 0) {
    r.info.push_back(f + ": " + std::to_string(r.unusedVertices) + " vertices are used by no triangle (ignored)");
  }
}

// 7. Size against the expected units.
void RepairPass::checkSize() {
  Eigen::AlignedBox3d box;
  for (std::size_t v = 0; v < nv; ++v) {
    if (used[v] && mesh.vertices_B[v].allFinite()) box.extend(mesh.vertices_B[v]);
  }
  r.boundingBoxDiagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
  const double d = r.boundingBoxDiagonal;
  if (opts.expectedUnits == MeshUnits::Metres && !box.isEmpty()) {
    if (d > 1.0) {
      std::ostringstream os;
      os << f << " is " << num(d) << " units across (bounding-box diagonal); for a knee in metres this ";
      if (d <= 5000.0) os << "looks like millimetres: set scale 0.001 (MeshReadOptions::scale, or the mesh's "
                             "scale_factors in the model)";
      else os << "is far too large: check the file's units and the scale";
      r.warnings.push_back(os.str());
    } else if (d < 1e-3) {
      std::ostringstream os;
      os << f << " is " << num(d) << " units across (bounding-box diagonal); for a knee in metres that is under "
         << "1 mm: was a mm-to-m scale applied twice, or are the file's units not mm? check the scale";
      r.warnings.push_back(os.str());
    }
  }
}

// 8. Facts: counts, size, open or closed.
void RepairPass::reportFacts() {
  r.triangleCount = mesh.triangles.size();
  r.vertexCount = nv;
  {
    std::ostringstream os;
    os << f << ": " << r.triangleCount << " triangles, " << nv << " vertices, " << r.parts << " edge-connected part"
       << (r.parts == 1 ? "" : "s") << ", " << num(r.boundingBoxDiagonal) << " units across";
    r.info.push_back(os.str());
  }
  if (r.boundaryEdges > 0) {
    std::ostringstream os;
    os << f << ": open surface: " << r.boundaryEdges << " boundary edges in " << r.boundaryLoops << " loop"
       << (r.boundaryLoops == 1 ? "" : "s") << " (normal for a cartilage or implant contact surface)";
    r.info.push_back(os.str());
  } else {
    r.info.push_back(f + ": closed surface (no boundary edges)");
  }
}

}  // namespace

std::string MeshReport::text() const {
  std::ostringstream os;
  for (const std::string& m : errors) os << "error: " << m << "\n";
  for (const std::string& m : warnings) os << "warning: " << m << "\n";
  for (const std::string& m : info) os << "info: " << m << "\n";
  return os.str();
}

MeshReport validateMesh(const TriangleMesh& mesh, const MeshValidationOptions& opts) {
  TriangleMesh copy;
  copy.sourceFile = mesh.sourceFile;
  copy.vertices_B = mesh.vertices_B;
  copy.triangles = mesh.triangles;
  return repairMesh(copy, opts);
}

MeshReport repairMesh(TriangleMesh& mesh, const MeshValidationOptions& opts) {
  MeshReport r;
  r.file = mesh.sourceFile.empty() ? "<generated mesh>" : mesh.sourceFile;
  RepairPass P(mesh, opts, r);
  if (!P.checkIndices()) return r;
  P.used.assign(P.nv, 0);
  for (const Tri& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) P.used[static_cast<std::size_t>(t[k])] = 1;
  P.checkCoordinates();
  P.checkDegenerate();
  P.checkDuplicates();
  const EdgeTopology topo = buildEdgeTopology(mesh, P.active);
  P.checkEdges(topo);
  P.checkOrientation(P.adjacencyOf(topo));
  P.checkVertices();
  P.checkSize();
  P.reportFacts();
  // Per-triangle fields no longer match the triangles: finalizeMesh() recomputes them.
  if (P.trianglesChanged) {
    mesh.centroids_B.clear();
    mesh.normals_B.clear();
    mesh.areas.clear();
    mesh.neighbourStart.clear();
    mesh.neighbours.clear();
  }
  return r;
}

}  // namespace kneesim::geometry
