<?xml version="1.0" ?>
<!-- GUI test (CTest GUI.GUIFeatureLines): File > Open Data/fandisk.off (the
     plugin's OFF reader), Apply; Filters > Alphabetical > Feature Lines,
     Method dihedral-graphcut (the paper's dih+G; it needs no SVM model),
     Apply; Solid Color (white), Line Width 5; isometric view. paraview then
     compares the view with Testing/Data/Baseline/GUIFeatureLines.png. Thick
     white lines on the dark background because the comparison
     (vtkImageDifference) forgives shifts of a pixel and channel differences
     below 105. $PARAVIEW_DATA_ROOT is paraview's data directory. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/fandisk.off" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="FeatureLines" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Method/ComboBox" command="set_string" arguments="dihedral-graphcut" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/variableToolbar/displayColor/Variables" command="activated" arguments="Solid Color" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/LineWidth/DoubleLineEdit0" command="set_string" arguments="5" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionIsometricView" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionResetCamera" command="activate" arguments="" />
</pqevents>
