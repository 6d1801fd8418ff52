// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEdgeClassificationROC.h"

#include "flROC.h"
#include "vtkEdgeLinesAlgorithm.h"

#include <vtkAlgorithm.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

vtkStandardNewMacro(vtkEdgeClassificationROC);

vtkEdgeClassificationROC::vtkEdgeClassificationROC()
{
  this->SetScoreArrayName("FeatureScore");
}

vtkEdgeClassificationROC::~vtkEdgeClassificationROC()
{
  this->SetScoreArrayName(nullptr);
}

void vtkEdgeClassificationROC::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScoreArrayName: " << (this->ScoreArrayName ? this->ScoreArrayName : "(none)")
     << "\n";
  os << indent << "MaxFPR: " << this->MaxFPR << "\n";
}

int vtkEdgeClassificationROC::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkEdgeClassificationROC::AddColumn(
  vtkTable* table, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> column;
  column->SetName(name);
  column->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), column->GetPointer(0));
  table->AddColumn(column);
}

void vtkEdgeClassificationROC::AddValue(vtkTable* table, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  table->GetFieldData()->AddArray(array);
}

int vtkEdgeClassificationROC::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  const char* scoreName = this->ScoreArrayName ? this->ScoreArrayName : "";
  std::vector<double> scores, truth, predicted;
  if (input == nullptr || input->GetNumberOfLines() == 0)
  {
    vtkErrorMacro(<< "the input has no edge lines");
    return 0;
  }
  if (!vtkEdgeLinesAlgorithm::GetEdgeArray(input, scoreName, scores))
  {
    vtkErrorMacro(<< "the input has no one-component cell array '" << scoreName << "'");
    return 0;
  }
  if (!vtkEdgeLinesAlgorithm::GetEdgeArray(input, "GroundTruth", truth))
  {
    vtkErrorMacro(<< "the input has no 'GroundTruth' cell array (use Edge Ground Truth first)");
    return 0;
  }
  const std::vector<std::uint8_t> labels(truth.begin(), truth.end());
  this->UpdateProgress(0.2);
  const fl::RocCurve curve = fl::computeRoc(scores, labels);
  this->UpdateProgress(0.6);
  AddColumn(output, "FPR", curve.fpr);
  AddColumn(output, "TPR", curve.tpr);
  AddColumn(output, "Threshold", curve.threshold);
  AddValue(output, "AUC", fl::rocArea(curve, 1.0));
  AddValue(output, "PartialAUC", fl::rocArea(curve, this->MaxFPR));
  AddValue(output, "MaxFPR", this->MaxFPR);
  const fl::BestF1 best = fl::bestF1(scores, labels);
  AddValue(output, "BestF1", best.f1);
  AddValue(output, "BestF1Threshold", best.threshold);
  AddValue(output, "Positives", static_cast<double>(curve.positives));
  AddValue(output, "Negatives", static_cast<double>(curve.negatives));
  if (vtkEdgeLinesAlgorithm::GetEdgeArray(input, "FeatureEdge", predicted))
  {
    const fl::BinaryScores s =
      fl::scoreLabels(std::vector<std::uint8_t>(predicted.begin(), predicted.end()), labels);
    AddValue(output, "Precision", s.precision);
    AddValue(output, "Recall", s.recall);
    AddValue(output, "F1", s.f1);
  }
  this->UpdateProgress(1.0);
  return 1;
}
