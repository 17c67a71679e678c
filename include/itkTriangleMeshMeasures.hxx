/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkTriangleMeshMeasures_hxx
#define itkTriangleMeshMeasures_hxx

#include "itkTriangleMeshMeasures.h"
#include "itkMacro.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>
#include <set>
#include <utility>

namespace itk {

template <typename TMesh>
TriangleMeshMeasures
TriangleMeshMeasures::Compute(const TMesh * mesh)
{
  if (mesh == nullptr)
  {
    itkGenericExceptionMacro("TriangleMeshMeasures: the mesh is null");
  }
  using IdType = typename TMesh::PointIdentifier;
  TriangleMeshMeasures m;
  // For each undirected edge (low, high): how many triangles use it low->high and high->low.
  std::map<std::pair<IdType, IdType>, std::pair<unsigned int, unsigned int>> edges;
  std::set<IdType>                                                           used;
  // For each point, the far edges (the other two points) of its triangles: its fans are their components.
  std::map<IdType, std::vector<std::pair<IdType, IdType>>> farEdges;
  double                                                   edgeLengthSum = 0.0;

  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const auto * cell = it.Value();
    if (cell == nullptr || cell->GetDimension() != 2)
    {
      continue; // a QuadEdgeMesh keeps its edges as cells too
    }
    if (cell->GetNumberOfPoints() != 3)
    {
      itkGenericExceptionMacro("TriangleMeshMeasures: cell " << it.Index() << " has " << cell->GetNumberOfPoints()
                                                             << " points; only triangles are allowed");
    }
    IdType       v[3];
    unsigned int k = 0;
    for (auto pit = cell->PointIdsBegin(); pit != cell->PointIdsEnd(); ++pit)
    {
      v[k++] = *pit;
    }
    ++m.numberOfTriangles;
    const auto   p0 = mesh->GetPoint(v[0]);
    const auto   p1 = mesh->GetPoint(v[1]);
    const auto   p2 = mesh->GetPoint(v[2]);
    const auto   e1 = p1 - p0;
    const auto   e2 = p2 - p0;
    const double cx = e1[1] * e2[2] - e1[2] * e2[1];
    const double cy = e1[2] * e2[0] - e1[0] * e2[2];
    const double cz = e1[0] * e2[1] - e1[1] * e2[0];
    const double doubleArea = std::sqrt(cx * cx + cy * cy + cz * cz);
    m.area += 0.5 * doubleArea;
    // The tetrahedron (origin, p0, p1, p2): p0 . (p1 - p0) x (p2 - p0) = p0 . p1 x p2.
    m.signedVolume += (p0[0] * cx + p0[1] * cy + p0[2] * cz) / 6.0;
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || doubleArea <= 0.0)
    {
      ++m.degenerateTriangles;
    }
    else
    {
      // The smallest angle is opposite the shortest side: sin = 2 area / (product of the other two).
      const double a = p1.EuclideanDistanceTo(p2);
      const double b = p0.EuclideanDistanceTo(p2);
      const double c = p0.EuclideanDistanceTo(p1);
      const double shortest = std::min({ a, b, c });
      const double longest = std::max({ a, b, c });
      const double middle = a + b + c - shortest - longest;
      const double sine = doubleArea / (middle * longest);
      m.smallAngleTriangles += sine < std::sin(20.0 * 3.14159265358979323846 / 180.0);
    }
    for (unsigned int j = 0; j < 3; ++j)
    {
      used.insert(v[j]);
      farEdges[v[j]].emplace_back(v[(j + 1) % 3], v[(j + 2) % 3]);
      const IdType a = v[j];
      const IdType b = v[(j + 1) % 3];
      auto &       count = edges[std::minmax(a, b)];
      if (count.first + count.second == 0)
      {
        edgeLengthSum += mesh->GetPoint(a).EuclideanDistanceTo(mesh->GetPoint(b));
      }
      (a < b ? count.first : count.second) += 1;
    }
  }
  m.numberOfPoints = used.size();
  m.numberOfEdges = edges.size();
  std::map<IdType, unsigned int> valence;
  for (const auto & e : edges)
  {
    ++valence[e.first.first];
    ++valence[e.first.second];
  }
  for (const auto & v : valence)
  {
    m.valenceSixPoints += v.second == 6;
  }
  for (const auto & e : edges)
  {
    const unsigned int n = e.second.first + e.second.second;
    if (n == 1)
    {
      ++m.boundaryEdges;
    }
    else if (n > 2)
    {
      ++m.nonManifoldEdges;
    }
    else if (e.second.first != 1)
    {
      ++m.misorientedEdges;
    }
  }
  for (const auto & [point, far] : farEdges)
  {
    // Union-find over the point's neighbours, joined by each triangle's far edge.
    std::map<IdType, IdType> parent;
    const auto               root = [&parent](IdType x) {
      while (parent[x] != x)
      {
        x = parent[x] = parent[parent[x]];
      }
      return x;
    };
    for (const auto & [a, b] : far)
    {
      parent.emplace(a, a);
      parent.emplace(b, b);
    }
    std::size_t fans = parent.size();
    for (const auto & [a, b] : far)
    {
      const IdType ra = root(a), rb = root(b);
      if (ra != rb)
      {
        parent[ra] = rb;
        --fans;
      }
    }
    m.nonManifoldPoints += fans > 1;
  }
  m.meanEdgeLength = m.numberOfEdges > 0 ? edgeLengthSum / static_cast<double>(m.numberOfEdges) : 0.0;
  return m;
}

inline std::ostream &
operator<<(std::ostream & os, const TriangleMeshMeasures & m)
{
  os << m.numberOfPoints << " points, " << m.numberOfTriangles << " triangles, " << m.numberOfEdges << " edges, "
     << m.boundaryEdges << " boundary, " << m.nonManifoldEdges << " non-manifold, " << m.misorientedEdges
     << " misoriented, " << m.nonManifoldPoints << " pinched points, " << m.degenerateTriangles << " degenerate; "
     << 100.0 * m.SmallAngleFraction() << "% of triangles with an angle below 20 degrees, "
     << 100.0 * m.ValenceSixFraction() << "% of points of valence 6; Euler characteristic " << m.EulerCharacteristic()
     << "; volume " << m.signedVolume << " mm^3, area " << m.area << " mm^2, mean edge " << m.meanEdgeLength << " mm";
  return os;
}

} // end namespace itk
#endif
