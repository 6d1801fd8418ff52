<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
  </ProxyGroup>
</ServerManagerConfiguration>
