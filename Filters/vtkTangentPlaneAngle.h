// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTangentPlaneAngle
 * @brief   The paper's robust angle between the two tangent planes of every edge.
 *
 * Input: a triangle mesh (edge lines are refused: the estimator needs the
 * triangles). Output: edge lines (docs/edge-lines-schema.md) with a cell
 * array `TangentPlaneAngle` of one component per scale, in degrees (180 on
 * border and non-manifold edges). Component s is named after scale s:
 * "4%" for the bounding-box references, "4x" for multiples of the mean edge
 * length (fl::scaleLabel). The field data records the parameters:
 * TangentPlaneAngleScales, TangentPlaneAngleRadii (nominal radii in mesh
 * units, before the per-edge minimum), TangentPlaneAngleScaleReference
 * ("smallest", "diagonal", "mean-edge"), TangentPlaneAngleReferenceLength,
 * TangentPlaneAngleAcceptanceAngle, TangentPlaneAngleMinimumRadiusFactor
 * and TangentPlaneAngleRetestRejected.
 *
 * The method (fl::estimateTangentPlaneAngles) and its choices are described
 * in docs/tangent-plane-angle.md.
 */
#ifndef vtkTangentPlaneAngle_h
#define vtkTangentPlaneAngle_h

#include "vtkEdgeLinesAlgorithm.h"

#include <cstdint>
#include <vector>

class FEATURELINESFILTERS_EXPORT vtkTangentPlaneAngle : public vtkEdgeLinesAlgorithm
{
public:
  static vtkTangentPlaneAngle* New();
  vtkTypeMacro(vtkTangentPlaneAngle, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of ScaleReference.
  enum
  {
    SMALLEST_SIDE = 0,
    DIAGONAL = 1,
    MEAN_EDGE_LENGTH = 2,
    GYRATION_RADIUS = 3
  };

  ///@{
  /// Scales, strictly increasing: % of the reference length, or multiples of
  /// the mean edge length. Default the paper's 4, 7, ..., 28 (%). ParaView
  /// drives them with RemoveAllScales + AddScale.
  void AddScale(double scale);
  void RemoveAllScales();
  void SetNumberOfScales(int n);
  int GetNumberOfScales() const { return static_cast<int>(this->Parameters.scales.size()); }
  void SetScale(int i, double scale);
  double GetScale(int i) const;
  void SetScales(const std::vector<double>& scales);
  const std::vector<double>& GetScales() const { return this->Parameters.scales; }
  ///@}

  ///@{
  /// What the scales are relative to: the smallest bounding-box side
  /// (default, as in the paper), the bounding-box diagonal, or the mean edge
  /// length. Checked when the filter runs.
  void SetScaleReference(int reference);
  int GetScaleReference() const { return static_cast<int>(this->Parameters.reference); }
  void SetScaleReferenceToSmallestSide() { this->SetScaleReference(SMALLEST_SIDE); }
  void SetScaleReferenceToDiagonal() { this->SetScaleReference(DIAGONAL); }
  void SetScaleReferenceToMeanEdgeLength() { this->SetScaleReference(MEAN_EDGE_LENGTH); }
  void SetScaleReferenceToGyrationRadius() { this->SetScaleReference(GYRATION_RADIUS); }
  ///@}

  ///@{
  /// A triangle joins a region when its normal is within this angle
  /// (degrees, in (0, 180)) of the region's normal. Default 23, the paper's.
  void SetAcceptanceAngle(double angle);
  double GetAcceptanceAngle() const { return this->Parameters.acceptanceAngle; }
  ///@}

  ///@{
  /// The radius at an edge is at least this factor times the shortest edge
  /// of its two triangles (0: no minimum). Default 2.
  void SetMinimumRadiusFactor(double factor);
  double GetMinimumRadiusFactor() const { return this->Parameters.minimumRadiusFactor; }
  ///@}

  ///@{
  /// Test rejected triangles once more against the final region normal.
  /// Default on, as in the paper.
  void SetRetestRejected(vtkTypeBool retest);
  vtkTypeBool GetRetestRejected() const { return this->Parameters.retestRejected ? 1 : 0; }
  void RetestRejectedOn() { this->SetRetestRejected(1); }
  void RetestRejectedOff() { this->SetRetestRejected(0); }
  ///@}

  /// The estimator's parameters these settings stand for (the scale
  /// reference unchecked: RequestData checks it).
  const fl::TangentPlaneAngleParameters& GetParameters() const { return this->Parameters; }

  /// Candidate triangles tested in the last run (for benchmarks).
  std::uint64_t GetCandidatesVisited() const { return this->CandidatesVisited; }

  /// Writes the TangentPlaneAngle* field data of an output (scales, radii,
  /// scale reference, referenceLength in the input's unit, acceptance angle,
  /// minimum radius factor, re-test; and the sample budget when
  /// withSampleBudget): the one writer of this block, also used by
  /// vtkEdgeFeatureVector so that its output can stand in for this one's.
  static void WriteParameters(vtkPolyData* output,
    const fl::TangentPlaneAngleParameters& parameters, double referenceLength,
    bool withSampleBudget);

protected:
  vtkTangentPlaneAngle() = default;
  ~vtkTangentPlaneAngle() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The one home of every setting: the setters write its fields, and the
  /// defaults are fl's (the paper's).
  fl::TangentPlaneAngleParameters Parameters;
  std::uint64_t CandidatesVisited = 0;

private:
  vtkTangentPlaneAngle(const vtkTangentPlaneAngle&) = delete;
  void operator=(const vtkTangentPlaneAngle&) = delete;
};

#endif
