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
</ServerManagerConfiguration>
