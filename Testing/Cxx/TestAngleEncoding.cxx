// SPDX-License-Identifier: BSD-3-Clause
// The edge-feature variants that are not the paper's (angles in degrees, the
// mesh-context feature mesh_median_dihedral_deg), vtkEdgeFeatureVector's
// defaults and MatchModel, `train --angles`, and the extended bias sweep of
// the Graph Cut ROC (fl::biasesBeyond, vtkGraphCutSweepROC::ExtendBiasSweep,
// `evaluate --sweep`). docs/features.md, "Angle encoding and mesh context";
// docs/evaluation.md, "Extended bias sweep".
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

/// A model trained by `featurelines train` on Data/roof_box with a one-point
/// grid (a fraction of a second) and the given feature options; its file
/// belongs to the running test (CTest runs the tests in parallel processes).
std::string trainedModel(const std::string& name, const std::string& options)
{
  const std::string path =
    test::tempFile("angle-encoding-" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "-" + name + ".model");
  std::remove(path.c_str());
  std::string output;
  EXPECT_EQ(
    test::runCli("train --out " + path + " " + test::dataFile("roof_box.off") +
                   " --folds 2 --log2c 1:1:1 --log2g -3:-3:1 --threads 2 --features degrees " +
                   options,
      output),
    0)
    << output;
  return path;
}

const std::string& degreesModel()
{
  static const std::string path = trainedModel("degrees", "");
  return path;
}

const std::string& cosineModel()
{
  static const std::string path = trainedModel("cosine", "--angles cosine --no-mesh-context");
  return path;
}

/// The value printed after a label at the start of a line of CLI output.
double printedValue(const std::string& output, const std::string& label)
{
  const std::size_t at = output.find("\n" + label);
  if (at == std::string::npos)
  {
    return NAN;
  }
  return std::strtod(output.c_str() + at + 1 + label.size(), nullptr);
}

std::size_t lineCount(const std::string& text)
{
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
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

  // fandisk (closed), against the sorted angles.
  const Prepared fandisk(test::dataMesh("fandisk.off"));
  const EdgeFeatures f = fandisk.features(filterDefaults());
  const std::size_t last = f.numberOfFeatures - 1;
  EXPECT_EQ(f.names[last], "mesh_median_dihedral_deg");
  EXPECT_EQ(f.at(0, last), sortedMedian(interiorDihedralAngles(fandisk)));
  EXPECT_EQ(f.at(fandisk.edges.size() - 1, last), f.at(0, last));

  // A clean box: its faces are flat, so the median is 0; noise raises it.
  const Prepared box(test::box(8));
  const double clean = box.features(filterDefaults()).at(0, last);
  EXPECT_LT(clean, 1e-6);
  const Prepared noisy(test::withNoise(test::box(8), 0.5, 5));
  const EdgeFeatures n = noisy.features(filterDefaults());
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
  const std::vector<Case> cases = { { degreesModel(), vtkEdgeFeatureVector::ANGLES_DEGREES, 1 },
    { cosineModel(), vtkEdgeFeatureVector::ANGLES_COSINE, 0 },
    { trainedModel("cosine-context", "--angles cosine"), vtkEdgeFeatureVector::ANGLES_COSINE, 1 },
    { trainedModel("degrees-alone", "--no-mesh-context"), vtkEdgeFeatureVector::ANGLES_DEGREES,
      0 } };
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
  const std::string text = test::fileText(cosineModel());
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

TEST(MatchModel, FeatureLinesAndTheCliUseTheModelsFeatures)
{
  // vtkFeatureLines (SVM and SVM+G) with a cosine 43-feature model and with
  // a degrees 44-feature one; the same d(e) as the explicit chain.
  vtkSmartPointer<vtkPolyData> roof = test::toPolyData(test::dataMesh("roof_box.off"));
  for (const std::string& model : { cosineModel(), degreesModel() })
  {
    vtkNew<vtkFeatureLines> lines;
    lines->SetInputData(roof);
    lines->SetMethod(vtkFeatureLines::SVM);
    lines->SetOutputMode(vtkFeatureLines::ALL_EDGES);
    lines->SetModelFileName(model.c_str());
    ASSERT_EQ(test::updateAndCaptureError(lines), "") << model;
    std::vector<double> d;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(lines->GetOutput(), "SVMDecision", d));
    vtkNew<vtkEdgeFeatureVector> features;
    const bool cosine = model == cosineModel();
    features->SetFeatureSet(vtkEdgeFeatureVector::FEATURES_DEGREES);
    features->SetAngleEncoding(
      cosine ? vtkEdgeFeatureVector::ANGLES_COSINE : vtkEdgeFeatureVector::ANGLES_DEGREES);
    features->SetMeshContext(!cosine);
    features->SetInputData(roof);
    vtkNew<vtkSVMEdgeClassifier> classifier;
    classifier->SetModelFileName(model.c_str());
    classifier->SetInputConnection(features->GetOutputPort());
    ASSERT_EQ(test::updateAndCaptureError(classifier), "");
    std::vector<double> expected;
    ASSERT_TRUE(
      vtkEdgeLinesAlgorithm::GetEdgeArray(classifier->GetOutput(), "SVMDecision", expected));
    EXPECT_EQ(d, expected) << model;
    lines->SetMethod(vtkFeatureLines::SVM_GRAPHCUT);
    EXPECT_EQ(test::updateAndCaptureError(lines), "") << model;
  }

  // featurelines detect --method svm with either model.
  std::string output;
  for (const std::string& model : { cosineModel(), degreesModel() })
  {
    const std::string out = test::tempFile("angle-encoding-detect.vtp");
    std::remove(out.c_str());
    ASSERT_EQ(test::runCli("detect " + test::dataFile("bracket.off") + " -o " + out +
                             " --method svm --all-edges --model " + model,
                output),
      0)
      << output;
    std::string error;
    vtkSmartPointer<vtkPolyData> written = vtkFeatureLinesIO::ReadMesh(out, error);
    ASSERT_TRUE(written) << error;
    std::vector<double> d;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "SVMDecision", d));
    EXPECT_EQ(d.size(), 12648u);
  }

  // train --angles: only cosine and degrees, one line of error otherwise.
  EXPECT_EQ(test::runCli("train --out " + test::tempFile("angle-encoding-bogus.model") + " " +
                           test::dataFile("roof_box.off") + " --angles bogus",
              output),
    1);
  EXPECT_EQ(output, "featurelines: error: --angles must be 'cosine' or 'degrees', got 'bogus'\n");
}

TEST(BiasesBeyond, HandMadeDecisionVectors)
{
  // The paper's range [-2, 1] labels (through the data term's sign of
  // d + bias) the edges with d in (-1, 2]; beyond: d <= -1 and d > 2.
  const std::vector<double> d = { 0.5, -5, 3, -1.5, 2, -4, 1, -1, 2.5, -3, 0, -2 };
  // 6 below (-1, -1.5, -2, -3, -4, -5 from the nearest to the range), 2 above
  // (2.5, 3): of 4 values, 4 * 2 / 8 = 1 above (the nearest, 2.5) and 3 below
  // at the geometric ranks 0, round(6^0.5) - 1 = 1 and 5.
  EXPECT_EQ(biasesBeyond(d, -2.0, 1.0, 4),
    (std::vector<double>{ -2.5 + 1e-9, 1.0 + 1e-9, 1.5 + 1e-9, 5.0 + 1e-9 }));
  // Of 8: 8 * 2 / 8 = 2 above, 6 below: every value beyond the range.
  EXPECT_EQ(
    biasesBeyond(d, -2.0, 1.0, 8), (std::vector<double>{ -3.0 + 1e-9, -2.5 + 1e-9, 1.0 + 1e-9,
                                     1.5 + 1e-9, 2.0 + 1e-9, 3.0 + 1e-9, 4.0 + 1e-9, 5.0 + 1e-9 }));
  // More than there are values: each value once.
  EXPECT_EQ(biasesBeyond(d, -2.0, 1.0, 50), biasesBeyond(d, -2.0, 1.0, 8));

  // Empty cases.
  EXPECT_TRUE(biasesBeyond({}, -2.0, 1.0, 10).empty());
  EXPECT_TRUE(biasesBeyond(d, -2.0, 1.0, 0).empty());
  EXPECT_TRUE(biasesBeyond({ -0.99, 0.0, 1.5, 2.0 }, -2.0, 1.0, 10).empty());
  // One side only: every value goes to it; repeated decisions give one bias.
  EXPECT_EQ(biasesBeyond({ -3, 0, -1.5, -2 }, -2.0, 1.0, 5),
    (std::vector<double>{ 1.5 + 1e-9, 2.0 + 1e-9, 3.0 + 1e-9 }));
  EXPECT_EQ(
    biasesBeyond({ 4, 0, 2.5 }, -2.0, 1.0, 3), (std::vector<double>{ -4.0 + 1e-9, -2.5 + 1e-9 }));
  EXPECT_EQ(biasesBeyond({ -3, -3, -3, 0 }, -2.0, 1.0, 3), (std::vector<double>{ 3.0 + 1e-9 }));
  // One value and both sides: below comes first, its value nearest the range.
  EXPECT_EQ(biasesBeyond(d, -2.0, 1.0, 1), (std::vector<double>{ 1.0 + 1e-9 }));

  // Counts on a large vector, whatever its order: 300 below, 100 above,
  // 100 values shared 75 / 25, sorted, both ends of each side included.
  std::vector<double> many;
  for (int k = 0; k < 300; ++k)
  {
    many.push_back(-1.0 - 0.01 * k);
  }
  for (int k = 0; k < 100; ++k)
  {
    many.push_back(2.01 + 0.01 * k);
  }
  for (int k = 0; k < 500; ++k)
  {
    many.push_back(-0.9 + 0.0058 * k); // inside (-1, 2]
  }
  std::mt19937 random(3);
  std::shuffle(many.begin(), many.end(), random);
  const std::vector<double> b = biasesBeyond(many, -2.0, 1.0, 100);
  ASSERT_EQ(b.size(), 100u);
  EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
  EXPECT_EQ(std::adjacent_find(b.begin(), b.end()), b.end());
  EXPECT_EQ(std::count_if(b.begin(), b.end(), [](double v) { return v < -2.0; }), 25);
  EXPECT_EQ(std::count_if(b.begin(), b.end(), [](double v) { return v > 1.0; }), 75);
  EXPECT_EQ(b.front(), -(2.01 + 0.01 * 99) + 1e-9);
  EXPECT_EQ(b.back(), -(-1.0 - 0.01 * 299) + 1e-9);
  // Geometric ranks: the 10 decision values nearest -1 each get a bias (the
  // low-FPR end of the curve), the far end is sparse.
  for (int k = 0; k < 10; ++k)
  {
    EXPECT_NE(std::find_if(b.begin(), b.end(),
                [k](double v) { return std::abs(v - (1.0 + 0.01 * k + 1e-9)) < 1e-12; }),
      b.end())
      << k;
  }
  EXPECT_LT(std::count_if(b.begin(), b.end(), [](double v) { return v > 3.0; }), 20);
  for (double v : b)
  {
    // Each one is -d + 1e-9 for a decision value of the input.
    EXPECT_NE(std::find_if(many.begin(), many.end(),
                [v](double x) { return std::abs(-x + 1e-9 - v) < 1e-12; }),
      many.end())
      << v;
  }
}

namespace
{
/// Highest TPR of the curve's operating points (not the (1, 1) end).
double highestTpr(vtkTable* table)
{
  const std::vector<double> tpr = test::tableColumn(table, "TPR"),
                            threshold = test::tableColumn(table, "Threshold");
  double best = 0.0;
  for (std::size_t i = 0; i < tpr.size(); ++i)
  {
    if (std::isfinite(threshold[i]))
    {
      best = std::max(best, tpr[i]);
    }
  }
  return best;
}
} // namespace

TEST(GraphCutSweepROC, ExtendedBiasSweepReachesTheEdgesBelowMinusOne)
{
  // Data/fandisk with an SVM decision made from the dihedral angle,
  // d = (angle - 60) / 10: its creases below 50 degrees have d < -1, out of
  // reach of the paper's biases in [-2, 1].
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh =
    vtkFeatureLinesIO::ReadMesh(test::dataFile("fandisk.off"), error);
  ASSERT_TRUE(mesh) << error;
  vtkSmartPointer<vtkPolyData> edges = test::dihedralDecisionLines(mesh, 60.0, 10.0);
  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  labeler->SetDataTermToSVM();
  labeler->SetInputData(edges);
  ASSERT_EQ(test::updateAndCaptureError(labeler), "");
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputConnection(labeler->GetOutputPort());
  truth->SetFileName(test::dataFile("fandisk.edges").c_str());
  ASSERT_EQ(test::updateAndCaptureError(truth), "");
  vtkPolyData* labelled = truth->GetOutput();

  const int values = 40;
  vtkSmartPointer<vtkTable> paper = test::sweepROC(labelled, values, false);
  vtkSmartPointer<vtkTable> extended = test::sweepROC(labelled, values, true);
  EXPECT_EQ(paper->GetFieldData()->GetArray("PaperAUC"), nullptr);
  EXPECT_EQ(paper->GetFieldData()->GetArray("ExtendedSweep"), nullptr);
  EXPECT_EQ(test::tableField(extended, "ExtendedSweep"), 1.0);

  // The added biases are fl::biasesBeyond's for this decision vector.
  std::vector<double> input;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(labelled, "SVMDecision", input));
  const std::vector<double> more = biasesBeyond(input, -2.0, 1.0, values / 2);
  ASSERT_GT(more.size(), 4u);
  EXPECT_EQ(test::tableField(extended, "SweepValues"), static_cast<double>(values + more.size()));
  EXPECT_EQ(test::tableField(extended, "SweepFirst"), std::min(-2.0, more.front()));
  EXPECT_EQ(test::tableField(extended, "SweepLast"), std::max(1.0, more.back()));
  EXPECT_GT(test::tableField(extended, "SweepLast"), 1.0);

  // The paper's points alone give the AUCs of the sweep without extension.
  EXPECT_NEAR(test::tableField(extended, "PaperAUC"), test::tableField(paper, "AUC"), 1e-12);
  EXPECT_NEAR(
    test::tableField(extended, "PaperPartialAUC"), test::tableField(paper, "PartialAUC"), 1e-12);
  // And they are points of the extended curve.
  const std::vector<double> pf = test::tableColumn(paper, "FPR"),
                            pt = test::tableColumn(paper, "TPR"),
                            ef = test::tableColumn(extended, "FPR"),
                            et = test::tableColumn(extended, "TPR"),
                            eb = test::tableColumn(extended, "Threshold");
  for (std::size_t i = 0; i < pf.size(); ++i)
  {
    bool found = false;
    for (std::size_t j = 0; j < ef.size() && !found; ++j)
    {
      found = ef[j] == pf[i] && et[j] == pt[i];
    }
    EXPECT_TRUE(found) << "paper point " << i << " (" << pf[i] << ", " << pt[i] << ")";
  }

  // The paper's curve stops short; the extended one reaches far higher.
  const double paperTop = highestTpr(paper), extendedTop = highestTpr(extended);
  EXPECT_LT(paperTop, 0.95);
  EXPECT_GT(extendedTop, paperTop + 0.03);
  EXPECT_GT(extendedTop, 0.98);
  std::printf("highest TPR: paper %.4f, extended %.4f; AUC paper %.6f, extended %.6f\n", paperTop,
    extendedTop, test::tableField(paper, "AUC"), test::tableField(extended, "AUC"));

  // An added point is the graph cut solved afresh at its bias.
  std::vector<double> truthValues;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(labelled, "GroundTruth", truthValues));
  const std::vector<std::uint8_t> t(truthValues.begin(), truthValues.end());
  for (double bias : { more.back(), more[more.size() / 2] })
  {
    vtkNew<vtkGraphCutEdgeLabeler> solve;
    solve->SetDataTermToSVM();
    solve->SetBias(bias);
    solve->SetInputData(edges);
    ASSERT_EQ(test::updateAndCaptureError(solve), "");
    std::vector<double> labels;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(solve->GetOutput(), "FeatureEdge", labels));
    const BinaryScores s = scoreLabels(std::vector<std::uint8_t>(labels.begin(), labels.end()), t);
    const double fpr = static_cast<double>(s.falsePositives) / (s.falsePositives + s.trueNegatives);
    const double tpr = static_cast<double>(s.truePositives) / (s.truePositives + s.falseNegatives);
    bool found = false;
    for (std::size_t j = 0; j < ef.size() && !found; ++j)
    {
      found = ef[j] == fpr && et[j] == tpr;
    }
    EXPECT_TRUE(found) << "bias " << bias << ": (" << fpr << ", " << tpr << ")";
  }

  // No effect on the dihedral term.
  vtkNew<vtkGraphCutEdgeLabeler> dihedral;
  dihedral->SetDataTermToDihedral();
  dihedral->SetInputData(mesh);
  vtkNew<vtkEdgeGroundTruth> dihedralTruth;
  dihedralTruth->SetInputConnection(dihedral->GetOutputPort());
  dihedralTruth->SetFileName(test::dataFile("fandisk.edges").c_str());
  ASSERT_EQ(test::updateAndCaptureError(dihedralTruth), "");
  vtkSmartPointer<vtkTable> dp = test::sweepROC(dihedralTruth->GetOutput(), 12, false);
  vtkSmartPointer<vtkTable> de = test::sweepROC(dihedralTruth->GetOutput(), 12, true);
  EXPECT_EQ(de->GetFieldData()->GetArray("PaperAUC"), nullptr);
  EXPECT_EQ(test::tableField(de, "SweepValues"), 12.0);
  EXPECT_EQ(test::tableField(de, "AUC"), test::tableField(dp, "AUC"));
}

TEST(EvaluateCli, ExtendedSweepPrintsThePaperAuc)
{
  const std::string base =
    "evaluate " + test::dataFile("bracket.off") + " --truth " + test::dataFile("bracket.edges") +
    " --method svm-graphcut --sweep-values 40 --threads 2 --model " + degreesModel();
  std::string paper, extended, output;
  ASSERT_EQ(test::runCli(base, paper), 0) << paper;
  ASSERT_EQ(test::runCli(base + " --sweep paper", output), 0) << output;
  EXPECT_EQ(printedValue(output, "AUC "), printedValue(paper, "AUC "));
  EXPECT_EQ(paper.find("paper AUC"), std::string::npos) << paper;
  ASSERT_EQ(test::runCli(base + " --sweep extended", extended), 0) << extended;
  // The paper-range lines, equal to the paper sweep's AUCs as printed.
  ASSERT_NE(extended.find("\npaper AUC       "), std::string::npos) << extended;
  ASSERT_NE(extended.find("\npaper AUC[0,0.01] "), std::string::npos) << extended;
  EXPECT_EQ(printedValue(extended, "paper AUC       "), printedValue(paper, "AUC "));
  EXPECT_EQ(printedValue(extended, "paper AUC[0,0.01] "), printedValue(paper, "AUC[0,0.01]"));
  EXPECT_GT(printedValue(paper, "AUC "), 0.9);
  // More values than the 40 of the paper's range.
  const std::size_t at = extended.find(" values, graph cut");
  ASSERT_NE(at, std::string::npos);
  const std::size_t start = extended.rfind(' ', at - 1);
  EXPECT_GT(std::stoi(extended.substr(start + 1, at - start - 1)), 40) << extended;

  // A bad --sweep: exit 1, one line.
  EXPECT_EQ(test::runCli(base + " --sweep bogus", output), 1);
  EXPECT_EQ(output, "featurelines: error: --sweep must be 'paper' or 'extended', got 'bogus'\n");
  EXPECT_EQ(lineCount(output), 1u);
}
