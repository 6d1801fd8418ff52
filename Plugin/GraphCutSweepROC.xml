<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="GraphCutSweepROC" class="vtkGraphCutSweepROC" label="Graph Cut ROC">
      <Documentation
        short_help="ROC curve of a graph-cut labelling, traced by re-solving the cut over the paper's sweep."
        long_help="Sweeps the data term's parameter as the paper does (SVM bias over [-2, 1], theta_true over [0, 180] degrees), re-solves the graph cut at each value and writes the operating points as an ROC table with its AUC.">
        Input: the edge lines of Graph Cut Edge Labeler (or of Feature Lines with a graph-cut
        method) with GroundTruth added by Edge Ground Truth. The energy (data term, mu, beta,
        lambda, sigma) is read from the input's field data, so the curve belongs to the
        labelling shown. Output: a table with FPR, TPR and Threshold (the swept value: bias,
        or theta_true in degrees), shown in a line chart; field data AUC, PartialAUC (area over
        FPR in [0, Max FPR] divided by Max FPR), BestF1 over the sweep and its value, and the
        Precision, Recall, F1, DefaultFPR and DefaultTPR of the input's FeatureEdge.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Graph-cut edge lines with GroundTruth.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfValues" label="Sweep Values" command="SetNumberOfValues"
        number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="2" max="100000"/>
        <Documentation>Values of the swept parameter, evenly spaced over its range (the paper: 200).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxFPR" label="Max FPR" command="SetMaxFPR"
        number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0.000001" max="1"/>
        <Documentation>Upper end of the false-positive-rate interval of the partial AUC.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ExtendBiasSweep" label="Extend Bias Sweep"
        command="SetExtendBiasSweep" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>SVM data term only: add Sweep Values / 2 biases beyond the paper's
          [-2, 1], at the ranks of the decision values below -1 and above 2, so that the curve
          reaches every edge instead of ending in a straight line to (1, 1) from the TPR that
          bias 1 reaches. The field data then also has PaperAUC and PaperPartialAUC, the areas
          of the paper-range points alone, and ExtendedSweep = 1. No effect on the dihedral
          term, whose theta_true range is complete. Off by default (the paper's
          protocol).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
        <View type="XYChartView"/>
        <Plotable/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
