/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The C++ side of the Python module: thin functions over the module's filters (no second
// implementation). Arrays cross as numpy arrays with axes (t, z, y, x), C order, which is ITK's buffer
// order; spacing, origin and direction are in ITK's (x, y, z, t) order.
#include "itkExceptionDescription.h"
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkDicomCineSeriesReader.h"
#include "itkCommand.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceReportWriter.h"
#include "itkDynamicSurfaceResultWriter.h"
#include "itkDynamicSurfaceSettings.h"
#include "itkImageFileWriter.h"
#include "itkLeftVentricleFinder.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace py = pybind11;
using ImageType = itk::DynamicSurfaceReconstructionFilter::ImageType;

namespace {
// What summary.json and the report say of the input of a reconstruction made from Python.
const char * const PythonInputDescription = "{\"python\": \"dynamicsurface.reconstruct\"}";

// What a Python user is told of an ITK exception: its description without ITK's class-and-address prefix.
std::string
Message(const itk::ExceptionObject & e)
{
  return itk::DescriptionWithoutPrefix(e);
}

ImageType::Pointer
ToImage(py::array_t<float, py::array::c_style | py::array::forcecast> array,
        const std::vector<double> &                                   spacing,
        const std::vector<double> &                                   origin,
        const std::vector<double> &                                   direction,
        bool                                                          withPixels = true)
{
  if (array.ndim() != 4)
  {
    throw std::invalid_argument("the image must be 4-D with axes (t, z, y, x); got " + std::to_string(array.ndim()) +
                                " axes");
  }
  if (spacing.size() != 4 || origin.size() != 4)
  {
    throw std::invalid_argument("spacing and origin need 4 numbers each, in (x, y, z, t) order");
  }
  if (direction.size() != 9 && direction.size() != 16)
  {
    throw std::invalid_argument("direction needs 9 numbers (the spatial 3 x 3, row by row) or 16 (4 x 4)");
  }
  auto                     image = ImageType::New();
  ImageType::SizeType      size;
  ImageType::SpacingType   s;
  ImageType::PointType     o;
  ImageType::DirectionType d;
  d.SetIdentity();
  for (unsigned int i = 0; i < 4; ++i)
  {
    size[i] = static_cast<itk::SizeValueType>(array.shape(3 - i));
    s[i] = spacing[i];
    o[i] = origin[i];
    if (!(s[i] > 0.0))
    {
      throw std::invalid_argument("spacing must be positive on every axis");
    }
  }
  const unsigned int n = direction.size() == 9 ? 3 : 4;
  for (unsigned int r = 0; r < n; ++r)
  {
    for (unsigned int c = 0; c < n; ++c)
    {
      d[r][c] = direction[r * n + c];
    }
  }
  image->SetRegions(size);
  image->SetSpacing(s);
  image->SetOrigin(o);
  image->SetDirection(d);
  if (withPixels)
  {
    image->Allocate();
    std::copy(array.data(), array.data() + array.size(), image->GetBufferPointer());
  }
  return image;
}

// A reference label array (z, y, x) as a label image with the reconstruction's input geometry (its first three axes).
itk::DynamicSurfaceReportWriter::LabelImageType::Pointer
ReferenceLabelImage(const py::array_t<unsigned short, py::array::c_style | py::array::forcecast> & array,
                    const ImageType *                                                              image)
{
  using LabelImageType = itk::DynamicSurfaceReportWriter::LabelImageType;
  if (array.ndim() != 3)
  {
    throw std::invalid_argument("a reference label array has axes (z, y, x); got " + std::to_string(array.ndim()) +
                                " axes");
  }
  auto                     labels = LabelImageType::New();
  LabelImageType::SizeType size{ { static_cast<itk::SizeValueType>(array.shape(2)),
                                   static_cast<itk::SizeValueType>(array.shape(1)),
                                   static_cast<itk::SizeValueType>(array.shape(0)) } };
  labels->SetRegions(size);
  LabelImageType::SpacingType   spacing;
  LabelImageType::PointType     origin;
  LabelImageType::DirectionType direction;
  for (unsigned int r = 0; r < 3; ++r)
  {
    spacing[r] = image->GetSpacing()[r];
    origin[r] = image->GetOrigin()[r];
    for (unsigned int c = 0; c < 3; ++c)
    {
      direction[r][c] = image->GetDirection()[r][c];
    }
  }
  labels->SetSpacing(spacing);
  labels->SetOrigin(origin);
  labels->SetDirection(direction);
  labels->Allocate();
  std::copy(array.data(), array.data() + array.size(), labels->GetBufferPointer());
  return labels;
}

py::array_t<float>
ToArray(const ImageType * image)
{
  const auto         size = image->GetLargestPossibleRegion().GetSize();
  py::array_t<float> array({ size[3], size[2], size[1], size[0] });
  std::copy(
    image->GetBufferPointer(), image->GetBufferPointer() + image->GetPixelContainer()->Size(), array.mutable_data());
  return array;
}

py::dict
Geometry(const ImageType * image)
{
  std::vector<double> spacing, origin, direction;
  for (unsigned int i = 0; i < 4; ++i)
  {
    spacing.push_back(image->GetSpacing()[i]);
    origin.push_back(image->GetOrigin()[i]);
  }
  for (unsigned int r = 0; r < 4; ++r)
  {
    for (unsigned int c = 0; c < 4; ++c)
    {
      direction.push_back(image->GetDirection()[r][c]);
    }
  }
  py::dict g;
  g["spacing"] = spacing;
  g["origin"] = origin;
  g["direction"] = direction;
  return g;
}

py::dict
MeshToDict(const itk::DynamicSurfaceMesh * mesh)
{
  const auto          n = mesh->GetNumberOfPoints();
  py::array_t<double> points({ static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(3) });
  py::array_t<double> ids(static_cast<py::ssize_t>(n));
  auto                p = points.mutable_unchecked<2>();
  auto                v = ids.mutable_unchecked<1>();
  py::ssize_t         i = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it, ++i)
  {
    for (unsigned int d = 0; d < 3; ++d)
    {
      p(i, d) = it.Value()[d];
    }
    double id = static_cast<double>(it.Index());
    mesh->GetPointData(it.Index(), &id);
    v(i) = id;
  }
  py::array_t<long long> triangles({ static_cast<py::ssize_t>(mesh->GetNumberOfCells()), static_cast<py::ssize_t>(3) });
  auto                   t = triangles.mutable_unchecked<2>();
  py::ssize_t            c = 0;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it, ++c)
  {
    unsigned int k = 0;
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      t(c, k++) = static_cast<long long>(*id);
    }
  }
  py::dict m;
  m["points"] = points;
  m["triangles"] = triangles;
  m["vertex_ids"] = ids;
  return m;
}

// The Python bbox: X0 Y0 Z0 X1 Y1 Z1 in mm, or an oriented box (find_left_ventricle's) as 15 numbers: its lower and
// upper corners along its axes, then its direction matrix row by row (the columns are its axes in LPS).
itk::PhysicalBox
BoxFromCorners(const std::vector<double> & bbox)
{
  if (bbox.size() == 15)
  {
    itk::PhysicalBox::PointType     lower, upper;
    itk::PhysicalBox::DirectionType direction;
    for (unsigned int d = 0; d < 3; ++d)
    {
      lower[d] = bbox[d];
      upper[d] = bbox[3 + d];
      for (unsigned int c = 0; c < 3; ++c)
      {
        direction[d][c] = bbox[6 + 3 * d + c];
      }
    }
    itk::PhysicalBox box(lower, upper);
    box.SetDirection(direction);
    return box;
  }
  if (bbox.size() != 6)
  {
    throw std::invalid_argument("bbox needs 6 numbers, X0 Y0 Z0 X1 Y1 Z1 in mm (or the 15 of an oriented box); got " +
                                std::to_string(bbox.size()));
  }
  return itk::PhysicalBox::FromCorners(bbox[0], bbox[1], bbox[2], bbox[3], bbox[4], bbox[5]);
}

// An oriented box as BoxFromCorners takes it.
std::vector<double>
BoxNumbers(const itk::PhysicalBox & box)
{
  std::vector<double> numbers;
  for (const auto * corner : { &box.GetLower(), &box.GetUpper() })
  {
    numbers.insert(numbers.end(), corner->Begin(), corner->End());
  }
  for (unsigned int r = 0; r < 3; ++r)
  {
    for (unsigned int c = 0; c < 3; ++c)
    {
      numbers.push_back(box.GetDirection()[r][c]);
    }
  }
  return numbers;
}

// A finished reconstruction: the filter, kept for write().
struct Reconstruction
{
  itk::DynamicSurfaceReconstructionFilter::Pointer filter;
  ImageType::Pointer                               image;
};
// Updates the composite, calling progress(fraction) on each ProgressEvent (from the thread that runs the pipeline,
// the GIL taken for it); a callback that returns False, or raises, aborts the run, and the abort (or what the
// callback raised) reaches Python.
void
UpdateWithProgress(itk::DynamicSurfaceReconstructionFilter * filter, const py::object & progress)
{
  std::exception_ptr                        failure;
  std::function<void(itk::ProcessObject *)> observer = [&progress, &failure](itk::ProcessObject * caller) {
    py::gil_scoped_acquire acquire;
    try
    {
      const py::object answer = progress(caller->GetProgress());
      if (!answer.is_none() && !answer.cast<bool>())
      {
        caller->AbortGenerateDataOn();
      }
    }
    catch (...)
    {
      failure = std::current_exception();
      caller->AbortGenerateDataOn();
    }
  };
  if (!progress.is_none())
  {
    auto command = itk::CStyleCommand::New();
    command->SetClientData(&observer); // lives until the end of this function, past Update()
    command->SetCallback([](itk::Object * caller, const itk::EventObject &, void * data) {
      (*static_cast<std::function<void(itk::ProcessObject *)> *>(data))(static_cast<itk::ProcessObject *>(caller));
    });
    filter->AddObserver(itk::ProgressEvent(), command);
  }
  try
  {
    py::gil_scoped_release release;
    filter->Update();
  }
  catch (const itk::ProcessAborted &)
  {
    if (failure)
    {
      std::rethrow_exception(failure);
    }
    throw std::runtime_error("the reconstruction was aborted: the progress callback returned False");
  }
  filter->RemoveAllObservers();
}

// The words of dynamicsurface.reconstruct's settings, checked before its image is converted (as
// DynamicSurfaceSettings::Check words it).
void
CheckSettings(const std::string & enrichment, const std::string & interpolation)
{
  itk::DynamicSurfaceSettings settings;
  settings.enrichment = enrichment;
  settings.interpolation = interpolation;
  settings.Check();
}

// dynamicsurface.reconstruct: the composite over a numpy image, with progress(fraction) called on each ProgressEvent.
Reconstruction
Reconstruct(py::array_t<float, py::array::c_style | py::array::forcecast> array,
            const std::vector<double> &                                   spacing,
            const std::vector<double> &                                   origin,
            const std::vector<double> &                                   direction,
            double                                                        threshold,
            const std::vector<double> &                                   bbox,
            double                                                        kernelRadius,
            double                                                        timeScale,
            unsigned int                                                  referenceFrame,
            double                                                        edgeLength,
            bool                                                          periodic,
            bool                                                          lloyd,
            const std::string &                                           enrichment,
            const std::string &                                           interpolation,
            unsigned int                                                  threads,
            const std::vector<double> &                                   seed,
            bool                                                          wholeBox,
            bool                                                          oneSplit,
            bool                                                          keepNoise,
            bool                                                          keepSlicePositions,
            py::object                                                    progress)
{
  if (!seed.empty() && seed.size() != 3)
  {
    throw std::invalid_argument("seed takes three numbers (x, y, z in mm); got " + std::to_string(seed.size()));
  }
  itk::DynamicSurfaceSettings settings;
  settings.wholeBox = wholeBox;
  settings.oneSplit = oneSplit;
  settings.keepNoise = keepNoise;
  settings.keepSlicePositions = keepSlicePositions;
  settings.kernelRadius = kernelRadius;
  settings.timeScale = timeScale;
  settings.referenceFrame = static_cast<int>(referenceFrame);
  settings.edgeLength = edgeLength;
  settings.periodic = periodic;
  settings.lloyd = lloyd;
  settings.enrichment = enrichment;
  settings.interpolation = interpolation;
  settings.threads = static_cast<int>(threads);
  settings.Check(); // a wrong word is told before the image is converted
  Reconstruction r;
  r.image = ToImage(array, spacing, origin, direction);
  r.filter = itk::DynamicSurfaceReconstructionFilter::New();
  r.filter->SetInput(r.image);
  r.filter->SetStepThreshold(threshold);
  r.filter->SetBoundingBox(BoxFromCorners(bbox));
  settings.ApplyTo(r.filter);
  if (!seed.empty())
  {
    itk::PhysicalBox::PointType point;
    for (unsigned int d = 0; d < 3; ++d)
    {
      point[d] = seed[d];
    }
    if (!r.filter->GetBoundingBox().Contains(point))
    {
      throw std::invalid_argument("the seed is outside the box: give a point inside the chamber, inside the box");
    }
    r.filter->SetSeedPoint(point);
  }
  UpdateWithProgress(r.filter, progress);
  return r;
}

// dynamicsurface.find_left_ventricle: the finder's box, seed, frame and confidence.
py::dict
FindLeftVentricle(py::array_t<float, py::array::c_style | py::array::forcecast> array,
                  const std::vector<double> &                                   spacing,
                  const std::vector<double> &                                   origin,
                  const std::vector<double> &                                   direction)
{
  const auto image = ToImage(array, spacing, origin, direction);
  auto       finder = itk::LeftVentricleFinder<itk::DynamicSurfaceReconstructionFilter::ImageType>::New();
  finder->SetInput(image);
  {
    py::gil_scoped_release release;
    finder->Update();
  }
  const auto & seed = finder->GetSeedPoint();
  py::dict     found;
  found["bbox"] = BoxNumbers(finder->GetBox());
  found["seed"] = std::vector<double>{ seed[0], seed[1], seed[2] };
  found["frame"] = finder->GetReferenceFrame();
  found["confidence"] = finder->GetConfidence();
  return found;
}

// dynamicsurface.boundary_probability: the paper's per-face boundary probabilities, axes (t, z, y, x, face).
py::array_t<float>
BoundaryProbability(py::array_t<float, py::array::c_style | py::array::forcecast> array,
                    const std::vector<double> &                                   spacing,
                    const std::vector<double> &                                   origin,
                    const std::vector<double> &                                   direction,
                    double                                                        threshold,
                    unsigned int                                                  radius,
                    bool                                                          lloyd)
{
  auto image = ToImage(array, spacing, origin, direction);
  using FilterType = itk::ClusterBoundaryImageFilter<ImageType>;
  auto filter = FilterType::New();
  filter->SetInput(image);
  filter->SetStepThreshold(threshold);
  filter->SetRadius(radius);
  if (lloyd)
  {
    filter->SetTwoMeansMethod(FilterType::TwoMeansMethodEnum::Lloyd);
  }
  {
    py::gil_scoped_release release;
    filter->Update();
  }
  const auto         size = image->GetLargestPossibleRegion().GetSize();
  py::array_t<float> faces({ size[3], size[2], size[1], size[0], static_cast<itk::SizeValueType>(4) });
  const float *      source = filter->GetOutput()->GetBufferPointer()->GetDataPointer();
  std::copy(source, source + 4 * image->GetPixelContainer()->Size(), faces.mutable_data());
  return faces;
}

// dynamicsurface.phantom: the synthetic 4-D image and its exact surfaces.
py::dict
Phantom(const std::vector<unsigned int> & size,
        double                            pixelSpacing,
        double                            sliceSpacing,
        double                            noise,
        double                            bias,
        unsigned int                      seed,
        double                            coilDistance,
        double                            coilRadius,
        const std::vector<double> &       coilDirection)
{
  auto source = itk::CardiacPhantomImageSource::New();
  // The source clamps its settings; a coil outside them is refused here, not moved.
  if (!(coilDistance >= 0.0 && coilDistance <= 1e4))
  {
    throw std::invalid_argument("coil_distance must be from 0 (no coil) to 10000 mm; got " +
                                std::to_string(coilDistance));
  }
  if (!(coilRadius >= 1.0 && coilRadius <= 1e3))
  {
    throw std::invalid_argument("coil_radius must be from 1 to 1000 mm; got " + std::to_string(coilRadius));
  }
  if (coilDirection.size() != 3 ||
      !std::all_of(coilDirection.begin(), coilDirection.end(), [](double v) { return std::isfinite(v); }) ||
      std::all_of(coilDirection.begin(), coilDirection.end(), [](double v) { return v == 0.0; }))
  {
    throw std::invalid_argument("coil_direction must be 3 finite numbers (x, y, z), not all 0: the direction from "
                                "the ventricle's centre towards the coil");
  }
  itk::CardiacPhantomImageSource::VectorType direction;
  for (unsigned int d = 0; d < 3; ++d)
  {
    direction[d] = coilDirection[d];
  }
  source->SetReceiveCoilDistance(coilDistance);
  source->SetReceiveCoilRadius(coilRadius);
  source->SetReceiveCoilDirection(direction);
  if (!size.empty())
  {
    if (size.size() != 4)
    {
      throw std::invalid_argument("size needs 4 numbers (x, y, z, t)");
    }
    itk::CardiacPhantomImageSource::SizeType s;
    for (unsigned int i = 0; i < 4; ++i)
    {
      s[i] = size[i];
    }
    source->SetSize(s);
  }
  source->SetPixelSpacing(pixelSpacing);
  source->SetSliceSpacing(sliceSpacing);
  source->SetNoiseSigma(noise);
  source->SetBiasAmplitude(bias);
  source->SetSeed(seed);
  {
    py::gil_scoped_release release;
    source->Update();
  }
  py::dict            truth;
  std::vector<double> volumes;
  py::list            meshes;
  for (unsigned int f = 0; f < source->GetSize()[3]; ++f)
  {
    volumes.push_back(source->GetBloodPoolVolume(f) / 1000.0);
    meshes.append(MeshToDict(source->GetEndocardialMesh(f, 4).GetPointer()));
  }
  const auto box = source->GetBloodPoolBoundingBox(4.0);
  truth["volumes_ml"] = volumes;
  truth["meshes"] = meshes;
  truth["bbox"] = std::vector<double>{ box.GetLower()[0], box.GetLower()[1], box.GetLower()[2],
                                       box.GetUpper()[0], box.GetUpper()[1], box.GetUpper()[2] };
  truth["end_systolic_frame"] = source->GetEndSystolicFrame();
  py::dict result = Geometry(source->GetOutput());
  result["array"] = ToArray(source->GetOutput());
  result["truth"] = truth;
  return result;
}

// Reconstruction.write: the result folder (DynamicSurfaceResultWriter).
void
WriteReconstruction(Reconstruction &    r,
                    const std::string & outdir,
                    bool                overwrite,
                    const std::string & format,
                    bool                report)
{
  auto writer = itk::DynamicSurfaceResultWriter::New();
  writer->SetReconstruction(r.filter);
  writer->SetOutputDirectory(outdir);
  writer->SetOverwrite(overwrite);
  writer->SetExtraMeshFormat(format);
  writer->SetWriteReport(report);
  writer->SetInputDescription(PythonInputDescription);
  py::gil_scoped_release release;
  writer->Write();
}

// Reconstruction.report: the visual report, with the references' agreement.
void
ReportReconstruction(
  Reconstruction &                                                                                       r,
  const std::string &                                                                                    path,
  const std::map<unsigned int, py::array_t<unsigned short, py::array::c_style | py::array::forcecast>> & references,
  int                                                                                                    label,
  const std::map<unsigned int, std::map<unsigned int, std::vector<std::array<double, 2>>>> &             contours,
  bool                                                                                                   everyFrame)
{
  auto writer = itk::DynamicSurfaceReportWriter::New();
  writer->SetReconstruction(r.filter);
  writer->SetFileName(path);
  writer->SetInputDescription(PythonInputDescription);
  writer->SetEveryFrame(everyFrame);
  for (const auto & [frame, array] : references)
  {
    const auto labels = ReferenceLabelImage(array, r.filter->GetInput());
    const auto cavity =
      label > 0 ? static_cast<unsigned short>(label) : itk::DynamicSurfaceReportWriter::OnlyLabel(labels);
    itk::DynamicSurfaceReportWriter::CheckReferenceLabels(r.filter->GetInput(), frame, labels, cavity);
    writer->AddReferenceLabels(frame, labels, cavity);
  }
  for (const auto & [frame, slices] : contours)
  {
    for (const auto & [slice, polygon] : slices)
    {
      writer->AddReferenceContour(frame, slice, polygon);
    }
  }
  py::gil_scoped_release release;
  writer->Write();
}
// dynamicsurface.clip_box: the box clipped to the image, as the composite clips it.
std::vector<double>
ClipBox(py::array_t<float, py::array::c_style | py::array::forcecast> array,
        const std::vector<double> &                                   spacing,
        const std::vector<double> &                                   origin,
        const std::vector<double> &                                   direction,
        const std::vector<double> &                                   bbox)
{
  // The geometry only: PhysicalBox::ClippedTo reads no pixel.
  const auto image = ToImage(array, spacing, origin, direction, false);
  return BoxNumbers(BoxFromCorners(bbox).ClippedTo(image.GetPointer()));
}

// dynamicsurface.estimate_threshold: the automatic step threshold in the box at a frame.
double
EstimateThreshold(py::array_t<float, py::array::c_style | py::array::forcecast> array,
                  const std::vector<double> &                                   spacing,
                  const std::vector<double> &                                   origin,
                  const std::vector<double> &                                   direction,
                  const std::vector<double> &                                   bbox,
                  unsigned int                                                  frame)
{
  const auto image = ToImage(array, spacing, origin, direction);
  return itk::DynamicSurfaceReconstructionFilter::EstimateStepThreshold(image, BoxFromCorners(bbox), frame);
}

// dynamicsurface.read_dicom_cine: a folder's cine series as a numpy image and its geometry.
py::dict
ReadDicomCine(const std::string & folder, const std::string & series)
{
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory(folder);
  reader->SetSeriesInstanceUID(series);
  {
    py::gil_scoped_release release;
    reader->Update();
  }
  py::dict result = Geometry(reader->GetOutput());
  result["array"] = ToArray(reader->GetOutput());
  return result;
}

// dynamicsurface.write_image: a numpy image to any file ITK writes, compressed.
void
WriteImage(py::array_t<float, py::array::c_style | py::array::forcecast> array,
           const std::vector<double> &                                   spacing,
           const std::vector<double> &                                   origin,
           const std::vector<double> &                                   direction,
           const std::string &                                           path)
{
  auto image = ToImage(array, spacing, origin, direction);
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetInput(image);
  writer->SetFileName(path);
  writer->SetUseCompression(true);
  py::gil_scoped_release release;
  writer->Update();
}
} // namespace

PYBIND11_MODULE(_dynamicsurface, m)
{
  m.doc() = "C++ core of the dynamicsurface package (use the package, not this module)";
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if (p)
      {
        std::rethrow_exception(p);
      }
    }
    catch (const itk::ExceptionObject & e)
    {
      PyErr_SetString(PyExc_ValueError, Message(e).c_str());
    }
  });

  py::class_<Reconstruction>(m, "Reconstruction")
    .def_property_readonly("number_of_frames", [](const Reconstruction & r) { return r.filter->GetNumberOfFrames(); })
    .def("mesh", [](Reconstruction & r, unsigned int frame) { return MeshToDict(r.filter->GetOutput(frame)); })
    .def_property_readonly("volumes_ml",
                           [](const Reconstruction & r) {
                             std::vector<double> v;
                             for (const double x : r.filter->GetVolumes())
                             {
                               v.push_back(x / 1000.0);
                             }
                             return v;
                           })
    .def_property_readonly("threshold", [](const Reconstruction & r) { return r.filter->GetStepThreshold(); })
    .def_property_readonly("ef", [](const Reconstruction & r) { return r.filter->GetEjectionFraction(); })
    .def_property_readonly("ed_frame", [](const Reconstruction & r) { return r.filter->GetEndDiastolicFrame(); })
    .def_property_readonly("es_frame", [](const Reconstruction & r) { return r.filter->GetEndSystolicFrame(); })
    .def_property_readonly("first_mesh_frame", [](const Reconstruction & r) { return r.filter->GetFirstMeshFrame(); })
    .def_property_readonly("stage_times", [](const Reconstruction & r) { return r.filter->GetStageTimes(); })
    .def_property_readonly("warnings", [](const Reconstruction & r) { return r.filter->GetWarnings(); })
    .def_property_readonly("cycle_closure_mm",
                           [](const Reconstruction & r) { return r.filter->GetTracker()->GetCycleClosureDistance(); })
    .def("write",
         &WriteReconstruction,
         py::arg("outdir"),
         py::arg("overwrite") = false,
         py::arg("format") = "",
         py::arg("report") = true)
    .def("report",
         &ReportReconstruction,
         py::arg("path"),
         py::arg("references"),
         py::arg("label"),
         py::arg("contours"),
         py::arg("every_frame"));

  m.def("clip_box",
        &ClipBox,
        py::arg("array"),
        py::arg("spacing"),
        py::arg("origin"),
        py::arg("direction"),
        py::arg("bbox"));

  m.def("estimate_threshold",
        &EstimateThreshold,
        py::arg("array"),
        py::arg("spacing"),
        py::arg("origin"),
        py::arg("direction"),
        py::arg("bbox"),
        py::arg("frame") = 0u);

  m.def("find_left_ventricle",
        &FindLeftVentricle,
        py::arg("array"),
        py::arg("spacing"),
        py::arg("origin"),
        py::arg("direction"));

  // The settings' defaults are DynamicSurfaceSettings' own.
  const itk::DynamicSurfaceSettings defaults;
  m.def("check_settings",
        &CheckSettings,
        py::arg("enrichment") = defaults.enrichment,
        py::arg("interpolation") = defaults.interpolation);

  m.def("reconstruct",
        &Reconstruct,
        py::arg("array"),
        py::arg("spacing"),
        py::arg("origin"),
        py::arg("direction"),
        py::arg("threshold"),
        py::arg("bbox"),
        py::arg("kernel_radius") = 0.0,
        py::arg("time_scale") = 0.0,
        py::arg("reference_frame") = 0u,
        py::arg("edge_length") = 0.0,
        py::arg("periodic") = true,
        py::arg("lloyd") = false,
        py::arg("enrichment") = defaults.enrichment,
        py::arg("interpolation") = defaults.interpolation,
        py::arg("threads") = 0u,
        py::arg("seed") = std::vector<double>{},
        py::arg("whole_box") = false,
        py::arg("one_split") = false,
        py::arg("keep_noise") = false,
        py::arg("keep_slice_positions") = false,
        py::arg("progress") = py::none());

  m.def("boundary_probability",
        &BoundaryProbability,
        py::arg("array"),
        py::arg("spacing"),
        py::arg("origin"),
        py::arg("direction"),
        py::arg("threshold"),
        py::arg("radius") = 1u,
        py::arg("lloyd") = false);

  m.def("phantom",
        &Phantom,
        py::arg("size") = std::vector<unsigned int>{},
        py::arg("pixel_spacing") = 1.67,
        py::arg("slice_spacing") = 5.0,
        py::arg("noise") = 10.0,
        py::arg("bias") = 0.15,
        py::arg("seed") = 0u,
        py::arg("coil_distance") = 0.0,
        py::arg("coil_radius") = 60.0,
        py::arg("coil_direction") = std::vector<double>{ -0.95, -0.3, 0.0 });

  m.def("read_dicom_cine", &ReadDicomCine, py::arg("folder"), py::arg("series") = "");

  m.def("write_image",
        &WriteImage,
        py::arg("array"),
        py::arg("spacing"),
        py::arg("origin"),
        py::arg("direction"),
        py::arg("path"));
}
