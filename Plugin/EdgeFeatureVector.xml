<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="EdgeFeatureVector" class="vtkEdgeFeatureVector"
      label="Edge Feature Vector">
      <Documentation
        short_help="The paper's edge features (as angles, plus the mesh context by default), for the SVM edge classifier."
        long_help="Computes the feature vector of every mesh edge (paper section 4): dihedral angle, angle of the opposite vertex normals, maximum dihedral angle at the endpoints, normal variation, the tangent-plane angle at 9 scales (as angles in degrees, or as the paper's cosines), 5 normal-cycle curvature measures, the saliency at 5 ball radii, and by default the mesh's median dihedral angle.">
        Writes the edge lines of the input mesh with EdgeFeatures (named components in the
        fixed order of the feature definition, raw values: the scaling belongs to the SVM
        model), TangentPlaneAngle (degrees, one component per scale) and DihedralAngle. By
        default (the shipped model's) the 13 angle features are angles in degrees (180 on
        borders) and a 44th feature, mesh_median_dihedral_deg, is appended; Angle Encoding
        Cosine with Mesh Context off gives the paper's 43 features (cos = -1 on borders).
        Field data EdgeFeaturesVersion records the version of the definitions, and
        EdgeFeaturesAngleEncoding and EdgeFeaturesMeshContext the variant; the SVM stages
        check the names. Definitions and choices: docs/features.md.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh (polygons are triangulated).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TangentPlaneScales" label="Tangent Plane Scales"
        command="AddTangentPlaneScale" clean_command="RemoveAllTangentPlaneScales"
        repeat_command="1" number_of_elements_per_command="1" use_index="0"
        number_of_elements="9" default_values="2 4 6 8 10 12 14 16 18">
        <Documentation>Sphere radii of the tangent-plane angle, strictly increasing, in %
          of the scale reference (multiples of the mean edge length for that
          reference). Default (the shipped model's): 2, 4, ..., 18 % of the radius of
          gyration. The paper's: 4, 7, ..., 28 % of the smallest side.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureScales" label="Curvature Scales"
        command="AddCurvatureScale" clean_command="RemoveAllCurvatureScales"
        repeat_command="1" number_of_elements_per_command="1" use_index="0"
        number_of_elements="5" default_values="1 3 6 9 12">
        <Documentation>Ball radii of the curvature and saliency features, same units.
          Default: 1, 3, 6, 9, 12. The paper's: 1, 5, 9, 13, 17.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScaleReference" label="Scale Reference" command="SetScaleReference"
        number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Radius of gyration"/>
          <Entry value="0" text="Smallest bounding-box side"/>
          <Entry value="1" text="Bounding-box diagonal"/>
          <Entry value="2" text="Mean edge length"/>
        </EnumerationDomain>
        <Documentation>What the scales are relative to. The default, the radius of
          gyration of the surface, does not change when the mesh is rotated or
          re-tessellated and does not collapse on thin parts. The paper's is the smallest
          bounding-box side, which collapses on thin parts and changes with the
          rotation.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AcceptanceAngle" label="Acceptance Angle"
        command="SetAcceptanceAngle" number_of_elements="1" default_values="23"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="90"/>
        <Documentation>A triangle joins a tangent-plane region when its normal is within this
          angle (degrees) of the region's normal. The paper's: 23.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TangentPlaneMinimumRadiusFactor"
        label="Tangent Plane Minimum Radius Factor" command="SetTangentPlaneMinimumRadiusFactor"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The tangent-plane sphere is at least this factor times the shortest
          edge of the edge's two triangles (0: no minimum).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RetestRejected" label="Retest Rejected" command="SetRetestRejected"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Test rejected triangles once more against the final region
          normals.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TangentPlaneSampleBudget" label="Tangent Plane Sample Budget"
        command="SetTangentPlaneSampleBudget" number_of_elements="1" default_values="512"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Tangent-plane spheres that would hold more than about this many
          triangles grow over a fixed, nested sample of those beyond that radius, each
          weighted by the inverse of its sampling rate: the cost per edge grows with the
          log of the resolution instead of linearly. 0: every triangle (the exact
          estimator). Not in the paper (docs/tangent-plane-angle.md).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvatureMinimumRadiusFactor"
        label="Curvature Minimum Radius Factor" command="SetCurvatureMinimumRadiusFactor"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The curvature ball at a vertex is at least this factor times its
          longest edge (0, the default: no minimum; the paper's features use 3, which on
          the long edges of CAD exports grows the ball to the size of the part).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AbsoluteCurvatures" label="Absolute Curvatures"
        command="SetAbsoluteCurvatures" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Unsigned curvatures (|Kmin| &lt;= |Kmax|, as the authors' earlier
          code; the invariant set's and the shipped model's) instead of signed ones
          (convex positive). The feature names get an _abs suffix.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SaliencyScaleFactor" label="Saliency Scale Factor"
        command="SetSaliencyScaleFactor" number_of_elements="1" default_values="0.5"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="4"/>
        <Documentation>Gaussian scale of the saliency as a fraction of the curvature ball
          radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SaliencyCurvature" label="Saliency Curvature"
        command="SetSaliencyCurvature" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="max(|Kmin|, |Kmax|)"/>
          <Entry value="1" text="Mean curvature"/>
        </EnumerationDomain>
        <Documentation>The curvature the centre-surround saliency is computed on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AngleEncoding" label="Angle Encoding" command="SetAngleEncoding"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Degrees"/>
          <Entry value="0" text="Cosine"/>
        </EnumerationDomain>
        <Documentation>How the first four features and the tangent-plane angles are
          written: as angles in degrees (dihedral_deg, opposite_vertex_normals_deg,
          max_dihedral_at_vertices_deg, normal_variation_deg, tpa_RR_deg; the default and
          the shipped model's) or as cosines (the paper's cos_dihedral, ...). Cosines
          squeeze small angles (a 20-degree crease is 0.06 away from a flat edge), which
          the SVM's RBF kernel cannot separate. A model only accepts the encoding it was
          trained on; the Feature Lines filter picks its model's.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MeshContext" label="Mesh Context" command="SetMeshContext"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Append the mesh-context feature: with the invariant feature set
          local_median_dihedral_deg, the median dihedral angle (degrees) of the interior
          edges around each edge (at its endpoints and their neighbours); with the others
          mesh_median_dihedral_deg, the median of the whole mesh. It tells the classifier
          the background angle of the noise and tessellation. On by default (the shipped
          model's); off with Angle Encoding Cosine gives the paper's 43 features.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ParallelCrease" label="Parallel Crease" command="SetParallelCrease"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the feature parallel_crease_deg: the largest dihedral angle of
          the edges at the two opposite vertices that run within 45 degrees of the edge
          without touching it (0 when none). A crease between smooth surfaces has no such
          neighbour, a facet edge of a coarsely tessellated cylinder has the next facet edge.
          Off by default: it did not help the shipped model (docs/features.md).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MeanNormalAngle" label="Mean-Normal Angle" command="SetMeanNormalAngle"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the features mna_RR_deg at the three smallest tangent-plane scales:
          the angle between the area-weighted mean normals of all the triangles on each side
          of the edge in the sphere, without the acceptance test of the region growing, split
          by the plane that bisects them. Where noise tilts single triangles beyond the
          acceptance angle the growing stops at its seeds and gives the dihedral angle; the
          mean normals do not. Off by default: it did not raise the shipped model's F1 on
          held-out parts (docs/features.md, "Mean-normal angle").</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CurvatureBallArea" label="Curvature Ball Area"
        command="SetCurvatureBallArea" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Disc (pi r^2)"/>
          <Entry value="0" text="Mesh area in the ball"/>
        </EnumerationDomain>
        <Documentation>What the curvature tensor of a ball is divided by. pi r^2 (the
          default, with a curvature minimum radius factor of 0) gives a crease the same
          dimensionless curvature at every radius, even inside the first ring of edges;
          the mesh area in the ball is the earlier choice of the paper's
          features.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleFreeCurvature" label="Scale-Free Curvature"
        command="SetScaleFreeCurvature" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Multiply every curvature by the radius of its ball (Kmin r, Kmax r,
          Kmin Kmax r^2, ...) and compute the saliency on those: dimensionless values that
          do not change with the unit of the mesh or its resolution (names with _kr). On
          by default (the shipped model's); off gives the paper's curvatures per unit
          length.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Scales">
        <Property name="TangentPlaneScales"/>
        <Property name="CurvatureScales"/>
        <Property name="ScaleReference"/>
      </PropertyGroup>
      <PropertyGroup label="Tangent plane angle">
        <Property name="AcceptanceAngle"/>
        <Property name="TangentPlaneMinimumRadiusFactor"/>
        <Property name="RetestRejected"/>
        <Property name="TangentPlaneSampleBudget"/>
      </PropertyGroup>
      <PropertyGroup label="Curvature">
        <Property name="CurvatureMinimumRadiusFactor"/>
        <Property name="AbsoluteCurvatures"/>
        <Property name="CurvatureBallArea"/>
        <Property name="ScaleFreeCurvature"/>
      </PropertyGroup>
      <PropertyGroup label="Saliency">
        <Property name="SaliencyScaleFactor"/>
        <Property name="SaliencyCurvature"/>
      </PropertyGroup>
      <PropertyGroup label="Feature set">
        <Property name="AngleEncoding"/>
        <Property name="MeshContext"/>
        <Property name="ParallelCrease"/>
        <Property name="MeanNormalAngle"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
