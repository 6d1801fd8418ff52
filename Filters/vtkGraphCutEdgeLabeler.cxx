// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGraphCutEdgeLabeler.h"

#include "flMath.h"
#include "vtkFeatureLinesAbort.h"

#include <vtkCellData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkGraphCutEdgeLabeler);

namespace
{
bool hasSurface(vtkPolyData* input)
{
  return input->GetNumberOfPolys() > 0 || input->GetNumberOfStrips() > 0;
}
} // namespace

vtkGraphCutEdgeLabeler::vtkGraphCutEdgeLabeler()
{
  const auto svm = fl::GraphCutParameters::paperDefaults(fl::GraphCutDataTerm::SVM);
  this->SVMMu = svm.mu;
  this->SVMBeta = svm.beta;
  this->SVMLambda = svm.lambda;
  this->SVMSigma = svm.sigma;
  this->Bias = svm.bias;
  const auto dihedral = fl::GraphCutParameters::paperDefaults(fl::GraphCutDataTerm::Dihedral);
  this->DihedralMu = dihedral.mu;
  this->DihedralBeta = dihedral.beta;
  this->DihedralLambda = dihedral.lambda;
  this->DihedralSigma = dihedral.sigma;
  this->ThetaTrue = dihedral.thetaTrue * fl::DegreesPerRadian;
  this->OrderedPairs = dihedral.orderedPairs;
  this->FixBorderEdges = dihedral.fixBorderEdges;
}

void vtkGraphCutEdgeLabeler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataTerm: " << (this->DataTerm == SVM_DATA_TERM ? "SVM" : "Dihedral") << "\n";
  os << indent << "SVMMu: " << this->SVMMu << "\n";
  os << indent << "SVMBeta: " << this->SVMBeta << "\n";
  os << indent << "SVMLambda: " << this->SVMLambda << "\n";
  os << indent << "SVMSigma: " << this->SVMSigma << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "DihedralMu: " << this->DihedralMu << "\n";
  os << indent << "DihedralBeta: " << this->DihedralBeta << "\n";
  os << indent << "DihedralLambda: " << this->DihedralLambda << "\n";
  os << indent << "DihedralSigma: " << this->DihedralSigma << "\n";
  os << indent << "ThetaTrue: " << this->ThetaTrue << "\n";
  os << indent << "OrderedPairs: " << this->OrderedPairs << "\n";
  os << indent << "FixBorderEdges: " << this->FixBorderEdges << "\n";
  os << indent << "PlanarCreases: " << this->PlanarCreases << "\n";
  os << indent << "PlanarCreaseAngle: " << this->PlanarCreaseAngle << "\n";
  os << indent << "PlanarCreaseTolerance: " << this->PlanarCreaseTolerance << "\n";
  os << indent << "CleanPartCreases: " << this->CleanPartCreases << "\n";
  os << indent << "FragmentRemoval: " << this->FragmentRemoval << "\n";
}

namespace
{
/// The `TangentPlaneAngle` array of lines, row-major edges x scales; false
/// when lines has none with n tuples.
bool ReadTangentPlaneAngles(
  vtkPolyData* lines, vtkIdType n, std::vector<double>& values, std::size_t& scales)
{
  vtkDataArray* tpa = lines ? lines->GetCellData()->GetArray("TangentPlaneAngle") : nullptr;
  if (tpa == nullptr || tpa->GetNumberOfTuples() != n || n == 0)
  {
    return false;
  }
  scales = static_cast<std::size_t>(tpa->GetNumberOfComponents());
  vtkEdgeLinesAlgorithm::ReadValues(tpa, values);
  return true;
}
} // namespace

std::vector<double> vtkGraphCutEdgeLabeler::ParallelCreases(const vtkEdgeLinesInput& data)
{
  return fl::parallelCreaseAngles(data.Mesh.points, data.Edges, data.DihedralAngles);
}

std::vector<std::uint8_t> vtkGraphCutEdgeLabeler::CleanCreaseEdges(vtkPolyData* lines,
  const vtkEdgeLinesInput& data, const std::vector<double>& parallelCreases, double angle)
{
  const std::vector<double>& dihedralDegrees = data.DihedralAngles;
  std::vector<double> values;
  std::size_t scales = 0;
  if (!ReadTangentPlaneAngles(
        lines, static_cast<vtkIdType>(dihedralDegrees.size()), values, scales))
  {
    return {};
  }
  return fl::cleanPartCreases(
    dihedralDegrees, values, scales, data.Edges.vertices, angle, parallelCreases);
}

std::vector<std::uint8_t> vtkGraphCutEdgeLabeler::PlanarCreaseEdges(vtkPolyData* lines,
  const vtkEdgeLinesInput& data, const std::vector<double>& parallelCreases, double angle,
  double tolerance)
{
  const std::vector<double>& dihedralDegrees = data.DihedralAngles;
  const auto n = static_cast<vtkIdType>(dihedralDegrees.size());
  std::vector<double> values;
  std::size_t scales = 0;
  if (!ReadTangentPlaneAngles(lines, n, values, scales))
  {
    return {};
  }
  // The scale-free bending of each curvature ball, max(|Kmin r|, |Kmax r|),
  // from the edge features when they have it (names kmin_S..._kr and
  // kmax_S..._kr): the shallow planar creases.
  std::vector<std::array<int, 2>> pairs; // kmin, kmax components
  vtkDataArray* features = lines->GetCellData()->GetArray("EdgeFeatures");
  if (features != nullptr && features->GetNumberOfTuples() == n)
  {
    for (int c = 0; c < features->GetNumberOfComponents(); ++c)
    {
      const char* name = features->GetComponentName(c);
      const std::string kmax = name ? name : "";
      if (kmax.rfind("kmax_", 0) != 0 || kmax.rfind("kmax_minus", 0) == 0 || kmax.size() < 3 ||
          kmax.compare(kmax.size() - 3, 3, "_kr") != 0)
      {
        continue;
      }
      const std::string kmin = "kmin_" + kmax.substr(5);
      for (int d = 0; d < features->GetNumberOfComponents(); ++d)
      {
        const char* other = features->GetComponentName(d);
        if (other && kmin == other)
        {
          pairs.push_back({ d, c });
        }
      }
    }
  }
  std::vector<double> bending(pairs.empty() ? 0 : dihedralDegrees.size() * pairs.size());
  if (!pairs.empty())
  {
    std::vector<double> copy;
    const double* values = ViewValues(features, copy);
    const auto components = static_cast<std::size_t>(features->GetNumberOfComponents());
    for (std::size_t e = 0; e < static_cast<std::size_t>(n); ++e)
    {
      const double* row = values + e * components;
      for (std::size_t k = 0; k < pairs.size(); ++k)
      {
        bending[e * pairs.size() + k] =
          std::max(std::abs(row[pairs[k][0]]), std::abs(row[pairs[k][1]]));
      }
    }
  }
  return fl::planarCreases(
    dihedralDegrees, values, scales, angle, tolerance, bending, pairs.size(), parallelCreases);
}

fl::GraphCutParameters vtkGraphCutEdgeLabeler::GetGraphCutParameters() const
{
  fl::GraphCutParameters p;
  if (this->DataTerm == SVM_DATA_TERM)
  {
    p.dataTerm = fl::GraphCutDataTerm::SVM;
    p.mu = this->SVMMu;
    p.beta = this->SVMBeta;
    p.lambda = this->SVMLambda;
    p.sigma = this->SVMSigma;
    p.bias = this->Bias;
  }
  else
  {
    p.dataTerm = fl::GraphCutDataTerm::Dihedral;
    p.mu = this->DihedralMu;
    p.beta = this->DihedralBeta;
    p.lambda = this->DihedralLambda;
    p.sigma = this->DihedralSigma;
    p.thetaTrue = this->ThetaTrue / fl::DegreesPerRadian;
  }
  p.orderedPairs = this->OrderedPairs;
  p.fixBorderEdges = this->FixBorderEdges;
  return p;
}

const char* vtkGraphCutEdgeLabeler::GetMethodName() const
{
  return this->DataTerm == SVM_DATA_TERM ? "svm-graphcut" : "dihedral-graphcut";
}

bool vtkGraphCutEdgeLabeler::BuildInput(
  vtkPolyData* input, vtkPolyData* output, fl::GraphCutInput& graphInput)
{
  const bool svm = this->DataTerm == SVM_DATA_TERM;
  // Specific messages before the generic ones of ReadInput.
  if (input != nullptr && !hasSurface(input) && input->GetNumberOfLines() > 0 &&
      input->GetCellData()->GetArray("DihedralAngle") == nullptr)
  {
    vtkErrorMacro(<< "the input edge lines have no 'DihedralAngle' cell array: connect the "
                     "filter to a triangle mesh or to the output of another Feature Lines filter");
    return false;
  }
  if (svm && input != nullptr && hasSurface(input))
  {
    vtkErrorMacro(<< "the SVM data term needs edge lines with an 'SVMDecision' cell array (the "
                     "output of the SVM Edge Classifier), not a triangle mesh; or choose the "
                     "dihedral data term");
    return false;
  }
  std::vector<double> decision;
  if (svm && input != nullptr && !GetEdgeArray(input, "SVMDecision", decision))
  {
    vtkErrorMacro(<< "the SVM data term needs a one-component cell array 'SVMDecision' with one "
                     "value per edge (the output of the SVM Edge Classifier)");
    return false;
  }
  vtkEdgeLinesInput data;
  if (!this->PrepareOutput(input, output, false, data))
  {
    return false;
  }
  this->UpdateProgress(0.1);
  graphInput =
    fl::makeGraphCutInput(data.Mesh, data.Edges, data.DihedralAngles, std::move(decision));
  const std::vector<double> parallel = svm && (this->PlanarCreases || this->CleanPartCreases)
                                         ? ParallelCreases(data)
                                         : std::vector<double>();
  if (svm && this->PlanarCreases)
  {
    graphInput.forcedFeatures = PlanarCreaseEdges(
      input, data, parallel, this->PlanarCreaseAngle, this->PlanarCreaseTolerance);
  }
  if (svm && this->CleanPartCreases)
  {
    graphInput.cleanCreases = CleanCreaseEdges(input, data, parallel, this->PlanarCreaseAngle);
    graphInput.cleanCreaseMargin = fl::DefaultCleanCreaseMargin;
  }
  graphInput.removeFragments = svm && this->FragmentRemoval;
  return true;
}

void vtkGraphCutEdgeLabeler::WriteResults(vtkPolyData* output, const fl::GraphCutInput& graphInput,
  const fl::GraphCutParameters& p, const fl::GraphCutResult& result)
{
  const bool svm = p.dataTerm == fl::GraphCutDataTerm::SVM;
  if (svm)
  {
    AddEdgeArray(output, "FeatureScore", graphInput.svmDecision);
  }
  else
  {
    // The DihedralAngle array itself (degrees), not a round trip through radians.
    std::vector<double> degrees;
    if (!GetEdgeArray(output, "DihedralAngle", degrees))
    {
      degrees = graphInput.dihedralAngles;
      for (double& angle : degrees)
      {
        angle *= fl::DegreesPerRadian;
      }
    }
    AddEdgeArray(output, "FeatureScore", degrees);
  }
  AddEdgeArray(output, "FeatureEdge", result.labels);
  output->GetCellData()->SetActiveScalars("FeatureEdge");
  AddParameter(output, "Method", std::string(this->GetMethodName()));
  AddParameter(output, "DataTerm", std::string(fl::dataTermName(p.dataTerm)));
  AddParameter(output, "GraphCutEnergy", result.energy);
  AddParameter(output, "Mu", p.mu);
  AddParameter(output, "Beta", p.beta);
  AddParameter(output, "Lambda", p.lambda);
  AddParameter(output, "Sigma", p.sigma);
  if (svm)
  {
    AddParameter(output, "Bias", p.bias);
    AddParameter(output, "PlanarCreases", this->PlanarCreases ? 1.0 : 0.0);
    AddParameter(output, "PlanarCreaseAngle", this->PlanarCreaseAngle);
    AddParameter(output, "PlanarCreaseTolerance", this->PlanarCreaseTolerance);
    AddParameter(output, "PlanarCreaseEdges",
      static_cast<double>(std::count(
        graphInput.forcedFeatures.begin(), graphInput.forcedFeatures.end(), std::uint8_t(1))));
    AddParameter(output, "CleanPartCreases", this->CleanPartCreases ? 1.0 : 0.0);
    AddParameter(output, "CleanCreaseMargin", graphInput.cleanCreaseMargin);
    // Candidates within the margin, planar creases left out (counted above).
    std::size_t clean = 0;
    for (std::size_t e = 0; e < graphInput.cleanCreases.size(); ++e)
    {
      const bool planar = !graphInput.forcedFeatures.empty() && graphInput.forcedFeatures[e];
      clean += !planar && graphInput.cleanCreaseHolds(e, p.bias) ? 1 : 0;
    }
    AddParameter(output, "CleanCreaseEdges", static_cast<double>(clean));
    AddParameter(output, "FragmentRemoval", this->FragmentRemoval ? 1.0 : 0.0);
    AddParameter(output, "RemovedFragmentEdges", static_cast<double>(result.removedFragmentEdges));
  }
  else
  {
    AddParameter(output, "ThetaTrue", p.thetaTrue * fl::DegreesPerRadian);
  }
  AddParameter(output, "OrderedPairs", p.orderedPairs ? 1.0 : 0.0);
  AddParameter(output, "FixBorderEdges", p.fixBorderEdges ? 1.0 : 0.0);
}

int vtkGraphCutEdgeLabeler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);
  const fl::GraphCutParameters p = this->GetGraphCutParameters();
  // ThetaTrue is in degrees here: say so rather than quote radians.
  const bool badTheta = p.dataTerm == fl::GraphCutDataTerm::Dihedral &&
                        !(this->ThetaTrue >= 0.0 && this->ThetaTrue <= 180.0);
  const std::string invalid = badTheta ? "ThetaTrue must lie in [0, 180] degrees (got " +
                                           std::to_string(this->ThetaTrue) + ")"
                                       : fl::checkGraphCutParameters(p);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< "invalid " << fl::dataTermName(p.dataTerm)
                  << " graph-cut parameters: " << invalid);
    return 0;
  }
  fl::GraphCutInput graphInput;
  if (!this->BuildInput(input, output, graphInput) || vtkFeatureLinesAbort::Requested(this, output))
  {
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(0.3);
  if (vtkFeatureLinesAbort::Requested(this, output))
  {
    return 0;
  }
  const fl::GraphCutResult result = fl::solveGraphCut(graphInput, p);
  if (!result.error.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< "graph cut: " << result.error);
    return 0;
  }
  this->UpdateProgress(0.9);
  if (vtkFeatureLinesAbort::Requested(this, output))
  {
    return 0;
  }
  this->WriteResults(output, graphInput, p, result);
  this->UpdateProgress(1.0);
  return 1;
}
