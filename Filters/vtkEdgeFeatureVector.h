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
  const std::vector<double>& GetTangentPlaneScales() const { return this->TangentPlaneScales; }
  int GetNumberOfTangentPlaneScales() const
  {
    return static_cast<int>(this->TangentPlaneScales.size());
  }
  ///@}

  ///@{
  /// Ball radii of the curvature and saliency features (default 1, 5, 9,
  /// 13, 17), same units as the tangent-plane scales.
  void AddCurvatureScale(double scale);
  void RemoveAllCurvatureScales();
  void SetCurvatureScales(const std::vector<double>& scales);
  const std::vector<double>& GetCurvatureScales() const { return this->CurvatureScales; }
  int GetNumberOfCurvatureScales() const { return static_cast<int>(this->CurvatureScales.size()); }
  ///@}

  ///@{
  /// Reference length of every scale: smallest bounding-box side (the
  /// paper's), diagonal, mean edge length, or the surface's radius of
  /// gyration (default: rotation-invariant, does not collapse on thin parts).
  vtkSetMacro(ScaleReference, int);
  vtkGetMacro(ScaleReference, int);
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
  vtkSetMacro(ScaleFreeCurvature, vtkTypeBool);
  vtkGetMacro(ScaleFreeCurvature, vtkTypeBool);
  vtkBooleanMacro(ScaleFreeCurvature, vtkTypeBool);
  ///@}

  ///@{
  /// Region-growing acceptance angle of the tangent-plane estimator, degrees
  /// (default 23, the paper's).
  vtkSetMacro(AcceptanceAngle, double);
  vtkGetMacro(AcceptanceAngle, double);
  ///@}

  ///@{
  /// The tangent-plane radius at an edge is at least this factor times the
  /// shortest edge of its two triangles (default 2).
  vtkSetMacro(TangentPlaneMinimumRadiusFactor, double);
  vtkGetMacro(TangentPlaneMinimumRadiusFactor, double);
  ///@}

  ///@{
  /// Re-test rejected triangles against the final region normal (default on).
  vtkSetMacro(RetestRejected, vtkTypeBool);
  vtkGetMacro(RetestRejected, vtkTypeBool);
  vtkBooleanMacro(RetestRejected, vtkTypeBool);
  ///@}

  ///@{
  /// Tangent-plane spheres that would hold more than about this many
  /// triangles grow over a fixed sample of them
  /// (fl::TangentPlaneAngleParameters::sampleBudget); 0: every triangle, the
  /// exact estimator. Default 512 (the invariant set's; 0 for the paper and
  /// degrees sets).
  vtkSetClampMacro(TangentPlaneSampleBudget, int, 0, VTK_INT_MAX);
  vtkGetMacro(TangentPlaneSampleBudget, int);
  ///@}

  ///@{
  /// The curvature ball at a vertex is at least this factor times its
  /// longest edge (default 3, see fl::CurvatureParameters).
  vtkSetMacro(CurvatureMinimumRadiusFactor, double);
  vtkGetMacro(CurvatureMinimumRadiusFactor, double);
  ///@}

  ///@{
  /// What the curvature tensor of a ball is divided by: the mesh area in the
  /// ball (BALL_AREA_MESH, the paper's features) or pi r^2 (BALL_AREA_DISC,
  /// the invariant set's). See fl::BallArea.
  vtkSetClampMacro(CurvatureBallArea, int, BALL_AREA_MESH, BALL_AREA_DISC);
  vtkGetMacro(CurvatureBallArea, int);
  ///@}

  ///@{
  /// Unsigned curvatures |Kmin| <= |Kmax| instead of signed ones (default
  /// off: signed, which needs a consistently oriented mesh).
  vtkSetMacro(AbsoluteCurvatures, vtkTypeBool);
  vtkGetMacro(AbsoluteCurvatures, vtkTypeBool);
  vtkBooleanMacro(AbsoluteCurvatures, vtkTypeBool);
  ///@}

  ///@{
  /// Gaussian scale of the saliency as a fraction of the curvature ball
  /// radius (default 0.5).
  vtkSetMacro(SaliencyScaleFactor, double);
  vtkGetMacro(SaliencyScaleFactor, double);
  ///@}

  ///@{
  /// Curvature the saliency is computed on: max(|Kmin|, |Kmax|) (default)
  /// or the mean curvature.
  vtkSetMacro(SaliencyCurvature, int);
  vtkGetMacro(SaliencyCurvature, int);
  ///@}

  ///@{
  /// How the first four features and the tangent-plane angles are written:
  /// as angles in degrees (default, the shipped model's) or as cosines (the
  /// paper's) (fl::AngleEncoding). A model only accepts the encoding it was
  /// trained on (the names differ); vtkFeatureLines picks the model's.
  vtkSetMacro(AngleEncoding, int);
  vtkGetMacro(AngleEncoding, int);
  ///@}

  ///@{
  /// Append the mesh-context feature mesh_median_dihedral_deg (the median
  /// dihedral angle of the mesh, fl::EdgeFeatureParameters::meshContext).
  /// Default on (the shipped model's); off with ANGLES_COSINE gives the
  /// paper's 43 features.
  vtkSetMacro(MeshContext, vtkTypeBool);
  vtkGetMacro(MeshContext, vtkTypeBool);
  vtkBooleanMacro(MeshContext, vtkTypeBool);
  ///@}

  ///@{
  /// Add the feature parallel_crease_deg before the mesh context
  /// (fl::EdgeFeatureParameters::parallelCrease): off in every feature set
  /// (docs/features.md, "Parallel crease").
  vtkSetMacro(ParallelCrease, vtkTypeBool);
  vtkGetMacro(ParallelCrease, vtkTypeBool);
  vtkBooleanMacro(ParallelCrease, vtkTypeBool);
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

  std::vector<double> TangentPlaneScales;
  std::vector<double> CurvatureScales;
  int ScaleReference = GYRATION_RADIUS;
  double AcceptanceAngle = 23.0;
  double TangentPlaneMinimumRadiusFactor = 2.0;
  vtkTypeBool RetestRejected = 1;
  int TangentPlaneSampleBudget = 512; // fl::DefaultTangentPlaneSampleBudget
  double CurvatureMinimumRadiusFactor = 3.0;
  vtkTypeBool AbsoluteCurvatures = 0;
  double SaliencyScaleFactor = 0.5;
  int SaliencyCurvature = SALIENCY_MAX_ABSOLUTE;
  int AngleEncoding = ANGLES_DEGREES;
  vtkTypeBool MeshContext = 1;
  vtkTypeBool ParallelCrease = 0;
  vtkTypeBool ScaleFreeCurvature = 1;
  int CurvatureBallArea = BALL_AREA_DISC;
  fl::EdgeFeatureTimings Timings;

private:
  vtkEdgeFeatureVector(const vtkEdgeFeatureVector&) = delete;
  void operator=(const vtkEdgeFeatureVector&) = delete;
};

#endif
