// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSVMTrainer.h"

#include "flSvmTraining.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLinesAbort.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkAlgorithm.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

vtkStandardNewMacro(vtkSVMTrainer);

vtkSVMTrainer::vtkSVMTrainer()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkSVMTrainer::~vtkSVMTrainer()
{
  this->SetOutputFileName(nullptr);
}

void vtkSVMTrainer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputFileName: " << (this->OutputFileName ? this->OutputFileName : "(none)")
     << "\n";
  os << indent << "Folds: " << this->Folds << (this->GroupFolds ? " (groups)" : "") << "\n";
  os << indent << "SamplesPerMesh: " << this->SamplesPerMesh << "\n";
  os << indent << "CreasedShare: " << this->CreasedShare << "\n";
  os << indent << "SearchSamples: " << this->SearchSamples << "\n";
  os << indent << "TrainingSamples: " << this->TrainingSamples << "\n";
  os << indent << "MaxSupportVectors: " << this->MaxSupportVectors << "\n";
  os << indent << "FeatureWeight: " << this->FeatureWeight << "\n";
  os << indent << "Log2CRange: " << this->Log2CRange[0] << " " << this->Log2CRange[1] << " "
     << this->Log2CRange[2] << "\n";
  os << indent << "Log2GammaRange: " << this->Log2GammaRange[0] << " " << this->Log2GammaRange[1]
     << " " << this->Log2GammaRange[2] << "\n";
  os << indent << "AucTolerance: " << this->AucTolerance << "\n";
  os << indent << "CalibrateBias: " << this->CalibrateBias << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
}

int vtkSVMTrainer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

namespace
{
void addColumn(vtkTable* table, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> column;
  column->SetName(name);
  column->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    column->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  table->AddColumn(column);
}

void addValue(vtkTable* table, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  table->GetFieldData()->AddArray(array);
}

void writeGridTable(const fl::SvmTrainingResult& result, vtkTable* table)
{
  std::vector<double> log2C, log2Gamma, c, gamma, auc, sv, seconds, chosen;
  for (std::size_t i = 0; i < result.grid.size(); ++i)
  {
    const fl::SvmGridPoint& p = result.grid[i];
    log2C.push_back(p.log2C);
    log2Gamma.push_back(p.log2Gamma);
    c.push_back(std::exp2(p.log2C));
    gamma.push_back(std::exp2(p.log2Gamma));
    auc.push_back(p.auc);
    sv.push_back(p.supportVectors);
    seconds.push_back(p.seconds);
    chosen.push_back(i == result.chosen ? 1.0 : 0.0);
  }
  addColumn(table, "Log2C", log2C);
  addColumn(table, "Log2Gamma", log2Gamma);
  addColumn(table, "C", c);
  addColumn(table, "Gamma", gamma);
  addColumn(table, "AUC", auc);
  addColumn(table, "SupportVectors", sv);
  addColumn(table, "Seconds", seconds);
  addColumn(table, "Chosen", chosen);
  const fl::SvmTrainingSummary& s = result.model.summary();
  addValue(table, "CrossValidatedAUC", s.crossValidatedAuc);
  addValue(table, "CalibratedBias", s.calibratedBias);
  addValue(table, "SupportVectors", static_cast<double>(result.model.supportVectorCount()));
  addValue(table, "TrainingSamples", static_cast<double>(s.samples));
  addValue(table, "FinalSamples", static_cast<double>(s.finalSamples));
  addValue(table, "SearchSeconds", result.searchSeconds);
  addValue(table, "FinalSeconds", result.finalSeconds);
}
} // namespace

int vtkSVMTrainer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  this->CrossValidatedAUC = 0.0;
  this->CalibratedBias = 0.0;
  this->NumberOfSupportVectors = 0;
  if (this->OutputFileName == nullptr || *this->OutputFileName == '\0')
  {
    vtkErrorMacro(<< "no OutputFileName for the model");
    return 0;
  }
  if (this->SamplesPerMesh < 0 || this->SearchSamples < 0 || this->TrainingSamples < 0 ||
      this->MaxSupportVectors < 0 || this->Seed < 0)
  {
    vtkErrorMacro(<< "sample caps, the support vector budget and the seed must be >= 0");
    return 0;
  }
  fl::SvmTrainingParameters params;
  params.featureWeight = this->FeatureWeight;
  params.folds = this->Folds;
  params.groupFolds = this->GroupFolds;
  params.samplesPerMesh = static_cast<std::size_t>(this->SamplesPerMesh);
  params.creasedShare = this->CreasedShare;
  params.searchSamples = static_cast<std::size_t>(this->SearchSamples);
  params.trainingSamples = static_cast<std::size_t>(this->TrainingSamples);
  params.maxSupportVectors = static_cast<std::size_t>(this->MaxSupportVectors);
  params.seed = static_cast<std::uint32_t>(this->Seed);
  params.log2C = { this->Log2CRange[0], this->Log2CRange[1], this->Log2CRange[2] };
  params.log2Gamma = { this->Log2GammaRange[0], this->Log2GammaRange[1], this->Log2GammaRange[2] };
  params.aucTolerance = this->AucTolerance;
  params.calibrateBias = this->CalibrateBias;
  params.threads = this->Threads;

  const int inputs = inputVector[0]->GetNumberOfInformationObjects();
  if (inputs == 0)
  {
    vtkErrorMacro(<< "no input: connect the edge lines of the training meshes");
    return 0;
  }
  fl::SvmSampleSet set;
  std::vector<std::string> names;
  int version = 0;
  for (int i = 0; i < inputs; ++i)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
    std::vector<double> features, truth;
    std::vector<std::string> inputNames;
    int inputVersion = 0;
    std::string error;
    if (!vtkSVMEdgeClassifier::ReadEdgeFeatures(input, features, inputNames, inputVersion, error))
    {
      vtkErrorMacro(<< "input " << i << ": " << error);
      return 0;
    }
    if (!vtkEdgeLinesAlgorithm::GetEdgeArray(input, "GroundTruth", truth))
    {
      vtkErrorMacro(<< "input " << i
                    << ": no one-component 'GroundTruth' cell array (add it with "
                       "vtkEdgeGroundTruth)");
      return 0;
    }
    if (i == 0)
    {
      names = inputNames;
      version = inputVersion;
      set.featureCount = names.size();
    }
    else if (inputNames != names || inputVersion != version)
    {
      vtkErrorMacro(<< "input " << i << " has other features (names or version) than input 0");
      return 0;
    }
    std::vector<double> dihedral;
    if (!vtkEdgeLinesAlgorithm::GetEdgeArray(input, "DihedralAngle", dihedral) &&
        params.creasedShare > 0.0)
    {
      vtkErrorMacro(<< "input " << i
                    << ": no one-component 'DihedralAngle' cell array, which CreasedShare needs");
      return 0;
    }
    const std::vector<std::uint8_t> labels(truth.begin(), truth.end());
    if (!fl::addMeshSamples(set, features, labels, i, params, error, dihedral))
    {
      vtkErrorMacro(<< "input " << i << ": " << error);
      return 0;
    }
    this->UpdateProgress(0.05 * (i + 1) / inputs);
    if (vtkFeatureLinesAbort::Requested(this, output))
    {
      return 0;
    }
  }

  fl::SvmTrainingResult result;
  std::string error;
  bool trained = false;
  const std::function<void(double)> progress = vtkFeatureLinesAbort::Progress(this, 0.05, 0.95);
  if (!vtkFeatureLinesAbort::Run(output,
        [&]
        {
          trained = fl::trainSvm(set, names, version, params, result, error,
            [&](double fraction, const std::string&) { progress(fraction); });
        }))
  {
    return 0; // aborted: no model written
  }
  if (!trained)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!result.model.save(this->OutputFileName, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->CrossValidatedAUC = result.model.summary().crossValidatedAuc;
  this->CalibratedBias = result.model.summary().calibratedBias;
  this->NumberOfSupportVectors = static_cast<int>(result.model.supportVectorCount());
  writeGridTable(result, output);
  this->UpdateProgress(1.0);
  return 1;
}
