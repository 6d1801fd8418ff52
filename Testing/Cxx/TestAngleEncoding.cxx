// SPDX-License-Identifier: BSD-3-Clause
// The edge-feature variants that are not the paper's (angles in degrees, the
// mesh-context feature mesh_median_dihedral_deg), vtkEdgeFeatureVector's
// defaults and MatchModel. docs/features.md, "Angle encoding and mesh
// context". Their CLI side is in TestCli.cxx.
#include "flEdgeFeatures.h"
#include "flGraphCut.h"
#include "flGraphCutSweep.h"
#include "flMath.h"
#include "flMeshEdges.h"
#include "flParallel.h"
#include "flROC.h"
#include "flSvmModel.h"
#include "flTangentPlaneAngle.h"
#include "flTestMeshes.h"
#include "flTestMeshesTPA.h"
#include "flTestPipelines.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLines.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkGraphCutSweepROC.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

using namespace fl;

namespace
{
using fl::Pi;

/// Oriented as the filters orient it: these tests compare with them.
struct Prepared : test::PreparedMesh
{
  explicit Prepared(TriangleMesh m)
    : PreparedMesh(std::move(m), true)
  {
  }
};

EdgeFeatureParameters variant(AngleEncoding angles, bool meshContext)
{
  EdgeFeatureParameters p;
  p.angles = angles;
  p.meshContext = meshContext;
  return p;
}

/// The Edge Feature Vector's defaults (and the shipped model's): the
/// invariant set.
EdgeFeatureParameters filterDefaults()
{
  return edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
}

/// The invariant set with another encoding or context.
EdgeFeatureParameters invariantVariant(AngleEncoding angles, bool meshContext)
{
  EdgeFeatureParameters p = filterDefaults();
  p.angles = angles;
  p.meshContext = meshContext;
  return p;
}

double acosDeg(double c)
{
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / Pi;
}

/// The median as mesh_median_dihedral_deg defines it: element n / 2 of the
/// sorted dihedral angles of the interior edges (the upper middle for even n).
double sortedMedian(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

std::vector<double> interiorDihedralAngles(const Prepared& p)
{
  const std::vector<double> angles = computeDihedralAngles(p.edges, p.geometry);
  std::vector<double> interior;
  for (std::size_t e = 0; e < angles.size(); ++e)
  {
    if (p.edges.types[e] == InteriorEdge)
    {
      interior.push_back(angles[e]);
    }
  }
  return interior;
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

} // namespace

TEST(AngleEncoding, NamesAndGroupsOfEveryVariant)
{
  // The fl default stays the paper's 43 cosines.
  const EdgeFeatureParameters paper;
  EXPECT_EQ(paper.angles, AngleEncoding::Cosine);
  EXPECT_FALSE(paper.meshContext);
  const std::vector<std::string> cosine = edgeFeatureNames(paper);
  ASSERT_EQ(cosine.size(), 43u);

  const std::vector<std::string> degrees = edgeFeatureNames(variant(AngleEncoding::Degrees, false));
  ASSERT_EQ(degrees.size(), 43u);
  const std::vector<std::string> firstFive = { "dihedral_deg", "opposite_vertex_normals_deg",
    "max_dihedral_at_vertices_deg", "normal_variation_deg", "tpa_04_deg" };
  EXPECT_EQ(std::vector<std::string>(degrees.begin(), degrees.begin() + 5), firstFive);
  const char* const tpa[] = { "tpa_04_deg", "tpa_07_deg", "tpa_10_deg", "tpa_13_deg", "tpa_16_deg",
    "tpa_19_deg", "tpa_22_deg", "tpa_25_deg", "tpa_28_deg" };
  for (int s = 0; s < 9; ++s)
  {
    EXPECT_EQ(degrees[4 + s], tpa[s]);
  }
  // Curvature and saliency keep their names.
  for (std::size_t i = 13; i < 43; ++i)
  {
    EXPECT_EQ(degrees[i], cosine[i]) << i;
  }
  EXPECT_EQ(edgeFeatureGroups(variant(AngleEncoding::Degrees, false)), edgeFeatureGroups(paper));

  // The mesh context comes last, in its own group, with either encoding.
  for (AngleEncoding angles : { AngleEncoding::Cosine, AngleEncoding::Degrees })
  {
    const std::vector<std::string> names = edgeFeatureNames(variant(angles, true));
    ASSERT_EQ(names.size(), 44u);
    EXPECT_EQ(names.back(), "mesh_median_dihedral_deg");
    EXPECT_EQ(std::vector<std::string>(names.begin(), names.end() - 1),
      angles == AngleEncoding::Cosine ? cosine : degrees);
    const std::vector<EdgeFeatureGroup> groups = edgeFeatureGroups(variant(angles, true));
    ASSERT_EQ(groups.size(), 44u);
    EXPECT_EQ(groups.back(), EdgeFeatureGroup::MeshContext);
    EXPECT_EQ(std::count(groups.begin(), groups.end(), EdgeFeatureGroup::MeshContext), 1);
  }
  EXPECT_STREQ(edgeFeatureGroupName(EdgeFeatureGroup::MeshContext), "mesh context");

  // Other scales and references tag the degree names as the cosine ones.
  EdgeFeatureParameters diagonal = variant(AngleEncoding::Degrees, false);
  diagonal.tangentPlane.reference = ScaleReference::Diagonal;
  diagonal.tangentPlane.scales = { 2.5, 10 };
  const std::vector<std::string> d = edgeFeatureNames(diagonal);
  EXPECT_EQ(d[4], "tpa_2p5_diag_deg");
  EXPECT_EQ(d[5], "tpa_10_diag_deg");
  diagonal.angles = AngleEncoding::Cosine;
  EXPECT_EQ(edgeFeatureNames(diagonal)[4], "cos_tpa_2p5_diag");
}

TEST(AngleEncoding, DegreesAreTheAnglesOfTheCosinesOnFandisk)
{
  const Prepared p(test::dataMesh("fandisk.off"));
  const EdgeFeatures cosine = p.features(variant(AngleEncoding::Cosine, false));
  const EdgeFeatures degrees = p.features(variant(AngleEncoding::Degrees, false));
  ASSERT_EQ(cosine.values.size(), degrees.values.size());
  const std::size_t ne = p.edges.size();
  ASSERT_GT(ne, 4000u);

  // Per-vertex quantities of features 3 and 4, computed here: the largest
  // dihedral angle at each vertex, and the normal variation.
  std::vector<double> largest(p.mesh.points.size(), 0.0);
  for (std::size_t e = 0; e < ne; ++e)
  {
    for (int k = 0; k < 2; ++k)
    {
      double& v = largest[p.edges.vertices[e][k]];
      v = std::max(v, degrees.dihedralAngles[e]);
    }
  }
  const std::vector<Vec3> normals = consistentlyOrientedNormals(p.edges, p.geometry);
  const std::vector<double> nv = normalVariation(p.mesh, p.edges, normals, p.geometry.areas,
    areaWeightedVertexNormals(p.mesh, p.edges, normals, p.geometry.areas));

  // acos of a cosine near 1 loses precision (~1e-6 degrees at 0): 1e-5.
  const double tolerance = 1e-5;
  std::size_t meanOfAnglesDiffers = 0;
  for (std::size_t e = 0; e < ne; ++e)
  {
    const std::int32_t a = p.edges.vertices[e][0];
    const std::int32_t b = p.edges.vertices[e][1];
    // 1: dihedral_deg is the DihedralAngle itself.
    ASSERT_EQ(degrees.at(e, 0), degrees.dihedralAngles[e]) << e;
    ASSERT_NEAR(degrees.at(e, 0), acosDeg(cosine.at(e, 0)), tolerance) << e;
    // 2: one angle per edge.
    ASSERT_NEAR(degrees.at(e, 1), acosDeg(cosine.at(e, 1)), tolerance) << e;
    // 3, 4: the mean over the endpoints of the endpoints' angles.
    ASSERT_NEAR(degrees.at(e, 2), 0.5 * (largest[a] + largest[b]), 1e-9) << e;
    ASSERT_NEAR(cosine.at(e, 2),
      0.5 * (std::cos(largest[a] * Pi / 180) + std::cos(largest[b] * Pi / 180)), 1e-12)
      << e;
    ASSERT_NEAR(degrees.at(e, 3), 0.5 * (acosDeg(nv[a]) + acosDeg(nv[b])), tolerance) << e;
    ASSERT_NEAR(cosine.at(e, 3), 0.5 * (nv[a] + nv[b]), 1e-15) << e;
    meanOfAnglesDiffers += std::abs(degrees.at(e, 3) - acosDeg(cosine.at(e, 3))) > 0.01;
    // 5-13: the estimator's angles, and the acos of the cosine features.
    for (std::size_t s = 0; s < 9; ++s)
    {
      ASSERT_EQ(degrees.at(e, 4 + s), degrees.tangentPlaneAngles.at(e, s)) << e;
      ASSERT_NEAR(degrees.at(e, 4 + s), acosDeg(cosine.at(e, 4 + s)), tolerance) << e << " " << s;
    }
    // 14-43: curvatures and saliency do not depend on the encoding.
    for (std::size_t i = 13; i < 43; ++i)
    {
      ASSERT_EQ(degrees.at(e, i), cosine.at(e, i)) << e << " " << i;
    }
  }
  // The mean of the endpoint angles is not the acos of the mean cosine.
  EXPECT_GT(meanOfAnglesDiffers, 100u);
  // fandisk's creases are far from flat in degrees.
  const std::size_t column = 4 + 8; // tpa_28_deg
  EXPECT_GT(*std::max_element(degrees.values.begin() + column, degrees.values.end()), 60.0);
}

TEST(MeshContext, MedianOfTheInteriorDihedralAnglesOnEveryEdge)
{
  // A noisy open mesh: its 180-degree borders must not enter the median,
  // and its angles are all different, so that the rank matters.
  const Prepared open(test::withNoise(test::creasedPlane(24, 40.0), 0.5, 3));
  const std::vector<double> interior = interiorDihedralAngles(open);
  const double median = sortedMedian(interior);
  std::size_t borders = 0;
  std::vector<double> all = computeDihedralAngles(open.edges, open.geometry);
  for (std::size_t e = 0; e < open.edges.size(); ++e)
  {
    borders += open.edges.types[e] == BorderEdge;
  }
  ASSERT_GT(borders, 50u);
  ASSERT_NE(sortedMedian(all), median); // what including the borders would give
  for (AngleEncoding angles : { AngleEncoding::Degrees, AngleEncoding::Cosine })
  {
    const EdgeFeatures f = open.features(variant(angles, true));
    ASSERT_EQ(f.numberOfFeatures, 44u);
    for (std::size_t e = 0; e < open.edges.size(); ++e)
    {
      ASSERT_EQ(f.at(e, 43), median) << e;
    }
    // Appending it changes none of the other 43.
    const EdgeFeatures without = open.features(variant(angles, false));
    for (std::size_t e = 0; e < open.edges.size(); ++e)
    {
      for (std::size_t i = 0; i < 43; ++i)
      {
        ASSERT_EQ(f.at(e, i), without.at(e, i)) << e << " " << i;
      }
    }
  }
  EXPECT_GT(median, 0.5);
  EXPECT_LT(median, 60.0);

  // fandisk (closed), against the sorted angles, with the invariant set's
  // context made mesh-wide again (its default is local: TestEdgeFeatures).
  EdgeFeatureParameters meshWide = filterDefaults();
  meshWide.localContext = false;
  const Prepared fandisk(test::dataMesh("fandisk.off"));
  const EdgeFeatures f = fandisk.features(meshWide);
  const std::size_t last = f.numberOfFeatures - 1;
  EXPECT_EQ(f.names[last], "mesh_median_dihedral_deg");
  EXPECT_EQ(f.at(0, last), sortedMedian(interiorDihedralAngles(fandisk)));
  EXPECT_EQ(f.at(fandisk.edges.size() - 1, last), f.at(0, last));

  // A clean box: its faces are flat, so the median is 0; noise raises it.
  const Prepared box(test::box(8));
  const double clean = box.features(meshWide).at(0, last);
  EXPECT_LT(clean, 1e-6);
  const Prepared noisy(test::withNoise(test::box(8), 0.5, 5));
  const EdgeFeatures n = noisy.features(meshWide);
  EXPECT_EQ(n.at(0, last), sortedMedian(interiorDihedralAngles(noisy)));
  EXPECT_GT(n.at(0, last), 1.0);
}

TEST(AngleEncoding, OneAndTwoThreadsGiveTheSameNumbers)
{
  const Prepared p(test::withNoise(test::creasedPlane(30, 45.0), 0.5, 5));
  initializeParallel(1);
  const EdgeFeatures one = p.features(filterDefaults());
  initializeParallel(test::parallelThreads());
  const EdgeFeatures two = p.features(filterDefaults());
  ASSERT_EQ(one.numberOfFeatures, 44u);
  ASSERT_EQ(one.values.size(), two.values.size());
  std::size_t differences = 0;
  for (std::size_t i = 0; i < one.values.size(); ++i)
  {
    differences += one.values[i] != two.values[i];
  }
  EXPECT_EQ(differences, 0u);
}

TEST(EdgeFeatureVector, DefaultsAreDegreesAndTheMeshContext)
{
  const TriangleMesh mesh = test::withNoise(test::creasedPlane(16, 30.0), 0.5, 2);
  vtkNew<vtkEdgeFeatureVector> filter;
  EXPECT_EQ(filter->GetAngleEncoding(), vtkEdgeFeatureVector::ANGLES_DEGREES);
  EXPECT_EQ(filter->GetMeshContext(), 1);
  filter->SetInputData(test::toPolyData(mesh));
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  const Prepared p(mesh);
  for (int pass = 0; pass < 2; ++pass)
  {
    const EdgeFeatureParameters expected =
      pass == 0 ? filterDefaults() : invariantVariant(AngleEncoding::Cosine, false);
    vtkPolyData* out = filter->GetOutput();
    std::vector<double> values;
    std::vector<std::string> names;
    int version = 0;
    std::string error;
    ASSERT_TRUE(vtkSVMEdgeClassifier::ReadEdgeFeatures(out, values, names, version, error))
      << error;
    EXPECT_EQ(names, edgeFeatureNames(expected));
    EXPECT_EQ(values, p.features(expected).values);
    auto* encoding = vtkStringArray::SafeDownCast(
      out->GetFieldData()->GetAbstractArray("EdgeFeaturesAngleEncoding"));
    ASSERT_NE(encoding, nullptr);
    EXPECT_EQ(encoding->GetValue(0), pass == 0 ? "degrees" : "cosine");
    vtkDataArray* context = out->GetFieldData()->GetArray("EdgeFeaturesMeshContext");
    ASSERT_NE(context, nullptr);
    EXPECT_EQ(context->GetComponent(0, 0), pass == 0 ? 1.0 : 0.0);
    // The paper's 43 features on the second pass.
    filter->SetAngleEncoding(vtkEdgeFeatureVector::ANGLES_COSINE);
    filter->MeshContextOff();
    ASSERT_EQ(test::updateAndCaptureError(filter), "");
  }
}

TEST(MatchModel, PicksTheFeaturesAModelWasTrainedOn)
{
  struct Case
  {
    std::string model;
    int encoding;
    int context;
  };
  const std::vector<Case> cases = { { test::degreesModel(), vtkEdgeFeatureVector::ANGLES_DEGREES,
                                      1 },
    { test::cosineModel(), vtkEdgeFeatureVector::ANGLES_COSINE, 0 },
    { test::trainedModel("cosine-context", "--angles cosine"), vtkEdgeFeatureVector::ANGLES_COSINE,
      1 },
    { test::trainedModel("degrees-alone", "--no-mesh-context"),
      vtkEdgeFeatureVector::ANGLES_DEGREES, 0 } };
  vtkSmartPointer<vtkPolyData> roof = test::toPolyData(test::dataMesh("roof_box.off"));
  for (const Case& c : cases)
  {
    SvmModel model;
    std::string error;
    ASSERT_TRUE(SvmModel::load(c.model, model, error)) << error;
    EXPECT_EQ(model.featureNames(),
      edgeFeatureNames(
        variant(c.encoding == vtkEdgeFeatureVector::ANGLES_DEGREES ? AngleEncoding::Degrees
                                                                   : AngleEncoding::Cosine,
          c.context != 0)))
      << c.model;
    // From the other settings, MatchModel comes to the model's.
    vtkNew<vtkEdgeFeatureVector> features;
    features->SetAngleEncoding(1 - c.encoding);
    features->SetMeshContext(1 - c.context);
    ASSERT_TRUE(features->MatchModel(c.model.c_str())) << c.model;
    EXPECT_EQ(features->GetAngleEncoding(), c.encoding) << c.model;
    EXPECT_EQ(features->GetMeshContext(), c.context) << c.model;
    // ... and the classifier accepts the features.
    features->SetInputData(roof);
    vtkNew<vtkSVMEdgeClassifier> classifier;
    classifier->SetModelFileName(c.model.c_str());
    classifier->SetInputConnection(features->GetOutputPort());
    EXPECT_EQ(test::updateAndCaptureError(classifier), "") << c.model;
    // Without it, the defaults (the invariant set) fit none of these models.
    vtkNew<vtkEdgeFeatureVector> plain;
    plain->SetInputData(roof);
    classifier->SetInputConnection(plain->GetOutputPort());
    const std::string plainError = test::updateAndCaptureError(classifier);
    EXPECT_NE(plainError.find("does not fit the input's features"), std::string::npos)
      << c.model << ": " << plainError;
  }

  // The shipped model (nullptr or ""): the variant its names say.
  std::string path, error;
  ASSERT_TRUE(findDefaultSvmModel(path, error)) << error;
  SvmModel shipped;
  ASSERT_TRUE(SvmModel::load(path, shipped, error)) << error;
  for (const char* name : { static_cast<const char*>(nullptr), "" })
  {
    vtkNew<vtkEdgeFeatureVector> features;
    ASSERT_TRUE(features->MatchModel(name));
    EdgeFeatureParameters matched;
    ASSERT_TRUE(features->GetParameters(matched, error)) << error;
    EXPECT_EQ(shipped.featureNames(), edgeFeatureNames(matched));
  }
}

TEST(MatchModel, FalseAndNothingChangedForModelsItCannotMatch)
{
  const std::string text = test::fileText(test::cosineModel());
  ASSERT_NE(text.find(" cos_dihedral\n"), std::string::npos);
  const std::string corrupt = test::tempFile("angle-encoding-corrupt.model");
  writeText(corrupt, text.substr(0, text.size() / 2));
  // A valid model of other features: one name changed.
  const std::string other = test::tempFile("angle-encoding-other.model");
  std::string renamed = text;
  renamed.replace(renamed.find(" cos_dihedral\n"), 14, " my_dihedral\n");
  writeText(other, renamed);
  SvmModel model;
  std::string error;
  ASSERT_TRUE(SvmModel::load(other, model, error)) << error;
  for (const std::string& path : { corrupt, other, test::tempFile("angle-encoding-none.model") })
  {
    vtkNew<vtkEdgeFeatureVector> features;
    features->SetAngleEncoding(vtkEdgeFeatureVector::ANGLES_COSINE);
    features->SetMeshContext(1);
    EXPECT_FALSE(features->MatchModel(path.c_str())) << path;
    EXPECT_EQ(features->GetAngleEncoding(), vtkEdgeFeatureVector::ANGLES_COSINE) << path;
    EXPECT_EQ(features->GetMeshContext(), 1) << path;
  }
}
