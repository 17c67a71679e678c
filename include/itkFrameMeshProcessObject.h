/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkFrameMeshProcessObject_h
#define itkFrameMeshProcessObject_h

#include "itkDynamicSurfaceMesh.h"
#include "itkProcessObject.h"

namespace itk {
/** \class FrameMeshProcessObject
 * \brief A process object with one DynamicSurfaceMesh output per frame: output n is frame n.
 *
 * Output 0 exists from construction, so that Update() has a primary output to drive; the others are
 * made by SetNumberOfFrameOutputs(), which subclasses call once the number of frames is known (in
 * GenerateOutputInformation).
 * \ingroup DynamicSurface
 */
class FrameMeshProcessObject : public ProcessObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(FrameMeshProcessObject);

  using Self = FrameMeshProcessObject;
  using Superclass = ProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  itkTypeMacro(FrameMeshProcessObject, ProcessObject);

  using MeshType = DynamicSurfaceMesh;

  /** The mesh of a frame; raises for a frame without an output. */
  MeshType *
  GetOutput(unsigned int frame)
  {
    if (frame >= this->GetNumberOfIndexedOutputs())
    {
      itkExceptionMacro("GetOutput: frame " << frame << " is not among the " << this->GetNumberOfIndexedOutputs()
                                            << " outputs (call Update() first)");
    }
    return dynamic_cast<MeshType *>(this->ProcessObject::GetOutput(frame));
  }

protected:
  FrameMeshProcessObject() { this->SetNthOutput(0, this->MakeOutput(0)); }
  ~FrameMeshProcessObject() override = default;

  using Superclass::MakeOutput;
  DataObject::Pointer
  MakeOutput(DataObjectPointerArraySizeType) override
  {
    return MeshType::New().GetPointer();
  }

  /** One output per frame, keeping the ones that exist. */
  void
  SetNumberOfFrameOutputs(unsigned int frames)
  {
    this->SetNumberOfIndexedOutputs(frames);
    this->SetNumberOfRequiredOutputs(frames);
    for (unsigned int f = 0; f < frames; ++f)
    {
      if (this->ProcessObject::GetOutput(f) == nullptr)
      {
        this->SetNthOutput(f, this->MakeOutput(f));
      }
    }
  }
};
} // end namespace itk

#endif
