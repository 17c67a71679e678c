/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceWholeCycleRun_h
#define DynamicSurfaceWholeCycleRun_h

#include "itkDynamicSurfaceReconstructionFilter.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <string>

/** Runs the whole pipeline once per benchmark iteration, on a new composite that configure sets up (input, box,
 * settings), and reports the last run's stage times (seconds), boundary points, frames and first mesh's vertices
 * as the benchmark's counters. */
inline void
RunWholeCycle(benchmark::State &                                                     state,
              const std::function<void(itk::DynamicSurfaceReconstructionFilter *)> & configure)
{
  std::map<std::string, double> stages;
  double                        points = 0.0, frames = 0.0, vertices = 0.0;
  for (auto _ : state)
  {
    auto filter = itk::DynamicSurfaceReconstructionFilter::New();
    configure(filter);
    filter->Update();
    for (const auto & s : filter->GetStageTimes())
    {
      stages[s.first] = s.second;
    }
    points = static_cast<double>(filter->GetNumberOfPoints());
    frames = static_cast<double>(filter->GetNumberOfFrames());
    vertices = static_cast<double>(filter->GetOutput(0)->GetNumberOfPoints());
  }
  for (const auto & s : stages)
  {
    state.counters[s.first + " s"] = s.second;
  }
  state.counters["boundary points"] = points;
  state.counters["frames"] = frames;
  state.counters["vertices frame 0"] = vertices;
}

#endif
