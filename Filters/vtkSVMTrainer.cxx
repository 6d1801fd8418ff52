// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSVMTrainer.h"

#include "flSvmTraining.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLinesAbort.h"
#include "vtkFeatureLinesSetField.h"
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

#include <algorithm>
#include <array>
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

void vtkSVMTrainer::SetFolds(int folds)
{
  vtkFeatureLinesSetField(this, this->Parameters.folds, std::min(std::max(folds, 2), 100));
}

void vtkSVMTrainer::SetGroupFolds(bool groups)
{
  vtkFeatureLinesSetField(this, this->Parameters.groupFolds, groups);
}

bool vtkSVMTrainer::SetCount(std::size_t& field, int value, const char* name)
{
  if (value < 0)
  {
    vtkErrorMacro(<< name << " must be >= 0, got " << value);
    return false;
  }
  vtkFeatureLinesSetField(this, field, value);
  return true;
}

void vtkSVMTrainer::SetSamplesPerMesh(int samples)
{
  this->SetCount(this->Parameters.samplesPerMesh, samples, "SamplesPerMesh");
}

void vtkSVMTrainer::SetSearchSamples(int samples)
{
  this->SetCount(this->Parameters.searchSamples, samples, "SearchSamples");
}

void vtkSVMTrainer::SetTrainingSamples(int samples)
{
  this->SetCount(this->Parameters.trainingSamples, samples, "TrainingSamples");
}

void vtkSVMTrainer::SetMaxSupportVectors(int budget)
{
  this->SetCount(this->Parameters.maxSupportVectors, budget, "MaxSupportVectors");
}

void vtkSVMTrainer::SetCreasedShare(double share)
{
  vtkFeatureLinesSetField(this, this->Parameters.creasedShare, std::min(std::max(share, 0.0), 1.0));
}

void vtkSVMTrainer::SetFeatureWeight(double weight)
{
  vtkFeatureLinesSetField(this, this->Parameters.featureWeight, weight);
}

void vtkSVMTrainer::SetLog2CRange(double min, double max, double step)
{
  vtkFeatureLinesSetField(this, this->Parameters.log2C, std::array<double, 3>{ min, max, step });
}

void vtkSVMTrainer::SetLog2GammaRange(double min, double max, double step)
{
  vtkFeatureLinesSetField(
    this, this->Parameters.log2Gamma, std::array<double, 3>{ min, max, step });
}

void vtkSVMTrainer::SetAucTolerance(double tolerance)
{
  vtkFeatureLinesSetField(this, this->Parameters.aucTolerance, tolerance);
}

void vtkSVMTrainer::SetCalibrateBias(bool calibrate)
{
  vtkFeatureLinesSetField(this, this->Parameters.calibrateBias, calibrate);
}

void vtkSVMTrainer::SetSeed(int seed)
{
  if (seed < 0)
  {
    vtkErrorMacro(<< "Seed must be >= 0, got " << seed);
    return;
  }
  vtkFeatureLinesSetField(this, this->Parameters.seed, seed);
}

void vtkSVMTrainer::SetThreads(int threads)
{
  vtkFeatureLinesSetField(this, this->Parameters.threads, threads);
}

void vtkSVMTrainer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const fl::SvmTrainingParameters& p = this->Parameters;
  os << indent << "OutputFileName: " << (this->OutputFileName ? this->OutputFileName : "(none)")
     << "\n";
  os << indent << "Folds: " << p.folds << (p.groupFolds ? " (groups)" : "") << "\n";
  os << indent << "SamplesPerMesh: " << p.samplesPerMesh << "\n";
  os << indent << "CreasedShare: " << p.creasedShare << "\n";
  os << indent << "SearchSamples: " << p.searchSamples << "\n";
  os << indent << "TrainingSamples: " << p.trainingSamples << "\n";
  os << indent << "MaxSupportVectors: " << p.maxSupportVectors << "\n";
  os << indent << "FeatureWeight: " << p.featureWeight << "\n";
  os << indent << "Log2CRange: " << p.log2C[0] << " " << p.log2C[1] << " " << p.log2C[2] << "\n";
  os << indent << "Log2GammaRange: " << p.log2Gamma[0] << " " << p.log2Gamma[1] << " "
     << p.log2Gamma[2] << "\n";
  os << indent << "AucTolerance: " << p.aucTolerance << "\n";
  os << indent << "CalibrateBias: " << p.calibrateBias << "\n";
  os << indent << "Seed: " << p.seed << "\n";
  os << indent << "Threads: " << p.threads << "\n";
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
  const fl::SvmTrainingParameters& params = this->Parameters;

  const int inputs = inputVector[0]->GetNumberOfInformationObjects();
  if (inputs == 0)
  {
    vtkErrorMacro(<< "no input: connect the edge lines of the training meshes");
    return 0;
  }
  fl::SvmSampleAssembler assembler(params);
  for (int i = 0; i < inputs; ++i)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
    std::vector<double> features, truth, dihedral;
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
    vtkEdgeLinesAlgorithm::GetEdgeArray(input, "DihedralAngle", dihedral);
    switch (assembler.add(features, inputNames, inputVersion, truth, dihedral, i, error))
    {
      case fl::SvmSampleAssembler::Problem::None:
        break;
      case fl::SvmSampleAssembler::Problem::OtherFeatures:
        vtkErrorMacro(<< "input " << i << " has other features (names or version) than input 0");
        return 0;
      case fl::SvmSampleAssembler::Problem::NoDihedralAngles:
        vtkErrorMacro(<< "input " << i
                      << ": no one-component 'DihedralAngle' cell array, which CreasedShare needs");
        return 0;
      case fl::SvmSampleAssembler::Problem::Samples:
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
          trained = fl::trainSvm(assembler.samples(), assembler.featureNames(),
            assembler.featureVersion(), params, result, error,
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
