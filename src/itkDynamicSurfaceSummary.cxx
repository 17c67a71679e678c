/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceSummary.h"
#include "itkTriangleMeshMeasures.h"

#include <cmath>
#include <sstream>

namespace itk {
namespace {
// The settings' enums as summary.json spells them, through their stream operators.
template <typename TEnum>
std::string
ToString(TEnum value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

// The composite's own part of summary.json: its settings, seed and pool, stage times and cycle closure.
void
AddReconstructionSettings(nlohmann::json & summary, const DynamicSurfaceReconstructionFilter * r)
{
  summary["cycle_closure_mm"] = r->GetTracker()->GetCycleClosureDistance();
  const auto & box = r->GetBoundingBox();
  summary["settings"] = { { "threshold", r->GetStepThreshold() },
                          { "bbox_mm",
                            { box.GetLower()[0],
                              box.GetLower()[1],
                              box.GetLower()[2],
                              box.GetUpper()[0],
                              box.GetUpper()[1],
                              box.GetUpper()[2] } },
                          { "kernel_radius_mm", r->GetSurface()->GetEffectiveKernelRadius() },
                          { "time_scale_mm_per_frame", r->GetSurface()->GetTimeScale() },
                          { "periodic", r->GetPeriodic() },
                          { "reference_frame", r->GetReferenceFrame() },
                          { "first_mesh_frame", r->GetFirstMeshFrame() },
                          { "target_edge_mm", r->GetTargetEdgeLength() },
                          // The edge every mesh was kept around: the one set, or the automatic one (0 above).
                          { "edge_mm", r->GetTracker()->GetEdgeLength() },
                          { "first_mesh_simplification", r->GetSimplification() },
                          { "slice_enrichment", ToString(r->GetSliceEnrichment()) },
                          { "slice_interpolation", ToString(r->GetSliceInterpolation()) },
                          { "inserted_slices", r->GetInsertedSlices() },
                          { "boundary_points", r->GetNumberOfPoints() } };
  summary["settings"]["noise_adaptive_smoothing"] = r->GetNoiseAdaptiveSmoothing();
  if (r->GetNoiseAdaptiveSmoothing())
  {
    // The box's noise over its blood-wall contrast, and the in-plane smoothing it took (0: none).
    summary["settings"]["noise_ratio"] = r->GetNoiseRatio();
    summary["settings"]["noise_smoothing_sigma_mm"] = r->GetNoiseSmoothingSigma();
  }
  const auto seed = r->GetSeedPoint();
  summary["settings"]["seeded_blood_pool"] = r->GetSeededBloodPool();
  if (r->GetSeededBloodPool())
  {
    // Each slice's in-plane move onto the line through its neighbours' pools (pixels; all 0: none moved).
    summary["settings"]["align_breath_holds"] = r->GetAlignBreathHolds();
    summary["settings"]["slice_offsets_px"] = r->GetSliceOffsets();
    summary["settings"]["largest_slice_offset_mm"] = r->GetLargestSliceOffset();
    summary["settings"]["seed_mm"] = { seed[0], seed[1], seed[2] };
    summary["settings"]["seed_given"] = r->GetHasSeedPoint();
    summary["settings"]["split_darkened_slices_alone"] = r->GetSplitDarkenedSlicesAlone();
    summary["settings"]["split_brightened_slices_higher"] = r->GetSplitBrightenedSlicesHigher();
    summary["settings"]["follow_in_plane_shading"] = r->GetFollowInPlaneShading();
    nlohmann::json centroids = nlohmann::json::array();
    for (const auto & c : r->GetPoolCentroids())
    {
      centroids.push_back({ c[0], c[1], c[2] });
    }
    summary["pool_centroids_mm"] = centroids;
    nlohmann::json poolVolumes = nlohmann::json::array();
    for (const double v : r->GetPoolVolumes())
    {
      poolVolumes.push_back(v / 1000.0);
    }
    summary["pool_volumes_ml"] = poolVolumes;
    // Per frame, each slice's blood above the pool's split, as a share of the box's (null: the slice could not
    // be split), and the pool's and the box's voxels in the slice; the slices' indices along the image's third axis
    // beside them.
    nlohmann::json sliceShares = nlohmann::json::array();
    nlohmann::json sliceVoxels = nlohmann::json::array();
    nlohmann::json slices = nlohmann::json::array();
    for (const auto & frame : r->GetSliceBloodLevels())
    {
      nlohmann::json shares = nlohmann::json::array();
      nlohmann::json voxels = nlohmann::json::array();
      slices = nlohmann::json::array();
      for (const auto & level : frame)
      {
        shares.push_back(std::isfinite(level.share) ? nlohmann::json(level.share) : nlohmann::json());
        voxels.push_back({ level.poolVoxels, level.judgedVoxels });
        slices.push_back(level.slice);
      }
      sliceShares.push_back(shares);
      sliceVoxels.push_back(voxels);
    }
    summary["pool_slices"] = slices;
    summary["pool_slice_blood_shares"] = sliceShares;
    summary["pool_slice_voxels"] = sliceVoxels;
    nlohmann::json darkened = nlohmann::json::array();
    for (const auto & d : r->GetDarkenedSlices())
    {
      darkened.push_back({ { "slice", d.slice },
                           { "frames_below_split", d.framesBelow },
                           { "frames_dim", d.framesDim },
                           { "below_split", d.belowSplit },
                           { "judged_frames", d.judgedFrames },
                           { "median_blood_share", d.medianShare },
                           { "split_factor", d.splitFactor },
                           { "split_alone", r->GetDarkenedSlicesSplitAlone() } });
    }
    summary["pool_darkened_slices"] = darkened;
    nlohmann::json brightened = nlohmann::json::array();
    for (const auto & b : r->GetBrightenedSlices())
    {
      brightened.push_back({ { "slice", b.slice },
                             { "judged_frames", b.judgedFrames },
                             { "split_factor", b.splitFactor },
                             { "split_higher", r->GetBrightenedSlicesSplitHigher() } });
    }
    summary["pool_brightened_slices"] = brightened;
    nlohmann::json shading = nlohmann::json::array();
    for (const auto & s : r->GetInPlaneShading())
    {
      shading.push_back({ { "slice", s.slice },
                          { "explained_share", s.explainedShare },
                          { "minimum_gain", s.minimumGain },
                          { "maximum_gain", s.maximumGain } });
    }
    summary["pool_in_plane_shading"] = shading;
    nlohmann::json transient = nlohmann::json::array();
    for (const auto & g : r->GetTransientGrowth())
    {
      transient.push_back({ { "slice", g.slice },
                            { "first_frame", g.firstFrame },
                            { "frames", g.frames },
                            { "growth", g.growth },
                            { "dropped_voxels", g.droppedVoxels } });
    }
    summary["pool_transient_growth"] = transient;
    nlohmann::json lost = nlohmann::json::array();
    for (const auto & l : r->GetTransientLoss())
    {
      lost.push_back({ { "slice", l.slice },
                       { "first_frame", l.firstFrame },
                       { "frames", l.frames },
                       { "filled_voxels", l.filledVoxels } });
    }
    summary["pool_transient_loss"] = lost;
    nlohmann::json endsGrown = nlohmann::json::array();
    for (const auto & g : r->GetEndSlicesGrownInSystole())
    {
      endsGrown.push_back({ { "slice", g.slice },
                            { "diastolic_voxels", g.endDiastolicVoxels },
                            { "systolic_voxels", g.endSystolicVoxels },
                            { "pool_share", g.poolShare } });
    }
    summary["pool_end_slices_grown_in_systole"] = endsGrown;
    nlohmann::json shaded = nlohmann::json::array();
    for (const auto & e : r->GetShadedExtension())
    {
      shaded.push_back({ { "slice", e.slice },
                         { "frames", e.frames },
                         { "added_voxels", e.addedVoxels },
                         { "clipped_voxels", e.clippedVoxels } });
    }
    summary["pool_shaded_extension"] = shaded;
    nlohmann::json widening = nlohmann::json::array();
    for (const auto & c : r->GetWideningCut())
    {
      widening.push_back({ { "slice", c.slice }, { "frames", c.frames }, { "cut_voxels", c.cutVoxels } });
    }
    summary["pool_widening_cut"] = widening;
  }
  if (!box.IsAxisAligned())
  {
    // bbox_mm is then along these axes (columns of the direction, in LPS).
    const auto & d = box.GetDirection();
    summary["settings"]["bbox_axes"] = { { d[0][0], d[1][0], d[2][0] },
                                         { d[0][1], d[1][1], d[2][1] },
                                         { d[0][2], d[1][2], d[2][2] } };
  }
  nlohmann::json stages = nlohmann::json::object();
  for (const auto & s : r->GetStageTimes())
  {
    stages[s.first] = s.second;
  }
  summary["stage_times_s"] = stages;
}
} // namespace

nlohmann::json
DynamicSurfaceSummary(const DynamicSurfaceResult & result, const std::string & inputDescription)
{
  const auto * image = result.image.GetPointer();
  const double frameSeconds = image->GetSpacing()[3];
  const double origin = image->GetOrigin()[3];
  const auto * r =
    result.reconstruction.GetPointer(); // null: meshes of another pipeline, no settings or stage statistics
  nlohmann::json frames = nlohmann::json::array();
  for (unsigned int f = 0; f < result.meshes.size(); ++f)
  {
    const auto     m = TriangleMeshMeasures::Compute(result.meshes[f].GetPointer());
    nlohmann::json frame = { { "frame", f },
                             { "time_s", origin + f * frameSeconds },
                             { "volume_ml", result.volumes[f] / 1000.0 },
                             { "vertices", m.numberOfPoints },
                             { "triangles", m.numberOfTriangles },
                             { "closed_oriented_manifold", m.IsClosedOrientedManifold() },
                             { "euler_characteristic", m.EulerCharacteristic() },
                             { "small_angle_fraction", m.SmallAngleFraction() },
                             { "valence_six_fraction", m.ValenceSixFraction() },
                             { "mean_edge_mm", m.meanEdgeLength } };
    if (r != nullptr)
    {
      frame["repaired_triangles"] = r->GetTracker()->GetRepairedTriangles()[f];
      frame["unrepaired_triangles"] = r->GetTracker()->GetUnrepairedTriangles()[f];
      frame["unprojected_vertices"] = r->GetTracker()->GetUnprojectedVertices()[f];
      frame["pulled_to_pool_vertices"] = r->GetTracker()->GetPulledVertices()[f];
    }
    if (r != nullptr && f < r->GetMeshBeyondPool().size())
    {
      const auto & beyond = r->GetMeshBeyondPool()[f];
      frame["area_share_outside_pool"] = beyond.areaShare;
      frame["outside_pool_tolerance_mm"] = beyond.tolerance;
      frame["max_outside_pool_mm"] = std::isfinite(beyond.maximum) ? nlohmann::json(beyond.maximum) : nlohmann::json();
      // The slices the area outside lies over (the image's third axis; past the stack where beyond it); null: none.
      frame["outside_pool_slices"] =
        beyond.LiesOverSlices() ? nlohmann::json::array({ beyond.firstSlice, beyond.lastSlice }) : nlohmann::json();
    }
    frames.push_back(frame);
  }

  const double   edv = result.volumes[result.endDiastolicFrame] / 1000.0;
  const double   esv = result.volumes[result.endSystolicFrame] / 1000.0;
  nlohmann::json summary;
  summary["edv_ml"] = edv;
  summary["esv_ml"] = esv;
  summary["stroke_volume_ml"] = edv - esv;
  summary["ejection_fraction"] = result.ejectionFraction;
  // Empty when the result passed its own checks; otherwise its volumes and EF are not a measurement.
  summary["warnings"] = result.warnings;
  summary["end_diastolic_frame"] = result.endDiastolicFrame;
  summary["end_systolic_frame"] = result.endSystolicFrame;
  if (r != nullptr)
  {
    AddReconstructionSettings(summary, r);
  }
  summary["frames"] = frames;
  // The input's geometry: the first three axes are space (mm), the fourth time (s per frame).
  const auto &   size = image->GetLargestPossibleRegion().GetSize();
  nlohmann::json direction = nlohmann::json::array();
  for (unsigned int row = 0; row < 3; ++row)
  {
    direction.push_back(
      { image->GetDirection()[row][0], image->GetDirection()[row][1], image->GetDirection()[row][2] });
  }
  summary["image"] = { { "size", { size[0], size[1], size[2], size[3] } },
                       { "spacing_mm", { image->GetSpacing()[0], image->GetSpacing()[1], image->GetSpacing()[2] } },
                       { "origin_mm", { image->GetOrigin()[0], image->GetOrigin()[1], image->GetOrigin()[2] } },
                       { "direction", direction },
                       { "frame_interval_s", frameSeconds } };
  if (!inputDescription.empty())
  {
    summary["input"] = nlohmann::json::parse(inputDescription);
  }
  return summary;
}
} // end namespace itk
