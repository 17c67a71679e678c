/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshOutputGraft_h
#define itkMeshOutputGraft_h

namespace itk {
/** Grafts a mesh made in GenerateData into a filter's output and marks that output's one region as buffered.
 *
 * PointSet::Graft copies the grafted mesh's regions too, and a mesh made inside GenerateData never had one
 * buffered (-1). Left so, every later Update() downstream finds its request outside the buffered region and
 * runs the filter again: the first-frame mesh was built twice in every run of the program, once by the
 * composite and once more when the tracker asked for its input.
 * \ingroup DynamicSurface
 */
template <typename TMesh>
void
GraftMeshOutput(TMesh * output, const TMesh * mesh)
{
  output->Graft(mesh);
  output->SetRequestedRegionToLargestPossibleRegion();
  output->SetBufferedRegion(output->GetRequestedRegion());
}
} // end namespace itk

#endif
