// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSVMEdgeClassifier
 * @brief   Feature edges by the paper's SVM: d(e) from the 43-feature vector.
 *
 * Input: edge lines with the `EdgeFeatures` cell array (vtkEdgeFeatureVector)
 * and the `EdgeFeaturesVersion` field-data value. The model (fl::SvmModel,
 * docs/svm.md) must have been trained on features with the same names, in
 * the same order, and the same version; otherwise the filter fails with a
 * message naming the difference.
 *
 * Output: the edge lines with `SVMDecision` (d(e), positive = feature edge),
 * `FeatureScore` (= d(e)) and `FeatureEdge` (1 where d(e) > Bias; border
 * and non-manifold edges are 1 as well while BordersAreFeatures is on).
 *
 * With no ModelFileName, the shipped default model is used, found as
 * fl::findDefaultSvmModel describes ($FEATURELINES_MODEL, the install
 * location, the source tree's Data/).
 */
#ifndef vtkSVMEdgeClassifier_h
#define vtkSVMEdgeClassifier_h

#include "vtkEdgeLinesAlgorithm.h"

#include <memory>

namespace fl
{
class SvmModel;
}

class FEATURELINESFILTERS_EXPORT vtkSVMEdgeClassifier : public vtkEdgeLinesAlgorithm
{
public:
  static vtkSVMEdgeClassifier* New();
  vtkTypeMacro(vtkSVMEdgeClassifier, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The model file; empty (the default) for the shipped default model.
  vtkSetStringMacro(ModelFileName);
  vtkGetStringMacro(ModelFileName);
  ///@}

  ///@{
  /// Edges with d(e) > Bias are feature edges. Default 0 (libsvm's own
  /// decision); the paper sweeps it over [-2, 1] for its ROC curves.
  vtkSetMacro(Bias, double);
  vtkGetMacro(Bias, double);
  ///@}

  ///@{
  /// Border and non-manifold edges are feature edges by definition (the
  /// paper, section 2), whatever d(e): the training meshes are closed solids,
  /// so the model has rarely seen them. Default on.
  vtkSetMacro(BordersAreFeatures, bool);
  vtkGetMacro(BordersAreFeatures, bool);
  vtkBooleanMacro(BordersAreFeatures, bool);
  ///@}

  /// Reads the `EdgeFeatures` cell array of edge lines as a row-major matrix
  /// (edges x components) with its component names and the
  /// `EdgeFeaturesVersion` field-data value; false with a message saying
  /// what is missing or wrong.
  static bool ReadEdgeFeatures(vtkPolyData* edgeLines, std::vector<double>& values,
    std::vector<std::string>& names, int& version, std::string& error);

  /// ReadEdgeFeatures without a copy where it can: values points into the
  /// `EdgeFeatures` array when it is a vtkDoubleArray (valid while the
  /// edge lines keep it), else into copy, which then holds the values.
  static bool ViewEdgeFeatures(vtkPolyData* edgeLines, std::vector<double>& copy,
    const double*& values, std::vector<std::string>& names, int& version, std::string& error);

  /// The model file used by the last run (the default model's path when
  /// ModelFileName is empty); empty before a successful run.
  const std::string& GetUsedModelFile() const { return this->UsedModelFile; }

protected:
  vtkSVMEdgeClassifier();
  ~vtkSVMEdgeClassifier() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Loads the model unless the same file (path and modification time) is
  /// loaded already.
  bool LoadModel(std::string& error);

  char* ModelFileName = nullptr;
  double Bias = 0.0;
  bool BordersAreFeatures = true;

private:
  vtkSVMEdgeClassifier(const vtkSVMEdgeClassifier&) = delete;
  void operator=(const vtkSVMEdgeClassifier&) = delete;

  std::unique_ptr<fl::SvmModel> Model;
  std::string LoadedPath;
  long long LoadedTime = 0;
  std::string UsedModelFile;
};

#endif
