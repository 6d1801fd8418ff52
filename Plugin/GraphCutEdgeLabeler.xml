<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="GraphCutEdgeLabeler" class="vtkGraphCutEdgeLabeler"
      label="Graph Cut Edge Labeler">
      <Documentation
        short_help="Globally consistent feature edges: the exact minimum of the paper's energy by graph cut."
        long_help="The paper's section 5: feature edges minimising equation (1), a data term per edge (SVM decision value or dihedral angle) and a reward for adjacent edges with equal labels, solved exactly by an s-t minimum cut (Boykov-Kolmogorov).">
        Labels every edge by the exact minimum of equation (1) of the paper: the data term of
        the SVM decision value (equation 2, needs the SVMDecision array of the SVM Edge
        Classifier) or of the dihedral angle (equation 5), minus mu times the pairwise term
        over pairs of edges sharing a vertex (equations 3 and 4), largest for aligned feature
        edges with similar dihedral angles. Writes FeatureEdge (the graph-cut label),
        FeatureScore (the data term's score: SVM decision value or dihedral angle) and the
        energy of the labelling in the field data (GraphCutEnergy). Each data term has its
        own parameters, defaulting to the paper's.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Edge lines with SVMDecision (SVM data term), or a triangle mesh or edge lines with DihedralAngle (dihedral data term).</Documentation>
      </InputProperty>
      <IntVectorProperty name="DataTerm" label="Data Term" command="SetDataTerm"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="SVM decision (SVM+G)"/>
          <Entry value="1" text="Dihedral angle (dih+G)"/>
        </EnumerationDomain>
        <Documentation>SVM: from the SVMDecision cell array (equation 2). Dihedral angle: from the dihedral angle and Theta True (equation 5).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Bias" label="Bias" command="SetBias"
        number_of_elements="1" default_values="0">
        <Documentation>Added to every SVM decision value before the data term (the paper sweeps it over [-2, 1] for its ROC curves).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMMu" label="SVM Mu" command="SetSVMMu"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight mu of the pairwise term (equation 1) with the SVM data term; the paper uses 0.1. Must be >= 0: a negative weight makes the energy non-submodular.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMBeta" label="SVM Beta" command="SetSVMBeta"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Reward beta for two adjacent normal edges (equation 3) with the SVM data term; the paper uses 0. Must be >= 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMLambda" label="SVM Lambda" command="SetSVMLambda"
        number_of_elements="1" default_values="15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Alignment tolerance lambda of equation 4 with the SVM data term (paper: 15).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SVMSigma" label="SVM Sigma" command="SetSVMSigma"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Similarity tolerance sigma of equation 4 with the SVM data term (paper: 10). Must be > 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="PlanarCreases" label="Planar Creases" command="SetPlanarCreases"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>SVM data term: edges of at least Planar Crease Angle between regions
          that are planar at every tangent-plane scale (the TangentPlaneAngle array agrees with
          the dihedral angle within Planar Crease Tolerance) are feature edges whatever the
          energy says; so are isolated ones of at least 10 degrees whose curvature balls bend
          as the crease alone and that have no edge of 0.75 of their angle beside them one
          triangle away. Not in the paper (docs/graph-cut.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="CleanPartCreases" label="Clean Part Creases"
        command="SetCleanPartCreases" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>SVM data term: on a clean part (at least 10 % of its edges flat to 0.5
          degrees, or 1 % exactly flat, to 0.01 degree: what noise does not leave), edges of at least Planar Crease Angle whose
          tangent-plane angles spread over at most 0.3 times the dihedral angle are feature
          edges when their SVM decision plus Bias is above -0.75, or at any decision when they
          are isolated (no edge of 0.75 of their angle beside them one triangle away) and their
          tangent-plane angles are all at least Planar Crease Angle. Not in the paper
          (docs/graph-cut.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="FragmentRemoval" label="Fragment Removal"
        command="SetFragmentRemoval" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>SVM data term: after the rules above, feature edges in groups of fewer
          than 3 feature edges joined through their vertices are normal edges when their SVM
          decision plus Bias is at most 0. Not in the paper (docs/graph-cut.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="PlanarCreaseAngle" label="Planar Crease Angle"
        command="SetPlanarCreaseAngle" number_of_elements="1" default_values="30"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Smallest dihedral angle of a planar crease, degrees.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlanarCreaseTolerance" label="Planar Crease Tolerance"
        command="SetPlanarCreaseTolerance" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>Largest spread of the tangent-plane angles over the scales, and
          largest difference to the dihedral angle, of a planar crease, degrees.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralMu" label="Dihedral Mu" command="SetDihedralMu"
        number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight mu of the pairwise term with the dihedral data term; the paper uses 2. Must be >= 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralBeta" label="Dihedral Beta" command="SetDihedralBeta"
        number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Reward beta for two adjacent normal edges with the dihedral data term (paper: 1e-3). Must be >= 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralLambda" label="Dihedral Lambda" command="SetDihedralLambda"
        number_of_elements="1" default_values="15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Alignment tolerance lambda with the dihedral data term (paper: 15).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DihedralSigma" label="Dihedral Sigma" command="SetDihedralSigma"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Similarity tolerance sigma with the dihedral data term (paper: 10). Must be > 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ThetaTrue" label="Theta True" command="SetThetaTrue"
        number_of_elements="1" default_values="65">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) at which both labels of the dihedral data term (equation 5) cost the same.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DataTerm" values="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="OrderedPairs" label="Ordered Pairs" command="SetOrderedPairs"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Count each pair of adjacent edges twice, as the paper's sum over ordered pairs does (off halves the pairwise term).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FixBorderEdges" label="Fix Border Edges" command="SetFixBorderEdges"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Border and non-manifold edges are feature edges by definition and keep label 1; off gives them their data term like other edges.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="SVM data term">
        <Property name="Bias"/>
        <Property name="SVMMu"/>
        <Property name="SVMBeta"/>
        <Property name="SVMLambda"/>
        <Property name="SVMSigma"/>
        <Property name="PlanarCreases"/>
        <Property name="PlanarCreaseAngle"/>
        <Property name="PlanarCreaseTolerance"/>
        <Property name="CleanPartCreases"/>
        <Property name="FragmentRemoval"/>
      </PropertyGroup>
      <PropertyGroup label="Dihedral data term">
        <Property name="DihedralMu"/>
        <Property name="DihedralBeta"/>
        <Property name="DihedralLambda"/>
        <Property name="DihedralSigma"/>
        <Property name="ThetaTrue"/>
      </PropertyGroup>
      <PropertyGroup label="Energy">
        <Property name="OrderedPairs"/>
        <Property name="FixBorderEdges"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
