// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEdgeFeatureVector
 * @brief   The paper's 43-dimensional feature vector of every edge (section 4).
 *
 * Input: a triangle mesh (edge lines are refused: the features need the
 * triangles). Output: edge lines (docs/edge-lines-schema.md) with
 * - `EdgeFeatures`: one component per feature, named after it
 *   (fl::edgeFeatureNames: cos_dihedral, ..., saliency_17), raw values;
 * - `TangentPlaneAngle`: the estimator's angles in degrees, one component
 *   per scale (named like vtkTangentPlaneAngle's);
 * - `DihedralAngle` and `EdgeType` as every FeatureLines filter.
 * Field data: `EdgeFeaturesVersion` (fl::EdgeFeatureVersion, checked by the
 * SVM stages), and the parameters: EdgeFeaturesTangentPlaneScales,
 * EdgeFeaturesCurvatureScales, EdgeFeaturesCurvatureRadii,
 * EdgeFeaturesScaleReference, EdgeFeaturesReferenceLength,
 * EdgeFeaturesAcceptanceAngle, EdgeFeaturesTangentPlaneMinimumRadiusFactor,
 * EdgeFeaturesRetestRejected, EdgeFeaturesCurvatureMinimumRadiusFactor,
 * EdgeFeaturesAbsoluteCurvatures, EdgeFeaturesSaliencyScaleFactor,
 * EdgeFeaturesSaliencyCurvature, EdgeFeaturesAngleEncoding,
 * EdgeFeaturesMeshContext, EdgeFeaturesParallelCrease; and the TangentPlaneAngle* field data of
 * vtkTangentPlaneAngle, so that this output can stand in for that one's.
 *
 * Definitions and choices: docs/features.md.
 */
#ifndef vtkEdgeFeatureVector_h
#define vtkEdgeFeatureVector_h

#include "flEdgeFeatures.h"
#include "vtkEdgeLinesAlgorithm.h"

#include <vector>

class FEATURELINESFILTERS_EXPORT vtkEdgeFeatureVector : public vtkEdgeLinesAlgorithm
{
public:
  static vtkEdgeFeatureVector* New();
  vtkTypeMacro(vtkEdgeFeatureVector, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of ScaleReference (as vtkTangentPlaneAngle's).
  enum
  {
    SMALLEST_SIDE = 0,
    DIAGONAL = 1,
    MEAN_EDGE_LENGTH = 2,
    GYRATION_RADIUS = 3
  };

  /// Values of CurvatureBallArea (fl::BallArea).
  enum
  {
    BALL_AREA_MESH = 0,
    BALL_AREA_DISC = 1
  };

  /// Values of FeatureSet (fl::EdgeFeatureSet).
  enum
  {
    FEATURES_PAPER = 0,
    FEATURES_DEGREES = 1,
    FEATURES_INVARIANT = 2
  };

  /// Values of SaliencyCurvature.
  enum
  {
    SALIENCY_MAX_ABSOLUTE = 0,
    SALIENCY_MEAN = 1
  };

  /// Values of AngleEncoding.
  enum
  {
    ANGLES_COSINE = 0,
    ANGLES_DEGREES = 1
  };

  ///@{
  /// Scales of the tangent-plane angle (default 4, 7, ..., 28), strictly
  /// increasing, in % of the reference length (multiples of the mean edge
  /// length for MEAN_EDGE_LENGTH). ParaView drives them with
  /// RemoveAllTangentPlaneScales + AddTangentPlaneScale.
  void AddTangentPlaneScale(double scale);
  void RemoveAllTangentPlaneScales();
  void SetTangentPlaneScales(const std::vector<double>& scales);
  const std::vector<double>& GetTangentPlaneScales() const
  {
    return this->Parameters.tangentPlane.scales;
  }
  int GetNumberOfTangentPlaneScales() const
  {
    return static_cast<int>(this->Parameters.tangentPlane.scales.size());
  }
  ///@}

  ///@{
  /// Ball radii of the curvature and saliency features (default 1, 5, 9,
  /// 13, 17), same units as the tangent-plane scales.
  void AddCurvatureScale(double scale);
  void RemoveAllCurvatureScales();
  void SetCurvatureScales(const std::vector<double>& scales);
  const std::vector<double>& GetCurvatureScales() const { return this->Parameters.curvatureScales; }
  int GetNumberOfCurvatureScales() const
  {
    return static_cast<int>(this->Parameters.curvatureScales.size());
  }
  ///@}

  ///@{
  /// Reference length of every scale: smallest bounding-box side (the
  /// paper's), diagonal, mean edge length, or the surface's radius of
  /// gyration (default: rotation-invariant, does not collapse on thin parts).
  void SetScaleReference(int reference);
  int GetScaleReference() const
  {
    return static_cast<int>(this->Parameters.tangentPlane.reference);
  }
  ///@}

  /// Sets every parameter to those of a feature set (FEATURES_PAPER: the
  /// paper's 43; FEATURES_DEGREES: the version-1 default model's;
  /// FEATURES_INVARIANT: the default, fl::EdgeFeatureSet::Invariant).
  /// Out-of-range values are ignored with an error message.
  void SetFeatureSet(int set);

  ///@{
  /// Curvatures times the radius of their ball, saliency of those
  /// (dimensionless, fl::EdgeFeatureParameters::scaleFreeCurvature).
  /// Default on (the invariant set).
  void SetScaleFreeCurvature(vtkTypeBool scaleFree);
  vtkTypeBool GetScaleFreeCurvature() const { return this->Parameters.scaleFreeCurvature ? 1 : 0; }
  void ScaleFreeCurvatureOn() { this->SetScaleFreeCurvature(1); }
  void ScaleFreeCurvatureOff() { this->SetScaleFreeCurvature(0); }
  ///@}

  ///@{
  /// Region-growing acceptance angle of the tangent-plane estimator, degrees
  /// (default 23, the paper's).
  void SetAcceptanceAngle(double angle);
  double GetAcceptanceAngle() const { return this->Parameters.tangentPlane.acceptanceAngle; }
  ///@}

  ///@{
  /// The tangent-plane radius at an edge is at least this factor times the
  /// shortest edge of its two triangles (default 2).
  void SetTangentPlaneMinimumRadiusFactor(double factor);
  double GetTangentPlaneMinimumRadiusFactor() const
  {
    return this->Parameters.tangentPlane.minimumRadiusFactor;
  }
  ///@}

  ///@{
  /// Re-test rejected triangles against the final region normal (default on).
  void SetRetestRejected(vtkTypeBool retest);
  vtkTypeBool GetRetestRejected() const
  {
    return this->Parameters.tangentPlane.retestRejected ? 1 : 0;
  }
  void RetestRejectedOn() { this->SetRetestRejected(1); }
  void RetestRejectedOff() { this->SetRetestRejected(0); }
  ///@}

  ///@{
  /// Tangent-plane spheres that would hold more than about this many
  /// triangles grow over a fixed sample of them
  /// (fl::TangentPlaneAngleParameters::sampleBudget); 0: every triangle, the
  /// exact estimator. Default 512 (the invariant set's; 0 for the paper and
  /// degrees sets).
  void SetTangentPlaneSampleBudget(int budget);
  int GetTangentPlaneSampleBudget() const
  {
    return static_cast<int>(this->Parameters.tangentPlane.sampleBudget);
  }
  ///@}

  ///@{
  /// The curvature ball at a vertex is at least this factor times its
  /// longest edge (default 3, see fl::CurvatureParameters).
  void SetCurvatureMinimumRadiusFactor(double factor);
  double GetCurvatureMinimumRadiusFactor() const
  {
    return this->Parameters.curvature.minimumRadiusFactor;
  }
  ///@}

  ///@{
  /// What the curvature tensor of a ball is divided by: the mesh area in the
  /// ball (BALL_AREA_MESH, the paper's features) or pi r^2 (BALL_AREA_DISC,
  /// the invariant set's). See fl::BallArea.
  void SetCurvatureBallArea(int area);
  int GetCurvatureBallArea() const { return static_cast<int>(this->Parameters.curvature.area); }
  ///@}

  ///@{
  /// Unsigned curvatures |Kmin| <= |Kmax| instead of signed ones (default
  /// off: signed, which needs a consistently oriented mesh).
  void SetAbsoluteCurvatures(vtkTypeBool absolute);
  vtkTypeBool GetAbsoluteCurvatures() const
  {
    return this->Parameters.curvature.sign == fl::CurvatureSign::Absolute ? 1 : 0;
  }
  void AbsoluteCurvaturesOn() { this->SetAbsoluteCurvatures(1); }
  void AbsoluteCurvaturesOff() { this->SetAbsoluteCurvatures(0); }
  ///@}

  ///@{
  /// Gaussian scale of the saliency as a fraction of the curvature ball
  /// radius (default 0.5).
  void SetSaliencyScaleFactor(double factor);
  double GetSaliencyScaleFactor() const { return this->Parameters.saliency.scaleFactor; }
  ///@}

  ///@{
  /// Curvature the saliency is computed on: max(|Kmin|, |Kmax|) (default)
  /// or the mean curvature.
  void SetSaliencyCurvature(int curvature);
  int GetSaliencyCurvature() const { return static_cast<int>(this->Parameters.saliencyCurvature); }
  ///@}

  ///@{
  /// How the first four features and the tangent-plane angles are written:
  /// as angles in degrees (default, the shipped model's) or as cosines (the
  /// paper's) (fl::AngleEncoding). A model only accepts the encoding it was
  /// trained on (the names differ); vtkFeatureLines picks the model's.
  void SetAngleEncoding(int encoding);
  int GetAngleEncoding() const { return static_cast<int>(this->Parameters.angles); }
  ///@}

  ///@{
  /// Append the mesh-context feature: mesh_median_dihedral_deg (the median
  /// dihedral angle of the mesh, fl::EdgeFeatureParameters::meshContext),
  /// or local_median_dihedral_deg with LocalContext.
  /// Default on (the shipped model's); off with ANGLES_COSINE gives the
  /// paper's 43 features.
  void SetMeshContext(vtkTypeBool context);
  vtkTypeBool GetMeshContext() const { return this->Parameters.meshContext ? 1 : 0; }
  void MeshContextOn() { this->SetMeshContext(1); }
  void MeshContextOff() { this->SetMeshContext(0); }
  ///@}

  ///@{
  /// Make the mesh context local: local_median_dihedral_deg, the median
  /// dihedral angle of the edges at the edge's endpoints and their
  /// neighbours, instead of mesh_median_dihedral_deg
  /// (fl::EdgeFeatureParameters::localContext). On in FEATURES_INVARIANT
  /// (the shipped model's), off in the other sets.
  void SetLocalContext(vtkTypeBool local);
  vtkTypeBool GetLocalContext() const { return this->Parameters.localContext ? 1 : 0; }
  void LocalContextOn() { this->SetLocalContext(1); }
  void LocalContextOff() { this->SetLocalContext(0); }
  ///@}

  ///@{
  /// The quantile of the neighbourhood's dihedral angles that the local
  /// context takes (fl::EdgeFeatureParameters::localContextQuantile): 0.5,
  /// the median (local_median_dihedral_deg), or a whole percentage from
  /// 0.01 to 0.99 (local_qNN_dihedral_deg). Default 0.5; a model gives its
  /// own.
  void SetLocalContextQuantile(double quantile);
  double GetLocalContextQuantile() const { return this->Parameters.localContextQuantile; }
  ///@}

  ///@{
  /// Add the feature parallel_crease_deg before the mesh context
  /// (fl::EdgeFeatureParameters::parallelCrease): off in every feature set
  /// (docs/features.md, "Parallel crease").
  void SetParallelCrease(vtkTypeBool parallel);
  vtkTypeBool GetParallelCrease() const { return this->Parameters.parallelCrease ? 1 : 0; }
  void ParallelCreaseOn() { this->SetParallelCrease(1); }
  void ParallelCreaseOff() { this->SetParallelCrease(0); }
  ///@}

  ///@{
  /// Add the mean-normal angles mna_RR_deg, one at each of the
  /// fl::MeanNormalFeatureScales smallest tangent-plane scales, before the
  /// mesh context (fl::EdgeFeatureParameters::meanNormalAngle;
  /// docs/features.md, "Mean-normal angle").
  void SetMeanNormalAngle(vtkTypeBool mean);
  vtkTypeBool GetMeanNormalAngle() const { return this->Parameters.meanNormalAngle ? 1 : 0; }
  void MeanNormalAngleOn() { this->SetMeanNormalAngle(1); }
  void MeanNormalAngleOff() { this->SetMeanNormalAngle(0); }
  ///@}

  /// Sets the parameters to those a model file was trained with, when its
  /// feature names are those of a feature set (SetFeatureSet) or of the
  /// paper's or the degree set with the other angle encoding or mesh
  /// context; true then. nullptr or "" stands for the shipped default
  /// model. false, with nothing changed, when the model cannot be read or
  /// has other features: the SVM stage then says why.
  bool MatchModel(const char* modelFileName);

  /// Wall time of each group in the last run.
  const fl::EdgeFeatureTimings& GetTimings() const { return this->Timings; }

  /// The fl parameters these settings stand for; false with a message when
  /// an enumerated setting is out of range (the numbers are checked by
  /// fl::checkEdgeFeatureParameters).
  bool GetParameters(fl::EdgeFeatureParameters& parameters, std::string& error) const;

protected:
  vtkEdgeFeatureVector();
  ~vtkEdgeFeatureVector() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The one home of every setting: the setters write its fields; the
  /// defaults are fl's invariant feature set (the constructor).
  fl::EdgeFeatureParameters Parameters;
  fl::EdgeFeatureTimings Timings;

private:
  vtkEdgeFeatureVector(const vtkEdgeFeatureVector&) = delete;
  void operator=(const vtkEdgeFeatureVector&) = delete;
};

#endif
