// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGraphCutSweepROC.h"

#include "vtkGraphCutEdgeLabeler.h"

#include "flGraphCut.h"
#include "flGraphCutSweep.h"
#include "flROC.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLinesAbort.h"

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

#include <string>

vtkStandardNewMacro(vtkGraphCutSweepROC);

namespace
{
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
  const std::vector<double> parallel =
    svm ? vtkGraphCutEdgeLabeler::ParallelCreases(data) : std::vector<double>();
  double planar = 0.0, planarAngle = 0.0, planarTolerance = 0.0;
  if (svm && readNumber(input, "PlanarCreases", planar) && planar != 0.0 &&
      readNumber(input, "PlanarCreaseAngle", planarAngle) &&
      readNumber(input, "PlanarCreaseTolerance", planarTolerance))
  {
    // The labelling's rule at every swept bias, as the labeler applies it.
    graphInput.forcedFeatures = vtkGraphCutEdgeLabeler::PlanarCreaseEdges(
      input, data, parallel, planarAngle, planarTolerance);
  }
  double clean = 0.0, cleanMargin = 0.0;
  if (svm && readNumber(input, "CleanPartCreases", clean) && clean != 0.0 &&
      readNumber(input, "CleanCreaseMargin", cleanMargin) &&
      readNumber(input, "PlanarCreaseAngle", planarAngle))
  {
    graphInput.cleanCreases =
      vtkGraphCutEdgeLabeler::CleanCreaseEdges(input, data, parallel, planarAngle);
    graphInput.cleanCreaseMargin = cleanMargin;
  }
  double fragments = 0.0;
  graphInput.removeFragments =
    svm && readNumber(input, "FragmentRemoval", fragments) && fragments != 0.0;
  const std::string badInput = fl::checkGraphCutInput(graphInput, p.dataTerm);
  if (!badInput.empty())
  {
    vtkErrorMacro(<< "graph cut: " << badInput);
    return 0;
  }
  const std::vector<std::uint8_t> truth(truthValues.begin(), truthValues.end());
  this->UpdateProgress(0.05);

  fl::GraphCutSweepOptions options;
  options.values = static_cast<std::size_t>(this->NumberOfValues);
  options.extendBias = this->ExtendBiasSweep != 0;
  options.maxFpr = this->MaxFPR;
  fl::GraphCutSweepRoc sweep;
  if (vtkFeatureLinesAbort::Requested(this, output) ||
      !vtkFeatureLinesAbort::Run(output,
        [&]
        {
          sweep = fl::sweepGraphCutRoc(
            graphInput, p, truth, options, vtkFeatureLinesAbort::Progress(this, 0.05, 0.95));
        }))
  {
    return 0;
  }
  if (!sweep.error.empty())
  {
    vtkErrorMacro(<< "graph cut: " << sweep.error);
    return 0;
  }

  const fl::RocCurve& curve = sweep.curve;
  vtkEdgeClassificationROC::AddColumn(output, "FPR", curve.fpr);
  vtkEdgeClassificationROC::AddColumn(output, "TPR", curve.tpr);
  vtkEdgeClassificationROC::AddColumn(output, "Threshold", curve.threshold);
  vtkEdgeClassificationROC::AddValue(output, "AUC", sweep.auc);
  vtkEdgeClassificationROC::AddValue(output, "PartialAUC", sweep.partialAuc);
  vtkEdgeClassificationROC::AddValue(output, "MaxFPR", this->MaxFPR);
  vtkEdgeClassificationROC::AddValue(output, "Positives", static_cast<double>(curve.positives));
  vtkEdgeClassificationROC::AddValue(output, "Negatives", static_cast<double>(curve.negatives));
  addText(output, "SweepParameter", sweep.parameter);
  vtkEdgeClassificationROC::AddValue(output, "SweepFirst", sweep.first);
  vtkEdgeClassificationROC::AddValue(output, "SweepLast", sweep.last);
  vtkEdgeClassificationROC::AddValue(
    output, "SweepValues", static_cast<double>(sweep.values.size()));
  if (sweep.extended)
  {
    vtkEdgeClassificationROC::AddValue(output, "PaperAUC", sweep.paperAuc);
    vtkEdgeClassificationROC::AddValue(output, "PaperPartialAUC", sweep.paperPartialAuc);
    vtkEdgeClassificationROC::AddValue(output, "ExtendedSweep", 1.0);
  }
  vtkEdgeClassificationROC::AddValue(output, "BestF1", sweep.best.f1);
  vtkEdgeClassificationROC::AddValue(output, "BestF1Threshold", sweep.best.threshold);
  vtkEdgeClassificationROC::AddValue(output, "SweepSeconds", sweep.seconds);
  if (vtkEdgeLinesAlgorithm::GetEdgeArray(input, "FeatureEdge", predicted))
  {
    const std::vector<std::uint8_t> labels(predicted.begin(), predicted.end());
    const fl::BinaryScores s = fl::scoreLabels(labels, truth);
    vtkEdgeClassificationROC::AddValue(output, "Precision", s.precision);
    vtkEdgeClassificationROC::AddValue(output, "Recall", s.recall);
    vtkEdgeClassificationROC::AddValue(output, "F1", s.f1);
    vtkEdgeClassificationROC::AddValue(output, "DefaultFPR", s.falsePositiveRate());
    vtkEdgeClassificationROC::AddValue(output, "DefaultTPR", s.recall);
  }
  this->UpdateProgress(1.0);
  return 1;
}
