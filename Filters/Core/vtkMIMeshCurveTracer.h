// Private to MIMesh::FiltersCore: the curve tracer of vtkMIMeshPatchPartition, approximate
// shortest paths on a CutMesh after Kanai and Suzuki (the paper's reference [12]).
//
// CurveTracer::Search is weighted A* on a graph whose nodes are the mesh vertices and, with
// SearchRequest::Steiner > 0, Steiner points inside the edges (Count per edge, more on long
// edges); nodes are made lazily, so the cost follows the region searched. A search may be
// confined to a corridor of faces, may leave its source and enter its target only through
// given faces (a corner's sector), and may be kept off vertices and edges of curves already
// traced.
#ifndef vtkMIMeshCurveTracer_h
#define vtkMIMeshCurveTracer_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkMIMeshCutMesh.h"        // for CutMesh, Point
#include "vtkMIMeshKeyIndex.h"       // for KeyIndex

#include <algorithm> // for std::min, std::max
#include <array>     // for std::array
#include <cmath>     // for std::ceil
#include <utility>   // for std::pair
#include <vector>    // for std::vector

namespace mimesh
{
namespace partition
{
/// A node of the search graph: a mesh vertex, or Steiner point I (1..N) on edge (A < B).
struct Node
{
  vtkIdType A, B; // B == -1 for a vertex
  int I, N;       // Steiner point I of the N on its edge
  int Edge;       // the search's index of that edge (-1 for a vertex)
};

/// What one search looks for, and where it may go.
struct SearchRequest
{
  vtkIdType Source = -1, Target = -1;
  /// Steiner points per edge of mean length (0: the mesh edges only).
  int Steiner = 0;
  const std::vector<char>* Corridor = nullptr;    // faces the search may use (null: all)
  const std::vector<char>* SourceFaces = nullptr; // faces it may leave the source through
  const std::vector<char>* TargetFaces = nullptr; // faces it may enter the target through
  /// Keep off the traced curves, other corners and Reserved vertices.
  bool Block = true;
  const std::vector<char>* Reserved = nullptr; // vertices nobody but their own curve may use
  /// A*'s heuristic is this times the straight-line distance to the target: above 1 the path
  /// found may be longer than the graph's shortest, by at most this factor (closed nodes are
  /// not reopened; the bound holds for a consistent heuristic, Likhachev et al. 2003).
  double HeuristicWeight = 1.0;

  /// Whether the path may not pass through vertex v of `mesh`: another corner, a vertex of a
  /// traced curve, or another curve's mid-point (never its own ends).
  bool Blocks(const CutMesh& mesh, vtkIdType v) const
  {
    if (!this->Block || v == this->Source || v == this->Target)
    {
      return false;
    }
    return mesh.OnCurve(v) ||
           (this->Reserved && v < static_cast<vtkIdType>(this->Reserved->size()) &&
             (*this->Reserved)[v]);
  }
};

/// Marks on a mesh's elements (faces or vertices) kept from one use to the next: Reset clears
/// only what was marked since the last one, so that a use costs what it marks, not the
/// mesh's size (the cut mesh grows as curves are cut in: Reset grows the marks with it).
class Marks
{
public:
  void Reset(size_t size)
  {
    for (vtkIdType i : this->Marked)
    {
      this->Value[i] = 0;
    }
    this->Marked.clear();
    if (this->Value.size() < size)
    {
      this->Value.resize(size, 0);
    }
  }
  void Mark(vtkIdType i, char value = 1)
  {
    if (!this->Value[i])
    {
      this->Marked.push_back(i);
    }
    this->Value[i] = value;
  }
  char operator[](vtkIdType i) const { return this->Value[i]; }
  const std::vector<char>& Values() const { return this->Value; }

private:
  std::vector<char> Value;
  std::vector<vtkIdType> Marked;
};

/// The faces of every vertex within `rings` - 1 rings of a path's vertices (and the faces of
/// the outermost ring's vertices): where the refined search may go. Each vertex in it knows
/// its ring (1 on the path).
class MIMESHFILTERSCORE_EXPORT Corridor
{
public:
  void Grow(const CutMesh& mesh, const std::vector<PathPoint>& path, int rings);
  /// Per mesh face: 1 inside the corridor.
  const std::vector<char>& Faces() const { return this->FaceMarks.Values(); }
  /// The outermost ring that a path's nodes reach (0 when none lies in the corridor).
  int Reach(const std::vector<Node>& path) const;

private:
  Marks FaceMarks;
  Marks Near; // ring + 1 of each vertex in the corridor, 0 outside
  std::vector<vtkIdType> Frontier, Grown;
};

class MIMESHFILTERSCORE_EXPORT CurveTracer
{
public:
  /// Edges longer than `spacing` (the mean edge length) get proportionally more Steiner
  /// points; 0 gives every edge the same number.
  CurveTracer(const CutMesh& mesh, double spacing);

  /// Steiner points on edge (a, b) for `steiner` per edge of mean length: at least
  /// `steiner`, at most four times as many.
  int Count(vtkIdType a, vtkIdType b, int steiner) const
  {
    if (steiner <= 0 || this->Spacing <= 0.0)
    {
      return steiner;
    }
    const double wanted = Distance(this->Mesh.P[a], this->Mesh.P[b]) / this->Spacing * steiner;
    return std::max(steiner, std::min(4 * steiner, static_cast<int>(std::ceil(wanted))));
  }

  /// Shortest path as nodes from source to target (A*, Euclidean heuristic); empty when there
  /// is none. Each face's nodes are looked up once per search and cached, and so are the
  /// faces of each edge.
  std::vector<Node> Search(const SearchRequest& r);

  /// Whether end v of the path (source or target) has no neighbour along the mesh edges that
  /// the path may use: every vertex of its allowed faces is blocked. (At a corner whose
  /// sector the curves already traced have closed off.)
  bool ClosedOff(const SearchRequest& r, vtkIdType v, const std::vector<char>* allowed) const;

  /// Where node n lies on its edge, as a fraction from A (0 for a vertex).
  static double Fraction(const Node& n) { return n.B < 0 ? 0.0 : double(n.I) / double(n.N + 1); }

  const CutMesh& GetMesh() const { return this->Mesh; }

  /// The corridor TraceSegment's refined searches grow, kept between them.
  Corridor& GetCorridor() { return this->Scratch; }

  Point Position(const Node& n) const
  {
    if (n.B < 0)
    {
      return this->Mesh.P[n.A];
    }
    return PointOnEdge(this->Mesh.P[n.A], this->Mesh.P[n.B], Fraction(n));
  }

private:
  // The search's steps are defined inline in the .cxx, the only place that calls them: the
  // library is built with -fPIC and default visibility, where GCC does not inline a function
  // of external linkage that is not inline (it could be interposed), and these run in the
  // search's inner loop, as the lambdas they were did.
  //
  // A 4-ary heap of node ids keyed by A*'s f = Dist + H, with each node's place kept in
  // HeapPos, so that a shorter distance lowers the key in place instead of pushing the
  // node again. The key is kept beside the id, so that sifting reads no node state. Lower(q)
  // inserts q, or moves it up after its Dist fell.
  struct HeapEntry
  {
    double Key;
    int Node;
  };
  static constexpr int Arity = 4; // children per heap node: fewer levels to sift through
  inline void Lower(int q);
  inline int PopMin();

  struct FaceCache
  {
    unsigned Stamp = 0;
    std::array<int, 3> Vertex, EdgeBase, EdgeCount;
  };
  // The Steiner points of one edge (Count nodes from Base) and where its faces are listed in
  // EdgeFaces (FirstFace -1 until first needed).
  struct EdgeNodes
  {
    int Base, Count, FirstFace, FaceCount;
  };

  // Forgets the last search (in O(1) for the per-vertex and per-face caches: a new stamp).
  inline void Reset();
  inline int AddNode(const Node& n, const Point& p, bool blocked);
  inline int NodeOfVertex(vtkIdType v);
  // The Steiner points of edge (a, b), made on first use: (first node, count).
  inline std::pair<int, int> SteinerBase(vtkIdType a, vtkIdType b);
  // The nodes of face f: its three vertices, then each edge's Steiner points.
  inline const FaceCache& FaceNodesOf(vtkIdType f);
  // The live faces of the edge of Steiner points `edge` (A < B), as a range of EdgeFaces.
  inline std::pair<int, int> FacesOfSteinerEdge(int edge, vtkIdType a, vtkIdType b);
  // Relaxes the nodes around node n (closed now) through each face it lies in.
  inline void Expand(int n, int source);

  const CutMesh& Mesh;
  double Spacing;
  unsigned Stamp = 0;
  // The search under way (Search sets both).
  const SearchRequest* Request = nullptr;
  Point Target{};
  // The search's state of each node, one array per field: flags (one byte each, read on
  // every relaxation, they stay in cache), position, A*'s heuristic H (the straight-line
  // distance to the target), distance from the source, parent, and place in Heap (-1 when
  // not in it). A run of Steiner points is contiguous in each, for Expand's pass over a run.
  enum : unsigned char
  {
    DoneFlag = 1,
    BlockedFlag = 2,
    TargetFlag = 4
  };
  static constexpr int MaxRun = 4 * 32; // Count()'s largest, for SteinerPoints' largest
  std::vector<HeapEntry> Heap;
  std::vector<Node> Nodes;
  std::vector<unsigned char> Flags;
  std::vector<double> X, Y, Z, H, Dist;
  std::vector<int> Parent, HeapPos;
  std::vector<EdgeNodes> Edges;
  std::vector<vtkIdType> EdgeFaces;
  KeyIndex EdgeIndex;
  std::vector<unsigned> VertexStamp;
  std::vector<int> VertexNode;
  std::vector<FaceCache> FaceNodes;
  Corridor Scratch;
};
/// How TraceSegment refines and shortens (vtkMIMeshPatchPartition's parameters).
struct RefineSettings
{
  int SteinerPoints = 3; // per edge of mean length in the refined search; 0: no refined search
  int CorridorRings = 8; // rings of faces around the path that the refined search may use
  double HeuristicWeight = 1.03; // the refined search's A* weight
  bool Straighten = true;        // shorten each path exactly (CurveStraightener)
  double MeanEdge = 0.0;         // mean edge length: the Steiner spacing, the straightener's scale
};

/// The path from coarse.Source to coarse.Target after Kanai and Suzuki's selective refinement:
/// a coarse search on the mesh edges (coarse.Steiner is ignored); where that finds nothing,
/// the repair: one Steiner point inside every edge (`repaired` tells). Then, up to four times
/// while the refined path runs within two rings of the corridor's rim, a refined search with
/// settings.SteinerPoints in a corridor of settings.CorridorRings around the best path so far.
/// Each path is shortened exactly (settings.Straighten) and the shortest is kept, then
/// regularized and shortcut (CurveStraightener). False when there is no path at all.
MIMESHFILTERSCORE_EXPORT bool TraceSegment(CurveTracer& tracer, const SearchRequest& coarse,
  const RefineSettings& settings, std::vector<PathPoint>& result, bool& repaired);
} // namespace partition
} // namespace mimesh

#endif
