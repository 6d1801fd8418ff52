// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGraphCutSweepROC.h"

#include "vtkGraphCutEdgeLabeler.h"

#include "flGraphCut.h"
#include "flROC.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeLinesAlgorithm.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkGraphCutSweepROC);

namespace
{
constexpr double Pi = 3.14159265358979323846;

void addText(vtkTable* table, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  table->GetFieldData()->AddArray(array);
}

/// A one-tuple numeric parameter of the field data; false when missing.
bool readNumber(vtkPolyData* input, const char* name, double& value)
{
  vtkDataArray* array = input->GetFieldData()->GetArray(name);
  if (array == nullptr || array->GetNumberOfTuples() < 1 || array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  value = array->GetComponent(0, 0);
  return true;
}

std::string readText(vtkPolyData* input, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray(name));
  return array != nullptr && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

/// FPR and TPR of labels against truth.
void operatingPoint(const std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& truth,
  double& fpr, double& tpr)
{
  std::size_t tp = 0, fp = 0, positives = 0;
  for (std::size_t e = 0; e < truth.size(); ++e)
  {
    positives += truth[e];
    tp += labels[e] && truth[e];
    fp += labels[e] && !truth[e];
  }
  const std::size_t negatives = truth.size() - positives;
  tpr = positives > 0 ? static_cast<double>(tp) / static_cast<double>(positives) : 1.0;
  fpr = negatives > 0 ? static_cast<double>(fp) / static_cast<double>(negatives) : 0.0;
}
} // namespace

void vtkGraphCutSweepROC::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfValues: " << this->NumberOfValues << "\n";
  os << indent << "MaxFPR: " << this->MaxFPR << "\n";
  os << indent << "ExtendBiasSweep: " << this->ExtendBiasSweep << "\n";
}

int vtkGraphCutSweepROC::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkGraphCutSweepROC::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  if (input == nullptr || input->GetNumberOfLines() == 0 || input->GetNumberOfPolys() > 0 ||
      input->GetNumberOfStrips() > 0)
  {
    vtkErrorMacro(<< "the input must be the edge lines of a graph-cut labelling (Graph Cut Edge "
                     "Labeler or Feature Lines with a graph-cut method), not a mesh");
    return 0;
  }
  const std::string term = readText(input, "DataTerm");
  const std::string svmName = fl::dataTermName(fl::GraphCutDataTerm::SVM);
  const std::string dihedralName = fl::dataTermName(fl::GraphCutDataTerm::Dihedral);
  if (term != svmName && term != dihedralName)
  {
    vtkErrorMacro(<< "the input has no 'DataTerm' field data ('" << svmName << "' or '"
                  << dihedralName
                  << "'): connect the output of Graph Cut Edge Labeler or of Feature Lines with a "
                     "graph-cut method");
    return 0;
  }
  fl::GraphCutParameters p = fl::GraphCutParameters::paperDefaults(
    term == svmName ? fl::GraphCutDataTerm::SVM : fl::GraphCutDataTerm::Dihedral);
  for (const auto& [name, value] : { std::make_pair("Mu", &p.mu), std::make_pair("Beta", &p.beta),
         std::make_pair("Lambda", &p.lambda), std::make_pair("Sigma", &p.sigma) })
  {
    if (!readNumber(input, name, *value))
    {
      vtkErrorMacro(<< "the input has no '" << name
                    << "' field data (the graph-cut parameter the labelling was made with)");
      return 0;
    }
  }
  double flag = 0.0;
  if (readNumber(input, "OrderedPairs", flag))
  {
    p.orderedPairs = flag != 0.0;
  }
  if (readNumber(input, "FixBorderEdges", flag))
  {
    p.fixBorderEdges = flag != 0.0;
  }
  const std::string invalid = fl::checkGraphCutParameters(p);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< "invalid graph-cut parameters in the input's field data: " << invalid);
    return 0;
  }
  std::vector<double> truthValues, predicted, decision;
  if (!vtkEdgeLinesAlgorithm::GetEdgeArray(input, "GroundTruth", truthValues))
  {
    vtkErrorMacro(<< "the input has no 'GroundTruth' cell array (use Edge Ground Truth first)");
    return 0;
  }
  const bool svm = p.dataTerm == fl::GraphCutDataTerm::SVM;
  if (svm && !vtkEdgeLinesAlgorithm::GetEdgeArray(input, "SVMDecision", decision))
  {
    vtkErrorMacro(<< "the SVM data term needs the 'SVMDecision' cell array of the edge lines");
    return 0;
  }
  vtkEdgeLinesInput data;
  std::string error, warning;
  if (!vtkEdgeLinesAlgorithm::ReadInput(input, false, data, error, warning))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  fl::GraphCutInput graphInput =
    fl::makeGraphCutInput(data.Mesh, data.Edges, data.DihedralAngles, std::move(decision));
  double planar = 0.0, planarAngle = 0.0, planarTolerance = 0.0;
  if (svm && readNumber(input, "PlanarCreases", planar) && planar != 0.0 &&
      readNumber(input, "PlanarCreaseAngle", planarAngle) &&
      readNumber(input, "PlanarCreaseTolerance", planarTolerance))
  {
    // The labelling's rule at every swept bias, as the labeler applies it.
    graphInput.forcedFeatures = vtkGraphCutEdgeLabeler::PlanarCreaseEdges(
      input, data.DihedralAngles, planarAngle, planarTolerance);
  }
  const std::string badInput = fl::checkGraphCutInput(graphInput, p.dataTerm);
  if (!badInput.empty())
  {
    vtkErrorMacro(<< "graph cut: " << badInput);
    return 0;
  }
  const std::vector<std::uint8_t> truth(truthValues.begin(), truthValues.end());
  this->UpdateProgress(0.05);

  const auto count = static_cast<std::size_t>(this->NumberOfValues);
  const double first = svm ? -2.0 : 0.0;
  const double last = svm ? 1.0 : Pi;
  const std::vector<double> paperValues = fl::linearSweep(first, last, count);
  std::vector<double> values = paperValues;
  const bool extended = svm && this->ExtendBiasSweep;
  if (extended)
  {
    const std::vector<double> more =
      fl::biasesBeyond(graphInput.svmDecision, first, last, count / 2);
    values.insert(values.end(), more.begin(), more.end());
    std::sort(values.begin(), values.end());
  }
  std::vector<double> fpr(values.size()), tpr(values.size()), parameter(values.size());
  fl::BestF1 best;
  best.threshold = values.front();
  const auto start = std::chrono::steady_clock::now();
  fl::GraphCutSolver solver(graphInput);
  const fl::GraphCutSolver::SweepVisitor visit =
    [&](std::size_t i, double value, const fl::GraphCutResult& result)
  {
    operatingPoint(result.labels, truth, fpr[i], tpr[i]);
    parameter[i] = svm ? value : value * 180.0 / Pi;
    const double f1 = fl::scoreLabels(result.labels, truth).f1;
    if (f1 > best.f1)
    {
      best.f1 = f1;
      best.threshold = parameter[i];
    }
    this->UpdateProgress(
      0.05 + 0.9 * static_cast<double>(i + 1) / static_cast<double>(values.size()));
  };
  const std::string sweepError =
    svm ? solver.sweepBias(p, values, visit) : solver.sweepThetaTrue(p, values, visit);
  if (!sweepError.empty())
  {
    vtkErrorMacro(<< "graph cut: " << sweepError);
    return 0;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const fl::RocCurve curve = fl::rocFromOperatingPoints(fpr, tpr, parameter);
  std::size_t positives = 0;
  for (std::uint8_t t : truth)
  {
    positives += t != 0;
  }
  vtkEdgeClassificationROC::AddColumn(output, "FPR", curve.fpr);
  vtkEdgeClassificationROC::AddColumn(output, "TPR", curve.tpr);
  vtkEdgeClassificationROC::AddColumn(output, "Threshold", curve.threshold);
  vtkEdgeClassificationROC::AddValue(output, "AUC", fl::rocArea(curve, 1.0));
  vtkEdgeClassificationROC::AddValue(output, "PartialAUC", fl::rocArea(curve, this->MaxFPR));
  vtkEdgeClassificationROC::AddValue(output, "MaxFPR", this->MaxFPR);
  vtkEdgeClassificationROC::AddValue(output, "Positives", static_cast<double>(positives));
  vtkEdgeClassificationROC::AddValue(
    output, "Negatives", static_cast<double>(truth.size() - positives));
  addText(output, "SweepParameter", svm ? "Bias" : "ThetaTrue");
  vtkEdgeClassificationROC::AddValue(output, "SweepFirst", svm ? values.front() : 0.0);
  vtkEdgeClassificationROC::AddValue(output, "SweepLast", svm ? values.back() : 180.0);
  vtkEdgeClassificationROC::AddValue(output, "SweepValues", static_cast<double>(values.size()));
  if (extended)
  {
    // The paper's points alone: the same cuts at the paper's biases (by
    // value, not by range: an added bias -d + 1e-9 for d just above -first
    // falls inside [first, last]).
    std::vector<double> pf, pt, pp;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      if (std::binary_search(paperValues.begin(), paperValues.end(), values[i]))
      {
        pf.push_back(fpr[i]);
        pt.push_back(tpr[i]);
        pp.push_back(parameter[i]);
      }
    }
    const fl::RocCurve paper = fl::rocFromOperatingPoints(pf, pt, pp);
    vtkEdgeClassificationROC::AddValue(output, "PaperAUC", fl::rocArea(paper, 1.0));
    vtkEdgeClassificationROC::AddValue(output, "PaperPartialAUC", fl::rocArea(paper, this->MaxFPR));
    vtkEdgeClassificationROC::AddValue(output, "ExtendedSweep", 1.0);
  }
  vtkEdgeClassificationROC::AddValue(output, "BestF1", best.f1);
  vtkEdgeClassificationROC::AddValue(output, "BestF1Threshold", best.threshold);
  vtkEdgeClassificationROC::AddValue(output, "SweepSeconds", seconds);
  if (vtkEdgeLinesAlgorithm::GetEdgeArray(input, "FeatureEdge", predicted))
  {
    const std::vector<std::uint8_t> labels(predicted.begin(), predicted.end());
    const fl::BinaryScores s = fl::scoreLabels(labels, truth);
    vtkEdgeClassificationROC::AddValue(output, "Precision", s.precision);
    vtkEdgeClassificationROC::AddValue(output, "Recall", s.recall);
    vtkEdgeClassificationROC::AddValue(output, "F1", s.f1);
    double defaultFpr = 0.0, defaultTpr = 0.0;
    operatingPoint(labels, truth, defaultFpr, defaultTpr);
    vtkEdgeClassificationROC::AddValue(output, "DefaultFPR", defaultFpr);
    vtkEdgeClassificationROC::AddValue(output, "DefaultTPR", defaultTpr);
  }
  this->UpdateProgress(1.0);
  return 1;
}
