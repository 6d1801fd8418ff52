<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
