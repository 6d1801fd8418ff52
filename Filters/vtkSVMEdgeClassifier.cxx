// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSVMEdgeClassifier.h"

#include "flSvmModel.h"
#include "vtkFeatureLinesAbort.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <filesystem>

vtkStandardNewMacro(vtkSVMEdgeClassifier);

vtkSVMEdgeClassifier::vtkSVMEdgeClassifier() = default;

vtkSVMEdgeClassifier::~vtkSVMEdgeClassifier()
{
  this->SetModelFileName(nullptr);
}

void vtkSVMEdgeClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelFileName: " << (this->ModelFileName ? this->ModelFileName : "(default)")
     << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "BordersAreFeatures: " << this->BordersAreFeatures << "\n";
}

namespace
{
long long modificationTime(const std::string& path)
{
  std::error_code ec;
  const auto time = std::filesystem::last_write_time(path, ec);
  return ec ? 0 : static_cast<long long>(time.time_since_epoch().count());
}

} // namespace

namespace
{
/// The `EdgeFeatures` array of edge lines after the checks of
/// ReadEdgeFeatures (null with error set), with its names and version.
vtkDataArray* edgeFeatureArray(
  vtkPolyData* input, std::vector<std::string>& names, int& version, std::string& error)
{
  vtkDataArray* array = input->GetCellData()->GetArray("EdgeFeatures");
  if (array == nullptr)
  {
    error = "the input has no 'EdgeFeatures' cell array: connect the output of the Edge "
            "Feature Vector filter (vtkEdgeFeatureVector)";
    return nullptr;
  }
  if (array->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    error = "'EdgeFeatures' has " + std::to_string(array->GetNumberOfTuples()) + " tuples for " +
            std::to_string(input->GetNumberOfCells()) + " edges";
    return nullptr;
  }
  const int components = array->GetNumberOfComponents();
  names.clear();
  for (int c = 0; c < components; ++c)
  {
    const char* name = array->GetComponentName(c);
    if (name == nullptr || *name == '\0')
    {
      error = "component " + std::to_string(c + 1) +
              " of 'EdgeFeatures' has no name (the names identify the features)";
      return nullptr;
    }
    names.emplace_back(name);
  }
  vtkDataArray* versionArray = input->GetFieldData()->GetArray("EdgeFeaturesVersion");
  if (versionArray == nullptr || versionArray->GetNumberOfTuples() < 1)
  {
    error = "the input has no 'EdgeFeaturesVersion' field-data array (it comes with "
            "'EdgeFeatures' from vtkEdgeFeatureVector)";
    return nullptr;
  }
  version = static_cast<int>(versionArray->GetComponent(0, 0));
  return array;
}
} // namespace

bool vtkSVMEdgeClassifier::ReadEdgeFeatures(vtkPolyData* input, std::vector<double>& values,
  std::vector<std::string>& names, int& version, std::string& error)
{
  const double* view = nullptr;
  if (!ViewEdgeFeatures(input, values, view, names, version, error))
  {
    return false;
  }
  if (view != values.data())
  {
    values.assign(view, view + input->GetNumberOfCells() * names.size());
  }
  return true;
}

bool vtkSVMEdgeClassifier::ViewEdgeFeatures(vtkPolyData* input, std::vector<double>& copy,
  const double*& values, std::vector<std::string>& names, int& version, std::string& error)
{
  vtkDataArray* array = edgeFeatureArray(input, names, version, error);
  if (array == nullptr)
  {
    return false;
  }
  values = ViewValues(array, copy);
  return true;
}

bool vtkSVMEdgeClassifier::LoadModel(std::string& error)
{
  std::string path = this->ModelFileName ? this->ModelFileName : "";
  if (path.empty() && !fl::findDefaultSvmModel(path, error))
  {
    return false;
  }
  const long long time = modificationTime(path);
  if (this->Model && path == this->LoadedPath && time == this->LoadedTime)
  {
    return true;
  }
  this->Model.reset();
  auto model = std::make_unique<fl::SvmModel>();
  if (!fl::SvmModel::load(path, *model, error))
  {
    return false;
  }
  this->Model = std::move(model);
  this->LoadedPath = path;
  this->LoadedTime = time;
  return true;
}

int vtkSVMEdgeClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);
  this->UsedModelFile.clear();
  std::vector<double> copy;
  const double* features = nullptr;
  std::vector<std::string> names;
  int version = 0;
  std::string error;
  if (input == nullptr || !ViewEdgeFeatures(input, copy, features, names, version, error))
  {
    vtkErrorMacro(<< (input ? error : std::string("no input")));
    return 0;
  }
  if (!this->LoadModel(error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!this->Model->checkFeatures(names, version, error))
  {
    vtkErrorMacro(<< "model '" << this->LoadedPath
                  << "' does not fit the input's features: " << error);
    return 0;
  }
  vtkEdgeLinesInput data;
  if (!this->PrepareOutput(input, output, false, data))
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  std::size_t nonFinite = 0;
  std::vector<double> decisions;
  if (vtkFeatureLinesAbort::Requested(this, output) ||
      !this->RunReportingErrors(output,
        [&]
        {
          decisions =
            this->Model->decisions(features, static_cast<std::size_t>(input->GetNumberOfCells()),
              &nonFinite, vtkFeatureLinesAbort::Progress(this, 0.1, 0.9));
        }))
  {
    return 0;
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite
                    << " feature values are NaN or infinite; they count as the middle of "
                       "their training range");
  }
  this->UpdateProgress(0.9);
  std::vector<std::uint8_t> labels(decisions.size(), 0);
  for (std::size_t e = 0; e < decisions.size(); ++e)
  {
    const bool special = this->BordersAreFeatures && e < data.Edges.types.size() &&
                         data.Edges.types[e] != fl::InteriorEdge;
    labels[e] = (decisions[e] > this->Bias || special) ? 1 : 0;
  }
  AddEdgeArray(output, "SVMDecision", decisions);
  AddEdgeArray(output, "FeatureScore", decisions);
  AddEdgeArray(output, "FeatureEdge", labels);
  output->GetCellData()->SetActiveScalars("FeatureEdge");
  AddParameter(output, "Method", std::string("svm"));
  AddParameter(output, "ModelFile", this->LoadedPath);
  AddParameter(output, "Bias", this->Bias);
  AddParameter(output, "SupportVectors", static_cast<double>(this->Model->supportVectorCount()));
  this->UsedModelFile = this->LoadedPath;
  this->UpdateProgress(1.0);
  return 1;
}
