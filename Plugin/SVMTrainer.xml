<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SVMTrainer" class="vtkSVMTrainer" label="SVM Trainer">
      <Documentation
        short_help="Trains the SVM edge classifier on labelled meshes and writes its model file."
        long_help="RBF C-SVC trained with libsvm on the EdgeFeatures of one or more meshes with GroundTruth; (C, gamma) by grid search with k-fold cross-validation maximising the ROC AUC of the decision values. Output: the grid search as a table.">
        Inputs: one or more edge lines with EdgeFeatures (Edge Feature Vector) and GroundTruth
        (Edge Ground Truth), one per training mesh. Duplicated samples are removed, at most
        Samples Per Mesh samples are kept per mesh with the class ratio unchanged, feature
        edges weigh Feature Weight times normal edges. The model (scaling, feature list,
        training parameters, cross-validated AUC and libsvm's model) is written to Output
        File. Output: one table row per grid point with its cross-validated AUC and the
        number of support vectors; Chosen marks the model's point. Training takes minutes
        on large sets.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
        multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Edge lines with EdgeFeatures and GroundTruth, one per mesh.</Documentation>
      </InputProperty>
      <StringVectorProperty name="OutputFileName" label="Output File" command="SetOutputFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="model" file_description="FeatureLines SVM model"/>
          <AcceptAnyFile/>
        </Hints>
        <Documentation>Where the model file is written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Folds" label="Folds" command="SetFolds" number_of_elements="1"
        default_values="5">
        <IntRangeDomain name="range" min="2" max="20"/>
        <Documentation>Cross-validation folds of the grid search.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GroupFolds" label="Folds Of Whole Meshes" command="SetGroupFolds"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Folds made of whole inputs instead of random samples: the AUC then
          measures generalisation to unseen meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerMesh" label="Samples Per Mesh"
        command="SetSamplesPerMesh" number_of_elements="1" default_values="5000">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>At most this many samples per mesh, class ratio kept (0 = all).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CreasedShare" label="Creased Share"
        command="SetCreasedShare" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Share of each mesh's samples drawn from its creased edges (dihedral
          angle of at least 10 degrees, either class), the rest from the others; 0 draws once
          over all edges. The creased edges hold the hard cases.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SearchSamples" label="Grid Search Samples"
        command="SetSearchSamples" number_of_elements="1" default_values="8000"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Stratified subsample of the training set for the grid search (0 = all).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TrainingSamples" label="Final Training Samples"
        command="SetTrainingSamples" number_of_elements="1" default_values="20000"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Stratified subsample the final model is trained on (0 = all).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxSupportVectors" label="Max Support Vectors"
        command="SetMaxSupportVectors" number_of_elements="1" default_values="3000"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Support vector budget of the final model, which bounds the prediction
          time (0 = none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureWeight" label="Feature Weight"
        command="SetFeatureWeight" number_of_elements="1" default_values="9">
        <DoubleRangeDomain name="range" min="0.01" max="1000"/>
        <Documentation>Class weight of feature edges; normal edges weigh 1 (the paper: 9).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Log2CRange" label="Log2 C Range" command="SetLog2CRange"
        number_of_elements="3" default_values="-1 11 2" panel_visibility="advanced">
        <Documentation>Grid of log2 C: min, max, step.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Log2GammaRange" label="Log2 Gamma Range"
        command="SetLog2GammaRange" number_of_elements="3" default_values="-11 1 2"
        panel_visibility="advanced">
        <Documentation>Grid of log2 gamma: min, max, step.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AucTolerance" label="AUC Tolerance" command="SetAucTolerance"
        number_of_elements="1" default_values="0.002" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Grid points within this AUC of the best compete on model size.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CalibrateBias" label="Calibrate Bias" command="SetCalibrateBias"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Shift the model's constant term to the bias of best F1 on the
          cross-validation decision values, so that the decision value 0 (the default
          operating point) is where F1 is best; off keeps libsvm's constant term. Not in the
          paper: its 9-to-1 class weight otherwise puts the default too low.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>Seed of the random choices (subsampling, folds).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Samples">
        <Property name="SamplesPerMesh"/>
        <Property name="CreasedShare"/>
        <Property name="SearchSamples"/>
        <Property name="TrainingSamples"/>
        <Property name="FeatureWeight"/>
      </PropertyGroup>
      <PropertyGroup label="Cross-validation">
        <Property name="Folds"/>
        <Property name="GroupFolds"/>
        <Property name="Seed"/>
      </PropertyGroup>
      <PropertyGroup label="Grid search">
        <Property name="Log2CRange"/>
        <Property name="Log2GammaRange"/>
        <Property name="AucTolerance"/>
      </PropertyGroup>
      <PropertyGroup label="Final model">
        <Property name="MaxSupportVectors"/>
        <Property name="CalibrateBias"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
