<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Reader">
      <Documentation
        short_help="Reads Object File Format (.off) meshes."
        long_help="Reads OFF, COFF, NOFF and CNOFF meshes, keeping the file's vertex order.">
        Reads an Object File Format (.off) mesh. Point i of the output is vertex i of
        the file, so that ground-truth files (.edges) that name vertex ids stay valid.
        Colours and normals in the file are ignored.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
        number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format (FeatureLines)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="DihedralAngleThreshold" class="vtkDihedralAngleThreshold"
      label="Dihedral Angle Threshold">
      <Documentation
        short_help="Feature edges where the dihedral angle is at least a threshold."
        long_help="The classic baseline (the paper's thres. column): an edge is a feature edge when the angle between the normals of its two triangles is at least Feature Angle.">
        Writes the edge lines of the input mesh (one line per mesh edge, the mesh's points)
        with FeatureScore (the dihedral angle in degrees) and FeatureEdge (1 for a feature
        edge). Border and non-manifold edges are always feature edges. With a feature
        angle of 30 degrees it finds the same edges as ParaView's Feature Edges filter with
        boundary, feature and non-manifold edges on. Sensitive to noise: see the Feature
        Lines filter for noisy meshes.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh (polygons are triangulated), or the edge lines of another Feature Lines filter.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle" command="SetFeatureAngle"
        number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Smallest dihedral angle of a feature edge, in degrees.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="DihedralHysteresis" class="vtkDihedralHysteresis"
      label="Dihedral Hysteresis">
      <Documentation
        short_help="Feature edges by hysteresis thresholding of the dihedral angle."
        long_help="The paper's Hys. column: edges at or above the high angle seed feature lines, which grow along edges at or above the low angle.">
        Edges whose dihedral angle is at least High Angle seed feature lines, as do border and
        non-manifold edges; a line grows through every edge that shares a vertex with a
        feature edge and whose angle is at least Low Angle. Writes FeatureScore (the dihedral
        angle in degrees) and FeatureEdge.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh, or the edge lines of another Feature Lines filter.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HighAngle" label="High Angle" command="SetHighAngle"
        number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) at or above which an edge seeds a feature line.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LowAngle" label="Low Angle" command="SetLowAngle"
        number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) at or above which a feature line grows; at most High Angle.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="MeshNoise" class="vtkMeshNoise" label="Mesh Noise">
      <Documentation
        short_help="Adds Gaussian noise to vertex positions (the paper's protocol)."
        long_help="Moves every vertex by Gaussian noise whose standard deviation is a percentage of the largest bounding-box side, after an optional normalisation.">
        The paper's noise protocol: optionally scale the mesh so that its largest
        bounding-box side is 1 (centred at the origin), then add independent Gaussian noise to
        each vertex coordinate, with standard deviation Sigma percent of the largest side.
        Cells and vertex order are unchanged. The same seed gives the same result.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to perturb.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Sigma" label="Sigma (%)" command="SetSigma"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Standard deviation, in percent of the largest bounding-box side (0.5 in the paper).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the random numbers.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Normalize" command="SetNormalize" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Scale the mesh to a largest side of 1 before adding noise, as in the paper.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="EdgeGroundTruth" class="vtkEdgeGroundTruth" label="Edge Ground Truth">
      <Documentation
        short_help="Adds the GroundTruth array read from a .edges file."
        long_help="Reads a ground-truth file (one feature edge a line as two 0-based vertex ids) into a GroundTruth cell array of the edge lines.">
        Writes the edge lines of the input with a GroundTruth cell array: 1 for the edges listed
        in the .edges file, 0 elsewhere. Every listed pair must be an edge of the mesh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh, or the edge lines of another Feature Lines filter.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" label="Ground Truth File" command="SetFileName"
        number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="edges" file_description="FeatureLines ground truth"/>
        </Hints>
        <Documentation>The .edges file: one feature edge a line as two 0-based vertex ids.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="EdgeClassificationROC" class="vtkEdgeClassificationROC"
      label="Edge Classification ROC">
      <Documentation
        short_help="ROC curve and AUC of an edge score against the ground truth."
        long_help="Compares a per-edge score (higher = more likely a feature) with the GroundTruth array: writes the ROC curve as a table and the AUC, the partial AUC and F1 figures as field data.">
        Input: edge lines with a score array (FeatureScore by default) and GroundTruth (see
        Edge Ground Truth). Output: a table with FPR, TPR and Threshold, one row per distinct
        score, shown in a line chart. Its field data holds AUC, PartialAUC (area over FPR in
        [0, Max FPR] divided by Max FPR, so that 1 is perfect), BestF1 and its threshold, and,
        when the input has FeatureEdge, the Precision, Recall and F1 of that labelling.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1"/>
        <Documentation>Edge lines with a score array and GroundTruth.</Documentation>
      </InputProperty>
      <StringVectorProperty name="ScoreArrayName" label="Score Array" command="SetScoreArrayName"
        number_of_elements="1" default_values="FeatureScore">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The per-edge score: higher means more likely a feature edge.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MaxFPR" label="Max FPR" command="SetMaxFPR"
        number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0.000001" max="1"/>
        <Documentation>Upper end of the false-positive-rate interval of the partial AUC.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
        <View type="XYChartView"/>
        <Plotable/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
