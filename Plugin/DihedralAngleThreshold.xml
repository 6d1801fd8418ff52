<ServerManagerConfiguration>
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
  </ProxyGroup>
</ServerManagerConfiguration>
