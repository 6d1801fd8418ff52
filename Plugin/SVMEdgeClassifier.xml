<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SVMEdgeClassifier" class="vtkSVMEdgeClassifier"
      label="SVM Edge Classifier">
      <Documentation
        short_help="Feature edges by the paper's SVM: signed decision value d(e) of every edge."
        long_help="Classifies every edge with an RBF support vector machine trained on labelled CAD meshes (paper section 4). Input: the edge lines of the Edge Feature Vector filter. Output: SVMDecision (d(e), positive = feature edge), FeatureScore = d(e) and FeatureEdge = d(e) > Bias.">
        Input: edge lines with the EdgeFeatures cell array and its EdgeFeaturesVersion field
        data (the output of Edge Feature Vector). The model must have been trained on the
        same features (names, order and version); otherwise the filter says which feature
        differs. Output: the edge lines with SVMDecision (the signed decision value d(e),
        positive for a feature edge), FeatureScore (= d(e), for the ROC filter and the
        graph cut) and FeatureEdge (1 where d(e) > Bias; border and non-manifold edges are
        feature edges as well). With no model file the shipped default model is used
        (docs/svm.md).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Edge lines with EdgeFeatures (Edge Feature Vector).</Documentation>
      </InputProperty>
      <StringVectorProperty name="ModelFileName" label="Model File" command="SetModelFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="model" file_description="FeatureLines SVM model"/>
        </Hints>
        <Documentation>The model file written by featurelines train or the SVM Trainer.
          Empty: the shipped default model (featurelines-default.model, or the file named by
          the FEATURELINES_MODEL environment variable).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Bias" label="Bias" command="SetBias"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-2" max="1"/>
        <Documentation>Edges with d(e) above Bias are feature edges. 0 is the SVM's own
          decision; lower values find more edges (the paper sweeps [-2, 1]).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BordersAreFeatures" label="Borders Are Features"
        command="SetBordersAreFeatures" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Border and non-manifold edges are feature edges whatever d(e).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
