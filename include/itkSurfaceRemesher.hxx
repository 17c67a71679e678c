/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSurfaceRemesher_hxx
#define itkSurfaceRemesher_hxx

#include "itkSurfaceRemesher.h"
#include "itkInterleavedParallelizeArray.h"
#include "itkMultiThreaderBase.h"
#include "itkTriangleNormal.h"
#include "itkQuadEdgeMeshEulerOperatorCreateCenterVertexFunction.h"
#include "itkQuadEdgeMeshEulerOperatorFlipEdgeFunction.h"
#include "itkQuadEdgeMeshEulerOperatorJoinFacetFunction.h"
#include "itkQuadEdgeMeshEulerOperatorJoinVertexFunction.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace itk {
namespace SurfaceRemesherDetail {
// The sine of a triangle's smallest angle (opposite its shortest side): 0 for a degenerate one.
template <typename TPoint>
double
MinimumAngleSine(const TPoint & a, const TPoint & b, const TPoint & c)
{
  const double ab = a.EuclideanDistanceTo(b), bc = b.EuclideanDistanceTo(c), ca = c.EuclideanDistanceTo(a);
  const double longest = std::max({ ab, bc, ca });
  const double middle = ab + bc + ca - longest - std::min({ ab, bc, ca });
  const double product = longest * middle;
  return product > 0.0 ? TriangleNormal(a, b, c).GetNorm() / product : 0.0;
}
} // namespace SurfaceRemesherDetail

template <typename TMesh>
void
SurfaceRemesher<TMesh>::Remesh(MeshType * mesh)
{
  if (mesh == nullptr)
  {
    itkExceptionMacro("Remesh: the mesh is null");
  }
  if (!m_Projector)
  {
    itkExceptionMacro("Remesh: no projector; SetProjector with the function that moves a point onto the surface");
  }
  m_NumberOfFlips = 0;
  m_NumberOfSplits = 0;
  m_NumberOfCollapses = 0;
  for (unsigned int i = 0; i < m_NumberOfIterations; ++i)
  {
    if (m_MaximumEdgeLength > 0.0)
    {
      m_NumberOfSplits += this->SplitLongEdges(mesh);
    }
    if (m_MinimumEdgeLength > 0.0)
    {
      m_NumberOfCollapses += this->CollapseShortEdges(mesh);
    }
    m_NumberOfFlips += this->FlipEdges(mesh);
    m_NumberOfUnprojectedVertices = this->RelaxAndProject(mesh);
  }
}

namespace SurfaceRemesherDetail {
// The edges of a QuadEdgeMesh by their end points (low, high), sorted: a fixed order to visit them in
// while the operators change the edge container.
template <typename TMesh>
std::vector<std::pair<typename TMesh::PointIdentifier, typename TMesh::PointIdentifier>>
SortedEdges(const TMesh * mesh)
{
  std::vector<std::pair<typename TMesh::PointIdentifier, typename TMesh::PointIdentifier>> edges;
  for (auto it = mesh->GetEdgeCells()->Begin(); it != mesh->GetEdgeCells()->End(); ++it)
  {
    const auto * cell = dynamic_cast<const typename TMesh::EdgeCellType *>(it.Value());
    if (cell != nullptr)
    {
      edges.emplace_back(std::minmax(cell->GetQEGeom()->GetOrigin(), cell->GetQEGeom()->GetDestination()));
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

// The edge a -> b, or null where it or an end point has gone (removed by an earlier operation).
template <typename TMesh>
typename TMesh::QEType *
EdgeBetween(TMesh * mesh, typename TMesh::PointIdentifier a, typename TMesh::PointIdentifier b)
{
  if (!mesh->GetPoints()->IndexExists(a) || !mesh->GetPoints()->IndexExists(b))
  {
    return nullptr;
  }
  return mesh->FindEdge(a, b);
}

// The two triangles at an internal edge a -> b: c opposite on its left, d on its right; false otherwise.
template <typename TQE, typename TId>
bool
OppositeVertices(TQE * e, TId & c, TId & d)
{
  if (e == nullptr || !e->IsInternal() || !e->IsLeftSet() || !e->IsRightSet())
  {
    return false;
  }
  TQE * left = e->GetLnext();
  TQE * right = e->GetSym()->GetLnext();
  if (left->GetLnext()->GetLnext() != e || right->GetLnext()->GetLnext() != e->GetSym())
  {
    return false;
  }
  c = left->GetDestination();
  d = right->GetDestination();
  return c != d;
}

// The midpoint of two points.
template <typename TPoint>
TPoint
Midpoint(const TPoint & a, const TPoint & b)
{
  TPoint m = a;
  for (unsigned int k = 0; k < 3; ++k)
  {
    m[k] = 0.5 * (a[k] + b[k]);
  }
  return m;
}

// A QuadEdgeMesh point with new coordinates: its edge entry stays, only the place changes.
template <typename TPoint>
TPoint
MovedTo(TPoint point, const TPoint & place)
{
  for (unsigned int k = 0; k < 3; ++k)
  {
    point[k] = place[k];
  }
  return point;
}

// The vertices where the surface pinches: more edges end at them than their Onext ring holds (two fans of
// triangles that meet at one point). ITK's Euler operators see only the ring: JoinVertex on such a vertex
// moved one fan to the kept vertex and left the other fan's edges at a deleted point (ACDC patient024; the next
// flip crashed on it). The remesher leaves them and their edges alone.
template <typename TMesh>
std::unordered_set<typename TMesh::PointIdentifier>
PinchedVertices(const TMesh * mesh)
{
  std::unordered_map<typename TMesh::PointIdentifier, unsigned int> ends;
  for (auto it = mesh->GetEdgeCells()->Begin(); it != mesh->GetEdgeCells()->End(); ++it)
  {
    if (const auto * cell = dynamic_cast<const typename TMesh::EdgeCellType *>(it.Value()))
    {
      ++ends[cell->GetQEGeom()->GetOrigin()];
      ++ends[cell->GetQEGeom()->GetDestination()];
    }
  }
  std::unordered_set<typename TMesh::PointIdentifier> pinched;
  for (const auto & [v, count] : ends)
  {
    const auto * ring = mesh->GetPoints()->IndexExists(v) ? mesh->FindEdge(v) : nullptr;
    if (ring == nullptr || ring->GetOrder() != count)
    {
      pinched.insert(v);
    }
  }
  return pinched;
}

// Visits every edge between two triangles once, in a fixed order, with its end points a -> b and the
// vertices c opposite on its left and d on its right; an edge that an earlier visit removed is skipped, and so
// is one with a pinched vertex among a, b, c, d (found when the pass begins).
template <typename TMesh, typename TVisit>
void
ForEachEdgeBetweenTriangles(TMesh * mesh, TVisit visit)
{
  const auto pinched = PinchedVertices(mesh);
  for (const auto & ends : SortedEdges(mesh))
  {
    typename TMesh::QEType *        e = EdgeBetween(mesh, ends.first, ends.second);
    typename TMesh::PointIdentifier c{}, d{};
    if (OppositeVertices(e, c, d) && !pinched.count(ends.first) && !pinched.count(ends.second) && !pinched.count(c) &&
        !pinched.count(d))
    {
      visit(e, e->GetOrigin(), e->GetDestination(), c, d);
    }
  }
}
} // namespace SurfaceRemesherDetail

template <typename TMesh>
SizeValueType
SurfaceRemesher<TMesh>::SplitLongEdges(MeshType * mesh)
{
  using namespace SurfaceRemesherDetail;
  auto joinFacet = QuadEdgeMeshEulerOperatorJoinFacetFunction<MeshType, QEType>::New();
  joinFacet->SetInput(mesh);
  auto centerVertex = QuadEdgeMeshEulerOperatorCreateCenterVertexFunction<MeshType, QEType>::New();
  centerVertex->SetInput(mesh);
  SizeValueType splits = 0;
  ForEachEdgeBetweenTriangles(
    mesh, [&](QEType * e, PointIdentifier a, PointIdentifier b, PointIdentifier, PointIdentifier) {
      const PointType pa = mesh->GetPoint(a);
      const PointType pb = mesh->GetPoint(b);
      if (pa.EuclideanDistanceTo(pb) <= m_MaximumEdgeLength)
      {
        return;
      }
      // Only where the surface is: a midpoint that cannot be projected lies where the surface is undefined
      // (a cavity that closes at end-systole); splitting there refines nothing and, frame after frame,
      // doubled the vertices (ACDC patient024: 18 thousand to 480 thousand in five frames).
      PointType probe = Midpoint(pa, pb);
      if (!m_Projector(probe))
      {
        return;
      }
      // Euler operators: JoinFacet removes a-b and merges the two triangles into the quad (a, d, b, c);
      // CreateCenterVertex adds a vertex inside it joined to all four corners; that vertex goes to the
      // midpoint of a-b. Orientation is kept by both.
      QEType * quadEdge = joinFacet->Evaluate(e);
      if (quadEdge == nullptr)
      {
        return;
      }
      if (centerVertex->Evaluate(quadEdge) == nullptr)
      {
        itkExceptionMacro("SplitLongEdges: could not re-triangulate the quad of edge " << a << "-" << b);
      }
      const PointIdentifier mid = centerVertex->GetNewPointID();
      mesh->SetPoint(mid, MovedTo(mesh->GetPoint(mid), Midpoint(pa, pb)));
      mesh->SetPointData(mid, static_cast<typename MeshType::PixelType>(m_NextVertexIdentifier++));
      ++splits;
    });
  return splits;
}

template <typename TMesh>
SizeValueType
SurfaceRemesher<TMesh>::CollapseShortEdges(MeshType * mesh) const
{
  using namespace SurfaceRemesherDetail;
  using JoinType = QuadEdgeMeshEulerOperatorJoinVertexFunction<MeshType, QEType>;
  auto join = JoinType::New();
  join->SetInput(mesh);
  SizeValueType collapses = 0;
  ForEachEdgeBetweenTriangles(
    mesh, [&](QEType * e, PointIdentifier a, PointIdentifier b, PointIdentifier c, PointIdentifier d) {
      const PointType pa = mesh->GetPoint(a);
      const PointType pb = mesh->GetPoint(b);
      if (pa.EuclideanDistanceTo(pb) >= m_MinimumEdgeLength || mesh->FindEdge(c)->GetOrder() <= 3 ||
          mesh->FindEdge(d)->GetOrder() <= 3)
      {
        return;
      }
      const PointType m = Midpoint(pa, pb);
      // No triangle around a or b may turn over when both move to m, and no edge to m may come out longer than
      // the maximum (Botsch and Kobbelt's rule): the next split would undo the collapse, and the two together
      // leave the mesh denser every frame (Sunnybrook SC-HF-I-1: 12,415 vertices to 36,775 over the cycle).
      bool refused = false;
      for (const PointIdentifier v : { a, b })
      {
        QEType * start = mesh->FindEdge(v);
        QEType * f = start;
        do
        {
          const PointIdentifier q = f->GetDestination();
          const PointIdentifier r = f->GetOnext()->GetDestination();
          refused =
            refused || (m_MaximumEdgeLength > 0.0 && m.EuclideanDistanceTo(mesh->GetPoint(q)) > m_MaximumEdgeLength);
          if (f->IsLeftSet() && q != a && q != b && r != a && r != b)
          {
            // The face on the left of f is (v, q, next around v); its normal must keep its sense.
            const PointIdentifier w = f->GetLnext()->GetDestination();
            const auto            before = TriangleNormal(mesh->GetPoint(v), mesh->GetPoint(q), mesh->GetPoint(w));
            const auto            after = TriangleNormal(m, mesh->GetPoint(q), mesh->GetPoint(w));
            refused = refused || before * after <= 0.0;
          }
          f = f->GetOnext();
        } while (f != start && !refused);
      }
      if (refused)
      {
        return;
      }
      // JoinVertex sets one end aside (GetOldPointID; the edge's origin a in its general case) and refuses
      // non-manifold results; the other end stays, and moves to the midpoint. (This moved the end set aside, so
      // the vertex that stayed never moved.)
      if (join->Evaluate(e) == nullptr)
      {
        return;
      }
      const auto removed = join->GetOldPointID();
      const auto kept = removed == a ? b : a;
      mesh->SetPoint(kept, MovedTo(mesh->GetPoint(kept), m));
      mesh->DeletePoint(removed);
      ++collapses;
    });
  return collapses;
}

template <typename TMesh>
SizeValueType
SurfaceRemesher<TMesh>::FlipEdges(MeshType * mesh) const
{
  using namespace SurfaceRemesherDetail;
  using FlipType = QuadEdgeMeshEulerOperatorFlipEdgeFunction<MeshType, QEType>;
  auto flip = FlipType::New();
  flip->SetInput(mesh);
  SizeValueType flips = 0;
  ForEachEdgeBetweenTriangles(
    mesh, [&](QEType * e, PointIdentifier a, PointIdentifier b, PointIdentifier c, PointIdentifier d) {
      if (mesh->FindEdge(c, d) != nullptr)
      {
        return;
      }
      auto      valence = [&](PointIdentifier v) { return static_cast<int>(mesh->FindEdge(v)->GetOrder()); };
      const int va = valence(a), vb = valence(b), vc = valence(c), vd = valence(d);
      if (va <= 3 || vb <= 3)
      {
        return; // a flip would leave a vertex of valence 2
      }
      auto      squared = [](int x) { return (x - 6) * (x - 6); };
      const int before = squared(va) + squared(vb) + squared(vc) + squared(vd);
      const int after = squared(va - 1) + squared(vb - 1) + squared(vc + 1) + squared(vd + 1);
      if (after > before)
      {
        return;
      }
      const PointType pa = mesh->GetPoint(a), pb = mesh->GetPoint(b), pc = mesh->GetPoint(c), pd = mesh->GetPoint(d);
      // Where the valences do not care, flip only if the smallest angle of the pair grows (Delaunay-like).
      if (after == before && std::min(MinimumAngleSine(pc, pd, pb), MinimumAngleSine(pd, pc, pa)) <=
                               std::min(MinimumAngleSine(pa, pb, pc), MinimumAngleSine(pb, pa, pd)))
      {
        return;
      }
      // No fold: the new triangles (c, d, b) and (d, c, a) must face the way the old ones did.
      const auto old = TriangleNormal(pa, pb, pc) + TriangleNormal(pb, pa, pd);
      const auto n1 = TriangleNormal(pc, pd, pb);
      const auto n2 = TriangleNormal(pd, pc, pa);
      if (n1 * old <= 0.0 || n2 * old <= 0.0 || n1 * n2 <= 0.25 * n1.GetNorm() * n2.GetNorm())
      {
        return;
      }
      if (flip->Evaluate(e) != nullptr)
      {
        ++flips;
      }
    });
  return flips;
}

template <typename TMesh>
SizeValueType
SurfaceRemesher<TMesh>::RelaxAndProject(MeshType * mesh) const
{
  using namespace SurfaceRemesherDetail;
  // Each vertex's ring of neighbours, in order around it, from the current connectivity.
  std::vector<PointIdentifier>              ids;
  std::vector<std::vector<PointIdentifier>> rings;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    QEType * start = mesh->FindEdge(it.Index());
    if (start == nullptr)
    {
      continue; // a vertex set aside
    }
    ids.push_back(it.Index());
    rings.emplace_back();
    QEType * e = start;
    do
    {
      rings.back().push_back(e->GetDestination());
      e = e->GetOnext();
    } while (e != start);
  }
  std::vector<PointType>     moved(ids.size());
  std::vector<unsigned char> projected(ids.size(), 1);
  MultiThreaderBase::Pointer threader = MultiThreaderBase::New();
  if (m_NumberOfWorkUnits > 0)
  {
    threader->SetNumberOfWorkUnits(m_NumberOfWorkUnits);
  }
  InterleavedParallelizeArray(threader, ids.size(), [&](SizeValueType i) {
    const PointType   p = mesh->GetPoint(ids[i]);
    const auto &      ring = rings[i];
    Vector<double, 3> normal;
    normal.Fill(0.0);
    Vector<double, 3> centroid;
    centroid.Fill(0.0);
    for (std::size_t k = 0; k < ring.size(); ++k)
    {
      const PointType q = mesh->GetPoint(ring[k]);
      const PointType r = mesh->GetPoint(ring[(k + 1) % ring.size()]);
      normal += TriangleNormal(p, q, r);
      for (unsigned int d = 0; d < 3; ++d)
      {
        centroid[d] += (q[d] - p[d]) / static_cast<double>(ring.size());
      }
    }
    const Vector<double, 3> umbrella = centroid;
    const double            norm = normal.GetNorm();
    if (norm > 0.0)
    {
      normal /= norm;
      centroid -= normal * (centroid * normal);
    }
    PointType target = p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      target[d] += m_RelaxationFactor * centroid[d];
    }
    projected[i] = m_Projector(target);
    if (!projected[i])
    {
      // Where the surface is undefined (too little boundary evidence, e.g. at a thin apex), the mesh
      // spans the gap as a membrane: the whole step to the neighbours' centroid, which irons out folds
      // that a tangential step would keep.
      target = p;
      for (unsigned int d = 0; d < 3; ++d)
      {
        target[d] += m_RelaxationFactor * umbrella[d];
      }
    }
    moved[i] = target;
  });
  SizeValueType failed = 0;
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    mesh->SetPoint(ids[i], moved[i]);
    failed += projected[i] ? 0 : 1;
  }
  return failed;
}

template <typename TMesh>
void
SurfaceRemesher<TMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfIterations: " << m_NumberOfIterations << std::endl;
  os << indent << "RelaxationFactor: " << m_RelaxationFactor << std::endl;
  os << indent << "MinimumEdgeLength: " << m_MinimumEdgeLength << std::endl;
  os << indent << "MaximumEdgeLength: " << m_MaximumEdgeLength << std::endl;
  os << indent << "NextVertexIdentifier: " << m_NextVertexIdentifier << std::endl;
  os << indent << "NumberOfWorkUnits: " << m_NumberOfWorkUnits << std::endl;
  os << indent << "Projector: " << (m_Projector ? "set" : "none") << std::endl;
  os << indent << "NumberOfSplits: " << m_NumberOfSplits << std::endl;
  os << indent << "NumberOfCollapses: " << m_NumberOfCollapses << std::endl;
  os << indent << "NumberOfFlips: " << m_NumberOfFlips << std::endl;
  os << indent << "NumberOfUnprojectedVertices: " << m_NumberOfUnprojectedVertices << std::endl;
}

} // end namespace itk
#endif
