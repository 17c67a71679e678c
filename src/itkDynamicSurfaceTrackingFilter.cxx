/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceTrackingFilter.h"
#include "itkMeshOutputGraft.h"
#include "itkMeshPolyDataBridge.h"
#include "itkInterleavedParallelizeArray.h"
#include "itkMultiThreaderBase.h"
#include "itkSurfaceRemesher.h"
#include "itkTriangleNormal.h"
#include "itkTriangleMeshMeasures.h"

#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace itk {
namespace {
using QEMeshType = DynamicSurfaceQuadEdgeMesh;
using MeshType = DynamicSurfaceMesh;

// The triangles of a QuadEdgeMesh as (face id, three point ids in order).
std::vector<std::pair<QEMeshType::CellIdentifier, std::array<QEMeshType::PointIdentifier, 3>>>
Triangles(const QEMeshType * mesh)
{
  std::vector<std::pair<QEMeshType::CellIdentifier, std::array<QEMeshType::PointIdentifier, 3>>> triangles;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const auto * cell = it.Value();
    if (cell == nullptr || cell->GetDimension() != 2 || cell->GetNumberOfPoints() != 3)
    {
      continue;
    }
    std::array<QEMeshType::PointIdentifier, 3> ids;
    unsigned int                               k = 0;
    for (auto p = cell->PointIdsBegin(); p != cell->PointIdsEnd(); ++p)
    {
      ids[k++] = *p;
    }
    triangles.emplace_back(it.Index(), ids);
  }
  return triangles;
}

Vector<double, 3>
Normal(const QEMeshType * mesh, const std::array<QEMeshType::PointIdentifier, 3> & t)
{
  return TriangleNormal(mesh->GetPoint(t[0]), mesh->GetPoint(t[1]), mesh->GetPoint(t[2]));
}

// The centroid of a vertex's neighbours.
Vector<double, 3>
RingCentroid(const QEMeshType * mesh, QEMeshType::PointIdentifier v)
{
  QEMeshType::QEType * start = mesh->FindEdge(v);
  QEMeshType::QEType * e = start;
  Vector<double, 3>    centroid;
  centroid.Fill(0.0);
  unsigned int count = 0;
  do
  {
    const auto q = mesh->GetPoint(e->GetDestination());
    for (unsigned int d = 0; d < 3; ++d)
    {
      centroid[d] += q[d];
    }
    ++count;
    e = e->GetOnext();
  } while (e != start);
  return centroid / static_cast<double>(count);
}

// The output form: points renumbered from 0 in identifier order, the persistent identifiers as point
// data, triangles as cells.
MeshType::Pointer
ToOutputMesh(const QEMeshType * qe)
{
  auto                                                                       mesh = MeshType::New();
  std::unordered_map<QEMeshType::PointIdentifier, MeshType::PointIdentifier> index;
  MeshType::PointIdentifier                                                  next = 0;
  for (auto it = qe->GetPoints()->Begin(); it != qe->GetPoints()->End(); ++it)
  {
    if (qe->FindEdge(it.Index()) == nullptr)
    {
      continue; // set aside by a collapse
    }
    MeshType::PointType p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      p[d] = it.Value()[d];
    }
    index[it.Index()] = next;
    mesh->SetPoint(next, p);
    double id = 0.0;
    qe->GetPointData(it.Index(), &id);
    mesh->SetPointData(next, id);
    ++next;
  }
  using TriangleType = TriangleCell<MeshType::CellType>;
  MeshType::CellIdentifier cellId = 0;
  for (const auto & t : Triangles(qe))
  {
    MeshType::CellAutoPointer cell;
    cell.TakeOwnership(new TriangleType);
    for (unsigned int k = 0; k < 3; ++k)
    {
      cell->SetPointId(k, index.at(t.second[k]));
    }
    mesh->SetCell(cellId++, cell);
  }
  return mesh;
}

// Where each vertex of the mesh lies, by its persistent identifier.
std::map<double, QEMeshType::PointType>
VertexPlaces(const QEMeshType * mesh)
{
  std::map<double, QEMeshType::PointType> places;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    if (mesh->FindEdge(it.Index()) != nullptr)
    {
      places[mesh->GetPointData()->ElementAt(it.Index())] = it.Value();
    }
  }
  return places;
}

// The half-edge form of an output mesh; identifiers from its point data, or the point ids.
QEMeshType::Pointer
ToQuadEdgeMesh(const MeshType * mesh)
{
  auto qe = PolyDataToTriangleMesh<QEMeshType>(TriangleMeshToPolyData(mesh));
  // The bridge keeps the order of the points, so point i of qe is the i-th point of mesh.
  std::vector<double> ids;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    ids.push_back(static_cast<double>(PersistentVertexId(mesh, it.Index())));
  }
  for (QEMeshType::PointIdentifier i = 0; i < ids.size(); ++i)
  {
    qe->SetPointData(i, ids[i]);
  }
  return qe;
}
// The normals of a mesh's triangles, in the order Triangles() lists them.
std::vector<Vector<double, 3>>
TriangleNormals(const QEMeshType * mesh)
{
  std::vector<Vector<double, 3>> list;
  for (const auto & t : Triangles(mesh))
  {
    list.push_back(Normal(mesh, t.second));
  }
  return list;
}

// Closure: the mean distance from where the initial mesh's vertices started to where they ended after one cycle;
// -1 where none of them is left.
double
CycleClosure(const QEMeshType * start, const QEMeshType * end)
{
  const auto   starts = VertexPlaces(start);
  double       sum = 0.0;
  unsigned int count = 0;
  for (const auto & [id, place] : VertexPlaces(end))
  {
    const auto found = starts.find(id);
    if (found != starts.end())
    {
      sum += found->second.EuclideanDistanceTo(place);
      ++count;
    }
  }
  return count > 0 ? sum / count : -1.0;
}
} // namespace

DynamicSurfaceTrackingFilter::DynamicSurfaceTrackingFilter()
{
  this->SetNumberOfRequiredInputs(1);
  this->AddRequiredInputName("Surface");
}

void
DynamicSurfaceTrackingFilter::SetInitialMesh(const MeshType * mesh)
{
  this->ProcessObject::SetNthInput(0, const_cast<MeshType *>(mesh));
}

auto
DynamicSurfaceTrackingFilter::GetInitialMesh() const -> const MeshType *
{
  return dynamic_cast<const MeshType *>(this->ProcessObject::GetInput(0));
}

void
DynamicSurfaceTrackingFilter::GenerateOutputInformation()
{
  const SurfaceType * surface = this->GetSurface();
  if (surface == nullptr || surface->GetImage() == nullptr)
  {
    itkExceptionMacro("no surface, or a surface without its image: SetSurface with a 4-D surface and its image");
  }
  const unsigned int frames = surface->GetImage()->GetLargestPossibleRegion().GetSize(3);
  if (m_InitialFrame >= frames)
  {
    itkExceptionMacro("InitialFrame " << m_InitialFrame << " is outside the image's " << frames << " frames");
  }
  this->SetNumberOfFrameOutputs(frames);
}

SizeValueType
DynamicSurfaceTrackingFilter::Advance(QEMeshType *                               mesh,
                                      double                                     from,
                                      double                                     to,
                                      std::vector<QEMeshType::PointIdentifier> & unprojected) const
{
  const SurfaceType *                      surface = this->GetSurface();
  std::vector<QEMeshType::PointIdentifier> ids;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    if (mesh->FindEdge(it.Index()) != nullptr)
    {
      ids.push_back(it.Index());
    }
  }
  std::vector<QEMeshType::PointType> moved(ids.size());
  std::vector<unsigned char>         failed(ids.size(), 0), lastFailed(ids.size(), 0);
  const double                       dt = (to - from) / m_NumberOfSubSteps;
  MultiThreaderBase::Pointer         threader = MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  InterleavedParallelizeArray(threader, ids.size(), [&](SizeValueType i) {
    QEMeshType::PointType  point = mesh->GetPoint(ids[i]);
    SurfaceType::PointType p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      p[d] = point[d];
    }
    p[3] = from;
    SurfaceType::Plane plane; // fitted at the first sub-step
    plane.normal.Fill(0.0);
    plane.centroid.Fill(0.0);
    for (unsigned int s = 0; s < m_NumberOfSubSteps; ++s)
    {
      // The unit time vector projected onto H(p): d = e_t - n_t n, scaled to advance time by dt. After a
      // sub-step whose projection converged, H(p) is its last plane (fitted within Tolerance of p): a fit saved.
      if (s == 0 || lastFailed[i])
      {
        plane = surface->FitPlane(p);
      }
      if (plane.defined)
      {
        const double nt = plane.normal[3];
        const double spatial = 1.0 - nt * nt;
        if (spatial > 1e-6)
        {
          for (unsigned int d = 0; d < 3; ++d)
          {
            p[d] += -nt * plane.normal[d] / spatial * dt;
          }
        }
      }
      p[3] += dt;
      const auto projection = surface->ProjectInTimeSlice(p);
      lastFailed[i] = projection.converged ? 0 : 1;
      if (projection.converged)
      {
        p = projection.point;
        plane = projection.lastPlane;
      }
      else
      {
        failed[i] = 1;
      }
    }
    for (unsigned int d = 0; d < 3; ++d)
    {
      point[d] = p[d];
    }
    moved[i] = point;
  });
  SizeValueType failures = 0;
  unprojected.clear();
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    mesh->SetPoint(ids[i], moved[i]);
    failures += failed[i];
    if (lastFailed[i])
    {
      unprojected.push_back(ids[i]);
    }
  }
  return failures;
}

SizeValueType
DynamicSurfaceTrackingFilter::RelaxUnprojectedVertices(QEMeshType *                             mesh,
                                                       std::vector<QEMeshType::PointIdentifier> unprojected,
                                                       double                                   time,
                                                       const BloodPoolSliceDistance *           pool) const
{
  MultiThreaderBase::Pointer threader = MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  // Only a vertex that stands out of its ring is moved. Most unprojected vertices lie where the surface has
  // little support but does not move (the flat closure at the stack's ends): the step left them in place, and
  // moving them to their rings' centroids would shrink the mesh (measured on ACDC patient008: 15% of the
  // vertices at end-systole, 4 ml).
  std::vector<QEMeshType::PointIdentifier> spikes;
  for (const auto v : unprojected)
  {
    const auto           p = mesh->GetPoint(v);
    const auto           centroid = RingCentroid(mesh, v);
    double               ring = 0.0, off = 0.0;
    unsigned int         count = 0;
    QEMeshType::QEType * start = mesh->FindEdge(v);
    QEMeshType::QEType * e = start;
    do
    {
      ring += p.EuclideanDistanceTo(mesh->GetPoint(e->GetDestination()));
      ++count;
      e = e->GetOnext();
    } while (e != start);
    for (unsigned int d = 0; d < 3; ++d)
    {
      off += (p[d] - centroid[d]) * (p[d] - centroid[d]);
    }
    if (std::sqrt(off) > 0.5 * ring / count)
    {
      spikes.push_back(v);
    }
  }
  unprojected.swap(spikes);
  for (unsigned int round = 0; round < 5 && !unprojected.empty(); ++round)
  {
    std::vector<QEMeshType::PointType> placed(unprojected.size());
    std::vector<unsigned char>         converged(unprojected.size(), 0);
    InterleavedParallelizeArray(threader, unprojected.size(), [&](SizeValueType i) {
      const auto centroid = RingCentroid(mesh, unprojected[i]);
      placed[i] = mesh->GetPoint(unprojected[i]); // a QuadEdgeMesh point carries its edge: keep it
      for (unsigned int d = 0; d < 3; ++d)
      {
        placed[i][d] = centroid[d];
      }
      converged[i] = this->Project(placed[i], time, pool) ? 1 : 0;
    });
    std::vector<QEMeshType::PointIdentifier> left;
    for (std::size_t i = 0; i < unprojected.size(); ++i)
    {
      mesh->SetPoint(unprojected[i], placed[i]);
      if (!converged[i])
      {
        left.push_back(unprojected[i]);
      }
    }
    unprojected.swap(left);
  }
  return unprojected.size();
}

bool
DynamicSurfaceTrackingFilter::Project(QEMeshType::PointType &        point,
                                      double                         time,
                                      const BloodPoolSliceDistance * pool) const
{
  SurfaceType::PointType p;
  for (unsigned int d = 0; d < 3; ++d)
  {
    p[d] = point[d];
  }
  p[3] = time;
  const auto projection = this->GetSurface()->ProjectInTimeSlice(p);
  if (!projection.converged)
  {
    return false;
  }
  BloodPoolSliceDistance::PointType q;
  for (unsigned int d = 0; d < 3; ++d)
  {
    q[d] = projection.point[d];
  }
  if (pool != nullptr && pool->Evaluate(q) > m_PoolTolerance)
  {
    return false;
  }
  for (unsigned int d = 0; d < 3; ++d)
  {
    point[d] = q[d];
  }
  return true;
}

SizeValueType
DynamicSurfaceTrackingFilter::KeepOnBloodPool(QEMeshType *                   mesh,
                                              const BloodPoolSliceDistance * pool,
                                              double                         time,
                                              MeshBeyondBloodPool &          beyond) const
{
  if (pool == nullptr)
  {
    return 0;
  }
  beyond = MeshBeyondBloodPool::Compute(ToOutputMesh(mesh).GetPointer(), pool, m_PoolTolerance);
  std::vector<QEMeshType::PointIdentifier> outside;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    BloodPoolSliceDistance::PointType q;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = it.Value()[d];
    }
    if (mesh->FindEdge(it.Index()) != nullptr && pool->Evaluate(q) > m_PoolTolerance)
    {
      outside.push_back(it.Index());
    }
  }
  std::vector<QEMeshType::PointType> placed(outside.size());
  MultiThreaderBase::Pointer         threader = MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  InterleavedParallelizeArray(threader, outside.size(), [&](SizeValueType i) {
    placed[i] = mesh->GetPoint(outside[i]);
    BloodPoolSliceDistance::PointType q;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = placed[i][d];
    }
    const auto pulled = pool->PullTowardsPool(q);
    for (unsigned int d = 0; d < 3; ++d)
    {
      placed[i][d] = pulled[d];
    }
    // On the pool's outline the frame's own boundary is near: its projection is the surface's place there.
    this->Project(placed[i], time, pool);
  });
  for (std::size_t i = 0; i < outside.size(); ++i)
  {
    mesh->SetPoint(outside[i], placed[i]);
  }
  return outside.size();
}

std::pair<SizeValueType, SizeValueType>
DynamicSurfaceTrackingFilter::RepairTurnedTriangles(QEMeshType *                           mesh,
                                                    const std::vector<Vector<double, 3>> & previous,
                                                    double                                 time,
                                                    const BloodPoolSliceDistance *         pool) const
{
  const auto triangles = Triangles(mesh);
  auto       turned = [&]() {
    std::vector<std::size_t> list;
    for (std::size_t k = 0; k < triangles.size(); ++k)
    {
      if (Normal(mesh, triangles[k].second) * previous[k] <= 0.0)
      {
        list.push_back(k);
      }
    }
    return list;
  };
  const auto    first = turned();
  SizeValueType left = first.size();
  auto          current = first;
  // Relax the vertices of turned triangles to the centroid of their neighbours, then project: a fold
  // is a vertex pushed past its neighbours, and the centroid lies inside the ring.
  for (unsigned int round = 0; round < 5 && !current.empty(); ++round)
  {
    std::set<QEMeshType::PointIdentifier> vertices;
    for (const std::size_t k : current)
    {
      vertices.insert(triangles[k].second.begin(), triangles[k].second.end());
    }
    for (const auto v : vertices)
    {
      const auto centroid = RingCentroid(mesh, v);
      auto       point = mesh->GetPoint(v);
      for (unsigned int d = 0; d < 3; ++d)
      {
        point[d] = centroid[d];
      }
      this->Project(point, time, pool);
      mesh->SetPoint(v, point);
    }
    current = turned();
    left = current.size();
  }
  return { first.size() - std::min<SizeValueType>(first.size(), left), left };
}

// What one tracking run carries from step to step.
struct DynamicSurfaceTrackingFilter::Run
{
  const SurfaceType *             surface{ nullptr };
  unsigned int                    frames{ 0 };
  double                          edgeLength{ 0.0 }; // the remesher's edge limits are relative to it
  SizeValueType                   nextId{ 0 };       // the next persistent vertex identifier
  BloodPoolSliceDistance::Pointer poolDistance;      // of the frame a step ends in, made when it is reached
  MeshBeyondBloodPool             beyond;            // of the frame just finished
};

void
DynamicSurfaceTrackingFilter::GenerateData()
{
  const MeshType * initial = this->GetInitialMesh();
  if (initial == nullptr || initial->GetNumberOfCells() == 0)
  {
    itkExceptionMacro("no initial mesh: SetInitialMesh with the first frame's triangles");
  }
  Run run;
  run.surface = this->GetSurface();
  run.frames = this->GetNumberOfOutputs();
  const unsigned int frames = run.frames;
  const bool         periodic = run.surface->GetTemporalPeriod() > 0.0;
  m_RepairedTriangles.assign(frames, 0);
  m_UnrepairedTriangles.assign(frames, 0);
  m_UnprojectedVertices.assign(frames, 0);
  m_PulledVertices.assign(frames, 0);
  m_SurfaceBeyondPool.assign(m_BloodPool.IsNull() ? 0 : frames, MeshBeyondBloodPool{});
  m_CycleClosureDistance = -1.0;

  auto start = ToQuadEdgeMesh(initial);
  run.edgeLength = m_EdgeLength > 0.0 ? m_EdgeLength : TriangleMeshMeasures::Compute(start.GetPointer()).meanEdgeLength;
  double largestId = 0.0;
  for (auto it = start->GetPointData()->Begin(); it != start->GetPointData()->End(); ++it)
  {
    largestId = std::max(largestId, it.Value());
  }
  run.nextId = static_cast<SizeValueType>(largestId) + 1;
  // The initial mesh, too, is held to its pool: the surface it was cut from sees the neighbouring frames.
  m_PulledVertices[m_InitialFrame] = this->KeepOnBloodPool(
    start, this->PoolAt(run, m_InitialFrame), run.surface->FrameToTime(m_InitialFrame), run.beyond);
  if (m_BloodPool.IsNotNull())
  {
    m_SurfaceBeyondPool[m_InitialFrame] = run.beyond;
  }
  const auto held = ToOutputMesh(start);
  GraftMeshOutput(this->GetOutput(m_InitialFrame), held.GetPointer());

  // Forward from the initial frame: with periodic time through the whole cycle back to it, else to the last
  // frame and then backward from it to the first. Each step starts within one period: the surface's periodic
  // copies reach one support beyond either end of it, not a cycle (from a later initial frame the steps past
  // the cycle's end had found no surface).
  auto               mesh = ToQuadEdgeMesh(held);
  const unsigned int forward = periodic ? frames : frames - 1 - m_InitialFrame;
  const unsigned int backward = periodic ? 0 : m_InitialFrame;
  m_NumberOfSteps = forward + backward;
  m_NumberOfTrackedSteps = 0;
  for (unsigned int k = 1; k <= forward; ++k)
  {
    const double       from = run.surface->FrameToTime((m_InitialFrame + k - 1) % frames);
    const bool         closesCycle = k == frames; // back at the initial frame: measured, not output
    const unsigned int frame = (m_InitialFrame + k) % frames;
    this->Step(run, mesh, from, from + run.surface->FrameToTime(1), closesCycle ? frames : frame);
    if (!closesCycle)
    {
      GraftMeshOutput(this->GetOutput(frame), ToOutputMesh(mesh).GetPointer());
    }
    this->FrameDone(k);
  }
  if (backward > 0)
  {
    mesh = ToQuadEdgeMesh(held);
    for (unsigned int k = 1; k <= backward; ++k)
    {
      const unsigned int frame = (m_InitialFrame + frames - k) % frames;
      this->Step(run, mesh, run.surface->FrameToTime(frame + 1), run.surface->FrameToTime(frame), frame);
      GraftMeshOutput(this->GetOutput(frame), ToOutputMesh(mesh).GetPointer());
      this->FrameDone(forward + k);
    }
  }
  if (periodic)
  {
    m_CycleClosureDistance = CycleClosure(start, mesh);
  }
  this->UpdateProgress(1.0f);
}

auto
DynamicSurfaceTrackingFilter::PoolAt(Run & run, unsigned int frame) const -> const BloodPoolSliceDistance *
{
  if (m_BloodPool.IsNull())
  {
    return nullptr;
  }
  run.poolDistance = BloodPoolSliceDistance::New();
  run.poolDistance->SetPool(m_BloodPool);
  run.poolDistance->SetFrame(frame);
  run.poolDistance->Update();
  return run.poolDistance.GetPointer();
}

void
DynamicSurfaceTrackingFilter::Remesh(Run & run, QEMeshType * mesh, double to, const BloodPoolSliceDistance * pool) const
{
  auto remesher = SurfaceRemesher<QEMeshType>::New();
  remesher->SetProjector([this, to, pool](QEMeshType::PointType & point) { return this->Project(point, to, pool); });
  remesher->SetMinimumEdgeLength(m_MinimumEdgeFactor * run.edgeLength);
  remesher->SetMaximumEdgeLength(m_MaximumEdgeFactor * run.edgeLength);
  remesher->SetNumberOfIterations(m_RemeshIterations);
  remesher->SetRelaxationFactor(m_RelaxationFactor);
  remesher->SetNextVertexIdentifier(run.nextId);
  remesher->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  remesher->Remesh(mesh);
  run.nextId = remesher->GetNextVertexIdentifier();
}

// One step of the tracking, to the time of `frame` (the paper's 4.2 and 4.3): advance, relax spikes, repair turned
// triangles, remesh, and hold the mesh to the frame's pool. `frame` is the number of frames for the step that
// closes the cycle: measured against the initial frame's pool, not recorded.
void
DynamicSurfaceTrackingFilter::Step(Run & run, QEMeshType * mesh, double from, double to, unsigned int frame)
{
  const BloodPoolSliceDistance *           pool = this->PoolAt(run, frame < run.frames ? frame : m_InitialFrame);
  const auto                               before = TriangleNormals(mesh);
  std::vector<QEMeshType::PointIdentifier> unprojected;
  const SizeValueType                      failures = this->Advance(mesh, from, to, unprojected);
  this->RelaxUnprojectedVertices(mesh, unprojected, to, pool);
  const auto repair = this->RepairTurnedTriangles(mesh, before, to, pool);
  this->Remesh(run, mesh, to, pool);
  // The finished frame against its pool; what lies beyond is pulled back, and the mesh mended once more.
  const auto          beforePull = TriangleNormals(mesh);
  const SizeValueType pulled = this->KeepOnBloodPool(mesh, pool, to, run.beyond);
  if (pulled > 0)
  {
    this->RepairTurnedTriangles(mesh, beforePull, to, pool);
    this->Remesh(run, mesh, to, pool);
  }
  if (frame < run.frames)
  {
    m_RepairedTriangles[frame] = repair.first;
    m_UnrepairedTriangles[frame] = repair.second;
    m_UnprojectedVertices[frame] = failures;
    m_PulledVertices[frame] = pulled;
    if (pool != nullptr)
    {
      m_SurfaceBeyondPool[frame] = run.beyond;
    }
  }
}

// After each frame: progress, and an abort asked for by an observer (ITK's AbortGenerateData) ends the run.
void
DynamicSurfaceTrackingFilter::FrameDone(unsigned int done)
{
  m_NumberOfTrackedSteps = done;
  this->UpdateProgress(static_cast<float>(done) / (m_NumberOfSteps + 1));
  if (this->GetAbortGenerateData())
  {
    ProcessAborted abort(__FILE__, __LINE__);
    abort.SetDescription("tracking was aborted after " + std::to_string(done) + " of " +
                         std::to_string(m_NumberOfSteps) + " frames");
    throw abort;
  }
}

void
DynamicSurfaceTrackingFilter::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Surface: " << this->GetSurface() << std::endl;
  os << indent << "BloodPool: " << m_BloodPool.GetPointer() << std::endl;
  os << indent << "PoolTolerance: " << m_PoolTolerance << std::endl;
  os << indent << "InitialFrame: " << m_InitialFrame << std::endl;
  os << indent << "NumberOfSubSteps: " << m_NumberOfSubSteps << std::endl;
  os << indent << "RemeshIterations: " << m_RemeshIterations << std::endl;
  os << indent << "RelaxationFactor: " << m_RelaxationFactor << std::endl;
  os << indent << "EdgeLength: " << m_EdgeLength << std::endl;
  os << indent << "MinimumEdgeFactor: " << m_MinimumEdgeFactor << std::endl;
  os << indent << "MaximumEdgeFactor: " << m_MaximumEdgeFactor << std::endl;
  os << indent << "CycleClosureDistance: " << m_CycleClosureDistance << std::endl;
  os << indent << "NumberOfTrackedSteps: " << m_NumberOfTrackedSteps << std::endl;
  os << indent << "NumberOfSteps: " << m_NumberOfSteps << std::endl;
  os << indent << "RepairedTriangles, UnrepairedTriangles, UnprojectedVertices, PulledVertices, SurfaceBeyondPool: "
     << m_RepairedTriangles.size() << ", " << m_UnrepairedTriangles.size() << ", " << m_UnprojectedVertices.size()
     << ", " << m_PulledVertices.size() << ", " << m_SurfaceBeyondPool.size() << " frames" << std::endl;
}

} // end namespace itk
