<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FeatureLines" class="vtkFeatureLines" label="Feature Lines">
      <Documentation
        short_help="Feature lines of a triangle mesh in one step."
        long_help="Runs a whole detection method on a triangle mesh (the same as featurelines detect): dihedral threshold or hysteresis, the SVM on the edge features (those of its model), or the graph cut with the dihedral or SVM data term. Output: feature edges, all edges, or polylines.">
        Runs a detection method on a triangle mesh, as featurelines detect --method does:
        threshold, hysteresis, svm (edge features, tangent-plane angles and the SVM model),
        dihedral-graphcut (dih+G) or svm-graphcut (SVM+G). The output holds the feature edges
        (default), every edge with every array, or the feature lines as polylines: chains of
        feature edges through vertices where exactly two of them meet, split at ends,
        junctions and corners, with FeatureLineId, FeatureLineLength, FeatureLineEdges and
        FeatureLineClosed cell arrays.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" label="Method" command="SetMethod"
        number_of_elements="1" default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="threshold"/>
          <Entry value="1" text="hysteresis"/>
          <Entry value="2" text="svm"/>
          <Entry value="3" text="dihedral-graphcut"/>
          <Entry value="4" text="svm-graphcut"/>
        </EnumerationDomain>
        <Documentation>Detection method (the CLI's --method).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputMode" label="Output Mode" command="SetOutputMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Feature edges"/>
          <Entry value="1" text="All edges"/>
          <Entry value="2" text="Polylines"/>
        </EnumerationDomain>
        <Documentation>Feature edges only; every edge with every array; or the feature lines as polylines.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle" command="SetFeatureAngle"
        number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>threshold: dihedral angle (degrees) at or above which an edge is a feature edge.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HighAngle" label="High Angle" command="SetHighAngle"
        number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>hysteresis: dihedral angle (degrees) at or above which an edge seeds a feature line.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LowAngle" label="Low Angle" command="SetLowAngle"
        number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>hysteresis: dihedral angle (degrees) at or above which a feature line grows.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="ModelFileName" label="Model File" command="SetModelFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>svm and svm-graphcut: the SVM model file; empty for the shipped default model.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 4"/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="Bias" label="Bias" command="SetBias"
        number_of_elements="1" default_values="0">
        <Documentation>svm: d(e) greater than Bias is a feature edge. svm-graphcut: added to every decision value in the data term.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 4"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMMu" label="SVM Mu" command="SetSVMMu"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight mu of the pairwise term (equation 1) with the SVM data term; the paper uses 0.1. Must be >= 0: a negative weight makes the energy non-submodular.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMBeta" label="SVM Beta" command="SetSVMBeta"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Reward beta for two adjacent normal edges (equation 3) with the SVM data term; the paper uses 0. Must be >= 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMLambda" label="SVM Lambda" command="SetSVMLambda"
        number_of_elements="1" default_values="15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Alignment tolerance lambda of equation 4 with the SVM data term (paper: 15).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMSigma" label="SVM Sigma" command="SetSVMSigma"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Similarity tolerance sigma of equation 4 with the SVM data term (paper: 10). Must be > 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="PlanarCreases" label="Planar Creases" command="SetPlanarCreases"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>SVM+G: creases of at least 30 degrees between regions that are planar
          at every tangent-plane scale, and isolated ones of at least 10 degrees whose
          curvature balls bend as the crease alone and that have no edge of 0.75 of their
          angle beside them one triangle away, are feature edges whatever the energy
          says. Not in the paper (docs/graph-cut.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="CleanPartCreases" label="Clean Part Creases"
        command="SetCleanPartCreases" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>SVM+G: on a clean part (at least 10 % of its edges flat to 0.5 degrees,
          or 1 % exactly flat, to 0.01 degree: what noise does not leave), creases of at least 30 degrees whose tangent-plane angles
          spread over at most 0.3 times the dihedral angle are feature edges when their SVM
          decision is within 0.75 of the cut, or at any decision when they are isolated (no
          edge of 0.75 of their angle beside them one triangle away) and their tangent-plane
          angles are all at least 30 degrees. Not in the paper (docs/graph-cut.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="FragmentRemoval" label="Fragment Removal"
        command="SetFragmentRemoval" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>SVM+G: after the rules above, feature edges in groups of fewer than 3
          feature edges joined through their vertices are normal edges when their SVM decision
          alone does not make them feature edges (d + Bias &lt;= 0). Not in the paper
          (docs/graph-cut.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="4"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ExactFeatures" label="Exact Features" command="SetExactFeatures"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>SVM and SVM+G: compute the tangent-plane angles over every triangle of
          their spheres instead of a fixed sample of the large ones (slower on large
          meshes; docs/tangent-plane-angle.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 4"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="DihedralMu" label="Dihedral Mu" command="SetDihedralMu"
        number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight mu of the pairwise term with the dihedral data term; the paper uses 2. Must be >= 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="3"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralBeta" label="Dihedral Beta" command="SetDihedralBeta"
        number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Reward beta for two adjacent normal edges with the dihedral data term (paper: 1e-3). Must be >= 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="3"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralLambda" label="Dihedral Lambda" command="SetDihedralLambda"
        number_of_elements="1" default_values="15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Alignment tolerance lambda with the dihedral data term (paper: 15).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="3"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralSigma" label="Dihedral Sigma" command="SetDihedralSigma"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Similarity tolerance sigma with the dihedral data term (paper: 10). Must be > 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="3"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ThetaTrue" label="Theta True" command="SetThetaTrue"
        number_of_elements="1" default_values="65">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) at which both labels of the dihedral data term (equation 5) cost the same.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="3"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CornerAngle" label="Corner Angle" command="SetCornerAngle"
        number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Polylines: a line is split where it turns by more than this angle (degrees); 180 splits only at ends and junctions.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutputMode" values="2"/>
        </Hints>
      </DoubleVectorProperty>
      <PropertyGroup label="Dihedral baselines">
        <Property name="FeatureAngle"/>
        <Property name="HighAngle"/>
        <Property name="LowAngle"/>
      </PropertyGroup>
      <PropertyGroup label="SVM">
        <Property name="ModelFileName"/>
        <Property name="Bias"/>
        <Property name="ExactFeatures"/>
      </PropertyGroup>
      <PropertyGroup label="Graph cut">
        <Property name="SVMMu"/>
        <Property name="SVMBeta"/>
        <Property name="SVMLambda"/>
        <Property name="SVMSigma"/>
        <Property name="PlanarCreases"/>
        <Property name="CleanPartCreases"/>
        <Property name="FragmentRemoval"/>
        <Property name="DihedralMu"/>
        <Property name="DihedralBeta"/>
        <Property name="DihedralLambda"/>
        <Property name="DihedralSigma"/>
        <Property name="ThetaTrue"/>
      </PropertyGroup>
      <PropertyGroup label="Polylines">
        <Property name="CornerAngle"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
