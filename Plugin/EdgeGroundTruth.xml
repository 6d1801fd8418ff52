<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
  </ProxyGroup>
</ServerManagerConfiguration>
