<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
  </ProxyGroup>
</ServerManagerConfiguration>
